// @ts-check
// "Why is this path forbidden?" (issue 7 item 2). Point at (hover, or tap on a touch
// screen) a candidate segment between two nodes and the panel says what blocks it: which
// obstacle, the edge and half-plane aᵀD ≤ b of formula 15 it crosses into, and what the
// paper's detection-point test finds on it. Point at a node to see the nodes it sees.
// A select lists the forbidden segments too, so the same explanations work by keyboard.
import { el, select, clear, fmt, fmtPoint, dname } from './dom.js';
import { call, nums, parseJSON } from './wasm.js';
import { explainExact, paperTest, segmentDistance, dist, halfPlanes, detectionPoints } from './geometry.js';
import { COLORS, line, dot, ring, cross, tag, polygon, extendedLine } from './draw.js';

/** @typedef {[number, number]} Pt */
/** @typedef {import('./model.js').PlanView} PlanView */
/** @typedef {import('./draw.js').View} View */

const MAX_NODES = 400; // forbidden_edges is O(k²): beyond this only the node hover works
const NODE_PX = 9;
const SEGMENT_PX = 10;

/**
 * @param {{plan: () => PlanView|null, redraw: () => void, scale: () => number}} shared
 */
export function createForbidden(shared) {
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
    hover = m ? { kind: 'segment', a: Number(m[1]), b: Number(m[2]) } : null;
    nodePick.select.value = '';
    explain();
    shared.redraw();
  });
  pick.select.classList.add('teach-forbidden-pick');
  const nodePick = select('Node', [['', '—']], (v) => {
    hover = v === '' ? null : { kind: 'node', n: Number(v) };
    pick.select.value = '';
    explain();
    shared.redraw();
  });
  nodePick.select.classList.add('teach-node-pick');
  const out = el('div', { class: 'teach-explain', attrs: { 'aria-live': 'polite' } });
  root.append(pick.wrap, nodePick.wrap, out);

  /** @type {{kind: 'segment', a: number, b: number} | {kind: 'node', n: number} | null} */
  let hover = null;
  /** @type {[number, number][]} */
  let forbidden = [];
  /** @type {PlanView|null} */
  let lastPlan = null;
  /** @type {any} */
  let detail = null;

  /**
   * Re-read the plan after a re-plan. The forbidden list is O(k²) tests, so during a drag
   * only the nodes are refreshed (`full` false) and the list follows when the edit settles.
   * @param {boolean} [full]
   */
  function update(full = true) {
    const plan = shared.plan();
    const sameNodes = lastPlan && plan && lastPlan.nodes.length === plan.nodes.length;
    lastPlan = plan;
    if (!full && sameNodes) {
      if (hover) explain();
      return;
    }
    forbidden = [];
    if (plan && plan.nodes.length <= MAX_NODES) {
      const flat = nums(call(plan.engine, 'forbidden_edges', MAX_NODES));
      for (let i = 0; i + 1 < flat.length; i += 2) forbidden.push([flat[i], flat[i + 1]]);
    }
    const sel = pick.select;
    const keep = sel.value;
    clear(sel);
    sel.append(el('option', { attrs: { value: '' }, text: forbidden.length ? `— ${forbidden.length} forbidden segments —` : '—' }));
    for (const [a, b] of forbidden.slice(0, 500)) {
      sel.append(el('option', { attrs: { value: `${a},${b}` }, text: `${dname(a)} – ${dname(b)}` }));
    }
    sel.value = keep && forbidden.some(([a, b]) => `${a},${b}` === keep) ? keep : '';
    const ns = nodePick.select;
    const keepNode = ns.value;
    clear(ns);
    ns.append(el('option', { attrs: { value: '' }, text: '— what does a node see? —' }));
    (plan?.nodes ?? []).slice(0, 1000).forEach((_, i) => ns.append(el('option', { attrs: { value: String(i) }, text: dname(i) })));
    ns.value = keepNode && Number(keepNode) < (plan?.nodes.length ?? 0) ? keepNode : '';
    if (hover) explain();
  }

  /**
   * The pointer moved to world point w.
   * @param {Pt} w
   */
  function pointAt(w) {
    const plan = lastPlan;
    if (!plan) return;
    const px = 1 / Math.max(shared.scale(), 1e-9);
    let best = -1;
    let bestD = NODE_PX * px;
    plan.nodes.forEach((p, i) => {
      const d = dist(p, w);
      if (d < bestD) {
        bestD = d;
        best = i;
      }
    });
    /** @type {typeof hover} */
    let next = null;
    if (best >= 0) next = { kind: 'node', n: best };
    else {
      let bd = SEGMENT_PX * px;
      for (const [a, b] of forbidden) {
        const pa = plan.nodes[a];
        const pb = plan.nodes[b];
        if (!pa || !pb) continue;
        const d = segmentDistance(w, pa, pb);
        if (d < bd) {
          bd = d;
          next = { kind: 'segment', a, b };
        }
      }
    }
    const same =
      (next === null && hover === null) ||
      (next && hover && next.kind === hover.kind &&
        (next.kind === 'node' ? hover.kind === 'node' && hover.n === next.n : hover.kind === 'segment' && hover.a === next.a && hover.b === next.b));
    if (same) return;
    if (next === null && (pick.select.value || nodePick.select.value)) return; // keep a picked one
    hover = next;
    explain();
    shared.redraw();
  }

  function explain() {
    clear(out);
    detail = null;
    const plan = lastPlan;
    if (!plan || !hover) return;
    if (hover.kind === 'node') {
      const n = hover.n;
      const sees = nums(call(plan.engine, 'visible_from', n));
      const seen = sees.length ? sees : plan.visible.filter(([a, b]) => a === n || b === n).map(([a, b]) => (a === n ? b : a));
      // Clear segments the graph leaves out: neither forbidden nor kept (the engine keeps
      // only segments a shortest path can use).
      const blocked = new Set(forbidden.filter(([a, b]) => a === n || b === n).map(([a, b]) => (a === n ? b : a)));
      const seenSet = new Set(seen);
      /** @type {number[]} */
      const clearOnly = [];
      if (forbidden.length > 0 || plan.nodes.length <= MAX_NODES) {
        for (let j = 0; j < plan.nodes.length; j++) if (j !== n && !seenSet.has(j) && !blocked.has(j)) clearOnly.push(j);
      }
      detail = { kind: 'node', n, sees: seen, clearOnly };
      out.append(
        el('p', { text: `${dname(n)} ${fmtPoint(...plan.nodes[n])} sees ${seen.length} node${seen.length === 1 ? '' : 's'} in the graph: ${seen.map(dname).join(', ') || 'none'}.` }),
        el('p', { class: 'teach-small', text: 'A node sees another when the straight segment between them stays out of every obstacle’s interior; only those segments can be part of a path.' }),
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
      return;
    }
    const { a, b } = hover;
    const A = plan.nodes[a];
    const B = plan.nodes[b];
    if (!A || !B) return;
    const eng = parseJSON(call(plan.engine, 'explain_segment_json', a, b));
    const js = explainExact(A, B, plan.obstacles);
    const paper = eng?.paper && typeof eng.paper === 'object' ? normalisePaper(eng.paper) : paperTest(A, B, plan.obstacles);
    const visible = typeof eng?.visible === 'boolean' ? eng.visible : js === null;
    const engObstacle = typeof eng?.exact?.obstacle === 'number' ? eng.exact.obstacle : null;
    const obstacle = engObstacle ?? js?.obstacle ?? null;
    let chord = js && (obstacle === null || js.obstacle === obstacle) ? js : null;
    // The engine names the edge it enters by and where: use those over the page's own clip.
    const ex = eng?.exact && typeof eng.exact === 'object' ? eng.exact : null;
    if (chord && obstacle !== null && ex && typeof ex.edge === 'number') {
      const poly = plan.obstacles[obstacle];
      const h = poly ? halfPlaneOf(poly, ex.edge) : null;
      const p = Array.isArray(ex.point) && ex.point.length === 2 ? /** @type {Pt} */ ([Number(ex.point[0]), Number(ex.point[1])]) : chord.pIn;
      if (h) chord = { ...chord, enter: h, pIn: p };
    }
    // The detection points the paper's test looks at, up to the one that fell inside.
    let samples = detectionPoints(A, B, 2000);
    if (paper.detection_point) {
      const [hx, hy] = paper.detection_point;
      const hit = samples.findIndex((q) => Math.abs(q[0] - hx) < 1e-6 && Math.abs(q[1] - hy) < 1e-6);
      if (hit >= 0) samples = samples.slice(0, hit);
    }
    detail = { kind: 'segment', a, b, visible, obstacle, chord, paper, samples, engine: eng ?? null };

    const head = `${dname(a)} ${fmtPoint(...A)} – ${dname(b)} ${fmtPoint(...B)}, length ${fmt(dist(A, B))}`;
    out.append(el('p', { class: 'teach-explain-head', text: head }));
    if (visible) {
      out.append(el('p', { text: 'The exact test finds this segment free: it may touch an obstacle’s corner or run along an edge, but never enters an interior.' }));
    } else {
      const oName = obstacle === null ? 'an obstacle' : `obstacle O${obstacle + 1}`;
      // The engine names merged obstacles by their parts; a plain one needs no second name.
      const sceneName = typeof ex?.name === 'string' && /merged/.test(ex.name) ? ` (the map’s ${ex.name})` : '';
      out.append(el('p', { class: 'teach-verdict-forbidden', text: `Forbidden: it runs through ${oName}${sceneName}, so M(${a + 1}, ${b + 1}) = ∞.` }));
      if (chord && obstacle !== null) {
        const ids = plan.obstacleNodes[obstacle] ?? [];
        /** @param {number} j */
        const vname = (j) => (ids[j] >= 0 ? dname(ids[j]) : `vertex ${j + 1}`);
        const hs = plan.obstacles[obstacle].length;
        const words = [];
        if (chord.enter) {
          const h = chord.enter;
          words.push(
            `It crosses the line of edge ${vname(h.from)}–${vname(h.to)} at ${fmtPoint(...chord.pIn)} into that edge’s half-plane ` +
              `aᵀD ≤ b, with a = ${fmtPoint(...h.a)} (the edge’s outward normal, the arrow) and b = ${fmt(h.b)}. ` +
              `It is the last of O${obstacle + 1}’s half-planes the segment enters: the others already hold there.`,
          );
        } else {
          words.push(`It leaves ${dname(a)}, a corner of O${obstacle + 1}, straight into its interior.`);
        }
        if (chord.leave) {
          const h = chord.leave;
          words.push(`It leaves across edge ${vname(h.from)}–${vname(h.to)} at ${fmtPoint(...chord.pOut)}.`);
        } else {
          words.push(`It reaches ${dname(b)} from inside.`);
        }
        words.push(
          `In between, a point such as ${fmtPoint(...chord.mid)} satisfies all ${hs} inequalities aⱼᵀD ≤ bⱼ of formula 15 strictly: it lies inside O${obstacle + 1}.`,
        );
        for (const w of words) out.append(el('p', { text: w }));
      } else if (ex && Array.isArray(ex.point)) {
        out.append(el('p', { text: `It enters the obstacle at ${fmtPoint(Number(ex.point[0]), Number(ex.point[1]))}.` }));
      }
    }
    // The paper's sampled test on the same segment.
    if (paper.forbidden && paper.detection_point) {
      out.append(
        el('p', {
          text:
            `The paper’s test steps x by 1 from ${dname(a)} towards ${dname(b)} and checks each detection point Dt; ` +
            `Dt = ${fmtPoint(...paper.detection_point)} falls inside${paper.obstacle === null ? ' an obstacle' : ` O${paper.obstacle + 1}`}, so it also calls the segment forbidden.`,
        }),
      );
    } else {
      const why = Math.abs(A[0] - B[0]) < 1 ? 'the segment is (nearly) vertical, so there is no x between the ends to sample' : 'no detection point lands inside an obstacle';
      out.append(
        el('p', {
          class: visible ? '' : 'teach-verdict-disagree',
          text: `The paper’s test calls it free: ${why}.${visible ? '' : ' Here the paper’s method is wrong, which is why the exact test exists.'}`,
        }),
      );
    }
  }

  /** @param {CanvasRenderingContext2D} g @param {View} v */
  function draw(g, v) {
    const plan = lastPlan;
    if (!plan || !detail) return;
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
    if (detail.obstacle !== null && plan.obstacles[detail.obstacle]) {
      polygon(g, v, plan.obstacles[detail.obstacle], 'rgba(220,38,38,0.18)', COLORS.forbidden);
    }
    const c = detail.chord;
    if (c && !detail.visible && detail.obstacle !== null) {
      const poly = plan.obstacles[detail.obstacle];
      for (const h of [c.enter, c.leave]) if (h) extendedLine(g, v, poly[h.from], poly[h.to], COLORS.ink);
    }
    line(g, v, A, B, detail.visible ? COLORS.sees : COLORS.forbidden, 3, [8, 5]);
    if (c && !detail.visible) {
      line(g, v, c.pIn, c.pOut, COLORS.forbidden, 6);
      dot(g, v, c.pIn, COLORS.forbidden, 4);
      dot(g, v, c.pOut, COLORS.forbidden, 4);
    }
    // Detection points (thinned to about one per 4 screen pixels).
    const every = Math.max(1, Math.ceil(4 / Math.max(v.scale, 1e-9)));
    detail.samples.forEach((/** @type {Pt} */ q, /** @type {number} */ i) => {
      if (i % every === 0) dot(g, v, q, COLORS.paper, 1.6);
    });
    const pp = detail.paper;
    if (pp.detection_point) cross(g, v, pp.detection_point, COLORS.paper, 6);
    if (c && !detail.visible && c.enter) normalArrow(g, v, c.enter, plan.obstacles[detail.obstacle]);
    tag(g, v, A, dname(detail.a), COLORS.ink);
    tag(g, v, B, dname(detail.b), COLORS.ink);
  }

  return {
    element: root,
    update,
    pointAt,
    draw,
    /** What is being explained (for tests and the compare view). */
    current: () => detail,
    clear() {
      hover = null;
      detail = null;
      pick.select.value = '';
      clear(out);
    },
  };
}

/**
 * The outward normal a of a half-plane, drawn at its edge's midpoint, labelled "a".
 * @param {CanvasRenderingContext2D} g @param {View} v
 * @param {import('./geometry.js').HalfPlane} h @param {Pt[]} poly
 */
function normalArrow(g, v, h, poly) {
  const p = poly[h.from];
  const q = poly[h.to];
  if (!p || !q) return;
  const [mx, my] = v.toScreen((p[0] + q[0]) / 2, (p[1] + q[1]) / 2);
  // Screen direction of a (the view has no rotation, only scale and shift).
  const [ox, oy] = v.toScreen(0, 0);
  const [ax, ay] = v.toScreen(h.a[0], h.a[1]);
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
 * The engine's paper verdict in this module's shape.
 * @param {any} p
 * @returns {{forbidden: boolean, detection_point: Pt|null, obstacle: number|null}}
 */
function normalisePaper(p) {
  const dp = Array.isArray(p.detection_point) && p.detection_point.length === 2 ? /** @type {Pt} */ ([Number(p.detection_point[0]), Number(p.detection_point[1])]) : null;
  return { forbidden: !!p.forbidden, detection_point: dp, obstacle: typeof p.obstacle === 'number' ? p.obstacle : null };
}

/**
 * The half-plane of edge j (vertex j → j+1) of a convex polygon, outward normal.
 * @param {Pt[]} poly
 * @param {number} j
 * @returns {import('./geometry.js').HalfPlane|null}
 */
function halfPlaneOf(poly, j) {
  const n = poly.length;
  if (!Number.isInteger(j) || j < 0 || j >= n) return null;
  return halfPlanes(poly).find((h) => h.from === j) ?? null;
}
