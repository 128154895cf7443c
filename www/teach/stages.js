// @ts-check
// Stage walkthrough: an "Explain" view per pipeline stage with a small
// picture drawn from that stage's own output, a few sentences in plain words and the
// formula. Vision views read an engine that holds a detection: the app's, or, for a map
// drawn by hand, a teaching engine that detects a picture of the map rendered here (so a
// learner always sees what the vision stages would do). Plan views read the planning
// worker's lesson on the map (model.js), nothing planned here.
import { el, button, select, clear, fmt, dname } from './dom.js';
import { lengthText } from '../units.js';
import { call, nums, polygons, split } from './wasm.js';

/** @typedef {[number, number]} Pt */
/** @typedef {import('./model.js').PlanView} PlanView */
/** @typedef {import('./wasm.js').Engine} Engine */
/** @typedef {import('../types.js').Scene} Scene */
/** @typedef {import('../types.js').Vehicle} Vehicle */

const W = 320;
const H = 220;

/**
 * @typedef {{
 *   id: string, title: string, needs: 'vision'|'plan',
 *   words: string, formula: string,
 *   render: (c: CanvasRenderingContext2D, extra: HTMLElement, src: any) => boolean
 * }} StageView
 */

/**
 * What the stage views read from the app.
 * @typedef {{
 *   vision: () => Engine|null, visionNote: () => string|null, plan: () => PlanView|null, scene: () => Scene|null,
 *   limits: (vehicle: Vehicle) => [number, number] | null, detectParams: () => {k: number, c: number, r: number}
 * }} StagesShared
 */

/** @param {StagesShared} shared */
export function createStages(shared) {
  const root = el('div', { class: 'teach-stages' });
  root.append(
    el('p', {
      class: 'teach-note',
      text: 'The method is a pipeline: each stage takes the previous one’s result. Pick a stage to see its output on this map, what it does and its formula.',
    }),
  );
  const views = stageViews(shared, (c, extra, e) => boundaries(c, extra, e, anim));
  const pick = select(
    'Stage',
    views.map((v) => [v.id, v.title]),
    (v) => show(v),
  );
  pick.select.classList.add('teach-stage-pick');
  const nav = el('div', { class: 'teach-buttons' }, [
    button('Previous stage', () => move(-1)),
    button('Next stage', () => move(1)),
  ]);
  const fig = el('figure', { class: 'teach-stage' });
  // The pipeline's answer first: what the last stage made of this map.
  const answer = el('p', { class: 'teach-answer' });
  root.prepend(answer);
  root.append(pick.wrap, nav, fig);
  let current = views[0].id;
  /** The boundary view's animation frame (cancelled when another view is shown). */
  const anim = { frame: /** @type {number|null} */ (null) };

  /** @param {number} d */
  function move(d) {
    const i = views.findIndex((v) => v.id === current);
    const next = views[(i + d + views.length) % views.length];
    pick.select.value = next.id;
    show(next.id);
  }

  /** @param {string} id */
  function show(id) {
    const view = views.find((v) => v.id === id) ?? views[0];
    answer.textContent = pipelineAnswer(shared.plan(), shared.scene());
    yUp = shared.scene()?.y_up === true;
    current = view.id;
    if (anim.frame !== null) cancelAnimationFrame(anim.frame);
    anim.frame = null;
    clear(fig);
    fig.setAttribute('data-stage', view.id);
    const canvas = el('canvas', {
      class: 'teach-stage-canvas',
      attrs: { width: String(W), height: String(H), role: 'img', 'aria-label': `${view.title} of this map` },
    });
    const extra = el('div', { class: 'teach-stage-extra' });
    const caption = el('figcaption', {}, [
      el('h4', { text: view.title }),
      el('p', { text: view.words }),
      el('p', { class: 'teach-formula', text: view.formula }),
    ]);
    fig.append(canvas, extra, caption);
    const g = canvas.getContext('2d');
    const src = view.needs === 'vision' ? shared.vision() : shared.plan();
    let ok = false;
    if (g && src) {
      g.fillStyle = '#fff';
      g.fillRect(0, 0, W, H);
      ok = view.render(g, extra, src);
      const note = view.needs === 'vision' ? shared.visionNote() : null;
      if (ok && note) extra.prepend(el('p', { class: 'teach-small', text: note }));
    }
    if (!ok) {
      extra.append(
        el('p', {
          class: 'teach-small',
          text: view.needs === 'vision' ? 'No picture has been detected for this map yet.' : 'Nothing planned yet.',
        }),
      );
    }
    fig.setAttribute('data-rendered', ok ? 'true' : 'false');
  }

  show(current);
  return {
    element: root,
    /** Redraw the current view (after a re-plan or a new detection). */
    refresh: () => show(current),
    show,
    ids: () => views.map((v) => v.id),
  };
}

/**
 * The stage views in pipeline order. `boundaryView` draws the Boundaries stage (its
 * animation belongs to the panel that shows it).
 * @param {StagesShared} shared @param {StageView['render']} boundaryView
 * @returns {StageView[]}
 */
function stageViews(shared, boundaryView) {
  return [
    {
      id: 'gray',
      title: 'Gray',
      needs: 'vision',
      words:
        'The colour picture is reduced to one brightness per pixel. Green counts most and blue least because that is how bright each looks to the eye. 0 is black, 255 white.',
      formula: 'Y = 0.299 R + 0.587 G + 0.114 B   (formula 1)',
      render: (c, _x, e) => raster(c, e, 'gray', (v) => v),
    },
    {
      id: 'binary',
      title: 'Binary',
      needs: 'vision',
      words:
        'Each pixel becomes obstacle or free by comparing it with a threshold t. Otsu’s method picks t from the histogram: the split where the two groups of brightness are most separated (largest between-class variance). The histogram below shows the brightness counts and the chosen t.',
      formula: 't* = argmax over t of ω₀(t) ω₁(t) [μ₀(t) − μ₁(t)]²   (formula 2, Otsu)',
      render: (c, extra, e) => {
        const ok = raster(c, e, 'binary', (v) => (v ? 0 : 255));
        histogram(extra, e);
        return ok;
      },
    },
    {
      id: 'edges',
      title: 'Edges',
      needs: 'vision',
      words:
        'The Sobel operator measures how fast brightness changes across each pixel, horizontally and vertically. Where the binary picture changes from free to obstacle the change is large: those pixels are the edge, 1; all others 0.',
      formula: 'Gx = [−1 0 1; −2 0 2; −1 0 1] ∗ I,  Gy = Gxᵀ ∗ I,  |G| = √(Gx² + Gy²)',
      render: (c, _x, e) => raster(c, e, 'edges', (v) => (v ? 0 : 255)),
    },
    {
      id: 'boundaries',
      title: 'Boundaries',
      needs: 'vision',
      words:
        'The image is scanned left to right, top to bottom. The first edge pixel not yet visited starts a new object; from it the boundary is followed pixel by pixel, always looking at the 8 neighbours in counter-clockwise order, until it comes back to the start. The animation draws each boundary in the order it was traced. Objects with fewer than Tb points are noise and dropped.',
      formula: 'P_ij, i = 1…n_j: the ordered edge points of object j; keep j if n_j ≥ Tb',
      render: boundaryView,
    },
    {
      id: 'curvature',
      title: 'Curvature g',
      needs: 'vision',
      words:
        'For each boundary point, take the vectors a and b to the points k steps ahead and k steps behind. Their cosine g is −1 on a straight line, 0 at a right angle and near 1 at a sharp spike. Points with g above the threshold Tc are candidates (orange); within each run of candidates no more than r apart only the largest g is kept (circles): those are the turning points.',
      formula:
        'g_i = (a·b) / (|a| |b|),  a = P_{i+k} − P_i,  b = P_{i−k} − P_i;  candidate if g_i > Tc = cos(2·atan C)   (formulas 4–5)',
      render: (c, extra, e) => curvature(c, extra, e, shared.detectParams()),
    },
    {
      id: 'turning',
      title: 'Turning points',
      needs: 'vision',
      words:
        'The kept points are the corners of each obstacle: joining them in boundary order gives its polygon. The paper reports them within 0–3 pixels of the true corners.',
      formula: 'obstacle j = polygon (P_1j, …, P_rj) of its r_j turning points',
      render: (c, _x, e) => turningPoints(c, e),
    },
    {
      id: 'band',
      title: 'Safety band',
      needs: 'plan',
      words:
        'A car cannot turn on the spot: with wheelbase r, tread 2b and maximum steering angle φmax its tightest turn has radius R_min. To round a corner of turning angle 2θ without touching the obstacle, the body (half-diagonal l) needs a band of width L_min around every obstacle. Obstacles are then made convex, as the paper’s search needs.',
      formula:
        'R_min = r·cot φmax − 2b   (formulas 6–8);   L_min = R_min (1 − sin θ) + l·sin θ,  l = √(ℓ² + w²) / 2   (formula 10)',
      render: (c, extra, p) => band(c, extra, p, shared),
    },
    {
      id: 'visibility',
      title: 'Visibility graph',
      needs: 'plan',
      words:
        'The nodes are the start D1, every corner of every banded obstacle and the goal Dk. Two nodes are joined when the straight segment between them does not enter any obstacle (thin lines); otherwise it is a forbidden path (red dashed) and its distance is ∞. An obstacle is the set of points inside all of its edges’ half-planes.',
      formula:
        'M(i, j) = |D_i D_j|, or ∞ if D_i D_j is forbidden   (formula 13);  O = {D : a₁ᵀD ≤ b₁ ∩ … ∩ a_rᵀD ≤ b_r}   (formula 15)',
      render: (c, extra, p) => graph(c, extra, p),
    },
    {
      id: 'path',
      title: 'Path',
      needs: 'plan',
      words:
        'Dijkstra’s search gives every node the cost of its cheapest route from D1 and remembers where that route came from. The paper’s variant evaluates the nodes in index order (forward mode) and, when a node turns out cheaper than the one before it, goes back over the earlier nodes from the later ones (reverse mode). Reading the sources back from Dk gives the shortest path.',
      formula: 'c₁ = 0;  c_i = min_j (c_j + d_ji),  L(i) = [D_j, c_i];  path = Dk ← source ← … ← D1',
      render: (c, extra, p) => pathView(c, extra, p, shared.scene()),
    },
  ];
}

/**
 * Animate the boundary tracing: points appear in traced order.
 * @param {CanvasRenderingContext2D} c @param {HTMLElement} extra @param {Engine} e
 * @param {{frame: number|null}} anim the pending animation frame
 */
function boundaries(c, extra, e, anim) {
  const w = Number(call(e, 'image_width') ?? 0);
  const h = Number(call(e, 'image_height') ?? 0);
  const polys = polygons(nums(call(e, 'boundary_points')), nums(call(e, 'boundary_offsets')));
  if (!w || !h || polys.length === 0) return false;
  const fit = fitBox(w, h);
  const total = polys.reduce((s, p) => s + p.length, 0);
  const perFrame = Math.max(1, Math.ceil(total / 120));
  let shown = 0;
  const frame = () => {
    c.fillStyle = '#fff';
    c.fillRect(0, 0, W, H);
    let left = shown;
    polys.forEach((poly, j) => {
      c.fillStyle = hue(j);
      const n = Math.min(poly.length, left);
      for (let i = 0; i < n; i++) {
        const [x, y] = fit(poly[i][0], poly[i][1]);
        c.fillRect(x - 0.75, y - 0.75, 1.5, 1.5);
      }
      if (n > 0 && n < poly.length) {
        const [x, y] = fit(poly[n - 1][0], poly[n - 1][1]);
        c.strokeStyle = '#111827';
        c.beginPath();
        c.arc(x, y, 4, 0, Math.PI * 2);
        c.stroke();
      }
      if (n > 0) {
        const [x, y] = fit(poly[0][0], poly[0][1]);
        c.fillStyle = '#111827';
        c.fillText(`${j + 1}`, x + 3, y - 3);
      }
      left -= n;
    });
    if (shown < total) {
      shown += perFrame;
      anim.frame = requestAnimationFrame(frame);
    } else anim.frame = null;
  };
  frame();
  extra.append(
    el('p', {
      class: 'teach-small',
      text: `${polys.length} object${polys.length === 1 ? '' : 's'}, ${total} boundary points, numbered in the order the scan found them.`,
    }),
    button('Replay tracing', () => {
      if (anim.frame !== null) cancelAnimationFrame(anim.frame);
      shown = 0;
      frame();
    }),
  );
  return true;
}

/** A distinct colour per object. @param {number} j */
function hue(j) {
  return `hsl(${(j * 67) % 360} 70% 40%)`;
}

/**
 * Whether the map being shown has y up (the paper's figures): every map view is drawn
 * upside down from its pixel rows then, as the main canvas draws it (labels stay upright:
 * only positions flip). Set by `show` for the view it draws.
 */
let yUp = false;

/** World → canvas for a w×h box (y flipped on y-up maps). @param {number} w @param {number} h @param {number} [x0] @param {number} [y0] */
function fitBox(w, h, x0 = 0, y0 = 0) {
  const s = Math.min((W - 8) / Math.max(w, 1e-9), (H - 8) / Math.max(h, 1e-9));
  const ox = (W - w * s) / 2;
  const oy = (H - h * s) / 2;
  const flip = yUp;
  return (/** @type {number} */ x, /** @type {number} */ y) =>
    /** @type {Pt} */ ([ox + (x - x0) * s, oy + (flip ? h - (y - y0) : y - y0) * s]);
}

/**
 * Draw a per-pixel stage (gray/binary/edges) scaled into the canvas.
 * @param {CanvasRenderingContext2D} c @param {Engine} e @param {'gray'|'binary'|'edges'} method
 * @param {(v: number) => number} shade
 */
function raster(c, e, method, shade) {
  const w = Number(call(e, 'image_width') ?? 0);
  const h = Number(call(e, 'image_height') ?? 0);
  const px = call(e, method);
  if (!w || !h || !px || px.length < w * h) return false;
  const off = document.createElement('canvas');
  off.width = w;
  off.height = h;
  const og = off.getContext('2d');
  if (!og) return false;
  const img = og.createImageData(w, h);
  for (let i = 0; i < w * h; i++) {
    const v = shade(px[i]);
    img.data[4 * i] = v;
    img.data[4 * i + 1] = v;
    img.data[4 * i + 2] = v;
    img.data[4 * i + 3] = 255;
  }
  og.putImageData(img, 0, 0);
  const s = Math.min(W / w, H / h);
  c.imageSmoothingEnabled = false;
  c.save();
  if (yUp) c.setTransform(1, 0, 0, -1, 0, H); // rows bottom-up, as fitBox flips positions
  c.drawImage(off, (W - w * s) / 2, (H - h * s) / 2, w * s, h * s);
  c.restore();
  return true;
}

/** The Otsu histogram with the threshold line. @param {HTMLElement} extra @param {Engine} e */
function histogram(extra, e) {
  const hist = nums(call(e, 'histogram'));
  const t = Number(call(e, 'threshold') ?? NaN);
  if (hist.length === 0) return;
  const cv = el('canvas', {
    class: 'teach-histogram',
    attrs: { width: String(W), height: '120', role: 'img', 'aria-label': `Brightness histogram, threshold ${t}` },
  });
  const g = cv.getContext('2d');
  if (!g) return;
  g.fillStyle = '#fff';
  g.fillRect(0, 0, W, 120);
  // Log scale: a white background would otherwise flatten every other bar.
  const max = Math.max(...hist.map((v) => Math.log1p(v)), 1);
  const bw = W / hist.length;
  hist.forEach((v, i) => {
    const hgt = (Math.log1p(v) / max) * 100;
    g.fillStyle = Number.isFinite(t) && i <= t ? '#374151' : '#9ca3af';
    g.fillRect(i * bw, 110 - hgt, Math.max(bw, 1), hgt);
  });
  if (Number.isFinite(t)) {
    g.strokeStyle = '#dc2626';
    g.lineWidth = 2;
    g.beginPath();
    g.moveTo((t + 0.5) * bw, 0);
    g.lineTo((t + 0.5) * bw, 110);
    g.stroke();
    g.fillStyle = '#dc2626';
    g.font = '12px system-ui, sans-serif';
    g.fillText(`t = ${t}`, Math.min((t + 0.5) * bw + 4, W - 40), 12);
  }
  extra.append(
    cv,
    el('p', {
      class: 'teach-small',
      text: `Threshold t = ${Number.isFinite(t) ? t : '?'} (log-scaled counts; dark bars fall on the obstacle side for dark obstacles).`,
    }),
  );
}

/**
 * The k-cosine curve along one boundary, with Tc and the suppression radius.
 * @param {CanvasRenderingContext2D} c @param {HTMLElement} extra @param {Engine} e @param {{k: number, c: number, r: number}} params
 */
function curvature(c, extra, e, params) {
  const offs = nums(call(e, 'boundary_offsets'));
  const gs = split(nums(call(e, 'boundary_g')), offs);
  if (gs.length === 0) return false;
  const cands = split(nums(call(e, 'candidate_indices')), nums(call(e, 'candidate_offsets')));
  const corners = split(nums(call(e, 'corner_indices')), nums(call(e, 'corner_offsets')));
  const tc = Number(call(e, 'tc') ?? Math.cos(2 * Math.atan(params.c)));
  let which = 0;
  const sel = el('select', { class: 'teach-boundary-pick' });
  gs.forEach((g, j) =>
    sel.append(el('option', { attrs: { value: String(j) }, text: `Boundary ${j + 1} (${g.length} points)` })),
  );
  sel.addEventListener('change', () => {
    which = Number(sel.value) || 0;
    plot();
  });
  const plot = () => {
    const g = gs[which] ?? [];
    const n = Math.max(g.length, 1);
    const X = (/** @type {number} */ i) => 20 + (i / n) * (W - 26);
    const Y = (/** @type {number} */ v) => 10 + ((1 - v) / 2) * (H - 30);
    c.fillStyle = '#fff';
    c.fillRect(0, 0, W, H);
    c.strokeStyle = '#e5e7eb';
    c.lineWidth = 1;
    for (const v of [-1, 0, 1]) {
      c.beginPath();
      c.moveTo(20, Y(v));
      c.lineTo(W - 6, Y(v));
      c.stroke();
    }
    c.fillStyle = '#6b7280';
    c.font = '10px system-ui, sans-serif';
    c.fillText('1', 4, Y(1) + 4);
    c.fillText('0', 4, Y(0) + 4);
    c.fillText('−1', 2, Y(-1) + 4);
    c.fillText('i along the boundary →', W - 120, H - 4);
    // Suppression radius: ±r around each kept corner.
    c.fillStyle = 'rgba(31,111,235,0.12)';
    for (const i of corners[which] ?? []) c.fillRect(X(i - params.r), 10, X(i + params.r) - X(i - params.r), H - 30);
    c.strokeStyle = '#111827';
    c.lineWidth = 1.2;
    c.beginPath();
    g.forEach((v, i) => (i === 0 ? c.moveTo(X(i), Y(v)) : c.lineTo(X(i), Y(v))));
    c.stroke();
    c.strokeStyle = '#dc2626';
    c.setLineDash([6, 4]);
    c.beginPath();
    c.moveTo(20, Y(tc));
    c.lineTo(W - 6, Y(tc));
    c.stroke();
    c.setLineDash([]);
    c.fillStyle = '#dc2626';
    c.fillText(`Tc = ${tc.toFixed(3)}`, 24, Y(tc) - 3);
    c.fillStyle = '#d97706';
    for (const i of cands[which] ?? []) c.fillRect(X(i) - 1.5, Y(g[i] ?? 0) - 1.5, 3, 3);
    c.strokeStyle = '#1f6feb';
    c.lineWidth = 2;
    for (const i of corners[which] ?? []) {
      c.beginPath();
      c.arc(X(i), Y(g[i] ?? 0), 5, 0, Math.PI * 2);
      c.stroke();
    }
    note.textContent = `Boundary ${which + 1}: ${(cands[which] ?? []).length} candidates above Tc, ${(corners[which] ?? []).length} turning points kept (k = ${params.k}, C = ${fmt(Math.tan(Math.acos(Math.max(-1, Math.min(1, tc))) / 2))}, r = ${params.r}; the shaded bands are ±r).`;
  };
  const note = el('p', { class: 'teach-small' });
  extra.append(el('label', { class: 'teach-select' }, ['Boundary ', sel]), note);
  plot();
  return true;
}

/** Boundaries with the kept turning points as circles. @param {CanvasRenderingContext2D} c @param {Engine} e */
function turningPoints(c, e) {
  const w = Number(call(e, 'image_width') ?? 0);
  const h = Number(call(e, 'image_height') ?? 0);
  const polys = polygons(nums(call(e, 'boundary_points')), nums(call(e, 'boundary_offsets')));
  const tps = polygons(nums(call(e, 'turning_points')), nums(call(e, 'turning_point_offsets')));
  if (!w || !h || tps.length === 0) return false;
  const fit = fitBox(w, h);
  c.fillStyle = '#9ca3af';
  for (const poly of polys)
    for (const p of poly) {
      const [x, y] = fit(p[0], p[1]);
      c.fillRect(x - 0.5, y - 0.5, 1, 1);
    }
  tps.forEach((poly, j) => {
    c.strokeStyle = hue(j);
    c.lineWidth = 1.5;
    c.beginPath();
    poly.forEach((p, i) => {
      const [x, y] = fit(p[0], p[1]);
      if (i === 0) c.moveTo(x, y);
      else c.lineTo(x, y);
    });
    c.closePath();
    c.stroke();
    for (const p of poly) {
      const [x, y] = fit(p[0], p[1]);
      c.beginPath();
      c.arc(x, y, 4, 0, Math.PI * 2);
      c.stroke();
    }
  });
  return true;
}

/** The map's bounding box for plan views. @param {PlanView} p @param {Scene|null} scene */
function planFit(p, scene) {
  let w = Number(scene?.width) || 0;
  let h = Number(scene?.height) || 0;
  let x0 = 0;
  let y0 = 0;
  if (!(w > 0 && h > 0)) {
    // A loop, not Math.min(...xs): a large scene's points overflow the call stack.
    let [x1, y1] = [-Infinity, -Infinity];
    [x0, y0] = [Infinity, Infinity];
    for (const list of [p.nodes, p.obstacles.flat()])
      for (const q of list) {
        x0 = Math.min(x0, q[0]);
        y0 = Math.min(y0, q[1]);
        x1 = Math.max(x1, q[0]);
        y1 = Math.max(y1, q[1]);
      }
    w = x1 - x0 || 1;
    h = y1 - y0 || 1;
  }
  return fitBox(w, h, x0, y0);
}

/**
 * @param {CanvasRenderingContext2D} c @param {(x: number, y: number) => Pt} fit @param {Pt[]} poly
 * @param {string} fill @param {string} stroke
 */
function fillPoly(c, fit, poly, fill, stroke) {
  c.beginPath();
  poly.forEach((p, i) => {
    const [x, y] = fit(p[0], p[1]);
    if (i === 0) c.moveTo(x, y);
    else c.lineTo(x, y);
  });
  c.closePath();
  c.fillStyle = fill;
  c.fill();
  c.strokeStyle = stroke;
  c.lineWidth = 1.2;
  c.stroke();
}

/** Scene obstacles as point lists. @param {Scene|null} scene @returns {Pt[][]} */
function sceneObstacles(scene) {
  if (!Array.isArray(scene?.obstacles)) return [];
  return scene.obstacles
    .filter(Array.isArray)
    .map((/** @type {any[]} */ o) =>
      o.filter((q) => Array.isArray(q) && q.length >= 2).map((q) => /** @type {Pt} */ ([Number(q[0]), Number(q[1])])),
    );
}

/**
 * @param {CanvasRenderingContext2D} c @param {HTMLElement} extra @param {PlanView} p
 * @param {{scene: () => any, limits: (vehicle: any) => [number, number] | null}} shared
 */
function band(c, extra, p, shared) {
  const scene = shared.scene();
  const fit = planFit(p, scene);
  for (const poly of p.obstacles) fillPoly(c, fit, poly, 'rgba(217,119,6,0.25)', '#d97706');
  for (const poly of sceneObstacles(scene)) fillPoly(c, fit, poly, '#374151', '#111827');
  const margin = p.margin;
  const rmin = p.rMinPx;
  const v = scene?.vehicle;
  const lim = v ? shared.limits(v) : null;
  const lines = [];
  if (lim) lines.push(`This vehicle: R_min = ${fmt(lim[0])} m, L_min = ${fmt(lim[1])} m.`);
  else
    lines.push(
      'No vehicle is set for this map; the paper’s example car (r = 1.5 m, 2b = 0.75 m, φmax = 25°) has R_min = 1.5·cot 25° − 0.75 ≈ 2.47 m.',
    );
  if (typeof margin === 'number')
    lines.push(
      `Band width used here: ${lengthText(scene, margin)}${typeof rmin === 'number' && rmin > 0 ? `, R_min = ${lengthText(scene, rmin)}` : ''}.`,
    );
  for (const t of lines) extra.append(el('p', { class: 'teach-small', text: t }));
  vehicleFigure(extra, v ?? { wheelbase_m: 1.5, tread_m: 0.75, max_steer_deg: 25, length_m: 2, width_m: 1 }, lim);
  return p.obstacles.length > 0 || sceneObstacles(scene).length > 0;
}

/**
 * The vehicle seen from above turning at full lock: the front wheels' axes meet the rear
 * axle's at the instantaneous centre of rotation (ICR); R_min is drawn from it.
 * @param {HTMLElement} extra @param {Vehicle} v @param {[number, number] | null} lim
 */
function vehicleFigure(extra, v, lim) {
  const r = Number(v.wheelbase_m) || 1.5;
  const tread = Number(v.tread_m) || 0.75;
  const b = tread / 2;
  const phi = ((Number(v.max_steer_deg) || 25) * Math.PI) / 180;
  const len = Number(v.length_m) || r * 1.4;
  const wid = Number(v.width_m) || tread * 1.3;
  const icr = r / Math.tan(phi); // rear-axle centre to ICR
  const rmin = lim ? lim[0] : icr - tread;
  const cw = W;
  const ch = 170;
  const cv = el('canvas', {
    class: 'teach-histogram',
    attrs: {
      width: String(cw),
      height: String(ch),
      role: 'img',
      'aria-label': 'The vehicle turning at full lock, with its turning centre and R_min',
    },
  });
  const g = cv.getContext('2d');
  if (!g) return;
  const x0 = -len / 2 + r / 2 - 0.2;
  const x1 = Math.max(r + len / 2, rmin) + 0.2;
  const y0 = -wid / 2 - 0.3;
  const y1 = icr + 0.4;
  const s = Math.min((cw - 20) / (x1 - x0), (ch - 20) / (y1 - y0));
  const X = (/** @type {number} */ x) => 10 + (x - x0) * s;
  const Y = (/** @type {number} */ y) => 10 + (y - y0) * s;
  g.fillStyle = '#fff';
  g.fillRect(0, 0, cw, ch);
  g.strokeStyle = '#374151';
  g.lineWidth = 1.5;
  g.strokeRect(X(r / 2 - len / 2), Y(-wid / 2), len * s, wid * s);
  /** @param {number} cx @param {number} cy @param {number} ang */
  const wheel = (cx, cy, ang) => {
    const dx = Math.cos(ang) * 0.25;
    const dy = Math.sin(ang) * 0.25;
    g.lineWidth = 4;
    g.strokeStyle = '#111827';
    g.beginPath();
    g.moveTo(X(cx - dx), Y(cy - dy));
    g.lineTo(X(cx + dx), Y(cy + dy));
    g.stroke();
  };
  // Rear wheels straight; front wheels at their Ackermann angles (turning towards +y).
  wheel(0, -b, 0);
  wheel(0, b, 0);
  const inner = Math.atan2(r, icr - b);
  const outer = Math.atan2(r, icr + b);
  wheel(r, b, inner);
  wheel(r, -b, outer);
  // Axes to the ICR.
  g.setLineDash([4, 4]);
  g.lineWidth = 1;
  g.strokeStyle = '#6b7280';
  for (const [wx, wy] of [
    [0, -b],
    [r, b],
    [r, -b],
  ]) {
    g.beginPath();
    g.moveTo(X(wx), Y(wy));
    g.lineTo(X(0), Y(icr));
    g.stroke();
  }
  g.setLineDash([]);
  g.fillStyle = '#dc2626';
  g.beginPath();
  g.arc(X(0), Y(icr), 3.5, 0, Math.PI * 2);
  g.fill();
  g.font = '11px system-ui, sans-serif';
  g.fillText('ICR', X(0) + 6, Y(icr) + 4);
  // R_min as an arc about the ICR.
  g.strokeStyle = '#d97706';
  g.lineWidth = 2;
  g.beginPath();
  g.arc(X(0), Y(icr), Math.max(rmin, 0) * s, -Math.PI / 2 - 0.2, -Math.PI / 2 + 0.9);
  g.stroke();
  g.fillStyle = '#d97706';
  g.fillText(`R_min ${rmin.toFixed(2)} m`, X(Math.min(rmin, x1 - 1.2)) - 10, Y(icr - rmin * 0.75));
  g.fillStyle = '#374151';
  g.fillText(`r = ${r} m`, X(r / 2) - 16, Y(-wid / 2) - 4);
  g.fillText(`φmax = ${Number(v.max_steer_deg) || 25}°`, X(r) + 8, Y(b) + 14);
  extra.append(cv);
}

/** @param {CanvasRenderingContext2D} c @param {HTMLElement} extra @param {PlanView} p */
function graph(c, extra, p) {
  if (p.nodes.length < 2) return false;
  const fit = planFit(p, null);
  for (const poly of p.obstacles) fillPoly(c, fit, poly, 'rgba(55,65,81,0.35)', '#374151');
  const forb = p.nodes.length <= 200 ? (p.forbidden ?? []).flat() : [];
  c.strokeStyle = 'rgba(220,38,38,0.6)';
  c.setLineDash([3, 3]);
  c.lineWidth = 0.8;
  for (let i = 0; i + 1 < forb.length; i += 2) seg(c, fit, p.nodes[forb[i]], p.nodes[forb[i + 1]]);
  c.setLineDash([]);
  c.strokeStyle = 'rgba(15,157,138,0.8)';
  c.lineWidth = 1;
  for (const [a, b] of p.visible) seg(c, fit, p.nodes[a], p.nodes[b]);
  c.fillStyle = '#111827';
  for (const q of p.nodes) {
    const [x, y] = fit(q[0], q[1]);
    c.fillRect(x - 2, y - 2, 4, 4);
  }
  const k = p.nodes.length;
  const pairsAll = (k * (k - 1)) / 2;
  const nForb = forb.length / 2;
  const lines = [`${k} nodes, ${pairsAll} pairs: ${p.visible.length} joined in the graph (thin lines)`];
  if (!p.full) lines[0] = p.note ?? `${k} nodes: the whole graph is not drawn`;
  else if (k <= 200) {
    lines.push(`${nForb} forbidden (red dashed)`);
    const unused = pairsAll - p.visible.length - nForb;
    if (unused > 0)
      lines.push(
        `${unused} clear but left out, because a path along them would have to turn back into an obstacle at a corner, so no shortest path uses them`,
      );
  }
  extra.append(el('p', { class: 'teach-small', text: lines.join('; ') + '.' }));
  return true;
}

/** @param {CanvasRenderingContext2D} c @param {HTMLElement} extra @param {PlanView} p @param {Scene|null} scene */
function pathView(c, extra, p, scene) {
  if (p.nodes.length < 2) return false;
  const fit = planFit(p, null);
  for (const poly of p.obstacles) fillPoly(c, fit, poly, 'rgba(55,65,81,0.35)', '#374151');
  c.strokeStyle = '#16a34a';
  c.lineWidth = 3;
  for (let i = 0; i + 1 < p.path.length; i++) seg(c, fit, p.nodes[p.path[i]], p.nodes[p.path[i + 1]]);
  c.fillStyle = '#111827';
  c.font = '11px system-ui, sans-serif';
  for (const i of p.path) {
    const q = p.nodes[i];
    if (!q) continue;
    const [x, y] = fit(q[0], q[1]);
    c.fillRect(x - 2, y - 2, 4, 4);
    c.fillText(`D${i + 1}`, x + 4, y - 4);
  }
  extra.append(
    el('p', {
      class: 'teach-small',
      text: p.path.length
        ? `Path ${p.path.map((i) => `D${i + 1}`).join(' → ')}, length ${lengthText(scene, p.length ?? NaN)}.`
        : 'There is no path on this map.',
    }),
  );
  return true;
}

/** @param {CanvasRenderingContext2D} c @param {(x: number, y: number) => Pt} fit @param {Pt|undefined} a @param {Pt|undefined} b */
function seg(c, fit, a, b) {
  if (!a || !b) return;
  const [x0, y0] = fit(a[0], a[1]);
  const [x1, y1] = fit(b[0], b[1]);
  c.beginPath();
  c.moveTo(x0, y0);
  c.lineTo(x1, y1);
  c.stroke();
}

/**
 * The pipeline's answer on this map: obstacles, nodes, the path.
 * @param {PlanView|null} plan @param {Scene|null} scene
 */
function pipelineAnswer(plan, scene) {
  if (!plan || plan.nodes.length < 2) return '';
  const path =
    plan.length === null
      ? 'no path from the start to the goal'
      : `the path ${plan.path.map(dname).join(' → ')}, ${lengthText(scene, plan.length)}`;
  return `The answer on this map: ${plan.obstacles.length} obstacles with their bands → ${plan.nodes.length} nodes → ${path}.`;
}
