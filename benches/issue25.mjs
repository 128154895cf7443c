// Issue 25's targets in one table (`make bench`, after the big-map pieces): every map the
// native bench measured (benches/big_maps.rs → target/bench/big_maps.json), beside its wasm
// figures (benches/wasm_big_maps.mjs → target/bench/wasm_big_maps.json) and, for the maps
// the browser bench opened, the tab's memory (benches/browser_bench.mjs →
// target/bench/browser_big_maps.json); each figure next to Polyanya's from the same run and
// a met / not met per target. A figure that is missing says why: "not measured (why)" (a
// piece that did not run or stopped early, a map whose run crashed, no peer), and counts as
// not measured.
// Reads only those files (no planning here). Usage: node benches/issue25.mjs
import { existsSync, readFileSync, statSync } from "node:fs";

const root = new URL("..", import.meta.url).pathname;
const read = (name) => {
  const f = `${root}target/bench/${name}`;
  return existsSync(f) ? JSON.parse(readFileSync(f, "utf8")) : null;
};
const native = read("big_maps.json");
const wasm = read("wasm_big_maps.json");
const browser = read("browser_big_maps.json");
/** When a piece's figures were written (a piece left out of this run keeps its last run's file). */
const written = (name) => {
  const f = `${root}target/bench/${name}`;
  return existsSync(f) ? statSync(f).mtime.toISOString().slice(0, 16).replace("T", " ") + " UTC" : null;
};

const TOL = 1e-5;
/** Issue 25's bounds (item 3: open, query, drag, edit; item 5: memory). */
const DRAG_MS = 8, EDIT_MS = 16, MEMORY_MB = 300;

const num = (x) => (typeof x === "number" && Number.isFinite(x) ? x : NaN);
const f = (x, d = 1) => (Number.isFinite(x) ? x.toFixed(d) : "—");
/** A figure, or "not measured (why)" when it is missing. */
const fig = (x, d, why) => (Number.isFinite(x) ? f(x, d) : `not measured (${why ?? "no figure"})`);
/** "figure" and met / not met against `bound`; "not measured (why)" without the figure. */
function judged(figure, bound, d = 1, why = null) {
  if (!Number.isFinite(figure) || !Number.isFinite(bound)) return { text: fig(figure, d, why), met: null };
  const met = figure <= bound;
  return { text: `${f(figure, d)}, ${met ? "met" : "**not met**"}`, met };
}
/** Ours against Polyanya's: "ours vs theirs (ratio×), met" with the target ours ≤ 1.0 × theirs; a missing side "not measured (why)". */
function versus(ours, theirs, d = 1, whyOurs = null, whyTheirs = null) {
  if (!Number.isFinite(ours)) return { text: fig(ours, d, whyOurs), met: null };
  if (!Number.isFinite(theirs)) return { text: `${f(ours, d)} vs ${fig(theirs, d, whyTheirs ?? "no peer")}`, met: null };
  const met = ours <= theirs;
  return { text: `${f(ours, d)} vs ${f(theirs, d)} (${(ours / theirs).toFixed(2)}×), ${met ? "met" : "**not met**"}`, met };
}
const wall = (c) => ({ ...c, text: `${c.text} (wall)` });
const sameLength = (a, b) => a === b || Math.abs(a - b) <= TOL * Math.max(Math.abs(a), Math.abs(b));

console.log("\n### Issue 25: every target, native and wasm, beside Polyanya in the same run\n");
if (!native) {
  console.log("No target/bench/big_maps.json: the native big-map piece did not run or failed (see target/bench/bench.log); nothing to judge.");
  process.exit(0);
}
console.log(
  `Figures written: native ${written("big_maps.json")}, wasm ${written("wasm_big_maps.json") ?? "none"}, browser ${written("browser_big_maps.json") ?? "none"} (a piece not run now keeps its last run's figures).\n`,
);
const wasmOf = new Map((wasm?.maps ?? []).map((m) => [m.map, m]));
const tabOf = new Map((browser?.maps ?? []).map((m) => [m.map, m]));
/** Why a map has no turnpath wasm figures (null: it has them). */
function wasmWhy(w) {
  if (!wasm) return "the wasm piece did not run or failed";
  if (!w) return wasm.complete === false ? "the wasm piece stopped before this map" : "not in the wasm run";
  return w.why ?? null;
}
/** Why a map has no Polyanya wasm figures (null: it has them). */
function peerWasmWhy(w) {
  if (!wasm || !w) return wasmWhy(w);
  if (w.polyanya) return null;
  return w.polyanya_why ?? (wasm.polyanya_note ? "no Polyanya wasm build" : "no Polyanya wasm figures");
}
console.log(
  `${native.note} A cell is 2 × 2 px (cell (x, y) covers [2x, 2x + 2] × [2y, 2y + 2] in the pixel-area frame, y down; ` +
    "a problem's ends at its cells' centres, (2x + 1, 2y + 1)); turnpath plans the map's scene at corner simplification 0 " +
    "(the exact outline of the blocked cells, `convexify: false`, margin 0) and Polyanya 0.18 (`default-features = false`, " +
    "merged and baked mesh) the exact outline of the free cells around the start: the same free region. " +
    "**graph** = the planner the engine picked by default (`Plan::graph` natively: `GraphMode::Auto`; wasm: `Engine.graph_mode()` " +
    "with the page's choice for a map, `set_full_graph(false)`). Times are CPU ms of the measuring thread unless marked wall " +
    "(`CLOCK_THREAD_CPUTIME_ID` everywhere: natively `clock_gettime`, in Node and in Polyanya's wasm32-wasip1 build `node:wasi`'s " +
    "`clock_time_get` of the thread's CPU clock, which reads the same; benches/common/cpu_clock.rs, benches/cpu_clock.mjs), " +
    `each mean over a batch that ran at least ${f(num(native.batch_ms), 0)} ms of CPU (never one short call against the clock; the calls per batch are listed under the table). ` +
    "**open** = map → first path, a fresh planner: natively the `.map` text (in memory, not read from disk) → cells → outlines → " +
    "scene → path (the problem's ends given to the importer, as Polyanya is given its query); in wasm `Engine.open_movingai` " +
    "(the same text and the problem's ends, given to its open likewise) → `plan`, a fresh Engine, after one open of the same map " +
    "(as Polyanya's follows a warm-up bake and the app's worker compiles the open's code first: V8 compiles a wasm function at its " +
    "first call; the first open's figure is in the wasm piece's table); beside Polyanya's " +
    "bake + one query (triangulate, merge, bake, query, from the free region's rings in memory: its tracing of the cells is " +
    "not counted), natively and as wasm32-wasip1 under Node. **query** = the six problems in turn on one planner, " +
    "round after round (at least two) until the batch is long enough (the ends moved across the map; mean per query), beside " +
    "Polyanya's query on its baked mesh, the same problems batched the same way (natively and as wasm32-wasip1). **drag** = the first " +
    "goal moved round a 3-cell circle in wasm, round after round likewise, CPU p95 per frame over every frame " +
    `(wall p95 after it), target ≤ ${DRAG_MS} ms at 1024 cells. **edit** = the worse of the furniture and the ` +
    `wall-corner edit (60 frames each through the live-edit path), CPU p95 per frame, target ≤ ${EDIT_MS} ms at 512 cells. ` +
    "**memory** = natively the peak resident set (VmHWM) of a child process that opens the map and plans its problems; in the tab the " +
    "JS heaps at their peak (the page's + the workers', `Runtime.getHeapUsage` over a DevTools session of playwright-core, sampled every 250 ms " +
    "while the map was opened, its longest problem planned and the goal dragged) + every wasm memory (`memory.buffer.byteLength` of the page's " +
    "and the workers' instances; a wasm memory never shrinks, so its size is its peak), judged; beside it " +
    "the renderer process's peak resident set (VmHWM: the workers' JS heaps and Chromium's own share in it), not judged " +
    `(only the maps the browser bench opens); target ≤ ${MEMORY_MB} MB at 1024 cells. ` +
    "The drag, edit and memory bounds are applied to every map (a map smaller than the target's is judged by the same bound). " +
    `**lengths** = turnpath native vs Polyanya native and wasm (${TOL} relative) and turnpath wasm vs native (1e-9).\n`,
);
if (!wasm) console.log("No target/bench/wasm_big_maps.json: the wasm piece did not run or failed; its figures are not measured.\n");
else {
  if (wasm.complete === false) console.log("The wasm piece stopped before its last map (see target/bench/bench.log): the maps after are not measured in wasm.\n");
  if (wasm.polyanya_note) console.log(`${wasm.polyanya_note}\n`);
}
if (!browser) console.log("No target/bench/browser_big_maps.json: the browser bench did not run or failed; the tab's memory is empty.\n");

console.log("| map (cells) | graph: native; wasm | open native ms vs Polyanya | open wasm ms vs Polyanya wasm | query native ms vs Polyanya | query wasm ms vs Polyanya wasm | drag wasm CPU p95 ms (wall p95) | edit native CPU p95 ms | edit wasm CPU p95 ms | memory native peak MB | memory in the tab MB | lengths equal |");
console.log("|---|---|---|---|---|---|---|---|---|---|---|---|");
const tally = { met: 0, not: 0, missing: 0 };
const count = (c) => (c.met === true ? tally.met++ : c.met === false ? tally.not++ : tally.missing++);
for (const { turnpath: a, polyanya: b } of native.maps) {
  const w = wasmOf.get(a.map), tab = tabOf.get(a.map);
  const qs = b?.queries ?? [];
  // Its batch of the problems in turn, timed as ours.
  const pQuery = num(b?.problems_query?.cpu_ms);
  const pBake = num(b?.bake_query_cpu_ms ?? b?.bake_query_ms);
  const nativeEdits = (a.edits ?? []).filter((e) => e.invalid === null || e.invalid === undefined);
  const worst = (list) => (list.some(Number.isFinite) ? Math.max(...list.filter(Number.isFinite)) : NaN);
  const [wWhy, pwWhy] = [wasmWhy(w), peerWasmWhy(w)];
  const peerWhy = b ? null : "no native peer in this run";
  const cells = [
    versus(num(a.open_cpu_ms), pBake, 1, null, peerWhy),
    versus(num(w?.open_cpu_ms), num(w?.polyanya?.bake_query_ms), 1, wWhy, pwWhy),
    // Without a CPU figure (no thread clock) the wall mean (marked).
    Number.isFinite(num(a.query_cpu_ms)) ? versus(num(a.query_cpu_ms), pQuery, 2, null, peerWhy) : wall(versus(num(a.query_ms), pQuery, 2, null, peerWhy)),
    versus(num(w?.query_cpu_ms), num(w?.polyanya?.query_ms), 2, wWhy, pwWhy),
  ];
  const drag = judged(num(w?.drag_cpu_p95_ms), DRAG_MS, 2, wWhy);
  drag.text += w && !wWhy ? ` (${f(num(w.drag_wall_p95_ms), 2)})` : "";
  const editN = judged(worst(nativeEdits.map((e) => num(e.cpu_p95_ms))), EDIT_MS, 2, "no valid edit");
  const editW = judged(worst(Object.values(w?.edits ?? {}).map((e) => num(e.cpu_p95_ms))), EDIT_MS, 2, wWhy ?? "no edit");
  const memN = judged(num(a.memory?.peak_mb), MEMORY_MB, 1, "no memory run");
  // Not opened in the tab: the wasm memory under Node (wasm_big_maps.mjs), not judged.
  const node = w?.memory?.wasm_mb === undefined ? "" : `; wasm under Node ${f(num(w.memory.wasm_mb))}`;
  const tm = tab?.memory;
  const heap = num(tm?.jsHeapPeak);
  const notInTab = browser ? `not opened in the tab${node}` : `not measured (the browser piece did not run or failed)${node}`;
  const memT = tab ? judged(heap + num(tm?.wasm), MEMORY_MB, 1, "no heap figure") : { text: notInTab, met: null };
  if (tab) memT.text += ` (JS heaps ${f(heap)} + wasm ${f(num(tm?.wasm))}; renderer peak RSS ${f(num(tm?.rendererPeak))})`;
  [...cells, drag, editN, editW, memN].forEach(count);
  if (tab) count(memT);
  // Lengths: turnpath native against Polyanya native, and the wasm pieces' own checks.
  const ours = (a.lengths ?? []).map((x) => (x === null ? Infinity : x));
  const theirs = qs.map((q) => (q.length === null ? Infinity : q.length));
  const differ = [];
  if (b) {
    const n = ours.filter((x, i) => i < theirs.length && !sameLength(x, theirs[i])).length;
    if (n) differ.push(`${n} vs Polyanya`);
  }
  if (w?.lengths_differ) differ.push(`${w.lengths_differ} wasm vs native`);
  if (w?.polyanya?.lengths_differ) differ.push(`${w.polyanya.lengths_differ} Polyanya wasm`);
  const checked = [b ? "Polyanya" : null, w && !wWhy ? "wasm" : null, w?.polyanya ? "Polyanya wasm" : null].filter(Boolean);
  const lengths = differ.length ? `**${differ.join(", ")} differ** of ${ours.length}` : checked.length ? `all ${ours.length} (${checked.join(", ")})` : "no peer, no wasm";
  const graphs = `${(a.graphs ?? []).join(", ") || "—"}; ${(w?.graphs ?? []).join(", ") || "—"}`;
  const [wc, hc] = a.cells ?? [];
  console.log(`| ${a.map} (${wc}×${hc}) | ${graphs} | ${cells.map((c) => c.text).join(" | ")} | ${drag.text} | ${editN.text} | ${editW.text} | ${memN.text} | ${memT.text} | ${lengths} |`);
}
const calls = (x) => (Number.isFinite(x) ? String(x) : "—");
const sizes = native.maps.map(({ turnpath: a, polyanya: b }) => {
  const w = wasmOf.get(a.map);
  return `${a.map} ${calls(a.query_calls)} / ${calls(b?.problems_query?.calls)}; ${calls(w?.query_calls)} / ${calls(w?.polyanya?.query_calls)}; ${calls(w?.drag_calls)}`;
});
console.log(`\nCalls per batch (query native: turnpath / Polyanya; query wasm: turnpath / Polyanya; drag frames in wasm): ${sizes.join(" · ")}.`);
console.log(`\nTargets met: ${tally.met}; not met: ${tally.not}; not measured (a piece or the peer missing): ${tally.missing}.`);
try {
  console.log(`Machine load average at the end: ${readFileSync("/proc/loadavg", "utf8").split(" ").slice(0, 3).join(" ")} (wall figures scale with it; CPU figures much less).`);
} catch {
  /* not Linux */
}
