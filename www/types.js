// @ts-check
// Typedefs shared by the app's modules. What crosses from the engine as JSON is not
// written here but named from www/types.gen.d.ts, which a test generates from the JSON the
// Rust code writes (tests/types_gen/): a Rust field renamed that the page still uses fails
// `make typecheck`. What is left is the page's own: the arrays a plan or a detection is
// read into (their getters' types are wasm-bindgen's pkg/turnpath.d.ts) and the panel.
// Coordinates are in the pixel-area frame: pixel i covers [i, i+1], y down.
// Nothing here runs; modules import the types with `import('./types.js').Name`.

/**
 * @typedef {import('./types.gen.js').Point} Point  an (x, y) pair in pixels
 * @typedef {import('./types.gen.js').Vehicle} Vehicle  (Rust `Vehicle`)
 * @typedef {import('./types.gen.js').Scene} Scene  (Rust `Scene`, its JSON form)
 * @typedef {import('./types.gen.js').Obstacle} Obstacle  a ring, or `{outer, holes}`
 * @typedef {import('./types.gen.js').Why} Why  why there is no path (Rust `why::Why`)
 * @typedef {import('./types.gen.js').PictureScene} PictureScene  the engine's scene of a
 *   detected picture and how it read it (Rust `picture::PictureScene`)
 * @typedef {import('./types.gen.js').DetectLimits} DetectLimits
 *   what `detectLimits()` exports (`DetectOptions::limits_json`)
 * @typedef {import('./types.gen.js').Layers & Record<string, boolean>} Layers  layer id → shown
 *   (the link's layer keys, `Layers`; the page also looks them up by a control's id)
 */

/**
 * @typedef {Omit<import('./types.gen.js').LinkDetect, 'raw'> & {raw?: boolean, kind?: 'auto'|'map'|'photo'}} DetectSettings
 *   the detection panel's values: the link's (Rust `DetectOptions` through `ViewSettings`)
 *   and how to read the picture (`kind`, which the link does not keep)
 * @typedef {{layers:Layers, detect:DetectSettings, fromImage:boolean}} UiState  the page's
 *   side of Rust `ViewSettings` (the link's `ui`)
 * @typedef {{scene:Scene, ui:UiState}} SharedMap  what a share link holds
 */

/**
 * @typedef {{xy: Float64Array, offsets: Uint32Array, holeOf?: Uint32Array}} Polys  flat points + offsets in points
 *   (holeOf: for rings listed after every exterior, the polygon each is a hole of)
 * @typedef {{reachable:boolean, reason:string|undefined, length:number, margin:number,
 *   obstacles:Polys, reshaped:Uint8Array, inflated:Polys, nodes:Float64Array, visible:Uint32Array, forbidden:Uint32Array|null,
 *   path:Float64Array, nudged:Float64Array, pathNodes:Uint32Array, smoothed:Float64Array|null, timings:number[],
 *   build:string, query:string, graph:string, why:Why|null}} PlanView  one plan's arrays (Rust `Plan` through
 *   `Engine`); `why` is the diagnosis when there is no path;
 *   `reshaped[i]` is 1 where the planner changed obstacle i's shape (Rust `Plan::reshaped`); a map
 *   planned on its mesh at margin 0 has no `obstacles` nor `reshaped` (the obstacle stage is not made
 *   for them) and its own rings as `inflated` (Rust `Engine::inflated_points`)
 * @typedef {{width:number, height:number, threshold:number, histogram:Uint32Array, gray:Uint8Array,
 *   binary:Uint8Array, edges:Uint8Array, boundaryPoints:Uint32Array, boundaryOffsets:Uint32Array,
 *   cornerIndices:Uint32Array, cornerOffsets:Uint32Array, turningPoints:Float64Array,
 *   turningOffsets:Uint32Array, timings:number[], tc:number}} DetectResult  (Rust `Detection`)
 * @typedef {DetectResult & {image:ImageBitmap, downscaledFrom:number[]|null, workerMs:number,
 *   source:number, picture:PictureScene}} DetectReply  a detection as the worker posts it
 */

export {};
