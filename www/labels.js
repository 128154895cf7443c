// @ts-check
// One label placer per drawn frame, for every text tag on the map: the node labels D1…Dk,
// the S and G markers, the teaching tags (lengths, L(i) labels, O1…). A label takes the
// first free spot of eight around its point, nearest first; a spot is free when it lies
// inside the frame, overlaps no label or marker placed before it and is crossed by no
// line it must keep clear of (the path, obstacle outlines). A label with no free spot is
// left out and counted, never drawn over another. Boxes are screen pixels [x0, y0, x1, y1].

/** Grid cell size (screen px) of the placer's lookups. */
const CELL = 32;

/** @typedef {number[]} Box [x0, y0, x1, y1] */

export class Labels {
  /** @param {Box} bounds the frame labels must stay inside */
  constructor(bounds) {
    this.bounds = bounds;
    /** @type {Map<number, Box[]>} */ this.boxes = new Map();
    /** @type {Map<number, number[][]>} */ this.lines = new Map();
    /** Every box taken, in order (tests read them). @type {Box[]} */ this.taken = [];
    /** Labels left out for want of room. */
    this.dropped = 0;
    // The frame in cells, one cell of slack: far outside it nothing is placed, so a long
    // line costs the cells it crosses in the frame only.
    this.c0 = [Math.floor(bounds[0] / CELL) - 1, Math.floor(bounds[1] / CELL) - 1];
    this.c1 = [Math.floor(bounds[2] / CELL) + 1, Math.floor(bounds[3] / CELL) + 1];
  }

  /** @param {number} x0 @param {number} y0 @param {number} x1 @param {number} y1 @param {(k: number) => void} f */
  cells(x0, y0, x1, y1, f) {
    const [lx, ly] = this.c0,
      [hx, hy] = this.c1;
    const cx0 = Math.max(lx, Math.floor(x0 / CELL)),
      cx1 = Math.min(hx, Math.floor(x1 / CELL));
    const cy0 = Math.max(ly, Math.floor(y0 / CELL)),
      cy1 = Math.min(hy, Math.floor(y1 / CELL));
    for (let cy = cy0; cy <= cy1; cy++) for (let cx = cx0; cx <= cx1; cx++) f(cy * 65536 + cx);
  }

  /** Keep a box free (a marker, a label drawn elsewhere). @param {Box} b */
  reserve(b) {
    this.taken.push(b);
    this.cells(b[0], b[1], b[2], b[3], (k) => {
      const l = this.boxes.get(k);
      if (l) l.push(b);
      else this.boxes.set(k, [b]);
    });
  }

  /** Keep labels off the segment a–b (screen px). @param {number} ax @param {number} ay @param {number} bx @param {number} by */
  avoid(ax, ay, bx, by) {
    const s = [ax, ay, bx, by];
    this.cells(Math.min(ax, bx), Math.min(ay, by), Math.max(ax, bx), Math.max(ay, by), (k) => {
      const l = this.lines.get(k);
      if (l) l.push(s);
      else this.lines.set(k, [s]);
    });
  }

  /** Whether box b is free. @param {Box} b */
  free(b) {
    const f = this.bounds;
    if (b[0] < f[0] || b[1] < f[1] || b[2] > f[2] || b[3] > f[3]) return false;
    // Plain loops: this runs for every spot of every label of every frame.
    const cx0 = Math.floor(b[0] / CELL),
      cx1 = Math.floor(b[2] / CELL);
    for (let cy = Math.floor(b[1] / CELL), cy1 = Math.floor(b[3] / CELL); cy <= cy1; cy++)
      for (let cx = cx0; cx <= cx1; cx++) {
        const k = cy * 65536 + cx;
        const boxes = this.boxes.get(k);
        if (boxes) for (let i = 0; i < boxes.length; i++) if (overlaps(boxes[i], b)) return false;
        const lines = this.lines.get(k);
        if (lines) for (let i = 0; i < lines.length; i++) if (segmentHitsBox(lines[i], b)) return false;
      }
    return true;
  }

  /**
   * Place a w × h label beside screen point (x, y), at least `gap` px from it (a marker's
   * radius); returns its box, or null (left out, counted).
   * @param {number} x @param {number} y @param {number} w @param {number} h @param {number} [gap]
   * @returns {Box|null}
   */
  place(x, y, w, h, gap = 4) {
    for (const d of [gap, gap + 10, gap + 24]) {
      const k = d * 0.7; // the diagonal spots' corner sits on the circle of radius d
      // Right-above first (the paper's habit), then the other diagonals, then the sides.
      const xs = [k, k, -k - w, -k - w, d, -d - w, -w / 2, -w / 2];
      const ys = [-k - h, k, -k - h, k, -h / 2, -h / 2, -d - h, d];
      for (let i = 0; i < 8; i++) {
        const b = [x + xs[i], y + ys[i], x + xs[i] + w, y + ys[i] + h];
        if (this.free(b)) {
          this.reserve(b);
          return b;
        }
      }
    }
    this.dropped++;
    return null;
  }
}

/** @param {Box} a @param {Box} b */
export function overlaps(a, b) {
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

/** Whether segment s = [ax, ay, bx, by] meets box b (Liang–Barsky clipping). @param {number[]} s @param {Box} b */
export function segmentHitsBox(s, b) {
  const [ax, ay, bx, by] = s;
  const dx = bx - ax,
    dy = by - ay;
  let t0 = 0,
    t1 = 1;
  for (const [p, q] of [
    [-dx, ax - b[0]],
    [dx, b[2] - ax],
    [-dy, ay - b[1]],
    [dy, b[3] - ay],
  ]) {
    if (p === 0) {
      if (q < 0) return false;
    } else {
      const r = q / p;
      if (p < 0) {
        if (r > t1) return false;
        if (r > t0) t0 = r;
      } else {
        if (r < t0) return false;
        if (r < t1) t1 = r;
      }
    }
  }
  return true;
}

// The frame being drawn. The app's draw starts one (`startFrame`); the teaching overlay,
// drawn last in the same frame, places its tags in it (`overlayFrame`). A host without the
// app's renderer (the teaching panel's fixture) gets a fresh placer for each overlay.
/** @type {Labels|null} */
let current = null;
let fresh = false;

/** A new frame of labels inside `bounds`. @param {Box} bounds */
export function startFrame(bounds) {
  current = new Labels(bounds);
  fresh = true;
  return current;
}

/**
 * The placer for an overlay: the frame the app's renderer started for this draw, else a new
 * one with `reserved` boxes kept free. @param {Box[]} reserved @param {Box} bounds
 */
export function overlayFrame(reserved, bounds) {
  if (!fresh || !current) {
    current = new Labels(bounds);
    for (const r of reserved) current.reserve(r);
  }
  fresh = false;
  return current;
}

/** The placer of the frame drawn last (null before any). */
export function lastFrame() {
  return current;
}
