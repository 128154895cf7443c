// @ts-check
/**
 * turnpath for JavaScript: the Rust engine (obstacles from a picture, a safety band, the
 * visibility graph and the exact shortest path) compiled to WebAssembly.
 *
 * ```js
 * import { init, Engine, plan } from 'turnpath';
 * await init();                       // once: loads turnpath_bg.wasm (Node or browser)
 * const result = await plan({ start: [0, 0], goal: [25, 25], obstacles: [[[5, 5], [20, 5], [12, 18]]] });
 * result.length;                      // the shortest path's length in pixels
 * const engine = new Engine();        // the handle the turnpath app uses (flat typed arrays)
 * ```
 *
 * Coordinates are in the pixel-area frame: pixel i covers [i, i+1], y down. Scenes are the
 * JSON the turnpath CLI reads (`turnpath plan --help`); bad input throws an `Error` whose
 * message names the field.
 */
import wasmInit from './turnpath.js';
import * as wasm from './turnpath.js';

export * from './turnpath.js';

/** @type {Promise<unknown>|undefined} */
let ready;

/**
 * Load and instantiate the engine; later calls return the same promise. Without `source`,
 * Node reads `turnpath_bg.wasm` beside this file and a browser fetches it from there.
 * @param {BufferSource|WebAssembly.Module|URL|Response|Promise<Response>} [source] the wasm, when it lives elsewhere
 * @returns {Promise<unknown>}
 */
export function init(source) {
  ready ??= (async () => {
    if (source !== undefined) return wasmInit({ module_or_path: source });
    const url = new URL('./turnpath_bg.wasm', import.meta.url);
    if (url.protocol === 'file:') {
      // Node's fetch() cannot read file: URLs, so hand the bytes over.
      const { readFile } = await import('node:fs/promises');
      return wasmInit({ module_or_path: await readFile(url) });
    }
    return wasmInit({ module_or_path: url });
  })();
  return ready;
}

/**
 * Plan a scene (an object or its JSON text) and return the CLI's plan JSON as an object:
 * `{reachable, reason, length, path, nodes, visible_edges, forbidden_edges, sweeps}`.
 * "No path" is a result (`reachable: false`), not an error.
 * @param {object|string} scene
 * @returns {Promise<{reachable: boolean, reason: string|null, length: number|null, path: number[][], nodes: number, visible_edges: number, forbidden_edges: number, sweeps: number}>}
 */
export async function plan(scene) {
  await init();
  return JSON.parse(wasm.plan_json(typeof scene === 'string' ? scene : JSON.stringify(scene)));
}
