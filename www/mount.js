// @ts-check
// What the app mounts after its first paint: the teaching panel (optional: the app works
// without it) and the service worker (offline and install).
import { messageOf } from './engine.js';
import { keySheet, openKeys } from './actions.js';

/**
 * @typedef {import('./main.js').App} App
 * @typedef {Pick<App, 'teach' | 'engine' | 'plannedHooks' | 'newMapHooks' | 'redraw' | 'overlays' |
 *   'baseOverlays' | 'canvas' | 'imageData' | 'ui'> & {
 *   editor: Pick<App['editor'], 'scene'>, planner: Pick<App['planner'], 'compare' | 'teach'>,
 *   view: Pick<App['view'], 'toWorld'>,
 * }} TeachHost  what the teaching panel is wired to (main.js's App is one)
 */

/** @param {string} id */
const el = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

/**
 * Load an optional module (the teaching panel) when this build has it; the app works
 * without it. @param {string} url relative to this file
 */
export async function loadOptional(url) {
  try {
    return await import(url);
  } catch {
    return null;
  }
}

/** Mount the teaching panel into the "Learn" section. @param {TeachHost} app @param {{mountTeaching?: Function}|null} mod */
export function mountTeach(app, mod) {
  if (!mod?.mountTeaching) return;
  const css = document.createElement('link');
  css.rel = 'stylesheet';
  css.href = new URL('./teach.css', import.meta.url).href;
  document.head.append(css);
  const body = el('teach-body');
  body.textContent = '';
  app.teach = mod.mountTeaching(body, {
    engine: app.engine, // the page's one engine: the vision views detect a picture on it; nothing is planned there
    getScene: () => app.editor.scene,
    compare: () => app.planner.compare(), // planned in the worker, never on the page
    teach: (/** @type {import('./planner.js').TeachQuestion} */ q) => app.planner.teach(q), // the lesson: the worker's too
    onPlanned: (/** @type {() => void} */ cb) => app.plannedHooks.push(cb),
    requestRedraw: () => app.redraw(),
    setOverlay: (/** @type {import('./render.js').Overlay} */ fn) => {
      app.overlays = [...app.baseOverlays, fn]; // the app's own (the no-path marks) stay under it
      app.redraw();
    },
    canvasEl: app.canvas,
    toWorld: (/** @type {number} */ cx, /** @type {number} */ cy) => {
      const r = app.canvas.getBoundingClientRect();
      return app.view.toWorld(cx - r.left, cy - r.top);
    },
    getImageData: () => app.imageData(),
    detectParams: () => ({ k: app.ui.detect.k, c: app.ui.detect.c, r: app.ui.detect.radius }),
    onNewMap: (/** @type {() => void} */ cb) => app.newMapHooks.push(cb),
    keySheet,
    showKeys: openKeys,
  });
}

/**
 * The service worker (sw.js, next to index.html) caches the app shell and the engine, so
 * the site opens offline after one visit and can be installed. Not on file:// or where
 * the browser has none.
 */
export function registerServiceWorker() {
  if (!('serviceWorker' in navigator) || !window.isSecureContext) return;
  navigator.serviceWorker.register(new URL('../sw.js', import.meta.url), { scope: './' }).catch((e) => {
    console.warn('turnpath: offline support is off:', messageOf(e));
  });
}
