// @ts-check
// The page's words for lengths, places and sizes, in the scene's own unit: cells on a
// Moving AI map, metres on a framed ROS map, px otherwise, the paper's unnamed units bare.
// Rust formats every one of them (`scene::units::Units`, through the engine's Measure):
// the same function the why-messages, the plan's reasons and the CLI use, so the unit
// lives in the scene (`units`, `px_per_unit`, `frame`) and is never re-derived here.
import { measureOf, obstacleName } from './engine.js';

/** @typedef {{units?: string, px_per_unit?: number, frame?: unknown} | null | undefined} UnitFields */

/** The unit's word: "px", "cells", "m", a label, or '' for the paper's units. @param {UnitFields} scene */
export function unitOf(scene) {
  return measureOf(scene).word();
}

/** A length of `px` pixels in the unit: "119.64 cells", "37.43". @param {UnitFields} scene @param {number} px */
export function lengthText(scene, px, digits = 2) {
  return measureOf(scene).length_at(px, digits);
}

/** The same with the pixels beside when the unit is not px: "119.64 cells (239.28 px)". @param {UnitFields} scene @param {number} px */
export function lengthAndPx(scene, px, digits = 2) {
  return measureOf(scene).length_and_px(px, digits);
}

/** A length as a bare number in the unit, for a table whose head names it: "119.64", "∞". @param {UnitFields} scene @param {number} px */
export function numberText(scene, px, digits = 2) {
  return measureOf(scene).number(px, digits);
}

/**
 * The one conversion of a panel field shown in the scene's unit (the band, the corner
 * simplification, a regular polygon's radius): the field's value from `px`, and back.
 * @param {UnitFields} scene @param {number} px
 */
export function fieldValue(scene, px) {
  return measureOf(scene).in_unit(px);
}

/** A panel field's value (in the scene's unit) in px, for the engine. @param {UnitFields} scene @param {number} v */
export function fieldPx(scene, v) {
  return measureOf(scene).to_px(v);
}

/** A place: "(12.5, 4.5) cells", "(1.23, -4.50) m" in a map frame. @param {UnitFields} scene @param {number} x @param {number} y */
export function pointText(scene, x, y) {
  return measureOf(scene).point(x, y);
}

/** A map's size: "65×81 cells (130×162 px)". @param {UnitFields} scene @param {number} w @param {number} h */
export function sizeText(scene, w, h) {
  return measureOf(scene).size(w, h);
}

/**
 * The arrow keys' steps (1 px, Shift 10 px), said in the scene's unit too where it is not
 * px: "1 px = 0.50 cells (Shift: 10 px = 5.00 cells)", "1 px (Shift: 10 px)".
 * @param {UnitFields} scene
 */
export function nudgeText(scene) {
  const one = lengthText(scene, 1);
  return lengthAndPx(scene, 1) === one
    ? '1 px (Shift: 10 px)'
    : `1 px = ${one} (Shift: 10 px = ${lengthText(scene, 10)})`;
}

/** Whether lengths are plain pixels (no conversion to show). @param {UnitFields} scene */
export function inPixels(scene) {
  return measureOf(scene).is_px();
}

/**
 * Scene obstacle `index` (0-based, the input's order) for a list or a hint, capitalised:
 * "Obstacle 1", the engine's one numbering (the messages say "obstacle 1" too; the JSON
 * keeps its 0-based index). @param {number} index
 */
export function obstacleLabel(index) {
  const name = obstacleName(index);
  return name.charAt(0).toUpperCase() + name.slice(1);
}
