// @ts-check
// The side panel's settings, one table (as mapgen4's initialParams): each field's id,
// label, kind and range, and where its value lives (the scene, its vehicle, or the
// detection settings). The panel's fields are built from it into the containers
// index.html keeps (detection, vehicle, band, methods), read through readField and written
// through writeField, and the share link's detection settings are checked against it.
// Ranges and defaults Rust defines come from the engine: the detection fields' from
// detectLimits(), the methods' from a scene the engine filled in (sceneDefaults); the
// vehicle's starting values are the page's own small robot (examples.js).
// Lengths (the band, the corner simplification, a regular polygon's radius) are px to the
// engine and the scene's own unit on the panel (cells on a Moving AI map, metres on a
// framed ROS map): readField and writeField convert, through the engine's Measure, here only.
import { DEFAULT_VEHICLE, DEFAULT_SCALE } from './examples.js';
import { fieldPx, fieldValue, nudgeText, unitOf } from './units.js';

/**
 * @typedef {import('./types.js').Scene} Scene
 * @typedef {import('./types.js').DetectSettings} DetectSettings
 * @typedef {import('./types.js').DetectLimits} DetectLimits
 * @typedef {{convexify: boolean, visibility: string, search: string, smooth: boolean}} SceneDefaults
 * @typedef {{scene: Scene, detect: DetectSettings, defaults: SceneDefaults, margin: number}} Shown
 *   what the panel shows: the map's settings, the detection settings, the engine's defaults
 *   and the band the planner uses (px)
 * @typedef {{
 *   id: string, group: 'detect'|'vehicle'|'band'|'methods'|'map'|'regular', label: string,
 *   kind: 'number'|'check'|'radio'|'select', options?: string[][], name?: string,
 *   key?: string, range?: (lim: DetectLimits) => Range, min?: number, max?: number, step?: number,
 *   placeholder?: string, initial?: string, legend?: string, length?: boolean, inPage?: boolean,
 *   show?: (s: Shown) => string|boolean, disabled?: (s: Shown) => boolean,
 * }} Setting
 *   key: the detection setting or vehicle field it holds; range: the engine's for it; a radio
 *   setting is one field per option, named `name`; length: a length in px the panel shows in
 *   the scene's unit (its label says which; min, max and step are px); inPage: a field
 *   index.html holds (its page part sets and reads it, through readField and writeField);
 *   show: the value to show (a length's in px), none for a field its page part keeps
 * @typedef {{min: number, max?: number, minExclusive?: boolean}} Range
 */

/** @param {number} v @param {number} d */
export function round(v, d) {
  const f = 10 ** d;
  return Math.round(v * f) / f;
}

/** A vehicle field: metres or degrees of the scene's vehicle (the page's robot when it has none). */
const vehicle = (
  /** @type {string} */ id,
  /** @type {keyof typeof DEFAULT_VEHICLE} */ key,
  /** @type {string} */ label,
  /** @type {Partial<Setting>} */ more,
) =>
  /** @type {Setting} */ ({
    id,
    group: 'vehicle',
    label,
    kind: 'number',
    step: 0.05,
    key,
    show: (s) => String((s.scene.vehicle ?? DEFAULT_VEHICLE)[key]),
    ...more,
  });

/** @type {Setting[]} */
export const SETTINGS = [
  {
    id: 'p-k',
    group: 'detect',
    label: 'k (k-cosine step)',
    kind: 'number',
    step: 1,
    key: 'k',
    range: (l) => l.k,
    show: (s) => String(s.detect.k),
  },
  {
    id: 'p-c',
    group: 'detect',
    label: 'C (Tc = cos 2·atan C)',
    kind: 'number',
    step: 0.1,
    key: 'c',
    range: (l) => l.c,
    show: (s) => String(s.detect.c),
  },
  {
    id: 'p-radius',
    group: 'detect',
    label: 'r (suppression radius)',
    kind: 'number',
    step: 1,
    key: 'radius',
    range: (l) => l.radius,
    show: (s) => String(s.detect.radius),
  },
  {
    id: 'p-tb',
    group: 'detect',
    label: 'Tb (min. edge points)',
    kind: 'number',
    step: 1,
    key: 'tb',
    range: (l) => l.tb,
    placeholder: 'auto',
    show: (s) => (s.detect.tb == null ? '' : String(s.detect.tb)),
  },
  {
    id: 'p-threshold-mode',
    group: 'detect',
    label: 'Threshold',
    kind: 'select',
    options: [
      ['auto', 'Auto (Otsu)'],
      ['manual', 'Manual'],
    ],
    show: (s) => (s.detect.threshold === 'otsu' ? 'auto' : 'manual'),
  },
  {
    id: 'p-threshold',
    group: 'detect',
    label: 'Manual threshold',
    kind: 'number',
    step: 1,
    key: 'threshold',
    range: (l) => l.threshold,
    initial: '128', // the page's first manual threshold (the engine's default is Otsu)
    show: (s) => (s.detect.threshold === 'otsu' ? '' : String(s.detect.threshold)),
    disabled: (s) => s.detect.threshold === 'otsu',
  },
  {
    id: 'p-polarity',
    group: 'detect',
    label: 'Obstacles are',
    kind: 'select',
    key: 'obstacles',
    options: [
      ['dark', 'Dark'],
      ['light', 'Light'],
    ],
    show: (s) => s.detect.obstacles,
  },
  {
    id: 'p-kind',
    group: 'detect',
    label: 'Read the picture as',
    kind: 'select',
    key: 'kind',
    options: [
      ['auto', 'Auto (the engine’s rule)'],
      ['map', 'A map'],
      ['photo', 'A photo'],
    ],
    show: (s) => s.detect.kind ?? 'auto',
  },
  vehicle('v-wheelbase', 'wheelbase_m', 'Wheelbase (m)', { min: 0.01 }),
  vehicle('v-tread', 'tread_m', 'Tread (m)', { min: 0 }),
  vehicle('v-steer', 'max_steer_deg', 'Max steering (°)', { min: 1, max: 89, step: 1 }),
  vehicle('v-length', 'length_m', 'Body length (m)', { min: 0 }),
  vehicle('v-width', 'width_m', 'Body width (m)', { min: 0 }),
  vehicle('v-turn', 'turn_angle_deg', 'Turning angle 2θ (°)', { min: 0, max: 180, step: 1 }),
  {
    id: 'v-scale',
    group: 'vehicle',
    label: 'Metres per pixel',
    kind: 'number',
    min: 0.0001,
    step: 0.005,
    show: (s) => String(s.scene.scale_m_per_px ?? DEFAULT_SCALE),
  },
  {
    id: 'v-margin',
    group: 'vehicle',
    label: 'Band',
    kind: 'number',
    length: true,
    min: 0,
    step: 0.5,
    show: (s) => String(s.margin),
    disabled: (s) => typeof s.scene.margin !== 'number',
  },
  {
    id: 'v-auto',
    group: 'band',
    label: 'Size the band from the vehicle (L_min)',
    kind: 'check',
    show: (s) => typeof s.scene.margin !== 'number',
  },
  {
    id: 'visibility',
    group: 'methods',
    name: 'visibility',
    legend: 'Forbidden-path test',
    label: 'Forbidden-path test',
    kind: 'radio',
    options: [
      ['exact', 'Exact segment test'],
      ['paper', 'Paper’s detection points'],
    ],
    show: (s) => s.scene.visibility ?? s.defaults.visibility,
  },
  {
    id: 'search',
    group: 'methods',
    name: 'search',
    legend: 'Search',
    label: 'Search',
    kind: 'radio',
    options: [
      ['dijkstra', 'Dijkstra'],
      ['modified', 'Paper’s modified Dijkstra'],
    ],
    show: (s) => s.scene.search ?? s.defaults.search,
  },
  {
    id: 'm-convexify',
    group: 'methods',
    label: 'Make obstacles convex (the paper’s model)',
    kind: 'check',
    show: (s) => s.scene.convexify ?? s.defaults.convexify,
  },
  {
    id: 'm-smooth',
    group: 'methods',
    label: 'Round the corners with arcs ≥ R_min',
    kind: 'check',
    show: (s) => s.scene.smooth ?? s.defaults.smooth,
  },
  // Read and written by their page parts (maps.js re-opens the map with it; main.js sizes
  // a click's polygon): px behind, the scene's unit shown.
  {
    id: 'map-simplify',
    group: 'map',
    label: 'Map corner simplification',
    kind: 'number',
    length: true,
    inPage: true,
    step: 0.5,
  },
  {
    id: 'reg-radius',
    group: 'regular',
    label: 'Radius',
    kind: 'number',
    length: true,
    inPage: true,
    min: 2,
    max: 5000,
    step: 1,
  },
];

/** @param {string} id */
const $ = (id) => /** @type {HTMLInputElement} */ (document.getElementById(id));

/** The table's entry of a field. @param {string} id */
export function settingOf(id) {
  const s = SETTINGS.find((x) => x.id === id);
  if (!s) throw new Error(`no setting ${id}`);
  return s;
}

/**
 * The scene settings Rust defines defaults for, from the engine: a bare scene through the
 * share-link codec comes back with every default filled in (no engine state involved).
 * @param {{encodeLink: (scene: string, ui: string) => string, decodeLink: (hash: string) => string}} codec
 * @returns {SceneDefaults}
 */
export function sceneDefaults(codec) {
  const bare = { width: 1, height: 1, start: [0, 0], goal: [1, 1], obstacles: [] };
  const s = JSON.parse(codec.decodeLink(codec.encodeLink(JSON.stringify(bare), '{}'))).scene;
  return { convexify: s.convexify, visibility: s.visibility, search: s.search, smooth: s.smooth };
}

/**
 * Build the panel's fields from the table into the containers index.html keeps
 * (`[data-settings="detect"]` …), ranges from the engine's limits.
 * @param {DetectLimits} lim
 */
export function buildFields(lim) {
  for (const s of SETTINGS) {
    if (s.inPage) continue;
    const box = /** @type {HTMLElement} */ (document.querySelector(`[data-settings="${s.group}"]`));
    box.append(s.kind === 'radio' ? radioField(s) : field(s, lim));
  }
}

/** @param {Setting} s @param {DetectLimits} lim */
function field(s, lim) {
  const label = document.createElement('label');
  if (s.kind === 'check') {
    label.className = 'check';
    label.append(input(s, 'checkbox'), ` ${s.label}`);
    return label;
  }
  // A length's unit is px until a scene is shown (showUnitsOf).
  label.append(s.length ? `${s.label} (px) ` : `${s.label} `);
  if (s.kind === 'select') {
    const sel = document.createElement('select');
    sel.id = s.id;
    for (const [value, text] of s.options ?? []) sel.append(new Option(text, value));
    label.append(sel);
    return label;
  }
  const box = input(s, 'number');
  const r = s.range?.(lim);
  // An exclusive lower bound (C's): the field's min is the smallest step above it.
  const min = r ? r.min + (r.minExclusive ? (s.step ?? 0) : 0) : s.min,
    max = r?.max ?? s.max;
  if (min !== undefined) box.min = String(min);
  if (max !== undefined) box.max = String(max);
  if (s.step !== undefined) box.step = String(s.step);
  if (s.placeholder) box.placeholder = s.placeholder;
  if (s.initial) box.value = s.initial;
  box.inputMode = 'decimal';
  label.append(box);
  return label;
}

/** @param {Setting} s @param {string} type */
function input(s, type) {
  const box = document.createElement('input');
  box.type = type;
  box.id = s.id;
  return box;
}

/** A radio setting: a fieldset with its legend, one labelled radio per option. @param {Setting} s */
function radioField(s) {
  const set = document.createElement('fieldset');
  const legend = document.createElement('legend');
  legend.textContent = s.legend ?? s.label;
  set.append(legend);
  for (const [value, text] of s.options ?? []) {
    const label = document.createElement('label');
    label.className = 'check';
    const r = document.createElement('input');
    r.type = 'radio';
    r.name = s.name ?? s.id;
    r.value = value;
    label.append(r, ` ${text}`);
    set.append(label);
  }
  return set;
}

/**
 * The one way a field is read: a number field's number (NaN when empty or half typed),
 * a box's tick, a radio group's or a select's value; a text field's trimmed text with
 * `text` (Tb's "auto" is an empty field).
 * @param {string} id @param {{text?: boolean}} [opts] @returns {number|boolean|string}
 */
export function readField(id, opts = {}) {
  const s = settingOf(id);
  if (s.kind === 'radio') {
    const on = /** @type {HTMLInputElement|null} */ (document.querySelector(`input[name="${s.name ?? s.id}"]:checked`));
    return on?.value ?? '';
  }
  const box = $(id);
  if (s.kind === 'check') return box.checked;
  if (s.kind === 'select' || opts.text) return box.value.trim();
  return s.length ? lengthIn(id, box) : box.valueAsNumber;
}

/**
 * The one way a field is written. A detection field that has the focus is left alone (a
 * detection can land while the user is typing "2." on the way to "2.5"); the others change
 * only on "change", so they show the value in use (a refused one is put back).
 * @param {string} id @param {string|number|boolean} value (a length: its px) @param {boolean} [disabled]
 */
export function writeField(id, value, disabled) {
  const s = settingOf(id);
  if (s.kind === 'radio') {
    for (const r of document.querySelectorAll(`input[name="${s.name ?? s.id}"]`)) {
      const el = /** @type {HTMLInputElement} */ (r);
      el.checked = el.value === value;
    }
    return;
  }
  const box = $(id);
  if (disabled !== undefined) box.disabled = disabled;
  if (s.kind === 'check') box.checked = !!value;
  else if (s.length) box.value = lengthOut(id, Number(value));
  else if (s.group !== 'detect' || document.activeElement !== box) box.value = String(value);
}

/** The scene whose unit the length fields show (null: px, before any map). @type {import('./units.js').UnitFields} */
let unitScene = null;
/** Each length field's px behind the text it shows, so an untouched field reads back exactly. @type {Map<string, {text: string, px: number}>} */
const shownPx = new Map();

/**
 * A length field's text for `px`, in the shown unit, to about a hundredth of a pixel (two
 * decimals of px, three of 2-px cells, four of 5-cm metres). @param {string} id @param {number} px
 */
function lengthOut(id, px) {
  const digits = 2 + Math.max(0, Math.ceil(Math.log10(fieldPx(unitScene, 1))));
  const text = Number.isFinite(px) ? String(round(fieldValue(unitScene, px), digits)) : '';
  shownPx.set(id, { text, px });
  return text;
}

/** A length field's value in px (NaN while empty or half typed). @param {string} id @param {HTMLInputElement} box */
function lengthIn(id, box) {
  const held = shownPx.get(id);
  if (held && held.text === box.value) return held.px;
  return box.value.trim() === '' ? NaN : fieldPx(unitScene, box.valueAsNumber);
}

/**
 * Show the length fields in `scene`'s unit: each keeps its px (a typed value read in the
 * unit it was typed in), its label, range and step say and take the new unit.
 * @param {import('./units.js').UnitFields} scene
 */
export function showUnitsOf(scene) {
  const key = (/** @type {import('./units.js').UnitFields} */ s) =>
    JSON.stringify([s?.units, s?.px_per_unit, s?.frame ?? null]);
  if (shownPx.size && key(scene) === key(unitScene)) {
    unitScene = scene;
    return;
  }
  const lengths = SETTINGS.filter((s) => s.length);
  const px = lengths.map((s) => /** @type {number} */ (readField(s.id)));
  unitScene = scene;
  // The arrow keys step in px; the tip says what that is in the map's unit.
  const note = document.getElementById('item-note');
  if (note) note.textContent = `Arrow keys move the selected item on the map ${nudgeText(scene)}; Delete removes it.`;
  const word = unitOf(scene) || 'units';
  lengths.forEach((s, i) => {
    const box = $(s.id);
    const label = box.labels?.[0];
    const text = [...(label?.childNodes ?? [])].find((n) => n.nodeType === Node.TEXT_NODE);
    if (text) text.textContent = `${s.label} (${word}) `;
    for (const a of /** @type {const} */ (['min', 'max', 'step'])) {
      const v = s[a];
      if (v !== undefined) box[a] = String(round(fieldValue(scene, v), 6));
    }
    box.value = lengthOut(s.id, px[i]);
  });
}

/** Show every setting of the table. @param {Shown} shown */
export function showSettings(shown) {
  showUnitsOf(shown.scene);
  for (const s of SETTINGS) {
    if (!s.show) continue;
    const v = s.show(shown);
    // A manual threshold field keeps its last number while Otsu is chosen.
    if (s.id === 'p-threshold' && v === '') writeField(s.id, $(s.id).value, true);
    else writeField(s.id, v, s.disabled?.(shown));
  }
}

/** The ids of a group's fields (their listeners are wired by the panel). @param {Setting['group']} group */
export function idsOf(group) {
  return SETTINGS.filter((s) => s.group === group && s.kind !== 'radio').map((s) => s.id);
}

/** The vehicle fields and the keys of the vehicle they set. */
export const VEHICLE_KEYS = SETTINGS.filter((s) => s.group === 'vehicle' && s.key).map((s) => [
  s.id,
  /** @type {keyof typeof DEFAULT_VEHICLE} */ (s.key),
]);

/**
 * The detection fields, or null while one is below the engine's lower bound.
 * @param {DetectLimits} lim
 * @returns {DetectSettings|null}
 */
export function readDetect(lim) {
  const num = (/** @type {string} */ id) => /** @type {number} */ (readField(id));
  const k = num('p-k'),
    c = num('p-c'),
    radius = num('p-radius');
  const tbRaw = /** @type {string} */ (readField('p-tb', { text: true }));
  // Below a lower bound is a value still being typed ("0" on the way to "0.5"): wait. Above
  // an upper bound goes to the engine, whose refusal names the field and its range.
  if (!(k >= lim.k.min) || !(c > lim.c.min) || !(radius >= lim.radius.min)) return null;
  if (tbRaw !== '' && !(Number(tbRaw) >= lim.tb.min)) return null;
  const kind = readField('p-kind');
  return {
    k: Math.round(k),
    c,
    radius: Math.round(radius),
    tb: tbRaw === '' ? null : Math.max(0, Math.round(Number(tbRaw))),
    threshold:
      readField('p-threshold-mode') === 'auto'
        ? 'otsu'
        : Math.min(lim.threshold.max, Math.max(lim.threshold.min, Math.round(num('p-threshold') || 0))),
    obstacles: readField('p-polarity') === 'light' ? 'light' : 'dark',
    kind: kind === 'map' || kind === 'photo' ? kind : 'auto',
  };
}

/**
 * A share link's detection settings over the current ones: each value kept only when the
 * engine's range for it (the table's) allows it.
 * @param {Partial<DetectSettings>} d @param {DetectLimits} lim @param {DetectSettings} current
 * @returns {DetectSettings}
 */
export function sharedDetect(d, lim, current) {
  const out = /** @type {Record<string, unknown>} */ ({ ...current });
  const given = /** @type {Record<string, unknown>} */ (d);
  for (const s of SETTINGS) {
    if (s.group !== 'detect' || !s.key) continue;
    const v = given[s.key];
    const r = s.range?.(lim);
    const ok =
      s.kind === 'select'
        ? (s.options ?? []).some(([value]) => value === v)
        : typeof v === 'number' &&
          !!r &&
          (r.minExclusive ? v > r.min : v >= r.min) &&
          (r.max === undefined || v <= r.max);
    if (ok) out[s.key] = v;
  }
  // Otsu is the threshold's other value; a link without Tb asks for the automatic one.
  if (d.threshold === 'otsu') out.threshold = 'otsu';
  if (typeof d.tb !== 'number') out.tb = null;
  return /** @type {DetectSettings} */ (/** @type {unknown} */ (out));
}
