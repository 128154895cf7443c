// @ts-check
// The only module that imports the wasm package. It wraps the Engine behind a small API
// the page and the worker use: settings through set_scene, geometry through set_geometry
// (flat typed arrays), and the plan's arrays read back for drawing. The types are the
// generated pkg/turnpath.d.ts's.
import init, {
  Engine,
  checkLinkCounts,
  debug_panic,
  Measure,
  decode_link,
  defaultLayers,
  detectLimits,
  encode_link,
  last_panic,
  obstacle_name,
  render_polygons_rgba,
  vehicle_limits,
} from '../pkg/turnpath.js';

/**
 * @typedef {import('./types.js').Scene} Scene
 * @typedef {import('./types.js').Vehicle} Vehicle
 * @typedef {import('./types.js').PlanView} PlanView
 * @typedef {import('./types.js').DetectResult} DetectResult
 * @typedef {import('./types.js').DetectLimits} DetectLimits
 * @typedef {import('./types.js').Layers} Layers
 * @typedef {{k:number, c:number, radius:number, tb?:number, threshold:'otsu'|number,
 *   obstacles:'dark'|'light', kind?:'map'|'photo'}} DetectOptionsJson  the engine's detection options JSON
 */

/**
 * The ring an obstacle entry's corners are in: a simple polygon as is, a scene-v2 wall
 * with holes (`{outer, holes}`) its outer ring (the engine keeps the holes it was given).
 * @param {unknown} o @returns {number[][]}
 */
export function outerRing(o) {
  if (Array.isArray(o)) return o;
  const outer = o && typeof o === 'object' && 'outer' in o ? o.outer : null;
  return Array.isArray(outer) ? outer : [];
}

/**
 * Every ring of an obstacle entry: a simple polygon alone, a wall `{outer, holes}` its outer
 * ring then its holes (drawn together even-odd, they paint the solid part).
 * @param {unknown} o @returns {number[][][]}
 */
export function ringsOf(o) {
  if (Array.isArray(o)) return [o];
  const holes = o && typeof o === 'object' && 'holes' in o && Array.isArray(o.holes) ? o.holes : [];
  const outer = outerRing(o);
  return outer.length ? [outer, ...holes] : [];
}

/**
 * @typedef {{startGoal: Float64Array, xy: Float64Array, offsets: Uint32Array}} FlatGeometry
 *   a scene's start, goal and outer rings as set_geometry takes them
 */

/** Flat arrays of a scene's geometry (outer rings; holes travel in the scene JSON). @param {Scene} scene @returns {FlatGeometry} */
export function flatGeometry(scene) {
  const obstacles = scene.obstacles.map(outerRing);
  let n = 0;
  for (const p of obstacles) n += p.length;
  const xy = new Float64Array(2 * n);
  const offsets = new Uint32Array(obstacles.length + 1);
  let k = 0;
  for (let i = 0; i < obstacles.length; i++) {
    for (const q of obstacles[i]) {
      xy[2 * k] = q[0];
      xy[2 * k + 1] = q[1];
      k++;
    }
    offsets[i + 1] = k;
  }
  const startGoal = new Float64Array([scene.start[0], scene.start[1], scene.goal[0], scene.goal[1]]);
  return { startGoal, xy, offsets };
}

/**
 * The scene fields that are settings rather than geometry. Walls with holes count as
 * settings too (with the obstacle count): set_geometry carries outer rings only and keeps
 * the engine's holes while the obstacles line up with them.
 * @param {Scene} scene
 */
export function settingsKey(scene) {
  const { start, goal, obstacles, ...rest } = scene;
  const holed = obstacles.flatMap((o, i) => (Array.isArray(o) ? [] : [[i, o]]));
  return JSON.stringify(holed.length ? { ...rest, holed, count: obstacles.length } : rest);
}

/** What the engine's map frame depends on (its pixel ↔ metre transform). @param {Scene} scene */
function frameKeyOf(scene) {
  const s = /** @type {any} */ (scene);
  return JSON.stringify([s.frame ?? null, s.scale_m_per_px ?? null, s.height]);
}

/**
 * @typedef {{message: string, field: string|null, reason: string|null}} EngineError
 *   an engine error as data: the message, the field it names (`vehicle.tread_m`, `k`,
 *   `map.yaml: resolution`; null when it names none) and what is wrong with that field
 *   without its name (src/wasm/mod.rs `js_error`, Rust `Error::field` / `Error::reason`)
 */

/** Plain-words message of anything thrown (the engine throws Errors carrying its message). */
export function messageOf(/** @type {unknown} */ e) {
  // A Rust panic reaches JS as "unreachable"; the panic hook kept its message.
  const panic = panicOf(e);
  if (panic) return `the engine stopped on an internal error: ${panic}`;
  if (e instanceof Error) return e.message;
  return String(e);
}

/**
 * The message of the engine panic `e` is, or null when `e` is not one (a panic aborts the
 * call and leaves that engine unusable: the caller makes a new one).
 * @param {unknown} e
 */
export function panicOf(e) {
  if (!(e instanceof WebAssembly.RuntimeError)) return null;
  const message = last_panic() ?? e.message;
  if (!seenPanics.has(e)) {
    seenPanics.add(e);
    for (const cb of panicHooks) cb(message);
  }
  return message;
}

/** Panics already reported to the hooks (one error may be read more than once). @type {WeakSet<object>} */
const seenPanics = new WeakSet();
/** @type {((message: string) => void)[]} */
const panicHooks = [];

/**
 * Call `cb(message)` once for every engine panic this realm sees (through messageOf,
 * errorOf or panicOf): the owner of the panicked engine makes a new one with its map.
 * @param {(message: string) => void} cb
 */
export function onPanic(cb) {
  panicHooks.push(cb);
}

/** Make the engine panic with `message` (the tests' way to check a panic surfaces). @param {string} message */
export function debugPanic(message) {
  debug_panic(message);
}

/**
 * What the engine says about `e`, as data (the field from the thrown Error's `field`, never
 * parsed from the text); anything else thrown has no field.
 * @param {unknown} e @returns {EngineError}
 */
export function errorOf(e) {
  const o = /** @type {{field?: unknown, reason?: unknown}} */ (e instanceof Error ? e : {});
  return {
    message: messageOf(e),
    field: typeof o.field === 'string' ? o.field : null,
    reason: typeof o.reason === 'string' ? o.reason : null,
  };
}

export class EngineApi {
  /** @param {Engine} engine */
  constructor(engine) {
    this.engine = engine;
    /** @type {string|null} */ this.key = null;
    /** The engine holds a map its importer made whose key the page has not told yet (`adopt`). */
    this.unkeyed = false;
    /** @type {Scene|null} */ this.scene = null;
    /** frameKeyOf the scene the engine holds (to_map needs only its frame). @type {string|null} */
    this.frameKey = null;
    /**
     * Changes to the engine's scene and plan (`plan`) and to its detection (`detect`), by
     * this wrapper or a view: a view whose last state was changed since plays it again.
     */
    this.slots = { plan: 0, detect: 0 };
  }

  /**
   * The Engine as one use sees it (the Learn panel's vision views), all on this one Engine: a view records the calls that set its scene,
   * plan or detection and, when another use changed them since, plays them again before it
   * reads. `replay` stands in for the recorded calls (the app map's mirror: it plans the
   * app's current map when stale); `refuse()` gives the message with which a plan or a
   * detection is refused here (a map too big to plan on the page), else null.
   * @param {{replay?: {stale: () => boolean, run: () => void}, refuse?: () => string|null}} [how]
   * @returns {Engine}
   */
  view(how = {}) {
    const api = this;
    /** @type {Record<'plan'|'detect', [string, unknown[]][]>} */
    const calls = { plan: [], detect: [] };
    const mine = { plan: -1, detect: -1 };
    /** @param {'plan'|'detect'} slot @param {string} name @param {unknown[]} args */
    const change = (slot, name, args) => {
      const e = /** @type {any} */ (api.engine);
      if (name === 'plan') e.set_full_graph(true); // the teaching views read the whole graph
      const r = e[name](...args);
      if (name === 'plan') engines.plans++;
      api.slots[slot]++;
      mine[slot] = api.slots[slot];
      // The wrapper's settings key and frame no longer describe what the Engine holds.
      if (slot === 'plan') api.key = api.frameKey = null;
      return r;
    };
    const refuse = () => {
      const why = how.refuse?.();
      if (why) throw new Error(why);
    };
    const catchUp = () => {
      refuse();
      if (how.replay && (how.replay.stale() || mine.plan !== api.slots.plan)) {
        how.replay.run();
        mine.plan = api.slots.plan;
      }
      for (const slot of /** @type {const} */ (['plan', 'detect'])) {
        if (mine[slot] === api.slots[slot] || !calls[slot].length) continue;
        for (const [name, args] of calls[slot]) change(slot, name, args);
      }
    };
    return /** @type {Engine} */ (
      new Proxy(/** @type {object} */ (api.engine), {
        has: (_, prop) => prop in api.engine,
        get(_, prop) {
          const v = Reflect.get(api.engine, prop, api.engine);
          if (typeof v !== 'function' || prop === 'constructor') return v;
          if (prop === 'free') return () => {}; // the Engine is the app's, not this use's
          const name = String(prop);
          const slot = name === 'detect' ? 'detect' : VIEW_PLAN_CALLS.has(name) ? 'plan' : null;
          return (/** @type {unknown[]} */ ...args) => {
            if (!slot) {
              catchUp();
              return Reflect.apply(Reflect.get(api.engine, prop), api.engine, args);
            }
            // A new scene or detection starts the record again.
            if (name === 'plan' || name === 'detect') refuse();
            if (name === 'set_scene' || slot === 'detect') calls[slot] = [];
            calls[slot].push([name, args]);
            return change(slot, name, args);
          };
        },
      })
    );
  }

  /**
   * After a panic (which leaves an Engine unusable): a new Engine, given the scene the old
   * one held. False when even that fails (the caller's fallback is a page reload).
   */
  revive() {
    const old = this.engine;
    this.engine = newEngine();
    try {
      old.free();
    } catch {
      // A panicked Engine may refuse even that; the new one does not depend on it.
    }
    this.key = null;
    this.slots.plan++;
    this.slots.detect++;
    if (!this.scene) return true;
    try {
      this.update(this.scene);
      return true;
    } catch (e) {
      return !panicOf(e); // an ordinary refusal is the scene's, and a plan will say it
    }
  }

  /** R_min and L_min in metres for a vehicle. @param {Vehicle} v @returns {number[]} */
  vehicleLimits(v) {
    return Array.from(
      vehicle_limits(v.wheelbase_m, v.tread_m, v.max_steer_deg, v.length_m, v.width_m, v.turn_angle_deg),
    );
  }

  /** The margin the planner uses for a scene, in pixels. @param {Scene} scene */
  marginOf(scene) {
    if (typeof scene.margin === 'number') return scene.margin;
    const scale = scene.scale_m_per_px ?? 0;
    if (scene.vehicle && scale > 0) return this.vehicleLimits(scene.vehicle)[1] / scale;
    return 0;
  }

  /**
   * Hand the engine a scene: settings through set_scene only when they changed, geometry
   * through set_geometry (flat arrays, `flat` when the caller has them) otherwise. Throws
   * the engine's Error on bad input.
   * @param {Scene} scene @param {FlatGeometry} [flat]
   */
  update(scene, flat) {
    this.scene = scene;
    this.unkeyed = false;
    const key = settingsKey(scene);
    if (key !== this.key) {
      // A refused scene leaves no key: the next update sends the settings again.
      this.key = null;
      this.engine.set_scene(JSON.stringify(scene));
      this.key = key;
    } else {
      const g = flat ?? flatGeometry(scene);
      this.engine.set_geometry(g.startGoal, g.xy, g.offsets);
    }
    this.frameKey = frameKeyOf(scene);
    this.slots.plan++;
  }

  /**
   * Take the map its importer just made and kept (Rust `Engine::open_*`, with the ends it was
   * given or chose) as the one the engine holds, nothing sent again and no JSON read here: the page
   * parses the scene (planner.js `open`), so its settingsKey is the page's to tell
   * (`takeKey`). Until then a map sent without its settings is refused as lost.
   */
  adopt() {
    this.scene = null;
    this.key = null;
    this.unkeyed = true;
    this.frameKey = null;
    this.slots.plan++;
  }

  /**
   * The settingsKey of the map `adopt` took, as the page made its scene from the JSON the
   * importer wrote (the band an explicit 0 without a vehicle, which plans as the importer's
   * absent one); only right after an adopt, before any other map.
   * @param {string} key
   */
  takeKey(key) {
    if (this.unkeyed) this.key = key;
    this.unkeyed = false;
  }

  /**
   * update() as the planning worker receives a map: flat geometry, and the scene only
   * when its settings (`key`, settingsKey) changed since the last one it was sent.
   * @param {string} key @param {Scene|null} scene @param {FlatGeometry} flat
   */
  updateFlat(key, scene, flat) {
    if (scene) return this.update(scene, flat);
    if (key !== this.key) throw new Error('the planning worker lost the map; edit it again');
    this.engine.set_geometry(flat.startGoal, flat.xy, flat.offsets);
    this.slots.plan++;
  }

  /**
   * Only the start and the goal of the map the engine holds moved (`startGoal`: sx, sy, gx,
   * gy), as the planning worker receives a drag of an end: nothing else is read or copied,
   * and the next plan reuses the obstacles (Rust `Engine::set_ends`).
   * @param {string} key the settingsKey of the map it holds @param {Float64Array} startGoal
   */
  updateEnds(key, startGoal) {
    if (key !== this.key) throw new Error('the planning worker lost the map; edit it again');
    this.engine.set_ends(startGoal);
    this.slots.plan++;
  }

  /** The work the last plan left for later (Rust `Planner::finish_passes`), for idle time: plans are the same with or without it. */
  finishPasses() {
    this.engine.finish_passes();
  }

  /**
   * Plan the last scene given to update() and read what the view draws.
   * `graph: false` answers the query alone (A* over the graph expanded on demand; `visible`
   * then holds the expanded nodes' edges); the default builds the whole graph. `edges: false`
   * leaves `visible` empty (no layer draws it: a big map's query edges are most of what a
   * drag frame copies). `obstacles: false` leaves `obstacles`, `reshaped` and `inflated`
   * empty: they are the last plan's (only the ends moved since), which the caller holds.
   * @param {{forbidden?:boolean, maxForbiddenNodes?:number, graph?:boolean, edges?:boolean, obstacles?:boolean}} [opts]
   * @returns {PlanView}
   */
  plan(opts = {}) {
    const max = opts.maxForbiddenNodes ?? 400;
    const e = this.engine;
    e.set_full_graph(opts.graph ?? true);
    e.plan();
    const reachable = e.reachable();
    const read = opts.obstacles !== false;
    const none = () => ({ xy: new Float64Array(0), offsets: new Uint32Array(0) });
    return {
      reachable,
      reason: reachable ? undefined : (e.reason() ?? 'no path'),
      length: reachable ? e.length() : NaN,
      margin: e.margin(),
      obstacles: read ? { xy: e.obstacle_points(), offsets: e.obstacle_offsets() } : none(),
      reshaped: read ? e.reshaped_obstacles() : new Uint8Array(0),
      inflated: read
        ? { xy: e.inflated_points(), offsets: e.inflated_offsets(), holeOf: e.inflated_hole_of() }
        : { ...none(), holeOf: new Uint32Array(0) },
      nodes: e.nodes(),
      visible: opts.edges === false ? new Uint32Array(0) : e.visible_edges(),
      // Between the corners (turning points) and the ends, not the band's extra vertices.
      forbidden: opts.forbidden ? e.forbidden_corner_edges(max) : null,
      path: e.path_points(),
      // Where the search began and ended when a map's simplified wall covered an end
      // (Rust Plan::nudged): sx, sy, gx, gy, NaN for an end planned from where it is.
      nudged: e.nudged_ends(),
      pathNodes: e.path_nodes(),
      smoothed: smoothedOrNull(e.smoothed_path_points()),
      timings: Array.from(e.plan_timings()),
      // How the visibility graph was made: 'full', 'unchanged', 'new base' or 'reused'.
      build: e.visibility_build(),
      // How the query graph was made: 'none' (full graph), 'new', 'reused' (ends moved) or 'edited'.
      query: e.query_build(),
      // Which graph `visible` is: 'full', or 'query' (the edges of the nodes the search expanded).
      graph: e.graph_mode(),
      // Why there is no path, as data (the blocking obstacle or closed door): src/why.rs.
      why: reachable ? null : JSON.parse(e.why_json()),
    };
  }

  /**
   * "Paper vs exact" on the map this engine holds (Rust `teach::compare::Comparison`): both
   * tests' plans, made here (the planning worker's engine), for the Learn panel to draw.
   * @returns {import('./types.gen.js').Comparison|null}
   */
  comparison() {
    return JSON.parse(this.engine.comparison_json());
  }

  /**
   * A lesson on the map this engine holds (Rust `teach::lesson::Lesson`: the whole graph
   * and the search's steps up to `LESSON_MAX_NODES`), for the planning worker to answer the
   * Learn panel's step-through, forbidden segments and stage views; `search` '' for the
   * scene's own. The caller frees it when the map changes.
   * @param {''|'modified'|'dijkstra'} search
   */
  lesson(search) {
    return this.engine.lesson(search);
  }

  /** Dark polygons on white as RGBA. @param {Float64Array} xy @param {Uint32Array} offsets @param {number} w @param {number} h */
  renderPolygons(xy, offsets, w, h, antialias = true) {
    return render_polygons_rgba(xy, offsets, w, h, antialias);
  }

  /**
   * Run the vision stages (in the worker) and copy out every stage's arrays.
   * @param {Uint8Array} rgba @param {number} w @param {number} h @param {DetectOptionsJson} options
   * @returns {DetectResult}
   */
  detect(rgba, w, h, options) {
    const e = this.engine;
    e.detect(rgba, w, h, JSON.stringify(options));
    this.slots.detect++;
    return {
      width: e.image_width(),
      height: e.image_height(),
      threshold: e.threshold(),
      histogram: e.histogram(),
      gray: e.gray(),
      binary: e.binary(),
      edges: e.edges(),
      boundaryPoints: e.boundary_points(),
      boundaryOffsets: e.boundary_offsets(),
      cornerIndices: e.corner_indices(),
      cornerOffsets: e.corner_offsets(),
      turningPoints: e.turning_points(),
      turningOffsets: e.turning_point_offsets(),
      timings: Array.from(e.detect_timings()),
      tc: e.tc(),
    };
  }

  /**
   * The scene of the picture just detected, as the engine read it (a map: rooms as holes,
   * ends on free floor; a photo: the turning points), and why it read it so.
   * @param {DetectOptionsJson} options @returns {import('./types.js').PictureScene}
   */
  pictureScene(options) {
    return JSON.parse(this.engine.picture_scene(JSON.stringify(options)));
  }

  /**
   * An SVG drawing as its scene and the engine's note saying how its shapes were read
   * (“Read: 2 filled shapes, 3 strokes as walls…”); throws naming the element.
   * @param {string} svg @returns {{scene: Scene, note: string}}
   */
  importSvgNoted(svg) {
    return JSON.parse(this.engine.import_svg_noted(svg));
  }

  /**
   * Open a map file with the engine's importer (a Moving AI grid's text, a ROS map's PGM
   * bytes or picture pixels with the YAML's text, '' for none: planner.js `OpenRequest`),
   * which keeps the scene it made, checked as set_scene checks one; returns that scene's
   * JSON (version 2 or 3: rooms as holes, the YAML's scale and frame), not parsed here (the
   * planning worker posts the text; the page parses it once). The request's `ends`, when
   * given, are the scene's (the importer then does not choose its own: most of a big map's
   * open). Throws the engine's message; the engine then keeps the map it had.
   * @param {import('./planner.js').OpenRequest} m @returns {string}
   */
  openMap(m) {
    const options = JSON.stringify(m.options);
    const e = this.engine;
    const ends = new Float64Array(m.ends ? [...m.ends.start, ...m.ends.goal] : []); // empty: chosen
    if (m.kind === 'movingai') {
      if (typeof m.text !== 'string') throw new Error('a Moving AI map is opened from its text (read its file first)');
      return e.open_movingai(m.text, 0, options, ends); // cells of the default size
    }
    if (m.kind === 'pgm') return e.open_pgm(m.bytes, m.yaml, options, ends);
    return e.open_picture_map(m.rgba, m.width, m.height, m.yaml, options, ends);
  }

  /** The PGM a map YAML names (its `image`); throws the engine's message. @param {string} yaml */
  yamlImage(yaml) {
    return Engine.yaml_image(yaml);
  }

  /**
   * Pixel point → map point in metres through the scene's map frame (a ROS map's: origin,
   * yaw, resolution), or null when the scene has none (a picture with only a scale keeps
   * its read-outs in pixels). Only the settings need to be current (the frame is one).
   * @param {Scene} scene @param {number} x @param {number} y @returns {number[]|null}
   */
  toMap(scene, x, y) {
    if (!scene.frame) return null; // metres for maps with a frame, not every scaled picture
    if (frameKeyOf(scene) !== this.frameKey) this.update(scene);
    const m = this.engine.to_map(x, y);
    return m.length === 2 ? [m[0], m[1]] : null;
  }

  /** Metres per pixel of the scene's map frame, or null without one. @param {Scene} scene */
  metresPerPixel(scene) {
    if (!scene.frame) return null;
    if (frameKeyOf(scene) !== this.frameKey) this.update(scene);
    const f = this.engine.map_frame();
    return f.length === 5 ? f[3] : null;
  }

  /**
   * The scene's path as waypoints in metres with headings (CSV, or YAML poses), planned
   * here on the current map; '' without a frame or a path.
   * @param {Scene} scene @param {boolean} yaml
   */
  waypoints(scene, yaml) {
    this.update(scene);
    this.engine.set_full_graph(false);
    this.engine.plan();
    this.slots.plan++;
    return this.engine.waypoints(yaml);
  }

  /**
   * Throw the share encoder's message when `scene` has more obstacles or vertices than a
   * link carries (the count limits alone: no JSON written, so a big map costs a loop).
   * @param {Scene} scene
   */
  checkLinkCounts(scene) {
    checkLinkCounts(Uint32Array.from(scene.obstacles, (o) => ringsOf(o).reduce((n, r) => n + r.length, 0)));
  }

  /** The share code (`v1.…`) of a scene and UI JSON; throws the engine's message. */
  encodeLink(/** @type {string} */ sceneJson, /** @type {string} */ uiJson) {
    return encode_link(sceneJson, uiJson);
  }

  /** `{"scene":…,"ui":…}` JSON of a link hash; throws the engine's message. */
  decodeLink(/** @type {string} */ hash) {
    return decode_link(hash);
  }
}

/** The smoothed path, or null when the engine has none (smoothing off: an empty array). @param {Float64Array} xy */
function smoothedOrNull(xy) {
  return xy.length ? xy : null;
}

/** Scene obstacle `index` (0-based) as every message names it: "obstacle 1" (Rust `scene::units::obstacle_name`). @param {number} index */
export function obstacleName(index) {
  return obstacle_name(index);
}

/** The last Measure made and the unit fields it was made from (one scene's unit at a time). */
let measured = { key: '', measure: /** @type {Measure|null} */ (null) };

/**
 * The engine's formatter of lengths and places in a scene's own unit (Rust
 * `scene::units::Units`: cells, metres in a map frame, px), from the scene's `units`,
 * `px_per_unit` and `frame`; the page never derives a unit itself. Needs the module loaded.
 * @param {{units?: string, px_per_unit?: number, frame?: unknown} | null | undefined} scene
 * @returns {Measure}
 */
export function measureOf(scene) {
  const key = JSON.stringify({ units: scene?.units, px_per_unit: scene?.px_per_unit, frame: scene?.frame ?? null });
  if (key === measured.key && measured.measure) return measured.measure;
  measured.measure?.free();
  let m;
  try {
    m = new Measure(key);
  } catch {
    m = new Measure('{}'); // (scenes are validated before they get here: px, not a throw)
  }
  measured = { key, measure: m };
  return m;
}

/** Detection defaults and ranges, from the engine (`DetectOptions`). @returns {DetectLimits} */
export function detectionLimits() {
  return JSON.parse(detectLimits());
}

/** The layers a new map shows, from the engine (`Layers::default`). @returns {Layers} */
export function startingLayers() {
  return JSON.parse(defaultLayers());
}

/** A scene's nodes as the engine counts them for teaching: its corners, the start and the goal. @param {Scene} scene */
export function nodesOf(scene) {
  let n = 2;
  for (const o of scene.obstacles) n += outerRing(o).length;
  return n;
}

/** Engine calls a view records as setting its scene and plan (the rest read). */
const VIEW_PLAN_CALLS = new Set(['set_scene', 'set_geometry', 'set_ends', 'set_full_graph', 'plan']);

/**
 * Engines made in this realm (page or worker), those not freed, and plans made through
 * views (none on the page: the Learn panel's plans are the planning worker's); the browser
 * tests read it.
 */
export const engines = { made: 0, live: 0, plans: 0 };

/** A new raw Engine (the one way this realm makes one, so `engines` counts them all). */
export function newEngine() {
  const e = new Engine();
  engines.made++;
  engines.live++;
  const free = e.free.bind(e);
  e.free = () => {
    engines.live--;
    free();
  };
  return e;
}

/** Load the wasm module and make an engine handle. */
export async function loadEngine() {
  await init();
  return new EngineApi(newEngine());
}
