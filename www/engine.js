// @ts-check
// The only module that imports the wasm package. It wraps the Engine behind a small API
// the page and the worker use: settings through set_scene, geometry through set_geometry
// (flat typed arrays), and the plan's arrays read back for drawing. The types are the
// generated pkg/turnpath.d.ts's.
import init, {
  Engine,
  decode_link,
  defaultLayers,
  detectLimits,
  encode_link,
  last_panic,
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
 *   obstacles:'dark'|'light'}} DetectOptionsJson  the engine's detection options JSON
 */

/** Flat arrays of a scene's geometry. @param {Scene} scene */
export function flatGeometry(scene) {
  const obstacles = scene.obstacles;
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

/** The scene fields that are settings rather than geometry. @param {Scene} scene */
function settingsKey(scene) {
  const { start, goal, obstacles, ...rest } = scene;
  return JSON.stringify(rest);
}

/** Plain-words message of anything thrown (wasm throws Error objects with the engine's text). */
export function messageOf(/** @type {unknown} */ e) {
  // A Rust panic reaches JS as "unreachable"; the panic hook kept its message.
  if (e instanceof WebAssembly.RuntimeError) {
    const panic = last_panic();
    if (panic) return `the engine stopped on an internal error: ${panic}. Reload the page to go on.`;
  }
  if (e instanceof Error) return e.message;
  return String(e);
}

export class EngineApi {
  /** @param {Engine} engine */
  constructor(engine) {
    this.engine = engine;
    /** @type {string|null} */ this.key = null;
    /** @type {Scene|null} */ this.scene = null;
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
   * through set_geometry (flat arrays) otherwise. Throws the engine's Error on bad input.
   * @param {Scene} scene
   */
  update(scene) {
    this.scene = scene;
    const key = settingsKey(scene);
    if (key !== this.key) {
      // A refused scene leaves no key: the next update sends the settings again.
      this.key = null;
      this.engine.set_scene(JSON.stringify(scene));
      this.key = key;
    } else {
      const g = flatGeometry(scene);
      this.engine.set_geometry(g.startGoal, g.xy, g.offsets);
    }
  }

  /**
   * Plan the last scene given to update() and read what the view draws.
   * `graph: false` answers the query alone (A* over the graph expanded on demand; `visible`
   * then holds the expanded nodes' edges); the default builds the whole graph.
   * @param {{forbidden?:boolean, maxForbiddenNodes?:number, graph?:boolean}} [opts]
   * @returns {PlanView}
   */
  plan(opts = {}) {
    const max = opts.maxForbiddenNodes ?? 400;
    const e = this.engine;
    e.set_full_graph(opts.graph ?? true);
    e.plan();
    const reachable = e.reachable();
    return {
      reachable,
      reason: reachable ? undefined : (e.reason() ?? 'no path'),
      length: reachable ? e.length() : NaN,
      margin: e.margin(),
      obstacles: { xy: e.obstacle_points(), offsets: e.obstacle_offsets() },
      inflated: { xy: e.inflated_points(), offsets: e.inflated_offsets() },
      nodes: e.nodes(),
      visible: e.visible_edges(),
      forbidden: opts.forbidden ? e.forbidden_edges(max) : null,
      path: e.path_points(),
      pathNodes: e.path_nodes(),
      smoothed: this.scene?.smooth ? e.smoothed_path_points() : null,
      timings: Array.from(e.plan_timings()),
      // How the visibility graph was made: 'full', 'unchanged', 'new base' or 'reused'.
      build: e.visibility_build(),
      // Which graph `visible` is: 'full', or 'query' (the edges of the nodes the search expanded).
      graph: e.graph_mode(),
    };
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

  /** An SVG drawing as a scene object (obstacles, start, goal); throws naming the element. @param {string} svg */
  importSvg(svg) {
    return JSON.parse(this.engine.import_svg(svg));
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

/** Detection defaults and ranges, from the engine (`DetectOptions`). @returns {DetectLimits} */
export function detectionLimits() {
  return JSON.parse(detectLimits());
}

/** The layers a new map shows, from the engine (`Layers::default`). @returns {Layers} */
export function startingLayers() {
  return JSON.parse(defaultLayers());
}

/** Load the wasm module and make an engine handle. */
export async function loadEngine() {
  await init();
  return new EngineApi(new Engine());
}
