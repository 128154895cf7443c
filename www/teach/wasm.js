// @ts-check
// Loose access to the wasm engine for the teaching panel. The panel runs Engines of its own
// (so choosing a search here never disturbs the app's plan), made from the class of the
// engine the app hands over: the app's engine.js stays the only module that imports the
// wasm package. A call that fails (nothing planned yet, or a method the build lacks) gives
// `undefined` and the panel shows nothing for it: it computes no geometry or search itself.

/** @typedef {import('../../pkg/turnpath.js').Engine} Engine the wasm engine (its generated .d.ts) */

/**
 * A fresh Engine of the same class as `like`, or null.
 * @param {Engine|null} like
 * @returns {Engine|null}
 */
export function newEngine(like) {
  const C = /** @type {(new () => Engine) | undefined} */ (like?.constructor);
  if (typeof C !== 'function' || /** @type {unknown} */ (C) === Object) return null;
  try {
    return new C();
  } catch {
    return null;
  }
}

/**
 * The raw Engine behind the app's engine wrapper (engine.js's `EngineApi`, which holds it
 * as `engine`), or an Engine handed over as it is.
 * @param {{engine: Engine} | Engine | null} e
 * @returns {Engine|null}
 */
export function rawEngine(e) {
  if (!e) return null;
  return 'set_scene' in e ? e : e.engine;
}

/**
 * Call method `name` on `engine`; errors (e.g. nothing planned yet) give undefined.
 * @template {keyof Engine} K
 * @param {Engine|null|undefined} engine
 * @param {K} name
 * @param {Engine[K] extends (...a: infer A) => unknown ? A : never} args
 * @returns {(Engine[K] extends (...a: never[]) => infer R ? R : never) | undefined}
 */
export function call(engine, name, ...args) {
  const f = engine?.[name];
  if (!engine || typeof f !== 'function') return undefined;
  try {
    return /** @type {Function} */ (f).apply(engine, args);
  } catch {
    return undefined;
  }
}

/** @param {Engine|null|undefined} engine @param {keyof Engine} name */
export function has(engine, name) {
  return !!engine && typeof engine[name] === 'function';
}

/** A typed array or array as a plain number array. @param {unknown} v @returns {number[]} */
export function nums(v) {
  if (!v || typeof (/** @type {{length?: unknown}} */ (v).length) !== 'number') return [];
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

/** JSON.parse that gives undefined on bad input (JSON's own value: any). @param {unknown} s @returns {any} */
export function parseJSON(s) {
  if (typeof s !== 'string') return s ?? undefined;
  try {
    return JSON.parse(s);
  } catch {
    return undefined;
  }
}
