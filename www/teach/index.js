// @ts-check
// The teaching panel: step through the search, ask why a segment is forbidden, compare
// the paper's forbidden-path test with the exact one, walk through every stage, and
// present it all full screen. Every answer is the engine's; this only draws and narrates.
// The app wires it with one call:
//
//   mountTeaching(container, { engine, getScene, compare, teach, onPlanned, requestRedraw, setOverlay, canvasEl, toWorld })
//
// The app plans in its worker, and so does everything this panel plans: the comparison of
// the two segment tests (`compare`) and the lesson on the map (`teach`: the step-through's
// plan and trace, why a segment is forbidden, what a node sees, the plan stage views),
// asked question by question (model.js `lessonSource`), on a map of any size; choosing a
// search here never changes the app's map or plan. The page's engine (the app's EngineApi)
// plans nothing for the panel: the vision stage views detect on it a picture of the map,
// at most 1024 × 1024 pixels (or the app's own picture), through a view of their own.
import { el, button } from './dom.js';
import { call, nums, unlessPanic } from './wasm.js';
import { lessonSource, sceneObject } from './model.js';
import { lengthText, unitOf } from '../units.js';
import { beginLabels } from './draw.js';
import { createPresenter, presentKeyRows } from './present.js';
import { createStepper, STEP_ACTIONS } from './stepper.js';
import { createForbidden, createCallout } from './forbidden.js';
import { createCompare } from './compare.js';
import { createStages } from './stages.js';
import { detectionLimits } from '../engine.js';

/** @typedef {import('./draw.js').View} View */
/** @typedef {import('./wasm.js').Engine} Engine */
/** @typedef {import('../types.js').Scene} Scene */
/**
 * @typedef {{
 *   engine: import('../engine.js').EngineApi,
 *   getScene: () => string | Scene | null,
 *   compare?: () => Promise<import('../types.gen.js').Comparison|null>,
 *   teach?: import('./model.js').Ask,
 *   onPlanned: (cb: () => void) => void,
 *   requestRedraw: () => void,
 *   setOverlay: (draw: (g: CanvasRenderingContext2D, view: View) => void) => void,
 *   canvasEl: HTMLCanvasElement,
 *   toWorld: (clientX: number, clientY: number) => [number, number],
 *   getImageData?: () => ImageData | null,
 *   onNewMap?: (cb: () => void) => void,
 *   keySheet?: (mode: string, title: string, rows: {keys: string, what: string}[]) => void,
 *   showKeys?: () => void,
 *   detectParams?: () => {k?: number, c?: number, r?: number} | null,
 * }} TeachContext
 */

const REFRESH_MS = 120; // ask the worker again this long after the last edit

const INTRO =
  'How turnpath finds the path, in four ideas. (1) The obstacles are found in the picture and each one ' +
  'is reduced to a polygon through its corners, the turning points. (2) Every polygon gets a safety band ' +
  'as wide as the vehicle needs to turn around it. (3) The shortest way around convex obstacles only ever ' +
  'bends at their corners, so the corners, the start D1 and the goal Dk are the nodes of a network; two ' +
  'nodes are joined when the straight line between them stays clear (otherwise it is a forbidden path). ' +
  '(4) A shortest-path search over that network labels each node with its best cost and where it came ' +
  'from; reading those labels back from the goal gives the path. Open a section below to see each idea on this map.';

/**
 * Build the panel into `container` and hook it to the app.
 * @param {HTMLElement} container
 * @param {TeachContext} ctx
 */
export function mountTeaching(container, ctx) {
  const scene = () => sceneObject(ctx.getScene);
  const lessons = lessonSource(ctx.teach);
  /** @type {{vision: Engine|null}} */
  const engines = { vision: null };
  let ready = false;
  const vision = visionSource(ctx, engines, scene, () => ready);
  /** @type {View|null} */
  let lastView = null;

  // The section used last owns the map's overlay (see `active`).
  const used = usageOrder();
  /** @param {() => {details: HTMLDetailsElement}} sec */
  const bring = (sec) => () => used.use(sec());
  const { stepper, forbidden, compare, stages } = createParts(ctx, {
    lessons,
    scene,
    view: () => lastView,
    vision,
    focus: {
      step: bring(() => stepSec),
      why: bring(() => whySec),
      compare: bring(() => compareSec),
    },
  });

  const { sections, root } = panel(stepper, forbidden, compare, stages);
  container.append(root);
  const [stepSec, whySec, compareSec, explainSec] = sections;
  // The host may fold the whole panel (the app's "Learn" card is a <details>).
  const host = container.closest('details');
  const shown = () => (!host || host.open) && (typeof root.checkVisibility !== 'function' || root.checkVisibility());
  /** A section is live when open and actually shown. @param {{details: HTMLDetailsElement}} sec */
  const live = (sec) => sec.details.open && shown();

  // The vision views' engine view is made once the wasm module is ready.
  const boot = Promise.resolve().then(() => {
    engines.vision = ctx.engine.view();
    ready = true;
    refreshOpen();
  });

  /** @type {number|null} */
  let timer = null;
  function refreshOpen() {
    timer = null;
    if (!ready) return;
    if (stepLive()) stepper.refresh();
    if (live(whySec)) void forbidden.update();
    if (live(compareSec)) compare.refresh();
    if (live(explainSec)) stages.refresh();
  }

  hostHooks(ctx, { stepper, forbidden, compare });

  ctx.onPlanned(() => {
    // Answers on their way are for the map before; the sections ask again once the edits
    // settle (a lesson per drag frame would hold up the worker's plans).
    lessons.changed();
    vision.replanned();
    stepper.invalidate();
    compare.invalidate();
    if (timer !== null) clearTimeout(timer);
    timer = window.setTimeout(refreshOpen, REFRESH_MS);
  });

  // One overlay at a time, so the sections' drawings never collide: the section opened or
  // used last draws (the step-through while presenting).
  for (const s of sections) {
    s.details.addEventListener('toggle', () => {
      used.toggled(s);
      if (s === whySec) {
        if (s.details.open) void forbidden.update();
        else forbidden.clear();
      }
      if (s === stepSec && !s.details.open) stepper.stop();
      if (s.details.open) refreshOpen();
      ctx.requestRedraw();
    });
  }

  // When the host panel opens, catch up; either way redraw so the overlay follows it.
  const onHostToggle = () => {
    if (host?.open) refreshOpen();
    else forbidden.hideCallout();
    ctx.requestRedraw();
  };
  host?.addEventListener('toggle', onHostToggle);

  // Hover / tap explanations only while that section is open, and never capture the
  // pointer: the app's dragging works as before.
  const unwatch = watchPointer(ctx, () => live(whySec), forbidden);

  /** The section whose overlay is on the map, or null. */
  const active = () => {
    if (presenter.on()) return stepSec;
    if (!shown()) return null;
    return used.last(explainSec);
  };
  const stepLive = () => presenter.on() || live(stepSec);

  const overlay = mapOverlay(
    () => {
      const a = active();
      return a === compareSec ? compare : a === stepSec ? stepper : a === whySec ? forbidden : null;
    },
    { hidesPath: () => stepLive() && stepper.hidesPath(), planOfApp: lessons.last, seen: (v) => (lastView = v) },
  );
  ctx.setOverlay(overlay);

  const presenter = createPresenter({
    stepper,
    stepSection: stepSec.details,
    stages,
    redraw: ctx.requestRedraw,
    refresh: () => refreshOpen(),
    showKeys: ctx.showKeys,
  });
  presentButtons(presenter, stepper.element);

  return {
    root,
    ready: boot,
    stepper,
    forbidden,
    compare,
    stages,
    presenter,
    destroy() {
      presenter.stop();
      unwatch();
      host?.removeEventListener('toggle', onHostToggle);
      stepper.stop();
      root.remove();
    },
  };
}

/**
 * What the host tells the panel and the panel tells the host: a new map (an example, a
 * file, a picture) starts the teaching afresh, no step tag, explanation or search of the
 * last map left on it; the key sheet lists the step-through's keys in the panel and every
 * key while presenting.
 * @param {TeachContext} ctx
 * @param {{stepper: {forget: () => void}, forbidden: {clear: () => void}, compare: {invalidate: () => void}}} parts
 */
function hostHooks(ctx, parts) {
  ctx.onNewMap?.(() => {
    parts.stepper.forget();
    parts.forbidden.clear();
    parts.compare.invalidate();
    ctx.requestRedraw();
  });
  const rows = STEP_ACTIONS.map((a) => ({ keys: a.label, what: a.what }));
  ctx.keySheet?.('learn', 'Learn: in the step-through', rows);
  ctx.keySheet?.('present', 'Presenting', presentKeyRows());
}

/**
 * The four sections' parts, each reading the app and the worker's lesson through `on`.
 * @param {TeachContext} ctx
 * @param {{lessons: ReturnType<typeof lessonSource>, scene: () => Scene|null, view: () => View|null,
 *   vision: ReturnType<typeof visionSource>,
 *   focus: {step: () => void, why: () => void, compare: () => void}}} on
 */
function createParts(ctx, on) {
  const { lessons, scene, vision, focus } = on;
  const unit = () => unitOf(scene());
  // Lengths in the scene's own unit (cells, metres), formatted by the engine (units.js).
  const length = (/** @type {number} */ px) => lengthText(scene(), px);
  const stepper = createStepper({
    lesson: (search) => lessons.plan(search),
    scene,
    redraw: ctx.requestRedraw,
    unit,
    length,
    focus: focus.step,
  });
  const forbidden = createForbidden({
    // Any search's lesson: the segments and what a node sees do not depend on it.
    plan: () => (lessons.last() ? Promise.resolve(lessons.last()) : lessons.plan('')),
    explain: lessons.explain,
    sight: lessons.sight,
    redraw: ctx.requestRedraw,
    view: on.view,
    unit,
    length,
    focus: focus.why,
    callout: createCallout(ctx.canvasEl),
  });
  const compare = createCompare({
    comparison: () => ctx.compare?.() ?? Promise.resolve(null),
    redraw: ctx.requestRedraw,
    unit,
    length,
    focus: focus.compare,
  });
  // The plan views draw the lesson's plan; the first view of a map asks for it and redraws.
  const stagePlan = () => {
    const p = lessons.last();
    if (!p) void lessons.plan('').then((v) => v && stages.refresh());
    return p;
  };
  const stages = createStages({
    vision: () => vision.engine(),
    visionNote: () => vision.note(),
    plan: stagePlan,
    scene,
    limits: (v) => vehicleLimits(ctx.engine, v),
    // The app's detection settings; the engine's defaults where it sets none.
    detectParams: () => {
      const d = detectionLimits();
      return { k: d.k.default, c: d.c.default, r: d.radius.default, ...(ctx.detectParams?.() ?? {}) };
    },
  });
  return { stepper, forbidden, compare, stages };
}

/**
 * The engine holding a detection for the vision stage views: the vision view of the page's
 * engine, which detects the app's picture or, for a drawn map, a picture of it (re-detected
 * at most once per re-plan). `note()` says where the views' picture came from (null: the
 * user's own).
 * @param {TeachContext} ctx @param {{vision: Engine|null}} engines
 * @param {() => Scene|null} scene @param {() => boolean} ready whether the views exist
 */
function visionSource(ctx, engines, scene, ready) {
  /** Which plan the vision engine last detected for. */
  let visionFor = -1;
  let planGen = 0;
  /** @type {string|null} */
  let visionNote = null;
  function engine() {
    if (!ready() || !engines.vision) return null;
    if (visionFor === planGen) return visionNote === 'none' ? null : engines.vision;
    visionFor = planGen;
    const photo = ctx.getImageData?.() ?? null;
    const img = photo ?? renderScene(scene());
    const p = ctx.detectParams?.() ?? {};
    // Only what the app sets; the engine's defaults otherwise.
    /** @type {Record<string, number>} */
    const options = {};
    if (typeof p.k === 'number') options.k = p.k;
    if (typeof p.c === 'number') options.c = p.c;
    if (typeof p.r === 'number') options.radius = p.r;
    if (!img || !detectInto(engines.vision, img, options)) {
      visionNote = 'none';
      return null;
    }
    visionNote = photo
      ? null
      : 'This map was drawn, not photographed: these views show what the vision stages make of a picture of it.';
    return engines.vision;
  }
  return {
    engine,
    note: () => (visionNote === 'none' ? null : visionNote),
    /** The app re-planned: the next view re-detects. */
    replanned: () => {
      planGen++;
    },
  };
}

/**
 * R_min and L_min in metres, from the app's engine wrapper.
 * @param {TeachContext['engine']} w the app's engine wrapper
 * @param {import('../types.js').Vehicle} v @returns {[number, number] | null}
 */
function vehicleLimits(w, v) {
  if (!v || !w || !('vehicleLimits' in w)) return null;
  try {
    const r = nums(w.vehicleLimits(v));
    return r.length >= 2 && r.every(Number.isFinite) ? [r[0], r[1]] : null;
  } catch (e) {
    unlessPanic(e);
    return null;
  }
}

/**
 * Label boxes the teaching tags keep clear of: the S and G markers and the app's own node
 * labels (drawn right-above each node).
 * @param {import('./model.js').PlanView|null} p the app's plan @param {View} view
 */
function reservedLabels(p, view) {
  /** @type {number[][]} */
  const out = [];
  if (!p) return out;
  const k = p.nodes.length;
  p.nodes.forEach((q, i) => {
    const [x, y] = view.toScreen(q[0], q[1]);
    if (i === 0 || i === k - 1) out.push([x - 13, y - 13, x + 13, y + 13]);
    if (k <= 600) out.push([x + 4, y - 15, x + 8 + 7 * String(i + 1).length + 7, y - 2]);
  });
  return out;
}

/**
 * The map's teaching overlay: the section drawing now (`drawing`: the one used last, the
 * step-through while presenting) draws; only those three draw.
 * @param {() => ({draw: (g: CanvasRenderingContext2D, v: View) => void, legend?: () => import('../render.js').LegendEntry[],
 *   keepClear?: (l: import('../labels.js').Labels, v: View) => void} | null)} drawing
 * @param {{hidesPath: () => boolean, planOfApp: () => import('./model.js').PlanView|null, seen: (v: View) => void}} on
 */
function mapOverlay(drawing, on) {
  /** @param {CanvasRenderingContext2D} g @param {View} view */
  const overlay = (g, view) => {
    on.seen(view);
    const part = drawing();
    if (!part) return;
    beginLabels(reservedLabels(on.planOfApp(), view), frameBounds(g, view));
    part.draw(g, view);
  };
  // The app leaves its path out while the step-through hides it (render.js asks).
  overlay.hidesPath = on.hidesPath;
  // A slide's legend: what the drawn section's lines are, with their lengths.
  overlay.legend = () => drawing()?.legend?.() ?? [];
  /** @param {import('../labels.js').Labels} labels @param {View} view */
  overlay.keepClear = (labels, view) => drawing()?.keepClear?.(labels, view);
  return overlay;
}

/**
 * The screen box tags stay inside: the host's view size (the app's View), else its canvas.
 * @param {CanvasRenderingContext2D} g @param {View & {width?: number, height?: number}} view
 */
function frameBounds(g, view) {
  const w = view.width ?? g.canvas?.width ?? 1e9;
  const h = view.height ?? g.canvas?.height ?? 1e9;
  return [0, 0, w, h];
}

/** The sections in the order they were last opened or used. */
function usageOrder() {
  /** @typedef {{details: HTMLDetailsElement}} Section */
  /** @type {Section[]} */
  let order = [];
  return {
    /** Section `s` was used: it goes last. @param {Section} s */
    use(s) {
      if (order[order.length - 1] !== s) order = [...order.filter((o) => o !== s), s];
    },
    /** Section `s` opened (it goes last) or closed (it leaves). @param {Section} s */
    toggled(s) {
      order = order.filter((o) => o !== s);
      if (s.details.open) order.push(s);
    },
    /** The open section used last, other than `skip`, or null. @param {Section} skip */
    last(skip) {
      const open = order.filter((o) => o.details.open && o !== skip);
      return open.length ? open[open.length - 1] : null;
    },
  };
}

/**
 * The panel: its title, the four ideas in a paragraph, and a collapsible section for each part.
 * @param {{element: HTMLElement}} stepper @param {{element: HTMLElement}} forbidden
 * @param {{element: HTMLElement}} compare @param {{element: HTMLElement}} stages
 */
function panel(stepper, forbidden, compare, stages) {
  const sections = [
    section('teach-step', 'Step through the search', stepper.element),
    section('teach-why', 'Why is this path forbidden?', forbidden.element),
    section('teach-compare', 'Paper vs exact', compare.element),
    section('teach-explain', 'Explain each stage', stages.element),
  ];
  const root = el('section', { class: 'teach', attrs: { 'aria-label': 'Learn the method' } }, [
    el('h2', { class: 'teach-title', text: 'Learn the method' }),
    el('p', { class: 'teach-note', text: INTRO }),
    ...sections.map((s) => s.details),
  ]);
  return { sections, root };
}

/**
 * Presenting starts from the top bar (index.html's #present) or from the step-through.
 * @param {{toggle: () => void, start: () => void}} presenter @param {HTMLElement} stepperElement
 */
function presentButtons(presenter, stepperElement) {
  const presentBtn = document.getElementById('present');
  if (presentBtn) {
    presentBtn.hidden = false;
    presentBtn.addEventListener('click', () => presenter.toggle());
  }
  const start = button('Present full screen', () => presenter.start(), 'teach-present-start');
  // After the section's answer, which comes first.
  const answer = stepperElement.querySelector('.teach-answer');
  if (answer) answer.after(start);
  else stepperElement.prepend(start);
}

/**
 * Explain what the pointer is on while `live()`: hover with a mouse, tap on a touch
 * screen; never while dragging (the app is editing) and never capturing the pointer.
 * Returns the function that stops watching.
 * @param {TeachContext} ctx @param {() => boolean} live
 * @param {{pointAt: (w: [number, number]) => void}} forbidden
 */
function watchPointer(ctx, live, forbidden) {
  /** @param {PointerEvent} e */
  const onPointer = (e) => {
    if (!live()) return;
    if (e.type === 'pointermove' && e.pointerType === 'touch') return;
    if (e.buttons && e.type === 'pointermove') return;
    forbidden.pointAt(ctx.toWorld(e.clientX, e.clientY));
  };
  ctx.canvasEl.addEventListener('pointermove', onPointer);
  ctx.canvasEl.addEventListener('pointerdown', onPointer);
  return () => {
    ctx.canvasEl.removeEventListener('pointermove', onPointer);
    ctx.canvasEl.removeEventListener('pointerdown', onPointer);
  };
}

/**
 * A collapsible section.
 * @param {string} id
 * @param {string} title
 * @param {HTMLElement} body
 */
function section(id, title, body) {
  const details = el('details', { class: 'teach-section', attrs: { id } }, [el('summary', { text: title }), body]);
  return { details };
}

/**
 * A picture of a hand-drawn map (dark obstacles on white), for the vision walkthrough.
 * @param {Scene|null} scene
 * @returns {ImageData|null}
 */
function renderScene(scene) {
  if (!scene || !Array.isArray(scene.obstacles) || scene.obstacles.length === 0) return null;
  const pts = scene.obstacles.flat().filter((/** @type {any} */ q) => Array.isArray(q));
  const maxX = Math.max(Number(scene.width) || 0, ...pts.map((/** @type {any[]} */ q) => Number(q[0]) || 0));
  const maxY = Math.max(Number(scene.height) || 0, ...pts.map((/** @type {any[]} */ q) => Number(q[1]) || 0));
  // Small maps (the paper's 25×25 units) are drawn larger so the pixel stages have room.
  const s = Math.max(1, Math.min(8, 320 / Math.max(maxX, maxY, 1)));
  const w = Math.min(1024, Math.max(16, Math.ceil(maxX * s) + 8));
  const h = Math.min(1024, Math.max(16, Math.ceil(maxY * s) + 8));
  const c = document.createElement('canvas');
  c.width = w;
  c.height = h;
  const g = c.getContext('2d');
  if (!g) return null;
  g.fillStyle = '#fff';
  g.fillRect(0, 0, w, h);
  g.fillStyle = '#000';
  for (const o of scene.obstacles) {
    if (!Array.isArray(o) || o.length < 3) continue;
    g.beginPath();
    o.forEach((/** @type {any[]} */ q, /** @type {number} */ i) =>
      i === 0 ? g.moveTo(q[0] * s + 4, q[1] * s + 4) : g.lineTo(q[0] * s + 4, q[1] * s + 4),
    );
    g.closePath();
    g.fill();
  }
  return g.getImageData(0, 0, w, h);
}

/**
 * Run the engine's detection on RGBA pixels; true when it holds a detection afterwards.
 * @param {Engine} engine
 * @param {ImageData} img
 * @param {Record<string, number>} options
 */
function detectInto(engine, img, options) {
  const bytes = new Uint8Array(img.data.buffer, img.data.byteOffset, img.data.byteLength);
  try {
    engine.detect(bytes, img.width, img.height, JSON.stringify(options));
    return Number(call(engine, 'image_width') ?? 0) > 0;
  } catch (e) {
    unlessPanic(e);
    return false;
  }
}
