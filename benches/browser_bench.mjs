// Browser benchmark (not a test): the built site (dist/) in headless Chromium on loopback.
//  1. first useful paint of the default map: navigation start → engine loaded, Case 2
//     planned and drawn (median of 5 fresh page loads);
//  2. dragging one vertex of a 1,000-vertex scene for 120 frames: compute + draw time of
//     each animation frame as the app measures it (engine.set_geometry + plan + read-back
//     + canvas draw), p50 / p95 / max;
//  3. the 600 × 500 SLAM-like map (issue #11 item 9), opened as a user opens it (the PGM
//     chosen in the map file input), then the goal dragged across its room and a corner of
//     a piece of furniture beside the goal dragged round a small circle, per frame as in 2;
//  4. the big city maps (issue 25, `BIG_ONLY=1` for these alone; `BIG_QUICK=1` the shared
//     two alone, no phone page): file chosen (after the planning worker's warm-up) → first
//     path drawn, with where the open went (www/phases.js's measures in the page and the
//     planning worker) and its CPU by thread (Linux /proc: wall times scale with the load),
//     the longest problem, the goal dragged, the tab's memory.
// Prints one Markdown section on stdout. Run after `make dist` and `cargo bench --bench map`
// (which writes target/bench-scenes/slam_600x500.pgm): node benches/browser_bench.mjs
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { serveDist, launch, openPage, waitReady, frames, screenOf, ROOT } from '../tests/browser/harness.mjs';

const LOADS = 5;
/** BIG_QUICK=1: the big maps without the phone's page and the generated city (a quick look at the shared two). */
const QUICK = process.env.BIG_QUICK === '1';
const FRAMES = Number(process.env.FRAMES ?? 120);

/** Decagons (10 vertices each) on a `cols` × `rows` grid: 10 × 10 is 1,000 vertices. */
function bigScene(cols = 10, rows = 10) {
  const obstacles = [];
  for (let i = 0; i < cols; i++) {
    for (let j = 0; j < rows; j++) {
      const cx = 60 + i * 100 + (j % 2) * 30, cy = 60 + j * 95;
      const p = [];
      for (let k = 0; k < 10; k++) {
        const a = (2 * Math.PI * k) / 10;
        p.push([Math.round((cx + 26 * Math.cos(a)) * 100) / 100, Math.round((cy + 26 * Math.sin(a)) * 100) / 100]);
      }
      obstacles.push(p);
    }
  }
  return {
    version: 1, width: 100 * cols + 100, height: 95 * rows + 50, start: [5, 5], goal: [100 * cols + 95, 95 * rows + 45], obstacles, convexify: true,
    vehicle: { wheelbase_m: 0.5, tread_m: 0.3, max_steer_deg: 35, length_m: 0.6, width_m: 0.4, turn_angle_deg: 90 },
    scale_m_per_px: 0.05, visibility: 'exact', search: 'dijkstra',
  };
}

/** @param {number[]} xs @param {number} q */
function quantile(xs, q) {
  const s = [...xs].sort((a, b) => a - b);
  if (!s.length) return NaN;
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil(q * s.length) - 1))];
}

const f = (/** @type {number} */ v) => v.toFixed(1);

/**
 * Press at page point `at`, move the mouse to `at + step(i)` once a frame for i = 1..n, let
 * go, and return the app's own per-frame figures for those frames: compute + draw (the
 * worker's round trip plus the draw, as the app times it), the main thread's share, the
 * plan inside the worker, and the visibility builds by kind.
 * @param {import('playwright-core').Page} page @param {number[]} at
 * @param {(i: number) => number[]} step @param {number} n
 */
async function drag(page, at, step, n) {
  const [x0, y0] = at;
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.evaluate(() => {
    const app = window.turnpath;
    app.frameTimes.length = 0;
    if (app.mainTimes) app.mainTimes.length = app.workerTimes.length = 0;
    app.buildKinds = [];
    // The query graph's own kind (new, reused, edited) when the plan used it; a map's mesh (built or reused).
    app.plannedHooks.push(() =>
      app.buildKinds.push(
        app.plan.graph === 'query' ? `${app.plan.query} (query graph)` : app.plan.graph === 'mesh' ? app.plan.query : `${app.plan.build} (full graph)`,
      ),
    );
  });
  for (let i = 1; i <= n; i++) {
    const [dx, dy] = step(i);
    await page.mouse.move(x0 + dx, y0 + dy);
    await frames(page, 1);
  }
  await page.mouse.up();
  await frames(page, 2);
  await page.evaluate(() => window.turnpath.settled?.());
  return page.evaluate(() => {
    const app = window.turnpath;
    /** @type {Record<string, number>} */
    const kinds = {};
    for (const k of app.buildKinds) kinds[k] = (kinds[k] ?? 0) + 1;
    return {
      times: app.frameTimes.slice(),
      mainTimes: app.mainTimes?.slice() ?? [],
      workerTimes: app.workerTimes?.slice() ?? [],
      planTimes: app.lastTimings.plan,
      kinds,
    };
  });
}

/** "p50 / p95 / max" of per-frame ms. @param {number[]} t */
const spread = (t) => `${f(quantile(t, 0.5))} / ${f(quantile(t, 0.95))} / ${f(Math.max(...t))}`;

/**
 * The SLAM map (benches/map.rs writes it) chosen in the app's map file input; the goal moved
 * to the bench's goal row, then dragged 60 frames along it, then a corner of the nearest
 * furniture (an obstacle without rooms, beside the goal) dragged 60 frames round a circle.
 * @param {import('playwright-core').Browser} browser
 */
async function slamDrags(browser) {
  const file = ROOT + 'target/bench-scenes/slam_600x500.pgm';
  if (!existsSync(file)) return null;
  // benches/common/slam_map.rs: the bench's ends; the goal's row is free ±33 px.
  const START = [60.5, 60.5], GOAL = [530.5, 430.5];
  const { page, context } = await openPage(browser, server.url);
  await waitReady(page);
  await page.locator('#open-map').setInputFiles([{ name: 'slam_600x500.pgm', mimeType: 'image/x-portable-graymap', buffer: readFileSync(file) }]);
  await page.waitForFunction(() => document.querySelector('#example-note')?.textContent?.startsWith('Map from'));
  await page.evaluate(() => window.turnpath.settled());
  // The start and the goal dragged to the bench's start and goal row, as a user would.
  const moveEnd = async (/** @type {'start'|'goal'} */ which, /** @type {number[]} */ p) => {
    const scene0 = await page.evaluate(() => window.turnpath.editor.scene);
    const at = await screenOf(page, scene0[which]);
    const to = await screenOf(page, p);
    await page.mouse.move(at[0], at[1]);
    await page.mouse.down();
    await page.mouse.move(to[0], to[1], { steps: 5 });
    await page.mouse.up();
    await page.evaluate(() => window.turnpath.settled());
    return to;
  };
  await moveEnd('start', START);
  const to = await moveEnd('goal', [GOAL[0] - 30, GOAL[1]]);
  const px = await page.evaluate(() => window.turnpath.view.scale ?? 1);
  const goal = await drag(page, to, (i) => [i * px, 0], 60);
  const summary = await page.evaluate(() => document.querySelector('#summary')?.textContent ?? '');
  const nodes = await page.evaluate(() => window.turnpath.plan.nodes.length / 2);
  // The furniture nearest the goal: an obstacle with no rooms, its box under 40 px a side.
  const scene = await page.evaluate(() => window.turnpath.editor.scene);
  let best = null;
  scene.obstacles.forEach((o, i) => {
    if (!Array.isArray(o[0]) || (scene.holes?.[i]?.length ?? 0) > 0) return;
    const xs = o.map((p) => p[0]), ys = o.map((p) => p[1]);
    if (Math.max(...xs) - Math.min(...xs) > 40 || Math.max(...ys) - Math.min(...ys) > 40 || o.length < 4) return;
    const d = Math.hypot(xs[0] - GOAL[0], ys[0] - GOAL[1]);
    if (!best || d < best.d) best = { d, corner: o[0] };
  });
  const corner = best
    ? await drag(page, await screenOf(page, best.corner), (i) => {
        const a = (2 * Math.PI * i) / 60;
        return [6 * px * Math.sin(a), 6 * px * (1 - Math.cos(a))];
      }, 60)
    : { times: [NaN], mainTimes: [], workerTimes: [], planTimes: [], kinds: {} };
  await context.close();
  return { summary, nodes, goal, corner };
}

/**
 * Open `scene` and drag the first vertex of the obstacle nearest the middle round an
 * ellipse for FRAMES frames (as in 2 of the header).
 * @param {import('playwright-core').Browser} browser @param {any} scene
 */
async function vertexDrag(browser, scene) {
  const { page, context, problems } = await openPage(browser, server.url);
  await waitReady(page);
  const summary0 = await page.evaluate(async (s) => {
    const app = window.turnpath;
    app.editor.load(s, false);
    await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
    await app.settled?.(); // plans run in a worker: wait for this map's
    return document.querySelector('#summary').textContent;
  }, scene);
  const drawOnly = await page.evaluate(() => {
    const app = window.turnpath, out = [];
    for (let i = 0; i < 30; i++) { const t = performance.now(); app.render(); out.push(performance.now() - t); }
    return out;
  });
  const nodes = await page.evaluate(() => window.turnpath.plan.nodes.length / 2);
  const edges = await page.evaluate(() => window.turnpath.plan.visible.length / 2);
  // A vertex of the obstacle nearest the middle of the map.
  const mid = [scene.width / 2, scene.height / 2];
  const far = (/** @type {number[][]} */ o) => Math.hypot(o[0][0] - mid[0], o[0][1] - mid[1]);
  const target = scene.obstacles.reduce((a, b) => (far(b) < far(a) ? b : a))[0];
  const d = await drag(page, await screenOf(page, target), (i) => {
    const a = (2 * Math.PI * i) / FRAMES;
    return [40 * Math.sin(a), 25 * (1 - Math.cos(a))];
  }, FRAMES);
  await context.close();
  const vertices = scene.obstacles.reduce((n, o) => n + o.length, 0);
  return { scene, summary0, drawOnly, nodes, edges, problems, ...d, vertices };
}

/**
 * The big-map cases benches/big_maps.rs wrote (target/bench-scenes/maps/*.case.json): the
 * shared Paris (512 cells, else the generated 512-cell city) and NewYork (1024) when they
 * were measured, and always the generated 1024-cell city (the tab's memory on a map every
 * clone has: its `.open.json`, which every run of big_maps writes, when no case was
 * measured for it). With `BENCH_MAPS=NAME[,NAME…]` (as big_maps) only the shared and
 * 512-cell maps named there. @returns {[number, string][]}
 */
function bigCases() {
  const dir = ROOT + 'target/bench-scenes/maps/';
  const only = (process.env.BENCH_MAPS ?? '').split(',').map((x) => x.trim()).filter(Boolean);
  const wanted = (/** @type {string} */ n) => !only.length || only.some((o) => n.includes(o));
  /** @param {string[]} names */
  const pick = (names) =>
    names.filter(wanted).map((n) => `${dir}${n}.case.json`).find((f) => existsSync(f));
  const city = QUICK ? undefined : ['gen-city-1024.case.json', 'gen-city-1024.open.json'].map((n) => dir + n).find((f) => existsSync(f));
  /** @type {[number, string|undefined][]} */
  const all = [
    [512, pick(['Paris_0_512', 'gen-city-512'])],
    [1024, pick(['NewYork_1_1024'])],
    [1024, city],
  ];
  return /** @type {[number, string][]} */ (all.filter(([, f]) => f));
}

/**
 * The JS heaps of the tab, read over the page's DevTools session (playwright-core's
 * CDPSession): the page's own (Runtime.getHeapUsage) and each dedicated worker's (the
 * planning worker holds the map's scene and its plan's arrays). A worker is a child target
 * of the page: auto-attached on this session in the non-flat mode (a Playwright CDPSession
 * cannot address a flat child session) and asked through Target.sendMessageToTarget.
 * Resolves to a reader of {page, workers: [used bytes…]} (a worker that does not answer
 * within 2 s reads NaN).
 * @param {import('playwright-core').CDPSession} cdp
 */
async function heapReader(cdp) {
  /** @type {Set<string>} */
  const workers = new Set();
  /** @type {Map<number, (r: any) => void>} */
  const pending = new Map();
  let next = 0;
  cdp.on('Target.attachedToTarget', (/** @type {any} */ e) => {
    if (e.targetInfo?.type === 'worker') workers.add(e.sessionId);
  });
  cdp.on('Target.detachedFromTarget', (/** @type {any} */ e) => workers.delete(e.sessionId));
  cdp.on('Target.receivedMessageFromTarget', (/** @type {any} */ e) => {
    const m = JSON.parse(e.message);
    pending.get(m.id)?.(m.result ?? null);
    pending.delete(m.id);
  });
  // Attaches to the workers already there too, and to those made later.
  await cdp.send('Target.setAutoAttach', { autoAttach: true, waitForDebuggerOnStart: false, flatten: false });
  const ask = (/** @type {string} */ sessionId, /** @type {string} */ method) =>
    new Promise((resolve) => {
      const id = ++next;
      pending.set(id, resolve);
      cdp.send('Target.sendMessageToTarget', { sessionId, message: JSON.stringify({ id, method, params: {} }) }).catch(() => resolve(null));
      setTimeout(() => pending.delete(id) && resolve(null), 2000);
    });
  return async () => ({
    page: /** @type {any} */ (await cdp.send('Runtime.getHeapUsage')).usedSize,
    workers: await Promise.all([...workers].map(async (w) => /** @type {any} */ (await ask(w, 'Runtime.getHeapUsage'))?.usedSize ?? NaN)),
  });
}

/**
 * The tab's JS heaps sampled every 250 ms until `stop()`: the peak of their sum (page +
 * workers at one sample; a heap shrinks after a collection, so its size at the end is not
 * its peak), and the page's and the workers' own peaks.
 * @param {() => Promise<{page: number, workers: number[]}>} read
 */
function sampleHeaps(read) {
  const peak = { sum: NaN, page: NaN, workers: NaN, samples: 0, workersSeen: 0 };
  let busy = false;
  const max = (/** @type {number} */ a, /** @type {number} */ b) => (Number.isNaN(a) ? b : Math.max(a, b));
  const take = async () => {
    if (busy) return;
    busy = true;
    try {
      const h = await read();
      const w = h.workers.filter(Number.isFinite).reduce((a, b) => a + b, 0);
      peak.sum = max(peak.sum, h.page + w);
      peak.page = max(peak.page, h.page);
      peak.workers = max(peak.workers, w);
      peak.workersSeen = Math.max(peak.workersSeen, h.workers.length);
      peak.samples++;
    } catch {
      /* the page closing */
    } finally {
      busy = false;
    }
  };
  const timer = setInterval(take, 250);
  return {
    peak,
    async stop() {
      clearInterval(timer);
      while (busy) await new Promise((r) => setTimeout(r, 10));
      await take(); // one more now: the end of the drag
    },
  };
}

/**
 * What the tab holds (issue 25 item 5): the JS heaps' peak (page + workers, sampled over the
 * open, the longest problem and the drag: `heaps`), each wasm instance's memory (the page's
 * and each worker's that loaded the engine: the engine module's init returns its instance
 * once loaded; a wasm memory never shrinks, so its size now is its peak) and, as a check,
 * the renderer processes' peak resident set (/proc VmHWM, Linux: the tab's true peak,
 * Chromium's own share in it too). Also the page's heap after the drag (Performance.getMetrics)
 * and its ArrayBuffer backing stores (Runtime.getHeapUsage).
 * @param {import('playwright-core').Page} page @param {import('playwright-core').CDPSession} cdp
 * @param {import('playwright-core').Browser} browser @param {ReturnType<typeof sampleHeaps>['peak']} heaps
 */
async function tabMemory(page, cdp, browser, heaps) {
  const MB = 1024 * 1024;
  const metrics = /** @type {any} */ (await cdp.send('Performance.getMetrics')).metrics;
  const metric = (/** @type {string} */ n) => metrics.find((/** @type {any} */ m) => m.name === n)?.value ?? NaN;
  const heap = /** @type {any} */ (await cdp.send('Runtime.getHeapUsage'));
  // Only where the engine's wasm was fetched: importing the package elsewhere would make a
  // fresh instance, and count its first memory.
  const wasmOf = async (/** @type {any} */ where) =>
    where
      .evaluate(async () => {
        const g = /** @type {any} */ (globalThis);
        if (!performance.getEntriesByType('resource').some((e) => /turnpath_bg\.wasm/.test(e.name))) return NaN;
        const url = new URL(g.document ? 'pkg/turnpath.js' : '../pkg/turnpath.js', g.location.href).href;
        const m = await import(url);
        return (await m.default()).memory.buffer.byteLength;
      })
      .catch(() => NaN);
  const pageWasm = await wasmOf(page);
  const workerWasm = await Promise.all(page.workers().map(wasmOf));
  let rendererPeak = NaN;
  try {
    const b = await browser.newBrowserCDPSession();
    const info = /** @type {any} */ (await b.send('SystemInfo.getProcessInfo')).processInfo;
    for (const p of info.filter((/** @type {any} */ p) => p.type === 'renderer')) {
      const st = readFileSync(`/proc/${p.id}/status`, 'utf8');
      const kb = Number(/VmHWM:\s+(\d+)/.exec(st)?.[1] ?? NaN);
      rendererPeak = Number.isNaN(rendererPeak) ? kb / 1024 : Math.max(rendererPeak, kb / 1024);
    }
    await b.detach();
  } catch {
    /* not Linux, or the protocol lacks it */
  }
  const wasm = [pageWasm, ...workerWasm].filter((x) => !Number.isNaN(x));
  return {
    // The peak of the JS heaps' sum (page + workers), and each side's own peak.
    jsHeapPeak: heaps.sum / MB,
    pageHeapPeak: heaps.page / MB,
    workerHeapPeak: heaps.workers / MB,
    workers: heaps.workersSeen,
    heapSamples: heaps.samples,
    jsHeapUsed: metric('JSHeapUsedSize') / MB,
    jsHeapTotal: metric('JSHeapTotalSize') / MB,
    backing: (heap.backingStorageSize ?? NaN) / MB,
    wasm: wasm.reduce((a, b) => a + b, 0) / MB,
    wasmEach: wasm.map((x) => x / MB),
    rendererPeak,
  };
}

/**
 * CPU time of the page's renderer process's threads so far, ms by thread name (Linux /proc:
 * each thread's utime + stime, 10-ms ticks): the page's main thread (`main`), the workers
 * (DedicatedWorker thread), the thread pool (V8's background compiles and GC, raster:
 * ThreadPoolForeg…), the compositor and the rest; the difference
 * of two readings is what an action cost each, whatever the machine's load (wall times
 * scale with it). Null off Linux.
 * @param {import('playwright-core').Browser} browser @returns {Promise<Record<string, number>|null>}
 */
async function threadCpu(browser) {
  try {
    const b = await browser.newBrowserCDPSession();
    const info = /** @type {any} */ (await b.send('SystemInfo.getProcessInfo')).processInfo;
    await b.detach();
    /** @type {Record<string, number>} */
    const by = {};
    for (const p of info.filter((/** @type {any} */ p) => p.type === 'renderer')) {
      /** @type {[string, number][]} */
      const threads = [];
      for (const tid of readdirSync(`/proc/${p.id}/task`)) {
        let st;
        try {
          st = readFileSync(`/proc/${p.id}/task/${tid}/stat`, 'utf8');
        } catch {
          continue; // the thread ended
        }
        // The process's own thread keeps the executable's name: it is the renderer's main thread.
        const name = tid === String(p.id) ? 'main' : st.slice(st.indexOf('(') + 1, st.lastIndexOf(')'));
        const f = st.slice(st.lastIndexOf(')') + 2).split(' ');
        threads.push([name, (Number(f[11]) + Number(f[12])) * 10]);
      }
      // Only the page's renderer: the one its workers run in (spare renderers idle beside it).
      if (!threads.some(([n]) => n.startsWith('DedicatedWorker'))) continue;
      for (const [name, ms] of threads) by[name] = (by[name] ?? 0) + ms;
    }
    return by;
  } catch {
    return null;
  }
}

/** "main 120, DedicatedWorker thread 340, …" ms: what `after` holds over `before` (threadCpu), the largest first. @param {Record<string, number>|null} before @param {Record<string, number>|null} after */
function cpuSpent(before, after) {
  if (!before || !after) return 'not read (Linux /proc only)';
  const d = Object.entries(after).map(([k, v]) => /** @type {[string, number]} */ ([k, v - (before[k] ?? 0)])).filter(([, v]) => v > 0);
  d.sort((a, b) => b[1] - a[1]);
  return d.map(([k, v]) => `${k} ${v}`).join(', ') || 'none';
}

/** The phone the big maps' first path is also measured on: a 390 × 844 CSS px page at 2 device px a CSS px. */
const PHONE = { viewport: { width: 390, height: 844 }, deviceScaleFactor: 2 };

/**
 * A big city map's case `c` opened as a user opens it (the `.map` file chosen in the map
 * file input), in a fresh page (`phone`: the phone's viewport and pixel ratio, else a
 * 1280 × 800 page): the time from the file input's change event to the first animation
 * frame after the new map's first plan landed (the frame that draws it), and where it went
 * (openPhases). The page stays open for the caller (`b.expect(width)` times its next plan).
 * @param {import('playwright-core').Browser} browser @param {any} c @param {number} cells @param {boolean} phone
 */
async function openBig(browser, c, cells, phone) {
  const { page, context, problems } = phone
    ? await (async () => {
        const context = await browser.newContext(PHONE);
        const page = await context.newPage();
        const problems = /** @type {string[]} */ ([]);
        page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
        await page.goto(server.url);
        return { page, context, problems };
      })()
    : await openPage(browser, server.url);
  await waitReady(page);
  // The planning worker warms up once the default map is planned (worker.js): a user takes
  // longer than that to choose a file; how long it took after the first paint is printed.
  const warm = await page
    .waitForFunction(() => {
      const app = /** @type {any} */ (window).turnpath, w = app?.planner.warmed;
      return w && { ...w, after: w.at - /** @type {any} */ (window).turnpathReadyAt };
    }, null, { timeout: 60_000 })
    .then((h) => h.jsonValue())
    .catch(() => null);
  const cdp = await context.newCDPSession(page);
  await cdp.send('Performance.enable');
  // The tab's JS heaps sampled from before the file is chosen to after the drag.
  const heaps = sampleHeaps(await heapReader(cdp));
  await page.evaluate(() => {
    const app = /** @type {any} */ (window).turnpath;
    const b = { t0: NaN, /** @type {any} */ want: null, /** @type {any} */ expect: null };
    /** @type {any} */ (window).__bench = b;
    document.addEventListener('change', (ev) => {
      if (/** @type {any} */ (ev.target)?.id === 'open-map') b.t0 = performance.now();
    }, { capture: true });
    // A plan for the map on screen and its current ends: resolve at the frame after it
    // (queued behind the frame the app asks for to draw it).
    app.plannedHooks.push(() => {
      const w = b.want, s = app.editor.scene, e = app.planEnds;
      if (!w || !s?.map || s.width !== w.width) return;
      if (!(e.length === 4 && e[0] === s.start[0] && e[1] === s.start[1] && e[2] === s.goal[0] && e[3] === s.goal[1])) return;
      b.want = null;
      queueMicrotask(() => requestAnimationFrame(() => w.resolve(performance.now())));
    });
    // NaN after two minutes: an answer that never came is reported, not waited for.
    b.expect = (/** @type {number} */ width) =>
      new Promise((resolve) => {
        b.want = { width, resolve };
        setTimeout(() => resolve(NaN), 120_000);
      });
  });
  // The default map's load measured its own open: only this map's phases are read below.
  await page.evaluate(() => performance.clearMeasures());
  for (const w of page.workers()) await w.evaluate(() => performance.clearMeasures()).catch(() => {});
  const width = 2 * cells;
  const opened = page.evaluate((w) => {
    const b = /** @type {any} */ (window).__bench;
    return b.expect(w).then((/** @type {number} */ t1) => t1 - b.t0);
  }, width);
  const cpu0 = await threadCpu(browser);
  await page.locator('#open-map').setInputFiles([{ name: `${c.map}.map`, mimeType: 'text/plain', buffer: Buffer.from(c.text) }]);
  const firstPath = await opened;
  const cpu = cpuSpent(cpu0, await threadCpu(browser));
  await page.evaluate(() => /** @type {any} */ (window).turnpath.settled());
  const firstSummary = await page.evaluate(() => document.querySelector('#summary')?.textContent ?? '');
  const t0 = await page.evaluate(() => performance.timeOrigin + /** @type {any} */ (window).__bench.t0);
  const phases = await openPhases(page, t0);
  return { page, context, problems, cdp, heaps, width, firstPath, firstSummary, phases, warm, cpu };
}

/**
 * A big city map opened (openBig), then its longest problem set (both ends moved, as the
 * editor's nudge moves them), then the goal dragged FRAMES frames round a 15-px circle on
 * screen; the tab's memory after; and the open again in a phone's page (first path only).
 * Each time runs from the action in the page to the first animation frame after the plan
 * for the new map or ends landed (the frame that draws it).
 * @param {import('playwright-core').Browser} browser @param {number} cells @param {string} file
 */
async function bigMap(browser, cells, file) {
  const c = JSON.parse(readFileSync(file, 'utf8'));
  const { page, context, problems, cdp, heaps, width, firstPath, firstSummary, phases, warm, cpu } = await openBig(browser, c, cells, false);
  // The longest problem: both ends moved in one go, timed to the drawn answer.
  const q = c.queries[0];
  const longest = await page.evaluate(([q, w]) => {
    const app = /** @type {any} */ (window).turnpath, b = /** @type {any} */ (window).__bench;
    const done = b.expect(w);
    const t0 = performance.now();
    const e = app.editor, s = e.scene;
    e.nudge({ kind: 'start', index: -1 }, q[0] - s.start[0], q[1] - s.start[1]);
    e.nudge({ kind: 'goal', index: -1 }, q[2] - s.goal[0], q[3] - s.goal[1]);
    return done.then((/** @type {number} */ t1) => t1 - t0);
  }, [q, width]);
  await page.evaluate(() => /** @type {any} */ (window).turnpath.settled());
  const summary = await page.evaluate(() => document.querySelector('#summary')?.textContent ?? '');
  const nodes = await page.evaluate(() => /** @type {any} */ (window).turnpath.plan.nodes.length / 2);
  const goal = await page.evaluate(() => /** @type {any} */ (window).turnpath.editor.scene.goal);
  const d = await drag(page, await screenOf(page, goal), (i) => {
    const a = (2 * Math.PI * i) / FRAMES;
    return [15 * Math.sin(a), 15 * (1 - Math.cos(a))];
  }, FRAMES);
  await heaps.stop();
  const memory = await tabMemory(page, cdp, browser, heaps.peak);
  await context.close();
  // BIG_QUICK=1: no phone's page (and no generated city, bigCases).
  const phone = QUICK ? null : await openBig(browser, c, cells, true);
  await phone?.context.close();
  problems.push(...(phone?.problems ?? []));
  return { map: c.map, cells, firstPath, firstSummary, phases, warm, cpu, phone, longest, summary, nodes, drag: d, memory, problems };
}

/**
 * Where the open of a map went (www/phases.js): the page's and the planning worker's
 * `open:` measures (ms, in the order they ran; the page's "imported and checked in the
 * planning worker" spans the worker's import and its taking the scene, and the post back),
 * the first plan's stages (obstacles / visibility / search / total, the engine's clock),
 * what crossed the worker boundary (the scene, once, sized as JSON; the plan's typed
 * arrays: bytes) and the draw of the opened map (app.render, every default layer; median
 * of 10). Each measure is [name, ms, start (ms after `t0`, the file input's change, on the
 * epoch clock every realm shares)].
 * @param {import('playwright-core').Page} page @param {number} t0
 */
async function openPhases(page, t0) {
  const read = () =>
    performance
      .getEntriesByType('measure')
      .filter((m) => m.name.startsWith('open:'))
      .map((m) => [m.name.slice(6), m.duration, performance.timeOrigin + m.startTime]);
  /** @type {[string, number, number][]} */
  const marks = await page.evaluate(read);
  for (const w of page.workers()) marks.push(...(await w.evaluate(read).catch(() => [])));
  const page2 = await page.evaluate(() => {
    const app = /** @type {any} */ (window).turnpath;
    const draws = [];
    for (let i = 0; i < 10; i++) {
      const t = performance.now();
      app.render();
      draws.push(performance.now() - t);
    }
    draws.sort((a, b) => a - b);
    const p = app.plan;
    let arrays = 0;
    for (const v of Object.values(p)) if (ArrayBuffer.isView(v)) arrays += v.byteLength;
    for (const k of ['obstacles', 'inflated']) for (const v of Object.values(p[k])) if (ArrayBuffer.isView(v)) arrays += v.byteLength;
    const s = app.editor.scene;
    return {
      draw: draws[5],
      stages: app.lastTimings.plan,
      sceneJson: JSON.stringify(s).length,
      arrays,
      vertices: s.obstacles.reduce((n, o) => n + (Array.isArray(o) ? o.length : o.outer.length + o.holes.reduce((m, h) => m + h.length, 0)), 0),
      obstacles: s.obstacles.length,
    };
  });
  // Each realm's clock from its own origin: the epoch times put them in one order.
  marks.sort((a, b) => a[2] - b[2]);
  return { marks: marks.map(([n, ms, at]) => [n, ms, at - t0]), ...page2 };
}

const server = await serveDist('/');
const browser = await launch();
try {
  // BIG_ONLY=1: only the big maps (4).
  if (process.env.BIG_ONLY !== '1') {
    // 1. First useful paint.
    const paints = [];
    let native = null;
    for (let i = 0; i < LOADS; i++) {
      const { page, context } = await openPage(browser, server.url);
      await waitReady(page);
      paints.push(await page.evaluate(() => window.turnpathReadyAt));
      native = await page.evaluate(() => window.turnpath.engine.missing);
      await context.close();
    }

    // 2. Drag a vertex in a 1,000-vertex scene, then in a 5,000-vertex one.
    // The 5,000-vertex scenes: the same decagons with the vehicle's band (10,002 nodes), and
    // the Polyanya benchmark's disjoint decagons (no band; benches/plan.rs writes it).
    const small = await vertexDrag(browser, bigScene());
    const large = await vertexDrag(browser, bigScene(25, 20));
    const benchFile = ROOT + 'target/bench-scenes/disjoint_5000.json';
    const disjoint = existsSync(benchFile) ? await vertexDrag(browser, JSON.parse(readFileSync(benchFile, 'utf8'))) : null;
    const { scene, summary0, drawOnly, nodes, edges, times, mainTimes, workerTimes, planTimes, kinds, problems } = small;

    // 3. The SLAM-like map, opened through the map file input as a user opens it.
    const slam = await slamDrags(browser);

    const engineNote = native && native.length
      ? `engine build lacks: ${native.join(', ')}`
      : 'wasm engine, every entry point present';
    console.log('### Browser: first paint and live editing (headless Chromium, loopback)');
    console.log('');
    console.log('| measure | value |');
    console.log('|---|---|');
    console.log(`| first useful paint, default map (median of ${LOADS} loads) | ${f(quantile(paints, 0.5))} ms (min ${f(Math.min(...paints))}, max ${f(Math.max(...paints))}) |`);
    console.log(`| drag scene | ${scene.obstacles.length} obstacles, 1000 vertices, ${nodes} nodes, ${edges} visible edges |`);
    console.log(`| frames measured while dragging | ${times.length} |`);
    console.log(`| compute + draw per frame, p50 | ${f(quantile(times, 0.5))} ms |`);
    console.log(`| compute + draw per frame, p95 | ${f(quantile(times, 0.95))} ms |`);
    if (mainTimes.length) {
      console.log(`| main thread per drag frame (move, post, draw), p50 / p95 | ${f(quantile(mainTimes, 0.5))} / ${f(quantile(mainTimes, 0.95))} ms |`);
      console.log(`| plan inside the worker (update + plan + arrays), p50 / p95 | ${f(quantile(workerTimes, 0.5))} / ${f(quantile(workerTimes, 0.95))} ms |`);
    }
    console.log(`| compute + draw per frame, max | ${f(Math.max(...times))} ms |`);
    console.log(`| draw only (all default layers), p50 / p95 | ${f(quantile(drawOnly, 0.5))} / ${f(quantile(drawOnly, 0.95))} ms |`);
    console.log(`| visibility builds while dragging | ${Object.entries(kinds).map(([k, v]) => `${v} ${k}`).join(', ')} |`);
    console.log(`| last plan's stages (obstacles / visibility / search / total) | ${planTimes.map(f).join(' / ')} ms |`);
    console.log(`| engine | ${engineNote} |`);
    for (const [what, r] of [['decagons with the vehicle band', large], ['disjoint decagons of the Polyanya bench', disjoint]]) {
      if (!r) continue;
      const ok = r.times.filter((t) => t <= 16).length;
      const name = `${r.vertices}-vertex scene, ${what}`;
      const edges = r.edges ? `, ${r.edges} query edges` : ', the graph layers off';
      console.log(`| ${name} (${r.scene.obstacles.length} obstacles, ${r.nodes} nodes${edges}): a vertex dragged, compute + draw per frame, p50 / p95 / max (${r.times.length} frames, ${ok} ≤ 16 ms) | ${spread(r.times)} ms |`);
      if (r.mainTimes.length) console.log(`| ${name}: main thread, p50 / p95 / max; plan in the worker, p50 / p95 / max | ${spread(r.mainTimes)} ms; ${spread(r.workerTimes)} ms |`);
      console.log(`| ${name}: draw only (all default layers), p50 / p95 | ${f(quantile(r.drawOnly, 0.5))} / ${f(quantile(r.drawOnly, 0.95))} ms |`);
      console.log(`| ${name}: visibility builds while dragging | ${Object.entries(r.kinds).map(([k, v]) => `${v} ${k}`).join(', ')} |`);
    }
    if (slam) {
      console.log(`| SLAM map (600×500 PGM opened in the map file input; the bench's start, goal row) | ${slam.nodes} nodes; ${slam.summary} |`);
      for (const [name, r] of [['goal dragged 1 px a frame across its room', slam.goal], ['a furniture corner beside the goal dragged round a 6-px circle', slam.corner]]) {
        console.log(`| SLAM map, ${name}: compute + draw per frame, p50 / p95 / max (${r.times.length} frames, ${r.times.filter((t) => t <= 16).length} ≤ 16 ms) | ${spread(r.times)} ms |`);
        if (r.mainTimes.length) console.log(`| SLAM map, ${name}: main thread, p50 / p95 / max; plan in the worker, p50 / p95 / max | ${spread(r.mainTimes)} ms; ${spread(r.workerTimes)} ms |`);
        console.log(`| SLAM map, ${name}: visibility builds | ${Object.entries(r.kinds).map(([k, v]) => `${v} ${k}`).join(', ')} |`);
      }
    } else {
      console.log('| SLAM map | not measured: target/bench-scenes/slam_600x500.pgm is missing (run `cargo bench --bench map` first) |');
    }
    console.log('');
    let load = '';
    try { load = readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' '); } catch { /* not Linux */ }
    if (load) console.log(`Machine load average during the run: ${load} (these figures scale with it).`);
    console.log(`Before the drag: ${summary0}.${problems.length ? ` Page problems: ${problems.join('; ')}` : ''}`);
  }

  // 4. Big city maps (issue 25 items 4 and 5), opened through the map file input.
  const big = [];
  for (const [cells, file] of bigCases()) big.push(await bigMap(browser, cells, file));
  // Each big map's figures for the one table of issue 25's targets (benches/issue25.mjs).
  mkdirSync(ROOT + 'target/bench', { recursive: true });
  writeFileSync(
    ROOT + 'target/bench/browser_big_maps.json',
    JSON.stringify({
      maps: big.map((r) => ({
        map: r.map,
        cells: r.cells,
        first_path_ms: r.firstPath,
        first_path_phone_ms: r.phone?.firstPath ?? null,
        longest_ms: r.longest,
        drag_p95_ms: quantile(r.drag.times, 0.95),
        drag_frames: r.drag.times.length,
        memory: r.memory,
      })),
    }),
  );
  console.log('\n### Browser: big maps (issue 25; headless Chromium, loopback)\n');
  console.log(`The city maps of the big-map bench (benches/big_maps.rs writes their .map text; the shared Paris_0_512 and NewYork_1_1024 when it read ../shared, else its generated 512-cell city; and its generated 1024-cell city always), 2 px a cell, in a 1280 × 800 page with the default layers; times from the action in the page (the file input's change event; the editor's nudge of both ends) to the first animation frame after the answer landed from the worker; the drag as the app times its frames (the worker's round trip + the draw), ${FRAMES} frames.`);
  console.log('');
  console.log('| measure | value |');
  console.log('|---|---|');
  if (!big.length) console.log('| big maps | not measured: no target/bench-scenes/maps/*.case.json (run `cargo bench --bench big_maps` first) |');
  for (const r of big) {
    const [target, mark] = r.cells > 512 ? [1500, '1.5 s'] : [500, '0.5 s'];
    const ok = (/** @type {number} */ t, /** @type {number} */ lim) => (t <= lim ? 'met' : '**not met**');
    const t = r.drag.times, m = r.memory;
    const name = `${r.map} (${r.cells} cells, the .map chosen in the map file input)`;
    console.log(`| ${name}: file chosen → first path drawn (target ≤ ${mark}) | ${f(r.firstPath)} ms, ${ok(r.firstPath, target)}; ${r.firstSummary} |`);
    const ph = r.phases;
    const marks = ph.marks.map(([n, ms, at]) => `${n} ${f(ms)} (at ${f(at)})`).join('; ');
    console.log(`| ${name}: the open's phases, ms (www/phases.js, page and worker, in the order they began; at: ms after the file was chosen) | ${marks}; plan stages (obstacles / visibility / search / total) ${(ph.stages ?? []).map(f).join(' / ')}; draw (app.render, median of 10) ${f(ph.draw)} |`);
    console.log(`| ${name}: CPU ms of the open by thread, file chosen → first path drawn (the renderer's threads, /proc) | ${r.cpu} |`);
    const w = r.warm;
    console.log(`| ${name}: the planning worker's warm-up before the file was chosen (worker.js: a 256-cell city opened and planned) | ${w ? `${f(w.ms)} ms in its steps, ended ${f(w.after)} ms after the first paint${w.message ? `; failed: ${w.message}` : ''}` : 'none (not ended within 60 s)'} |`);
    const p = r.phone;
    const phoneName = `${r.map} on a phone (${PHONE.viewport.width} × ${PHONE.viewport.height} CSS px, ${PHONE.deviceScaleFactor} device px a CSS px)`;
    if (p) {
      console.log(`| ${phoneName}: file chosen → first path drawn (target ≤ ${mark}) | ${f(p.firstPath)} ms, ${ok(p.firstPath, target)}; ${p.firstSummary} |`);
      console.log(`| ${phoneName}: the open's phases, ms | ${p.phases.marks.map(([n, ms, at]) => `${n} ${f(ms)} (at ${f(at)})`).join('; ')}; draw (app.render, median of 10) ${f(p.phases.draw)} |`);
    }
    console.log(`| ${name}: what the open moved | ${ph.obstacles} obstacles, ${ph.vertices} vertices; scene JSON ${(ph.sceneJson / 1024).toFixed(0)} KiB; plan arrays back ${(ph.arrays / 1024).toFixed(0)} KiB |`);
    console.log(`| ${name}: its longest problem, both ends moved → path drawn (target ≤ ${mark}) | ${f(r.longest)} ms, ${ok(r.longest, target)}; ${r.nodes} nodes; ${r.summary} |`);
    console.log(`| ${name}: goal dragged round a 15-px circle, compute + draw per frame, p50 / p95 / max (${t.length} of ${FRAMES} frames answered; target p95 ≤ 33 ms) | ${spread(t)} ms, ${ok(quantile(t, 0.95), 33)} |`);
    if (r.drag.mainTimes.length) console.log(`| ${name}: drag, main thread p50 / p95 / max; plan in the worker p50 / p95 / max | ${spread(r.drag.mainTimes)} ms; ${spread(r.drag.workerTimes)} ms |`);
    console.log(`| ${name}: drag, query graph builds | ${Object.entries(r.drag.kinds).map(([k, v]) => `${v} ${k}`).join(', ')} |`);
    const total = m.jsHeapPeak + m.wasm;
    console.log(`| ${name}: tab memory: JS heaps' peak, page + ${m.workers} worker(s) (Runtime.getHeapUsage over the DevTools protocol, ${m.heapSamples} samples 250 ms apart from the open to the end of the drag; the page's own peak / the workers'), + wasm memories (memory.buffer.byteLength of the page's and each worker's instance: a wasm memory never shrinks, so its size is its peak) (target ≤ 300 MB) | ${f(m.jsHeapPeak)} (${f(m.pageHeapPeak)} / ${f(m.workerHeapPeak)}) + ${f(m.wasm)} (${m.wasmEach.map(f).join(' + ')}) = ${f(total)} MB, ${ok(total, 300)} |`);
    console.log(`| ${name}: beside it, not judged: the page's JS heap used / total after the drag (Performance.getMetrics); ArrayBuffer backing stores (Runtime.getHeapUsage); the renderer processes' peak resident set (VmHWM: Chromium's own share in it too) | ${f(m.jsHeapUsed)} / ${f(m.jsHeapTotal)} MB; ${f(m.backing)} MB; ${f(m.rendererPeak)} MB |`);
    if (r.problems.length) console.log(`| ${name}: page problems | ${r.problems.join('; ')} |`);
  }
  try {
    const load = readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');
    console.log(`\nMachine load average after the big maps: ${load}.`);
  } catch {
    /* not Linux */
  }
} finally {
  await browser.close();
  await server.close();
}
