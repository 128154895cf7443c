// @ts-check
// The engine's search trace (`search_trace_json`, serialised from Rust's TraceEvent) folded
// into the node-label table of the paper's Figure 9 hand count, and each event in words.
// Nothing is searched here: every label, mode switch and read-back step is the engine's.
// Node indices are 0-based; the page shows them as D1 … Dk.

/** @typedef {'start'|'forward'|'reverse'|'dijkstra'} Mode */
/**
 * One event exactly as the engine writes it (∞ costs are null).
 * @typedef {{event: 'label', node: number, source: number|null, cost: number, old: number|null, mode: Mode}
 *   | {event: 'settle', node: number, cost: number}
 *   | {event: 'evaluate', node: number, mode: Mode}
 *   | {event: 'relax', from: number, to: number, old: number|null, new: number, better: boolean, mode: Mode}
 *   | {event: 'sweep', sweep: number}
 *   | {event: 'reverse', at: number, closing: boolean}
 *   | {event: 'forward', at: number}
 *   | {event: 'back', node: number, source: number, cost: number}
 *   | {event: 'path', nodes: number[], length: number|null}} TraceEvent
 */
/** @typedef {{source: number|null, cost: number|null, mode: Mode|null}} Label */
/**
 * @typedef {{labels: Label[], settled: Set<number>, mode: Mode|null, sweep: number, path: number[]|null,
 *   current: TraceEvent|null, changed: number|null, step: number, back: number[]}} SearchState
 */

const KINDS = new Set(['label', 'settle', 'evaluate', 'relax', 'sweep', 'reverse', 'forward', 'back', 'path']);

/**
 * The engine's trace, checked: an array of events of the kinds above, or [] (no trace).
 * @param {unknown} raw parsed JSON
 * @returns {TraceEvent[]}
 */
export function readTrace(raw) {
  if (!Array.isArray(raw)) return [];
  return raw.every((e) => e && typeof e === 'object' && KINDS.has(e.event)) ? /** @type {TraceEvent[]} */ (raw) : [];
}

/** The table before any event. @param {number} k number of nodes @returns {SearchState} */
export function initialState(k) {
  return {
    labels: Array.from({ length: k }, () => ({ source: null, cost: null, mode: null })),
    settled: new Set(),
    mode: null,
    sweep: 0,
    path: null,
    current: null,
    changed: null,
    step: 0,
    back: [],
  };
}

/** Apply one event to a state (in place). @param {SearchState} st @param {TraceEvent} e */
export function applyEvent(st, e) {
  st.changed = null;
  switch (e.event) {
    case 'label':
      if (st.labels[e.node]) st.labels[e.node] = { source: e.source, cost: e.cost, mode: e.mode };
      st.changed = e.node;
      if (e.mode !== 'start') st.mode = e.mode;
      break;
    case 'settle':
      st.settled.add(e.node);
      st.mode = 'dijkstra';
      break;
    case 'evaluate':
      st.settled.add(e.node);
      st.mode = e.mode;
      break;
    case 'relax':
      st.mode = e.mode;
      break;
    case 'sweep':
      st.sweep = e.sweep;
      st.mode = 'forward';
      break;
    case 'reverse':
      st.mode = 'reverse';
      break;
    case 'forward':
      st.mode = 'forward';
      break;
    case 'back':
      if (st.back.length === 0) st.back.push(e.node);
      st.back.push(e.source);
      break;
    case 'path':
      st.path = e.nodes;
      break;
  }
  st.current = e;
  st.step++;
}

/**
 * The table after the first `n` events.
 * @param {TraceEvent[]} ev @param {number} n @param {number} k number of nodes
 * @returns {SearchState}
 */
export function stateAt(ev, n, k) {
  const st = initialState(k);
  const m = Math.max(0, Math.min(n, ev.length));
  for (let i = 0; i < m; i++) applyEvent(st, ev[i]);
  return st;
}

/** The node the event is about (for the table's highlight), or null. @param {TraceEvent|null} e */
export function focusNode(e) {
  if (!e) return null;
  if (e.event === 'relax') return e.to;
  if (e.event === 'label' || e.event === 'settle' || e.event === 'evaluate' || e.event === 'back') return e.node;
  if (e.event === 'reverse' || e.event === 'forward') return e.at;
  return null;
}

/** Index of the first event that reads the path back (the search has reached the goal). @param {TraceEvent[]} ev */
export function goalStep(ev) {
  const i = ev.findIndex((e) => e.event === 'back' || e.event === 'path');
  return i < 0 ? ev.length : i + 1;
}

/**
 * One event in words, like a line of the hand count.
 * @param {TraceEvent} e
 * @param {(i: number) => string} name
 * @param {(v: number|null) => string} num
 */
export function describe(e, name, num) {
  switch (e.event) {
    case 'label':
      if (e.mode === 'start') return `${name(e.node)} is the start: c1 = 0.`;
      return `${name(e.node)} gets the label L = [${e.source === null ? '–' : name(e.source)}, ${num(e.cost)}]` +
        (e.old === null ? '' : ` (was ${num(e.old)})`) + ` in ${e.mode} mode.`;
    case 'settle':
      return `${name(e.node)} has the smallest cost of the open nodes: it is settled, and its edges are tried next.`;
    case 'evaluate':
      return `Evaluating ${name(e.node)} in ${e.mode} mode: every way into it from ${e.mode === 'forward' ? 'an earlier' : 'a later'} node is tried.`;
    case 'relax':
      return `Try ${name(e.from)} → ${name(e.to)}: c = ${num(e.new)}` +
        (e.better ? ` is better than ${num(e.old)}.` : ` is not better than ${num(e.old)}.`);
    case 'sweep':
      return `Forward mode, sweep ${e.sweep}: each node in turn takes its best label from the nodes before it.`;
    case 'reverse':
      return e.closing
        ? 'End of the sweep: a complete reverse pass re-evaluates every node from the later ones.'
        : `c${e.at + 1} came out smaller than c${e.at}: switch to reverse mode and re-evaluate the earlier nodes from the later ones.`;
    case 'forward':
      return `Back to forward mode from ${name(e.at)}.`;
    case 'back':
      return `Reading back: L(${e.node + 1}) names ${name(e.source)} as the source of ${name(e.node)}, so the path comes to ${name(e.node)} from ${name(e.source)}.`;
    case 'path':
      return e.nodes.length
        ? `Follow the sources back from ${name(e.nodes[e.nodes.length - 1])}: ${e.nodes.map(name).join(' → ')}, length ${num(e.length)}.`
        : 'The goal has no label: there is no path.';
  }
}
