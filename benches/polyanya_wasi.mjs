// Polyanya's wasm32-wasip1 build (the bench-only crate benches/polyanya/) under Node's
// node:wasi, always in a child Node process: benches/wasm_big_maps.mjs runs it once per map
// and benches/polyanya_plan.mjs once for its scenes, so an abort of Node costs that child's
// figures only, named by the signal ("Polyanya wasm crashed (signal SIGABRT)"), never the
// piece's other figures.
//
// Why Node aborted (gen-city-1024, Node 20, found with gdb): node:wasi's calls are V8 "fast
// API calls" when the caller is optimized code, and fd_write allocates through a memory
// manager that reports the bytes to V8 (Isolate::AdjustAmountOfExternalAllocatedMemory),
// which may finish a garbage collection inside the fast call. That collection ran the WASI
// object's weak callback while the program was still in it (~WASI → uvwasi_destroy), and
// uvwasi's destroy of the fd table's mutex, held by the running fd_write, fails (EBUSY):
// libuv aborts without a word. The wasm memory's growth counts as external memory, so on a
// big map a collection was due when the peer printed its figures, and all of them were
// lost; no stack or memory setting changes that. (A wasip1 program that grows its memory by
// 32 MB and then prints 20,000 lines aborted Node 20.20 three times in three; 16 MB did not.)
// `--no-turbo-fast-api-calls` makes every WASI call an ordinary API call, which may collect
// safely (the same program: three runs in three clean); the child runs with it. Only the
// peer's calls to the clock and to stdout are affected: a few per batch of queries.
//
// As a program: node --no-turbo-fast-api-calls benches/polyanya_wasi.mjs WASM DIR FILE…
// runs WASM with DIR preopened as /maps on /maps/FILE…; the peer's JSON lines on stdout.
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { WASI } from "node:wasi";
import { nodeChild } from "./child.mjs";

const root = new URL("..", import.meta.url).pathname;
const self = fileURLToPath(import.meta.url);
/** Polyanya's wasm target (BENCH_WASI_TARGET: a target not installed shows the note a machine without it gets). */
export const WASI_TARGET = process.env.BENCH_WASI_TARGET || "wasm32-wasip1";
/**
 * Builds the peer for WASI_TARGET (cargo does nothing when it is up to date: a wasm left
 * from an older peer source would time another way). Its .wasm path, or a note why not.
 * @returns {{ wasm: string } | { note: string }}
 */
export function buildPolyanyaWasi() {
  try {
    execFileSync("cargo", ["build", "--release", "--target", WASI_TARGET, "--manifest-path", root + "benches/polyanya/Cargo.toml"], { stdio: ["ignore", "ignore", "inherit"] });
  } catch {
    return { note: `Polyanya's ${WASI_TARGET} build failed or the target is not installed (\`make wasi-target\`: \`rustup target add ${WASI_TARGET}\`); its wasm figures are skipped.` };
  }
  return { wasm: root + `benches/polyanya/target/${WASI_TARGET}/release/polyanya-bench.wasm` };
}

/**
 * The peer's wasm on `files` (names in `dir`) in a child Node process (benches/child.mjs):
 * one parsed JSON line per file, or why there are none.
 * @param {string} wasm @param {string} dir @param {string[]} files
 * @returns {{ lines: any[] } | { why: string }}
 */
export function runPolyanyaWasi(wasm, dir, files) {
  const r = nodeChild("Polyanya wasm", ["--no-turbo-fast-api-calls", "--disable-warning=ExperimentalWarning", self, wasm, dir, ...files]);
  if (!("out" in r)) return r;
  const lines = r.out.split("\n").filter((l) => l.startsWith("{")).map((l) => JSON.parse(l));
  if (lines.length !== files.length) return { why: `Polyanya wasm wrote ${lines.length} of ${files.length} results` };
  return { lines };
}

// The child: run the peer here, its stdout this process's.
if (process.argv[1] === self) {
  const [wasm, dir, ...files] = process.argv.slice(2);
  const wasi = new WASI({ version: "preview1", args: ["polyanya-bench", ...files.map((f) => `/maps/${f}`)], preopens: { "/maps": dir }, returnOnExit: true });
  const instance = new WebAssembly.Instance(new WebAssembly.Module(readFileSync(wasm)), wasi.getImportObject());
  process.exitCode = wasi.start(instance);
}
