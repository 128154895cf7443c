// @ts-check
// A recorder with the part of CanvasRenderingContext2D that the map's drawing uses, writing
// SVG elements instead of pixels: the slide export's SVG is the same drawing as its PNG.

/** Measures text for the recorder in the page's own fonts. */
const measurer = /** @type {OffscreenCanvasRenderingContext2D} */ (new OffscreenCanvas(1, 1).getContext('2d'));

/** @param {string} t */
const esc = (t) => t.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
/** @param {number} v */
const num = (v) => (Math.round(v * 100) / 100).toString();

/**
 * The part of CanvasRenderingContext2D that `draw` and the teaching overlays use, writing
 * SVG elements instead of pixels (paths in output coordinates, so any transform works).
 */
export class SvgRecorder {
  constructor() {
    /** @type {string[]} */ this.out = [];
    /** @type {any[]} */ this.stack = [];
    this.m = [1, 0, 0, 1, 0, 0];
    this.d = '';
    this.fillStyle = '#000';
    this.strokeStyle = '#000';
    this.lineWidth = 1;
    this.lineCap = 'butt';
    this.lineJoin = 'miter';
    this.font = '10px sans-serif';
    this.textAlign = 'start';
    this.textBaseline = 'alphabetic';
    this.shadowColor = 'transparent';
    this.shadowBlur = 0;
    this.imageSmoothingEnabled = true;
    this.globalAlpha = 1;
    /** @type {number[]} */ this.dash = [];
    /** The last halo text, merged with its fill. @type {{key: string, at: number, stroke: string}|null} */
    this.halo = null;
  }
  /** @param {number} x @param {number} y */
  T(x, y) {
    const m = this.m;
    return `${num(m[0] * x + m[2] * y + m[4])} ${num(m[1] * x + m[3] * y + m[5])}`;
  }
  get k() {
    return Math.sqrt(Math.abs(this.m[0] * this.m[3] - this.m[1] * this.m[2]));
  }
  setTransform(/** @type {number[]} */ ...m) {
    this.m = m;
  }
  save() {
    const { out, stack, d, halo, ...rest } = this;
    this.stack.push({ ...rest, m: this.m.slice(), dash: this.dash.slice() });
  }
  restore() {
    const st = this.stack.pop();
    if (st) Object.assign(this, st);
  }
  setLineDash(/** @type {number[]} */ a) {
    this.dash = a.slice();
  }
  getLineDash() {
    return this.dash.slice();
  }
  beginPath() {
    this.d = '';
  }
  moveTo(/** @type {number} */ x, /** @type {number} */ y) {
    this.d += `M${this.T(x, y)}`;
  }
  lineTo(/** @type {number} */ x, /** @type {number} */ y) {
    this.d += `${this.d ? 'L' : 'M'}${this.T(x, y)}`;
  }
  closePath() {
    this.d += 'Z';
  }
  rect(/** @type {number} */ x, /** @type {number} */ y, /** @type {number} */ w, /** @type {number} */ h) {
    this.d += `M${this.T(x, y)}L${this.T(x + w, y)}L${this.T(x + w, y + h)}L${this.T(x, y + h)}Z`;
  }
  /** @param {number} x @param {number} y @param {number} r @param {number} a0 @param {number} a1 @param {boolean} [ccw] */
  arc(x, y, r, a0, a1, ccw = false) {
    const at = (/** @type {number} */ a) => this.T(x + r * Math.cos(a), y + r * Math.sin(a));
    const R = num(r * this.k);
    const flip = this.m[0] * this.m[3] - this.m[1] * this.m[2] < 0;
    let span = ccw ? a0 - a1 : a1 - a0;
    if (span >= 2 * Math.PI - 1e-9) {
      // A full circle: two half arcs.
      this.d += `${this.d ? 'L' : 'M'}${at(a0)}A${R} ${R} 0 1 ${flip ? 0 : 1} ${at(a0 + Math.PI)}A${R} ${R} 0 1 ${flip ? 0 : 1} ${at(a0)}`;
      return;
    }
    span = ((span % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
    const sweep = (ccw ? 0 : 1) ^ (flip ? 1 : 0);
    this.d += `${this.d ? 'L' : 'M'}${at(a0)}A${R} ${R} 0 ${span > Math.PI ? 1 : 0} ${sweep} ${at(a1)}`;
  }
  paint() {
    return this.globalAlpha < 1 ? ` opacity="${num(this.globalAlpha)}"` : '';
  }
  fill(/** @type {string} */ rule) {
    if (this.d)
      this.out.push(
        `<path d="${this.d}" fill="${esc(String(this.fillStyle))}"${rule === 'evenodd' ? ' fill-rule="evenodd"' : ''}${this.paint()}/>`,
      );
  }
  stroke() {
    if (!this.d) return;
    const k = this.k;
    const dash = this.dash.length ? ` stroke-dasharray="${this.dash.map((x) => num(x * k)).join(' ')}"` : '';
    this.out.push(
      `<path d="${this.d}" fill="none" stroke="${esc(String(this.strokeStyle))}" stroke-width="${num(this.lineWidth * k)}" stroke-linecap="${this.lineCap}" stroke-linejoin="${this.lineJoin}"${dash}${this.paint()}/>`,
    );
  }
  fillRect(/** @type {number} */ x, /** @type {number} */ y, /** @type {number} */ w, /** @type {number} */ h) {
    const d = this.d;
    this.d = '';
    this.rect(x, y, w, h);
    this.fill('nonzero');
    this.d = d;
  }
  /** Text measured as Chromium lays it out in the SVG (the same font on a canvas). @param {string} t */
  measureText(t) {
    measurer.font = this.font;
    return measurer.measureText(t);
  }
  /**
   * A text element; a halo (strokeText) followed by the same text filled (fillText) is one
   * element, stroked under its fill (paint-order), so each label is one box in the file.
   * @param {string} t @param {number} x @param {number} y @param {boolean} halo
   */
  text(t, x, y, halo) {
    const anchor =
      this.textAlign === 'center' ? 'middle' : this.textAlign === 'end' || this.textAlign === 'right' ? 'end' : 'start';
    const base = { middle: 'central', bottom: 'text-after-edge', top: 'text-before-edge' }[this.textBaseline] ?? 'auto';
    const [px, py] = this.T(x, y).split(' ');
    const stroke = `stroke="${esc(String(this.strokeStyle))}" stroke-width="${num(this.lineWidth * this.k)}" stroke-linejoin="round"`;
    // The canvas font as presentation attributes (a style attribute is inline CSS).
    const f = /^(italic\s+)?(?:(\d{3}|bold)\s+)?([\d.]+)px\s+(.+)$/.exec(this.font);
    const font = f
      ? `font-size="${num(Number(f[3]) * this.k)}"${f[2] ? ` font-weight="${f[2]}"` : ''}${f[1] ? ' font-style="italic"' : ''} font-family="${esc(f[4])}"`
      : 'font-size="10"';
    const key = `${t}|${px}|${py}|${font}|${anchor}|${base}`;
    const element = (/** @type {string} */ paint) =>
      `<text x="${px}" y="${py}" ${font} text-anchor="${anchor}" dominant-baseline="${base}" ${paint}>${esc(t)}</text>`;
    if (halo) {
      this.halo = { key, at: this.out.length, stroke };
      this.out.push(element(`fill="none" ${stroke}`));
      return;
    }
    const fill = `fill="${esc(String(this.fillStyle))}"`;
    if (this.halo && this.halo.key === key && this.halo.at === this.out.length - 1) {
      this.out[this.halo.at] = element(`${fill} ${this.halo.stroke} paint-order="stroke"`);
    } else this.out.push(element(fill));
    this.halo = null;
  }
  fillText(/** @type {string} */ t, /** @type {number} */ x, /** @type {number} */ y) {
    this.text(t, x, y, false);
  }
  strokeText(/** @type {string} */ t, /** @type {number} */ x, /** @type {number} */ y) {
    this.text(t, x, y, true);
  }
  /** A picture layer (the photo, binary, edges) embedded as a PNG. @param {CanvasImageSource} img @param {number} x @param {number} y @param {number} [w] @param {number} [h] */
  drawImage(img, x, y, w, h) {
    const iw = /** @type {any} */ (img).width,
      ih = /** @type {any} */ (img).height;
    const c = document.createElement('canvas');
    c.width = iw;
    c.height = ih;
    c.getContext('2d')?.drawImage(img, 0, 0);
    const m = this.m;
    this.out.push(
      `<image href="${c.toDataURL('image/png')}" x="${num(x)}" y="${num(y)}" width="${num(w ?? iw)}" height="${num(h ?? ih)}" transform="matrix(${m.map(num).join(' ')})" preserveAspectRatio="none"/>`,
    );
  }
  /** @param {number} w @param {number} h */
  document(w, h) {
    return [
      `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${w} ${h}" width="${w}" height="${h}">`,
      ...this.out,
      '</svg>',
    ].join('\n');
  }
}
