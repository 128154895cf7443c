// The benchmarks' clock in Node: this thread's CPU ms, exact (benches/common/cpu_clock.rs is
// the same clock natively and in the Polyanya peer's wasm32-wasip1 build), and the batches
// timed with it. Node 20 has no thread CPU clock of its own: process.cpuUsage() counts
// every thread of the process (V8's compiler and collector threads too: 409 ms against the
// main thread's 238 in a busy loop measured here), and Linux's /proc/thread-self/schedstat
// moves only at the scheduler's ticks (4 ms here). node:wasi's clock_time_get of the
// thread's CPU clock (WASI clock id 3) is the host's clock_gettime(CLOCK_THREAD_CPUTIME_ID)
// of the calling thread: it is read here through a WASI instance of a module that only
// exports a memory for the answer.
import { WASI } from 'node:wasi';
import { performance } from 'node:perf_hooks';

// (module (memory (export "memory") 1)): the WASI calls write their results into it.
// prettier-ignore
const MODULE = new Uint8Array([
  0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00, // magic, version 1
  0x05, 0x03, 0x01, 0x00, 0x01, // memory section: one memory, at least 1 page
  0x07, 0x0a, 0x01, 0x06, 0x6d, 0x65, 0x6d, 0x6f, 0x72, 0x79, 0x02, 0x00, // export "memory"
]);
const THREAD_CPUTIME_ID = 3;

/** @type {(() => number) | null} */
let thread = null;
try {
  const wasi = new WASI({ version: 'preview1' });
  const instance = new WebAssembly.Instance(new WebAssembly.Module(MODULE), {});
  wasi.initialize(instance);
  const memory = /** @type {WebAssembly.Memory} */ (instance.exports.memory);
  const answer = new BigUint64Array(memory.buffer, 0, 1);
  const read = () => {
    const errno = wasi.wasiImport.clock_time_get(THREAD_CPUTIME_ID, 1n, 0);
    return errno === 0 ? Number(answer[0]) / 1e6 : NaN;
  };
  if (Number.isFinite(read())) thread = read;
} catch {
  /* no node:wasi: no thread clock */
}

/** This thread's CPU ms, exact to a microsecond; NaN where the host has no such clock. */
export const cpuMs = () => (thread ? thread() : NaN);

/** What the clock is, for the reports. */
export const CLOCK = thread
  ? "this thread's CPU time (node:wasi clock_time_get, CLOCK_THREAD_CPUTIME_ID)"
  : 'wall time (no thread CPU clock here)';

/**
 * `f(i, round)` for i in 0..n is a round; rounds run until the batch has used `batchMs` of
 * this thread's CPU (wall time without the clock) and at least `minRounds` of them ran, as
 * benches/common/cpu_clock.rs's `batch`. The clock is read once a round for that; `eachCpu`
 * reads it round every call too (only where a figure per call is wanted: the drag's p95).
 * Returns the CPU ms per call over the batch, the calls, each call's wall ms and (eachCpu)
 * CPU ms.
 * @param {number} n @param {number} minRounds @param {number} batchMs @param {boolean} eachCpu
 * @param {(i: number, round: number) => void} f
 */
export function batch(n, minRounds, batchMs, eachCpu, f) {
  const c0 = cpuMs(),
    t0 = performance.now();
  const spent = () => (Number.isFinite(c0) ? cpuMs() - c0 : performance.now() - t0);
  /** @type {number[]} */
  const wall = [],
    cpu = [];
  for (let round = 0; n > 0; round++) {
    for (let i = 0; i < n; i++) {
      const c = eachCpu ? cpuMs() : NaN;
      const t = performance.now();
      f(i, round);
      wall.push(performance.now() - t);
      if (eachCpu) cpu.push(cpuMs() - c);
    }
    if (round + 1 >= minRounds && spent() >= batchMs) break;
  }
  const total = spent();
  return { mean: total / Math.max(1, wall.length), spent: total, calls: wall.length, wall, cpu };
}
