// @ts-check
// Presentation mode: the map full screen with the step-through beside it in large type, the
// side panel hidden, and the keyboard driving the step-through wherever the focus is (the
// step-through's action table, STEP_ACTIONS: → or Space step, ← back, Home the start, End
// the last step, R run; Esc leaves; ? lists these keys). While presenting, the path waits
// until the search reaches the goal (the step-through's switch, on by default here). The
// stage views come along in a section of their own, drawn as wide as the dock (in the
// panel they are thumbnails).
import { el, button } from './dom.js';
import { STEP_ACTIONS, stepActionOf } from './stepper.js';

/** Presentation's own keys, after the step-through's. */
const OWN_KEYS = [
  { keys: ['Escape'], label: 'Esc', short: 'leave', what: 'leave the presentation' },
  { keys: ['?'], label: '?', short: 'keys', what: 'this list of keys' },
];

/** The key sheet's rows while presenting: every key and what it does. */
export function presentKeyRows() {
  return [...STEP_ACTIONS, ...OWN_KEYS].map((a) => ({ keys: a.label, what: a.what }));
}

/**
 * @param {{
 *   stepper: ReturnType<typeof import('./stepper.js').createStepper>,
 *   stepSection: HTMLDetailsElement,
 *   stages?: {element: HTMLElement, refresh: () => void},
 *   redraw: () => void,
 *   refresh: () => void,
 *   showKeys?: () => void,
 * }} shared
 */
export function createPresenter(shared) {
  const dock = el('aside', {
    class: 'teach-dock teach',
    attrs: { 'aria-label': 'Presentation: step through the search' },
  });
  const exit = button('Leave (Esc)', () => stop(), 'teach-present-exit');
  const keys = el('p', {
    class: 'teach-keys',
    text: [...STEP_ACTIONS.slice(0, 5), OWN_KEYS[0]].map((a) => `${a.label} ${a.short}`).join(' · '),
  });
  // h1: while presenting the header (the page's heading) is hidden, so the dock's title is it.
  dock.append(el('div', { class: 'teach-dock-head' }, [el('h1', { text: 'Step through the search' }), exit]), keys);
  const stageBox = /** @type {HTMLDetailsElement} */ (
    el('details', { class: 'teach-dock-stages' }, [el('summary', { text: 'Stage views (enlarged)' })])
  );
  stageBox.addEventListener('toggle', () => {
    if (stageBox.open) shared.stages?.refresh();
  });
  /** Where the stage views live in the panel. @type {Comment|null} */
  let stagesHome = null;
  let on = false;
  let wentFull = false;
  /** Where the step-through lives in the panel, to put it back. @type {Comment|null} */
  let home = null;
  let hadHidePath = false;

  /** @param {KeyboardEvent} e */
  function onKey(e) {
    if (!on || e.ctrlKey || e.metaKey || e.altKey) return;
    const t = /** @type {HTMLElement|null} */ (e.target);
    // The key sheet (a modal dialog) has its own keys while it is open (focus may stay on
    // its button a moment after it closes); a select keeps its arrows.
    if (t?.closest?.('dialog')?.open || t?.tagName === 'SELECT') return;
    if (e.key === '?') {
      e.preventDefault();
      e.stopImmediatePropagation();
      shared.showKeys?.();
      return;
    }
    const what = e.key === 'Escape' ? 'stop' : stepActionOf(e.key);
    if (!what) return;
    // Before the page's own keys (the canvas pans with the arrows): a lecture steps.
    e.preventDefault();
    e.stopImmediatePropagation();
    if (what === 'stop') stop();
    else shared.stepper.act(what);
  }

  function onFullscreen() {
    if (on && wentFull && !document.fullscreenElement) stop();
  }

  function start() {
    if (on) return;
    on = true;
    home = document.createComment('step-through');
    shared.stepper.element.before(home);
    dock.append(shared.stepper.element);
    if (shared.stages) {
      stagesHome = document.createComment('stage-views');
      shared.stages.element.before(stagesHome);
      stageBox.append(shared.stages.element);
      dock.append(stageBox);
    }
    (document.querySelector('.app') ?? document.body).append(dock);
    document.body.classList.add('tp-present');
    hadHidePath = shared.stepper.hidesPathSwitch();
    shared.stepper.setHidePath(true);
    window.addEventListener('keydown', onKey, true);
    document.addEventListener('fullscreenchange', onFullscreen);
    wentFull = false;
    const root = document.documentElement;
    if (typeof root.requestFullscreen === 'function' && !document.fullscreenElement) {
      root.requestFullscreen().then(
        () => {
          wentFull = true;
        },
        () => {},
      ); // refused (no gesture, an iframe): presenting in the window
    }
    shared.refresh();
    shared.redraw();
    exit.focus();
  }

  function stop() {
    if (!on) return;
    on = false;
    window.removeEventListener('keydown', onKey, true);
    document.removeEventListener('fullscreenchange', onFullscreen);
    shared.stepper.stop();
    if (home) {
      home.replaceWith(shared.stepper.element);
      home = null;
    }
    if (stagesHome && shared.stages) {
      stagesHome.replaceWith(shared.stages.element);
      stagesHome = null;
      stageBox.open = false;
    }
    dock.remove();
    document.body.classList.remove('tp-present');
    shared.stepper.setHidePath(hadHidePath);
    if (wentFull && document.fullscreenElement) document.exitFullscreen().catch(() => {});
    wentFull = false;
    shared.redraw();
  }

  return { start, stop, on: () => on, toggle: () => (on ? stop() : start()), dock };
}
