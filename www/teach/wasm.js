// @ts-check
// Loose access to the wasm engine for the teaching panel's vision views, which detect on a
// view of the page's one engine (engine.js `EngineApi.view`; the panel's plans are the
// planning worker's): engine.js stays the only module that imports the wasm package. A
// call that fails (nothing detected yet, or a method the build lacks) gives `undefined`
// and the panel shows nothing for it:
// it computes no geometry or search itself. A panic is not such a failure: it is thrown on
// (engine.js `panicOf` has shown it and the app makes a new engine with the map).
import { panicOf } from '../engine.js';

/** @typedef {import('../../pkg/turnpath.js').Engine} Engine the wasm engine (its generated .d.ts) */

/** Rethrow `e` if it is an engine panic (it must surface), else let the caller go quiet. @param {unknown} e */
export function unlessPanic(e) {
  if (panicOf(e)) throw e;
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
  } catch (e) {
    unlessPanic(e);
    return undefined;
  }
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
