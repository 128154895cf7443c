// @ts-check
// A JS stand-in for the engine's vision stages, used ONLY while the wasm build lacks
// `Engine.detect` (engine.js checks). It follows the paper plainly: grayscale (formula 1),
// Otsu, edge pixels, boundary tracing with an 8-neighbour search, k-cosine (formula 4),
// Tc = cos(2·atan C) (formula 5) and non-maximum suppression within r.

/**
 * @param {Uint8Array} rgba @param {number} w @param {number} h
 * @param {{k?:number, c?:number, radius?:number, tb?:number, threshold?:'otsu'|number, polarity?:'dark'|'light'}} o
 */
export function detectRGBA(rgba, w, h, o) {
  const T = [performance.now()];
  const n = w * h;
  if (rgba.length < 4 * n) throw new Error('The image data is shorter than its size says.');
  const gray = new Uint8Array(n);
  for (let i = 0; i < n; i++) gray[i] = Math.round(0.299 * rgba[4 * i] + 0.587 * rgba[4 * i + 1] + 0.114 * rgba[4 * i + 2]);
  T.push(performance.now());
  const histogram = new Uint32Array(256);
  for (let i = 0; i < n; i++) histogram[gray[i]]++;
  const threshold = typeof o.threshold === 'number' ? o.threshold : otsu(histogram, n);
  const dark = o.polarity !== 'light';
  const binary = new Uint8Array(n);
  for (let i = 0; i < n; i++) binary[i] = (dark ? gray[i] <= threshold : gray[i] > threshold) ? 1 : 0;
  T.push(performance.now());
  // Edge pixels: obstacle pixels with a free 4-neighbour (where Sobel on the binary image is non-zero, inside).
  const edges = new Uint8Array(n);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = y * w + x;
      if (!binary[i]) continue;
      if (x === 0 || y === 0 || x === w - 1 || y === h - 1 || !binary[i - 1] || !binary[i + 1] || !binary[i - w] || !binary[i + w]) edges[i] = 1;
    }
  }
  T.push(performance.now());
  const tb = o.tb ?? Math.max(16, Math.round((w + h) / 40));
  const visited = new Uint8Array(n);
  const seen = new Uint8Array(n);
  /** @type {number[][]} */ const boundaries = [];
  const DX = [1, 1, 0, -1, -1, -1, 0, 1], DY = [0, 1, 1, 1, 0, -1, -1, -1];
  const fg = (/** @type {number} */ x, /** @type {number} */ y) => x >= 0 && y >= 0 && x < w && y < h && binary[y * w + x] === 1;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = y * w + x;
      if (!edges[i] || visited[i] || (x > 0 && binary[i - 1])) continue; // start on an outer boundary
      // Moore-neighbour tracing, entered from the west.
      const pts = [];
      let cx = x, cy = y, from = 4; // first look west, then clockwise (index order is clockwise, y down)
      const limit = 4 * n;
      for (let steps = 0; steps < limit; steps++) {
        pts.push(cx, cy);
        visited[cy * w + cx] = 1;
        let found = false;
        for (let t = 0; t < 8; t++) {
          const d = (from + t) % 8;
          const nx = cx + DX[d], ny = cy + DY[d];
          if (fg(nx, ny)) {
            cx = nx; cy = ny; found = true;
            from = d % 2 === 0 ? (d + 7) % 8 : (d + 6) % 8; // Freeman: back off one or two steps
            break;
          }
        }
        if (!found || (cx === x && cy === y)) break;
      }
      // Mark the object's other edge pixels so it starts only once.
      markComponent(binary, edges, visited, seen, w, h, x, y);
      if (pts.length / 2 >= tb) boundaries.push(pts);
    }
  }
  T.push(performance.now());
  const k = Math.max(1, o.k ?? 4), r = Math.max(1, o.radius ?? 6);
  const tc = Math.cos(2 * Math.atan(o.c ?? 1));
  const bp = [], bo = [0], gs = [], cands = [], co = [0], corners = [], cro = [0], tps = [], tpo = [0];
  for (const pts of boundaries) {
    const m = pts.length / 2;
    const base = bp.length / 2;
    bp.push(...pts);
    bo.push(base + m);
    const g = new Float32Array(m);
    for (let i = 0; i < m; i++) {
      const a = (i + k) % m, b = (i - k + m) % m;
      const ax = pts[2 * a] - pts[2 * i], ay = pts[2 * a + 1] - pts[2 * i + 1];
      const bx = pts[2 * b] - pts[2 * i], by = pts[2 * b + 1] - pts[2 * i + 1];
      const d = Math.hypot(ax, ay) * Math.hypot(bx, by);
      g[i] = d > 0 ? (ax * bx + ay * by) / d : -1;
    }
    gs.push(...g);
    const cand = [];
    for (let i = 0; i < m; i++) if (g[i] >= tc - 1e-9) cand.push(i);
    cands.push(...cand);
    co.push(cands.length);
    const keep = [];
    for (const i of cand) {
      let best = true;
      for (const j of cand) {
        if (j === i) continue;
        const dist = Math.min(Math.abs(i - j), m - Math.abs(i - j));
        if (dist <= r && (g[j] > g[i] || (g[j] === g[i] && j < i))) { best = false; break; }
      }
      if (best) keep.push(i);
    }
    corners.push(...keep);
    cro.push(corners.length);
    for (const i of keep) tps.push(pts[2 * i], pts[2 * i + 1]);
    tpo.push(tps.length / 2);
  }
  T.push(performance.now());
  const timings = [T[1] - T[0], T[2] - T[1], T[3] - T[2], T[4] - T[3], T[5] - T[4], T[5] - T[0]];
  return {
    width: w, height: h, threshold, histogram, gray, binary, edges,
    boundaryPoints: new Uint32Array(bp), boundaryOffsets: new Uint32Array(bo), boundaryG: new Float32Array(gs),
    candidateIndices: new Uint32Array(cands), candidateOffsets: new Uint32Array(co),
    cornerIndices: new Uint32Array(corners), cornerOffsets: new Uint32Array(cro),
    turningPoints: new Float64Array(tps), turningOffsets: new Uint32Array(tpo), timings,
  };
}

/** @param {Uint32Array} hist @param {number} total */
function otsu(hist, total) {
  let sum = 0;
  for (let i = 0; i < 256; i++) sum += i * hist[i];
  let sumB = 0, wB = 0, best = 0, bestT = 127;
  for (let t = 0; t < 256; t++) {
    wB += hist[t];
    if (!wB) continue;
    const wF = total - wB;
    if (!wF) break;
    sumB += t * hist[t];
    const mB = sumB / wB, mF = (sum - sumB) / wF;
    const v = wB * wF * (mB - mF) ** 2;
    if (v > best) { best = v; bestT = t; }
  }
  return bestT;
}

/** Mark every edge pixel 8-connected (through obstacle pixels) to (x, y) as visited. */
function markComponent(
  /** @type {Uint8Array} */ binary, /** @type {Uint8Array} */ edges, /** @type {Uint8Array} */ visited,
  /** @type {Uint8Array} */ seen, /** @type {number} */ w, /** @type {number} */ h, /** @type {number} */ x, /** @type {number} */ y,
) {
  const stack = [y * w + x];
  seen[y * w + x] = 1;
  while (stack.length) {
    const i = /** @type {number} */ (stack.pop());
    if (edges[i]) visited[i] = 1;
    const cx = i % w, cy = (i / w) | 0;
    for (let dy = -1; dy <= 1; dy++) {
      for (let dx = -1; dx <= 1; dx++) {
        const nx = cx + dx, ny = cy + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const j = ny * w + nx;
        if (!seen[j] && binary[j]) { seen[j] = 1; stack.push(j); }
      }
    }
  }
}
