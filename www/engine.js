// @ts-check
// The only module that imports the wasm package.
import init, { Engine } from '../pkg/turnpath.js';

/** Load the wasm module and make an engine handle. */
export async function loadEngine() {
  await init();
  return new Engine();
}
