// @ts-check
// The view transform, in CSS pixels: screen x = x · scale + tx; screen y = y · scale + ty
// for maps with y down (the pixel-area frame), ty − y · scale for maps whose scene says
// `"y_up": true` (the paper's own figures).

export class View {
  constructor() {
    this.scale = 1;
    this.tx = 0;
    this.ty = 0;
    /** World y points up the screen (the scene's `y_up`). */
    this.yUp = false;
    this.width = 1; // CSS pixels of the canvas
    this.height = 1;
    this.dpr = 1;
  }

  /** @param {number} x @param {number} y */
  toScreen(x, y) {
    return [x * this.scale + this.tx, (this.yUp ? -y : y) * this.scale + this.ty];
  }

  /** @param {number} sx @param {number} sy */
  toWorld(sx, sy) {
    const y = (sy - this.ty) / this.scale;
    return [(sx - this.tx) / this.scale, this.yUp ? -y : y];
  }

  /**
   * The world → device-pixel matrix [a, b, c, d, e, f] for `setTransform`, at `dpr`
   * device pixels per CSS pixel.
   * @param {number} [dpr]
   * @returns {[number, number, number, number, number, number]}
   */
  matrix(dpr = this.dpr) {
    const s = dpr * this.scale;
    return [s, 0, 0, this.yUp ? -s : s, dpr * this.tx, dpr * this.ty];
  }

  /**
   * Fit a world rectangle in the canvas, leaving room for the toolbar on top.
   * @param {number} w @param {number} h @param {number} [top] CSS pixels kept free at the top (the toolbar)
   */
  fit(w, h, top = 60) {
    const pad = 18,
      bottom = 48;
    const aw = Math.max(40, this.width - 2 * pad),
      ah = Math.max(40, this.height - top - bottom);
    this.scale = Math.min(aw / Math.max(w, 1), ah / Math.max(h, 1));
    this.tx = (this.width - w * this.scale) / 2;
    // y up: world y = 0 is the bottom edge of the fitted box.
    this.ty = top + (ah - h * this.scale) / 2 + (this.yUp ? h * this.scale : 0);
  }

  /**
   * Fit the world box [x0, y0, x1, y1] in the canvas (a map's known area, or [0, 0, w, h]),
   * leaving room for the toolbar on top.
   * @param {number[]} box @param {number} [top] CSS pixels kept free at the top
   */
  fitBox(box, top = 60) {
    const [x0, y0, x1, y1] = box;
    this.fit(x1 - x0, y1 - y0, top);
    // fit() put the box's corner (0, 0) where the box's corner goes: move it to (x0, y0).
    this.tx -= x0 * this.scale;
    this.ty -= (this.yUp ? -y0 : y0) * this.scale;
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
