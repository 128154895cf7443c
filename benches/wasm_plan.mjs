// Planner in wasm under Node: loads target/pkg-node/turnpath.js (`make pkg-node`), plans the
// benchmark scenes with a fresh Engine per plan (full builds) and prints a Markdown
// section. Scenes come from target/bench-scenes/ (written by benches/scene_gen.py or
// benches/plan.rs); missing ones are generated here with the same generator.
import { readFileSync, existsSync, mkdirSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { performance } from "node:perf_hooks";

const require = createRequire(import.meta.url);
const root = new URL("..", import.meta.url).pathname;
// target/pkg-node is CommonJS (`make pkg-node` marks it so).
const tp = require(root + "target/pkg-node/turnpath.js");

function minstd(seed) {
  let x = seed;
  return () => { x = (x * 48271) % 2147483647; return x / 2147483647; };
}
const round3 = (v) => Math.round(v * 1000) / 1000;
function disjointScene(n) {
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
  return { version: 1, width: cols * 100, height: rows * 100, start: [0, 0], goal: [cols * 100, rows * 100], obstacles };
}

function sceneText(n) {
  const dir = root + "target/bench-scenes/";
  const file = `${dir}disjoint_${n}.json`;
  if (!existsSync(file)) {
    mkdirSync(dir, { recursive: true });
    writeFileSync(file, JSON.stringify(disjointScene(n)));
  }
  return readFileSync(file, "utf8");
}

const median = (v) => { const s = [...v].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

console.log("\n### Planner in wasm (Node, Engine.plan)\n");
// CPU ms per plan (process.cpuUsage) beside wall time: on a shared machine wall time
// includes waiting for a core.
console.log("| vertices | nodes | plan ms wall (median) | plan ms CPU (mean) | visibility ms | search ms | frames ≤ 16 ms wall |");
console.log("|---:|---:|---:|---:|---:|---:|---:|");
for (const n of [1000, 5000]) {
  const text = sceneText(n);
  const runs = n <= 1000 ? 51 : 11;
  // A fresh Engine per plan: an Engine re-planning an unchanged scene reuses its graph
  // (the live-drag cache), and this measures the whole build.
  const fresh = () => { const e = new tp.Engine(); e.set_scene(text); return e; };
  for (let i = 0; i < 3; i++) { const e = fresh(); e.plan(); e.free(); }
  const totals = [], vis = [], search = [];
  let cpuUs = 0, nodes = 0;
  for (let i = 0; i < runs; i++) {
    const engine = fresh();
    const cpu0 = process.cpuUsage();
    const t0 = performance.now();
    engine.plan();
    totals.push(performance.now() - t0);
    const cpu = process.cpuUsage(cpu0);
    cpuUs += cpu.user + cpu.system;
    if (engine.visibility_build() !== 'full') throw new Error('expected a full build');
    const t = engine.plan_timings();
    vis.push(t[1]);
    search.push(t[2]);
    nodes = engine.nodes().length / 2;
    engine.free();
  }
  const cpuMs = cpuUs / 1000 / runs;
  const within = totals.filter((t) => t <= 16).length;
  console.log(`| ${n} | ${nodes} | ${median(totals).toFixed(2)} | ${cpuMs.toFixed(2)} | ${median(vis).toFixed(2)} | ${median(search).toFixed(2)} | ${within}/${runs} |`);
}
