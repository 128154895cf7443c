// @ts-check
// Step-through of the search: Step / Back / Run / Reset over the engine's trace of
// Dijkstra or the paper's modified Dijkstra, the node-label table of Figure 9 updating at
// each step, the node being evaluated and the edge being tried highlighted on the canvas,
// and at the end the path traced back from Dk through the sources.
import { el, button, select, checkbox, clear, fmtPoint, dname } from './dom.js';
import { fieldValue, numberText, unitOf } from '../units.js';
import { readTrace, stateAt, applyEvent, describe, focusNode, goalStep } from './narrate.js';
import { COLORS, line, dot, ring, polyline, tag } from './draw.js';

/** @typedef {import('./narrate.js').TraceEvent} TraceEvent */
/** @typedef {import('./narrate.js').SearchState} SearchState */
/** @typedef {[number, number]} Pt */
/** @typedef {import('./model.js').PlanView} PlanView */
/** @typedef {import('../types.js').Scene} Scene */
/** @typedef {import('./draw.js').View} View */

const MAX_ROWS = 400;
const RUN_MS = 90;
const RUN_TOTAL_MS = 8000; // Run speeds up on long traces so it ends within about this

const INTRO =
  'Every node Di carries a label L(i) = [source, cost]: the node it is best reached from and the length of ' +
  'that best route from D1. Step through the search and watch the labels fill in; the path is read ' +
  'backwards from the goal Dk through the sources.';

const MODE_WORDS = { start: 'start', forward: 'forward', reverse: 'reverse', dijkstra: 'Dijkstra' };

/**
 * The step-through's actions, one table behind its buttons, its keys (while presenting
 * anywhere on the page, in the panel while the focus is in the step-through) and the key
 * sheet's rows. @typedef {'step'|'back'|'run'|'reset'|'end'|'nextLabel'} StepAction
 * @type {{id: StepAction, button: string, keys: string[], label: string, short: string, what: string}[]}
 */
export const STEP_ACTIONS = [
  {
    id: 'step',
    short: 'step',
    button: 'Step',
    keys: ['ArrowRight', ' '],
    label: '→ or Space',
    what: 'the next step of the search',
  },
  { id: 'back', short: 'back', button: 'Back', keys: ['ArrowLeft'], label: '←', what: 'one step back' },
  {
    id: 'run',
    short: 'run',
    button: 'Run',
    keys: ['r', 'R'],
    label: 'R',
    what: 'play the search to its end (again: pause)',
  },
  { id: 'reset', short: 'start', button: 'Reset', keys: ['Home'], label: 'Home', what: 'back to the start, step 0' },
  {
    id: 'end',
    short: 'end',
    button: 'End',
    keys: ['End'],
    label: 'End',
    what: 'jump to the last step: the path read back',
  },
  {
    id: 'nextLabel',
    short: 'next label',
    button: 'Next label',
    keys: ['l', 'L'],
    label: 'L',
    what: 'on to the next label that changes',
  },
];

/** The action a key stands for, or null. @param {string} key */
export function stepActionOf(key) {
  return STEP_ACTIONS.find((a) => a.keys.includes(key))?.id ?? null;
}

/**
 * `lesson(search)` is the planning worker's plan and trace of the app's map with that
 * search (model.js `lessonSource`): the step-through plans nothing itself.
 * @param {{lesson: (search: 'modified'|'dijkstra') => Promise<PlanView|null>, scene: () => Scene|null, redraw: () => void,
 *   unit: () => string, length: (px: number) => string, focus?: () => void}} shared
 */
export function createStepper(shared) {
  /** @type {'modified'|'dijkstra'} */
  let method = 'modified';
  let methodChosen = false;
  // A lecture should not show the answer first: the app's path waits for the read-back.
  let hidePath = false;
  const actions = stepActions({
    go: (n) => go(n),
    at: () => step,
    trace: () => trace,
    run: () => run,
    render: () => render(),
  });
  let loading = false;
  const pending = waitForTrace(actions, {
    loading: () => loading,
    catchUp: () => {
      if (dirty && !loading) void rebuild(true);
    },
  });
  const ui = stepperPanel(pending.performs, {
    method: (v) => {
      method = v === 'dijkstra' ? 'dijkstra' : 'modified';
      methodChosen = true;
      rebuild(true);
    },
    hidePath: (v) => {
      hidePath = v;
      shared.redraw();
    },
  });
  const { methodSel, hideSwitch, source } = ui;
  const { tbody, tableWrap } = ui.table;

  /** @type {PlanView|null} */
  let plan = null;
  /** @type {TraceEvent[]} */
  let trace = [];
  let step = 0;
  let dirty = true;
  const run = runner(ui.buttons.run);
  /** @type {HTMLTableRowElement[]} */
  let rows = [];
  /** The state at `step`, advanced event by event (Back replays from the start). */
  let st = stateAt([], 0, 0);

  /** Which rebuild is the latest (an answer for an earlier one is dropped). */
  let builds = 0;
  /**
   * Ask the worker for the map's plan and trace with the chosen search, then rebuild the
   * table (the root's `data-trace` names the search once its steps are in).
   * @param {boolean} keepStep
   */
  async function rebuild(keepStep) {
    dirty = false;
    const scene = shared.scene();
    if (scene && !methodChosen && (scene.search === 'dijkstra' || scene.search === 'modified')) {
      method = scene.search;
      methodSel.select.value = method;
    }
    const mine = ++builds;
    loading = true;
    delete ui.root.dataset.trace;
    if (!plan) source.textContent = 'Planning the search…';
    const next = scene ? await shared.lesson(method) : null;
    if (mine !== builds) return; // asked again meanwhile: that answer draws
    if (dirty) {
      loading = false; // the map changed meanwhile: the next refresh or key asks again
      return;
    }
    plan = next;
    ({ trace, note: source.textContent } = searchTrace(plan, scene !== null));
    ui.answer.textContent = answerOf(plan, shared.length);
    st = stateAt([], 0, plan ? plan.nodes.length : 0);
    rows = labelRows(tbody, plan);
    ui.root.dataset.trace = method;
    loading = false;
    go(keepStep ? step : 0);
    pending.flush();
  }

  /** @param {number} n */
  function go(n) {
    if (dirty) void rebuild(true);
    shared.focus?.();
    const next = Math.max(0, Math.min(n, trace.length));
    const k = plan ? plan.nodes.length : 0;
    if (next < st.step || st.labels.length !== k || st.step > trace.length) st = stateAt(trace, next, k);
    else while (st.step < next) applyEvent(st, trace[st.step]);
    step = next;
    render();
    shared.redraw();
  }

  const render = () => renderPanel(ui, { st, step, steps: trace.length, rows, running: run.running() }, shared.scene());

  /** @param {CanvasRenderingContext2D} g @param {View} v */
  function draw(g, v) {
    if (plan && step > 0) drawSearch(g, v, plan.nodes, st, costsOf(shared.scene()));
  }

  return {
    element: ui.root,
    /** The map changed: the trace is rebuilt the next time it is shown. */
    invalidate() {
      dirty = true;
      delete ui.root.dataset.trace;
    },
    /** Rebuild now if the map changed (called when the section is open). */
    refresh() {
      if (dirty) {
        run.stop();
        void rebuild(true);
      }
    },
    draw,
    stop: () => run.stop(),
    /** A new map opened: back to step 0 with nothing on the map until it is stepped again. */
    forget() {
      run.stop();
      plan = null;
      trace = [];
      step = 0;
      st = stateAt([], 0, 0);
      rows = labelRows(tbody, null);
      dirty = true;
      pending.clear();
      delete ui.root.dataset.trace;
      render();
    },
    /** Whether the app's path layer waits: the switch is on and the search has not reached the goal. */
    hidesPath: () => hidePath && (!plan || trace.length === 0 || step < goalStep(trace)),
    hidesPathSwitch: () => hidePath,
    setHidePath(/** @type {boolean} */ on) {
      hidePath = on;
      hideSwitch.input.checked = on;
      shared.redraw();
    },
    /** The keyboard's actions (STEP_ACTIONS), in presentation mode and in the panel. @param {StepAction} id */
    act: (id) => pending.perform(id),
    /** The table's scroll box (its current row stays in view). */
    tableWrap,
  };
}

/**
 * What each step action (STEP_ACTIONS) does to the step-through: `go(n)` shows step n of
 * `trace()`, `at()` is the step shown, `run()` the Run button's timer, `render()` redraws
 * the panel. Run plays to the end (faster on a long trace) and pauses when pressed again.
 * @param {{go: (n: number) => void, at: () => number, trace: () => TraceEvent[],
 *   run: () => ReturnType<typeof runner>, render: () => void}} c
 * @returns {Record<StepAction, () => void>}
 */
function stepActions(c) {
  function toggleRun() {
    const run = c.run();
    if (run.running()) {
      run.stop();
      c.render();
      return;
    }
    if (c.at() >= c.trace().length) c.go(0);
    const per = Math.max(1, Math.ceil((c.trace().length - c.at()) / (RUN_TOTAL_MS / RUN_MS)));
    run.start(() => {
      if (c.at() < c.trace().length) return c.go(c.at() + per);
      run.stop();
      c.render();
    });
  }
  return {
    step: () => c.go(c.at() + 1),
    back: () => c.go(c.at() - 1),
    nextLabel: () => c.go(nextLabelStep(c.trace(), c.at())),
    run: toggleRun,
    reset: () => {
      c.run().stop();
      c.go(0);
    },
    end: () => {
      c.run().stop();
      c.go(c.trace().length);
    },
  };
}

/**
 * The panel at the search's state: the table's heads, the status line, the rows (the
 * current one kept in view) and which buttons apply.
 * @param {ReturnType<typeof stepperPanel>} ui @param {Scene|null} scene
 * @param {{st: SearchState, step: number, steps: number, rows: HTMLTableRowElement[], running: boolean}} at
 */
function renderPanel(ui, at, scene) {
  const { st, step, steps, rows } = at;
  const b = ui.buttons;
  tableHeads(ui.table.costHead, ui.table.xyHead, scene);
  renderStatus(ui.status, st, step, steps, costsOf(scene));
  const focus = focusNode(st.current);
  paintRows(rows, st, focus, costsOf(scene));
  const row = focus ?? (step >= steps && steps ? rows.length - 1 : null);
  scrollToRow(ui.table.tableWrap, ui.table.thead, row === null ? null : rows[row]);
  for (const x of [b.step, b.end, b.nextLabel]) x.disabled = step >= steps;
  b.back.disabled = step <= 0;
  b.run.disabled = steps === 0;
  b.reset.disabled = step === 0 && !at.running;
}

/**
 * The actions as the keys and buttons run them: while the worker's trace is on its way
 * (`on.loading()`) they wait for it and run in order when it is in (`flush`), so a
 * lecture's first → is not lost; `on.catchUp()` asks for the trace when the map changed.
 * @param {Record<StepAction, () => void>} actions
 * @param {{loading: () => boolean, catchUp: () => void}} on
 */
function waitForTrace(actions, on) {
  /** @type {StepAction[]} */
  const queued = [];
  /** @param {StepAction} id */
  const perform = (id) => {
    on.catchUp();
    if (on.loading()) queued.push(id);
    else actions[id]();
  };
  const performs = /** @type {Record<StepAction, () => void>} */ (
    Object.fromEntries(STEP_ACTIONS.map((a) => [a.id, () => perform(a.id)]))
  );
  return {
    perform,
    performs,
    flush: () => {
      for (const id of queued.splice(0)) actions[id]();
    },
    clear: () => {
      queued.length = 0;
    },
  };
}

/**
 * The stepper's panel: search choice, the action buttons (STEP_ACTIONS), the hide-path
 * switch, status line, narration and the label table. Keys pressed while the focus is in
 * it (not in its select) do what they do while presenting.
 * @param {Record<StepAction, () => void>} act
 * @param {{method: (v: string) => void, hidePath: (on: boolean) => void}} on
 */
function stepperPanel(act, on) {
  const methodSel = select(
    'Search',
    [
      ['modified', 'Modified Dijkstra (the paper’s)'],
      ['dijkstra', 'Dijkstra'],
    ],
    on.method,
  );
  methodSel.select.classList.add('teach-method');
  const buttons = /** @type {Record<StepAction, HTMLButtonElement>} */ (
    Object.fromEntries(
      STEP_ACTIONS.map((a) => {
        const b = button(a.button, act[a.id]);
        b.title = `${a.what} (${a.label})`;
        return [a.id, b];
      }),
    )
  );
  const bar = el(
    'div',
    { class: 'teach-buttons', attrs: { role: 'group', 'aria-label': 'Search steps' } },
    STEP_ACTIONS.map((a) => buttons[a.id]),
  );
  const hideSwitch = checkbox('Hide the path until the search reaches the goal', on.hidePath);
  hideSwitch.input.classList.add('teach-hide-path');
  const status = {
    counter: el('p', { class: 'teach-counter', attrs: { 'aria-live': 'off' } }),
    narration: el('p', { class: 'teach-narration', attrs: { 'aria-live': 'polite' } }),
    modeBadge: el('span', { class: 'teach-mode' }),
  };
  const source = el('p', { class: 'teach-small' });
  const table = labelTable();
  const answer = el('p', { class: 'teach-answer' });
  const root = el('div', { class: 'teach-stepper' }, [
    answer,
    el('p', { class: 'teach-note', text: INTRO }),
    methodSel.wrap,
    hideSwitch.wrap,
    bar,
    el('div', { class: 'teach-status' }, [status.modeBadge, status.counter]),
    status.narration,
    table.tableWrap,
    source,
  ]);
  root.addEventListener('keydown', (e) => {
    const t = /** @type {HTMLElement} */ (e.target);
    if (e.ctrlKey || e.metaKey || e.altKey || t.tagName === 'SELECT' || t.tagName === 'INPUT') return;
    const id = stepActionOf(e.key);
    // Space on a button presses it: that is the button's own action.
    if (!id || (e.key === ' ' && t.tagName === 'BUTTON')) return;
    e.preventDefault();
    e.stopPropagation();
    act[id]();
  });
  return { root, answer, methodSel, buttons, hideSwitch, status, source, table };
}

/**
 * The section's answer, first: the path's length and its nodes.
 * @param {PlanView|null} plan @param {(px: number) => string} length a length in the scene's unit
 */
function answerOf(plan, length) {
  if (!plan || plan.nodes.length < 2) return '';
  if (plan.length === null) return 'The answer: there is no path from D1 to the goal on this map.';
  return (
    `The answer: the shortest path is ${length(plan.length)}, through ${plan.path.length} nodes ` +
    `${plan.path.map(dname).join(' → ')}. Step through to see how the search finds it.`
  );
}

/**
 * Run: a step every RUN_MS until stopped (Pause on the button meanwhile).
 * @param {HTMLButtonElement} runBtn
 */
function runner(runBtn) {
  /** @type {number|null} */
  let timer = null;
  return {
    running: () => timer !== null,
    /** @param {() => void} tick */
    start(tick) {
      runBtn.textContent = 'Pause';
      timer = window.setInterval(tick, RUN_MS);
    },
    stop() {
      if (timer !== null) window.clearInterval(timer);
      timer = null;
      runBtn.textContent = 'Run';
    },
  };
}

/**
 * The engine's trace of the plan's search, and a line saying where the steps come from.
 * @param {PlanView|null} plan @param {boolean} asked whether there was a map to ask about
 * @returns {{trace: TraceEvent[], note: string}}
 */
function searchTrace(plan, asked) {
  if (!plan && asked)
    return { trace: [], note: 'The planning worker did not answer for this map; edit it to try again.' };
  if (!plan || plan.nodes.length < 2)
    return { trace: [], note: 'Nothing to search yet: the map has no start and goal.' };
  const trace = readTrace(plan.trace);
  const note = trace.length
    ? 'Steps from the engine’s own search.'
    : `${plan.note ?? 'The engine recorded no steps for this map.'} Try a smaller map.`;
  return { trace, note };
}

/**
 * The step after the next label change, skipping the edge-by-edge detail (long traces are
 * tedious to click). @param {TraceEvent[]} trace @param {number} step
 */
function nextLabelStep(trace, step) {
  let n = step + 1;
  while (n < trace.length && !['label', 'back', 'path'].includes(trace[n - 1].event)) n++;
  return n;
}

/**
 * The table's heads that name units: the costs' is the scene's own (cells, m), as
 * `costsOf` writes them; the nodes' places stay the scene's coordinates, px on a map
 * (cells of 2 px, metres by a frame), said so there.
 * @param {HTMLElement} costHead @param {HTMLElement} xyHead @param {Scene|null} scene
 */
function tableHeads(costHead, xyHead, scene) {
  const unit = unitOf(scene);
  costHead.textContent = unit ? `Cost (${unit})` : 'Cost';
  xyHead.textContent = fieldValue(scene, 1) === 1 ? '(x, y)' : '(x, y) px';
}

/**
 * Costs in the scene's own unit, bare (the table's head names the unit): cells on a
 * Moving AI map, metres on a framed ROS map; the engine formats them (units.js).
 * @param {Scene|null} scene @returns {(v: number|null|undefined) => string}
 */
function costsOf(scene) {
  return (v) => (v === null || v === undefined || !Number.isFinite(v) ? '∞' : numberText(scene, v));
}

/**
 * The step counter, the narration of the current event and the mode badge.
 * @param {{counter: HTMLElement, narration: HTMLElement, modeBadge: HTMLElement}} status
 * @param {SearchState} st @param {number} step @param {number} steps the trace's length
 * @param {(v: number|null) => string} cost a cost in the scene's unit
 */
function renderStatus(status, st, step, steps, cost) {
  status.counter.textContent = steps ? `Step ${step} of ${steps}` : '';
  status.narration.textContent = st.current
    ? describe(st.current, dname, cost)
    : steps
      ? 'Press Step to begin at D1.'
      : '';
  status.modeBadge.textContent = st.mode ? `${MODE_WORDS[st.mode]} mode` : '';
  status.modeBadge.className = `teach-mode${st.mode ? ' teach-mode-' + st.mode : ''}`;
}

/**
 * The node-label table of Figure 9: its head (the cost column names the unit) and body.
 */
function labelTable() {
  const table = el('table', { class: 'teach-labels' });
  const caption = el('caption', { text: 'Node labels L(i) = [source, cost], as in the paper’s Figure 9 hand count' });
  const costHead = el('th', { attrs: { scope: 'col' }, text: 'Cost' });
  const xyHead = el('th', { attrs: { scope: 'col' }, text: '(x, y)' });
  const thead = el('thead', {}, [
    el('tr', {}, [
      el('th', { attrs: { scope: 'col' }, text: 'Node' }),
      xyHead,
      el('th', { attrs: { scope: 'col' }, text: 'Source' }),
      costHead,
      el('th', { attrs: { scope: 'col' }, text: 'Mode' }),
    ]),
  ]);
  const tbody = el('tbody');
  table.append(caption, thead, tbody);
  // Focusable, so the keyboard can scroll it (its arrows step the search, the row follows).
  const tableWrap = el(
    'div',
    {
      class: 'teach-table-wrap',
      attrs: { tabindex: '0', role: 'region', 'aria-label': 'Node labels' },
    },
    [table],
  );
  return { costHead, xyHead, thead, tbody, tableWrap };
}

/**
 * One unlabelled row per node (at most MAX_ROWS, then a row saying how many more).
 * @param {HTMLElement} tbody @param {PlanView|null} plan
 * @returns {HTMLTableRowElement[]}
 */
function labelRows(tbody, plan) {
  clear(tbody);
  /** @type {HTMLTableRowElement[]} */
  const rows = [];
  if (!plan) return rows;
  const n = Math.min(plan.nodes.length, MAX_ROWS);
  for (let i = 0; i < n; i++) {
    const [x, y] = plan.nodes[i];
    const tr = el('tr', { attrs: { 'data-node': String(i + 1) } }, [
      el('th', { attrs: { scope: 'row' }, text: dname(i) }),
      el('td', { text: fmtPoint(x, y) }),
      el('td', { text: '–' }),
      el('td', { text: '∞' }),
      el('td', { text: '' }),
    ]);
    rows.push(tr);
    tbody.append(tr);
  }
  if (plan.nodes.length > MAX_ROWS) {
    tbody.append(
      el('tr', {}, [el('td', { attrs: { colspan: '5' }, text: `… and ${plan.nodes.length - MAX_ROWS} more nodes` })]),
    );
  }
  return rows;
}

/**
 * Write the search state's labels into the rows and mark settled, on-path, changed and
 * current nodes.
 * @param {HTMLTableRowElement[]} rows @param {SearchState} st @param {number|null} focus
 * @param {(v: number|null) => string} cost a cost in the scene's unit
 */
function paintRows(rows, st, focus, cost) {
  const onPath = new Set(st.path ?? st.back);
  rows.forEach((tr, i) => {
    const l = st.labels[i];
    const cells = tr.children;
    cells[2].textContent = l.source === null ? '–' : dname(l.source);
    cells[3].textContent = cost(l.cost);
    cells[4].textContent = l.mode ? MODE_WORDS[l.mode] : '';
    tr.className = [
      l.mode ? `teach-row-${l.mode}` : '',
      st.settled.has(i) ? 'teach-settled' : '',
      onPath.has(i) ? 'teach-on-path' : '',
      st.changed === i ? 'teach-changed' : '',
      focus === i ? 'teach-current' : '',
    ]
      .filter(Boolean)
      .join(' ');
  });
}

/**
 * Keep row `tr` in view inside the table's own scroll box (not the page's: a lecture's
 * screen must not jump).
 * @param {HTMLElement} tableWrap @param {HTMLElement} thead @param {HTMLTableRowElement|null|undefined} tr
 */
function scrollToRow(tableWrap, thead, tr) {
  if (!tr || tableWrap.clientHeight === 0) return;
  const top = tr.offsetTop - (thead.offsetHeight || 0);
  const bottom = tr.offsetTop + tr.offsetHeight;
  if (top < tableWrap.scrollTop) tableWrap.scrollTop = Math.max(0, top);
  else if (bottom > tableWrap.scrollTop + tableWrap.clientHeight) tableWrap.scrollTop = bottom - tableWrap.clientHeight;
}

/**
 * The search so far on the map: the label tree, settled nodes, the current event's node or
 * edge, the read-back and the path.
 * @param {CanvasRenderingContext2D} g @param {View} v @param {Pt[]} nodes @param {SearchState} st
 * @param {(v: number|null) => string} cost a cost in the scene's unit
 */
function drawSearch(g, v, nodes, st, cost) {
  // The label tree so far: each labelled node joined to its source, in its mode's colour.
  st.labels.forEach((l, i) => {
    if (l.source !== null && nodes[l.source] && l.mode)
      line(g, v, nodes[l.source], nodes[i], COLORS[l.mode], 2, [5, 4]);
  });
  for (const i of st.settled) if (nodes[i]) dot(g, v, nodes[i], COLORS[st.labels[i].mode ?? 'start'], 4);
  const cur = st.current;
  if (cur?.event === 'relax' && nodes[cur.from] && nodes[cur.to]) {
    line(g, v, nodes[cur.from], nodes[cur.to], cur.better ? COLORS[cur.mode] : COLORS.start, 4);
    ring(g, v, nodes[cur.to], COLORS[cur.mode], 9);
    tag(g, v, nodes[cur.to], `${dname(cur.to)}: ${cost(cur.new)}`, COLORS.ink);
  } else if ((cur?.event === 'settle' || cur?.event === 'evaluate') && nodes[cur.node]) {
    ring(g, v, nodes[cur.node], COLORS[cur.event === 'settle' ? 'dijkstra' : cur.mode], 10);
    tag(g, v, nodes[cur.node], dname(cur.node), COLORS.ink);
  } else if (cur?.event === 'back' && nodes[cur.node] && nodes[cur.source]) {
    polyline(g, v, nodes, st.back, COLORS.path, 6);
    ring(g, v, nodes[cur.source], COLORS.path, 10);
    tag(g, v, nodes[cur.node], `L(${cur.node + 1}) = [${dname(cur.source)}, ${cost(cur.cost)}]`, COLORS.ink);
  } else if (cur?.event === 'label' && nodes[cur.node]) {
    if (cur.source !== null && nodes[cur.source]) line(g, v, nodes[cur.source], nodes[cur.node], COLORS[cur.mode], 4);
    ring(g, v, nodes[cur.node], COLORS[cur.mode], 10);
    tag(
      g,
      v,
      nodes[cur.node],
      `L(${cur.node + 1}) = [${cur.source === null ? '–' : dname(cur.source)}, ${cost(cur.cost)}]`,
      COLORS.ink,
    );
  }
  if (st.path && st.path.length) {
    polyline(g, v, nodes, st.path, COLORS.path, 6);
    st.path.forEach((i) => tag(g, v, nodes[i], dname(i), COLORS.path));
  }
  // Every other node the narration names carries its name, so "Try D6 → D5" reads on the map.
  if (cur)
    for (const i of namedNodes(cur))
      if (nodes[i] && !(st.path ?? []).includes(i)) tag(g, v, nodes[i], dname(i), COLORS.ink);
}

/**
 * The nodes an event's narration names, besides the one its tag already names.
 * @param {TraceEvent} e @returns {number[]}
 */
export function namedNodes(e) {
  switch (e.event) {
    case 'relax':
      return [e.from];
    case 'back':
      return [e.source];
    case 'label':
      return e.source === null ? [] : [e.source];
    case 'forward':
      return [e.at];
    case 'reverse':
      return e.closing ? [] : [e.at, e.at - 1].filter((i) => i >= 0);
    default:
      return [];
  }
}
