// @ts-check
// The side panel: examples, layers, detection, vehicle and method settings, export and
// share buttons. Reads and writes the app's state; never builds HTML from data.
import { LAYERS } from './render.js';
import { bindButtons, syncButtons } from './actions.js';
import { EXAMPLES, DEFAULT_VEHICLE, DEFAULT_SCALE, PAPER_VEHICLE } from './examples.js';

/** @param {string} id */
const $ = (id) => /** @type {HTMLInputElement} */ (document.getElementById(id));

const DETECT_FIELDS = ['p-k', 'p-c', 'p-radius', 'p-tb', 'p-threshold-mode', 'p-threshold', 'p-polarity', 'p-kind'];

const VEHICLE_FIELDS = /** @type {const} */ ([
  ['v-wheelbase', 'wheelbase_m'],
  ['v-tread', 'tread_m'],
  ['v-steer', 'max_steer_deg'],
  ['v-length', 'length_m'],
  ['v-width', 'width_m'],
  ['v-turn', 'turn_angle_deg'],
]);

/** @typedef {import('./main.js').App} App */

/** Build the panel's dynamic parts and wire every control. @param {App} app */
export function setupControls(app) {
  // The detection fields' ranges are the engine's (DetectOptions), one definition for all.
  const lim = app.limits;
  for (const [id, r] of /** @type {const} */ ([
    ['p-k', lim.k],
    ['p-c', lim.c],
    ['p-radius', lim.radius],
    ['p-tb', lim.tb],
  ])) {
    // C's lower bound is exclusive: the field's min is the smallest step above it.
    $(id).min = String(id === 'p-c' ? 0.1 : r.min);
    $(id).max = String(r.max);
  }
  $('p-threshold').min = String(lim.threshold.min);
  $('p-threshold').max = String(lim.threshold.max);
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
  for (const id of DETECT_FIELDS) {
    const changed = () => {
      const d = readDetect(app.limits);
      if (!d) return; // a half-typed or out-of-range value: wait for a usable one
      $('p-threshold').disabled = d.threshold === 'otsu';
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
  for (const [id] of VEHICLE_FIELDS) $(id).addEventListener('change', () => vehicleChanged(app));
  $('v-scale').addEventListener('change', () => vehicleChanged(app));
  $('v-margin').addEventListener('change', () => vehicleChanged(app));
  $('v-auto').addEventListener('change', () => vehicleChanged(app));

  for (const r of document.querySelectorAll('input[name="visibility"], input[name="search"]')) {
    r.addEventListener('change', () => {
      const el = /** @type {HTMLInputElement} */ (r);
      if (el.checked) app.editor.setFields({ [el.name]: el.value });
    });
  }
  $('m-convexify').addEventListener('change', () => app.editor.setFields({ convexify: $('m-convexify').checked }));
  $('m-smooth').addEventListener('change', () => app.editor.setFields({ smooth: $('m-smooth').checked }));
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

/**
 * The detection fields, or null while one is below the engine's lower bound.
 * @param {import('./types.js').DetectLimits} lim
 * @returns {import('./types.js').DetectSettings|null}
 */
export function readDetect(lim) {
  const num = (/** @type {string} */ id) => $(id).valueAsNumber;
  const k = num('p-k'),
    c = num('p-c'),
    radius = num('p-radius');
  const tbRaw = $('p-tb').value.trim();
  const mode = $('p-threshold-mode').value;
  // Below a lower bound is a value still being typed ("0" on the way to "0.5"): wait. Above
  // an upper bound goes to the engine, whose refusal names the field and its range.
  if (!(k >= lim.k.min) || !(c > lim.c.min) || !(radius >= lim.radius.min)) return null;
  if (tbRaw !== '' && !(Number(tbRaw) >= lim.tb.min)) return null;
  return {
    k: Math.round(k),
    c,
    radius: Math.round(radius),
    tb: tbRaw === '' ? null : Math.max(0, Math.round(Number(tbRaw))),
    threshold:
      mode === 'auto'
        ? 'otsu'
        : Math.min(lim.threshold.max, Math.max(lim.threshold.min, Math.round(num('p-threshold') || 0))),
    obstacles: $('p-polarity').value === 'light' ? 'light' : 'dark',
    kind: /** @type {'auto'|'map'|'photo'} */ (
      ['map', 'photo'].includes($('p-kind').value) ? $('p-kind').value : 'auto'
    ),
  };
}

/** @param {App} app */
function vehicleChanged(app) {
  /** @type {Record<string, number>} */ const read = {};
  for (const [id, key] of VEHICLE_FIELDS) {
    const x = $(id).valueAsNumber;
    if (!Number.isFinite(x)) return;
    read[key] = x;
  }
  const v = /** @type {import('./types.js').Vehicle} */ (/** @type {unknown} */ (read));
  const scale = $('v-scale').valueAsNumber;
  if (!(scale > 0)) return;
  const auto = $('v-auto').checked;
  const margin = $('v-margin').valueAsNumber;
  app.editor.setFields({
    vehicle: v,
    scale_m_per_px: scale,
    margin: auto ? undefined : Number.isFinite(margin) && margin >= 0 ? margin : 0,
  });
}

/** Show the app's current state in the panel. @param {App} app */
export function syncControls(app) {
  const s = app.editor.scene,
    ui = app.ui;
  for (const l of LAYERS) {
    const box = $(`layer-${l.id}`);
    box.checked = !!ui.layers[l.id];
    // Image stages only exist for a map detected from a picture: dim them otherwise.
    const label = /** @type {HTMLElement} */ (box.parentElement);
    label.classList.toggle('inactive', !!l.image && !app.detection);
    label.title = l.image && !app.detection ? 'Open an image to see this stage' : '';
  }
  const d = ui.detect;
  // A detection result can land while the user is still typing in one of these fields
  // (say "2." on the way to "2.5"): never rewrite the field that has the focus.
  const put = (/** @type {string} */ id, /** @type {string} */ v) => {
    if (document.activeElement !== $(id)) $(id).value = v;
  };
  put('p-k', String(d.k));
  put('p-c', String(d.c));
  put('p-radius', String(d.radius));
  put('p-tb', d.tb == null ? '' : String(d.tb));
  put('p-threshold-mode', d.threshold === 'otsu' ? 'auto' : 'manual');
  $('p-threshold').disabled = d.threshold === 'otsu';
  if (d.threshold !== 'otsu') put('p-threshold', String(d.threshold));
  put('p-polarity', d.obstacles);
  put('p-kind', d.kind ?? 'auto');
  const v = s.vehicle ?? DEFAULT_VEHICLE;
  for (const [id, key] of VEHICLE_FIELDS) $(id).value = String(v[key]);
  $('v-scale').value = String(s.scale_m_per_px ?? DEFAULT_SCALE);
  $('v-auto').checked = typeof s.margin !== 'number';
  $('v-margin').disabled = typeof s.margin !== 'number';
  $('v-margin').value = String(round(app.engine.marginOf(s), 2));
  for (const r of document.querySelectorAll('input[name="visibility"]')) {
    const el = /** @type {HTMLInputElement} */ (r);
    el.checked = el.value === (s.visibility ?? 'exact');
  }
  for (const r of document.querySelectorAll('input[name="search"]')) {
    const el = /** @type {HTMLInputElement} */ (r);
    el.checked = el.value === (s.search ?? 'dijkstra');
  }
  $('m-convexify').checked = s.convexify !== false;
  $('m-smooth').checked = !!s.smooth;
  const [rMin, lMin] = app.engine.vehicleLimits(v);
  const scale = s.scale_m_per_px ?? DEFAULT_SCALE;
  $('limits').textContent =
    `R_min ${round(rMin, 2)} m (${round(rMin / scale, 1)} px) · L_min ${round(lMin, 2)} m (${round(lMin / scale, 1)} px)`;
  syncButtons(app.input.host);
  syncItems(app);
}

/** At most this many obstacles are listed in the "Selected" list (the keys reach every one). */
const MAX_LISTED = 500;

/** The "Selected" list: start, goal and the obstacles, the keyboard's other way in. @param {App} app */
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
    for (let i = 0; i < n; i++) add(`Obstacle ${i + 1}`, { kind: 'obstacle', index: i });
  }
  const it = app.input.item;
  const key = !it
    ? ''
    : JSON.stringify(it.kind === 'vertex' ? { kind: 'obstacle', index: it.index } : { kind: it.kind, index: it.index });
  if (select.value !== key && document.activeElement !== select) select.value = key;
}

/** @param {number} v @param {number} d */
function round(v, d) {
  const f = 10 ** d;
  return Math.round(v * f) / f;
}
