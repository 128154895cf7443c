// @ts-check
// Plain-JS geometry for teaching: the half-plane model of a convex obstacle (formula 15),
// an exact segment-versus-obstacle clip (Cyrus–Beck, on those same half-planes) that says
// where a segment enters and leaves an obstacle, and the paper's sampled "detection point"
// test. The engine's answers are preferred when it has them; these fill in otherwise and
// let the search be checked without a browser. Floating point is fine here: the engine's
// exact predicates decide the plan, this only explains it.

/** @typedef {[number, number]} Pt */
/** @typedef {{a: Pt, b: number, from: number, to: number}} HalfPlane  a·D ≤ b, edge from vertex `from` to `to` */

/** @param {Pt} p @param {Pt} q */
export function dist(p, q) {
  return Math.hypot(p[0] - q[0], p[1] - q[1]);
}

/** Distance from p to segment ab. @param {Pt} p @param {Pt} a @param {Pt} b */
export function segmentDistance(p, a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  let t = len2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2 : 0;
  t = Math.max(0, Math.min(1, t));
  return Math.hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy));
}

/**
 * The half-planes aᵀD ≤ b of a convex polygon, one per edge, normals pointing outward
 * (formula 15). Works for either vertex order.
 * @param {Pt[]} poly
 * @returns {HalfPlane[]}
 */
export function halfPlanes(poly) {
  const n = poly.length;
  let cx = 0;
  let cy = 0;
  for (const p of poly) {
    cx += p[0] / n;
    cy += p[1] / n;
  }
  /** @type {HalfPlane[]} */
  const out = [];
  for (let j = 0; j < n; j++) {
    const p = poly[j];
    const q = poly[(j + 1) % n];
    let a = /** @type {Pt} */ ([q[1] - p[1], p[0] - q[0]]);
    const len = Math.hypot(a[0], a[1]);
    if (len === 0) continue;
    a = [a[0] / len, a[1] / len];
    // Outward: the centroid must be on the ≤ side.
    if (a[0] * (cx - p[0]) + a[1] * (cy - p[1]) > 0) a = [-a[0], -a[1]];
    out.push({ a, b: a[0] * p[0] + a[1] * p[1], from: j, to: (j + 1) % n });
  }
  return out;
}

/** Does D lie strictly inside every half-plane (tolerance eps)? @param {HalfPlane[]} hs @param {Pt} d */
export function strictlyInside(hs, d, eps = 1e-9) {
  return hs.length > 0 && hs.every((h) => h.a[0] * d[0] + h.a[1] * d[1] < h.b - eps);
}

/**
 * Clip segment AB against a convex obstacle. Returns the chord where AB runs through the
 * obstacle's interior, with the edges it enters and leaves by, or null when AB only misses
 * or grazes it (touching a vertex or running along an edge is allowed).
 * @param {Pt} A
 * @param {Pt} B
 * @param {Pt[]} poly
 * @returns {{tIn: number, tOut: number, enter: HalfPlane|null, leave: HalfPlane|null, pIn: Pt, pOut: Pt, mid: Pt} | null}
 */
export function clipSegment(A, B, poly) {
  const hs = halfPlanes(poly);
  if (hs.length < 3) return null;
  const d = /** @type {Pt} */ ([B[0] - A[0], B[1] - A[1]]);
  let tIn = 0;
  let tOut = 1;
  /** @type {HalfPlane|null} */
  let enter = null;
  /** @type {HalfPlane|null} */
  let leave = null;
  for (const h of hs) {
    const num = h.b - (h.a[0] * A[0] + h.a[1] * A[1]);
    const den = h.a[0] * d[0] + h.a[1] * d[1];
    if (Math.abs(den) < 1e-12) {
      if (num <= 1e-9) return null; // parallel and outside (or on) this edge's line
      continue;
    }
    const t = num / den;
    if (den < 0) {
      if (t > tIn) {
        tIn = t;
        enter = h;
      }
    } else if (t < tOut) {
      tOut = t;
      leave = h;
    }
  }
  if (tOut - tIn <= 1e-9) return null;
  const at = (/** @type {number} */ t) => /** @type {Pt} */ ([A[0] + t * d[0], A[1] + t * d[1]]);
  const mid = at((tIn + tOut) / 2);
  if (!strictlyInside(hs, mid)) return null;
  return { tIn, tOut, enter, leave, pIn: at(tIn), pOut: at(tOut), mid };
}

/**
 * The exact test's reason for AB: the first obstacle (in order along AB) it runs through.
 * @param {Pt} A
 * @param {Pt} B
 * @param {Pt[][]} obstacles
 */
export function explainExact(A, B, obstacles) {
  /** @type {{obstacle: number, tIn: number, tOut: number, enter: HalfPlane|null, leave: HalfPlane|null, pIn: Pt, pOut: Pt, mid: Pt} | null} */
  let best = null;
  for (let i = 0; i < obstacles.length; i++) {
    const c = clipSegment(A, B, obstacles[i]);
    if (c && (best === null || c.tIn < best.tIn)) best = { obstacle: i, ...c };
  }
  return best;
}

/**
 * The paper's forbidden-path test (Step 4): detection points at x = xa+1, xa+2, … up to
 * xb−1 on the line through A and B; the segment is forbidden when one lies strictly inside
 * an obstacle. A vertical segment has no detection points, so it is never forbidden here.
 * @param {Pt} A
 * @param {Pt} B
 * @param {Pt[][]} obstacles
 * @returns {{forbidden: boolean, detection_point: Pt|null, obstacle: number|null, samples: number}}
 */
export function paperTest(A, B, obstacles) {
  const hs = obstacles.map(halfPlanes);
  const [xa, ya] = A;
  const [xb, yb] = B;
  const steps = Math.floor(Math.abs(xb - xa) - 1e-9);
  const dir = xb >= xa ? 1 : -1;
  const slope = xb !== xa ? (yb - ya) / (xb - xa) : 0;
  let samples = 0;
  for (let s = 1; s <= steps; s++) {
    const x = xa + dir * s;
    const p = /** @type {Pt} */ ([x, ya + slope * (x - xa)]);
    samples++;
    for (let i = 0; i < hs.length; i++) {
      if (strictlyInside(hs[i], p)) return { forbidden: true, detection_point: p, obstacle: i, samples };
    }
  }
  return { forbidden: false, detection_point: null, obstacle: null, samples };
}

/**
 * The paper's detection points on AB (x stepped by 1 from A towards B, ends excluded).
 * @param {Pt} A
 * @param {Pt} B
 * @param {number} [max] at most this many
 * @returns {Pt[]}
 */
export function detectionPoints(A, B, max = 10000) {
  const steps = Math.min(max, Math.floor(Math.abs(B[0] - A[0]) - 1e-9));
  const dir = B[0] >= A[0] ? 1 : -1;
  const slope = B[0] !== A[0] ? (B[1] - A[1]) / (B[0] - A[0]) : 0;
  /** @type {Pt[]} */
  const out = [];
  for (let s = 1; s <= steps; s++) {
    const x = A[0] + dir * s;
    out.push([x, A[1] + slope * (x - A[0])]);
  }
  return out;
}

/**
 * Visible node pairs by the exact test, for when the engine gives no graph.
 * @param {Pt[]} nodes
 * @param {Pt[][]} obstacles
 * @returns {[number, number][]}
 */
export function visiblePairs(nodes, obstacles) {
  /** @type {[number, number][]} */
  const out = [];
  for (let i = 0; i < nodes.length; i++) {
    for (let j = i + 1; j < nodes.length; j++) {
      if (!explainExact(nodes[i], nodes[j], obstacles)) out.push([i, j]);
    }
  }
  return out;
}
