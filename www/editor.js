// @ts-check
// The editing model: the scene (plain JSON), an undo/redo history of snapshots, hit
// testing and the edits themselves. Nothing here draws or talks to the engine.

/**
 * @typedef {{kind:'start'|'goal'|'vertex'|'obstacle', index:number, vertex?:number}} Hit
 *   (index: the obstacle, -1 for start and goal)
 * @typedef {import('./types.js').DetectSettings} DetectSettings
 * @typedef {import('./types.js').Scene} Scene
 * @typedef {import('./types.js').Point} Point
 * @typedef {Point | Point[]} Origin  a point (start, goal, corner) or a polygon (obstacle)
 * @typedef {{scene:Scene, fromImage:boolean, imageId:number, detect:DetectSettings|null}} Snapshot
 */

import { outerRing } from './engine.js';

const MAX_HISTORY = 200;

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
    /** @type {string[]} */ this.undoStack = [];
    /** @type {string[]} */ this.redoStack = [];
    this.selected = -1;
    this.onChange = onChange;
  }

  snapshot() {
    return JSON.stringify({ scene: this.scene, fromImage: this.fromImage, imageId: this.imageId, detect: this.detect });
  }

  /** Remember the current map before an edit. */
  push() {
    this.version++;
    this.undoStack.push(this.snapshot());
    if (this.undoStack.length > MAX_HISTORY) this.undoStack.shift();
    this.redoStack = [];
  }

  /**
   * Replace the whole map (an example, an image, a file) — undoable.
   * @param {Scene} scene @param {boolean} fromImage @param {boolean} [undoable] @param {number} [imageId]
   * @param {DetectSettings|null} [detect] the detection settings that made it
   */
  load(scene, fromImage, undoable = true, imageId = 0, detect = null) {
    if (undoable && this.scene) this.push();
    this.version++;
    this.scene = scene;
    this.fromImage = fromImage;
    this.imageId = imageId;
    this.detect = detect ? { ...detect } : null;
    this.selected = -1;
    this.onChange('load');
  }

  canUndo() {
    return this.undoStack.length > 0;
  }
  canRedo() {
    return this.redoStack.length > 0;
  }

  undo() {
    const s = this.undoStack.pop();
    if (!s) return false;
    this.redoStack.push(this.snapshot());
    this.restore(s);
    this.onChange('undo');
    return true;
  }

  redo() {
    const s = this.redoStack.pop();
    if (!s) return false;
    this.undoStack.push(this.snapshot());
    this.restore(s);
    this.onChange('redo');
    return true;
  }

  /** @param {string} s */
  restore(s) {
    const snap = /** @type {Snapshot} */ (JSON.parse(s));
    this.version++;
    this.scene = snap.scene;
    this.fromImage = snap.fromImage;
    this.imageId = snap.imageId ?? 0;
    this.detect = snap.detect ?? null;
    if (this.selected >= this.scene.obstacles.length) this.selected = -1;
  }

  /** Take back the last edit without a redo entry (the engine refused it). */
  revertLast() {
    const s = this.undoStack.pop();
    if (s) this.restore(s);
    return !!s;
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
    if (hit.kind === 'start') s.start = at(point);
    else if (hit.kind === 'goal') s.goal = at(point);
    else if (hit.kind === 'vertex' && hit.vertex !== undefined)
      outerRing(s.obstacles[hit.index])[hit.vertex] = at(point);
    else if (hit.kind === 'obstacle') {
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
      s.obstacles[hit.index] = mapRings(entry, (ring) => ring.map(([x, y]) => [r2(x + dx), r2(y + dy)]));
    }
    this.touched();
  }

  /** The geometry a drag starts from. @param {Hit} hit @returns {Origin} */
  originOf(hit) {
    const s = this.scene;
    if (hit.kind === 'start') return s.start.slice();
    if (hit.kind === 'goal') return s.goal.slice();
    if (hit.kind === 'vertex' && hit.vertex !== undefined) return outerRing(s.obstacles[hit.index])[hit.vertex].slice();
    return mapRings(s.obstacles[hit.index], (ring) => ring.map((q) => q.slice()));
  }

  /** A map detected from an image keeps that origin (its polygons are ordinary, editable obstacles). */
  touched() {}

  /** Move an item by (dx, dy) pixels (keyboard editing), undoable. @param {Hit} hit @param {number} dx @param {number} dy */
  nudge(hit, dx, dy) {
    if (hit.index >= this.scene.obstacles.length) return false;
    this.push();
    this.moveTo(hit, this.originOf(hit), [dx, dy]);
    this.onChange('nudge');
    return true;
  }

  /** @param {number[][]} poly */
  addObstacle(poly) {
    this.push();
    this.scene.obstacles.push(poly.map((q) => this.clamp(q)));
    this.selected = this.scene.obstacles.length - 1;
    this.touched();
    this.onChange('add');
  }

  /** Remove one corner (a polygon keeps at least three). @param {number} i @param {number} j */
  deleteVertex(i, j) {
    const poly = outerRing(this.scene.obstacles[i]);
    if (poly.length <= 3) return false;
    this.push();
    poly.splice(j, 1);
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
    outerRing(obs[best.i]).splice(
      best.j + 1,
      0,
      best.q.map((v) => Math.round(v * 100) / 100),
    );
    this.selected = best.i;
    this.onChange('vertex');
    return true;
  }

  deleteSelected() {
    if (this.selected < 0 || this.selected >= this.scene.obstacles.length) return false;
    this.push();
    this.scene.obstacles.splice(this.selected, 1);
    this.selected = -1;
    this.touched();
    this.onChange('delete');
    return true;
  }

  /** Change settings fields of the scene (undoable). @param {Partial<Scene>} fields */
  setFields(fields) {
    this.push();
    const scene = /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (this.scene));
    for (const [k, v] of Object.entries(fields)) {
      if (v === undefined) delete scene[k];
      else scene[k] = v;
    }
    this.onChange('settings');
  }
}
