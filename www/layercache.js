// @ts-check
// The map's static layer kept as device pixels (render.js draws it): a frame whose layer
// key is the one kept blits the pixels instead of painting the layer again. What the key
// holds (what the layer's pixels depend on) is render.js's, beside what it paints.

/**
 * The cache's switch and counters: `enabled` is the browser tests' switch, to compare the
 * picture with and without it; `copies` and `blits` count how often the layer was kept
 * and reused.
 */
export const staticCache = { enabled: true, copies: 0, blits: 0 };

/**
 * The context's drawing state a later layer may read without setting it (an overlay's
 * stroke, a label's alignment): kept with the pixels and set again after a blit, so that
 * what follows draws as it would after painting. (Each frame starts from the same state,
 * render.js `draw` saving and restoring it, so the layer leaves the same state whenever
 * its key is the same.)
 */
const STATE = /** @type {const} */ ([
  ...['fillStyle', 'strokeStyle', 'lineWidth', 'lineCap', 'lineJoin', 'miterLimit', 'lineDashOffset'],
  ...['globalAlpha', 'globalCompositeOperation', 'shadowBlur', 'shadowColor', 'shadowOffsetX', 'shadowOffsetY'],
  ...['imageSmoothingEnabled', 'font', 'textAlign', 'textBaseline', 'filter'],
]);

/** What the cache holds: the pixels, their key, what painting returned and the state it left; the last frame's key. */
const held = {
  /** @type {OffscreenCanvas|null} */ canvas: null,
  /** @type {unknown[]|null} */ key: null,
  /** @type {unknown} */ value: null,
  /** @type {Record<string, unknown>} */ state: {},
  /** @type {number[]} */ dash: [],
  /** @type {unknown[]|null} */ last: null,
};

/** @param {unknown[]} a @param {unknown[]|null} b */
const sameKey = (a, b) => !!b && a.length === b.length && a.every((v, i) => v === b[i]);

/**
 * The layer `paint` draws over the whole canvas (every device pixel, opaque), or its kept
 * pixels when `key` (compared item by item, ===) is the one kept; returns what `paint`
 * returned. A null key is never cached (an export).
 * @template T
 * @param {CanvasRenderingContext2D} ctx @param {unknown[]|null} key @param {() => T} paint
 * @returns {T}
 */
export function keptLayer(ctx, key, paint) {
  if (!staticCache.enabled) key = null;
  const state = /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (ctx));
  if (key && held.canvas && sameKey(key, held.key)) {
    // Every device pixel replaced ('copy'), whatever the context was left with.
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.globalAlpha = 1;
    ctx.globalCompositeOperation = 'copy';
    ctx.shadowColor = 'transparent';
    ctx.filter = 'none';
    ctx.drawImage(held.canvas, 0, 0);
    for (const k of STATE) state[k] = held.state[k];
    ctx.setLineDash(held.dash);
    staticCache.blits++;
    return /** @type {T} */ (held.value);
  }
  const value = paint();
  // Copied once its key held for a second frame: a pan, a zoom or a dragged obstacle changes
  // it every frame, and would pay for the copy without using it.
  if (key && sameKey(key, held.last)) {
    const { width, height } = ctx.canvas;
    if (held.canvas?.width !== width || held.canvas.height !== height) held.canvas = new OffscreenCanvas(width, height);
    const g = /** @type {OffscreenCanvasRenderingContext2D} */ (held.canvas.getContext('2d'));
    g.globalCompositeOperation = 'copy'; // an exact copy, the old pixels dropped
    g.drawImage(ctx.canvas, 0, 0);
    held.key = key;
    held.value = value;
    held.state = Object.fromEntries(STATE.map((k) => [k, state[k]]));
    held.dash = ctx.getLineDash();
    staticCache.copies++;
  }
  held.last = key;
  return value;
}
