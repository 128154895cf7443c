// @ts-check
// The view transform: screen = world · scale + (tx, ty), in CSS pixels.

export class View {
  constructor() {
    this.scale = 1;
    this.tx = 0;
    this.ty = 0;
    this.width = 1; // CSS pixels of the canvas
    this.height = 1;
    this.dpr = 1;
  }

  /** @param {number} x @param {number} y */
  toScreen(x, y) {
    return [x * this.scale + this.tx, y * this.scale + this.ty];
  }

  /** @param {number} sx @param {number} sy */
  toWorld(sx, sy) {
    return [(sx - this.tx) / this.scale, (sy - this.ty) / this.scale];
  }

  /**
   * Fit a world rectangle in the canvas, leaving room for the toolbar on top.
   * @param {number} w @param {number} h @param {number} [top] CSS pixels kept free at the top (the toolbar)
   */
  fit(w, h, top = 60) {
    const pad = 18, bottom = 48;
    const aw = Math.max(40, this.width - 2 * pad), ah = Math.max(40, this.height - top - bottom);
    this.scale = Math.min(aw / Math.max(w, 1), ah / Math.max(h, 1));
    this.tx = (this.width - w * this.scale) / 2;
    this.ty = top + (ah - h * this.scale) / 2;
  }

  /** Zoom by `factor` keeping screen point (sx, sy) still. @param {number} sx @param {number} sy @param {number} factor */
  zoomAt(sx, sy, factor) {
    const next = Math.min(200, Math.max(0.01, this.scale * factor));
    const f = next / this.scale;
    this.tx = sx - (sx - this.tx) * f;
    this.ty = sy - (sy - this.ty) * f;
    this.scale = next;
  }

  /** @param {number} dx @param {number} dy */
  pan(dx, dy) {
    this.tx += dx;
    this.ty += dy;
  }
}
