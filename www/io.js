// @ts-check
// Getting maps in and out: file inputs, drag-and-drop, paste; PNG / SVG / scene JSON
// downloads; scene JSON import; the share link button.
import { scenePNG, sceneSVG } from './export.js';
import * as share from './share.js';
import { outerRing } from './engine.js';

/** @param {string} id */
const el = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

const MAX_SCENE_BYTES = 20_000_000;

/**
 * @typedef {import('./main.js').App} App
 * @typedef {Pick<App, 'plan' | 'detection' | 'overlays'> & {
 *   editor: Pick<App['editor'], 'scene'>, ui: Pick<App['ui'], 'layers'>,
 * }} ExportHost  what an export draws (main.js's App is one): the map, its plan, detection,
 *   layers and overlays
 * @typedef {Pick<App, 'alert' | 'newMap'> & {
 *   editor: Pick<App['editor'], 'load'>,
 *   engine: Pick<import('./engine.js').EngineApi, 'update' | 'key' | 'importSvgNoted'>,
 * }} SceneHost  what opening a scene file or a drawing calls: the engine's reader and
 *   validation, the editor's load, alerts
 * @typedef {ExportHost & SceneHost & Pick<App, 'openFiles' | 'openFile' | 'notice' | 'alert' | 'redraw' | 'view' |
 *   'shareState' | 'shareApi'>} IOHost  what the file inputs, drops, pastes, exports and
 *   the share button call
 */

/** @param {IOHost} app */
export function setupIO(app) {
  const image = /** @type {HTMLInputElement} */ (el('open-image'));
  image.addEventListener('change', () => {
    const files = [...(image.files ?? [])];
    image.value = '';
    app.openFiles(files);
  });
  const mapInput = /** @type {HTMLInputElement} */ (el('open-map'));
  mapInput.addEventListener('change', () => {
    const files = [...(mapInput.files ?? [])];
    mapInput.value = '';
    app.openFiles(files);
  });
  const sceneInput = /** @type {HTMLInputElement} */ (el('open-scene'));
  sceneInput.addEventListener('change', () => {
    const f = sceneInput.files?.[0];
    sceneInput.value = '';
    if (f) openSceneFile(app, f);
  });

  const stage = el('stage');
  const drop = el('drop');
  let depth = 0;
  stage.addEventListener('dragenter', (e) => {
    if (!e.dataTransfer?.types.includes('Files')) return;
    e.preventDefault();
    depth++;
    drop.hidden = false;
  });
  stage.addEventListener('dragover', (e) => {
    if (!e.dataTransfer?.types.includes('Files')) return;
    e.preventDefault();
    e.dataTransfer.dropEffect = 'copy';
  });
  stage.addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (!depth) drop.hidden = true;
  });
  stage.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    drop.hidden = true;
    app.openFiles([...(e.dataTransfer?.files ?? [])]);
  });
  window.addEventListener('paste', (e) => {
    const items = e.clipboardData?.items ?? [];
    for (const it of items) {
      if (it.kind === 'file' && it.type.startsWith('image/')) {
        const f = it.getAsFile();
        if (f) {
          e.preventDefault();
          app.openFile(f);
          return;
        }
      }
    }
  });

  // Exports for slides (export.js): the map as drawn, every visible layer and teaching
  // overlay, labels inside the frame, an optional title and caption, a legend; at the
  // screen's zoom or as a 16:9 slide; the PNG at any scale.
  const factor = /** @type {HTMLInputElement} */ (el('export-scale'));
  const state = () => exportState(app);
  const opts = () => ({
    title: /** @type {HTMLInputElement} */ (el('export-title')).value,
    caption: /** @type {HTMLInputElement} */ (el('export-caption')).value,
    slide: /** @type {HTMLInputElement} */ (el('export-slide')).checked,
  });
  /** Say when labels were left out (the placer's rule: no free spot inside the frame). @param {number} n */
  const culled = (n) => {
    if (n) app.notice(`${n} label${n === 1 ? '' : 's'} left out of the export: no free spot beside the node.`);
  };
  el('export-png').addEventListener('click', async () => {
    const f = Math.min(8, Math.max(0.25, Number(factor.value) || 2));
    try {
      const { blob, dropped } = await scenePNG(app.view, state(), f, opts());
      download(blob, `turnpath-map@${f}x.png`);
      culled(dropped);
    } catch (e) {
      app.alert(`The map could not be saved as PNG: ${e instanceof Error ? e.message : String(e)}`);
    }
    app.redraw(); // the overlays drew into the export's frame
  });
  el('export-svg').addEventListener('click', () => {
    const { svg, dropped } = sceneSVG(app.view, state(), opts());
    download(new Blob([svg], { type: 'image/svg+xml' }), 'turnpath-map.svg');
    culled(dropped);
    app.redraw();
  });
  el('export-json').addEventListener('click', () => {
    download(
      new Blob([JSON.stringify(app.editor.scene, null, 1)], { type: 'application/json' }),
      'turnpath-scene.json',
    );
  });
  el('copy-link').addEventListener('click', async () => {
    const note = el('share-note');
    try {
      const r = await share.copyLink(app.shareState, app.shareApi);
      note.textContent = r.message;
      app.notice(r.message);
    } catch (e) {
      note.textContent = `The link could not be copied: ${e instanceof Error ? e.message : String(e)}`;
    }
  });
}

/**
 * What the canvas shows, for an export: no selection, hover or draft.
 * @param {ExportHost} app @returns {import('./render.js').RenderState}
 */
export function exportState(app) {
  return {
    scene: app.editor.scene,
    plan: app.plan,
    detection: app.detection,
    layers: app.ui.layers,
    selected: -1,
    hover: null,
    draft: null,
    draftCursor: null,
    overlays: app.overlays,
  };
}

/** @param {Blob} blob @param {string} name */
function download(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/**
 * Restore a scene JSON file. The engine validates it; on any problem the map stays.
 * @param {SceneHost} app @param {Blob} file
 */
export async function openSceneFile(app, file) {
  if (file.size > MAX_SCENE_BYTES) {
    app.alert('That scene file is too large (over 20 MB); the map is unchanged.');
    return;
  }
  let scene;
  try {
    scene = JSON.parse(await file.text());
  } catch {
    app.alert('That file is not valid JSON, so it is not a turnpath scene; the map is unchanged.');
    return;
  }
  const problem = checkScene(scene);
  if (problem) {
    app.alert(`That is not a turnpath scene: ${problem}. The map is unchanged.`);
    return;
  }
  if (typeof scene.width !== 'number' || typeof scene.height !== 'number') {
    // A loop, not Math.max(...points): a spread of a large scene overflows the call stack.
    let x = Math.max(scene.start[0], scene.goal[0]);
    let y = Math.max(scene.start[1], scene.goal[1]);
    for (const poly of scene.obstacles) {
      for (const p of outerRing(poly)) {
        if (p[0] > x) x = p[0];
        if (p[1] > y) y = p[1];
      }
    }
    scene.width = Math.ceil(x * 1.05) || 100;
    scene.height = Math.ceil(y * 1.05) || 100;
  }
  const name = /** @type {File} */ (file).name;
  loadScene(app, scene, 'That scene', `Scene from ${name || 'a file'}. Drag anything to edit it.`);
}

/**
 * Hand a scene to the engine and, if it takes it, to the editor; else the map stays. The
 * note says where the map came from (unless it is an example): the last map's never stays.
 * @param {SceneHost} app @param {any} scene @param {string} what @param {string} note
 */
function loadScene(app, scene, what, note) {
  if (scene.version !== 2 && scene.version !== 3) scene.version = 1; // 2: walls with holes, a bounded world; 3: a map
  try {
    app.engine.update(scene); // the engine's own validation, with its message
  } catch (e) {
    app.alert(`${what} cannot be planned: ${e instanceof Error ? e.message : String(e)}. The map is unchanged.`);
    app.engine.key = null;
    return;
  }
  app.newMap = true;
  app.editor.load(scene, false);
  if (/** @type {HTMLSelectElement} */ (el('example')).value === 'custom') el('example-note').textContent = note;
}

/**
 * Open an SVG drawing (Inkscape, draw.io) as a map: the engine turns its polygons, rects and
 * straight paths into obstacles, or names the element it cannot read; the map stays then.
 * @param {SceneHost} app @param {Blob} file
 */
export async function openSvgFile(app, file) {
  if (file.size > MAX_SCENE_BYTES) {
    app.alert('That drawing is too large (over 20 MB); the map is unchanged.');
    return;
  }
  let read;
  try {
    read = app.engine.importSvgNoted(await file.text());
  } catch (e) {
    app.alert(`That drawing cannot be a map: ${e instanceof Error ? e.message : String(e)}. The map is unchanged.`);
    return;
  }
  const name = /** @type {File} */ (file).name || 'the drawing';
  loadScene(app, read.scene, 'That drawing', `Drawing ${name}. ${read.note} Drag anything to edit it.`);
}

/** A first shape check, so a wrong file gets a clear message. @param {Record<string, unknown>} s */
function checkScene(s) {
  const pt = (/** @type {unknown} */ p) =>
    Array.isArray(p) && p.length === 2 && p.every((v) => typeof v === 'number' && Number.isFinite(v));
  if (!s || typeof s !== 'object' || Array.isArray(s)) return 'it is not a JSON object';
  if (s.version !== undefined && s.version !== 1 && s.version !== 2 && s.version !== 3)
    return `its version ${String(s.version)} is not one this app reads`;
  if (!pt(s.start)) return '“start” must be [x, y]';
  if (!pt(s.goal)) return '“goal” must be [x, y]';
  if (!Array.isArray(s.obstacles)) return '“obstacles” must be a list of polygons';
  for (let i = 0; i < s.obstacles.length; i++) {
    const p = /** @type {unknown[]} */ (s.obstacles)[i];
    const ring =
      (s.version === 2 || s.version === 3) && p && typeof p === 'object' && !Array.isArray(p)
        ? /** @type {any} */ (p).outer
        : p;
    if (!Array.isArray(ring) || !ring.every(pt)) return `obstacles[${i}] must be a list of [x, y] points`;
  }
  return null;
}
