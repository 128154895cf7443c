// Real maps at scale in wasm under Node (issue 25): the maps and problems benches/big_maps.rs
// wrote to target/bench-scenes/maps/*.case.json (run `cargo bench --bench big_maps` first;
// `make bench` does), planned by the wasm Engine (target/pkg-node, `make pkg-node`) in query
// mode: open = Engine.open_movingai (2 px per cell, simplification 0) → set_scene → plan, a
// fresh Engine; query = set_ends + plan on the same Engine, the six problems in turn, twice;
// drag = the first problem's goal moved round a 3-cell circle. Every length must equal the
// native one to 1e-9 relative. CPU ms of this thread (means over batches); drag frames as
// wall p50 / p95. Prints a Markdown section.
import { readdirSync, readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { performance } from "node:perf_hooks";

const require = createRequire(import.meta.url);
const root = new URL("..", import.meta.url).pathname;
const tp = require(root + "target/pkg-node/turnpath.js");
const dir = root + "target/bench-scenes/maps/";
const cpuMs = () => {
  try { return Number(readFileSync("/proc/thread-self/schedstat", "utf8").split(" ")[0]) / 1e6; } catch { return NaN; }
};
const sorted = (v) => [...v].sort((a, b) => a - b);
const at = (v, q) => sorted(v)[Math.min(v.length - 1, Math.floor(q * v.length))];
const PROBLEMS = 6;

const rows = [], flags = [];
for (const f of readdirSync(dir).filter((n) => n.endsWith(".case.json")).sort()) {
  const c = JSON.parse(readFileSync(dir + f, "utf8"));
  const problems = c.queries.length - c.drags;
  const lengths = new Array(c.queries.length).fill(NaN);
  const open = (i) => {
    const e = new tp.Engine();
    e.set_full_graph(false);
    const scene = JSON.parse(e.open_movingai(c.text, 2, '{"simplify":0}'));
    [scene.start, scene.goal] = [c.queries[i].slice(0, 2), c.queries[i].slice(2)];
    e.set_scene(JSON.stringify(scene));
    e.plan();
    return e;
  };
  const runs = 2;
  let c0 = cpuMs();
  for (let r = 0; r < runs; r++) open(0).free();
  const openCpu = (cpuMs() - c0) / runs;
  const e = open(0);
  lengths[0] = e.length();
  const order = [];
  for (let r = 0; r < 2; r++) for (let i = 1; i <= problems; i++) order.push(i % problems);
  c0 = cpuMs();
  for (const i of order) {
    e.set_ends(new Float64Array(c.queries[i]));
    e.plan();
    lengths[i] = e.length();
  }
  const queryCpu = (cpuMs() - c0) / order.length;
  e.set_ends(new Float64Array(c.queries[0]));
  e.plan();
  const frames = [];
  c0 = cpuMs();
  for (let i = problems; i < c.queries.length; i++) {
    e.set_ends(new Float64Array(c.queries[i]));
    const t = performance.now();
    e.plan();
    frames.push(performance.now() - t);
    lengths[i] = e.length();
  }
  e.free();
  let bad = 0;
  lengths.forEach((l, i) => {
    const n = c.lengths[i];
    if (!(Math.abs(l - n) <= 1e-9 * Math.max(l, n) || l === n)) {
      bad++;
      flags.push(`${c.map}, query ${i}: wasm ${l} vs native ${n}`);
    }
  });
  console.error(JSON.stringify({ map: c.map, open_cpu_ms: openCpu, query_cpu_ms: queryCpu, frames }));
  rows.push(`| ${c.map} | ${openCpu.toFixed(1)} | ${queryCpu.toFixed(2)} | ${at(frames, 0.5).toFixed(2)} / ${at(frames, 0.95).toFixed(2)} | ${bad ? `**${bad} differ**` : "all"} of ${lengths.length} |`);
}
console.log(`\n### Real maps at scale in wasm (Node ${process.version}, Engine in query mode)\n`);
console.log("The maps and problems of the native table above, 2 px per cell, simplification 0. open = `Engine.open_movingai` → `set_scene` → `plan`, a fresh Engine (CPU ms); query = `set_ends` + `plan`, the six problems in turn, twice (mean CPU ms); drag = the first problem's goal moved round a 3-cell circle (wall ms per frame, p50 / p95). Lengths checked against the native ones to 1e-9 relative.\n");
console.log("| map | open ms | query ms | drag p50 / p95 ms | lengths equal to native |");
console.log("|---|---:|---:|---:|---|");
rows.forEach((r) => console.log(r));
if (flags.length) console.log(`\nLengths that differ:\n\n${flags.map((x) => `- ${x}`).join("\n")}`);
