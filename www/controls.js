// @ts-check
// The side panel: examples, layers, detection, vehicle and method settings (their fields
// from settings.js's table), export and share buttons (the toolbar's are actions.js's).
// Reads and writes the app's state; never builds HTML from strings.
import { LAYERS } from './render.js';
import { bindButtons, syncButtons } from './actions.js';
import {
  buildFields,
  idsOf,
  readDetect,
  readField,
  writeField,
  showSettings,
  sceneDefaults,
  VEHICLE_KEYS,
  round,
} from './settings.js';
import { EXAMPLES, DEFAULT_VEHICLE, DEFAULT_SCALE, PAPER_VEHICLE } from './examples.js';
import { lengthText, obstacleLabel, unitOf } from './units.js';

/** @param {string} id */
const $ = (id) => /** @type {HTMLInputElement} */ (document.getElementById(id));

/**
 * @typedef {import('./main.js').App} App
 * @typedef {{ui: {layers: import('./types.js').Layers}, plan: import('./types.js').PlanView|null,
 *   detection: unknown, overlays: import('./render.js').Overlay[]}} LayerState  what the layer boxes read
 * @typedef {LayerState & Pick<App, 'limits' | 'ui' | 'shareApi' | 'loadExample' | 'layersChanged' | 'redetect' |
 *   'cancelPlan'> & {
 *   editor: Pick<import('./editor.js').Editor, 'scene' | 'setFields'>,
 *   engine: Pick<import('./engine.js').EngineApi, 'marginOf' | 'vehicleLimits'>,
 *   input: Pick<import('./input.js').Input, 'host' | 'item' | 'selectItem'>,
 * }} ControlsHost  what the panel reads and calls (main.js's App is one): the map's settings
 *   through the editor, the engine's margin and limits, the selection, the app's commands
 */

/** The scene defaults Rust defines (settings.js reads them from the engine once). @type {import('./settings.js').SceneDefaults|null} */
let defaults = null;

/** Build the panel's dynamic parts and wire every control. @param {ControlsHost} app */
export function setupControls(app) {
  // The settings fields, built from the one table (settings.js) with the engine's ranges.
  buildFields(app.limits);
  const select = /** @type {HTMLSelectElement} */ (document.getElementById('example'));
  for (const ex of EXAMPLES) {
    const o = document.createElement('option');
    o.value = ex.id;
    o.textContent = ex.label;
    select.append(o);
  }
  const custom = document.createElement('option');
  custom.value = 'custom';
  custom.textContent = 'Your map';
  custom.hidden = true;
  select.append(custom);
  select.addEventListener('change', () => app.loadExample(select.value));

  const layers = /** @type {HTMLElement} */ (document.getElementById('layers'));
  for (const l of LAYERS) {
    const label = document.createElement('label');
    label.className = 'check';
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.id = `layer-${l.id}`;
    box.dataset.layer = l.id;
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.setAttribute('aria-hidden', 'true');
    sw.style.background = l.color;
    // The accessible name is exactly the layer's label.
    const text = document.createElement('span');
    text.textContent = l.label;
    label.append(box, sw, text);
    layers.append(label);
    box.addEventListener('change', () => {
      app.ui.layers[l.id] = box.checked;
      app.layersChanged(l.id);
    });
  }

  // Detection parameters re-run detection on the image the map came from, live while
  // typing or spinning ("input"); "change" catches browsers that only send that. The app
  // keeps one job in the worker and skips settings the map already shows.
  for (const id of idsOf('detect')) {
    const changed = () => {
      const d = readDetect(app.limits);
      if (!d) return; // a half-typed or out-of-range value: wait for a usable one
      writeField('p-threshold', String(readField('p-threshold', { text: true })), d.threshold === 'otsu');
      app.ui.detect = d;
      app.redetect();
    };
    $(id).addEventListener('input', changed);
    $(id).addEventListener('change', changed);
    // Leaving a field with an unusable value shows the setting in use again.
    $(id).addEventListener('blur', () => {
      if (!readDetect(app.limits)) syncControls(app);
    });
  }

  // Vehicle fields and the band.
  for (const id of [...idsOf('vehicle'), ...idsOf('band')]) $(id).addEventListener('change', () => vehicleChanged(app));

  // The methods: each field is the scene key of its name.
  for (const id of ['visibility', 'search']) {
    for (const r of document.querySelectorAll(`input[name="${id}"]`))
      r.addEventListener('change', () => app.editor.setFields({ [id]: readField(id) }));
  }
  for (const [id, key] of [
    ['m-convexify', 'convexify'],
    ['m-smooth', 'smooth'],
  ])
    $(id).addEventListener('change', () => app.editor.setFields({ [key]: readField(id) }));
  $('v-paper').addEventListener('click', () =>
    app.editor.setFields({ vehicle: { ...PAPER_VEHICLE }, margin: undefined }),
  );
  $('v-robot').addEventListener('click', () =>
    app.editor.setFields({ vehicle: { ...DEFAULT_VEHICLE }, margin: undefined }),
  );

  // The toolbar's buttons (tools, delete, undo, redo, zoom, fit) and "?" are the action table's.
  bindButtons(app.input.host);
  const items = /** @type {HTMLSelectElement} */ (document.getElementById('item-select'));
  items.addEventListener('change', () => app.input.selectItem(items.value ? JSON.parse(items.value) : null));
  $('cancel-plan').addEventListener('click', () => app.cancelPlan());
  $('learn-open').addEventListener('click', () => openLearn());

  const toggle = $('panel-toggle');
  toggle.addEventListener('click', () => {
    const panel = /** @type {HTMLElement} */ (document.getElementById('panel'));
    const collapsed = panel.classList.toggle('collapsed');
    toggle.setAttribute('aria-expanded', String(!collapsed));
  });
}

/** Open the Learn section (from the top bar) and bring it into view. */
export function openLearn() {
  const panel = /** @type {HTMLElement} */ (document.getElementById('panel'));
  if (panel.classList.contains('collapsed')) $('panel-toggle').click();
  const teach = /** @type {HTMLDetailsElement} */ (document.getElementById('teach'));
  teach.open = true;
  // On a phone the page splits (style.css): the map stays on top, the panel scrolls to Learn.
  window.scrollTo({ top: 0 });
  teach.scrollIntoView({ block: 'start' });
  /** @type {HTMLElement} */ (teach.querySelector('summary')).focus({ preventScroll: true });
}

/** @param {Pick<ControlsHost, 'editor'>} app */
function vehicleChanged(app) {
  /** @type {Record<string, number>} */ const read = {};
  for (const [id, key] of VEHICLE_KEYS) {
    const x = /** @type {number} */ (readField(id));
    if (!Number.isFinite(x)) return;
    read[key] = x;
  }
  const v = /** @type {import('./types.js').Vehicle} */ (/** @type {unknown} */ (read));
  const scale = /** @type {number} */ (readField('v-scale'));
  if (!(scale > 0)) return;
  const auto = readField('v-auto');
  const margin = /** @type {number} */ (readField('v-margin'));
  app.editor.setFields({
    vehicle: v,
    scale_m_per_px: scale,
    margin: auto ? undefined : Number.isFinite(margin) && margin >= 0 ? margin : 0,
  });
}

/** Show the app's current state in the panel. @param {ControlsHost} app */
export function syncControls(app) {
  const s = app.editor.scene,
    ui = app.ui;
  syncLayers(app);
  defaults ??= sceneDefaults(app.shareApi);
  showSettings({ scene: s, detect: ui.detect, defaults, margin: app.engine.marginOf(s) });
  const v = s.vehicle ?? DEFAULT_VEHICLE;
  const [rMin, lMin] = app.engine.vehicleLimits(v);
  const scale = s.scale_m_per_px ?? DEFAULT_SCALE;
  // Beside the metres, the map's own unit (cells on a Moving AI map; nothing more on a map
  // in metres; px on a drawing or the paper's unnamed units).
  const unit = unitOf(s);
  const inMap = (/** @type {number} */ px) =>
    unit === 'm' ? '' : unit === '' ? ` (${round(px, 1)} px)` : ` (${lengthText(s, px, 1)})`;
  $('limits').textContent =
    `R_min ${round(rMin, 2)} m${inMap(rMin / scale)} · L_min ${round(lMin, 2)} m${inMap(lMin / scale)}`;
  syncButtons(app.input.host);
  syncItems(app);
}

/**
 * Why a layer shows nothing on this map even when ticked ('' when it can draw): the one
 * place the greyed boxes' words come from.
 * @param {(typeof LAYERS)[number]} l @param {LayerState} app
 */
export function layerIdle(l, app) {
  const plan = app.plan;
  if (l.image && !app.detection) return 'Open an image to see this stage: this map was not detected from a picture';
  if (l.id === 'margin' && plan && !(plan.margin > 0)) return 'The band is 0 px on this map: there is no band to draw';
  if (l.id === 'path' && plan && !plan.reachable) return 'There is no path on this map (the summary says why)';
  if (l.id === 'path' && app.overlays.some((o) => o.hidesPath?.()))
    return 'Hidden until the step-through reaches the goal (Learn: “Hide the path…”)';
  return '';
}

/**
 * The layer boxes: ticked as the view says; a box whose layer cannot draw here is dimmed
 * and says why (its tooltip and its accessible description). Called after each plan too.
 * @param {LayerState} app
 */
export function syncLayers(app) {
  for (const l of LAYERS) {
    const box = $(`layer-${l.id}`);
    box.checked = !!app.ui.layers[l.id];
    const why = layerIdle(l, app);
    const label = /** @type {HTMLElement} */ (box.parentElement);
    label.classList.toggle('inactive', !!why);
    label.title = why;
    if (why) box.setAttribute('aria-description', why);
    else box.removeAttribute('aria-description');
  }
}

/** At most this many obstacles are listed in the "Selected" list (the keys reach every one). */
const MAX_LISTED = 500;

/**
 * The "Selected" list: start, goal and the obstacles, the keyboard's other way in.
 * @param {{editor: Pick<ControlsHost['editor'], 'scene'>, input: Pick<ControlsHost['input'], 'item'>}} app
 */
export function syncItems(app) {
  const select = /** @type {HTMLSelectElement} */ (document.getElementById('item-select'));
  const s = app.editor.scene;
  const n = Math.min(s.obstacles.length, MAX_LISTED);
  const want = 3 + n;
  if (select.options.length !== want) {
    select.textContent = '';
    const add = (/** @type {string} */ label, /** @type {object|null} */ hit) => {
      const o = document.createElement('option');
      o.textContent = label;
      o.value = hit ? JSON.stringify(hit) : '';
      select.append(o);
    };
    add('Nothing', null);
    add('Start', { kind: 'start', index: -1 });
    add('Goal', { kind: 'goal', index: -1 });
    for (let i = 0; i < n; i++) add(obstacleLabel(i), { kind: 'obstacle', index: i });
  }
  const it = app.input.item;
  const key = !it
    ? ''
    : JSON.stringify(it.kind === 'vertex' ? { kind: 'obstacle', index: it.index } : { kind: it.kind, index: it.index });
  if (select.value !== key && document.activeElement !== select) select.value = key;
}
