// @ts-check
// Paper vs exact: the same map planned twice by the engine, once with the exact segment
// test and once with the paper's sampled detection points, the segments where the two
// tests disagree highlighted, and both paths with their lengths. The planning worker
// makes both plans (Rust `teach::compare::Comparison`, through `comparison()`), on a map
// of any size: nothing is planned on the page for this section.
import { el, checkbox, clear, fmt, dname } from './dom.js';
import { COLORS, line, polyline, tag } from './draw.js';
import { latestWins } from './model.js';

/** @typedef {import('../types.gen.js').Comparison} Comparison */
/** @typedef {import('./draw.js').View} View */
/** @typedef {[number, number]} Pt */
/** @typedef {{nodes: Pt[], path: number[], length: number|null}} Route one test's path as the overlay draws it */
/** @typedef {{a: number, b: number, paperAllows: boolean}} Disagree */

const MAX_LIST = 12;

/**
 * @param {{comparison: () => Promise<Comparison|null>, redraw: () => void, unit: () => string,
 *   length: (px: number) => string, focus?: () => void}} shared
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

  /** @type {Route|null} */
  let exact = null;
  /** @type {Route|null} */
  let paper = null;
  /** @type {Disagree[]} */
  let disagree = [];
  let dirty = true;
  /** The obstacle the paper's path cuts through and a point of it inside (the engine's numbering), or null. @type {{obstacle: number, inside: Pt}|null} */
  let cut = null;
  // One comparison with the worker at a time (a big map's paper plan takes seconds, and
  // the worker plans no edit meanwhile): asked again meanwhile, the latest question waits
  // for it, and only the latest map's answer is shown.
  const question = latestWins();

  function update() {
    dirty = false;
    // The last answer is for the map before: say the worker is planning this one.
    clear(answer);
    answer.append(el('p', { class: 'teach-pending', text: 'Planning the map with both tests…' }));
    question.ask(shared.comparison, show);
  }

  /** Draw the worker's answer into the section and onto the map. @param {Comparison|null} c */
  function show(c) {
    clear(out);
    clear(answer);
    const nodes = /** @type {Pt[]} */ (c?.nodes ?? []);
    /** @param {Comparison['exact']|null|undefined} t @returns {Route|null} */
    const route = (t) => (t ? { nodes, path: t.path, length: t.length } : null);
    exact = route(c?.exact);
    paper = route(c?.paper);
    cut = c?.cut ? { obstacle: c.cut.obstacle, inside: /** @type {Pt} */ (c.cut.inside) } : null;
    disagree = (c?.disagreements ?? []).map((d) => ({ a: d.a, b: d.b, paperAllows: d.paper_allows }));
    if (!c || !exact) {
      answer.append(el('p', { text: 'Nothing to compare yet.' }));
      shared.redraw();
      return;
    }
    fillAnswer(answer, c, shared.length);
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
    if (!on || !exact) return;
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
    if (paper) polyline(g, v, paper.nodes, paper.path, COLORS.paper, 3, [10, 6]);
    // Both lengths beside the goal; the label placer keeps them apart.
    const ge = exact.nodes[exact.nodes.length - 1];
    if (ge && exact.length !== null) tag(g, v, ge, `exact ${fmt(exact.length)}`, COLORS.exact);
    if (ge && paper && paper.length !== null) tag(g, v, ge, `paper ${fmt(paper.length)}`, COLORS.paper);
    // The obstacle the answer names, tagged where the paper's step runs inside it.
    if (cut !== null) tag(g, v, cut.inside, `O${cut.obstacle + 1}`, COLORS.forbidden);
  }

  return {
    element: root,
    /** The slide legend's entries: both paths with their lengths, and the disagreements. */
    legend: () => (on && exact ? legendOf(exact, paper, disagree.length, shared.length) : []),
    /**
     * The lines the map's labels keep clear of (drawn later, over them): both paths.
     * @param {import('../labels.js').Labels} labels @param {View} v
     */
    keepClear(labels, v) {
      if (on) for (const p of [exact, paper]) if (p) keepPathClear(labels, v, p);
    },
    invalidate() {
      dirty = true;
      question.forget(); // an answer on its way is for the map before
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
 * A slide legend for the comparison. @param {Route} exact @param {Route|null} paper (null: not
 * planned, the map is too big for the paper's test) @param {number} disagree how many
 * segments the tests disagree on @param {(px: number) => string} length
 */
function legendOf(exact, paper, disagree, length) {
  const len = (/** @type {Route} */ p) => (p.length === null ? 'no path' : length(p.length));
  return [
    { color: COLORS.exact, text: `exact test: path ${len(exact)}` },
    ...(paper ? [{ color: COLORS.paper, text: `paper’s test: path ${len(paper)}`, dash: true }] : []),
    ...(disagree ? [{ color: COLORS.disagree, text: `${disagree} segments the tests disagree on` }] : []),
  ];
}

/** Keep labels off a plan's path. @param {import('../labels.js').Labels} labels @param {View} v @param {Route} p */
function keepPathClear(labels, v, p) {
  for (let i = 0; i + 1 < p.path.length; i++) {
    const a = p.nodes[p.path[i]],
      b = p.nodes[p.path[i + 1]];
    if (a && b) labels.avoid(...v.toScreen(a[0], a[1]), ...v.toScreen(b[0], b[1]));
  }
}

/**
 * The section's answer: both paths with their lengths and nodes, the paper's step that
 * cuts through an obstacle (the one the engine found), how often the tests disagree.
 * @param {HTMLElement} answer @param {Comparison} c @param {(px: number) => string} length
 */
function fillAnswer(answer, c, length) {
  const list = c.disagreements;
  const allowBad = (list ?? []).filter((d) => d.paper_allows).length;
  const missGood = (list ?? []).length - allowBad;
  const cutText = c.cut
    ? ` — its step ${dname(c.cut.a)} → ${dname(c.cut.b)} cuts through obstacle O${c.cut.obstacle + 1}`
    : '';
  /** @param {Comparison['exact']} p */
  const route = (p) =>
    p.length === null
      ? 'no path'
      : `path ${length(p.length)} through ${p.path.length} nodes (${p.path.map(dname).join(' → ')})`;
  const k = c.nodes.length;
  answer.append(
    el('p', { class: 'teach-exact-len', text: `Exact test: ${route(c.exact)}.` }),
    el('p', {
      class: 'teach-paper-len',
      text: c.paper ? `Paper’s test: ${route(c.paper)}${cutText}.` : `Paper’s test: ${c.paper_note ?? 'not planned'}`,
    }),
    el('p', {
      class: 'teach-disagree-count',
      text: !list
        ? `This map has ${k.toLocaleString('en')} nodes: too many to list every segment where the two tests disagree (up to 300 nodes).`
        : list.length === 0
          ? 'The two tests agree on every segment of this map.'
          : `They disagree on ${list.length} segment${list.length === 1 ? '' : 's'}: the paper’s test lets ${allowBad} through that cross an obstacle` +
            (missGood ? ` and forbids ${missGood} that are free` : '') +
            '.',
    }),
  );
}
