// @ts-check
// Stand-ins used ONLY while the wasm build lacks an entry point (engine.js checks each
// one): a plain visibility-graph planner, the vehicle formulas and a polygon rasterizer.
// The real work is the Rust engine's; these keep the page usable in the meantime.

/** @typedef {{xy: Float64Array, offsets: Uint32Array}} Polys */

/** R_min and L_min (paper formulas 8 and 10). */
export function vehicleLimits(/** @type {number[]} */ [r, tread, steerDeg, len, wid, turnDeg]) {
  const rMin = r / Math.tan((steerDeg * Math.PI) / 180) - tread;
  const theta = ((turnDeg / 2) * Math.PI) / 180;
  const l = Math.hypot(len, wid) / 2;
  return [rMin, rMin * (1 - Math.sin(theta)) + l * Math.sin(theta)];
}

/** @param {number[]} a @param {number[]} b @param {number[]} c */
function orient(a, b, c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/** @param {number[][]} pts */
function hull(pts) {
  const p = pts.map((q) => q.slice()).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p;
  /** @type {number[][]} */ const lo = [];
  /** @type {number[][]} */ const hi = [];
  for (const q of p) {
    while (lo.length >= 2 && orient(lo[lo.length - 2], lo[lo.length - 1], q) <= 0) lo.pop();
    lo.push(q);
  }
  for (let i = p.length - 1; i >= 0; i--) {
    const q = p[i];
    while (hi.length >= 2 && orient(hi[hi.length - 2], hi[hi.length - 1], q) <= 0) hi.pop();
    hi.push(q);
  }
  lo.pop();
  hi.pop();
  return lo.concat(hi);
}

/** Signed area, positive for counter-clockwise in maths axes. @param {number[][]} p */
function area(p) {
  let s = 0;
  for (let i = 0; i < p.length; i++) {
    const a = p[i], b = p[(i + 1) % p.length];
    s += a[0] * b[1] - b[0] * a[1];
  }
  return s / 2;
}

/** Offset a polygon outwards by d with mitred corners (bevelled when sharp). @param {number[][]} p @param {number} d */
function inflate(p, d) {
  if (d <= 0 || p.length < 3) return p.map((q) => q.slice());
  const poly = area(p) > 0 ? p : p.slice().reverse(); // CCW (maths): outward normal = (dy, -dx)
  const n = poly.length;
  /** @type {number[][]} */ const out = [];
  for (let i = 0; i < n; i++) {
    const a = poly[(i + n - 1) % n], b = poly[i], c = poly[(i + 1) % n];
    const e1 = norm([b[0] - a[0], b[1] - a[1]]), e2 = norm([c[0] - b[0], c[1] - b[1]]);
    const n1 = [e1[1], -e1[0]], n2 = [e2[1], -e2[0]];
    const m = norm([n1[0] + n2[0], n1[1] + n2[1]]);
    const cos = m[0] * n1[0] + m[1] * n1[1];
    if (cos < 0.5 && orient(a, b, c) > 0) {
      out.push([b[0] + n1[0] * d, b[1] + n1[1] * d], [b[0] + n2[0] * d, b[1] + n2[1] * d]);
    } else {
      const k = d / Math.max(cos, 1e-6);
      out.push([b[0] + m[0] * k, b[1] + m[1] * k]);
    }
  }
  return out;
}

/** @param {number[]} v */
function norm(v) {
  const l = Math.hypot(v[0], v[1]) || 1;
  return [v[0] / l, v[1] / l];
}

/** @param {number[]} pt @param {number[][]} poly */
function inside(pt, poly) {
  let c = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const a = poly[i], b = poly[j];
    if ((a[1] > pt[1]) !== (b[1] > pt[1]) && pt[0] < ((b[0] - a[0]) * (pt[1] - a[1])) / (b[1] - a[1]) + a[0]) c = !c;
  }
  return c;
}

/** @param {number[][][]} polys @returns {Polys} */
function flat(polys) {
  let n = 0;
  for (const p of polys) n += p.length;
  const xy = new Float64Array(2 * n);
  const offsets = new Uint32Array(polys.length + 1);
  let k = 0;
  polys.forEach((p, i) => {
    for (const q of p) { xy[2 * k] = q[0]; xy[2 * k + 1] = q[1]; k++; }
    offsets[i + 1] = k;
  });
  return { xy, offsets };
}

/**
 * Plan on a scene object (JSON shape). Returns the same fields engine.js reads from wasm.
 * @param {any} scene @param {number} margin
 */
export function planScene(scene, margin) {
  const t0 = performance.now();
  /** @type {number[][][]} */
  const obstacles = scene.obstacles
    .filter((/** @type {number[][]} */ p) => p.length >= 3)
    .map((/** @type {number[][]} */ p) => (scene.convexify === false ? p.map((q) => q.slice()) : hull(p)));
  const inflated = obstacles.map((p) => inflate(p, margin));
  const t1 = performance.now();
  /** @type {number[][]} */ const nodes = [scene.start];
  /** @type {number[]} */ const owner = [-1];
  /** @type {number[]} */ const local = [-1];
  inflated.forEach((p, i) => p.forEach((q, j) => { nodes.push(q); owner.push(i); local.push(j); }));
  nodes.push(scene.goal);
  owner.push(-1);
  local.push(-1);
  const boxes = inflated.map((p) => {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const [x, y] of p) { x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y); }
    return [x0, y0, x1, y1];
  });
  const k = nodes.length;
  const blockedAt = (/** @type {number[]} */ a, /** @type {number[]} */ b) => {
    const mid = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
    for (let i = 0; i < inflated.length; i++) {
      const bx = boxes[i];
      if (Math.max(a[0], b[0]) < bx[0] || Math.min(a[0], b[0]) > bx[2] || Math.max(a[1], b[1]) < bx[1] || Math.min(a[1], b[1]) > bx[3]) continue;
      const p = inflated[i];
      for (let j = 0; j < p.length; j++) {
        const c = p[j], d = p[(j + 1) % p.length];
        const o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
        if (((o1 > 1e-9 && o2 < -1e-9) || (o1 < -1e-9 && o2 > 1e-9)) && ((o3 > 1e-9 && o4 < -1e-9) || (o3 < -1e-9 && o4 > 1e-9))) return true;
      }
      if (inside(mid, p)) return true;
    }
    return false;
  };
  let reason;
  for (const p of inflated) {
    if (inside(scene.start, p)) reason = 'the start is inside an obstacle or its safety band';
    else if (inside(scene.goal, p)) reason = 'the goal is inside an obstacle or its safety band';
  }
  /** @type {number[]} */ const visible = [];
  const adj = Array.from({ length: k }, () => /** @type {number[]} */ ([]));
  for (let i = 0; i < k; i++) {
    for (let j = i + 1; j < k; j++) {
      let ok;
      if (owner[i] >= 0 && owner[i] === owner[j]) {
        const n = inflated[owner[i]].length;
        const dl = Math.abs(local[i] - local[j]);
        ok = dl === 1 || dl === n - 1 ? true : scene.convexify === false ? !blockedAt(nodes[i], nodes[j]) : false;
      } else ok = !blockedAt(nodes[i], nodes[j]);
      if (ok) { visible.push(i, j); adj[i].push(j); adj[j].push(i); }
    }
  }
  const t2 = performance.now();
  const dist = new Float64Array(k).fill(Infinity);
  const prev = new Int32Array(k).fill(-1);
  const done = new Uint8Array(k);
  dist[0] = 0;
  for (;;) {
    let u = -1;
    for (let i = 0; i < k; i++) if (!done[i] && dist[i] < Infinity && (u < 0 || dist[i] < dist[u])) u = i;
    if (u < 0 || u === k - 1) break;
    done[u] = 1;
    for (const v of adj[u]) {
      const w = dist[u] + Math.hypot(nodes[u][0] - nodes[v][0], nodes[u][1] - nodes[v][1]);
      if (w < dist[v]) { dist[v] = w; prev[v] = u; }
    }
  }
  const reachable = !reason && dist[k - 1] < Infinity;
  if (!reachable && !reason) reason = 'the obstacles wall the goal off from the start';
  /** @type {number[]} */ const pathNodes = [];
  if (reachable) for (let v = k - 1; v >= 0; v = prev[v]) pathNodes.unshift(v);
  const t3 = performance.now();
  const nodeXY = new Float64Array(nodes.flat());
  const path = new Float64Array(pathNodes.flatMap((i) => nodes[i]));
  return {
    reachable, reason: reachable ? undefined : reason, length: reachable ? dist[k - 1] : NaN, margin,
    obstacles: flat(obstacles), inflated: flat(inflated), nodes: nodeXY,
    visible: new Uint32Array(visible), pathNodes: new Uint32Array(pathNodes), path,
    forbiddenOf: (/** @type {number} */ max) => {
      if (k > max) return new Uint32Array(0);
      /** @type {number[]} */ const f = [];
      const vis = new Set();
      for (let i = 0; i < visible.length; i += 2) vis.add(visible[i] * k + visible[i + 1]);
      for (let i = 0; i < k; i++) for (let j = i + 1; j < k; j++) if (!vis.has(i * k + j)) f.push(i, j);
      return new Uint32Array(f);
    },
    timings: [t1 - t0, t2 - t1, t3 - t2, t3 - t0],
  };
}

/** Dark polygons on white, RGBA (stands in for wasm render_polygons_rgba). */
export function renderPolygonsRGBA(/** @type {Float64Array} */ xy, /** @type {Uint32Array} */ offsets, /** @type {number} */ w, /** @type {number} */ h, /** @type {boolean} */ antialias) {
  const c = new OffscreenCanvas(w, h);
  const g = /** @type {OffscreenCanvasRenderingContext2D} */ (c.getContext('2d'));
  g.fillStyle = '#fff';
  g.fillRect(0, 0, w, h);
  g.fillStyle = '#000';
  g.imageSmoothingEnabled = antialias;
  for (let i = 0; i + 1 < offsets.length; i++) {
    g.beginPath();
    for (let j = offsets[i]; j < offsets[i + 1]; j++) g.lineTo(xy[2 * j], xy[2 * j + 1]);
    g.closePath();
    g.fill();
  }
  return new Uint8Array(g.getImageData(0, 0, w, h).data.buffer);
}
