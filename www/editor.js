// @ts-check
// The editing model: the scene (plain JSON), an undo/redo history of what each edit
// changed (deltas, not snapshots), hit testing and the edits themselves. Nothing here
// draws or talks to the engine.

/**
 * @typedef {{kind:'start'|'goal'|'vertex'|'obstacle', index:number, vertex?:number}} Hit
 *   (index: the obstacle, -1 for start and goal)
 * @typedef {import('./types.js').DetectSettings} DetectSettings
 * @typedef {import('./types.js').Scene} Scene
 * @typedef {import('./types.js').Point} Point
 * @typedef {Point | Point[]} Origin  a point (start, goal, corner) or a polygon (obstacle)
 */

import { outerRing } from './engine.js';

const MAX_HISTORY = 200;

/** Whether a scene field is the start or the goal (what a drag of an end changes). @param {string} key */
const isEnd = (key) => key === 'start' || key === 'goal';

/**
 * Whether p is on an obstacle entry's solid part: inside its outer ring and not inside one
 * of its holes (a room in a wall is floor, not the wall). @param {number[]} p @param {any} o
 */
function onSolid(p, o) {
  if (!pointInPolygon(p, outerRing(o))) return false;
  const holes = Array.isArray(o) ? [] : (o?.holes ?? []);
  return !holes.some((/** @type {number[][]} */ h) => pointInPolygon(p, h));
}

/**
 * An obstacle entry (a ring, or a wall `{outer, holes}`) with every ring mapped by `f`.
 * @param {any} o @param {(ring: number[][]) => number[][]} f
 */
function mapRings(o, f) {
  if (Array.isArray(o)) return f(o);
  return { ...o, outer: f(o.outer), holes: (o.holes ?? []).map(f) };
}

/** The entry with its outer ring replaced (a new entry: history keeps the old one). @param {any} o @param {number[][]} ring */
function withOuter(o, ring) {
  return Array.isArray(o) ? ring : { ...o, outer: ring };
}

/** @param {number[]} pt @param {number[][]} poly */
export function pointInPolygon(pt, poly) {
  let c = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const a = poly[i],
      b = poly[j];
    if (a[1] > pt[1] !== b[1] > pt[1] && pt[0] < ((b[0] - a[0]) * (pt[1] - a[1])) / (b[1] - a[1]) + a[0]) c = !c;
  }
  return c;
}

/**
 * Consecutive arrow-key moves of the same item within this many milliseconds of the last
 * one are one undo step, as a drag is (holding an arrow, or five Shift+Arrow taps).
 */
export const NUDGE_BURST_MS = 1000;

/**
 * What the map was or became in a whole-map change (a load): held by reference, never
 * serialised; the edits after it replace parts of it rather than mutate them.
 * @typedef {{scene:Scene, fromImage:boolean, imageId:number, detect:DetectSettings|null}} MapState
 */

/**
 * One change of an undo step, with its value before and after (undefined: absent). Values
 * are shared with the scene, so edits replace an obstacle entry or a field, never mutate it.
 * `order`: the scene's key order before and after, when a field was added or removed (the
 * scene's JSON, which the example list compares, comes back exactly).
 * @typedef {{op:'field', key:string, before:unknown, after:unknown, order?:string[][]}
 *   | {op:'obstacle', index:number, before:unknown, after:unknown}
 *   | {op:'insert', index:number, entry:unknown}
 *   | {op:'remove', index:number, entry:unknown}
 *   | {op:'map', before:MapState, after:MapState}} Change
 * @typedef {{changes: Change[], version: number, burst?: string, at?: number}} Step
 *   version: the editor's version when the step last changed (nothing happened since when
 *   it equals the current one); burst and at: the item and time of a nudge burst
 */

export class Editor {
  /** @param {(why: string) => void} onChange */
  constructor(onChange) {
    /** @type {Scene} */ this.scene = /** @type {Scene} */ (/** @type {unknown} */ (null));
    this.fromImage = false;
    /** Which detected image the map's image layers come from (0: none). */
    this.imageId = 0;
    /** The detection settings that made the map (null: not detected from an image). @type {DetectSettings|null} */
    this.detect = null;
    /** Counts every change of the map (edits, loads, undo, redo), a drag's from its first move. */
    this.version = 0;
    /**
     * Counts the changes of everything but the start and the goal (obstacles, settings, a
     * new map): two plans asked at the same count differ only in their ends, so the page
     * sends a drag of an end as its four numbers (planner.js), whatever the map's size.
     */
    this.shapes = 0;
    /** @type {Step[]} */ this.undoStack = [];
    /** @type {Step[]} */ this.redoStack = [];
    this.selected = -1;
    this.onChange = onChange;
  }

  /** @returns {MapState} */
  state() {
    return { scene: this.scene, fromImage: this.fromImage, imageId: this.imageId, detect: this.detect };
  }

  /** Start a new undo step before an edit (its changes are recorded as they are made). */
  push() {
    this.version++;
    this.undoStack.push({ changes: [], version: this.version });
    if (this.undoStack.length > MAX_HISTORY) this.undoStack.shift();
    this.redoStack = [];
  }

  /** Add a change to the current step (opening one if there is none). @param {Change} c */
  record(c) {
    if (!this.undoStack.length) this.push();
    const step = /** @type {Step} */ (this.undoStack[this.undoStack.length - 1]);
    const last = step.changes[step.changes.length - 1];
    // A drag's frames replace the same item again and again: one change, its latest value.
    const same =
      (last?.op === 'field' && c.op === 'field' && last.key === c.key && !last.order && !c.order) ||
      (last?.op === 'obstacle' && c.op === 'obstacle' && last.index === c.index);
    if (same && last && (last.op === 'field' || last.op === 'obstacle')) {
      last.after = /** @type {{after: unknown}} */ (c).after;
      step.version = this.version;
      return;
    }
    step.changes.push(c);
    step.version = this.version;
  }

  /** Set (or, with undefined, remove) a scene field. @param {string} key @param {unknown} value */
  setField(key, value) {
    const scene = /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (this.scene));
    const had = key in scene;
    const before = scene[key];
    const orderBefore = Object.keys(scene);
    if (value === undefined) delete scene[key];
    else scene[key] = value;
    /** @type {Change} */
    const c = { op: 'field', key, before, after: value };
    if (had !== (value !== undefined)) c.order = [orderBefore, Object.keys(scene)];
    if (!isEnd(key)) this.shapes++;
    this.record(c);
  }

  /** Replace obstacle entry i. @param {number} i @param {unknown} entry */
  setObstacle(i, entry) {
    const obs = /** @type {unknown[]} */ (this.scene.obstacles);
    this.record({ op: 'obstacle', index: i, before: obs[i], after: entry });
    obs[i] = entry;
    this.shapes++;
  }

  /** Insert an obstacle entry at i. @param {number} i @param {unknown} entry */
  insertObstacle(i, entry) {
    /** @type {unknown[]} */ (this.scene.obstacles).splice(i, 0, entry);
    this.shapes++;
    this.record({ op: 'insert', index: i, entry });
  }

  /** Remove obstacle entry i. @param {number} i */
  removeObstacle(i) {
    const [entry] = /** @type {unknown[]} */ (this.scene.obstacles).splice(i, 1);
    this.shapes++;
    this.record({ op: 'remove', index: i, entry });
  }

  /**
   * Replace the whole map (an example, an image, a file). Undoable: one step holding the
   * old map by reference. Not undoable: the map replaces the last step's result when that
   * step was this kind of load and nothing happened since (re-detections in a row), else
   * the history starts afresh (its changes were of another map).
   * @param {Scene} scene @param {boolean} fromImage @param {boolean} [undoable] @param {number} [imageId]
   * @param {DetectSettings|null} [detect] the detection settings that made it
   */
  load(scene, fromImage, undoable = true, imageId = 0, detect = null) {
    const before = this.state();
    const top = this.undoStack[this.undoStack.length - 1];
    const amend = !undoable && top?.version === this.version && top.changes.length === 1 && top.changes[0].op === 'map';
    if (undoable && this.scene) this.push();
    else if (!amend) {
      this.undoStack = [];
      this.redoStack = [];
    }
    this.version++;
    this.shapes++;
    this.scene = scene;
    this.fromImage = fromImage;
    this.imageId = imageId;
    this.detect = detect ? { ...detect } : null;
    this.selected = -1;
    if (undoable && before.scene) this.record({ op: 'map', before, after: this.state() });
    else if (amend && top && top.changes[0].op === 'map') {
      top.changes[0].after = this.state();
      top.version = this.version;
    }
    this.onChange('load');
  }

  canUndo() {
    return this.undoStack.length > 0;
  }
  canRedo() {
    return this.redoStack.length > 0;
  }

  undo() {
    const step = this.undoStack.pop();
    if (!step) return false;
    this.redoStack.push(step);
    this.apply(step, false);
    this.onChange('undo');
    return true;
  }

  redo() {
    const step = this.redoStack.pop();
    if (!step) return false;
    this.undoStack.push(step);
    this.apply(step, true);
    this.onChange('redo');
    return true;
  }

  /** Play a step forward (redo) or back (undo). @param {Step} step @param {boolean} forward */
  apply(step, forward) {
    const list = forward ? step.changes : [...step.changes].reverse();
    for (const c of list) this.applyChange(c, forward);
    this.version++;
    step.version = -1; // an undone or redone step is never amended or extended
    if (this.selected >= this.scene.obstacles.length) this.selected = -1;
  }

  /** @param {Change} c @param {boolean} forward */
  applyChange(c, forward) {
    const obs = /** @type {unknown[]} */ (this.scene.obstacles);
    if (c.op !== 'field' || !isEnd(c.key)) this.shapes++;
    if (c.op === 'map') {
      const m = forward ? c.after : c.before;
      this.scene = m.scene;
      this.fromImage = m.fromImage;
      this.imageId = m.imageId;
      this.detect = m.detect;
    } else if (c.op === 'obstacle') obs[c.index] = forward ? c.after : c.before;
    else if (c.op === 'insert' || c.op === 'remove') {
      // Inserting forward and removing backward put the entry in; the other two take it out.
      if ((c.op === 'insert') === forward) obs.splice(c.index, 0, c.entry);
      else obs.splice(c.index, 1);
    } else {
      const scene = /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (this.scene));
      const v = forward ? c.after : c.before;
      if (v === undefined) delete scene[c.key];
      else scene[c.key] = v;
      const order = c.order?.[forward ? 1 : 0];
      if (order) {
        const vals = { ...scene };
        for (const k of Object.keys(scene)) delete scene[k];
        for (const k of order) if (k in vals) scene[k] = vals[k];
      }
    }
  }

  /** Take back the last edit without a redo entry (the engine refused it). */
  revertLast() {
    const step = this.undoStack.pop();
    if (step) this.apply(step, false);
    return !!step;
  }

  /**
   * What the history holds: steps, and the bytes of the values its changes keep (as JSON;
   * a whole map a load replaced is kept by reference and counted in `maps`, not in bytes).
   */
  historySize() {
    let bytes = 0,
      maps = 0,
      steps = 0;
    for (const step of [...this.undoStack, ...this.redoStack]) {
      steps++;
      for (const c of step.changes) {
        if (c.op === 'map') maps++;
        else if (c.op === 'field' || c.op === 'obstacle')
          bytes += (JSON.stringify(c.before) ?? '').length + (JSON.stringify(c.after) ?? '').length;
        else bytes += JSON.stringify(c.entry).length;
      }
    }
    return { steps, bytes, maps };
  }

  /**
   * What is under a world point: markers first, then corners, then obstacle interiors.
   * @param {number[]} p world point @param {number} tol world distance
   * @returns {Hit|null}
   */
  hitTest(p, tol) {
    const s = this.scene;
    const d2 = (/** @type {number[]} */ q) => (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2;
    const t2 = tol * tol;
    if (d2(s.goal) <= t2 * 1.6) return { kind: 'goal', index: -1 };
    if (d2(s.start) <= t2 * 1.6) return { kind: 'start', index: -1 };
    let best = null,
      bestD = t2;
    for (let i = 0; i < s.obstacles.length; i++) {
      const poly = outerRing(s.obstacles[i]);
      for (let j = 0; j < poly.length; j++) {
        const d = d2(poly[j]);
        if (d <= bestD) {
          bestD = d;
          best = { kind: /** @type {'vertex'} */ ('vertex'), index: i, vertex: j };
        }
      }
    }
    if (best) return best;
    for (let i = s.obstacles.length - 1; i >= 0; i--) {
      if (onSolid(p, s.obstacles[i])) return { kind: 'obstacle', index: i };
    }
    return null;
  }

  /** Keep a point on the workspace. @param {number[]} p */
  clamp(p) {
    return [Math.min(this.scene.width, Math.max(0, p[0])), Math.min(this.scene.height, Math.max(0, p[1]))];
  }

  /**
   * Move what `hit` names so that it sits at `origin + delta` (origin = its geometry at drag start).
   * @param {Hit} hit @param {Origin} origin @param {number[]} delta
   */
  moveTo(hit, origin, delta) {
    const s = this.scene;
    const r2 = (/** @type {number} */ v) => Math.round(v * 100) / 100;
    const at = (/** @type {number[]} */ q) => {
      const c = this.clamp([q[0] + delta[0], q[1] + delta[1]]);
      return [r2(c[0]), r2(c[1])];
    };
    const point = /** @type {Point} */ (origin);
    if (hit.kind === 'start') this.setField('start', at(point));
    else if (hit.kind === 'goal') this.setField('goal', at(point));
    else if (hit.kind === 'vertex' && hit.vertex !== undefined) {
      const ring = outerRing(s.obstacles[hit.index]).slice();
      ring[hit.vertex] = at(point);
      this.setObstacle(hit.index, withOuter(s.obstacles[hit.index], ring));
    } else if (hit.kind === 'obstacle') {
      // Keep the whole shape on the map: limit the delta by its bounding box. A wall with
      // rooms moves with its rooms.
      const entry = /** @type {any} */ (origin);
      const poly = outerRing(entry);
      let x0 = Infinity,
        y0 = Infinity,
        x1 = -Infinity,
        y1 = -Infinity;
      for (const [x, y] of poly) {
        x0 = Math.min(x0, x);
        y0 = Math.min(y0, y);
        x1 = Math.max(x1, x);
        y1 = Math.max(y1, y);
      }
      const dx = Math.min(s.width - x1, Math.max(-x0, delta[0]));
      const dy = Math.min(s.height - y1, Math.max(-y0, delta[1]));
      this.setObstacle(
        hit.index,
        mapRings(entry, (ring) => ring.map(([x, y]) => [r2(x + dx), r2(y + dy)])),
      );
    }
  }

  /** The geometry a drag starts from. @param {Hit} hit @returns {Origin} */
  originOf(hit) {
    const s = this.scene;
    if (hit.kind === 'start') return s.start.slice();
    if (hit.kind === 'goal') return s.goal.slice();
    if (hit.kind === 'vertex' && hit.vertex !== undefined) return outerRing(s.obstacles[hit.index])[hit.vertex].slice();
    return mapRings(s.obstacles[hit.index], (ring) => ring.map((q) => q.slice()));
  }

  /**
   * Move an item by (dx, dy) pixels (keyboard editing), undoable: moves of the same item in
   * a burst (each within NUDGE_BURST_MS of the last, nothing else in between) are one step.
   * @param {Hit} hit @param {number} dx @param {number} dy @param {number} [now] milliseconds
   */
  nudge(hit, dx, dy, now = performance.now()) {
    if (hit.index >= this.scene.obstacles.length) return false;
    const burst = `${hit.kind} ${hit.index} ${hit.vertex ?? ''}`;
    const top = this.undoStack[this.undoStack.length - 1];
    const extend =
      top?.burst === burst && top.version === this.version && now - (top.at ?? -Infinity) <= NUDGE_BURST_MS;
    if (extend) this.version++;
    else this.push();
    this.moveTo(hit, this.originOf(hit), [dx, dy]);
    const step = /** @type {Step} */ (this.undoStack[this.undoStack.length - 1]);
    step.burst = burst;
    step.at = now;
    step.version = this.version;
    this.onChange('nudge');
    return true;
  }

  /** @param {number[][]} poly */
  addObstacle(poly) {
    this.push();
    this.insertObstacle(
      this.scene.obstacles.length,
      poly.map((q) => this.clamp(q)),
    );
    this.selected = this.scene.obstacles.length - 1;
    this.onChange('add');
  }

  /** Remove one corner (a polygon keeps at least three). @param {number} i @param {number} j */
  deleteVertex(i, j) {
    const entry = this.scene.obstacles[i];
    const poly = outerRing(entry);
    if (poly.length <= 3) return false;
    this.push();
    this.setObstacle(
      i,
      withOuter(
        entry,
        poly.filter((_, k) => k !== j),
      ),
    );
    this.onChange('vertex');
    return true;
  }

  /**
   * Add a corner on the edge of an obstacle nearest to p, if within tol.
   * @param {number[]} p @param {number} tol
   */
  insertVertexNear(p, tol) {
    let best = null,
      bestD = tol;
    const obs = this.scene.obstacles;
    for (let i = 0; i < obs.length; i++) {
      const poly = outerRing(obs[i]);
      for (let j = 0; j < poly.length; j++) {
        const a = poly[j],
          b = poly[(j + 1) % poly.length];
        const dx = b[0] - a[0],
          dy = b[1] - a[1];
        const len2 = dx * dx + dy * dy || 1;
        const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2));
        const q = [a[0] + t * dx, a[1] + t * dy];
        const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
        if (d <= bestD) {
          bestD = d;
          best = { i, j, q };
        }
      }
    }
    if (!best) return false;
    this.push();
    const ring = outerRing(obs[best.i]).slice();
    ring.splice(
      best.j + 1,
      0,
      best.q.map((v) => Math.round(v * 100) / 100),
    );
    this.setObstacle(best.i, withOuter(obs[best.i], ring));
    this.selected = best.i;
    this.onChange('vertex');
    return true;
  }

  deleteSelected() {
    if (this.selected < 0 || this.selected >= this.scene.obstacles.length) return false;
    this.push();
    this.removeObstacle(this.selected);
    this.selected = -1;
    this.onChange('delete');
    return true;
  }

  /** Change settings fields of the scene (undoable). @param {Partial<Scene>} fields */
  setFields(fields) {
    this.push();
    for (const [k, v] of Object.entries(fields)) this.setField(k, v);
    this.onChange('settings');
  }
}
