// @ts-check
// Paper vs exact: the same map planned twice by the engine, once with the exact segment
// test and once with the paper's sampled detection points, the segments where the two
// tests disagree (the engine's `disagreements`) highlighted, and both paths with their
// lengths.
import { el, checkbox, clear, fmt, dname } from './dom.js';
import { call, nums, pairs, parseJSON } from './wasm.js';
import { planWith, pairKey } from './model.js';
import { COLORS, line, polyline, tag, obstacleTag } from './draw.js';

/** @typedef {import('./model.js').PlanView} PlanView */
/** @typedef {import('./wasm.js').Engine} Engine */
/** @typedef {import('../types.js').Scene} Scene */
/** @typedef {import('./draw.js').View} View */

const MAX_LIST = 12;
const MAX_NODES = 400; // the forbidden sets are O(k²) tests

/**
 * @param {{exactEngine: () => Engine|null, paperEngine: () => Engine|null, scene: () => Scene|null, redraw: () => void, unit: () => string, length: (px: number) => string, focus?: () => void}} shared
 */
export function createCompare(shared) {
  const root = el('div', { class: 'teach-compare' });
  // The answer first (both lengths, both node sequences), the explanation after it.
  const answer = el('div', { class: 'teach-answer teach-compare-answer', attrs: { 'aria-live': 'polite' } });
  root.append(
    answer,
    el('p', {
      class: 'teach-note',
      text:
        'The paper decides whether a segment is forbidden by sampling: it steps x by one pixel along the segment ' +
        'and asks whether any of those detection points is inside an obstacle. That misses vertical segments and ' +
        'thin corners. The exact test checks the whole segment. Turn on the overlay to see where they disagree.',
    }),
  );
  let on = false;
  const toggle = checkbox('Overlay the paper’s test on the exact one', (v) => {
    on = v;
    if (on) shared.focus?.(); // the overlay on the map is this section's now
    if (on && dirty) update();
    else shared.redraw();
    out.hidden = !on;
  });
  toggle.input.classList.add('teach-compare-toggle');
  const out = el('div', { class: 'teach-compare-out', attrs: { 'aria-live': 'polite' } });
  out.hidden = true;
  root.append(toggle.wrap, out);
  const legend = el('ul', { class: 'teach-legend' }, [
    el('li', { class: 'teach-key-exact', text: 'exact test’s path' }),
    el('li', { class: 'teach-key-paper', text: 'paper’s test’s path' }),
    el('li', { class: 'teach-key-disagree', text: 'segments the tests disagree on' }),
  ]);

  /** @type {PlanView|null} */
  let exact = null;
  /** @type {PlanView|null} */
  let paper = null;
  /** @type {{a: number, b: number, paperAllows: boolean}[]} */
  let disagree = [];
  let dirty = true;
  /** The obstacle the paper's path cuts through (the engine's numbering), or null. @type {number|null} */
  let cut = null;

  function update() {
    dirty = false;
    clear(out);
    clear(answer);
    cut = null;
    const scene = shared.scene();
    // Compare the two tests' verdicts (forbidden sets), not the two graphs: the engine keeps
    // only segments a shortest path can use, so a clear segment may be in neither graph.
    const forbiddenOf = (/** @type {PlanView} */ p) =>
      new Set(pairs(nums(call(p.engine, 'forbidden_edges', MAX_NODES))).map(([a, b]) => pairKey(a, b)));
    // Each plan read before the next is made (the two share the page's one engine).
    exact = scene ? planWith(shared.exactEngine(), scene, { visibility: 'exact' }) : null;
    const exactForbidden = exact ? forbiddenOf(exact) : new Set();
    const list = exact ? pairs(nums(call(exact.engine, 'disagreements'))) : [];
    paper = scene ? planWith(shared.paperEngine(), scene, { visibility: 'paper' }) : null;
    disagree = [];
    if (!exact || !paper) {
      answer.append(el('p', { text: 'Nothing to compare yet.' }));
      shared.redraw();
      return;
    }
    const paperForbidden = forbiddenOf(paper);
    disagree = list.map(([a, b]) => ({ a, b, paperAllows: exactForbidden.has(pairKey(a, b)) }));
    cut = fillAnswer(answer, exact, paper, disagree, exactForbidden, shared.length);
    out.append(legend);
    if (disagree.length) {
      const ul = el('ul', { class: 'teach-disagree-list' });
      for (const d of disagree.slice(0, MAX_LIST)) {
        ul.append(
          el('li', {
            text: `${dname(d.a)} – ${dname(d.b)}: ${d.paperAllows ? 'the paper allows it, but it crosses an obstacle' : 'the paper forbids it, but it is free'}`,
          }),
        );
      }
      if (disagree.length > MAX_LIST) ul.append(el('li', { text: `… and ${disagree.length - MAX_LIST} more` }));
      out.append(ul);
    }
    shared.redraw();
  }

  /** @param {CanvasRenderingContext2D} g @param {View} v */
  function draw(g, v) {
    if (!on || !exact || !paper) return;
    for (const d of disagree) {
      const A = exact.nodes[d.a];
      const B = exact.nodes[d.b];
      // A wide glow under the paths, so a disagreement that is also a path segment shows.
      if (A && B)
        line(
          g,
          v,
          A,
          B,
          d.paperAllows ? COLORS.disagreeGlow : COLORS.disagree,
          d.paperAllows ? 9 : 2,
          d.paperAllows ? [] : [3, 4],
        );
    }
    polyline(g, v, exact.nodes, exact.path, COLORS.exact, 5);
    polyline(g, v, paper.nodes, paper.path, COLORS.paper, 3, [10, 6]);
    // Both lengths beside the goal; the label placer keeps them apart.
    const ge = exact.nodes[exact.nodes.length - 1];
    if (ge && exact.length !== null) tag(g, v, ge, `exact ${fmt(exact.length)}`, COLORS.exact);
    const gp = paper.nodes[paper.nodes.length - 1];
    if (gp && paper.length !== null) tag(g, v, gp, `paper ${fmt(paper.length)}`, COLORS.paper);
    if (cut !== null) obstacleTag(g, v, exact, cut); // the answer names it
  }

  return {
    element: root,
    /** The slide legend's entries: both paths with their lengths, and the disagreements. */
    legend: () => (on && exact && paper ? legendOf(exact, paper, disagree.length, shared.length) : []),
    /**
     * The lines the map's labels keep clear of (drawn later, over them): both paths.
     * @param {import('../labels.js').Labels} labels @param {View} v
     */
    keepClear(labels, v) {
      if (on && exact && paper) for (const p of [exact, paper]) keepPathClear(labels, v, p);
    },
    invalidate() {
      dirty = true;
    },
    /** The section is open: its answer is computed (the overlay on the map waits for the box). */
    refresh() {
      if (dirty) update();
    },
    draw,
    isOn: () => on,
    disagreements: () => disagree,
  };
}

/**
 * A slide legend for the comparison. @param {PlanView} exact @param {PlanView} paper
 * @param {number} disagree how many segments the tests disagree on @param {(px: number) => string} length
 */
function legendOf(exact, paper, disagree, length) {
  const len = (/** @type {PlanView} */ p) => (p.length === null ? 'no path' : length(p.length));
  return [
    { color: COLORS.exact, text: `exact test: path ${len(exact)}` },
    { color: COLORS.paper, text: `paper’s test: path ${len(paper)}`, dash: true },
    ...(disagree ? [{ color: COLORS.disagree, text: `${disagree} segments the tests disagree on` }] : []),
  ];
}

/** Keep labels off a plan's path. @param {import('../labels.js').Labels} labels @param {View} v @param {PlanView} p */
function keepPathClear(labels, v, p) {
  for (let i = 0; i + 1 < p.path.length; i++) {
    const a = p.nodes[p.path[i]],
      b = p.nodes[p.path[i + 1]];
    if (a && b) labels.avoid(...v.toScreen(a[0], a[1]), ...v.toScreen(b[0], b[1]));
  }
}

/**
 * The section's answer: both paths with their lengths and nodes, the paper's step that
 * cuts through an obstacle (named as the engine explains it), how often the tests disagree.
 * Returns that obstacle (the engine's numbering), or null.
 * @param {HTMLElement} answer @param {PlanView} exact @param {PlanView} paper
 * @param {{paperAllows: boolean}[]} disagree @param {Set<string>} exactForbidden @param {(px: number) => string} length
 */
function fillAnswer(answer, exact, paper, disagree, exactForbidden, length) {
  /** @type {number|null} */
  let cut = null;
  const allowBad = disagree.filter((d) => d.paperAllows).length;
  const missGood = disagree.length - allowBad;
  // The paper's step the exact test forbids, and the obstacle it crosses (the engine's reason).
  const hop = paper.path.findIndex((n, i) => i > 0 && exactForbidden.has(pairKey(paper?.path[i - 1] ?? n, n)));
  const paperCuts = hop > 0;
  if (paperCuts) {
    const why = parseJSON(call(exact.engine, 'explain_segment_json', paper.path[hop - 1], paper.path[hop]));
    cut = typeof why?.exact?.obstacle === 'number' ? why.exact.obstacle : null;
  }
  const cutText = paperCuts
    ? ` — its step ${dname(paper.path[hop - 1])} → ${dname(paper.path[hop])} cuts through ${cut === null ? 'an obstacle' : `obstacle O${cut + 1}`}`
    : '';
  /** @param {PlanView} p */
  const route = (p) =>
    p.length === null
      ? 'no path'
      : `path ${length(p.length)} through ${p.path.length} nodes (${p.path.map(dname).join(' → ')})`;
  answer.append(
    el('p', { class: 'teach-exact-len', text: `Exact test: ${route(exact)}.` }),
    el('p', {
      class: 'teach-paper-len',
      text: `Paper’s test: ${route(paper)}${cutText}.`,
    }),
    el('p', {
      class: 'teach-disagree-count',
      text:
        disagree.length === 0
          ? 'The two tests agree on every segment of this map.'
          : `They disagree on ${disagree.length} segment${disagree.length === 1 ? '' : 's'}: the paper’s test lets ${allowBad} through that cross an obstacle` +
            (missGood ? ` and forbids ${missGood} that are free` : '') +
            '.',
    }),
  );
  return cut;
}
