// @ts-check
// The app's worker, in two roles (one instance each, so a plan never waits for a
// detection): vision decodes images (createImageBitmap → OffscreenCanvas → getImageData),
// downscales anything over 4096×4096, runs the engine's detection stages and posts every
// stage's arrays back with their buffers transferred; planning holds an Engine whose
// visibility cache the live drag reuses, plans each map it is sent (flat arrays, its
// settings only when they change, its ends alone while only they move) and posts the plan's arrays back (planner.js on the
// page's side); it also plans the Learn panel's Paper vs exact on the map it holds, and
// keeps a lesson on that map (teach::lesson) whose questions the panel asks one by one;
// once it has planned its first map it warms its engine up on a map of its own, so that
// the first map file opened runs compiled code (`startWarmUp`).
import { loadEngine, messageOf, errorOf, panicOf, debugPanic, EngineApi, newEngine } from './engine.js';
import { phase } from './phases.js';

const MAX_SIDE = 4096;
const BIG = 2_000_000; // pixels over which the page shows progress

/** @type {Promise<import('./engine.js').EngineApi>} */
const enginePromise = loadEngine();
/** The pixels of the last image read, for re-detection; `source` is the page's id for it. @type {{rgba:Uint8Array, width:number, height:number, source:number}|null} */
let last = null;

/**
 * The Learn panel's lesson on the map the planning engine holds (made at the first question
 * about a map, dropped when the next map arrives) and its plan as the page draws it.
 * @type {{search: string, lesson: import('../pkg/turnpath.js').Lesson, view: import('./types.gen.js').LessonView}|null}
 */
let lesson = null;

function dropLesson() {
  lesson?.lesson.free();
  lesson = null;
}

/** @param {number} id @param {string} text @param {number} fraction */
function progress(id, text, fraction) {
  self.postMessage({ id, type: 'progress', text, fraction });
}

/** @param {Blob} blob @param {number} id */
async function decode(blob, id) {
  let bitmap;
  try {
    // As the CLI reads pictures: no colour-profile conversion, EXIF orientation applied.
    bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', imageOrientation: 'from-image' });
  } catch {
    throw new Error('That file is not an image this browser can read (try PNG, JPEG, WebP, GIF or BMP).');
  }
  let w = bitmap.width,
    h = bitmap.height;
  if (!w || !h) throw new Error('That image is empty.');
  const big = w * h > BIG;
  if (big) progress(id, `Decoding ${w}×${h} pixels…`, 0.1);
  /** @type {number[]|null} */ let downscaledFrom = null;
  if (w > MAX_SIDE || h > MAX_SIDE) {
    downscaledFrom = [w, h];
    const f = MAX_SIDE / Math.max(w, h);
    w = Math.max(1, Math.round(w * f));
    h = Math.max(1, Math.round(h * f));
  }
  if (big) progress(id, 'Reading pixels…', 0.2);
  const canvas = new OffscreenCanvas(w, h);
  const g = /** @type {OffscreenCanvasRenderingContext2D} */ (canvas.getContext('2d', { willReadFrequently: true }));
  g.fillStyle = '#fff'; // transparency composited on white, as the CLI does
  g.fillRect(0, 0, w, h);
  g.drawImage(bitmap, 0, 0, w, h);
  bitmap.close();
  const rgba = new Uint8Array(g.getImageData(0, 0, w, h).data.buffer);
  return { rgba, width: w, height: h, downscaledFrom, big };
}

/** @param {number} id @param {Uint8Array} rgba @param {number} width @param {number} height @param {import('./engine.js').DetectOptionsJson} options @param {number[]|null} downscaledFrom @param {boolean} [bigSource] */
async function detect(id, rgba, width, height, options, downscaledFrom, bigSource = false) {
  const engine = await enginePromise;
  const big = bigSource || width * height > BIG;
  if (big) progress(id, 'Finding obstacles and turning points…', 0.5);
  const t0 = performance.now();
  const r = engine.detect(rgba, width, height, options);
  const picture = engine.pictureScene(options); // the scene and its ends, from Rust
  const ms = performance.now() - t0;
  if (big) progress(id, 'Drawing…', 0.9);
  const image = await createImageBitmap(new ImageData(new Uint8ClampedArray(rgba), width, height));
  const msg = { id, type: 'result', ...r, picture, image, downscaledFrom, workerMs: ms, source: last?.source ?? 0 };
  const transfer = [
    image,
    r.histogram.buffer,
    r.gray.buffer,
    r.binary.buffer,
    r.edges.buffer,
    r.boundaryPoints.buffer,
    r.boundaryOffsets.buffer,
    r.cornerIndices.buffer,
    r.cornerOffsets.buffer,
    r.turningPoints.buffer,
    r.turningOffsets.buffer,
  ];
  self.postMessage(msg, { transfer });
}

/** Now on the epoch clock (ms), which the page's and this worker's clocks share: the page measures a reply's way back. */
const epochNow = () => performance.timeOrigin + performance.now();

/**
 * @param {number} id @param {import('./planner.js').PlanMessage} m the map (its settings
 * only when they changed) @param {boolean} forbidden @param {boolean} graph
 * @param {number} [early] the ask of the open whose map this plans at once, unasked (the
 *   page takes it as the answer to its first plan of that map: planner.js `send`)
 */
async function plan(id, m, forbidden, graph, edges = true, early = undefined) {
  const engine = await enginePromise;
  dropLesson(); // a new map (or the same one edited): the next question makes a new lesson
  try {
    const t0 = performance.now();
    const g = m.geometry;
    // A new map (its scene sent whole, or opened here) is measured phase by phase (phases.js); a drag's frames are not.
    const isNew = !!m.scene || (!g && !m.ends);
    const timed = isNew ? phase : (/** @type {string} */ _, /** @type {() => any} */ fn) => fn();
    // Only the ends moved (`ends`, no geometry): the obstacles' arrays are the last plan's,
    // which the page holds (planner.js), and are not read again.
    const same = !!m.ends;
    if (m.ends) engine.updateEnds(m.key, m.ends);
    // The map this worker just opened is planned as it holds it (the page sent no geometry).
    else if (g) timed('open: worker takes the scene (JSON + set_scene)', () => engine.updateFlat(m.key, m.scene, g));
    else if (early === undefined && m.key !== engine.key)
      throw new Error('the planning worker lost the map; open it again');
    const p = timed(
      'open: worker plans and reads the arrays',
      () => engine.plan({ forbidden, graph, edges, obstacles: !same }),
      { stages: 'obstacles / visibility / search / total in the plan timings' },
    );
    const workerMs = performance.now() - t0;
    const arrays = [
      p.obstacles.xy,
      p.obstacles.offsets,
      p.reshaped,
      p.inflated.xy,
      p.inflated.offsets,
      p.inflated.holeOf,
      p.nodes,
      p.visible,
      p.forbidden,
      p.path,
      p.pathNodes,
      p.smoothed,
    ];
    const transfer = arrays.flatMap((a) => (a ? [a.buffer] : []));
    const postedAt = isNew ? epochNow() : undefined;
    self.postMessage({ id, type: 'planned', plan: p, workerMs, same, early, postedAt }, { transfer });
    // What the first plan of a map left for later, in the worker's next quiet time.
    if (isNew) quietFirst.push(() => engine.finishPasses());
  } catch (e) {
    const panic = panicOf(e);
    // A panic leaves this worker's engine unusable: the page replaces the worker.
    if (panic) self.postMessage({ id, type: 'panic', message: panic, early });
    else self.postMessage({ id, type: 'plan-error', ...errorOf(e), early });
  }
}

/**
 * Open a map file (planner.js `open`): the engine's importer reads it into a scene (Moving
 * AI grid, PGM, picture with its YAML), with the given ends kept; this engine then holds it
 * (the importer keeps the scene it made, checked as set_scene checks one, with its message)
 * and the scene's JSON text goes to the page, which parses it (the text crosses as one
 * string: no parse here and no structured clone of every corner). Then, when the page said
 * what its first plan of a map would build (`firstPlan`), that plan is made at once, while
 * the page parses and loads the scene, rather than after the round trip. On an error the
 * engine keeps the map it had.
 * @param {number} id @param {number} ask @param {import('./planner.js').OpenRequest} m
 */
async function open(id, ask, m) {
  const engine = await enginePromise;
  let json;
  try {
    // A Moving AI map comes as its file: read here, not on the page's thread.
    if (m.kind === 'movingai' && typeof m.text !== 'string') {
      const file = m.text;
      m = { ...m, text: await phase('open: read the file (in the worker)', () => file.text()) };
    }
    json = phase('open: the file → scene in the worker (Rust import, check, JSON)', () => engine.openMap(m));
    // The engine kept the scene it made (checked), with the open's ends (openMap gave them to
    // the importer): nothing is sent again. (The phase keeps its name: the open test counts it.)
    phase('open: worker takes the scene (its importer kept it; set_ends)', () => engine.adopt());
  } catch (e) {
    engine.key = null; // the importer may have kept the new map: the next one is sent whole
    const panic = panicOf(e);
    self.postMessage({ id, ask, type: 'opened', opened: { error: errorOf(e) } });
    // A panic leaves this worker's engine unusable: the page replaces the worker.
    if (panic) self.postMessage({ id, type: 'panic', message: panic });
    return;
  }
  dropLesson(); // a new map: the next question makes a new lesson
  self.postMessage({ id, ask, type: 'opened', opened: { json }, postedAt: epochNow() });
  const f = m.firstPlan;
  if (f) await plan(id, { key: '', scene: null, geometry: null }, f.forbidden, f.graph, f.edges, ask);
}

/**
 * A fresh planning worker is given the map the page holds (after a cancel or a panic), so
 * the next edit sends only its geometry; it answers with the obstacles it holds.
 * @param {import('./types.js').Scene} scene
 */
async function restore(scene) {
  const engine = await enginePromise;
  dropLesson();
  try {
    engine.update(scene);
    self.postMessage({ type: 'restored', obstacles: scene.obstacles.length });
  } catch (e) {
    self.postMessage({ type: 'restored', obstacles: null, ...errorOf(e) });
  }
}

/**
 * The Learn panel's "Paper vs exact" on the map this worker holds (planned here with both
 * tests, so the page plans nothing for it); `ask` is the page's id for the question.
 * @param {number} id @param {number} ask
 */
async function compare(id, ask) {
  const engine = await enginePromise;
  try {
    self.postMessage({ id, ask, type: 'compared', comparison: engine.comparison() });
  } catch (e) {
    const panic = panicOf(e);
    if (panic) self.postMessage({ id, type: 'panic', message: panic });
    else self.postMessage({ id, ask, type: 'compared', comparison: null, ...errorOf(e) });
  }
}

/**
 * One of the Learn panel's questions on the map this worker holds, answered from its lesson
 * (made here, with the step-through's search when it asks one, else the scene's own):
 * `lesson` the plan and the search's steps, `explain` why segment a–b is forbidden, `sight`
 * what a node sees. `ask` is the page's id for the question; null answers a map refused.
 * @param {number} id @param {number} ask @param {import('./planner.js').TeachQuestion} q
 */
async function teach(id, ask, q) {
  const engine = await enginePromise;
  try {
    const search = q.kind === 'lesson' ? q.search : '';
    if (!lesson || (search !== '' && search !== lesson.search)) {
      dropLesson();
      const l = engine.lesson(search);
      const view = JSON.parse(l.view_json());
      lesson = { search: view.search, lesson: l, view };
    }
    const answer =
      q.kind === 'lesson'
        ? lesson.view
        : q.kind === 'explain'
          ? JSON.parse(lesson.lesson.explain_json(q.a, q.b))
          : JSON.parse(lesson.lesson.sight_json(q.node));
    self.postMessage({ id, ask, type: 'taught', answer });
  } catch (e) {
    const panic = panicOf(e);
    if (panic) self.postMessage({ id, type: 'panic', message: panic });
    else self.postMessage({ id, ask, type: 'taught', answer: null, ...errorOf(e) });
  }
}

/** The tests' hook: a panic inside this worker's engine, reported as a plan's would be. @param {number} id @param {string} message */
async function panicNow(id, message) {
  await enginePromise;
  try {
    debugPanic(message);
  } catch (e) {
    self.postMessage({ id, type: 'panic', message: panicOf(e) ?? messageOf(e) });
  }
}

/**
 * A Moving AI grid of `n` × `n` cells for the warm-up: blocks of three kinds a city map
 * has (plain, a staircase edge the simplification cuts, a courtyard: a wall with a room),
 * one in each 16-cell square, none on the map's edge.
 * @param {number} n
 */
function warmMapText(n) {
  const rows = [];
  for (let y = 0; y < n; y++) {
    let r = '';
    for (let x = 0; x < n; x++) {
      const [i, j, bx, by] = [x >> 4, y >> 4, x & 15, y & 15];
      const v = (i * 7 + j * 13) % 5;
      const inBlock = bx >= 2 && bx < 14 && by >= 2 && by < 14;
      const wall =
        (i + j) % 4 === 0
          ? inBlock && !(bx >= 5 && bx < 11 && by >= 5 && by < 11)
          : (i + 2 * j) % 3 === 0
            ? inBlock && bx + by < 18 + v
            : bx >= 2 && bx < 8 + v && by >= 3 && by < 7 + ((i * 3 + j) % 6);
      r += wall ? '@' : '.';
    }
    rows.push(r);
  }
  return `type octile\nheight ${n}\nwidth ${n}\nmap\n${rows.join('\n')}\n`;
}

/**
 * The planning engine's warm-up: a 256-cell city opened, planned over its mesh and its
 * goal moved, on an Engine of its own, once the worker has planned its first map. The
 * browser compiles a wasm function when it is first called and optimises it once it has
 * run for a while, so the first map file opened paid for compiling the importer and the
 * mesh (a 512-cell city's open and first path took three times the CPU of the second
 * open under V8: 221 against 68 ms in Node, benches/browser_bench.mjs for the tab); after
 * this the first file is opened by code already compiled. One step a task, each after
 * `WARM_QUIET_MS` without a message (real work goes first; the steps left resume later).
 */
const WARM_QUIET_MS = 100;
/**
 * Work for the same quiet time, before the warm-up's steps: what a map's first plan left
 * for later (`finishPasses`: on a 1024-cell city its banded walls, which the first frame
 * of a drag into a wall would otherwise make, 26–41 ms natively). Not counted in the
 * warm-up's time; a panic in it shows at the next plan, as the engine is then gone.
 * @type {(() => void)[]}
 */
const quietFirst = [];
const warm = {
  /** @type {(() => void)[]|null} the steps left (null: not started) */ steps: null,
  /** @type {ReturnType<typeof setTimeout>|undefined} */ timer: undefined,
  /** The steps' wall time so far (ms). */ ms: 0,
};

function startWarmUp() {
  if (!warm.steps) {
    /** @type {{api: EngineApi, start: number[], goal: number[]}|null} */
    let w = null;
    const text = warmMapText(256);
    warm.steps = [
      () => {
        const api = new EngineApi(newEngine());
        const s = JSON.parse(api.engine.open_movingai(text, 0, '{}', new Float64Array(0))); // its own ends
        api.adopt();
        w = { api, start: s.start, goal: s.goal };
      },
      () => w?.api.plan({ graph: false, edges: false }),
      () => {
        // The drag's frames: the ends alone moved, the mesh reused.
        for (let k = 1; k <= 3 && w; k++) {
          w.api.engine.set_ends(new Float64Array([...w.start, w.goal[0] - 4 * k, w.goal[1]]));
          w.api.plan({ graph: false, edges: false, obstacles: false });
        }
      },
      () => {
        w?.api.engine.free();
        w = null;
        self.postMessage({ type: 'warmed', ms: warm.ms });
      },
    ];
  }
  clearTimeout(warm.timer);
  if (quietFirst.length || warm.steps.length) warm.timer = setTimeout(warmStep, WARM_QUIET_MS);
}

function warmStep() {
  const mine = quietFirst.shift();
  if (mine) {
    try {
      mine();
    } catch {
      // (The engine's panic shows at the next plan.)
    }
  }
  const step = mine ? null : warm.steps?.shift();
  if (!step) {
    if (quietFirst.length || warm.steps?.length) warm.timer = setTimeout(warmStep, 0);
    return;
  }
  const t0 = performance.now();
  try {
    step();
  } catch (e) {
    // Never the page's map: the warm-up ends, and a panic shows at the next plan.
    warm.steps = [];
    self.postMessage({ type: 'warmed', ms: NaN, message: messageOf(e) });
    return;
  }
  warm.ms += performance.now() - t0;
  if (quietFirst.length || warm.steps?.length) warm.timer = setTimeout(warmStep, 0);
}

self.addEventListener('message', async (ev) => {
  const m = ev.data;
  // A message first: the warm-up's next step waits until the worker is quiet again.
  clearTimeout(warm.timer);
  try {
    if (m.type === 'plan') {
      await plan(m.id, m, m.forbidden, m.graph ?? true, m.edges ?? true);
    } else if (m.type === 'open') {
      await open(m.id, m.ask, m);
    } else if (m.type === 'key') {
      (await enginePromise).takeKey(m.key);
    } else if (m.type === 'restore') {
      await restore(m.scene);
    } else if (m.type === 'compare') {
      await compare(m.id, m.ask);
    } else if (m.type === 'teach') {
      await teach(m.id, m.ask, m.question);
    } else if (m.type === 'debug-panic') {
      await panicNow(m.id, m.message);
    } else if (m.type === 'debug-panic-job') {
      // The tests' hook for the vision role: a panic inside a job, reported below as a detection's.
      await enginePromise;
      debugPanic(m.message);
    }
    // The planning role (a map planned, opened or restored): warm up, or go on warming up.
    if (['plan', 'open', 'restore', 'key', 'compare', 'teach'].includes(m.type)) startWarmUp();
    if (m.type === 'file') {
      if (m.file.size > 0 && m.file.size > 8_000_000) progress(m.id, 'Decoding the image…', 0.05);
      const d = await decode(m.file, m.id);
      last = { rgba: d.rgba, width: d.width, height: d.height, source: m.source ?? 0 };
      await detect(m.id, d.rgba, d.width, d.height, m.options, d.downscaledFrom, d.big);
    } else if (m.type === 'rgba') {
      last = { rgba: m.rgba, width: m.width, height: m.height, source: m.source ?? 0 };
      await detect(m.id, m.rgba, m.width, m.height, m.options, null);
    } else if (m.type === 'redetect') {
      if (!last) throw new Error('There is no image to detect in.');
      await detect(m.id, last.rgba, last.width, last.height, m.options, null);
    }
  } catch (e) {
    // `source` tells the page whose pixels the worker holds now (a file may have failed).
    // A panic leaves this worker's engine unusable: the page replaces the worker (jobs.js).
    const panic = !!panicOf(e);
    self.postMessage({
      id: m.id,
      type: 'error',
      message: messageOf(e),
      panic,
      source: panic ? 0 : (last?.source ?? 0),
    });
  }
});
self.postMessage({ type: 'ready' });
