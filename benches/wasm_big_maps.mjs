// Real maps at scale in wasm under Node (issue 25): the maps and problems benches/big_maps.rs
// wrote to target/bench-scenes/maps/*.case.json (run `cargo bench --bench big_maps` first;
// `make bench` does), planned by the wasm Engine (target/pkg-node, `make pkg-node`) in query
// mode: open = Engine.open_movingai (2 px per cell, simplification 0, the problem's ends) → plan, a
// fresh Engine (as the app's worker opens a map: the importer keeps its scene), timed after
// one open of the same map (the first open, in the fresh process, is its own figure); query = set_ends + plan on the same Engine, the six problems in turn, round
// after round; drag = the first problem's goal moved round a 3-cell circle, round after round;
// edits = the native bench's furniture and wall corner, 60 frames each, through the app's
// live-edit path (set_geometry + plan for an outer ring, set_scene + plan for a room's wall,
// as www/engine.js hands them over). Every length must equal the native one to 1e-9
// relative. CPU ms of this thread (benches/cpu_clock.mjs), each figure a mean over a batch of
// at least the native run's BATCH_MS (the case files' batch_ms), Polyanya's in its wasm
// likewise; drag and edit frames also per frame (wall p50 / p95, CPU p95).
// Memory: each map again in a child Node process (`--memory FILE`): the wasm memory's size
// after the map (it only grows: the engine's peak) and the process's peak resident set.
// Polyanya as wasm32-wasip1 under node:wasi on the same free region (the *.peer.json files
// the native bench wrote with --peer), when its wasm build is there (benches/polyanya_wasi.mjs).
// Every map's three runs (turnpath's figures, `--map FILE`; its memory; Polyanya's) are
// child processes (benches/child.mjs): a crash of Node in one (Polyanya's wasm aborted Node
// on gen-city-1024: why in benches/polyanya_wasi.mjs) costs that run's figures on that map,
// which the JSON and the tables name "not measured (why)"; the rest are measured.
// Prints a Markdown section.
// Usage: node benches/wasm_big_maps.mjs [--only NAME[,NAME…]] (or BENCH_MAPS=NAME[,NAME…]).
// The rows' raw figures go to target/bench/wasm_big_maps.json for benches/issue25.mjs,
// written again after every map (`complete: true` once the last is in).
// BENCH_WASI_TARGET names Polyanya's wasm target (default wasm32-wasip1; a target that is
// not installed shows the note a machine without it gets).
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { performance } from "node:perf_hooks";
import { fileURLToPath } from "node:url";
import { nodeChild } from "./child.mjs";
import { CLOCK, batch, cpuMs } from "./cpu_clock.mjs";
import { buildPolyanyaWasi, runPolyanyaWasi } from "./polyanya_wasi.mjs";

const require = createRequire(import.meta.url);
const root = new URL("..", import.meta.url).pathname;
const self = fileURLToPath(import.meta.url);
// The engine's instance, for its memory's size: wasm-bindgen's Node glue does not export it.
let engineInstance = null;
/** The wasm Engine's module (target/pkg-node), loaded on first use: only the children plan. */
let tpModule = null;
function engine() {
  if (tpModule) return tpModule;
  const Instance = WebAssembly.Instance;
  WebAssembly.Instance = new Proxy(Instance, {
    construct(target, args) {
      const i = Reflect.construct(target, args);
      engineInstance ??= i;
      return i;
    },
  });
  tpModule = require(root + "target/pkg-node/turnpath.js");
  WebAssembly.Instance = Instance;
  return tpModule;
}
const dir = root + "target/bench-scenes/maps/";
const sorted = (v) => [...v].sort((a, b) => a - b);
const at = (v, q) => (v.length ? sorted(v)[Math.min(v.length - 1, Math.floor(q * v.length))] : NaN);
const same = (l, n) => Math.abs(l - n) <= 1e-9 * Math.max(l, n) || l === n || (l === Infinity && n === null);
const PROBLEMS = 6;
const MB = 1024 * 1024;

/**
 * A fresh Engine with the map open and problem i planned, as the app's worker opens a map
 * with its ends known (www/worker.js `open` of a share link or a re-open): the importer is
 * handed problem i's ends (as the native bench hands them, and Polyanya gets its query)
 * and keeps the scene it made, no JSON goes back in; the scene's JSON text too (the page
 * parses it, on its own thread: `sceneOf` here, outside the timed open).
 */
function open(c, i) {
  const e = new (engine().Engine)();
  e.set_full_graph(false);
  const text = e.open_movingai(c.text, 2, '{"simplify":0}', new Float64Array(c.queries[i]));
  e.plan();
  return { e, text };
}

/** The scene object of an open's JSON text, with problem i's ends (as the Engine holds it). */
function sceneOf(text, c, i) {
  const scene = JSON.parse(text);
  [scene.start, scene.goal] = [c.queries[i].slice(0, 2), c.queries[i].slice(2)];
  return scene;
}

// The child's run for the memory figure: open, then the problems in turn on one Engine.
const memoryArg = process.argv.indexOf("--memory");
if (memoryArg >= 0) {
  const c = JSON.parse(readFileSync(process.argv[memoryArg + 1], "utf8"));
  const { e } = open(c, 0);
  for (let i = 1; i < Math.min(PROBLEMS, c.queries.length - c.drags); i++) {
    e.set_ends(new Float64Array(c.queries[i]));
    e.plan();
  }
  const wasm = engineInstance?.exports.memory?.buffer?.byteLength ?? NaN;
  const u = process.memoryUsage();
  console.log(JSON.stringify({ wasm_mb: wasm / MB, rss_peak_mb: process.resourceUsage().maxRSS / 1024, js_heap_mb: u.heapUsed / MB }));
  process.exit(0);
}

/** The flat geometry set_geometry takes (outer rings; holes stay in the scene JSON). */
function flat(scene) {
  const rings = scene.obstacles.map((o) => (Array.isArray(o) ? o : o.outer));
  const offsets = new Uint32Array(rings.length + 1);
  let n = 0;
  rings.forEach((r, i) => { n += r.length; offsets[i + 1] = n; });
  const xy = new Float64Array(2 * n);
  rings.forEach((r, i) => r.forEach((p, k) => { xy[2 * (offsets[i] + k)] = p[0]; xy[2 * (offsets[i] + k) + 1] = p[1]; }));
  return { xy, offsets };
}

/** One edit's frames on Engine `e` (its scene `scene`): wall and CPU ms per frame, lengths. */
function edit(e, scene, ed, ends, flags, name) {
  const o = scene.obstacles[ed.obstacle];
  const ring = ed.hole === null ? (Array.isArray(o) ? o : o.outer) : o.holes[ed.hole];
  const home = ed.vertices.map((v) => [...ring[v]]);
  if (home[0][0] !== ed.first[0] || home[0][1] !== ed.first[1]) {
    flags.push(`${name}, ${ed.kind}: obstacle ${ed.obstacle} is not the native bench's (vertex ${home[0]} vs ${ed.first})`);
    return null;
  }
  const g = flat(scene);
  const base = ed.hole === null ? g.offsets[ed.obstacle] : 0;
  const put = (k) => {
    const [dx, dy] = k < 0 ? [0, 0] : ed.offsets[k];
    ed.vertices.forEach((v, i) => {
      const p = [home[i][0] + dx, home[i][1] + dy];
      if (ed.hole === null) [g.xy[2 * (base + v)], g.xy[2 * (base + v) + 1]] = p;
      else ring[v] = p;
    });
    if (ed.hole === null) e.set_geometry(ends, g.xy, g.offsets);
    else e.set_scene(JSON.stringify(scene));
  };
  put(-1);
  e.plan();
  const wall = [], cpu = [];
  let bad = 0;
  // A slow edit stops after 30 s of frames (as natively; the row says how many ran).
  const t00 = performance.now();
  ed.offsets.forEach((_, k) => {
    if (performance.now() - t00 > 30_000 || k >= ed.lengths.length) return;
    const [t, c0] = [performance.now(), cpuMs()];
    put(k);
    e.plan();
    [wall[k], cpu[k]] = [performance.now() - t, cpuMs() - c0];
    if (!same(e.length(), ed.lengths[k])) {
      bad++;
      flags.push(`${name}, ${ed.kind} frame ${k}: wasm ${e.length()} vs native ${ed.lengths[k]}`);
    }
  });
  put(-1);
  return { wall, cpu, bad };
}

/** Turnpath's wasm figures on one case file (the `--map` child's work): the JSON row's fields and the problems found. */
function measureMap(file) {
  const c = JSON.parse(readFileSync(file, "utf8"));
  const flags = [];
  const problems = c.queries.length - c.drags;
  const lengths = new Array(c.queries.length).fill(NaN);
  // The batches' least CPU ms, as the native run that wrote the case batched (its BATCH_MS).
  const batchMs = c.batch_ms;
  // The first open in this fresh process, alone: V8 compiles each wasm function when it is
  // first called and runs it in its baseline tier until it is hot (28 of 50 ms of
  // maze512's first open; --no-wasm-lazy-compilation took it to 22). The app's worker opens
  // a 256-cell city to compile the same code before the user's first map (www/worker.js
  // `startWarmUp`), and Polyanya's figure follows a warm-up bake: the open column is timed
  // after this one, the first kept beside it.
  const c0 = cpuMs();
  open(c, 0).e.free();
  const first = cpuMs() - c0;
  const opens = batch(1, 2, batchMs, false, () => open(c, 0).e.free());
  const opened = open(c, 0);
  const e = opened.e;
  const scene = sceneOf(opened.text, c, 0);
  lengths[0] = e.length();
  // Which planner answered: "mesh", "query" or "full" (the open's, then the queries').
  const planners = new Set([e.graph_mode()]);
  // The six in turn (1 … 5, 0), at least twice, until the batch has used batchMs of CPU.
  const order = [];
  for (let i = 1; i <= problems; i++) order.push(i % problems);
  let repeatsDiffer = 0;
  const asked = batch(order.length, 2, batchMs, false, (k, round) => {
    const i = order[k];
    e.set_ends(new Float64Array(c.queries[i]));
    e.plan();
    if (round === 0) lengths[i] = e.length();
    else if (!same(e.length(), lengths[i])) repeatsDiffer++;
    planners.add(e.graph_mode());
  });
  e.set_ends(new Float64Array(c.queries[0]));
  e.plan();
  // Round the circle (its last frame is next to its first) until batchMs of CPU; the p95s
  // over every frame.
  const dragged = batch(c.queries.length - problems, 1, batchMs, true, (k, round) => {
    const i = problems + k;
    e.set_ends(new Float64Array(c.queries[i]));
    e.plan();
    if (round === 0) lengths[i] = e.length();
    else if (!same(e.length(), lengths[i])) repeatsDiffer++;
  });
  if (repeatsDiffer) flags.push(`${c.map}: ${repeatsDiffer} repeated queries answered another length than their first`);
  let bad = 0;
  lengths.forEach((l, i) => {
    if (!same(l, c.lengths[i])) {
      bad++;
      flags.push(`${c.map}, query ${i}: wasm ${l} vs native ${c.lengths[i]}`);
    }
  });
  // The edits, on the first problem, on the same Engine (as natively).
  const ends = new Float64Array(c.queries[0]);
  e.set_ends(ends);
  const edits = {};
  for (const ed of c.edits ?? []) {
    const r = ed && edit(e, scene, ed, ends, flags, c.map);
    if (r) edits[ed.kind] = { wall_p50_ms: at(r.wall, 0.5), wall_p95_ms: at(r.wall, 0.95), wall_max_ms: Math.max(...r.wall), cpu_p95_ms: at(r.cpu, 0.95), frames: r.wall.length, bad: r.bad };
  }
  e.free();
  const { wall: frames, cpu: frameCpu } = dragged;
  console.error(JSON.stringify({ map: c.map, open_cpu_ms: opens.mean, query_cpu_ms: asked.mean, frames, frame_cpu: frameCpu }));
  const row = {
    map: c.map, graphs: [...planners], open_cpu_ms: opens.mean, open_calls: opens.calls, open_first_cpu_ms: first, query_cpu_ms: asked.mean, query_calls: asked.calls,
    drag_wall_p50_ms: at(frames, 0.5), drag_wall_p95_ms: at(frames, 0.95), drag_cpu_p95_ms: at(frameCpu, 0.95),
    drag_cpu_ms: dragged.mean, drag_calls: dragged.calls, edits, lengths_differ: bad, lengths: lengths.length,
  };
  return { row, flags };
}

// The child's run for one map's turnpath figures: one JSON line on stdout.
const mapArg = process.argv.indexOf("--map");
if (mapArg >= 0) {
  console.log(JSON.stringify(measureMap(process.argv[mapArg + 1])));
  process.exit(0);
}

/** Polyanya's figures in its wasm on one peer scene (checked against the native lengths), or why there are none. */
function peerOf(peer, f, c, flags) {
  const file = f.replace(".case.json", ".peer.json");
  if (peer.note) return { why: "no Polyanya wasm build: see the note above the table" };
  if (!existsSync(dir + file)) return { why: "no peer scene: the native bench ran without --peer" };
  const r = runPolyanyaWasi(peer.wasm, dir, [file]);
  if (!("lines" in r)) {
    flags.push(`${c.map}: ${r.why}`);
    return r;
  }
  const p = r.lines[0];
  console.error(JSON.stringify({ map: c.map, polyanya: p }));
  let pBad = 0;
  (p.queries ?? []).forEach((q, i) => {
    const n = c.lengths[i];
    if (q.length !== n && !(Math.abs(q.length - n) <= 1e-5 * Math.max(q.length, n))) {
      pBad++;
      flags.push(`${c.map}, query ${i}: Polyanya wasm ${q.length} vs turnpath native ${n}`);
    }
  });
  // Its batch of the problems in turn, timed inside its wasm as ours are here.
  const pBake = p.bake_query_cpu_ms ?? p.bake_query_ms;
  return { polyanya: { bake_query_ms: pBake, query_ms: p.problems_query?.cpu_ms ?? NaN, query_calls: p.problems_query?.calls ?? null, drag_query_ms: p.drag_query?.cpu_ms ?? null, lengths_differ: pBad, lengths: (p.queries ?? []).length } };
}

const rows = [], editRows = [], flags = [];
// The batches' least CPU ms of the cases read (one value unless case files of two runs mix).
const batchesMs = new Set();
// Each map's figures for the one table of issue 25's targets (benches/issue25.mjs).
const raw = [];
// `--only NAME[,NAME…]`: the maps whose name holds one of them (as the native bench's --only).
const onlyArg = process.argv.indexOf("--only");
const onlyList = onlyArg >= 0 ? process.argv[onlyArg + 1] : (process.env.BENCH_MAPS ?? "");
const only = onlyList.split(",").map((x) => x.trim()).filter(Boolean);
if (!only.length) only.push("");
const cases = readdirSync(dir).filter((n) => n.endsWith(".case.json") && only.some((o) => n.includes(o))).sort();
const peer = buildPolyanyaWasi();
const jsonFile = root + "target/bench/wasm_big_maps.json";
mkdirSync(root + "target/bench", { recursive: true });
// Written after every map, `complete` only after the last: what ran is kept whatever stops the run.
const save = (complete) => writeFileSync(jsonFile, JSON.stringify({ node: process.version, polyanya_note: peer.note ?? null, complete, maps: raw }));
const f1 = (x, d = 1) => (Number.isFinite(x) ? x.toFixed(d) : "—");
for (const f of cases) {
  const c = JSON.parse(readFileSync(dir + f, "utf8"));
  if (!(c.batch_ms > 0)) throw new Error(`${f} has no batch_ms: written by an older native bench; run \`cargo bench --bench big_maps\` again`);
  batchesMs.add(c.batch_ms);
  // Each side in its own child: a crash of either costs its figures on this map only.
  const ours = nodeChild("turnpath wasm", [self, "--map", dir + f]);
  const got = "out" in ours ? JSON.parse(ours.out.trim().split("\n").pop()) : null;
  if (got) flags.push(...got.flags);
  else flags.push(`${c.map}: ${ours.why}`);
  const r = got?.row ?? { map: c.map, why: ours.why };
  // Memory: the map again in a child process.
  const m = nodeChild("the memory run", [self, "--memory", dir + f]);
  if ("out" in m) r.memory = JSON.parse(m.out);
  else flags.push(`${c.map}: ${m.why}`);
  const mem = r.memory ?? {};
  const pr = peerOf(peer, f, c, flags);
  const p = pr.polyanya;
  r.polyanya = p ?? null;
  if (!p) r.polyanya_why = pr.why;
  raw.push(r);
  save(false);
  const pCell = (x, d) => (p ? f1(x, d) : `not measured (${pr.why})`);
  const ratio = (a, b, d) => (Number.isFinite(a / b) ? `${f1(a / b, d)}×` : "—");
  if (got) {
    const g = got.row;
    rows.push(`| ${c.map} | ${g.open_cpu_ms.toFixed(1)} (${g.open_calls}) | ${f1(g.open_first_cpu_ms)} | ${pCell(p?.bake_query_ms, 1)} | ${ratio(g.open_cpu_ms, p?.bake_query_ms, 1)} | ${g.query_cpu_ms.toFixed(3)} (${g.query_calls}) | ${pCell(p?.query_ms, 3)}${p ? ` (${p.query_calls ?? "—"})` : ""} | ${ratio(g.query_cpu_ms, p?.query_ms, 2)} | ${f1(g.drag_wall_p50_ms, 2)} / ${f1(g.drag_wall_p95_ms, 2)}; CPU ${f1(g.drag_cpu_ms, 3)} / ${f1(g.drag_cpu_p95_ms, 3)} (${g.drag_calls}) | ${g.graphs.join(", ")} | ${g.lengths_differ ? `**${g.lengths_differ} differ**` : "all"} of ${g.lengths} |`);
  } else {
    rows.push(`| ${c.map} | not measured (${ours.why}) | — | ${pCell(p?.bake_query_ms, 1)} | — | — | ${pCell(p?.query_ms, 3)}${p ? ` (${p.query_calls ?? "—"})` : ""} | — | — | — | — |`);
  }
  const cell = (x) => (x ? `${f1(x.wall_p50_ms, 2)} / ${f1(x.wall_p95_ms, 2)} / ${f1(x.wall_max_ms, 2)}; CPU ${f1(x.cpu_p95_ms, 2)} (${x.frames} frames)${x.bad ? ` (**${x.bad} differ**)` : ""}` : got ? "none" : `not measured (${ours.why})`);
  const edits = got?.row.edits ?? {};
  const worst = Math.max(...Object.values(edits).map((x) => x.cpu_p95_ms));
  const met = Number.isFinite(worst) ? (worst <= 16 ? "yes" : "**no**") : "—";
  editRows.push(`| ${c.map} | ${cell(edits.furniture)} | ${cell(edits["wall corner"])} | ${met} | ${"out" in m ? f1(mem.wasm_mb) : `not measured (${m.why})`} | ${f1(mem.rss_peak_mb)} |`);
}
save(true);
console.log(`\n### Real maps at scale in wasm (Node ${process.version}, Engine in query mode)\n`);
console.log(`The maps and problems of the native tables above, 2 px per cell, simplification 0. open = \`Engine.open_movingai\` with the problem's ends → \`plan\`, a fresh Engine (the importer keeps the scene it made, as in the app's worker) (CPU ms: ${CLOCK}; it includes reading the map's text, as the app's open does), the mean of a batch (calls in brackets) after one open of the same map, as Polyanya's figure follows a warm-up bake and as the app's worker compiles the open's code before the user's first map (www/worker.js \`startWarmUp\`); first open = that first one, in a fresh Node process, where V8 compiles each function as it is first called, beside Polyanya 0.18 as wasm32-wasip1 under \`node:wasi\` on the same free region (bake + one query, from its rings in memory; CPU ms); query = \`set_ends\` + \`plan\`, the six problems in turn, round after round (at least two) until the batch has used ${[...batchesMs].join(" / ")} ms of this thread's CPU (mean CPU ms per query; the calls in brackets), beside Polyanya's query on its baked mesh (the same six in turn, batched the same way inside its wasm); drag = the first problem's goal moved round a 3-cell circle, round after round likewise (wall ms per frame, p50 / p95; CPU ms, the batch's mean per frame / the p95 of each frame's; frames in brackets: on a shared machine the wall time includes waiting for a core); planner = the graph modes that answered (\`Engine.graph_mode\`: mesh, query or full). Lengths checked against the native ones to 1e-9 relative (Polyanya's to 1e-5).\n`);
console.log("Each map is measured in three child Node processes (benches/child.mjs): turnpath's figures, its memory, and Polyanya's, the last with `--no-turbo-fast-api-calls` (node:wasi's fast calls can abort Node: benches/polyanya_wasi.mjs); a run that crashed leaves its cells \"not measured (why)\".\n");
if (peer.note) console.log(`${peer.note}\n`);
console.log("| map | open ms (calls) | first open ms | Polyanya wasm bake + query ms | open ÷ P | query ms (calls) | Polyanya wasm query ms (calls) | query ÷ P | drag wall p50 / p95 ms; CPU mean / p95 (frames) | planner | lengths equal to native |");
console.log("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|");
rows.forEach((r) => console.log(r));
console.log("\nObstacle edits in wasm (the native bench's furniture and wall corner, 60 frames each, first problem): each frame `set_geometry` (an outer ring; `set_scene` with the scene JSON for a room's wall, as the page hands it to the worker) + `plan`, wall ms p50 / p95 / max and CPU ms p95 (target p95 ≤ 16 ms at 512 cells; fewer frames where they ran past 30 s). Memory: the same map opened in a child Node process and its six problems planned: the wasm memory's size after them (it only grows, so this is the engine's peak) and the process's peak resident set (Node itself is about 40 MB of it); target ≤ 300 MB at 1024 cells.\n");
console.log("| map | furniture: wall p50 / p95 / max ms; CPU p95 | wall corner: the same | CPU p95 ≤ 16 ms | wasm memory MB | Node peak RSS MB |");
console.log("|---|---:|---:|---|---:|---:|");
editRows.forEach((r) => console.log(r));
if (flags.length) console.log(`\nLengths that differ, and other problems:\n\n${flags.map((x) => `- ${x}`).join("\n")}`);
