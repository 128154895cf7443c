// @ts-check
// A snapshot of one plan read from an engine: nodes, the graph, the obstacles the path must
// avoid, which obstacle vertex each node is (the engine's numbering), the path. Every
// teaching view reads plans through this, so the engine is asked once per re-plan.
import { call, has, nums, points, pairs, polygons, parseJSON, unlessPanic } from './wasm.js';

/** @typedef {import('./wasm.js').Engine} Engine */
/** @typedef {import('../types.js').Scene} Scene */
/** @typedef {[number, number]} Pt */
/**
 * The engine's answers (src/teach.rs, serialised as is; 0-based nodes, scene coordinates).
 * @typedef {{point: Pt, edge: number|null, edge_nodes: [number, number]|null, normal: Pt|null, offset: number|null}} Crossing
 * @typedef {{obstacle: number, name: string, merged: boolean, convex: boolean, vertices: number,
 *   entry: Crossing, exit: Crossing, inside: Pt}} ExactWhy
 * @typedef {{forbidden: boolean, detection_point: Pt|null, obstacle: number|null, samples: Pt[], unsampled: boolean}} PaperWhy
 * @typedef {{a: number, b: number, length: number, visible: boolean, in_graph: boolean, blocked_end: number|null,
 *   exact: ExactWhy|null, paper: PaperWhy}} Explanation
 */
/**
 * @typedef {{
 *   nodes: Pt[], visible: [number, number][], obstacles: Pt[][], obstacleNodes: number[][],
 *   path: number[], length: number|null, labels: unknown[]|null, engine: Engine
 * }} PlanView
 */

/**
 * Read the engine's current plan.
 * @param {Engine} engine
 * @returns {PlanView}
 */
export function readPlan(engine) {
  const nodes = points(nums(call(engine, 'nodes')));
  const visible = pairs(nums(call(engine, 'visible_edges')));
  const obstacles = polygons(nums(call(engine, 'inflated_points')), nums(call(engine, 'inflated_offsets')));
  /** @type {number[][]} */
  const obstacleNodes = obstacles.map(() => []);
  pairs(nums(call(engine, 'node_obstacles'))).forEach(([pi, vi], node) => {
    if (pi >= 0 && obstacleNodes[pi]) obstacleNodes[pi][vi] = node;
  });
  const path = nums(call(engine, 'path_nodes'));
  const len = call(engine, 'length');
  const labels = parseJSON(call(engine, 'labels_json'));
  return {
    nodes,
    visible,
    obstacles,
    obstacleNodes,
    path,
    length: typeof len === 'number' && Number.isFinite(len) && path.length > 0 ? len : null,
    labels: Array.isArray(labels) ? labels : null,
    engine,
  };
}

/**
 * Plan a scene JSON on a teaching engine with some fields overridden.
 * @param {Engine|null} engine
 * @param {Scene|null} scene parsed scene object
 * @param {Partial<Scene>} overrides
 * @returns {PlanView|null}
 */
export function planWith(engine, scene, overrides) {
  if (!engine || !scene || !has(engine, 'set_scene')) return null;
  const text = JSON.stringify({ ...scene, ...overrides });
  try {
    engine.set_scene(text);
    engine.plan(); // the engine records its trace on maps small enough to step through
  } catch (e) {
    unlessPanic(e);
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
 * @param {() => unknown} getScene
 * @returns {Scene|null}
 */
export function sceneObject(getScene) {
  let s;
  try {
    s = getScene();
  } catch {
    return null;
  }
  if (typeof s === 'string') return parseJSON(s) ?? null;
  return s && typeof s === 'object' ? /** @type {Scene} */ (s) : null;
}
