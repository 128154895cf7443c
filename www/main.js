// @ts-check
// Boots the app.
import { loadEngine } from './engine.js';

async function boot() {
  const summary = /** @type {HTMLElement} */ (document.getElementById('summary'));
  await loadEngine();
  summary.textContent = '0 obstacles';
}

boot();
