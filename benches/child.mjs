// A piece of a benchmark in a child Node process (benches/wasm_big_maps.mjs per map,
// benches/polyanya_wasi.mjs for the Polyanya peer): a crash of Node there (a signal, an
// uncaught error, a time-out) costs that child's figures only, and says why in words the
// reports print ("Polyanya wasm crashed (signal SIGABRT)").
import { spawnSync } from "node:child_process";

/** A child that runs longer than this (BENCH_CHILD_TIMEOUT_S) is stopped and reported as timed out. */
const TIMEOUT_S = Number(process.env.BENCH_CHILD_TIMEOUT_S) || 3600;

/**
 * `node ...args` in a child process; its stdout, or why there is none. `who` names it in
 * the reason. The child's stderr is passed on to this process's (run.sh keeps it in
 * target/bench/bench.log).
 * @param {string} who @param {string[]} args
 * @returns {{ out: string } | { why: string }}
 */
export function nodeChild(who, args) {
  const r = spawnSync(process.execPath, args, { encoding: "utf8", maxBuffer: 1 << 28, timeout: TIMEOUT_S * 1000, stdio: ["ignore", "pipe", "pipe"] });
  if (r.stderr) process.stderr.write(r.stderr);
  // What it said: a Rust panic (its place and message: two lines), an error's first line, else its last line.
  const said = (r.stderr ?? "").split("\n").map((l) => l.trim()).filter(Boolean);
  const panic = said.findIndex((l) => / panicked at /.test(l));
  const last = panic >= 0 ? said.slice(panic, panic + 2).join(" ") : (said.find((l) => /^\w*Error\b/.test(l)) ?? said.pop() ?? "");
  if (r.error && /ETIMEDOUT/.test(String(r.error.message))) return { why: `${who} timed out after ${TIMEOUT_S} s` };
  if (r.error) return { why: `${who} did not run (${r.error.message})` };
  if (r.signal) return { why: `${who} crashed (signal ${r.signal})` };
  if (r.status !== 0) return { why: `${who} exited with code ${r.status}${last ? `: ${last}` : ""}` };
  return { out: r.stdout };
}
