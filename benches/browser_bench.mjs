// Browser benchmark (not a test): the built site (dist/) in headless Chromium on loopback.
//  1. first useful paint of the default map: navigation start → engine loaded, Case 2
//     planned and drawn (median of 5 fresh page loads);
//  2. dragging one vertex of a 1,000-vertex scene for 120 frames: compute + draw time of
//     each animation frame as the app measures it (engine.set_geometry + plan + read-back
//     + canvas draw), p50 / p95 / max.
// Prints one Markdown section on stdout. Run after `make dist`: node benches/browser_bench.mjs
import { readFileSync } from 'node:fs';
import { serveDist, launch, openPage, waitReady, frames, screenOf } from '../tests/browser/harness.mjs';

const LOADS = 5;
const FRAMES = Number(process.env.FRAMES ?? 120);

/** 100 decagons (10 vertices each) on a 10 × 10 grid: 1,000 vertices. */
function bigScene() {
  const obstacles = [];
  for (let i = 0; i < 10; i++) {
    for (let j = 0; j < 10; j++) {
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
    version: 1, width: 1100, height: 1000, start: [5, 5], goal: [1095, 995], obstacles, convexify: true,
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

const server = await serveDist('/');
const browser = await launch();
try {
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

  // 2. Drag a vertex in a 1,000-vertex scene.
  const { page, context, problems } = await openPage(browser, server.url);
  await waitReady(page);
  const scene = bigScene();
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
  // A vertex of the obstacle in the middle of the map.
  const target = scene.obstacles[55][0];
  const [x0, y0] = await screenOf(page, target);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.evaluate(() => {
    const app = window.turnpath;
    app.frameTimes.length = 0;
    if (app.mainTimes) app.mainTimes.length = app.workerTimes.length = 0;
    app.buildKinds = [];
    app.plannedHooks.push(() => app.buildKinds.push(app.plan.build));
  });
  for (let i = 1; i <= FRAMES; i++) {
    const a = (2 * Math.PI * i) / FRAMES;
    await page.mouse.move(x0 + 40 * Math.sin(a), y0 + 25 * (1 - Math.cos(a)));
    await frames(page, 1);
  }
  await page.mouse.up();
  await frames(page, 2);
  await page.evaluate(() => window.turnpath.settled?.());
  const times = await page.evaluate(() => window.turnpath.frameTimes.slice());
  // Plans run in a worker: the main thread's own share of a drag frame, and the plan's time there.
  const mainTimes = await page.evaluate(() => window.turnpath.mainTimes?.slice() ?? []);
  const workerTimes = await page.evaluate(() => window.turnpath.workerTimes?.slice() ?? []);
  const planTimes = await page.evaluate(() => window.turnpath.lastTimings.plan);
  const kinds = await page.evaluate(() => {
    /** @type {Record<string, number>} */
    const n = {};
    for (const k of window.turnpath.buildKinds) n[k] = (n[k] ?? 0) + 1;
    return n;
  });
  await context.close();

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
  console.log('');
  let load = '';
  try { load = readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' '); } catch { /* not Linux */ }
  if (load) console.log(`Machine load average during the run: ${load} (these figures scale with it).`);
  console.log(`Before the drag: ${summary0}.${problems.length ? ` Page problems: ${problems.join('; ')}` : ''}`);
} finally {
  await browser.close();
  await server.close();
}
