// @ts-check
// Planning off the main thread: a worker of its own holds an Engine (with the visibility
// cache the live drag reuses). At most one plan is in flight; edits made meanwhile are
// coalesced into one more plan of the latest map, so the page never queues stale work and
// the last good path stays on screen until the new one arrives. A plan slower than
// SLOW_MS reports itself (the page shows progress and a Cancel button); cancelling
// terminates the worker and starts a fresh one. A fresh worker (after a cancel, a panic or
// a crash) is given the last map sent, so the page's map is the worker's again.

/**
 * @typedef {import('./types.js').Scene} Scene
 * @typedef {import('./types.js').PlanView} PlanView
 * @typedef {{scene:Scene, forbidden:boolean, graph:boolean, edges?:boolean, ends?:number[], shapes?:number}} PlanRequest  `graph`: build the whole
 *   visibility graph (a layer shows it); `edges: false`: send back no edges (no layer draws them); `ends`: the start
 *   and goal as they were when asked (x, y, x, y); `shapes`: the editor's count of changes to anything but the ends
 *   (editor.js `shapes`): asked again at the last sent map's count, only the ends go
 * @typedef {{
 *   planned: (plan: PlanView, request: PlanRequest, ms: number) => void,
 *   failed: (message: string, request: PlanRequest, error?: import('./engine.js').EngineError) => void,
 *   slow: (since: number | null) => void,
 *   panicked?: (message: string, request: PlanRequest|null) => void,
 * }} PlannerHooks  `slow(t0)` when a plan passes SLOW_MS, `slow(null)` when it ends; `panicked` when
 *   the worker's engine panicked (the worker is already replaced and given the map again)
 */

import { flatGeometry, settingsKey } from './engine.js';
import { measured, phase } from './phases.js';

/**
 * @typedef {{type:string, id?:number, plan?:PlanView, message?:string, field?:string|null,
 *   reason?:string|null, workerMs?:number, obstacles?:number|null, ask?:number,
 *   comparison?:import('./types.gen.js').Comparison|null, answer?:unknown, opened?:OpenedText, same?:boolean,
 *   early?:number, postedAt?:number, ms?:number}} WorkerReply
 *   what the planning worker posts (`same`: a plan of the ends alone, its obstacles' arrays left out: the last plan's;
 *   `early`: the ask of the open whose map the worker planned at once, unasked; `postedAt`: when a new map's
 *   reply was posted, on the epoch clock, for the open's phases; `ms`: the warm-up's, when it ended)
 */

/**
 * @typedef {{kind: 'lesson', search: ''|'modified'|'dijkstra'} | {kind: 'explain', a: number, b: number}
 *   | {kind: 'sight', node: number}} TeachQuestion  a Learn panel question to the planning worker
 *   (worker.js `teach`): the lesson's plan and search steps, why segment a–b is forbidden, what a node sees
 */
/**
 * @typedef {{lesson: import('./types.gen.js').LessonView, explain: import('./types.gen.js').SegmentExplanation,
 *   sight: import('./types.gen.js').Sight}} TeachAnswers  each question's answer (Rust `teach::lesson`)
 */

/**
 * @typedef {{key: string, scene: Scene|null, geometry: import('./engine.js').FlatGeometry|null, ends?: Float64Array}} PlanMessage
 *   a map as the worker receives it: flat geometry (transferred, not cloned: a drag at
 *   5,000 vertices spent 1.5 ms a frame cloning the nested arrays), and the scene only
 *   when its settings changed since the last map sent; or, when only the start and the
 *   goal moved since it (a drag of an end), `ends` alone (sx, sy, gx, gy) and no geometry;
 *   neither for the map the worker opened, as it holds it
 */

/**
 * @typedef {{forbidden: boolean, graph: boolean, edges: boolean}} PlanFlags  what a plan builds
 *   and sends back (PlanRequest's flags)
 * @typedef {({kind: 'movingai', text: string | Blob} | {kind: 'pgm', bytes: Uint8Array, yaml: string}
 *   | {kind: 'picture', rgba: Uint8Array, width: number, height: number, yaml: string}) & {
 *   options: import('./engine.js').DetectOptionsJson & {simplify: number},
 *   ends: {start: number[], goal: number[]} | null,
 *   firstPlan?: PlanFlags,
 * }} OpenRequest  a map file for the planning worker's importer (worker.js `open`): a Moving AI
 *   grid's text (or its file, read there), a PGM's bytes, a picture's pixels (with the YAML's text, '' for none); `ends`
 *   kept instead of the map's own (a re-open with a new simplification); `firstPlan`: what
 *   the page's first plan of the map will most likely ask (main.js `firstPlanFlags`), which
 *   the worker plans at once, unasked
 * @typedef {{json: string} | {error: import('./engine.js').EngineError}} OpenedText  what the
 *   worker answers an open with: the scene's JSON as its importer wrote it, or the error
 * @typedef {{scene: Scene} | {error: import('./engine.js').EngineError}} Opened  the scene the
 *   worker's importer made (and its engine now holds), or the engine's error
 */

/** A plan slower than this (one or two frames) shows progress. */
export const SLOW_MS = 50;

/** A drag whose plans come back within this (ms) waits for each to draw (main.js `frame`). */
export const QUICK_MS = 12;

/** The dense layers, which a map of more than main.js `DENSE_NODES` nodes starts without. */
export const DENSE_LAYERS = ['visibility', 'forbidden'];

/**
 * What a plan builds for these layers: the whole visibility graph only when a layer shows
 * it (else the engine answers the query alone), its edges only when drawn.
 * @param {import('./types.js').Layers} L @returns {PlanFlags}
 */
export function planFlags(L) {
  return { forbidden: !!L.forbidden, graph: !!(L.visibility || L.forbidden), edges: !!L.visibility };
}

/**
 * What the first plan of an opened map asks if the map is dense (a real map is: main.js
 * `calmDenseLayers` turns the dense layers off unless `touched`), for the worker to plan it
 * at once; a map that is not dense asks again with its own layers.
 * @param {import('./types.js').Layers} L @param {Set<string>} touched
 */
export function firstPlanFlags(L, touched) {
  const dense = { ...L };
  for (const id of DENSE_LAYERS) if (!touched.has(id)) dense[id] = false;
  return planFlags(dense);
}

/** @param {PlanFlags} a @param {PlanFlags} b */
function sameFlags(a, b) {
  return a.forbidden === b.forbidden && a.graph === b.graph && a.edges === b.edges;
}

export class Planner {
  /** @param {PlannerHooks} hooks */
  constructor(hooks) {
    this.hooks = hooks;
    /** @type {Worker|null} */ this.worker = null;
    /** @type {PlanRequest|null} the plan the worker is computing */ this.inFlight = null;
    /** @type {PlanRequest|null} the latest request made while one was in flight */ this.next = null;
    this.seq = 0;
    /** settingsKey of the last map sent to the worker (null: send the next one whole). @type {string|null} */
    this.sentKey = null;
    /**
     * The last map sent with its geometry and the editor's `shapes` count then (null: the
     * next map sends its geometry): the same two again moved only the ends.
     * @type {{scene: Scene, shapes: number}|null}
     */
    this.sentShapes = null;
    /** The last plan's obstacles' arrays, for a plan of the ends alone (which leaves them out). @type {Pick<PlanView, 'obstacles'|'reshaped'|'inflated'>|null} */
    this.kept = null;
    /** @type {ReturnType<typeof setTimeout>|undefined} */ this.slowTimer = undefined;
    this.sentAt = 0;
    this.workerMs = NaN;
    /** Resolvers of `idle()`. @type {(() => void)[]} */ this.waiters = [];
    /** The last map sent: a fresh worker is given it again. @type {Scene|null} */ this.lastScene = null;
    /** Obstacles the worker said it holds after its last restore (null: none yet, or refused). @type {number|null} */
    this.restored = null;
    /** Resolvers of `compare()`, `teach()` and `open()` by their ask id (and when the worker posted the answer, on the epoch clock, for an open). @type {Map<number, (answer: any, postedAt?: number) => void>} */
    this.asks = new Map();
    this.askSeq = 0;
    /** Maps sent to the worker so far (an open is adopted only when none was sent after it). */
    this.sends = 0;
    /** The scene the worker made and holds as it is (opened, not yet planned): its first plan sends no geometry. @type {Scene|null} */
    this.held = null;
    /**
     * Opens not finished: asked, or answered with a map the page has not sent a plan of
     * yet (busy() holds until that plan is asked, so settling waits for the map's path).
     */
    this.opening = 0;
    /** The ask of the last open (only the last one's map can be the worker's). */
    this.lastOpen = 0;
    /**
     * The plan the worker makes at once of the map it opened (worker.js `open`), with the
     * flags it was made with: `id` once the page's first plan of that map is this one
     * (send), `reply` once it arrived before that.
     * @type {{ask: number, flags: PlanFlags, id?: number, reply?: WorkerReply}|null}
     */
    this.early = null;
    /**
     * The worker's warm-up (worker.js `startWarmUp`), once it ended: its steps' ms, when
     * it ended (performance.now()), and its error's message (null: none). Null until then.
     * @type {{ms: number, at: number, message: string|null}|null}
     */
    this.warmed = null;
  }

  /**
   * Open a map file in the planning worker (its engine's importer and check, worker.js
   * `open`, off the main thread, and the scene made once: the page neither imports it nor
   * sends it back); the scene it made comes back for the editor, and the next plan of that
   * scene object sends no geometry. On the engine's error the worker keeps the map it had.
   * null when the worker was replaced before it answered (a cancel, a panic).
   * @param {OpenRequest} request @param {Transferable[]} [transfer] the request's buffers
   * @returns {Promise<Opened|null>}
   */
  open(request, transfer = []) {
    const ask = ++this.askSeq;
    const sends = this.sends;
    this.lastOpen = ask;
    // A plan of a map opened before is not this one's (unless a send took it: it is in flight).
    if (this.early?.id === undefined) this.early = null;
    // Until the answer, a map sent goes whole: the worker may hold the opened one by then.
    this.sentKey = null;
    this.opening++;
    return new Promise((ok) => {
      this.asks.set(ask, (/** @type {OpenedText|null} */ r, /** @type {number|undefined} */ postedAt) => {
        if (postedAt !== undefined)
          measured('open: the scene posted back to the page', postedAt - performance.timeOrigin);
        const opened = r && 'json' in r ? { scene: this.sceneOf(r.json, request) } : r;
        // Held only when nothing was sent nor opened after the open (the worker's last map is this one).
        if (opened && 'scene' in opened && this.sends === sends && this.lastOpen === ask) {
          this.sentKey = settingsKey(opened.scene);
          this.held = opened.scene;
          this.lastScene = opened.scene;
          // The worker took the scene without parsing it: its key is the one the page made.
          this.getWorker().postMessage({ type: 'key', key: this.sentKey });
          if (request.firstPlan && this.early?.id === undefined) this.early = { ask, flags: request.firstPlan };
        }
        ok(opened);
        // A map comes back to be loaded, and its plan sent (send() ends the open then).
        if (!opened || !('scene' in opened)) this.opened();
      });
      this.getWorker().postMessage({ ...request, type: 'open', id: this.seq, ask }, { transfer });
    });
  }

  /**
   * The scene of an opened map's JSON (the importer's, as the worker's engine holds it),
   * with the ends the open kept instead of the map's own, and the band an explicit 0 unless
   * the map has a vehicle (the panel would otherwise say "auto, L_min" over a band of 0;
   * both plan alike).
   * @param {string} json @param {OpenRequest} request @returns {Scene}
   */
  sceneOf(json, request) {
    /** @type {Scene} */
    const scene = phase('open: the scene JSON parsed on the page', () => JSON.parse(json));
    if (request.ends) Object.assign(scene, request.ends);
    if (scene.margin === undefined && !scene.vehicle) scene.margin = 0;
    return scene;
  }

  /**
   * "Paper vs exact" on the map the worker holds (the last one sent), planned there with
   * both tests for the Learn panel; null when the worker was replaced before it answered.
   * @returns {Promise<import('./types.gen.js').Comparison|null>}
   */
  compare() {
    const ask = ++this.askSeq;
    return new Promise((ok) => {
      this.asks.set(ask, ok);
      this.getWorker().postMessage({ type: 'compare', id: this.seq, ask });
    });
  }

  /**
   * A Learn panel question on the map the worker holds, answered from the lesson it keeps
   * on that map (planned there, never on the page); null when the worker was replaced
   * before it answered, or refused the map.
   * @template {TeachQuestion} Q
   * @param {Q} question
   * @returns {Promise<TeachAnswers[Q['kind']]|null>}
   */
  teach(question) {
    const ask = ++this.askSeq;
    return new Promise((ok) => {
      this.asks.set(ask, ok);
      this.getWorker().postMessage({ type: 'teach', id: this.seq, ask, question });
    });
  }

  /** @returns {Worker} */
  getWorker() {
    if (this.worker) return this.worker;
    const w = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    w.addEventListener('message', (ev) => this.onMessage(ev.data));
    w.addEventListener('error', () => {
      const req = this.inFlight;
      this.restart();
      if (req) this.hooks.failed('the planning worker stopped unexpectedly; it was restarted with this map', req);
    });
    this.worker = w;
    return w;
  }

  /**
   * Plan `scene` (a snapshot: the caller must not mutate it afterwards).
   * @param {PlanRequest} request
   */
  request(request) {
    if (this.inFlight) {
      this.held = null; // the map may be edited before it is sent: it goes as geometry
      this.next = request;
      return;
    }
    this.send(request);
  }

  /** @param {PlanRequest} request */
  send(request) {
    this.inFlight = request;
    this.opening = 0; // the opened map (if any) is loaded: its plan is this one or later
    this.lastScene = request.scene;
    this.sentAt = performance.now();
    const id = ++this.seq;
    this.sends++;
    const was = this.sentShapes;
    const s = request.scene;
    // The map the worker just opened, as it made it: planned as it holds it (no geometry).
    const opened = this.held === s;
    this.held = null;
    const flags = { forbidden: request.forbidden, graph: request.graph, edges: request.edges ?? true };
    const early = this.early;
    this.early = null;
    clearTimeout(this.slowTimer);
    this.slowTimer = setTimeout(() => this.hooks.slow(this.sentAt), SLOW_MS);
    // The worker planned that map at once with these flags: its plan is this one's answer.
    if (opened && early && sameFlags(early.flags, flags) && settingsKey(s) === this.sentKey) {
      this.sentShapes = request.shapes === undefined ? null : { scene: s, shapes: request.shapes };
      if (early.reply) {
        const reply = { ...early.reply, id, early: undefined };
        queueMicrotask(() => this.onMessage(reply));
      } else this.early = { ...early, id };
      return;
    }
    const posting = performance.now();
    // Only the ends moved (a drag of the start or goal): four numbers, no walk over the map.
    if (this.sentKey !== null && was && was.scene === s && request.shapes === was.shapes) {
      const ends = new Float64Array([s.start[0], s.start[1], s.goal[0], s.goal[1]]);
      const m = { type: 'plan', id, key: this.sentKey, scene: null, geometry: null, ends, ...flags };
      this.getWorker().postMessage(m, { transfer: [ends.buffer] });
    } else {
      const key = settingsKey(s);
      const geometry = opened && key === this.sentKey ? null : flatGeometry(s);
      const scene = key === this.sentKey ? null : s;
      this.sentKey = key;
      this.sentShapes = request.shapes === undefined ? null : { scene: s, shapes: request.shapes };
      const transfer = geometry ? [geometry.startGoal.buffer, geometry.xy.buffer, geometry.offsets.buffer] : [];
      this.getWorker().postMessage({ type: 'plan', id, key, scene, geometry, ...flags }, { transfer });
      // A new map's post is one of its open's phases (phases.js); a drag frame's is not measured.
      if (scene) measured('open: the map posted to the worker (structured clone)', posting);
    }
  }

  /** @param {WorkerReply} m */
  onMessage(m) {
    if (m.type === 'warmed') {
      this.warmed = { ms: m.ms ?? NaN, at: performance.now(), message: m.message ?? null };
      return;
    }
    if (m.type === 'restored') {
      this.restored = m.obstacles ?? null;
      if (m.obstacles == null) [this.sentKey, this.sentShapes] = [null, null]; // refused: the next map goes whole
      return;
    }
    if (m.type === 'compared' || m.type === 'taught' || m.type === 'opened') {
      const answer = m.type === 'compared' ? m.comparison : m.type === 'taught' ? m.answer : m.opened;
      this.asks.get(m.ask ?? -1)?.(answer ?? null, m.postedAt);
      this.asks.delete(m.ask ?? -1);
      return;
    }
    if (m.early !== undefined) {
      // The plan the worker made at once of a map it opened: the answer to the page's first
      // plan of it when that took it (send), kept until then, else dropped.
      const e = this.early;
      if (!e || e.ask !== m.early) return;
      if (e.id === undefined) {
        this.early = { ...e, reply: m };
        return;
      }
      this.early = null;
      m = { ...m, id: e.id, early: undefined };
    }
    if (m.type === 'panic') return this.onPanic(m);
    if (m.type !== 'planned' && m.type !== 'plan-error') return;
    if (m.id !== this.seq || !this.inFlight) return; // from a cancelled worker's queue
    if (m.postedAt !== undefined)
      measured('open: the plan posted back to the page', m.postedAt - performance.timeOrigin);
    const req = this.inFlight;
    this.inFlight = null;
    clearTimeout(this.slowTimer);
    this.hooks.slow(null);
    const ms = performance.now() - this.sentAt;
    /** The last plan's time inside the worker (update + plan + reading the arrays), ms. */
    this.workerMs = m.workerMs ?? NaN;
    // A refused map leaves the worker without settings: the next map goes whole.
    if (m.type !== 'planned') [this.sentKey, this.sentShapes] = [null, null];
    // Send the waiting map first, so the worker starts on it while this one is drawn.
    const next = this.next;
    this.next = null;
    if (next) this.send(next);
    if (m.type === 'planned' && m.plan) this.hooks.planned(this.whole(m.plan, !!m.same), req, ms);
    else
      this.hooks.failed(m.message ?? 'the plan failed', req, {
        message: m.message ?? 'the plan failed',
        field: m.field ?? null,
        reason: m.reason ?? null,
      });
    if (!this.busy()) for (const ok of this.waiters.splice(0)) ok();
  }

  /**
   * A plan with its obstacles' arrays: a plan of the ends alone (`same`) has the last
   * plan's (the obstacles did not change); any other plan's are kept for the next.
   * @param {PlanView} plan @param {boolean} same @returns {PlanView}
   */
  whole(plan, same) {
    if (same && this.kept) return { ...plan, ...this.kept };
    this.kept = { obstacles: plan.obstacles, reshaped: plan.reshaped, inflated: plan.inflated };
    return plan;
  }

  /**
   * The worker's engine panicked (it is unusable now): a fresh worker gets the map, and the
   * page is told, with the panic's message.
   * @param {WorkerReply} m
   */
  onPanic(m) {
    if (m.id !== this.seq) return; // from a cancelled worker
    const req = this.inFlight;
    this.restart();
    this.hooks.panicked?.(m.message ?? 'the engine stopped', req);
  }

  /** The tests' hook: make the planning worker's engine panic with `message`. @param {string} message */
  debugPanic(message) {
    this.getWorker().postMessage({ type: 'debug-panic', id: this.seq, message });
  }

  /** Whether a plan is being computed. */
  busy() {
    return !!this.inFlight || this.opening > 0;
  }

  /** An open ended without a map to plan (refused, or the worker replaced). */
  opened() {
    this.opening = Math.max(0, this.opening - 1);
    if (!this.busy()) for (const ok of this.waiters.splice(0)) ok();
  }

  /** Resolves when no plan is in flight nor a map being opened (tests and benchmarks wait on it). */
  idle() {
    if (!this.busy()) return Promise.resolve();
    return new Promise((ok) => this.waiters.push(() => ok(undefined)));
  }

  /** Stop the plan in flight: the worker (and its cache) is replaced by a fresh one holding the same map. */
  cancel() {
    const was = this.inFlight;
    if (was) this.restart();
    return was;
  }

  /** A fresh worker, given the last map sent (its settings count as sent: the next edit goes flat). */
  restart() {
    this.reset();
    const scene = this.lastScene;
    if (!scene) return;
    this.restored = null;
    this.sentKey = settingsKey(scene);
    this.getWorker().postMessage({ type: 'restore', scene });
  }

  reset() {
    this.worker?.terminate();
    this.worker = null;
    this.sentKey = null;
    this.held = null;
    this.early = null;
    this.warmed = null; // a fresh worker warms up again
    this.sentShapes = null; // (a restored worker holds the map, but sends its geometry once more)
    this.inFlight = null;
    this.next = null;
    this.seq++;
    clearTimeout(this.slowTimer);
    this.hooks.slow(null);
    for (const ok of this.waiters.splice(0)) ok();
    for (const ok of this.asks.values()) ok(null); // a terminated worker answers no question
    this.asks.clear();
  }
}
