// @ts-check
// Exports for slides: the map as drawn (every visible layer and teaching overlay, labels
// placed inside the frame by the one placer, labels.js), framed without the page around
// it, with an optional title above and, below, a legend (what the lines mean, with both
// lengths when the paper's test is overlaid) and a caption. Two frames: the map at its
// zoom on screen, or a 16:9 slide (1280 × 720 CSS px, the map fitted in it). The PNG is
// that frame at any scale; the SVG is the same drawing recorded as elements (svg.js).
import { draw } from './render.js';
import { lastFrame } from './labels.js';
import { SvgRecorder } from './svg.js';
import { lengthText } from './units.js';

/**
 * @typedef {import('./view.js').View} View
 * @typedef {import('./types.js').Scene} Scene
 * @typedef {import('./types.js').PlanView} PlanView
 * @typedef {import('./render.js').RenderState} RenderState
 * @typedef {import('./render.js').LegendEntry} LegendEntry
 * @typedef {{title?: string, caption?: string, slide?: boolean}} SlideOptions
 * @typedef {{text: string, x: number, y: number, font: string}} Line
 * @typedef {{view: View, width: number, height: number, labelBounds: number[], lines: Line[],
 *   legend: {x: number, y: number, entry: LegendEntry}[], legendFont: string}} Layout
 */

/** CSS pixels kept around the map: room for the S/G markers and labels. */
const MARGIN = 28;
/** The 16:9 slide, in CSS pixels (a PNG at 2× is 2560 × 1440). */
export const SLIDE = { width: 1280, height: 720 };
const FONTS = {
  title: '700 22px system-ui, sans-serif',
  slideTitle: '700 30px system-ui, sans-serif',
  legend: '600 14px system-ui, sans-serif',
  slideLegend: '600 17px system-ui, sans-serif',
  caption: '14px system-ui, sans-serif',
  slideCaption: '18px system-ui, sans-serif',
};
const SWATCH = 28;

const measurer = /** @type {OffscreenCanvasRenderingContext2D} */ (new OffscreenCanvas(1, 1).getContext('2d'));
/** @param {string} font @param {string} t */
function width(font, t) {
  measurer.font = font;
  return measurer.measureText(t).width;
}
/** @param {string} font */
const size = (font) => Number(/([\d.]+)px/.exec(font)?.[1] ?? 14);

/**
 * The world box an export frames: the map, the start and goal, the band around obstacles.
 * @param {Scene} scene @param {PlanView|null} plan
 */
function worldBox(scene, plan) {
  let x0 = Math.min(0, scene.start[0], scene.goal[0]);
  let x1 = Math.max(scene.width, scene.start[0], scene.goal[0]);
  let y0 = Math.min(0, scene.start[1], scene.goal[1]);
  let y1 = Math.max(scene.height, scene.start[1], scene.goal[1]);
  // A loop, not a spread: a large plan's corners overflow the call stack as arguments.
  if (plan)
    for (let i = 0; i + 1 < plan.inflated.xy.length; i += 2) {
      const x = plan.inflated.xy[i],
        y = plan.inflated.xy[i + 1];
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
    }
  return { x0, x1, y0, y1 };
}

/**
 * Words in lines no wider than `max` (a word wider than that is a line of its own).
 * @param {string} text @param {string} font @param {number} max
 */
export function wrap(text, font, max) {
  /** @type {string[]} */
  const lines = [];
  let line = '';
  for (const word of text.trim().split(/\s+/)) {
    if (!word) continue;
    const next = line ? `${line} ${word}` : word;
    if (line && width(font, next) > max) {
      lines.push(line);
      line = word;
    } else line = next;
  }
  if (line) lines.push(line);
  return lines;
}

/**
 * What the legend says: each overlay's own entries (the paper-vs-exact comparison gives
 * both paths with their lengths), else the path and its length.
 * @param {RenderState} state
 * @returns {LegendEntry[]}
 */
export function legendOf(state) {
  const own = state.overlays.flatMap((o) => o.legend?.() ?? []);
  if (own.length) return own;
  const p = state.plan;
  if (!p || !p.reachable || !state.layers.path || state.overlays.some((o) => o.hidesPath?.())) return [];
  return [{ color: '#7c3aed', text: `shortest path ${lengthText(state.scene, p.length)}` }];
}

/**
 * Where everything of an export goes, in CSS pixels: the title's lines on top, the map
 * (its own view), the legend's entries in rows and the caption's lines below.
 * @param {View} like the screen's view (zoom, orientation) @param {RenderState} state
 * @param {SlideOptions} opts @param {number} dpr device pixels per CSS pixel
 * @returns {Layout}
 */
export function exportLayout(like, state, opts, dpr = 1) {
  const slide = !!opts.slide;
  const box = worldBox(state.scene, state.plan);
  const ww = Math.max(box.x1 - box.x0, 1e-9),
    wh = Math.max(box.y1 - box.y0, 1e-9);
  const pad = slide ? 36 : 16;
  // Without a slide the frame is the map at its zoom on screen; the text wraps to it.
  const mapW0 = ww * like.scale + 2 * MARGIN;
  const W = slide ? SLIDE.width : Math.max(Math.ceil(mapW0), 320);
  const textW = W - 2 * pad;
  const fTitle = slide ? FONTS.slideTitle : FONTS.title;
  const fLegend = slide ? FONTS.slideLegend : FONTS.legend;
  const fCaption = slide ? FONTS.slideCaption : FONTS.caption;
  /** @type {Line[]} */
  const lines = [];
  let y = opts.title?.trim() ? pad : 0;
  for (const t of opts.title?.trim() ? wrap(opts.title, fTitle, textW) : []) {
    lines.push({ text: t, x: pad, y, font: fTitle });
    y += Math.ceil(size(fTitle) * 1.3);
  }
  const top = y;
  // The legend's rows and the caption's lines, measured first so the map gets the rest.
  const rowH = Math.ceil(size(fLegend) * 1.7);
  /** @type {{x: number, row: number, entry: LegendEntry}[]} */
  const placed = [];
  let x = pad,
    row = 0;
  for (const entry of legendOf(state)) {
    const w = SWATCH + 8 + width(fLegend, entry.text);
    if (x > pad && x + w > W - pad) {
      row++;
      x = pad;
    }
    placed.push({ x, row, entry });
    x += w + 26;
  }
  const legendH = placed.length ? (row + 1) * rowH + 6 : 0;
  const caption = opts.caption?.trim() ? wrap(opts.caption, fCaption, textW) : [];
  const capLine = Math.ceil(size(fCaption) * 1.4);
  const bottom = legendH + (caption.length ? caption.length * capLine + 6 : 0) + (legendH || caption.length ? pad : 0);
  const H0 = slide ? SLIDE.height : 0;
  // The map's box: at the screen's zoom, or fitted in what the slide leaves.
  const scale = slide
    ? Math.max(1e-9, Math.min((W - 2 * MARGIN) / ww, (H0 - top - bottom - 2 * MARGIN) / wh))
    : like.scale;
  const mapW = ww * scale + 2 * MARGIN,
    mapH = wh * scale + 2 * MARGIN;
  const H = slide ? H0 : Math.ceil(top + mapH + bottom);
  const mapX = (W - mapW) / 2;
  const mapY = slide ? top + (H - top - bottom - mapH) / 2 : top;
  const v = /** @type {View} */ (Object.assign(Object.create(Object.getPrototypeOf(like)), like));
  v.dpr = dpr;
  v.width = W;
  v.height = H;
  v.scale = scale;
  v.tx = mapX + MARGIN - box.x0 * scale;
  v.ty = v.yUp ? mapY + MARGIN + box.y1 * scale : mapY + MARGIN - box.y0 * scale;
  let yb = mapY + mapH + (placed.length ? 6 : 0);
  const legend = placed.map((p) => ({ x: p.x, y: yb + p.row * rowH + rowH / 2, entry: p.entry }));
  yb += legendH;
  for (const t of caption) {
    lines.push({ text: t, x: pad, y: yb, font: fCaption });
    yb += capLine;
  }
  const labelBounds = [mapX, mapY, mapX + mapW, mapY + mapH];
  return { view: v, width: W, height: H, labelBounds, lines, legend, legendFont: fLegend };
}

/**
 * Draw the export: the map through `draw`, then the title, legend and caption.
 * @param {CanvasRenderingContext2D} g @param {Layout} lay @param {RenderState} state
 * @returns {number} labels left out for want of room
 */
function paint(g, lay, state) {
  draw(g, lay.view, {
    ...state,
    selected: -1,
    hover: null,
    draft: null,
    draftCursor: null,
    exporting: true,
    labelBounds: lay.labelBounds,
  });
  const dropped = lastFrame()?.dropped ?? 0;
  const k = lay.view.dpr;
  g.setTransform(k, 0, 0, k, 0, 0);
  g.textAlign = 'start';
  g.textBaseline = 'top';
  g.fillStyle = '#0f172a';
  for (const l of lay.lines) {
    g.font = l.font;
    g.fillText(l.text, l.x, l.y);
  }
  for (const { x, y, entry } of lay.legend) {
    g.beginPath();
    g.moveTo(x, y);
    g.lineTo(x + SWATCH, y);
    g.strokeStyle = entry.color;
    g.lineWidth = 4;
    g.lineCap = 'round';
    g.setLineDash(entry.dash ? [7, 5] : []);
    g.stroke();
    g.setLineDash([]);
    g.font = lay.legendFont;
    g.textBaseline = 'middle';
    g.fillStyle = '#0f172a';
    g.fillText(entry.text, x + SWATCH + 8, y);
  }
  return dropped;
}

/**
 * The export as a PNG at `factor` × its CSS size.
 * @param {View} like @param {RenderState} state @param {number} factor @param {SlideOptions} [opts]
 * @returns {Promise<{blob: Blob, dropped: number, width: number, height: number}>}
 */
export async function scenePNG(like, state, factor, opts = {}) {
  const lay = exportLayout(like, state, opts, factor);
  const c = new OffscreenCanvas(Math.round(lay.width * factor), Math.round(lay.height * factor));
  const g = /** @type {OffscreenCanvasRenderingContext2D} */ (c.getContext('2d', { alpha: false }));
  const dropped = paint(/** @type {any} */ (g), lay, state);
  return { blob: await c.convertToBlob({ type: 'image/png' }), dropped, width: c.width, height: c.height };
}

/**
 * The export as an SVG document: the same drawing recorded as elements, text as text.
 * @param {View} like @param {RenderState} state @param {SlideOptions} [opts]
 * @returns {{svg: string, dropped: number}}
 */
export function sceneSVG(like, state, opts = {}) {
  const lay = exportLayout(like, state, opts, 1);
  const rec = new SvgRecorder();
  const dropped = paint(/** @type {any} */ (rec), lay, state);
  return { svg: rec.document(lay.width, lay.height), dropped };
}
