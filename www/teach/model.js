// @ts-check
// The lesson on the app's map, as the planning worker answers it (Rust `teach::lesson`,
// worker.js `teach`): its plan (nodes, the whole graph, the banded obstacles, the path,
// the search's steps) read once per map and search, and the questions the sections ask
// about it (why a segment is forbidden, what a node sees). Nothing is planned on the page.
import { parseJSON } from './wasm.js';

/** @typedef {import('../types.js').Scene} Scene */
/** @typedef {[number, number]} Pt */
/** @typedef {import('../types.gen.js').LessonView} LessonView */
/** @typedef {import('../types.gen.js').Sight} Sight */
/**
 * The engine's answers (src/teach/mod.rs, serialised as is; 0-based nodes, scene coordinates).
 * @typedef {import('../types.gen.js').SegmentExplanation} Explanation
 * @typedef {NonNullable<Explanation['exact']>} ExactWhy
 * @typedef {ExactWhy['entry']} Crossing
 */
/**
 * A lesson's plan as the sections draw it: `visible` the whole graph's edges ([] above the
 * lesson's limit: `full` false), `forbidden` every forbidden pair (null on a big map),
 * `trace` the search's steps (null above the limit, `note` says why).
 * @typedef {{
 *   nodes: Pt[], visible: [number, number][], obstacles: Pt[][], path: number[], length: number|null,
 *   forbidden: [number, number][]|null, margin: number, rMinPx: number, search: string,
 *   trace: unknown[]|null, note: string|null, full: boolean
 * }} PlanView
 */
/**
 * The worker's answer to a question (planner.js `Planner.teach`), null when it had none.
 * @typedef {<Q extends import('../planner.js').TeachQuestion>(q: Q) =>
 *   Promise<import('../planner.js').TeachAnswers[Q['kind']]|null>} Ask
 */

/** @param {LessonView} v @returns {PlanView} */
function planOf(v) {
  const pt = (/** @type {number[]} */ q) => /** @type {Pt} */ ([q[0], q[1]]);
  const pair = (/** @type {number[]} */ q) => /** @type {[number, number]} */ ([q[0], q[1]]);
  return {
    nodes: v.nodes.map(pt),
    visible: (v.visible ?? []).map(pair),
    obstacles: v.obstacles.map((r) => r.map(pt)),
    path: v.path,
    length: v.length ?? null,
    forbidden: v.forbidden ? v.forbidden.map(pair) : null,
    margin: v.margin,
    rMinPx: v.r_min_px,
    search: v.search,
    trace: v.trace ?? null,
    note: v.note ?? null,
    full: v.visible !== null && v.visible !== undefined,
  };
}

/**
 * The lesson on the app's current map, asked of the worker: `plan(search)` its plan with
 * that search ('' the scene's own), asked once per map and search; `last()` the plan last
 * answered for this map (any search), for what only needs its nodes; `explain` and `sight`
 * ask about it. `changed()` when the app re-planned: answers on their way for the map
 * before resolve null (a stale answer is dropped).
 * @param {Ask|undefined} ask
 */
export function lessonSource(ask) {
  let gen = 0;
  /** @type {Map<string, Promise<PlanView|null>>} */
  let plans = new Map();
  /** @type {PlanView|null} */
  let latest = null;
  /**
   * @template T @param {Promise<T|null>|undefined} p @param {number} mine the map asked about
   * @returns {Promise<T|null>}
   */
  const fresh = (p, mine) =>
    (p ?? Promise.resolve(null)).then(
      (v) => (mine === gen ? v : null),
      () => null,
    );
  return {
    /** @param {''|'modified'|'dijkstra'} search */
    plan(search) {
      const key = search;
      let p = plans.get(key);
      if (!p) {
        const mine = gen;
        p = fresh(ask?.({ kind: 'lesson', search }), mine).then((v) => {
          if (!v || mine !== gen) return null;
          latest = planOf(v);
          // The scene's own search is this one too: '' need not ask again.
          if (!plans.has(latest.search)) plans.set(latest.search, Promise.resolve(latest));
          return latest;
        });
        plans.set(key, p);
      }
      return p;
    },
    last: () => latest,
    /** @param {number} a @param {number} b */
    explain: (a, b) => fresh(ask?.({ kind: 'explain', a, b }), gen),
    /** @param {number} node */
    sight: (node) => fresh(ask?.({ kind: 'sight', node }), gen),
    changed() {
      gen++;
      plans = new Map();
      latest = null;
    },
  };
}

/**
 * One question out at a time, the latest wins: asked while one is out, the new question
 * waits (replacing any waiting one) and goes when that answers; an answer to any but the
 * latest question is dropped. For the hover, which asks per segment pointed at, and Paper
 * vs exact (a big map's comparison takes seconds).
 */
export function latestWins() {
  let asked = 0;
  let out = false;
  /** @type {(() => void)|null} */
  let waiting = null;
  return {
    /**
     * @template T
     * @param {() => Promise<T|null>} question @param {(answer: T|null) => void} show
     */
    ask(question, show) {
      const mine = ++asked;
      const go = () => {
        out = true;
        question().then(
          (a) => done(a),
          () => done(null),
        );
      };
      /** @param {T|null} a */
      const done = (a) => {
        out = false;
        if (mine === asked) show(a);
        const next = waiting;
        waiting = null;
        next?.();
      };
      if (out) waiting = go;
      else go();
    },
    /** Drop any answer on its way (the map changed, or nothing is pointed at). */
    forget() {
      asked++;
      waiting = null;
    },
  };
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
