// Types of turnpath's JavaScript entry (index.js); the engine's own are in turnpath.d.ts.
// index.js wraps each engine entry point (arguments checked, panics recovered), with the
// engine's signatures.
export {
  Engine,
  plan_json,
  detect_json,
  render_polygons_rgba,
  vehicle_limits,
  encode_link,
  decode_link,
  detectLimits,
  defaultLayers,
  last_panic,
  debug_panic,
} from './turnpath.js';

/** Load and instantiate the engine once (Node reads the wasm beside this file, a browser fetches it). */
export function init(source?: BufferSource | WebAssembly.Module | URL | Response | Promise<Response>): Promise<unknown>;

/**
 * The JSON types (generated from the engine's: `Plan` is the CLI's plan JSON, with `why`,
 * `graph`, `expanded` and `nudged`). Coordinates in the pixel-area frame (y down).
 */
export type { Scene, Plan, Why, Detection, PictureScene, SharedMap, DetectLimits, Vehicle, Obstacle, Point } from './types.gen.js';
import type { Plan, Scene } from './types.gen.js';

/** The result of planning: the CLI's plan JSON. */
export type PlanResult = Plan;

/**
 * Plan a scene (an object or its JSON text); "no path" is `reachable: false`, bad input
 * throws (a `TypeError` naming the argument when it is not a scene object or text).
 */
export function plan(scene: Scene | string): Promise<PlanResult>;
