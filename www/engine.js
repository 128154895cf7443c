// @ts-check
// The only module that imports the wasm package. It wraps the Engine behind a small API
// the page and the worker use: settings through set_scene, geometry through set_geometry
// (flat typed arrays), and the plan's arrays read back for drawing.
import init, * as wasm from '../pkg/turnpath.js';

/**
 * @typedef {{xy: Float64Array, offsets: Uint32Array}} Polys
 * @typedef {{reachable:boolean, reason:string|undefined, length:number, margin:number,
 *   obstacles:Polys, inflated:Polys, nodes:Float64Array, visible:Uint32Array, forbidden:Uint32Array|null,
 *   path:Float64Array, pathNodes:Uint32Array, smoothed:Float64Array|null, timings:number[],
 *   build:string}} PlanView
 */

/** @type {any} */
const W = wasm;

/** Flat arrays of a scene's geometry. @param {any} scene */
export function flatGeometry(scene) {
  const obstacles = /** @type {number[][][]} */ (scene.obstacles);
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

/** The scene fields that are settings rather than geometry. @param {any} scene */
function settingsKey(scene) {
  const { start, goal, obstacles, ...rest } = scene;
  return JSON.stringify(rest);
}

/** Plain-words message of anything thrown (wasm throws Error objects with the engine's text). */
export function messageOf(/** @type {unknown} */ e) {
  // A Rust panic reaches JS as "unreachable"; the panic hook kept its message.
  if (e instanceof WebAssembly.RuntimeError && typeof W.last_panic === 'function') {
    const panic = W.last_panic();
    if (panic) return `the engine stopped on an internal error: ${panic}. Reload the page to go on.`;
  }
  if (e instanceof Error) return e.message;
  return String(e);
}

export class EngineApi {
  /** @param {any} engine */
  constructor(engine) {
    this.engine = engine;
    const has = (/** @type {string} */ m) => typeof engine[m] === 'function';
    this.native = {
      planner: has('set_geometry') && has('plan') && has('set_scene') && has('path_points'),
      detect: has('detect') && has('turning_points'),
      render: typeof W.render_polygons_rgba === 'function',
      limits: typeof W.vehicle_limits === 'function',
      labels: has('labels_json'),
      trace: has('search_trace_json'),
      explain: has('explain_segment_json'),
    };
    /** Entry points this build lacks (reported at boot). @type {string[]} */
    this.missing = Object.entries(this.native).filter(([, v]) => !v).map(([k]) => k);
    /** @type {string|null} */ this.key = null;
    /** @type {any} */ this.scene = null;
  }

  /** R_min and L_min in metres for a vehicle. @param {any} v @returns {number[]} */
  vehicleLimits(v) {
    const args = [v.wheelbase_m, v.tread_m, v.max_steer_deg, v.length_m, v.width_m, v.turn_angle_deg];
    return Array.from(W.vehicle_limits(...args));
  }

  /** The margin the planner uses for a scene, in pixels. @param {any} scene */
  marginOf(scene) {
    if (typeof scene.margin === 'number') return scene.margin;
    if (scene.vehicle && scene.scale_m_per_px > 0) return this.vehicleLimits(scene.vehicle)[1] / scene.scale_m_per_px;
    return 0;
  }

  /**
   * Hand the engine a scene: settings through set_scene only when they changed, geometry
   * through set_geometry (flat arrays) otherwise. Throws the engine's Error on bad input.
   * @param {any} scene
   */
  update(scene) {
    this.scene = scene;
    const key = settingsKey(scene);
    if (key !== this.key) {
      this.engine.set_scene(JSON.stringify(scene));
      this.key = key;
    } else {
      const g = flatGeometry(scene);
      this.engine.set_geometry(g.startGoal, g.xy, g.offsets);
    }
  }

  /**
   * Plan the last scene given to update() and read what the view draws.
   * @param {{forbidden?:boolean, maxForbiddenNodes?:number}} [opts]
   * @returns {PlanView}
   */
  plan(opts = {}) {
    const max = opts.maxForbiddenNodes ?? 400;
    const e = this.engine;
    e.plan();
    const reachable = !!e.reachable();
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
      smoothed: this.scene?.smooth && typeof e.smoothed_path_points === 'function' ? e.smoothed_path_points() : null,
      timings: Array.from(e.plan_timings()),
      // How the visibility graph was made: 'full', 'unchanged', 'new base' or 'reused'.
      build: e.visibility_build(),
    };
  }

  /** Dark polygons on white as RGBA. @param {Float64Array} xy @param {Uint32Array} offsets @param {number} w @param {number} h */
  renderPolygons(xy, offsets, w, h, antialias = true) {
    return W.render_polygons_rgba(xy, offsets, w, h, antialias);
  }

  /**
   * Run the vision stages (in the worker) and copy out every stage's arrays.
   * @param {Uint8Array} rgba @param {number} w @param {number} h @param {object} options
   */
  detect(rgba, w, h, options) {
    if (!this.native.detect) throw new Error('This build of the engine cannot detect obstacles in images.');
    const e = this.engine;
    e.detect(rgba, w, h, JSON.stringify(options));
    return {
      width: e.image_width(), height: e.image_height(), threshold: e.threshold(),
      histogram: e.histogram(), gray: e.gray(), binary: e.binary(), edges: e.edges(),
      boundaryPoints: e.boundary_points(), boundaryOffsets: e.boundary_offsets(),
      cornerIndices: e.corner_indices(), cornerOffsets: e.corner_offsets(),
      turningPoints: e.turning_points(), turningOffsets: e.turning_point_offsets(),
      timings: Array.from(e.detect_timings()),
      tc: typeof e.tc === 'function' ? e.tc() : NaN,
    };
  }

  /** An SVG drawing as a scene object (obstacles, start, goal); throws naming the element. @param {string} svg */
  importSvg(svg) {
    return JSON.parse(this.engine.import_svg(svg));
  }

  /** Share-link codec (used by share.js). */
  encodeLink(/** @type {string} */ sceneJson, /** @type {string} */ uiJson) {
    return W.encode_link(sceneJson, uiJson);
  }
  decodeLink(/** @type {string} */ hash) {
    return W.decode_link(hash);
  }
}

/** Load the wasm module and make an engine handle. */
export async function loadEngine() {
  await init();
  return new EngineApi(new W.Engine());
}
