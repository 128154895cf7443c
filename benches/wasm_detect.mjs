// Detection speed in the wasm build under Node (issue 3 item 4): the Table 2 star scene
// rendered by the engine itself (the same rasteriser and images as benches/detect.rs) at
// 1024×768, 2048×1536 and 4096×3072; Engine.detect timed per stage with performance.now()
// inside wasm, plus the whole call from JS (which includes copying the pixels in).
// Needs target/pkg-node (make pkg-node). Prints a Markdown section and writes the medians
// to target/bench-detect-wasm.json for benches/opencv_detect.py.
import { createRequire } from 'node:module';
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { performance } from 'node:perf_hooks';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(import.meta.url);
// target/pkg-node is CommonJS (`make pkg-node` marks it so).
const wasm = require(join(root, 'target/pkg-node/turnpath.js'));

const stars = JSON.parse(readFileSync(join(root, 'tests/data/table2.json'), 'utf8')).objects;
const sizes = [[1024, 768], [2048, 1536], [4096, 3072]];
const median = (v) => { const s = [...v].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

function image(w, h) {
  const s = w / 1024;
  const xy = [];
  const offsets = [0];
  for (const poly of stars) {
    for (const [x, y] of poly) xy.push(x * s, y * s);
    offsets.push(xy.length / 2);
  }
  return wasm.render_polygons_rgba(new Float64Array(xy), new Uint32Array(offsets), w, h, true);
}

const engine = new wasm.Engine();
const out = {};
console.log('### Detect, wasm under Node ' + process.version + ' (Engine.detect, grayscale → turning points)\n');
console.log('| image | total ms (median, in wasm) | whole call from JS | gray | threshold | edges | boundaries | corners | objects | vertices |');
console.log('|---|---|---|---|---|---|---|---|---|---|');
for (const [w, h] of sizes) {
  const rgba = image(w, h);
  const runs = w <= 1024 ? 200 : w <= 2048 ? 60 : 20;
  for (let i = 0; i < 5; i++) engine.detect(rgba, w, h, '{}');
  const stages = [[], [], [], [], [], []];
  const calls = [];
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    engine.detect(rgba, w, h, '{}');
    calls.push(performance.now() - t0);
    const t = engine.detect_timings();
    for (let j = 0; j < 6; j++) stages[j].push(t[j]);
  }
  const m = stages.map(median);
  const vertices = engine.turning_points().length / 2;
  const f = (v) => v.toFixed(3);
  console.log(`| ${w}×${h} | ${f(m[5])} | ${f(median(calls))} | ${f(m[0])} | ${f(m[1])} | ${f(m[2])} | ${f(m[3])} | ${f(m[4])} | ${engine.object_count()} | ${vertices} |`);
  out[`${w}x${h}`] = Number(m[5].toFixed(4));
}
console.log('');
mkdirSync(join(root, 'target'), { recursive: true });
writeFileSync(join(root, 'target/bench-detect-wasm.json'), JSON.stringify(out) + '\n');
