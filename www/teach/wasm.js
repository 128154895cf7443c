// @ts-check
// Loose access to the wasm engine for the teaching panel. The panel runs Engines of its own
// (so choosing a search here never disturbs the app's plan), made from the class of the
// engine the app hands over: the app's engine.js stays the only module that imports the
// wasm package. Every method is checked for first: one the build lacks gives `undefined`
// and the panel falls back to computing the same thing in JS (see geometry.js, search.js).

/**
 * A fresh Engine of the same class as `like`, or null.
 * @param {any} like
 * @returns {any}
 */
export function newEngine(like) {
  const C = like?.constructor;
  if (typeof C !== 'function' || C === Object) return null;
  try {
    return new C();
  } catch {
    return null;
  }
}

/**
 * The raw Engine behind an app wrapper (or the object itself).
 * @param {any} e
 * @returns {any}
 */
export function rawEngine(e) {
  if (!e) return null;
  if (typeof e.nodes === 'function' || typeof e.set_scene === 'function') return e;
  for (const k of ['engine', 'raw', 'inner', 'wasm']) {
    const inner = e[k];
    if (inner && (typeof inner.nodes === 'function' || typeof inner.set_scene === 'function')) return inner;
  }
  return e;
}

/**
 * Call `name` on `engine` if it exists; errors (e.g. nothing planned yet) give undefined.
 * @param {any} engine
 * @param {string} name
 * @param {...any} args
 * @returns {any}
 */
export function call(engine, name, ...args) {
  if (!engine || typeof engine[name] !== 'function') return undefined;
  try {
    return engine[name](...args);
  } catch {
    return undefined;
  }
}

/** @param {any} engine @param {string} name */
export function has(engine, name) {
  return !!engine && typeof engine[name] === 'function';
}

/** A typed array or array as a plain number array. @param {any} v @returns {number[]} */
export function nums(v) {
  if (!v || typeof v.length !== 'number') return [];
  return Array.from(/** @type {ArrayLike<number>} */ (v), Number);
}

/** Flat [x0,y0,…] → [[x0,y0],…]. @param {number[]} flat @returns {[number, number][]} */
export function points(flat) {
  /** @type {[number, number][]} */
  const out = [];
  for (let i = 0; i + 1 < flat.length; i += 2) out.push([flat[i], flat[i + 1]]);
  return out;
}

/** Flat [a0,b0,…] → [[a0,b0],…]. @param {number[]} flat @returns {[number, number][]} */
export const pairs = points;

/**
 * Flat points + offsets (counted in points) → polygons.
 * @param {number[]} flat
 * @param {number[]} offsets
 * @returns {[number, number][][]}
 */
export function polygons(flat, offsets) {
  const pts = points(flat);
  /** @type {[number, number][][]} */
  const out = [];
  for (let i = 0; i + 1 < offsets.length; i++) out.push(pts.slice(offsets[i], offsets[i + 1]));
  return out;
}

/**
 * Flat values split by offsets (for g values and index lists per boundary).
 * @param {number[]} flat
 * @param {number[]} offsets
 * @returns {number[][]}
 */
export function split(flat, offsets) {
  /** @type {number[][]} */
  const out = [];
  for (let i = 0; i + 1 < offsets.length; i++) out.push(flat.slice(offsets[i], offsets[i + 1]));
  return out;
}

/** JSON.parse that gives undefined on bad input. @param {any} s @returns {any} */
export function parseJSON(s) {
  if (typeof s !== 'string') return s ?? undefined;
  try {
    return JSON.parse(s);
  } catch {
    return undefined;
  }
}
