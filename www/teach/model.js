// @ts-check
// A snapshot of one plan read from an engine: nodes, the graph, the obstacles the path must
// avoid, the path. Every teaching view reads plans through this, so the engine is asked
// once per re-plan and a missing accessor degrades to "nothing to show" instead of an error.
import { call, has, nums, points, pairs, polygons, parseJSON } from './wasm.js';

/** @typedef {[number, number]} Pt */
/**
 * @typedef {{
 *   nodes: Pt[], visible: [number, number][], obstacles: Pt[][], obstacleNodes: number[][],
 *   path: number[], length: number|null, labels: any[]|null, engine: any
 * }} PlanView
 */

/**
 * Read the engine's current plan.
 * @param {any} engine
 * @returns {PlanView}
 */
export function readPlan(engine) {
  const nodes = points(nums(call(engine, 'nodes')));
  const visible = pairs(nums(call(engine, 'visible_edges')));
  const obstacles = polygons(nums(call(engine, 'inflated_points')), nums(call(engine, 'inflated_offsets')));
  const path = nums(call(engine, 'path_nodes'));
  const len = call(engine, 'length');
  const labels = parseJSON(call(engine, 'labels_json'));
  return {
    nodes,
    visible,
    obstacles,
    obstacleNodes: obstacles.map((poly) => poly.map((p) => nodeAt(nodes, p))),
    path,
    length: typeof len === 'number' && Number.isFinite(len) && path.length > 0 ? len : null,
    labels: Array.isArray(labels) ? labels : null,
    engine,
  };
}

/** The node index at point p (within 1e-6), or -1. @param {Pt[]} nodes @param {Pt} p */
function nodeAt(nodes, p) {
  for (let i = 1; i + 1 < nodes.length; i++) {
    if (Math.abs(nodes[i][0] - p[0]) < 1e-6 && Math.abs(nodes[i][1] - p[1]) < 1e-6) return i;
  }
  return -1;
}

/**
 * Plan a scene JSON on a teaching engine with some fields overridden; with `trace` the
 * engine records its search's steps (when it can).
 * @param {any} engine
 * @param {any} scene parsed scene object
 * @param {Record<string, any>} overrides
 * @param {boolean} [trace]
 * @returns {PlanView|null}
 */
export function planWith(engine, scene, overrides, trace = false) {
  if (!engine || !scene || !has(engine, 'set_scene')) return null;
  const text = JSON.stringify({ ...scene, ...overrides });
  try {
    engine.set_scene(text);
    if (trace && has(engine, 'set_trace')) engine.set_trace(true);
    if (trace && has(engine, 'plan_traced')) engine.plan_traced();
    else if (has(engine, 'plan')) engine.plan();
  } catch {
    return null;
  }
  return readPlan(engine);
}

/** A key for an unordered pair. @param {number} a @param {number} b */
export function pairKey(a, b) {
  return a < b ? `${a},${b}` : `${b},${a}`;
}

/**
 * The scene as a parsed object, from a getter returning JSON text or an object.
 * @param {() => any} getScene
 * @returns {any}
 */
export function sceneObject(getScene) {
  let s;
  try {
    s = getScene();
  } catch {
    return null;
  }
  if (typeof s === 'string') return parseJSON(s) ?? null;
  return s && typeof s === 'object' ? s : null;
}
