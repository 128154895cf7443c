// @ts-check
// The one capping rule for dense layers (the visibility graph, the forbidden paths): above
// MAX_DRAWN segments a layer draws a sample, the segments nearest the view's centre first,
// and says so ("Visibility graph: showing 2,000 of 120,000 edges, nearest the view's
// centre"), so a big map stays drawable and the picture never pretends to be whole.
// Which segments exist is the engine's; this only chooses which of them to draw.

/** Most segments one dense layer draws (one constant for every dense layer). */
export const MAX_DRAWN = 2000;

/** @typedef {import('./view.js').View} View */

/** The last sample: recomputed only when the pairs or the view change. */
const cache = new WeakMap();

/**
 * At most `max` of the node pairs `pairs` (flat `[a, b, …]` into `nodes`), nearest the
 * view's centre first (by the distance from the centre to the segment), and the count
 * before capping. Below the cap the pairs are returned as they are.
 * @param {ArrayLike<number>} nodes flat [x, y, …] @param {Uint32Array} pairs @param {View} view
 * @returns {{pairs: Uint32Array, total: number}}
 */
export function capNearest(nodes, pairs, view, max = MAX_DRAWN) {
  const total = pairs.length / 2;
  if (total <= max) return { pairs, total };
  const [cx, cy] = view.toWorld(view.width / 2, view.height / 2);
  const key = `${cx},${cy},${max}`;
  const hit = cache.get(pairs);
  if (hit && hit.key === key && hit.nodes === nodes) return hit.out;
  const d = new Float64Array(total);
  for (let i = 0; i < total; i++) {
    const a = pairs[2 * i],
      b = pairs[2 * i + 1];
    d[i] = distToSegment(cx, cy, nodes[2 * a], nodes[2 * a + 1], nodes[2 * b], nodes[2 * b + 1]);
  }
  const order = Array.from({ length: total }, (_, i) => i).sort((i, j) => d[i] - d[j]);
  const out = new Uint32Array(2 * max);
  for (let k = 0; k < max; k++) {
    out[2 * k] = pairs[2 * order[k]];
    out[2 * k + 1] = pairs[2 * order[k] + 1];
  }
  const result = { pairs: out, total };
  cache.set(pairs, { key, nodes, out: result });
  return result;
}

/** Squared distance from (px, py) to segment a–b (for ordering only). @param {number} px @param {number} py @param {number} ax @param {number} ay @param {number} bx @param {number} by */
function distToSegment(px, py, ax, ay, bx, by) {
  const dx = bx - ax,
    dy = by - ay;
  const len = dx * dx + dy * dy;
  const t = len > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len)) : 0;
  const ex = ax + t * dx - px,
    ey = ay + t * dy - py;
  return ex * ex + ey * ey;
}

/** The note of a capped layer: "Forbidden paths: showing 2,000 of 120,000 segments, nearest the view's centre". @param {string} layer @param {number} shown @param {number} total */
export function capNote(layer, shown, total) {
  const n = (/** @type {number} */ v) => v.toLocaleString('en-US');
  return `${layer}: showing ${n(shown)} of ${n(total)} segments, nearest the view’s centre`;
}

/**
 * Write the capped layers' notes in the view's lower-left corner (screen coordinates).
 * @param {CanvasRenderingContext2D} ctx @param {View} view @param {string[]} notes
 */
export function drawCapNotes(ctx, view, notes) {
  if (!notes.length) return;
  ctx.font = '12px system-ui, sans-serif';
  ctx.textBaseline = 'alphabetic';
  ctx.textAlign = 'left';
  notes.forEach((t, i) => {
    const y = view.height - 12 - 16 * (notes.length - 1 - i);
    const w = ctx.measureText(t).width;
    ctx.fillStyle = 'rgba(255, 255, 255, 0.88)';
    ctx.fillRect(8, y - 12, w + 8, 16);
    ctx.fillStyle = '#0f172a';
    ctx.fillText(t, 12, y);
  });
}
