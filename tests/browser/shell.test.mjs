// The app shell in headless Chromium: defaults from the engine (and the CLI's corners),
// keyboard editing, history and pasted links, offline, planning in the worker, the phone
// layout, calm defaults, and an axe-core accessibility check.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { useServerAndBrowser, openPage, screenshot, waitReady, frames, summaryText, screenOf } from './harness.mjs';
import { hexagonField } from './teach/scenes.js';

const site = useServerAndBrowser();

async function open(viewport, options) {
  if (options) {
    const context = await site.browser.newContext({ viewport, ...options });
    const page = await context.newPage();
    const problems = [];
    page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
    await page.goto(site.server.url);
    await waitReady(page);
    return { page, context, problems };
  }
  const o = await openPage(site.browser, site.server.url, viewport);
  await waitReady(o.page);
  return o;
}

/** Figure 9 with Learn open and its step-through five steps in (the phone's split view); the Step button. */
async function learnFigure9(page) {
  await page.selectOption('#example', 'figure9');
  await page.waitForFunction(() => /37\.43/.test(document.querySelector('#summary')?.textContent ?? ''));
  await page.getByRole('button', { name: 'Learn' }).click();
  await page.locator('#teach-step > summary').click();
  const step = page.getByRole('button', { name: 'Step', exact: true });
  for (let i = 0; i < 5; i++) await step.click();
  return step;
}

/** Wait until the planner has answered for the latest map. */
const settled = (page) => page.evaluate(() => window.turnpath.settled());

test('detection fields and layers start from the engine; the app finds the CLI’s corners by default', async () => {
  const { page, problems, context } = await open();
  const golden = JSON.parse(await readFile(new URL('../data/expected/table1.detect.json', import.meta.url), 'utf8'));
  const table1 = JSON.parse(await readFile(new URL('../data/table1.json', import.meta.url), 'utf8'));
  const r = await page.evaluate(async (objects) => {
    const wasm = await import('./pkg/turnpath.js');
    const limits = JSON.parse(wasm.detectLimits());
    const layers = JSON.parse(wasm.defaultLayers());
    const field = (id) => document.getElementById(id);
    const fields = Object.fromEntries(['p-k', 'p-c', 'p-radius'].map((id) => [id, [field(id).value, field(id).max]]));
    const boxes = Object.fromEntries(
      [...document.querySelectorAll('[data-layer]')].map((b) => [b.dataset.layer, b.checked]),
    );
    const app = window.turnpath;
    const xy = new Float64Array(objects.flat(2));
    const offsets = new Uint32Array(objects.length + 1);
    let n = 0;
    objects.forEach((p, i) => {
      n += p.length;
      offsets[i + 1] = n;
    });
    const rgba = app.engine.renderPolygons(xy, offsets, 320, 240, true);
    await app.detectImage({ type: 'rgba', rgba, width: 320, height: 240 });
    return { limits, layers, fields, boxes, obstacles: app.editor.scene.obstacles, ui: app.ui.detect };
  }, table1.objects);
  const { limits } = r;
  assert.deepEqual(r.fields, {
    'p-k': [String(limits.k.default), String(limits.k.max)],
    'p-c': [String(limits.c.default), String(limits.c.max)],
    'p-radius': [String(limits.radius.default), String(limits.radius.max)],
  });
  assert.equal(limits.c.default, 6, 'the one default C (the CLI’s)');
  assert.deepEqual(r.boxes, r.layers, 'the layer boxes start as Layers::default');
  // The golden file is the CLI's `turnpath detect` output on this picture (tests/wasm_api.rs checks it).
  const cli = golden.objects.map((o) => o.turning_points);
  assert.equal(r.obstacles.length, cli.length);
  r.obstacles.forEach((poly, i) => {
    assert.equal(poly.length, cli[i].length, `object ${i}: corner count`);
    poly.forEach((p, j) =>
      assert.ok(
        Math.hypot(p[0] - cli[i][j][0], p[1] - cli[i][j][1]) < 0.011,
        `object ${i} corner ${j}: ${p} vs ${cli[i][j]}`,
      ),
    );
  });
  assert.deepEqual(problems, []);
  await context.close();
});

test('keyboard: select start, goal, an obstacle and a corner; arrows move them; Delete and undo; ? lists the keys', async () => {
  const { page, problems, context } = await open();
  const scene = () => page.evaluate(() => structuredClone(window.turnpath.editor.scene));
  const s0 = await scene();
  await page.locator('#view').focus();
  await page.keyboard.press('n');
  assert.match(await page.locator('#hint').textContent(), /^Start/);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowDown');
  let s = await scene();
  assert.deepEqual(s.start, [s0.start[0] + 1, s0.start[1] + 10]);
  assert.equal(await page.locator('#item-select').inputValue(), JSON.stringify({ kind: 'start', index: -1 }));
  await page.keyboard.press('n');
  await page.keyboard.press('ArrowLeft');
  s = await scene();
  assert.deepEqual(s.goal, [s0.goal[0] - 1, s0.goal[1]]);
  await page.keyboard.press('n'); // obstacle 1
  await page.keyboard.press('Shift+ArrowRight');
  s = await scene();
  const r2 = (v) => Math.round(v * 100) / 100;
  s.obstacles[0].forEach((p, j) => assert.deepEqual(p, [r2(s0.obstacles[0][j][0] + 10), s0.obstacles[0][j][1]]));
  await page.keyboard.press('c'); // its first corner
  assert.match(await page.locator('#hint').textContent(), /corner 1/);
  await page.keyboard.press('ArrowUp');
  const s2 = await scene();
  assert.deepEqual(s2.obstacles[0][0], [s.obstacles[0][0][0], r2(s.obstacles[0][0][1] - 1)]);
  assert.deepEqual(s2.obstacles[0][1], s.obstacles[0][1], 'the other corners stay');
  await settled(page);
  assert.match(await summaryText(page), /path \d+\.\d\d px/);
  // Delete the obstacle (select it again with N after Shift+N), then undo.
  await page.keyboard.press('Escape');
  await page.keyboard.press('n');
  await page.keyboard.press('n');
  await page.keyboard.press('n');
  await page.keyboard.press('Delete');
  assert.equal((await scene()).obstacles.length, s0.obstacles.length - 1);
  await page.keyboard.press('Control+z');
  assert.equal((await scene()).obstacles.length, s0.obstacles.length);
  // The list in the panel selects too.
  await page.locator('#item-select').selectOption({ label: 'Goal' });
  assert.match(await page.locator('#hint').textContent(), /^Goal/);
  // The key sheet.
  await page.locator('#view').focus();
  await page.keyboard.press('?');
  assert.equal(await page.locator('#keys').evaluate((d) => d.open), true);
  assert.match(await page.locator('#keys').textContent(), /Arrows.*Shift/s);
  await page.keyboard.press('Escape');
  assert.equal(await page.locator('#keys').evaluate((d) => d.open), false);
  assert.deepEqual(problems, []);
  await context.close();
});

test('history: a new map is a history entry (Back and Forward restore it), a drag is not', async () => {
  const { page, problems, context } = await open();
  await page.waitForFunction(() => location.hash.length > 4);
  const length0 = await page.evaluate(() => history.length);
  await page.getByLabel('Example').selectOption('figure9');
  await page.waitForFunction(() => window.turnpath.editor.scene.obstacles.length !== 3);
  const fig9 = await page.evaluate(() => window.turnpath.editor.scene.obstacles.length);
  assert.equal(await page.evaluate(() => history.length), length0 + 1);
  // A drag replaces the entry.
  const goal = await page.evaluate(() => window.turnpath.editor.scene.goal);
  const [gx, gy] = await screenOf(page, goal);
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  await page.mouse.move(gx - 30, gy - 20, { steps: 5 });
  await page.mouse.up();
  await page.waitForTimeout(400);
  assert.equal(await page.evaluate(() => history.length), length0 + 1, 'a drag adds no entry');
  await page.goBack();
  await page.waitForFunction(() => window.turnpath.editor.scene.obstacles.length === 3);
  await page.goForward();
  await page.waitForFunction((n) => window.turnpath.editor.scene.obstacles.length === n, fig9);
  const moved = await page.evaluate(() => window.turnpath.editor.scene.goal);
  assert.notDeepEqual(moved, goal, 'Forward brings back the dragged map');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a link pasted into the address bar opens; a bad one alerts and keeps the map', async () => {
  const { page, problems, context } = await open();
  const code = await page.evaluate(() => {
    const app = window.turnpath;
    const scene = {
      ...app.editor.scene,
      obstacles: [
        [
          [100, 100],
          [200, 100],
          [150, 200],
        ],
      ],
    };
    return app.engine.encodeLink(JSON.stringify(scene), JSON.stringify(app.uiState()));
  });
  await page.evaluate((c) => {
    location.hash = c;
  }, code);
  await page.waitForFunction(() => window.turnpath.editor.scene.obstacles.length === 1);
  await page.evaluate(() => {
    location.hash = 'v1.not-a-link';
  });
  await page.waitForFunction(() => document.getElementById('alert').textContent.length > 0);
  assert.match(await page.locator('#alert').textContent(), /cannot be opened.*Your map stays/);
  assert.equal(await page.evaluate(() => window.turnpath.editor.scene.obstacles.length), 1);
  await page.waitForFunction((c) => location.hash === `#${c}`, code);
  assert.deepEqual(problems, []);
  await context.close();
});

test('offline: after one visit the site loads with the network cut', async () => {
  const { page, problems, context } = await open();
  await page.evaluate(() => navigator.serviceWorker.ready);
  await page.waitForFunction(() => !!navigator.serviceWorker.controller);
  const manifest = await page.evaluate(async () =>
    (await fetch(document.querySelector('link[rel=manifest]').href)).json(),
  );
  assert.equal(manifest.start_url, './');
  await context.setOffline(true);
  await page.reload();
  await waitReady(page);
  assert.match(await summaryText(page), /path \d+\.\d\d px/);
  // The CSP still stands in the page it serves.
  const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  assert.match(csp, /default-src 'self'; script-src 'self' 'wasm-unsafe-eval'/);
  assert.deepEqual(problems, []);
  await context.close();
});

/** n random small triangles on a w×h map (a plan that takes a while). */
function triangles(n, w = 4000, h = 4000) {
  let seed = 7;
  const rnd = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  const obstacles = [];
  for (let i = 0; i < n; i++) {
    const x = 20 + rnd() * (w - 40),
      y = 20 + rnd() * (h - 40);
    obstacles.push(
      [
        [x, y],
        [x + 8, y + 2],
        [x + 3, y + 9],
      ].map(([a, b]) => [Math.round(a * 100) / 100, Math.round(b * 100) / 100]),
    );
  }
  return { version: 1, width: w, height: h, start: [2, 2], goal: [w - 2, h - 2], obstacles, margin: 1 };
}

test('planning runs in the worker: a slow plan shows progress, the page keeps running, Cancel keeps the map', async () => {
  const { page, problems, context } = await open();
  await settled(page);
  const before = await page.evaluate(() => window.turnpath.plan.length);
  // The visibility layer kept on by hand, so the first plan builds the whole graph (slow);
  // a dense map's first plan would otherwise answer the query alone.
  await page.evaluate(() => window.turnpath.layersTouched.add('visibility'));
  await page.evaluate((s) => window.turnpath.editor.load(s, false), triangles(1500));
  await page.locator('#planning').waitFor({ state: 'visible', timeout: 5000 });
  // The main thread is free: animation frames keep coming while the worker plans.
  const ticks = await page.evaluate(
    () =>
      new Promise((ok) => {
        let n = 0;
        const t0 = performance.now();
        const step = () => (performance.now() - t0 > 300 ? ok(n) : (n++, requestAnimationFrame(step)));
        requestAnimationFrame(step);
      }),
  );
  assert.ok(ticks >= 8, `frames while planning: ${ticks}`);
  assert.equal(await page.evaluate(() => window.turnpath.plan.length), before, 'the last good plan stays meanwhile');
  const opened = await page.evaluate(() => JSON.stringify(window.turnpath.editor.scene));
  await page.getByRole('button', { name: 'Cancel' }).click();
  await page.locator('#planning').waitFor({ state: 'hidden' });
  assert.match(await page.locator('#notice').textContent(), /Planning cancelled: the map is kept/);
  // The map that was opened stays, without the old map's path, and the fresh worker holds it.
  assert.equal(await page.evaluate(() => JSON.stringify(window.turnpath.editor.scene)), opened);
  assert.equal(await page.evaluate(() => window.turnpath.plan), null);
  await page.waitForFunction(() => window.turnpath.planner.restored === 1500);
  assert.equal(await page.locator('#planning').isVisible(), false, 'the cancelled map is not planned again by itself');
  // The new worker plans: a small map opened after it gets its path.
  await page.selectOption('#example', 'figure9');
  await settled(page);
  assert.match(await summaryText(page), /path \d/);
  assert.deepEqual(problems, []);
  await context.close();
});

/** The panic hook's console line is the one problem, and it was meant. */
function onlyThePanic(problems, message) {
  const lines = problems.map((p) => p.replace(/:\d+\)$/, ')'));
  assert.deepEqual(lines, [`console.error: turnpath engine panicked: ${message} (at src/wasm/mod.rs)`]);
}

test('a panic in the planning worker is shown with its message; the worker restarts with the map and plans', async () => {
  const { page, problems, context } = await open();
  await settled(page);
  const before = await page.evaluate(() => ({
    scene: JSON.stringify(window.turnpath.editor.scene),
    length: window.turnpath.plan.length,
    worker: window.turnpath.planner.worker,
  }));
  await page.evaluate(() => window.turnpath.planner.debugPanic('test panic 4711'));
  await page.waitForFunction(() => /test panic 4711/.test(document.querySelector('#alert')?.textContent ?? ''));
  const alert = await page.locator('#alert').textContent();
  assert.match(alert, /^The engine stopped on an internal error: test panic 4711 \(at src\/wasm\/mod\.rs:\d+\)/);
  assert.match(alert, /restarted with this map/);
  await settled(page);
  const after = await page.evaluate(() => ({
    scene: JSON.stringify(window.turnpath.editor.scene),
    length: window.turnpath.plan?.length,
    restored: window.turnpath.planner.restored,
    fresh: window.turnpath.planner.worker !== null,
  }));
  assert.equal(after.scene, before.scene, 'the map is the same');
  assert.equal(after.length, before.length, 'the map is planned again in the new worker');
  assert.equal(after.restored, JSON.parse(before.scene).obstacles.length);
  // A plan after it still works: the goal moved, a new length.
  const moved = await page.evaluate(async () => {
    const app = window.turnpath;
    const s = structuredClone(app.editor.scene);
    s.goal = [s.goal[0] - 3, s.goal[1]];
    app.editor.load(s, false);
    await app.settled();
    return app.plan.length;
  });
  assert.ok(Number.isFinite(moved) && moved !== before.length, `${moved}`);
  onlyThePanic(problems, 'test panic 4711');
  await context.close();
});

test('a panic in the vision worker is shown with its message; the map stays and the next detection runs in a new worker', async () => {
  const { page, problems, context } = await open();
  await settled(page);
  const before = await page.evaluate(() => JSON.stringify(window.turnpath.editor.scene));
  await page.evaluate(() => window.turnpath.jobs.debugPanic('vision panic 808'));
  await page.waitForFunction(() => /vision panic 808/.test(document.querySelector('#alert')?.textContent ?? ''));
  assert.match(
    await page.locator('#alert').textContent(),
    /internal error: vision panic 808 \(at src\/wasm\/mod\.rs:\d+\)\. The image worker was restarted/,
  );
  const after = await page.evaluate(() => ({
    scene: JSON.stringify(window.turnpath.editor.scene),
    gone: window.turnpath.jobs.worker === null,
  }));
  assert.equal(after.scene, before, 'the map is the same');
  assert.ok(after.gone, 'the panicked worker was terminated');
  // The next detection runs in a fresh worker: the paper's Table 1 photo.
  await page.selectOption('#example', 'table1');
  await page.waitForFunction(() => /turning points/.test(document.querySelector('#summary')?.textContent ?? ''), null, {
    timeout: 20000,
  });
  assert.equal(await page.evaluate(() => window.turnpath.jobs.worker !== null), true);
  onlyThePanic(problems, 'vision panic 808');
  await context.close();
});

test('a panic of the page’s engine is shown and a new engine made with the map, which checks the next setting', async () => {
  const { page, problems, context } = await open();
  await settled(page);
  const r = await page.evaluate(async () => {
    const { debugPanic, messageOf, engines } = await import('./www/engine.js');
    const app = window.turnpath;
    const old = app.engine.engine;
    let message = '';
    try {
      debugPanic('page panic 99');
    } catch (e) {
      message = messageOf(e);
    }
    // The revived engine holds the map: a setting it checks is refused by it, with its field.
    let field = null;
    try {
      app.engine.update({ ...app.editor.scene, margin: -1 });
    } catch (e) {
      field = e.field;
    }
    return {
      message,
      alert: document.querySelector('#alert')?.textContent,
      replaced: app.engine.engine !== old,
      engines: { ...engines },
      field,
    };
  });
  assert.match(r.message, /internal error: page panic 99/);
  assert.match(r.alert ?? '', /page panic 99.*It was restarted with this map\./);
  assert.equal(r.replaced, true);
  assert.deepEqual([r.engines.made, r.engines.live], [2, 1]);
  assert.equal(r.field, 'margin');
  onlyThePanic(problems, 'page panic 99');
  await context.close();
});

test('the worker gets a map as flat arrays, its settings only when they change; a refused map is followed by a whole one', async () => {
  const { page, problems, context } = await open();
  const r = await page.evaluate(async () => {
    const app = window.turnpath;
    const planner = app.planner;
    const base = structuredClone(app.editor.scene);
    /** @type {{scene: boolean}[]} */
    const sent = [];
    const worker = planner.getWorker();
    const post = worker.postMessage.bind(worker);
    worker.postMessage = (m, o) => {
      if (m.type === 'plan') sent.push({ scene: m.scene !== null });
      return post(m, o);
    };
    const plan = async (scene) => {
      planner.request({ scene, forbidden: false, graph: false });
      await planner.idle();
      return { error: app.planError, length: app.plan.length };
    };
    const moved = (dx) => ({ ...base, goal: [base.goal[0] + dx, base.goal[1]] });
    const a = await plan({ ...base, margin: 3 }); // new settings: whole
    const b = await plan({ ...moved(-5), margin: 3 }); // only the goal moved: geometry
    const c = await plan({ ...base, margin: -1 }); // refused settings
    const d = await plan({ ...moved(-5), margin: -1 }); // the same settings: whole again, the same message
    const e = await plan({ ...moved(-10), margin: 3 });
    worker.postMessage = post;
    return { a, b, c, d, e, sent };
  });
  assert.deepEqual(
    r.sent.map((x) => x.scene),
    [true, false, true, true, true],
  );
  assert.equal(r.a.error, null);
  assert.equal(r.b.error, null);
  assert.match(r.c.error ?? '', /margin/);
  assert.equal(r.d.error, r.c.error);
  assert.equal(r.e.error, null);
  assert.ok(Number.isFinite(r.e.length) && r.e.length !== r.a.length);
  await settled(page);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a drag that moves every frame keeps drawing (a landed plan is drawn, not skipped)', async () => {
  const { page, problems, context } = await open();
  const goal = await page.evaluate(() => window.turnpath.editor.scene.goal);
  const [gx, gy] = await screenOf(page, goal);
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  await page.mouse.move(gx - 10, gy - 10, { steps: 3 });
  await page.evaluate(() => window.turnpath.settled());
  // A pointer that moves before every frame, as a hand does at 60 Hz.
  const r = await page.evaluate(async () => {
    const app = window.turnpath;
    const render = app.render.bind(app);
    let draws = 0;
    app.render = () => {
      draws++;
      render();
    };
    const [x0, y0] = app.input.pending ?? app.editor.scene.goal;
    for (let i = 1; i <= 60; i++) {
      await new Promise((ok) => requestAnimationFrame(() => ok(undefined)));
      app.input.pending = [x0 - i * 0.5, y0];
      app.requestCompute();
    }
    await app.settled();
    app.render = render;
    return { draws, goal: app.editor.scene.goal };
  });
  await page.mouse.up();
  assert.ok(r.draws >= 20, `${r.draws} draws in 60 moving frames`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a large scene file without width and height opens (no spread of its points)', async () => {
  const { page, problems, context } = await open();
  const s = triangles(40_000, 50_000, 50_000);
  delete s.width;
  delete s.height;
  await page.evaluate(async (text) => {
    const app = window.turnpath;
    await app.openFile(new File([text], 'big.json', { type: 'application/json' }));
    app.cancelPlan();
  }, JSON.stringify(s));
  const w = await page.evaluate(() => window.turnpath.editor.scene.width);
  // Loaded, with the extent of its points, or refused with the engine's one-line message.
  const alert = await page.locator('#alert').textContent();
  assert.ok(w > 45_000 || /cannot be planned/.test(alert), `width ${w}, alert ${alert}`);
  assert.doesNotMatch(alert, /call stack/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('phone: the header keeps its height and the canvas never moves during a drag; touch tips; readable Controls', async () => {
  const { page, problems, context } = await open({ width: 390, height: 844 }, { hasTouch: true, isMobile: true });
  const barH = await page.locator('.bar').evaluate((b) => b.getBoundingClientRect().height);
  // The buttons' row and the answer's own row of two lines (status.js), whatever it says.
  assert.ok(barH < 100, `header ${barH} px`);
  // Touch tips, and no tip about keys the phone does not have.
  for (const t of await page.locator('.tip-touch').all()) assert.equal(await t.isVisible(), true);
  for (const t of await page.locator('.tip-desktop').all()) assert.equal(await t.isVisible(), false);
  assert.equal(await page.locator('#item-note').isVisible(), false, 'no arrow-key tip');
  const top0 = await page.locator('#view').evaluate((c) => c.getBoundingClientRect().top);
  const goal = await page.evaluate(() => window.turnpath.editor.scene.goal);
  const [gx, gy] = await screenOf(page, goal);
  const tops = [];
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) {
    await page.mouse.move(gx - 6 * i, gy - 9 * i);
    await frames(page, 2);
    tops.push(await page.locator('#view').evaluate((c) => c.getBoundingClientRect().top));
  }
  await page.mouse.up();
  assert.deepEqual([...new Set(tops)], [top0], 'the canvas stays put');
  assert.equal(await page.locator('.bar').evaluate((b) => b.getBoundingClientRect().height), barH);
  const toggle = page.locator('#panel-toggle');
  await toggle.click();
  await toggle.hover();
  const [fg, bg] = await toggle.evaluate((b) => [getComputedStyle(b).color, getComputedStyle(b).backgroundColor]);
  assert.notEqual(fg, bg);
  assert.notEqual(bg, 'rgb(255, 255, 255)');
  // With the panel hidden the header keeps its height (it used to balloon).
  assert.equal(await page.locator('.bar').evaluate((b) => b.getBoundingClientRect().height), barH);
  await screenshot(page, 'shell-phone');
  assert.deepEqual(problems, []);
  await context.close();
});

test('phone: the header answer shortens to fit whole, the map grows when Controls hide, Learn keeps the map in view', async () => {
  for (const colorScheme of ['light', 'dark']) {
    const { page, problems, context } = await open(
      { width: 390, height: 844 },
      { hasTouch: true, isMobile: true, colorScheme },
    );
    // A long answer: a path of six digits before the point.
    const big = { version: 1, width: 200000, height: 150000, start: [10, 10], goal: [199990, 149990], margin: 1 };
    big.obstacles = [
      [
        [90000, 60000],
        [110000, 60000],
        [110000, 90000],
        [90000, 90000],
      ],
    ];
    await page.evaluate((sc) => window.turnpath.editor.load(sc, false), big);
    await settled(page);
    await frames(page, 2);
    const fit = await page.locator('#summary').evaluate((e) => ({
      text: e.innerText,
      over: e.scrollWidth > e.clientWidth,
      title: e.title,
    }));
    assert.equal(fit.over, false, `the summary fits: ${JSON.stringify(fit)}`);
    assert.match(fit.text, /\d+\.\d\d( px)?$/, 'ends in a whole number');
    assert.match(fit.title, /path \d+\.\d\d px/, 'the full text is its tooltip');
    // Controls hidden: the map takes the screen below the header.
    const before = (await page.locator('#view').boundingBox()).height;
    await page.locator('#panel-toggle').click();
    await frames(page, 2);
    const grown = await page.locator('#view').boundingBox();
    const bar = await page.locator('.bar').boundingBox();
    assert.ok(grown.height > before + 150, `${before} → ${grown.height}`);
    assert.ok(
      Math.abs(grown.y + grown.height - 844) <= 1 && Math.abs(grown.y - (bar.y + bar.height)) <= 1,
      JSON.stringify(grown),
    );
    await page.locator('#panel-toggle').click();
    // Learn: the map stays on screen while the search is stepped below it.
    const step = await learnFigure9(page);
    const map = await page.locator('#view').boundingBox();
    assert.ok(map.y >= 0 && map.y + map.height <= 844 && map.height >= 200, `map in view: ${JSON.stringify(map)}`);
    const stepBox = await step.boundingBox();
    assert.ok(
      stepBox.y >= map.y + map.height && stepBox.y + stepBox.height <= 844,
      `Step in view: ${JSON.stringify(stepBox)}`,
    );
    assert.match(await page.locator('#teach-step .teach-counter').textContent(), /^Step 5 of/);
    await screenshot(page, `phone-learn-${colorScheme}`);
    assert.deepEqual(problems, []);
    await context.close();
  }
});

test('calm defaults: summary first, timings behind a toggle, dark mode, dense layers off with a note, Learn in the top bar, live hover hint', async () => {
  const { page, problems, context } = await open();
  assert.equal(await page.locator('#timings').isVisible(), false);
  await page.locator('#timings-box summary').click();
  await page.waitForFunction(() => /plan \d/.test(document.getElementById('timings').textContent));
  assert.equal(await page.evaluate(() => getComputedStyle(document.documentElement).colorScheme), 'light dark');
  // Learn from the top bar.
  await page.getByRole('button', { name: 'Learn' }).click();
  assert.equal(await page.locator('#teach').evaluate((d) => d.open), true);
  assert.equal(await page.locator('#teach > summary').isVisible(), true);
  const inView = await page
    .locator('#teach > summary')
    .evaluate((e) => e.getBoundingClientRect().bottom <= innerHeight);
  assert.ok(inView);
  // The hover hint after a drag shows the new coordinates.
  const goal = await page.evaluate(() => window.turnpath.editor.scene.goal);
  const [gx, gy] = await screenOf(page, goal);
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  await page.mouse.move(gx - 40, gy - 30, { steps: 4 });
  await page.mouse.up();
  await frames(page, 2);
  const g = await page.evaluate(() => window.turnpath.editor.scene.goal);
  assert.equal(
    await page.locator('#hint').textContent(),
    `Goal (${g[0].toFixed(1)}, ${g[1].toFixed(1)}): drag to move`,
  );
  // A dense map: 80 hexagons, 480 corners.
  const dense = hexagonField(80, 9, 1000, 1000);
  await page.evaluate((s) => window.turnpath.editor.load(s, false), dense);
  await settled(page);
  assert.equal(await page.locator('#layer-visibility').isChecked(), false);
  assert.match(
    await page.locator('#dense-note').textContent(),
    /nodes: the visibility graph and forbidden paths start off/,
  );
  await page.locator('#layer-visibility').check();
  await settled(page);
  assert.equal(await page.locator('#layer-visibility').isChecked(), true, 'a layer the user turned on stays on');
  assert.deepEqual(problems, []);
  await context.close();
  // Dark mode uses the same variables, darker.
  const dark = await open({ width: 1280, height: 800 }, { colorScheme: 'dark' });
  const bg = await dark.page.evaluate(() => getComputedStyle(document.querySelector('.panel')).backgroundColor);
  assert.equal(bg, 'rgb(17, 24, 39)');
  await screenshot(dark.page, 'shell-dark');
  await dark.context.close();
});

test('accessibility: axe-core finds no moderate, serious or critical violations (desktop and phone, light and dark, Learn, presenting)', async () => {
  const source = await readFile(new URL('../../node_modules/axe-core/axe.min.js', import.meta.url), 'utf8');
  const desktop = { width: 1280, height: 800 };
  const phone = { width: 390, height: 844 };
  /** Presenting Figure 9's search, five steps in; with `keys`, the "?" sheet open over it. */
  const presenting = (keys) => async (page) => {
    await page.waitForFunction(() => !!document.querySelector('.teach'));
    await page.locator('#present').click();
    await page.waitForSelector('body.tp-present .teach-dock .teach-stepper');
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    if (keys) {
      await page.keyboard.press('?');
      await page.waitForFunction(() => document.querySelector('#keys').open);
    }
  };
  const learning = async (page) => {
    await page.waitForFunction(() => !!document.querySelector('.teach'));
    await learnFigure9(page);
  };
  const cases = [];
  for (const colorScheme of ['light', 'dark']) {
    const touch = { hasTouch: true, isMobile: true, colorScheme };
    cases.push([desktop, { colorScheme }, null, ''], [phone, touch, null, '']);
    cases.push([desktop, { colorScheme }, presenting(false), 'presenting']);
    cases.push([desktop, { colorScheme }, presenting(true), 'presenting, keys sheet']);
    cases.push([desktop, { colorScheme }, learning, 'Learn'], [phone, touch, learning, 'Learn']);
  }
  for (const [viewport, options, setup, what] of cases) {
    const { page, context } = await open(viewport, options);
    if (setup) await setup(page);
    // Evaluated through the debugger protocol, so the page's CSP (no inline scripts) stands.
    await page.evaluate(source);
    const found = await page.evaluate(async () => {
      const r = await window.axe.run(document, { resultTypes: ['violations'] });
      return r.violations
        .filter((v) => v.impact !== 'minor')
        .map(
          (v) =>
            `${v.id}: ${v.nodes
              .slice(0, 3)
              .map((n) => n.target.join(' '))
              .join(', ')}`,
        );
    });
    assert.deepEqual(found, [], `${viewport.width} px, ${options.colorScheme}${what ? `, ${what}` : ''}`);
    await context.close();
  }
});
