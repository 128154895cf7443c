// @ts-check
// Typedefs shared by the app's modules, mirroring the Rust types they carry (the scene of
// `Scene::from_json`, the detection options of `DetectOptions`, the link's UI JSON of
// `ViewSettings`). Coordinates are in the pixel-area frame: pixel i covers [i, i+1], y down.
// Nothing here runs; modules import the types with `import('./types.js').Name`.

/**
 * @typedef {[number, number] | number[]} Point  an (x, y) pair in pixels
 * @typedef {Point[]} Polygon  corners in order
 * @typedef {{wheelbase_m:number, tread_m:number, max_steer_deg:number, length_m:number,
 *   width_m:number, turn_angle_deg:number}} Vehicle  (Rust `Vehicle`)
 * @typedef {{version?:number, width:number, height:number, start:Point, goal:Point,
 *   obstacles:Polygon[], margin?:number, vehicle?:Vehicle, scale_m_per_px?:number,
 *   visibility?:'exact'|'paper', search?:'dijkstra'|'modified', convexify?:boolean,
 *   smooth?:boolean, units?:string, y_up?:boolean, bounded?:boolean, map?:boolean, px_per_unit?:number,
 *   frame?:{origin:number[], resolution:number, height_px:number}}} Scene  (Rust `Scene`, its JSON
 *   form; `frame` is a ROS map's: origin [x, y, yaw] in metres, metres a pixel, height in pixels)
 */

/**
 * @typedef {{k:number, c:number, radius:number, tb:number|null, threshold:'otsu'|number,
 *   obstacles:'dark'|'light', kind?:'auto'|'map'|'photo'}} DetectSettings  the detection panel's values (Rust `DetectOptions`)
 * @typedef {{min:number, max:number, default:number, minExclusive?:boolean}} Range
 * @typedef {{k:Range, c:Range, radius:Range, tb:{min:number, max:number, default:number|null},
 *   threshold:{min:number, max:number, default:'otsu'|number}, obstacles:{default:'dark'|'light'},
 *   simplify:Range}} DetectLimits
 *   what `detectLimits()` exports (`DetectOptions::limits_json`)
 * @typedef {Record<string, boolean>} Layers  layer id → shown (the link's layer keys, `Layers`)
 * @typedef {{layers:Layers, detect:DetectSettings, fromImage:boolean}} UiState  (Rust `ViewSettings`)
 * @typedef {{scene:Scene, ui:UiState}} SharedMap  what a share link decodes to
 */

/**
 * @typedef {{xy: Float64Array, offsets: Uint32Array}} Polys  flat points + offsets in points
 * @typedef {{reachable:boolean, reason:string|undefined, length:number, margin:number,
 *   obstacles:Polys, reshaped:Uint8Array, inflated:Polys, nodes:Float64Array, visible:Uint32Array, forbidden:Uint32Array|null,
 *   path:Float64Array, pathNodes:Uint32Array, smoothed:Float64Array|null, timings:number[],
 *   build:string, query:string, graph:string, why:object|null}} PlanView  one plan's arrays (Rust `Plan` through
 *   `Engine`); `why` is the diagnosis when there is no path (Rust `why::Why`, maps.js's `Why`);
 *   `reshaped[i]` is 1 where the planner changed obstacle i's shape (Rust `Plan::reshaped`)
 * @typedef {{width:number, height:number, threshold:number, histogram:Uint32Array, gray:Uint8Array,
 *   binary:Uint8Array, edges:Uint8Array, boundaryPoints:Uint32Array, boundaryOffsets:Uint32Array,
 *   cornerIndices:Uint32Array, cornerOffsets:Uint32Array, turningPoints:Float64Array,
 *   turningOffsets:Uint32Array, timings:number[], tc:number}} DetectResult  (Rust `Detection`)
 * @typedef {{scene:Scene, kind:'map'|'photo', reason:string}} PictureScene  the engine's scene
 *   of a detected picture and how it read it (Rust `picture::PictureScene`)
 * @typedef {DetectResult & {image:ImageBitmap, downscaledFrom:number[]|null, workerMs:number,
 *   source:number, picture:PictureScene}} DetectReply  a detection as the worker posts it
 */

export {};
