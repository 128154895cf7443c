// @ts-check
// Search traces for the step-through: a list of small events (evaluate a node, try an edge,
// set a label, switch mode, trace the path) that replays Dijkstra or the paper's modified
// Dijkstra one step at a time, and `stateAt` which folds the first n events into the
// node-label table of the paper's Figure 9 hand count. Node indices are 0-based here;
// the page shows them 1-based as D1…Dk.
//
// The engine's own trace (`search_trace_json`) is used when it has one in a shape
// `fromEngineTrace` understands; otherwise the same search is replayed here on the
// engine's graph (it is small: k nodes, the visible edges).

import { dist } from './geometry.js';

/** @typedef {'start'|'forward'|'reverse'|'dijkstra'} Mode */
/**
 * @typedef {{kind: 'label', node: number, source: number|null, cost: number, mode: Mode, old: number|null}
 *   | {kind: 'settle', node: number, mode: Mode}
 *   | {kind: 'relax', from: number, to: number, cost: number, better: boolean, current: number|null, mode: Mode}
 *   | {kind: 'mode', mode: Mode, node: number, pass: number, closing?: boolean}
 *   | {kind: 'back', node: number, source: number, cost: number}
 *   | {kind: 'path', nodes: number[], cost: number|null}} TraceEvent
 */
/** @typedef {{source: number|null, cost: number|null, mode: Mode|null}} Label */
/** @typedef {[number, number]} Pt */

/**
 * Adjacency lists with Euclidean weights.
 * @param {Pt[]} nodes
 * @param {[number, number][]} edges
 * @returns {Map<number, number>[]}
 */
export function adjacency(nodes, edges) {
  /** @type {Map<number, number>[]} */
  const adj = nodes.map(() => new Map());
  for (const [a, b] of edges) {
    if (a === b || !adj[a] || !adj[b]) continue;
    const w = dist(nodes[a], nodes[b]);
    adj[a].set(b, w);
    adj[b].set(a, w);
  }
  return adj;
}

/**
 * Follow sources back from the goal (the last node).
 * @param {Label[]} labels
 * @returns {number[]} node indices start … goal, or [] when the goal has no label
 */
export function traceBack(labels) {
  const goal = labels.length - 1;
  if (goal < 0 || labels[goal].cost === null) return [];
  const path = [goal];
  const seen = new Set(path);
  let at = goal;
  while (labels[at].source !== null) {
    at = /** @type {number} */ (labels[at].source);
    if (seen.has(at)) return []; // a cycle would be a bug in the trace; show no path
    seen.add(at);
    path.push(at);
  }
  return at === 0 ? path.reverse() : [];
}

/**
 * Dijkstra from D1, stopping when Dk is settled.
 * @param {Pt[]} nodes
 * @param {[number, number][]} edges
 * @returns {TraceEvent[]}
 */
export function dijkstraTrace(nodes, edges) {
  const k = nodes.length;
  const adj = adjacency(nodes, edges);
  /** @type {TraceEvent[]} */
  const ev = [];
  if (k === 0) return ev;
  const cost = new Array(k).fill(Infinity);
  /** @type {(number|null)[]} */
  const source = new Array(k).fill(null);
  const done = new Array(k).fill(false);
  cost[0] = 0;
  ev.push({ kind: 'label', node: 0, source: null, cost: 0, mode: 'start', old: null });
  for (;;) {
    let u = -1;
    for (let i = 0; i < k; i++) if (!done[i] && Number.isFinite(cost[i]) && (u < 0 || cost[i] < cost[u])) u = i;
    if (u < 0) break;
    done[u] = true;
    ev.push({ kind: 'settle', node: u, mode: 'dijkstra' });
    if (u === k - 1) break;
    for (const [v, w] of adj[u]) {
      if (done[v]) continue;
      const c = cost[u] + w;
      const better = c < cost[v] - 1e-12;
      const current = Number.isFinite(cost[v]) ? cost[v] : null;
      ev.push({ kind: 'relax', from: u, to: v, cost: c, better, current, mode: 'dijkstra' });
      if (better) {
        ev.push({ kind: 'label', node: v, source: u, cost: c, mode: 'dijkstra', old: current });
        cost[v] = c;
        source[v] = u;
      }
    }
  }
  ev.push(...traceBackEvents(ev, k));
  return ev;
}

/**
 * The paper's modified Dijkstra (its Figure 9 hand count): in forward mode node Di takes
 * the best cᵢ = cⱼ + dⱼᵢ over j < i; when cᵢ comes out smaller than cᵢ₋₁ a shorter way
 * back may exist, so reverse mode re-evaluates Dp for p = i−1 … 2 from the later nodes
 * q = p+1 … i and keeps the better label. Passes repeat until no label changes, so the
 * result is the true shortest path even where one pass of the paper's scheme is not.
 * @param {Pt[]} nodes
 * @param {[number, number][]} edges
 * @returns {TraceEvent[]}
 */
export function modifiedTrace(nodes, edges) {
  const k = nodes.length;
  const adj = adjacency(nodes, edges);
  /** @type {TraceEvent[]} */
  const ev = [];
  if (k === 0) return ev;
  const cost = new Array(k).fill(Infinity);
  cost[0] = 0;
  ev.push({ kind: 'label', node: 0, source: null, cost: 0, mode: 'start', old: null });
  /**
   * Try every edge into `to` from nodes in [lo, hi]; label `to` with the best improvement.
   * @param {number} to @param {number} lo @param {number} hi @param {Mode} mode
   */
  const evaluate = (to, lo, hi, mode) => {
    ev.push({ kind: 'settle', node: to, mode });
    let best = cost[to];
    let from = -1;
    for (let j = lo; j <= hi; j++) {
      const w = adj[to].get(j);
      if (w === undefined || j === to || !Number.isFinite(cost[j])) continue;
      const c = cost[j] + w;
      const better = c < best - 1e-12;
      ev.push({ kind: 'relax', from: j, to, cost: c, better, current: Number.isFinite(best) ? best : null, mode });
      if (better) {
        best = c;
        from = j;
      }
    }
    if (from >= 0) {
      ev.push({ kind: 'label', node: to, source: from, cost: best, mode, old: Number.isFinite(cost[to]) ? cost[to] : null });
      cost[to] = best;
      return true;
    }
    return false;
  };
  for (let pass = 1; pass <= k + 1; pass++) {
    let changed = false;
    ev.push({ kind: 'mode', mode: 'forward', node: 1, pass });
    for (let i = 1; i < k; i++) {
      if (evaluate(i, 0, i - 1, 'forward')) changed = true;
      if (i >= 2 && cost[i] < cost[i - 1]) {
        ev.push({ kind: 'mode', mode: 'reverse', node: i, pass });
        for (let p = i - 1; p >= 1; p--) if (evaluate(p, p + 1, i, 'reverse')) changed = true;
        if (i + 1 < k) ev.push({ kind: 'mode', mode: 'forward', node: i + 1, pass: 0 });
      }
    }
    if (!changed) break;
  }
  ev.push(...traceBackEvents(ev, k));
  return ev;
}

/**
 * The path read back from Dk: one event per hop (Dk's source, its source, …), then the path.
 * @param {TraceEvent[]} ev @param {number} k @returns {TraceEvent[]}
 */
function traceBackEvents(ev, k) {
  const labels = stateAt(ev, ev.length, k).labels;
  const nodes = traceBack(labels);
  /** @type {TraceEvent[]} */
  const out = [];
  for (let i = nodes.length - 1; i > 0; i--) {
    out.push({ kind: 'back', node: nodes[i], source: nodes[i - 1], cost: labels[nodes[i]].cost ?? 0 });
  }
  out.push({ kind: 'path', nodes, cost: nodes.length ? labels[k - 1].cost : null });
  return out;
}

/**
 * @typedef {{labels: Label[], settled: Set<number>, mode: Mode|null, pass: number, path: number[]|null,
 *   current: TraceEvent|null, changed: number|null, step: number, back: number[]}} SearchState
 */

/** The table before any event. @param {number} k number of nodes @returns {SearchState} */
export function initialState(k) {
  return {
    labels: Array.from({ length: k }, () => ({ source: null, cost: null, mode: null })),
    settled: new Set(),
    mode: null,
    pass: 0,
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
  // The engine's trace returns to forward mode without an event: each step carries its mode.
  if ((e.kind === 'relax' || e.kind === 'label') && e.mode !== 'start') st.mode = e.mode;
  if (e.kind === 'label' && st.labels[e.node]) {
    st.labels[e.node] = { source: e.source, cost: e.cost, mode: e.mode };
    st.changed = e.node;
  } else if (e.kind === 'settle') {
    st.settled.add(e.node);
    st.mode = e.mode;
  } else if (e.kind === 'mode') {
    st.mode = e.mode;
    if (e.pass > 0) st.pass = e.pass;
  } else if (e.kind === 'back') {
    if (st.back.length === 0) st.back.push(e.node);
    st.back.push(e.source);
  } else if (e.kind === 'path') {
    st.path = e.nodes;
  }
  st.current = e;
  st.step++;
}

/**
 * The table after the first `n` events.
 * @param {TraceEvent[]} ev
 * @param {number} n
 * @param {number} k number of nodes
 * @returns {SearchState}
 */
export function stateAt(ev, n, k) {
  const st = initialState(k);
  const m = Math.max(0, Math.min(n, ev.length));
  for (let i = 0; i < m; i++) applyEvent(st, ev[i]);
  return st;
}

/**
 * One event in words, like a line of the hand count.
 * @param {TraceEvent} e
 * @param {(i: number) => string} name
 * @param {(v: number|null) => string} num
 */
export function describe(e, name, num) {
  switch (e.kind) {
    case 'label':
      if (e.mode === 'start') return `${name(e.node)} is the start: c1 = 0.`;
      return `${name(e.node)} gets the label L = [${e.source === null ? '–' : name(e.source)}, ${num(e.cost)}]` +
        (e.old === null ? '' : ` (was ${num(e.old)})`) + ` in ${e.mode} mode.`;
    case 'settle':
      return e.mode === 'dijkstra'
        ? `${name(e.node)} has the smallest cost of the open nodes: it is settled, and its edges are tried next.`
        : `Evaluating ${name(e.node)} in ${e.mode} mode: every way into it from ${e.mode === 'forward' ? 'an earlier' : 'a later'} node is tried.`;
    case 'relax':
      return `Try ${name(e.from)} → ${name(e.to)}: c = ${num(e.cost)}` +
        (e.better ? ` is better than ${num(e.current)}.` : ` is not better than ${num(e.current)}.`);
    case 'mode':
      return e.mode === 'reverse'
        ? e.closing
          ? `End of the sweep: a complete reverse pass re-evaluates every node from the later ones.`
          : `c${e.node + 1} came out smaller than c${e.node}: switch to reverse mode and re-evaluate the earlier nodes from the later ones.`
        : e.pass > 0
          ? `Forward mode, sweep ${e.pass}: each node in turn takes its best label from the nodes before it.`
          : `Back to forward mode from ${name(e.node)}.`;
    case 'back':
      return `Reading back: L(${e.node + 1}) names ${name(e.source)} as the source of ${name(e.node)}, so the path comes to ${name(e.node)} from ${name(e.source)}.`;
    case 'path':
      return e.nodes.length
        ? `Follow the sources back from ${name(e.nodes[e.nodes.length - 1])}: ${e.nodes.map(name).join(' → ')}, length ${num(e.cost)}.`
        : 'The goal has no label: there is no path.';
  }
}

/**
 * Normalise the engine's `search_trace_json()` into TraceEvents, or null when its shape is
 * not one this understands (then the page replays the search itself). Accepts an array of
 * events or {events:[…]}; each event names its kind in `kind`/`type`/`event` or is a
 * one-key object ({"relax": {…}}), as serde writes enums. Kinds: sweep {sweep}, reverse
 * {at}, settle {node, cost}, relax {from, to, old, new} (or {cost, current}), label {node,
 * source, cost, mode}. Node indices are 0-based unless none is 0 (then 1-based).
 * @param {any} raw parsed JSON
 * @param {number} k
 * @returns {TraceEvent[]|null}
 */
export function fromEngineTrace(raw, k) {
  const list = Array.isArray(raw) ? raw : Array.isArray(raw?.events) ? raw.events : Array.isArray(raw?.steps) ? raw.steps : Array.isArray(raw?.trace) ? raw.trace : null;
  if (!list || list.length === 0 || k < 1) return null;
  /** @type {{kind: string, [key: string]: any}[]} */
  const flat = [];
  for (const e of list) {
    if (!e || typeof e !== 'object') return null;
    const kind = e.kind ?? e.type ?? e.event;
    if (typeof kind === 'string') flat.push({ ...e, kind: kind.toLowerCase() });
    else {
      const keys = Object.keys(e);
      if (keys.length !== 1 || typeof e[keys[0]] !== 'object') return null;
      flat.push({ ...e[keys[0]], kind: keys[0].toLowerCase() });
    }
  }
  // Index base: 1-based when no node field is 0 and one reaches k.
  const ids = [];
  for (const e of flat) for (const f of ['node', 'from', 'to', 'at', 'source']) if (typeof e[f] === 'number') ids.push(e[f]);
  // The start (node 0 when 0-based) is the source of the very first relaxation, so a trace
  // without any 0 is 1-based.
  const oneBased = typeof raw?.one_based === 'boolean' ? raw.one_based : ids.length > 0 && !ids.includes(0);
  /** @param {any} v @returns {number|null} */
  const idx = (v) => (typeof v === 'number' && Number.isInteger(v) ? v - (oneBased ? 1 : 0) : null);
  /** @param {number|null} v */
  const ok = (v) => v !== null && v >= 0 && v < k;
  /** @param {any} v @returns {number|null} */
  const num = (v) => (typeof v === 'number' && Number.isFinite(v) ? v : null);
  const modified = flat.some((e) => e.kind === 'sweep' || e.kind === 'reverse' || e.mode === 'forward' || e.mode === 'reverse');
  /** @type {Mode} */
  let mode = modified ? 'forward' : 'dijkstra';
  /** @param {any} v @returns {Mode|null} */
  const modeOf = (v) => (v === 'forward' || v === 'reverse' || v === 'start' || v === 'dijkstra' ? v : null);
  /** @type {TraceEvent[]} */
  const out = [];
  if (!flat.some((e) => e.kind === 'label' && idx(e.node) === 0)) {
    out.push({ kind: 'label', node: 0, source: null, cost: 0, mode: 'start', old: null });
  }
  /** @type {(number|null)[]} */
  const costs = new Array(k).fill(null);
  costs[0] = 0;
  for (const e of flat) {
    if (e.kind === 'sweep' || e.kind === 'pass' || e.kind === 'forward') {
      mode = 'forward';
      out.push({ kind: 'mode', mode, node: 1, pass: num(e.sweep ?? e.pass) ?? 1 });
    } else if (e.kind === 'reverse') {
      const at = idx(e.at ?? e.node);
      if (!ok(at)) return null;
      mode = 'reverse';
      const a = /** @type {number} */ (at);
      const here = costs[a];
      const before = a > 0 ? costs[a - 1] : null;
      // Not after a drop c_at < c_at−1: the closing reverse pass of a sweep.
      const closing = !(here !== null && (before === null || here < before));
      out.push({ kind: 'mode', mode, node: a, pass: 0, closing });
    } else if (e.kind === 'settle' || e.kind === 'visit') {
      const node = idx(e.node);
      if (!ok(node)) return null;
      out.push({ kind: 'settle', node: /** @type {number} */ (node), mode: modeOf(e.mode) ?? mode });
    } else if (e.kind === 'relax' || e.kind === 'edge' || e.kind === 'try') {
      const from = idx(e.from);
      const to = idx(e.to);
      const cost = num(e.new ?? e.cost);
      if (!ok(from) || !ok(to) || cost === null) return null;
      const f = /** @type {number} */ (from);
      const t = /** @type {number} */ (to);
      const current = num(e.old ?? e.current);
      // The modified search's forward mode relaxes upwards, its reverse mode downwards.
      const m = modeOf(e.mode) ?? (modified ? (f < t ? 'forward' : 'reverse') : 'dijkstra');
      out.push({ kind: 'relax', from: f, to: t, cost, better: current === null || cost < current, current, mode: m });
    } else if (e.kind === 'label' || e.kind === 'update') {
      const node = idx(e.node);
      const cost = num(e.cost);
      if (!ok(node) || cost === null) return null;
      const n = /** @type {number} */ (node);
      const src = e.source === null || e.source === undefined ? null : idx(e.source);
      out.push({ kind: 'label', node: n, source: src, cost, mode: modeOf(e.mode) ?? mode, old: costs[n] });
      costs[n] = cost;
    } else {
      return null;
    }
  }
  if (!out.some((e) => e.kind === 'label' && e.node !== 0) && k > 1 && !out.some((e) => e.kind === 'relax')) return null;
  out.push(...traceBackEvents(out, k));
  return out;
}
