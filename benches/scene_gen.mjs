// Deterministic benchmark scenes for the Node benches: the same generators as
// benches/scene_gen.py and benches/common/scene_gen.rs (MINSTD numbers, coordinates
// rounded to 1e-3, pixel-area frame with y down), so every language writes the same scene.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";

export function minstd(seed) {
  let x = seed;
  return () => { x = (x * 48271) % 2147483647; return x / 2147483647; };
}
const round3 = (v) => Math.round(v * 1000) / 1000;
const boxed = (obstacles, w, h) => ({ version: 1, width: w, height: h, start: [0, 0], goal: [w, h], obstacles });

/** n/10 disjoint convex 10-gons on a jittered 100 px grid, start and goal at opposite corners. */
export function disjointScene(n) {
  const r = minstd(12345), polys = Math.floor(n / 10);
  const cols = Math.ceil(Math.sqrt(polys)), rows = Math.ceil(polys / cols);
  const obstacles = [];
  for (let i = 0; i < polys; i++) {
    const cx = 100 * ((i % cols) + 0.5) + (r() - 0.5) * 20;
    const cy = 100 * (Math.floor(i / cols) + 0.5) + (r() - 0.5) * 20;
    const rad = 25 + r() * 15, rot = r() * 2 * Math.PI;
    const poly = [];
    for (let j = 0; j < 10; j++) {
      const a = rot + (2 * Math.PI * j) / 10;
      poly.push([round3(cx + rad * Math.cos(a)), round3(cy + rad * Math.sin(a))]);
    }
    obstacles.push(poly);
  }
  return boxed(obstacles, cols * 100, rows * 100);
}

/** Exactly n vertices in random convex polygons (3 to 10 corners on a tilted ellipse of
 * random size, aspect and position), disjoint by rejection of bounding circles closer than
 * 2 px (see benches/common/scene_gen.rs). */
export function randomScene(n) {
  const r = minstd(54321);
  const side = Math.ceil(Math.sqrt(n / 6.5)) * 90;
  const obstacles = [], circles = [];
  let total = 0;
  while (total < n) {
    const rest = n - total;
    let k = 3 + Math.floor(r() * 8);
    if (rest < k + 3) k = rest;
    let cx, cy, rad;
    for (;;) {
      rad = 10 + r() * 38;
      cx = rad + 2 + r() * (side - 2 * rad - 4);
      cy = rad + 2 + r() * (side - 2 * rad - 4);
      const clear = circles.every(([x, y, q]) => {
        const dx = cx - x, dy = cy - y, d = rad + q + 2;
        return dx * dx + dy * dy >= d * d;
      });
      if (clear) break;
    }
    circles.push([cx, cy, rad]);
    const aspect = 0.5 + 0.5 * r(), tilt = r() * 2 * Math.PI, rot = r() * 2 * Math.PI;
    const ct = Math.cos(tilt), st = Math.sin(tilt);
    const poly = [];
    for (let j = 0; j < k; j++) {
      const slot = j + 0.6 * (r() - 0.5);
      const a = rot + (2 * Math.PI * slot) / k;
      const u = rad * Math.cos(a), v = rad * aspect * Math.sin(a);
      poly.push([round3(cx + u * ct - v * st), round3(cy + u * st + v * ct)]);
    }
    obstacles.push(poly);
    total += k;
  }
  return boxed(obstacles, side, side);
}

export const generators = { disjoint: disjointScene, random: randomScene };

/** target/bench-scenes/KIND_N.json: written when missing. When present (another piece
 * wrote it) it must hold the numbers this generator makes; `mismatch` says if not. */
export function sceneFile(root, kind, n) {
  const dir = root + "target/bench-scenes/";
  const file = `${dir}${kind}_${n}.json`;
  const scene = generators[kind](n);
  if (!existsSync(file)) {
    mkdirSync(dir, { recursive: true });
    writeFileSync(file, JSON.stringify(scene));
    return { file, text: readFileSync(file, "utf8"), mismatch: false };
  }
  const text = readFileSync(file, "utf8");
  const have = JSON.parse(text);
  const same = JSON.stringify(have.obstacles) === JSON.stringify(scene.obstacles)
    && have.width === scene.width && have.height === scene.height;
  return { file, text, mismatch: !same };
}
