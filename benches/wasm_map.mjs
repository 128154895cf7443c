// Map benchmark in wasm under Node (issue #11 item 9): picture → path on the 600 × 500
// SLAM-like map that benches/map.rs writes to target/bench-scenes/slam_600x500.pgm (run
// `cargo bench --bench map` first; `make bench` does). Engine.open_pgm (PGM → scene JSON
// with the default corner simplification) → set_scene → plan in query mode, a fresh Engine
// each run; then goal drags re-planned by one Engine (set_scene + plan a frame, the query
// graph kept). Prints a Markdown section; medians of its own runs.
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { performance } from "node:perf_hooks";
// This thread's CPU ms (NaN without the clock): on a shared machine wall time includes
// waiting for a core.
import { cpuMs } from "./cpu_clock.mjs";

const require = createRequire(import.meta.url);
const root = new URL("..", import.meta.url).pathname;
const tp = require(root + "target/pkg-node/turnpath.js");
const pgm = readFileSync(root + "target/bench-scenes/slam_600x500.pgm");
// Must match benches/common/slam_map.rs.
const START = [60.5, 60.5];
const GOAL = [530.5, 430.5];

const median = (v) => { const s = [...v].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

const runs = 21;
const open = [], planned = [], total = [];
let length = 0, nodes = 0, c0 = 0;
for (let i = 0; i < runs + 2; i++) {
  if (i === 2) c0 = cpuMs();
  const e = new tp.Engine();
  e.set_full_graph(false);
  const t0 = performance.now();
  const scene = JSON.parse(e.open_pgm(pgm, "", "{}", new Float64Array()));
  scene.start = START;
  scene.goal = GOAL;
  e.set_scene(JSON.stringify(scene));
  const t1 = performance.now();
  e.plan();
  const t2 = performance.now();
  if (!e.reachable()) throw new Error(`no path: ${e.reason()}`);
  if (i >= 2) { // two warm-up runs
    open.push(t1 - t0);
    planned.push(t2 - t1);
    total.push(t2 - t0);
  }
  length = e.length();
  nodes = e.nodes().length / 2;
  e.free();
}
const totalCpu = (cpuMs() - c0) / runs; // includes the Engine's creation and freeing
const e = new tp.Engine();
e.set_full_graph(false);
const scene = JSON.parse(e.open_pgm(pgm, "", "{}", new Float64Array()));
scene.start = START;
const frames = [];
for (let k = 0; k < 60; k++) {
  scene.goal = [GOAL[0] - 30 + k, GOAL[1]];
  const t0 = performance.now();
  e.set_scene(JSON.stringify(scene));
  e.plan();
  frames.push(performance.now() - t0);
  if (!e.reachable()) throw new Error("drag: no path");
}
e.free();
const within = frames.filter((f) => f <= 16).length;
console.log("\n### Map: picture → path on a 600×500 SLAM-like map (wasm, Node)\n");
console.log(`Engine.open_pgm with the default simplification, query graph, margin 0; ${nodes} nodes, path ${length.toFixed(2)} px. Wall-clock medians of ${runs} runs; picture → path also as the mean CPU ms of this thread (the machine may be shared).\n`);
console.log("| PGM → scene ms | plan ms | picture → path ms | picture → path CPU ms | drag frame ms (median, set_scene + plan) | frames ≤ 16 ms |");
console.log("|---:|---:|---:|---:|---:|---:|");
console.log(`| ${median(open).toFixed(2)} | ${median(planned).toFixed(2)} | ${median(total).toFixed(2)} | ${totalCpu.toFixed(2)} | ${median(frames).toFixed(2)} | ${within}/${frames.length} |`);
