// @ts-check
// The phases of opening a map (file read, import, the worker's set-up and plan, the draw),
// as User Timing measures in the realm that runs them (page or worker), so DevTools and the
// browser bench (benches/browser_bench.mjs) read where a big map's first path spends its
// time. Only a map's open is measured, never a drag frame: the timeline keeps every entry.

/**
 * Run `fn` and record its wall time as the measure `name` (a promise is timed until it
 * settles); `detail` is kept with it (sizes, counts).
 * @template T @param {string} name @param {() => T} fn @param {unknown} [detail]
 * @returns {T}
 */
export function phase(name, fn, detail) {
  const start = performance.now();
  const done = () => measured(name, start, detail);
  const r = fn();
  if (r instanceof Promise) return /** @type {T} */ (r.finally(done));
  done();
  return r;
}

/**
 * Record the measure `name` from `start` (a `performance.now()` reading) to `end` (now
 * when not given).
 * @param {string} name @param {number} start @param {unknown} [detail] @param {number} [end]
 */
export function measured(name, start, detail, end) {
  try {
    performance.measure(name, end === undefined ? { start, detail } : { start, end, detail });
  } catch {
    // A realm without User Timing Level 3 (options object) measures nothing.
  }
}
