// Types of turnpath's JavaScript entry (index.js); the engine's own are in turnpath.d.ts.
export * from './turnpath.js';

/** Load and instantiate the engine once (Node reads the wasm beside this file, a browser fetches it). */
export function init(
  source?: BufferSource | WebAssembly.Module | URL | Response | Promise<Response>,
): Promise<unknown>;

/** The result of planning: the CLI's plan JSON. Coordinates in the pixel-area frame (y down). */
export interface PlanResult {
  reachable: boolean;
  reason: string | null;
  length: number | null;
  path: [number, number][];
  nodes: number;
  visible_edges: number;
  forbidden_edges: number;
  sweeps: number;
  /** On a map: where a start or goal that a simplified wall covered (its pixel free) was planned from. */
  nudged?: { start?: [number, number]; goal?: [number, number] };
}

/** Plan a scene (an object or its JSON text); "no path" is `reachable: false`, bad input throws. */
export function plan(scene: object | string): Promise<PlanResult>;
