// turnpath vs Polyanya (vleue/polyanya 0.18; Cui, Harabor & Grastien, IJCAI 2017) on the
// same scenes in the same run, natively and in wasm under Node. Scenes: the disjoint
// decagon grid and random convex polygons (disjoint by rejection, so both engines see the
// same free space), 1,000, 5,000 and 20,000 vertices, start and goal at opposite corners,
// margin 0, as turnpath scene JSON in target/bench-scenes/ (benches/scene_gen.mjs); and the
// 600 × 500 SLAM-like map (its walls enclose the free space: rooms are holes of one obstacle),
// as benches/map.rs writes it (default corner simplification, start and goal in opposite
// rooms): Polyanya's mesh is the room around the start with the obstacles in it as holes.
//
// turnpath native: `cargo bench --bench vs_polyanya` (benches/vs_polyanya.rs). turnpath
// wasm: target/pkg-node (`make pkg-node`), the Engine in query mode (set_full_graph(false)).
// Polyanya: the bench-only crate benches/polyanya/ (its own workspace), built natively and
// for wasm32-wasip1 and run here under node:wasi. Prints a Markdown section.
import { execFileSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { basename } from "node:path";
import { createRequire } from "node:module";
import { performance } from "node:perf_hooks";
// This thread's CPU ms: the clock every part of this piece reads (the peer's wasm the same one).
import { cpuMs } from "./cpu_clock.mjs";
import { buildPolyanyaWasi, runPolyanyaWasi } from "./polyanya_wasi.mjs";
import { sceneFile } from "./scene_gen.mjs";

const require = createRequire(import.meta.url);
const root = new URL("..", import.meta.url).pathname;
const tp = require(root + "target/pkg-node/turnpath.js");
const peer = root + "benches/polyanya/";
const sizes = [1000, 5000, 20000];
const kinds = ["disjoint", "random"];
const TOL = 1e-6; // relative length agreement asked of the two engines (Polyanya is f32)

const scenes = [];
for (const kind of kinds) {
  for (const n of sizes) {
    const s = sceneFile(root, kind, n);
    if (s.mismatch) console.error(`${s.file} differs from benches/scene_gen.mjs`);
    scenes.push({ kind, n, ...s });
  }
}
const slamFile = root + "target/bench-scenes/slam_600x500.json";
if (!existsSync(slamFile)) throw new Error(`${slamFile} is missing: run \`cargo bench --bench map\` first (make bench does)`);
// The map's corners are pixel corners and its ends pixel centres, all exact in f32, so both
// engines' corner sequences measure alike in f64: the same path must give the same length.
scenes.push({ kind: "slam map", n: 0, file: slamFile, text: readFileSync(slamFile, "utf8"), mismatch: false, tol: 1e-9 });
const files = scenes.map((s) => s.file);
// Each engine's raw figures (wall and CPU) go to stderr, which run.sh keeps in target/bench/bench.log.
const jsonLines = (out) => out.split("\n").filter((l) => l.startsWith("{")).map((l) => { console.error(l); return JSON.parse(l); });
const run = (cmd, args) => execFileSync(cmd, args, { cwd: root, encoding: "utf8", stdio: ["ignore", "pipe", "inherit"], maxBuffer: 1 << 26 });

// --- native --------------------------------------------------------------------------
const ours = jsonLines(run("cargo", ["bench", "--bench", "vs_polyanya", "--", ...files]));
run("cargo", ["build", "--release", "--manifest-path", peer + "Cargo.toml"]);
const theirs = jsonLines(run(peer + "target/release/polyanya-bench", files));

// --- wasm ----------------------------------------------------------------------------
// Without the wasm32-wasip1 target (rustup could not fetch it) Polyanya's wasm columns are
// skipped with a note, not the piece; likewise when its child process crashes
// (benches/polyanya_wasi.mjs: it runs there, apart from turnpath's figures).
const built = buildPolyanyaWasi();
let wasiNote = "note" in built ? built.note : "";
function polyanyaWasi() {
  if (!("wasm" in built)) return scenes.map(() => ({}));
  const r = runPolyanyaWasi(built.wasm, root + "target/bench-scenes", scenes.map((s) => basename(s.file)));
  if (!("lines" in r)) {
    wasiNote = `${r.why}: its wasm columns are empty.`;
    return scenes.map(() => ({}));
  }
  r.lines.forEach((l) => console.error(JSON.stringify(l)));
  return r.lines;
}
const theirsWasm = polyanyaWasi();

const median = (v) => { const s = [...v].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const runsFor = (n) => (n <= 2000 ? 21 : n <= 8000 ? 9 : 5);
function turnpathWasm(text, n) {
  const runs = runsFor(n);
  const engine = () => { const e = new tp.Engine(); e.set_full_graph(false); e.set_scene(text); return e; };
  // A fresh Engine per whole plan (an Engine keeps its query graph between plans).
  // Plan alone: the scene is parsed before (set_scene), as Polyanya's scene is read
  // before its clock starts. The engines are all made first and one CPU reading spans
  // the batch of plan() calls (subtracting a separately timed set-up loop, as before,
  // carried its GC noise).
  const whole = [];
  let length = NaN, query = true;
  const warm = engine(); warm.plan(); warm.free();
  const batch = Array.from({ length: runs }, engine);
  let c0 = cpuMs();
  for (const e of batch) {
    const t0 = performance.now();
    e.plan();
    whole.push(performance.now() - t0);
  }
  const planCpu = (cpuMs() - c0) / runs;
  for (const e of batch) {
    length = e.length();
    query &&= e.query_build() === "new";
    e.free();
  }
  // Static map, moving goal: the same Engine, the goal moved as in benches/vs_polyanya.rs
  // (Engine.set_ends: only the ends change, nothing is parsed). CPU over the whole batch,
  // as benches/vs_polyanya.rs and the Polyanya peer take it: one clock read per call
  // would count the read itself.
  const s = JSON.parse(text);
  const ends = new Float64Array([...s.start, ...s.goal]);
  const movedEnds = new Float64Array([...s.start, s.goal[0] - 0.05 * s.width, s.goal[1]]);
  const e = engine();
  e.plan();
  const replans = [];
  let reused = true, movedLength = NaN;
  const replanRuns = 10 * runs;
  c0 = cpuMs();
  for (let i = 0; i < replanRuns; i++) {
    e.set_ends(movedEnds);
    const t0 = performance.now();
    e.plan();
    replans.push(performance.now() - t0);
    reused &&= e.query_build() === "reused";
    movedLength = e.length();
    e.set_ends(ends);
    e.plan();
    reused &&= e.query_build() === "reused";
  }
  const replanCpu = (cpuMs() - c0) / 2;
  e.free();
  return { plan_ms: median(whole), plan_cpu_ms: planCpu, replan_ms: median(replans), replan_cpu_ms: replanCpu / replanRuns, length, moved_length: movedLength, query_graph: query, replan_reused: reused };
}
const oursWasm = scenes.map((s, i) => turnpathWasm(s.text, ours[i].vertices));

// --- report --------------------------------------------------------------------------
const f = (x, d = 2) => (x === null || x === undefined || Number.isNaN(x) ? "—" : x.toFixed(d));
const ratio = (a, b) => `${(a / b).toFixed(1)}×`;
// CPU ms where the clock was read (it always is on Linux), wall ms otherwise.
const ms = (o, key) => o[`${key.replace(/_ms$/, "")}_cpu_ms`] ?? o[key];
const agree = (a, b, tol = TOL) => a !== null && b !== null && Math.abs(a - b) <= tol * Math.max(Math.abs(a), Math.abs(b));
const flags = [];
console.log("\n### Planner vs Polyanya (same scenes, same run)\n");
console.log("turnpath: whole `plan` (obstacles, on-demand visibility graph, A*), a fresh planner each time; re-plan: the goal moved on the same obstacles (the query graph reused). Polyanya 0.18 (`default-features = false`): triangulate, merge and bake the navmesh, then one query; query alone; the same moved-goal query. Times are CPU ms of the measuring thread (means over batches of runs; wall-clock medians are in target/bench/bench.log; in wasm both exclude reading the scene), since the machine may be shared; native = release build, wasm = Node " + process.version + " (turnpath's wasm-bindgen Engine; Polyanya as wasm32-wasip1 under `node:wasi`). Scenes: `disjoint` = the grid of decagons, `random` = random convex polygons kept disjoint by rejection, start and goal at opposite corners; `slam map` = the 600×500 SLAM-like map of the map benchmark (walls around rooms, doors, furniture, specks; default corner simplification, `convexify: false`), start and goal in opposite rooms, Polyanya's mesh the room around the start with the obstacles inside it as holes; margin 0. Polyanya works in f32; its length here is its corner sequence measured in the scene's f64 coordinates.\n");
console.log("| scene | vertices | turnpath plan ms | Polyanya bake + query ms (query alone) | turnpath ÷ Polyanya | turnpath re-plan ms vs Polyanya query ms (moved goal) | wasm: turnpath plan ms | wasm: Polyanya bake + query ms (query alone) | wasm: turnpath ÷ Polyanya | wasm: re-plan ms vs query ms | turnpath length | Polyanya length |");
console.log("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
scenes.forEach((s, i) => {
  const [a, b, aw, bw] = [ours[i], theirs[i], oursWasm[i], theirsWasm[i]];
  const name = s.n ? `${s.kind} ${s.n}` : s.kind;
  const lengths = [["turnpath native", a.length], ["turnpath wasm", aw.length], ...(wasiNote ? [] : [["Polyanya wasm", bw.length]])];
  for (const [who, l] of lengths) if (!agree(l, b.length, s.tol)) flags.push(`${name}: ${who} length ${l} vs Polyanya native ${b.length}`);
  for (const [who, l] of [["turnpath native", a.moved_length], ["turnpath wasm", aw.moved_length], ...(wasiNote ? [] : [["Polyanya wasm", bw.moved_length]])]) {
    if (!agree(l, b.moved_length, s.tol)) flags.push(`${name} (moved goal): ${who} length ${l} vs Polyanya native ${b.moved_length}`);
  }
  if (a.generator_agrees === false) flags.push(`${name}: the scene file differs from benches/common/scene_gen.rs`);
  if (s.mismatch) flags.push(`${name}: the scene file differs from benches/scene_gen.mjs`);
  if (!a.as_given) flags.push(`${name}: a non-convex obstacle (turnpath's hull would differ from Polyanya's hole)`);
  if (!a.query_graph || !aw.query_graph) flags.push(`${name}: turnpath fell back to the full graph`);
  if (!a.replan_reused || !aw.replan_reused) flags.push(`${name}: a re-plan did not reuse the query graph`);
  const mark = flags.some((x) => x.startsWith(name)) ? " ⚠" : "";
  const row = (x, y) => `${f(ms(x, "plan_ms"))} | ${f(ms(y, "bake_query_ms"))} (${f(ms(y, "query_ms"), 3)}) | ${ratio(ms(x, "plan_ms"), ms(y, "bake_query_ms"))} | ${f(ms(x, "replan_ms"), 3)} vs ${f(ms(y, "moved_query_ms"), 3)}`;
  console.log(`| ${s.kind} | ${a.vertices} | ${row(a, b)} | ${row(aw, bw)} | ${f(a.length, 4)}${mark} | ${f(b.length, 4)}${mark} |`);
});
if (wasiNote) console.log(`\n${wasiNote}`);
console.log(flags.length ? `\nDisagreements (relative tolerance ${TOL}):\n\n${flags.map((x) => `- ${x}`).join("\n")}` : `\nAll lengths agree to ${TOL} relative, the SLAM map's to 1e-9 (corner and moved goal, native and wasm, both engines).`);

console.log("\nWhere turnpath's native time goes (one plan with the stage clock, wall ms; passes = per-node visibility passes the A* query ran, of the nodes):\n");
console.log("| scene | vertices | obstacles ms | visibility + A* ms | finish ms | passes / nodes | re-plan passes | Polyanya bake ms | Polyanya polygons |");
console.log("|---|---:|---:|---:|---:|---:|---:|---:|---:|");
scenes.forEach((s, i) => {
  const [a, b] = [ours[i], theirs[i]];
  console.log(`| ${s.kind} | ${a.vertices} | ${f(a.obstacles_ms)} | ${f(a.visibility_ms)} | ${f(a.search_ms)} | ${a.expanded} / ${a.nodes} | ${a.replan_expanded} | ${f(ms(b, "bake_ms"))} | ${b.polygons} |`);
});
