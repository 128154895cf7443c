// @ts-check
// "Why is this path forbidden?". Point at (hover, or tap on a touch screen) a candidate
// segment between two nodes and the panel says what blocks it, all in the engine's words
// (`explain_segment_json`): which obstacle, the edge and half-plane aᵀD ≤ b of formula 15
// it crosses into, where it leaves, and what the paper's detection-point test finds on
// it. Point at a node to see the nodes it sees. A select lists the forbidden segments
// too, so the same explanations work by keyboard. The planning worker answers each
// question from its lesson on the map (model.js `lessonSource`), the latest pointed at
// winning: an answer for a segment the pointer has left is dropped.
import { el, select, clear, fmt, fmtPoint, dname } from './dom.js';
import { latestWins } from './model.js';
import {
  COLORS,
  line,
  dot,
  ring,
  cross,
  tag,
  polygon,
  extendedLine,
  nearPoint,
  nearSegment,
  obstacleTag,
} from './draw.js';

/** @typedef {[number, number]} Pt */
/** @typedef {import('./model.js').PlanView} PlanView */
/** @typedef {import('./model.js').Explanation} Explanation */
/** @typedef {import('./model.js').Sight} Sight */
/** @typedef {import('./draw.js').View} View */
/** @typedef {{kind: 'segment', a: number, b: number} | {kind: 'node', n: number}} Target what the pointer or a select picks */
/** @typedef {{kind: 'node', n: number, sees: number[], clearOnly: number[]} | {kind: 'segment', a: number, b: number, why: Explanation}} Detail what the panel explains */

const NODE_PX = 9;
const SEGMENT_PX = 10;

/**
 * `plan()` the lesson's plan (its nodes and forbidden pairs), `explain` and `sight` the
 * worker's answers about it (null: no answer, e.g. the map changed meanwhile).
 * @param {{plan: () => Promise<PlanView|null>, explain: (a: number, b: number) => Promise<Explanation|null>,
 *   sight: (n: number) => Promise<Sight|null>, redraw: () => void, view: () => View|null, unit: () => string,
 *   length: (px: number) => string, focus?: () => void, callout?: ReturnType<typeof createCallout>}} shared
 */
export function createForbidden(shared) {
  const { root, pick, nodePick, out, answer } = forbiddenControls((target) => {
    hover = target;
    anchor = null;
    explain();
    shared.redraw();
  });

  /** @type {Target | null} */
  let hover = null;
  /** @type {[number, number][]} */
  let forbidden = [];
  /** @type {PlanView|null} */
  let lastPlan = null;
  /** @type {Detail | null} */
  let detail = null;
  /** Where the pointer was (canvas px), for the callout beside it; null: beside what was picked. @type {Pt|null} */
  let anchor = null;
  /** Where the pointer was while the plan was still on its way (null: nowhere waiting). @type {Pt|null} */
  let waiting = null;

  const asking = latestWins();
  /** Which update is the latest (an earlier one's answer is dropped). */
  let updates = 0;

  /** Re-read the lesson's plan after a re-plan (the worker's: asked once per map). */
  async function update() {
    const mine = ++updates;
    const plan = await shared.plan();
    if (mine !== updates) return;
    lastPlan = plan;
    forbidden = plan?.forbidden ?? [];
    fillPicks(pick.select, nodePick.select, plan, forbidden);
    answer.textContent = forbiddenAnswer(plan, forbidden.length);
    root.dataset.nodes = String(plan?.nodes.length ?? 0);
    if (hover) explain();
    else if (waiting) {
      // The pointer came before the plan: answer where it is now rather than wait for it to move.
      const w = waiting;
      waiting = null;
      pointAt(w);
    }
  }

  /**
   * The pointer moved to world point w.
   * @param {Pt} w
   */
  function pointAt(w) {
    // The pointer may arrive before the section's toggle handler has read the plan.
    if (!lastPlan) {
      waiting = w;
      void update();
    }
    const plan = lastPlan;
    const v = shared.view();
    if (!plan || !v) return;
    waiting = null;
    const next = hitTest(w, plan, v, forbidden);
    if (sameTarget(next, hover)) return;
    if (next === null && (pick.select.value || nodePick.select.value)) return; // keep a picked one
    hover = next;
    anchor = /** @type {Pt} */ (v.toScreen(w[0], w[1]));
    explain();
    shared.redraw();
  }

  /** Ask the worker about what is pointed at; its answer (the latest question's) draws. */
  function explain() {
    if (hover) shared.focus?.();
    const plan = lastPlan;
    const target = hover;
    if (!plan || !target) {
      asking.forget();
      clear(out);
      detail = null;
      shared.callout?.hide();
      return;
    }
    const key = target.kind === 'node' ? `node:${target.n}` : `segment:${target.a},${target.b}`;
    delete out.dataset.shown;
    /** @param {(() => Detail|null)} write */
    const shown = (write) => {
      if (plan !== lastPlan) return;
      clear(out);
      detail = write();
      out.dataset.shown = key; // what the answer is about (the tests wait for it)
      showCallout();
      shared.redraw();
    };
    if (target.kind === 'node')
      asking.ask(
        () => shared.sight(target.n),
        (s) => shown(() => (s ? explainNode(out, plan, /** @type {Sight} */ (s)) : null)),
      );
    else
      asking.ask(
        () => shared.explain(target.a, target.b),
        (why) =>
          shown(() =>
            why ? explainSegment(out, plan, target.a, target.b, /** @type {Explanation} */ (why), shared.length) : null,
          ),
      );
  }

  /** The answer's first, plain line beside the pointer (or what was picked), where the eye is. */
  function showCallout() {
    const v = shared.view();
    const first = out.querySelector('.teach-plain') ?? out.querySelector('p');
    if (!shared.callout || !detail || !lastPlan || !v || !first?.textContent) return shared.callout?.hide();
    const nodes = lastPlan.nodes;
    const at =
      anchor ??
      (detail.kind === 'node'
        ? v.toScreen(...nodes[detail.n])
        : v.toScreen((nodes[detail.a][0] + nodes[detail.b][0]) / 2, (nodes[detail.a][1] + nodes[detail.b][1]) / 2));
    shared.callout.show(first.textContent, at[0], at[1]);
  }

  /** @param {CanvasRenderingContext2D} g @param {View} v */
  function draw(g, v) {
    if (lastPlan && detail) drawDetail(g, v, lastPlan, detail);
  }

  return {
    element: root,
    update,
    pointAt,
    draw,
    /** What is being explained (for tests and the compare view). */
    current: () => detail,
    /** The lesson's plan the section last read (its nodes, for tests pointing at one). */
    plan: () => lastPlan,
    clear() {
      hover = null;
      detail = null;
      asking.forget();
      pick.select.value = '';
      clear(out);
      shared.callout?.hide();
    },
    /** Hide the callout (the section or the panel closed); the answer stays in the panel. */
    hideCallout: () => shared.callout?.hide(),
  };
}

/**
 * The section's DOM: its note, the answer line, the two picks (a forbidden segment, a node)
 * and the box the explanations go in. Picking in one select clears the other and hands
 * `choose` what was picked (null for "—").
 * @param {(target: Target|null) => void} choose
 */
function forbiddenControls(choose) {
  const root = el('div', { class: 'teach-forbidden' });
  root.append(
    el('p', {
      class: 'teach-note',
      text:
        'A segment between two nodes is a forbidden path when it runs through an obstacle: its distance in the ' +
        'matrix M is ∞. Point at a red dashed segment on the map (or pick one below) to see what blocks it; ' +
        'point at a node to see every node it can see.',
    }),
  );
  const pick = select('Forbidden segment', [['', '—']], (v) => {
    const m = /^(\d+),(\d+)$/.exec(v);
    nodePick.select.value = '';
    choose(m ? { kind: 'segment', a: Number(m[1]), b: Number(m[2]) } : null);
  });
  pick.select.classList.add('teach-forbidden-pick');
  const nodePick = select('Node', [['', '—']], (v) => {
    pick.select.value = '';
    choose(v === '' ? null : { kind: 'node', n: Number(v) });
  });
  nodePick.select.classList.add('teach-node-pick');
  const out = el('div', { class: 'teach-explain', attrs: { 'aria-live': 'polite' } });
  const answer = el('p', { class: 'teach-answer' });
  root.prepend(answer);
  root.append(pick.wrap, nodePick.wrap, out);
  return { root, pick, nodePick, out, answer };
}

/**
 * The section's answer, first: how many of the segments between nodes are forbidden.
 * @param {PlanView|null} plan @param {number} n forbidden segments
 */
function forbiddenAnswer(plan, n) {
  const k = plan?.nodes.length ?? 0;
  if (k < 2) return '';
  if (!plan?.forbidden)
    return `This map has ${k} nodes: too many to list its forbidden segments; point at a node to see what it sees.`;
  return (
    `The answer: ${n} of the ${(k * (k - 1)) / 2} segments between the ${k} nodes are forbidden paths (red dashed ` +
    'when the Forbidden paths layer is on). Point at one, or pick it below, to see which obstacle blocks it.'
  );
}

/**
 * Refill the two selects after a re-plan, keeping a pick that still exists.
 * @param {HTMLSelectElement} sel @param {HTMLSelectElement} ns @param {PlanView|null} plan
 * @param {[number, number][]} forbidden
 */
function fillPicks(sel, ns, plan, forbidden) {
  const keep = sel.value;
  clear(sel);
  sel.append(
    el('option', {
      attrs: { value: '' },
      text: forbidden.length ? `— ${forbidden.length} forbidden segments —` : '—',
    }),
  );
  for (const [a, b] of forbidden.slice(0, 500)) {
    sel.append(el('option', { attrs: { value: `${a},${b}` }, text: `${dname(a)} – ${dname(b)}` }));
  }
  sel.value = keep && forbidden.some(([a, b]) => `${a},${b}` === keep) ? keep : '';
  const keepNode = ns.value;
  clear(ns);
  ns.append(el('option', { attrs: { value: '' }, text: '— what does a node see? —' }));
  (plan?.nodes ?? [])
    .slice(0, 1000)
    .forEach((_, i) => ns.append(el('option', { attrs: { value: String(i) }, text: dname(i) })));
  ns.value = keepNode && Number(keepNode) < (plan?.nodes.length ?? 0) ? keepNode : '';
}

/**
 * What the pointer at world point w is on, tested on screen: the nearest node, else the
 * nearest forbidden segment, within a few pixels.
 * @param {Pt} w @param {PlanView} plan @param {View} v @param {[number, number][]} forbidden
 * @returns {Target|null}
 */
function hitTest(w, plan, v, forbidden) {
  const at = v.toScreen(w[0], w[1]);
  const best = nearPoint(
    at,
    plan.nodes.map((p) => v.toScreen(p[0], p[1])),
    NODE_PX,
  );
  if (best >= 0) return { kind: 'node', n: best };
  const segs = forbidden.map(([a, b]) => [v.toScreen(...plan.nodes[a]), v.toScreen(...plan.nodes[b])]);
  const i = nearSegment(at, /** @type {[Pt, Pt][]} */ (segs), SEGMENT_PX);
  return i >= 0 ? { kind: 'segment', a: forbidden[i][0], b: forbidden[i][1] } : null;
}

/** @param {Target|null} next @param {Target|null} hover */
function sameTarget(next, hover) {
  return (
    (next === null && hover === null) ||
    (next !== null &&
      hover !== null &&
      next.kind === hover.kind &&
      (next.kind === 'node'
        ? hover.kind === 'node' && hover.n === next.n
        : hover.kind === 'segment' && hover.a === next.a && hover.b === next.b))
  );
}

/**
 * Explain node n in `out` from the worker's answer: the nodes it sees, and those with a
 * clear line the graph leaves out (the engine keeps only segments a shortest path can use).
 * @param {HTMLElement} out @param {PlanView} plan @param {Sight} sight
 * @returns {Detail}
 */
function explainNode(out, plan, sight) {
  const n = sight.node;
  const seen = sight.sees;
  const clearOnly = sight.clear_only;
  const where = sight.in_graph
    ? 'in the graph'
    : `with a clear line (of the ${sight.tested.toLocaleString('en')} nearest; this map is too big for its whole graph)`;
  out.append(
    el('p', {
      text: `${dname(n)} ${fmtPoint(...plan.nodes[n])} sees ${seen.length} node${seen.length === 1 ? '' : 's'} ${where}: ${seen.map(dname).join(', ') || 'none'}.`,
    }),
    el('p', {
      class: 'teach-small',
      text: 'A node sees another when the straight segment between them stays out of every obstacle’s interior; only those segments can be part of a path.',
    }),
  );
  if (clearOnly.length) {
    out.append(
      el('p', {
        class: 'teach-small',
        text:
          `It also has a clear line to ${clearOnly.map(dname).join(', ')} (grey), but those segments are left out of the graph: ` +
          'at one end the path would have to turn back into the obstacle whose corner it touches, so no shortest path can use them.',
      }),
    );
  }
  return { kind: 'node', n, sees: seen, clearOnly };
}

/**
 * Explain segment a–b in `out` in the engine's words (`why`, the worker's answer): the
 * exact test's reason, then the paper's sampled test on the same segment; `length` a
 * length in the scene's unit (cells, metres, px: the engine's words).
 * @param {HTMLElement} out @param {PlanView} plan @param {number} a @param {number} b @param {Explanation} why
 * @param {(px: number) => string} length
 * @returns {Detail|null}
 */
function explainSegment(out, plan, a, b, why, length) {
  const A = plan.nodes[a];
  const B = plan.nodes[b];
  if (!A || !B) return null;
  out.append(
    el('p', {
      class: 'teach-explain-head',
      text: `${dname(a)} ${fmtPoint(...A)} – ${dname(b)} ${fmtPoint(...B)}, length ${length(why.length)}`,
    }),
  );
  const ex = why.exact;
  // Plain words first (the callout beside the pointer shows this line), the paper's notation after.
  if (ex && why.blocked_end === null) {
    out.append(
      el('p', {
        class: 'teach-verdict-forbidden teach-plain',
        text: `Forbidden: the straight line from ${dname(a)} to ${dname(b)} passes through obstacle O${ex.obstacle + 1}, so no path may use it.`,
      }),
    );
  }
  if (why.blocked_end !== null) {
    out.append(
      el('p', {
        class: 'teach-verdict-forbidden teach-plain',
        text: `Forbidden: ${dname(why.blocked_end)} lies inside an obstacle, so it connects to nothing.`,
      }),
    );
  }
  if (!ex) {
    out.append(
      el('p', {
        class: 'teach-plain',
        text: 'Free: the exact test finds this segment free: it may touch an obstacle’s corner or run along an edge, but never enters an interior.',
      }),
    );
  } else {
    const o = `O${ex.obstacle + 1}`;
    // The engine names merged obstacles by their parts; a plain one needs no second name.
    const sceneName = ex.merged ? ` (the map’s ${ex.name})` : '';
    out.append(
      el('p', {
        text: `In the paper’s terms: the segment runs through obstacle ${o}${sceneName}, so M(${a + 1}, ${b + 1}) = ∞ in its distance matrix.`,
      }),
    );
    /** @param {import('./model.js').Crossing} c */
    const edgeName = (c) => (c.edge_nodes ? `${dname(c.edge_nodes[0])}–${dname(c.edge_nodes[1])}` : '');
    const words = [];
    const en = ex.entry;
    if (en.edge === null) words.push(`It leaves ${dname(a)}, a corner of ${o}, straight into its interior.`);
    else if (en.normal && en.offset !== null) {
      words.push(
        `It crosses the line of edge ${edgeName(en)} at ${fmtPoint(en.point[0], en.point[1])} into that edge’s half-plane ` +
          `aᵀD ≤ b, with a = ${fmtPoint(en.normal[0], en.normal[1])} (the edge’s outward normal, the arrow) and b = ${fmt(en.offset)}. ` +
          `It is the last of ${o}’s half-planes the segment enters: the others already hold there.`,
      );
    } else words.push(`It enters ${o} across edge ${edgeName(en)} at ${fmtPoint(en.point[0], en.point[1])}.`);
    const xt = ex.exit;
    if (xt.edge === null) words.push(`It reaches ${dname(b)} from inside.`);
    else words.push(`It leaves across edge ${edgeName(xt)} at ${fmtPoint(xt.point[0], xt.point[1])}.`);
    words.push(
      ex.convex
        ? `In between, a point such as ${fmtPoint(ex.inside[0], ex.inside[1])} satisfies all ${ex.vertices} inequalities aⱼᵀD ≤ bⱼ of formula 15 strictly: it lies inside ${o}.`
        : `In between, a point such as ${fmtPoint(ex.inside[0], ex.inside[1])} lies inside ${o}: this obstacle is not convex, so it is not an intersection of half-planes, and the test follows its edges instead.`,
    );
    for (const w of words) out.append(el('p', { text: w }));
  }
  // The paper's sampled test on the same segment.
  const pp = why.paper;
  if (pp.forbidden && pp.detection_point) {
    out.append(
      el('p', {
        text:
          `The paper’s test steps x by 1 along the segment and checks each detection point Dt; ` +
          `Dt = ${fmtPoint(pp.detection_point[0], pp.detection_point[1])} falls inside${pp.obstacle === null ? ' an obstacle' : ` O${pp.obstacle + 1}`}, so it also calls the segment forbidden.`,
      }),
    );
  } else {
    const reason = pp.unsampled
      ? 'the segment is (nearly) vertical, so there is no x between the ends to sample'
      : 'no detection point lands inside an obstacle';
    const wrong = ex !== null;
    out.append(
      el('p', {
        class: wrong ? 'teach-verdict-disagree' : '',
        text: `The paper’s test calls it free: ${reason}.${wrong ? ' Here the paper’s method is wrong, which is why the exact test exists.' : ''}`,
      }),
    );
  }
  return { kind: 'segment', a, b, why };
}

/**
 * Draw what is explained: a node's sight lines, or the segment with its crossing, the
 * crossed half-planes' lines and the paper's detection points.
 * @param {CanvasRenderingContext2D} g @param {View} v @param {PlanView} plan @param {Detail} detail
 */
function drawDetail(g, v, plan, detail) {
  if (detail.kind === 'node') {
    const p = plan.nodes[detail.n];
    if (!p) return;
    for (const j of detail.clearOnly) if (plan.nodes[j]) line(g, v, p, plan.nodes[j], COLORS.start, 1, [4, 4]);
    for (const j of detail.sees) if (plan.nodes[j]) line(g, v, p, plan.nodes[j], COLORS.sees, 2);
    for (const j of detail.sees) if (plan.nodes[j]) dot(g, v, plan.nodes[j], COLORS.sees, 4);
    ring(g, v, p, COLORS.sees, 10);
    tag(g, v, p, `${dname(detail.n)} sees ${detail.sees.length}`, COLORS.ink);
    return;
  }
  const A = plan.nodes[detail.a];
  const B = plan.nodes[detail.b];
  if (!A || !B) return;
  const ex = detail.why.exact;
  const poly = ex ? plan.obstacles[ex.obstacle] : null;
  if (ex && poly) {
    polygon(g, v, poly, 'rgba(220,38,38,0.18)', COLORS.forbidden);
    // The crossed half-planes' boundary lines (convex), or the crossed edges.
    for (const c of [ex.entry, ex.exit]) {
      if (c.edge === null) continue;
      const p = poly[c.edge];
      const q = poly[(c.edge + 1) % poly.length];
      if (c.normal) extendedLine(g, v, p, q, COLORS.ink);
      else line(g, v, p, q, COLORS.ink, 3);
    }
  }
  line(g, v, A, B, ex ? COLORS.forbidden : COLORS.sees, 3, [8, 5]);
  if (ex) {
    line(g, v, pt(ex.entry.point), pt(ex.exit.point), COLORS.forbidden, 6);
    dot(g, v, pt(ex.entry.point), COLORS.forbidden, 4);
    dot(g, v, pt(ex.exit.point), COLORS.forbidden, 4);
  }
  // Detection points (thinned to about one per 4 screen pixels).
  const pp = detail.why.paper;
  const every = Math.max(1, Math.ceil(4 / Math.max(v.scale, 1e-9)));
  pp.samples.forEach((q, i) => {
    if (i % every === 0) dot(g, v, pt(q), COLORS.paper, 1.6);
  });
  if (pp.detection_point) cross(g, v, pt(pp.detection_point), COLORS.paper, 6);
  if (ex && poly && ex.entry.edge !== null && ex.entry.normal)
    normalArrow(g, v, pt(ex.entry.normal), poly[ex.entry.edge], poly[(ex.entry.edge + 1) % poly.length]);
  tag(g, v, A, dname(detail.a), COLORS.ink);
  tag(g, v, B, dname(detail.b), COLORS.ink);
  // The obstacles the text names, named on the map too.
  for (const o of new Set([ex?.obstacle, pp.obstacle])) if (typeof o === 'number') obstacleTag(g, v, plan, o);
}

/** A point of the engine's JSON as the drawing helpers take it. @param {number[]} q @returns {Pt} */
function pt(q) {
  return [q[0], q[1]];
}

/**
 * The outward normal a of a half-plane, drawn at its edge's midpoint, labelled "a".
 * @param {CanvasRenderingContext2D} g @param {View} v @param {Pt} a the unit normal (world)
 * @param {Pt} p @param {Pt} q the edge's ends
 */
function normalArrow(g, v, a, p, q) {
  const [mx, my] = v.toScreen((p[0] + q[0]) / 2, (p[1] + q[1]) / 2);
  // Screen direction of a (the view only scales, shifts and may flip y).
  const [ox, oy] = v.toScreen(0, 0);
  const [ax, ay] = v.toScreen(a[0], a[1]);
  const len = Math.hypot(ax - ox, ay - oy) || 1;
  const ux = (ax - ox) / len;
  const uy = (ay - oy) / len;
  const L = 26;
  g.save();
  g.strokeStyle = COLORS.ink;
  g.fillStyle = COLORS.ink;
  g.lineWidth = 2;
  g.beginPath();
  g.moveTo(mx, my);
  g.lineTo(mx + ux * L, my + uy * L);
  g.stroke();
  g.beginPath();
  g.moveTo(mx + ux * (L + 6), my + uy * (L + 6));
  g.lineTo(mx + ux * L - uy * 4, my + uy * L + ux * 4);
  g.lineTo(mx + ux * L + uy * 4, my + uy * L - ux * 4);
  g.closePath();
  g.fill();
  g.font = 'italic 600 12px system-ui, sans-serif';
  g.fillText('a', mx + ux * (L + 10) + 2, my + uy * (L + 10) + 4);
  g.restore();
}

/**
 * A callout over the map beside a point (canvas CSS px): the why-forbidden answer where the
 * eye is, not below the panel's fold. It never takes the pointer (the map is still edited
 * under it); the panel keeps the full text for screen readers, so this copy is hidden from them.
 * @param {HTMLCanvasElement} canvas
 */
export function createCallout(canvas) {
  const box = el('div', { class: 'teach-callout', attrs: { 'aria-hidden': 'true' } });
  box.hidden = true;
  (canvas.parentElement ?? document.body).append(box);
  return {
    /** @param {string} text @param {number} x @param {number} y */
    show(text, x, y) {
      box.textContent = text;
      box.hidden = false;
      const w = box.offsetWidth,
        h = box.offsetHeight;
      const cw = canvas.clientWidth,
        ch = canvas.clientHeight;
      // Below-right of the point, flipped to stay on the canvas.
      const left = x + 18 + w > cw ? Math.max(4, x - 18 - w) : x + 18;
      const top = y + 18 + h > ch ? Math.max(4, y - 18 - h) : y + 18;
      box.style.left = `${canvas.offsetLeft + left}px`;
      box.style.top = `${canvas.offsetTop + top}px`;
    },
    hide() {
      box.hidden = true;
    },
    remove: () => box.remove(),
  };
}
