// @ts-check
// Canvas helpers for the teaching overlay. Everything is drawn in screen space through the
// app's view transform, with a light halo under each stroke so it reads on photos and
// white. Text tags go through one placer per frame (../labels.js, shared with the app's
// node labels), so no two labels ever overlap.
import { overlayFrame } from '../labels.js';

/** @typedef {import('../labels.js').Labels} Labels */

/** @typedef {[number, number]} Pt */
/** @typedef {{toScreen: (x: number, y: number) => [number, number], scale: number}} View */

export const COLORS = {
  forward: '#1f6feb',
  reverse: '#d97706',
  dijkstra: '#0f9d8a',
  start: '#6b7280',
  path: '#16a34a',
  forbidden: '#dc2626',
  sees: '#16a34a',
  paper: '#d97706',
  exact: '#1f6feb',
  disagree: '#c026d3',
  disagreeGlow: '#e08ef0',
  halo: 'rgba(255,255,255,0.85)',
  ink: '#111827',
};

/**
 * A segment with a light halo.
 * @param {CanvasRenderingContext2D} g
 * @param {View} v
 * @param {Pt} a
 * @param {Pt} b
 * @param {string} color
 * @param {number} width
 * @param {number[]} [dash]
 */
export function line(g, v, a, b, color, width, dash = []) {
  const [x0, y0] = v.toScreen(a[0], a[1]);
  const [x1, y1] = v.toScreen(b[0], b[1]);
  g.save();
  g.lineCap = 'round';
  g.setLineDash(dash);
  g.strokeStyle = COLORS.halo;
  g.lineWidth = width + 3;
  g.beginPath();
  g.moveTo(x0, y0);
  g.lineTo(x1, y1);
  g.stroke();
  g.strokeStyle = color;
  g.lineWidth = width;
  g.stroke();
  g.restore();
}

/**
 * A polyline through node indices.
 * @param {CanvasRenderingContext2D} g @param {View} v @param {Pt[]} nodes @param {number[]} idx
 * @param {string} color @param {number} width @param {number[]} [dash]
 */
export function polyline(g, v, nodes, idx, color, width, dash = []) {
  for (let i = 0; i + 1 < idx.length; i++) {
    const a = nodes[idx[i]];
    const b = nodes[idx[i + 1]];
    if (a && b) line(g, v, a, b, color, width, dash);
  }
}

/**
 * A filled dot (r in screen px).
 * @param {CanvasRenderingContext2D} g @param {View} v @param {Pt} p @param {string} color @param {number} r
 */
export function dot(g, v, p, color, r) {
  const [x, y] = v.toScreen(p[0], p[1]);
  g.save();
  g.fillStyle = color;
  g.strokeStyle = COLORS.halo;
  g.lineWidth = 2;
  g.beginPath();
  g.arc(x, y, r, 0, Math.PI * 2);
  g.fill();
  g.stroke();
  g.restore();
}

/**
 * A ring around a point.
 * @param {CanvasRenderingContext2D} g @param {View} v @param {Pt} p @param {string} color @param {number} r
 */
export function ring(g, v, p, color, r) {
  const [x, y] = v.toScreen(p[0], p[1]);
  g.save();
  g.strokeStyle = COLORS.halo;
  g.lineWidth = 5;
  g.beginPath();
  g.arc(x, y, r, 0, Math.PI * 2);
  g.stroke();
  g.strokeStyle = color;
  g.lineWidth = 2.5;
  g.stroke();
  g.restore();
}

/**
 * A cross (detection point).
 * @param {CanvasRenderingContext2D} g @param {View} v @param {Pt} p @param {string} color @param {number} r
 */
export function cross(g, v, p, color, r) {
  const [x, y] = v.toScreen(p[0], p[1]);
  g.save();
  for (const [c, w] of [
    [COLORS.halo, 5],
    [color, 2.5],
  ]) {
    g.strokeStyle = /** @type {string} */ (c);
    g.lineWidth = /** @type {number} */ (w);
    g.beginPath();
    g.moveTo(x - r, y - r);
    g.lineTo(x + r, y + r);
    g.moveTo(x + r, y - r);
    g.lineTo(x - r, y + r);
    g.stroke();
  }
  g.restore();
}

/** The frame's label placer (shared with the app's renderer: ../labels.js). @type {Labels|null} */
let frame = null;

/**
 * Start an overlay's labels: in the frame the app's renderer began for this draw (its node
 * labels and S/G markers already placed), else in a new one keeping `reserved` boxes free.
 * @param {number[][]} [reserved] @param {number[]} [bounds] the frame labels stay inside
 */
export function beginLabels(reserved = [], bounds = [-1e9, -1e9, 1e9, 1e9]) {
  frame = overlayFrame(reserved, bounds);
}

/** The label boxes placed so far this frame (for tests). */
export function placedLabels() {
  return (frame?.taken ?? []).map((b) => b.slice());
}

/** Tag text size: a line of 12 px text and its halo. */
const TAG_H = 16;

/**
 * A text tag beside a point, at the first free spot around it (see ../labels.js: inside
 * the frame, over no other label, marker or the path); a tag with no free spot is left
 * out rather than drawn over another.
 * @param {CanvasRenderingContext2D} g @param {View} v @param {Pt} p @param {string} text @param {string} color
 * @returns {boolean} whether it was drawn
 */
export function tag(g, v, p, text, color) {
  const [x, y] = v.toScreen(p[0], p[1]);
  frame ??= overlayFrame([], [-1e9, -1e9, 1e9, 1e9]);
  g.save();
  g.font = '600 12px system-ui, sans-serif';
  const w = g.measureText(text).width + 6;
  const box = frame.place(x, y, w, TAG_H, 7);
  if (!box) {
    g.restore();
    return false;
  }
  g.textBaseline = 'bottom';
  g.lineWidth = 4;
  g.strokeStyle = COLORS.halo;
  g.strokeText(text, box[0] + 3, box[3] - 1);
  g.fillStyle = color;
  g.fillText(text, box[0] + 3, box[3] - 1);
  g.restore();
  return true;
}

/**
 * Pointer hit testing (screen pixels): the index of the point nearest `at` within `max`, or -1.
 * @param {Pt} at @param {Pt[]} pts @param {number} max
 */
export function nearPoint(at, pts, max) {
  let best = -1;
  let bd = max;
  pts.forEach((p, i) => {
    const d = Math.hypot(p[0] - at[0], p[1] - at[1]);
    if (d < bd) {
      bd = d;
      best = i;
    }
  });
  return best;
}

/**
 * Pointer hit testing (screen pixels): the index of the segment nearest `at` within `max`, or -1.
 * @param {Pt} at @param {[Pt, Pt][]} segs @param {number} max
 */
export function nearSegment(at, segs, max) {
  let best = -1;
  let bd = max;
  segs.forEach(([a, b], i) => {
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const l2 = dx * dx + dy * dy;
    const t = l2 > 0 ? Math.max(0, Math.min(1, ((at[0] - a[0]) * dx + (at[1] - a[1]) * dy) / l2)) : 0;
    const d = Math.hypot(at[0] - (a[0] + t * dx), at[1] - (a[1] + t * dy));
    if (d < bd) {
      bd = d;
      best = i;
    }
  });
  return best;
}

/**
 * A translucent polygon.
 * @param {CanvasRenderingContext2D} g @param {View} v @param {Pt[]} poly @param {string} fill @param {string} stroke
 */
export function polygon(g, v, poly, fill, stroke) {
  if (poly.length < 2) return;
  g.save();
  g.beginPath();
  poly.forEach((p, i) => {
    const [x, y] = v.toScreen(p[0], p[1]);
    if (i === 0) g.moveTo(x, y);
    else g.lineTo(x, y);
  });
  g.closePath();
  g.fillStyle = fill;
  g.fill();
  g.strokeStyle = stroke;
  g.lineWidth = 2;
  g.stroke();
  g.restore();
}

/**
 * The full line through a and b, clipped to a long span around them (a half-plane's edge).
 * @param {CanvasRenderingContext2D} g @param {View} v @param {Pt} a @param {Pt} b @param {string} color
 */
export function extendedLine(g, v, a, b, color) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len = Math.hypot(dx, dy) || 1;
  const span = 2000 / Math.max(v.scale, 1e-6);
  const p = /** @type {Pt} */ ([a[0] - (dx / len) * span, a[1] - (dy / len) * span]);
  const q = /** @type {Pt} */ ([a[0] + (dx / len) * span, a[1] + (dy / len) * span]);
  line(g, v, p, q, color, 1.2, [6, 5]);
}

/**
 * "O1" at obstacle i of the plan (the engine's numbering, as the text names it).
 * @param {CanvasRenderingContext2D} g @param {View} v @param {{obstacles: Pt[][]}} plan @param {number} i
 */
export function obstacleTag(g, v, plan, i) {
  const poly = plan.obstacles[i];
  if (!poly || !poly.length) return;
  const c = /** @type {Pt} */ ([0, 1].map((k) => poly.reduce((t, p) => t + p[k], 0) / poly.length));
  tag(g, v, c, `O${i + 1}`, COLORS.forbidden);
}
