// @ts-check
// The map's actions, one table behind its keys, the toolbar buttons that do the same and
// the "?" key sheet (as excalidraw's actions/): each entry has a name, its keys, the
// sheet's label and words, perform and, where a button can be greyed, enabled. The key
// handler looks the key up here, a button calls the same perform, and the sheet lists
// the table; the teaching panel registers its own table (STEP_ACTIONS) for the sheet.

/**
 * What the actions act on: the few things they need, not the whole app.
 * @typedef {{
 *   undo: () => void, redo: () => void, canUndo: () => boolean, canRedo: () => boolean,
 *   zoom: (factor: number) => void, fit: () => void, pan: (dx: number, dy: number) => void,
 *   setTool: (tool: 'move'|'polygon'|'regular') => void,
 *   drafting: () => boolean, finishDraft: () => boolean, popDraft: () => boolean, cancel: () => void,
 *   stepItem: (dir: number) => void, stepCorner: (dir: number) => boolean,
 *   nudge: (dx: number, dy: number) => boolean, deleteItem: () => boolean, hasSelection: () => boolean,
 *   showKeys: () => void,
 * }} ActionHost
 */

/**
 * One action. `keys`: what keyOf gives for its keys; `canvas`: only while the map has the
 * focus (elsewhere the arrows and letters are the page's); `native`: the browser does it
 * (listed, not handled); `button`: the selector of the buttons that perform it; perform
 * returns false when there was nothing to do (the key then keeps its usual meaning).
 * @typedef {{name: string, keys: string[], label: string, what: string, canvas?: boolean, native?: boolean,
 *   button?: string, enabled?: (h: ActionHost) => boolean,
 *   perform?: (h: ActionHost, key: string) => boolean|void}} Action
 */

/** Screen pixels an arrow pans by with nothing selected. */
const PAN_PX = 40;

const ARROWS = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown'];

/** @type {Action[]} */
export const ACTIONS = [
  {
    name: 'focus',
    keys: ['Tab'],
    label: 'Tab',
    what: 'Focus the map (or the “Selected” list in the panel)',
    native: true,
  },
  {
    name: 'select-item',
    keys: ['N', 'Shift+N'],
    label: 'N / Shift+N',
    what: 'Select the next / previous item: start, goal, obstacles',
    canvas: true,
    perform: (h, key) => h.stepItem(key.startsWith('Shift+') ? -1 : 1),
  },
  {
    name: 'select-corner',
    keys: ['C', 'Shift+C'],
    label: 'C / Shift+C',
    what: 'Select the next / previous corner of the selected obstacle',
    canvas: true,
    perform: (h, key) => h.stepCorner(key.startsWith('Shift+') ? -1 : 1),
  },
  {
    name: 'move',
    keys: [...ARROWS, ...ARROWS.map((k) => `Shift+${k}`)],
    label: 'Arrows',
    what: 'Move the selected item 1 px (Shift: 10 px); with nothing selected, pan',
    canvas: true,
    perform: (h, key) => {
      const step = key.startsWith('Shift+') ? 10 : 1;
      const k = key.replace('Shift+', '');
      const dx = k === 'ArrowLeft' ? -1 : k === 'ArrowRight' ? 1 : 0;
      const dy = k === 'ArrowUp' ? -1 : k === 'ArrowDown' ? 1 : 0;
      if (!h.nudge(dx * step, dy * step)) h.pan(-dx * PAN_PX, -dy * PAN_PX);
    },
  },
  {
    name: 'draft-back',
    keys: ['Backspace', 'Delete'],
    label: 'Backspace',
    what: 'While drawing a polygon: remove its last corner',
    enabled: (h) => h.drafting(),
    perform: (h) => h.popDraft(),
  },
  {
    name: 'delete',
    keys: ['Delete', 'Backspace'],
    label: 'Delete',
    what: 'Remove the selected obstacle or corner',
    button: '#delete',
    enabled: (h) => h.hasSelection(),
    perform: (h) => h.deleteItem(),
  },
  {
    name: 'undo',
    keys: ['Ctrl+Z'],
    label: 'Ctrl+Z',
    what: 'Undo',
    button: '#undo',
    enabled: (h) => h.canUndo(),
    perform: (h) => h.undo(),
  },
  {
    name: 'redo',
    keys: ['Ctrl+Shift+Z', 'Ctrl+Y'],
    label: 'Ctrl+Shift+Z',
    what: 'Redo',
    button: '#redo',
    enabled: (h) => h.canRedo(),
    perform: (h) => h.redo(),
  },
  {
    name: 'tool-move',
    keys: ['M'],
    label: 'M',
    what: 'Move tool: move things, pan the view',
    button: '[data-tool="move"]',
    perform: (h) => h.setTool('move'),
  },
  {
    name: 'tool-polygon',
    keys: ['P'],
    label: 'P',
    what: 'Add a polygon: click its corners',
    button: '[data-tool="polygon"]',
    perform: (h) => h.setTool('polygon'),
  },
  {
    name: 'tool-regular',
    keys: ['R'],
    label: 'R',
    what: 'Add a regular polygon: press at its centre, drag out its radius',
    button: '[data-tool="regular"]',
    perform: (h) => h.setTool('regular'),
  },
  {
    name: 'finish',
    keys: ['Enter'],
    label: 'Enter',
    what: 'Finish the polygon being drawn',
    perform: (h) => h.finishDraft(),
  },
  {
    name: 'cancel',
    keys: ['Escape'],
    label: 'Esc',
    what: 'Cancel the polygon being drawn, back to the Move tool, clear the selection',
    perform: (h) => h.cancel(),
  },
  { name: 'zoom-in', keys: ['+', '='], label: '+', what: 'Zoom in', button: '#zoom-in', perform: (h) => h.zoom(1.25) },
  {
    name: 'zoom-out',
    keys: ['-', '_'],
    label: '−',
    what: 'Zoom out',
    button: '#zoom-out',
    perform: (h) => h.zoom(0.8),
  },
  { name: 'fit', keys: ['0'], label: '0', what: 'Fit the map in view', button: '#fit', perform: (h) => h.fit() },
  { name: 'keys', keys: ['?'], label: '?', what: 'This sheet', button: '#keys-open', perform: (h) => h.showKeys() },
];

/**
 * A key press as the table spells it: "Ctrl+" (Ctrl or ⌘), "Alt+", then "Shift+" for
 * letters and named keys (a "?" or "+" is typed with Shift; it is its own key), then the
 * key, letters upper case. @param {{key: string, ctrlKey: boolean, metaKey: boolean, altKey: boolean, shiftKey: boolean}} e
 */
export function keyOf(e) {
  const letter = /^[a-z]$/i.test(e.key);
  const shift = e.shiftKey && (letter || e.key.length > 1) ? 'Shift+' : '';
  return `${e.ctrlKey || e.metaKey ? 'Ctrl+' : ''}${e.altKey ? 'Alt+' : ''}${shift}${letter ? e.key.toUpperCase() : e.key}`;
}

/**
 * Do what a key stands for: the first of the table's actions with this key that is
 * enabled and has something to do (Delete: a drawn corner, else the selection). Returns
 * whether one did. @param {string} key @param {ActionHost} h @param {boolean} onCanvas
 */
export function performKey(key, h, onCanvas) {
  for (const a of ACTIONS) {
    if (a.native || !a.keys.includes(key) || (a.canvas && !onCanvas)) continue;
    if (perform(a, h, key)) return true;
  }
  return false;
}

/**
 * Perform an action if it is enabled; false when it did nothing.
 * @param {Action} a @param {ActionHost} h @param {string} [key] the key that asked (a button: the first)
 */
export function perform(a, h, key = a.keys[0]) {
  if (!a.perform || (a.enabled && !a.enabled(h))) return false;
  return a.perform(h, key) !== false;
}

/** The buttons of the table's actions call its perform; their tooltips name the key. @param {ActionHost} h */
export function bindButtons(h) {
  for (const a of ACTIONS) {
    if (!a.button) continue;
    for (const b of document.querySelectorAll(a.button)) {
      b.addEventListener('click', () => perform(a, h));
      /** @type {HTMLElement} */ (b).title = `${a.what} (${a.label})`;
    }
  }
}

/** Grey the buttons whose action cannot run now (their keys do nothing then either). @param {ActionHost} h */
export function syncButtons(h) {
  for (const a of ACTIONS) {
    if (!a.button || !a.enabled) continue;
    const on = a.enabled(h);
    for (const b of document.querySelectorAll(a.button)) /** @type {HTMLButtonElement} */ (b).disabled = !on;
  }
}

/**
 * @typedef {{keys: string, what: string, action?: string, press?: string[]}} SheetRow
 *   keys: the label; action and press: the table's name and keys (the browser test reads them)
 */

/**
 * The key sheet's rows by mode, registered by the tables that own the keys (this one the
 * map's, the teaching panel's the step-through's and presentation's).
 * @type {Map<string, {title: string, rows: SheetRow[]}>}
 */
const SHEETS = new Map();

/** Register the keys of a mode for the sheet. @param {string} mode @param {string} title @param {SheetRow[]} rows */
export function keySheet(mode, title, rows) {
  SHEETS.set(mode, { title, rows });
}

keySheet(
  'map',
  'On the map',
  ACTIONS.map((a) => ({ keys: a.label, what: a.what, action: a.name, press: a.keys })),
);

/** Show the keyboard sheet: every key of the mode the page is in (presenting, or the map and Learn). */
export function openKeys() {
  const d = /** @type {HTMLDialogElement} */ (document.getElementById('keys'));
  const present = document.body.classList.contains('tp-present');
  const list = /** @type {HTMLElement} */ (document.getElementById('keys-list'));
  list.replaceChildren();
  for (const mode of present ? ['present'] : ['map', 'learn']) {
    const sheet = SHEETS.get(mode);
    if (!sheet) continue;
    const h = document.createElement('h3');
    h.textContent = sheet.title;
    const dl = document.createElement('dl');
    for (const r of sheet.rows) {
      const dt = document.createElement('dt');
      dt.textContent = r.keys;
      if (r.action) dt.dataset.action = r.action;
      if (r.press) dt.dataset.press = JSON.stringify(r.press);
      const dd = document.createElement('dd');
      dd.textContent = r.what;
      dl.append(dt, dd);
    }
    list.append(h, dl);
  }
  /** @type {HTMLElement} */ (document.getElementById('keys-title')).textContent = present
    ? 'Keys while presenting'
    : 'Keyboard';
  if (!d.open) d.showModal();
}
