// The map's static layer (www/layercache.js, keyed in www/render.js `staticKey`): while only the ends, the hover or an
// overlay change, a frame blits the layers drawn before the path instead of painting them
// again. Its picture must be the one painting gives, pixel for pixel: the canvas as the app
// drew it, and drawn again from the cache, against drawn with the cache switched off (both
// canvases' pixels read), after a drag of the goal (and during it), after an obstacle edit
// and its undo, after a zoom and a pan, after layer toggles; on the default scene and on a
// map at a phone's dpr 3. And the cache is used: a drag's frames blit (the counters), a pan
// does not pay for copies it never uses.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  useServerAndBrowser,
  openReady,
  waitReady,
  settled,
  frames,
  screenOf,
  chooseMap,
  screenshot,
} from './harness.mjs';

const site = useServerAndBrowser();

/**
 * In one task (nothing lands between): the canvas as the app last drew it, then drawn twice
 * with the cache (the second from its pixels: the first keeps them when the key held), then
 * once with the cache off; the pixels that differ from that last picture, and whether the
 * cached draw blitted. The canvas is left as the app draws it.
 * @param {import('playwright-core').Page} page
 */
async function pictures(page) {
  return page.evaluate(async () => {
    const { staticCache } = await import(new URL('www/layercache.js', document.baseURI).href);
    const app = /** @type {any} */ (window).turnpath;
    const c = app.canvas;
    const g = c.getContext('2d');
    const read = () => g.getImageData(0, 0, c.width, c.height).data;
    /** Pixels whose colour differs. @param {Uint8ClampedArray} a @param {Uint8ClampedArray} b */
    const differ = (a, b) => {
      let n = 0;
      for (let i = 0; i < a.length; i += 4)
        if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2] || a[i + 3] !== b[i + 3]) n++;
      return n;
    };
    const drawn = read();
    app.render();
    const blits = staticCache.blits;
    app.render();
    const blitted = staticCache.blits > blits;
    const cached = read();
    staticCache.enabled = false;
    app.render();
    const painted = read();
    staticCache.enabled = true;
    app.render();
    let h = 0x811c9dc5;
    for (let i = 0; i < painted.length; i++) h = Math.imul(h ^ painted[i], 16777619);
    return {
      drawn: differ(drawn, painted),
      cached: differ(cached, painted),
      blitted,
      hash: h >>> 0,
      pixels: painted.length / 4,
    };
  });
}

/**
 * The app's frame and the cached draw equal the painted one; the cached draw blitted.
 * Returns the painted picture's hash. @param {import('playwright-core').Page} page @param {string} what
 */
async function assertExact(page, what) {
  const p = await pictures(page);
  assert.ok(p.blitted, `${what}: the second draw used the cache`);
  assert.equal(p.cached, 0, `${what}: ${p.cached} of ${p.pixels} pixels blitted differ from painted`);
  assert.equal(p.drawn, 0, `${what}: ${p.drawn} of ${p.pixels} pixels of the app's own frame differ from painted`);
  return p.hash;
}

/** The cache's counters. @param {import('playwright-core').Page} page */
const counters = (page) =>
  page.evaluate(async () => {
    const { staticCache } = await import(new URL('www/layercache.js', document.baseURI).href);
    return { copies: staticCache.copies, blits: staticCache.blits };
  });

/**
 * Press on the goal, move it `n` frames along a small line, settle with the button held
 * (`during` checks the picture mid-drag), then let go and settle.
 * @param {import('playwright-core').Page} page @param {number} n @param {() => Promise<unknown>} [during]
 */
async function dragGoal(page, n, during) {
  const goal = await page.evaluate(() => /** @type {any} */ (window).turnpath.editor.scene.goal);
  const [x, y] = await screenOf(page, goal);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= n; i++) {
    await page.mouse.move(x - 2 * i, y - i);
    await frames(page, 1);
  }
  await settled(page);
  await during?.();
  await page.mouse.up();
  await settled(page);
}

/** Set a layer's checkbox and wait for the plan it asks for. @param {import('playwright-core').Page} page */
async function layer(page, /** @type {string} */ id, /** @type {boolean} */ on) {
  const box = page.locator(`#layer-${id}`);
  if ((await box.isChecked()) !== on) await box.setChecked(on);
  await settled(page);
}

/** Turn the graph layers off: the plan's graph is not drawn then, so a drag's frames blit. @param {import('playwright-core').Page} page */
async function graphOff(page) {
  await layer(page, 'visibility', false);
  await layer(page, 'forbidden', false);
}

/** The map canvas's middle, in page coordinates. @param {import('playwright-core').Page} page */
const middle = (page) =>
  page.evaluate(() => {
    const r = /** @type {any} */ (window).turnpath.canvas.getBoundingClientRect();
    return [r.left + r.width / 2, r.top + r.height / 2];
  });

test('the static layer blits the picture painting gives: a drawn scene, graph on and off, during and after a goal drag', async () => {
  const { page, problems, context } = await openReady(site);
  await settled(page);
  await assertExact(page, 'the default scene, its graph layer on');
  await dragGoal(page, 8, () => assertExact(page, 'mid-drag, graph on'));
  await assertExact(page, 'after the drag, graph on');
  await graphOff(page);
  await assertExact(page, 'graph off');
  const before = await counters(page);
  await dragGoal(page, 8, () => assertExact(page, 'mid-drag, graph off'));
  const after = await counters(page);
  assert.ok(after.blits - before.blits >= 8, `the drag's frames blitted (${after.blits - before.blits} blits)`);
  await assertExact(page, 'after the drag, graph off');
  // The hover of a marker redraws over the cache too.
  const goal = await page.evaluate(() => /** @type {any} */ (window).turnpath.editor.scene.goal);
  const [gx, gy] = await screenOf(page, goal);
  await page.mouse.move(gx, gy);
  await frames(page, 2);
  await assertExact(page, 'the goal hovered');
  await screenshot(page, 'drawcache-scene-1280');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a layer toggled, a zoom and a pan: each frame after them is the painted one, and a pan copies nothing', async () => {
  const { page, problems, context } = await openReady(site);
  await graphOff(page);
  const base = await assertExact(page, 'graph off');
  // Layers the static picture draws and no plan depends on: only the cache's key sees them.
  await layer(page, 'margin', false);
  const noBand = await assertExact(page, 'the band off');
  assert.notEqual(noBand, base, 'the band layer changed the picture');
  await layer(page, 'obstacles', false);
  assert.notEqual(await assertExact(page, 'the obstacles off'), noBand, 'the obstacles layer changed the picture');
  await layer(page, 'obstacles', true);
  await layer(page, 'margin', true);
  assert.equal(await assertExact(page, 'both back on'), base, 'the picture with both layers back');
  // A zoom by the wheel at the middle.
  const [mx, my] = await middle(page);
  await page.mouse.move(mx, my);
  await page.mouse.wheel(0, -240);
  await frames(page, 2);
  const zoomed = await assertExact(page, 'zoomed in');
  assert.notEqual(zoomed, base, 'the zoom changed the picture');
  // A pan by the middle button: every frame a new view, so none is copied.
  const before = await counters(page);
  await page.mouse.down({ button: 'middle' });
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(mx + 6 * i, my + 3 * i);
    await frames(page, 1);
  }
  await page.mouse.up({ button: 'middle' });
  await frames(page, 2);
  const after = await counters(page);
  assert.ok(after.copies - before.copies <= 1, `a pan of 10 frames copied ${after.copies - before.copies} times`);
  assert.notEqual(await assertExact(page, 'panned'), zoomed, 'the pan changed the picture');
  // Back to the fitted view: the first picture again.
  await page.keyboard.press('0');
  await frames(page, 2);
  assert.equal(await assertExact(page, 'fitted again'), base, 'fit gives the first picture back');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a map with the graph layer on: the cache is exact on a phone viewport at dpr 3, during and after a drag', async () => {
  // A phone: 390 × 700 CSS px at three device pixels each (the cache is device pixels).
  const context = await site.browser.newContext({ viewport: { width: 390, height: 700 }, deviceScaleFactor: 3 });
  const page = await context.newPage();
  /** @type {string[]} */
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  await page.goto(site.server.url);
  await waitReady(page);
  assert.equal(await page.evaluate(() => /** @type {any} */ (window).turnpath.view.dpr), 3);
  // A 40 × 30 grid with a few blocks: few enough corners for the graph layers to stay on.
  const rows = [];
  for (let y = 0; y < 30; y++) {
    let row = '';
    for (let x = 0; x < 40; x++) row += x % 10 >= 4 && x % 10 < 7 && y % 12 >= 3 && y % 12 < 9 ? '@' : '.';
    rows.push(row);
  }
  const grid = `type octile\nheight 30\nwidth 40\nmap\n${rows.join('\n')}\n`;
  await chooseMap(page, [{ name: 'blocks.map', mimeType: 'text/plain', buffer: Buffer.from(grid) }]);
  await layer(page, 'visibility', true);
  assert.ok(
    await page.evaluate(() => /** @type {any} */ (window).turnpath.plan.visible.length > 0),
    'the graph is drawn',
  );
  await assertExact(page, 'a map, graph on');
  await dragGoal(page, 6, () => assertExact(page, 'a map, mid-drag'));
  await assertExact(page, 'a map, after the drag');
  await screenshot(page, 'drawcache-map-390');
  assert.deepEqual(problems, []);
  await context.close();
});

test('an obstacle moved after a drag is drawn where it went, and back after undo (the edit invalidates the cache)', async () => {
  const { page, problems, context } = await openReady(site);
  await graphOff(page);
  await dragGoal(page, 6);
  const painted = await assertExact(page, 'after the drag');
  // Obstacle 0 (the default map's triangle, 104 px wide) moved 120 px right: the point
  // inside it (its corners' mean) is uncovered.
  const at = await page.evaluate(() => {
    const app = /** @type {any} */ (window).turnpath;
    const o = app.editor.scene.obstacles[0];
    const ring = Array.isArray(o) ? o : o.outer;
    const cx = ring.reduce((/** @type {number} */ a, /** @type {number[]} */ p) => a + p[0], 0) / ring.length;
    const cy = ring.reduce((/** @type {number} */ a, /** @type {number[]} */ p) => a + p[1], 0) / ring.length;
    return [cx, cy];
  });
  const pixel = () =>
    page.evaluate(([x, y]) => {
      const app = /** @type {any} */ (window).turnpath;
      const [sx, sy] = app.view.toScreen(x, y);
      const k = app.view.dpr;
      return Array.from(app.canvas.getContext('2d').getImageData(Math.round(sx * k), Math.round(sy * k), 1, 1).data);
    }, at);
  const was = await pixel();
  await page.evaluate(() => /** @type {any} */ (window).turnpath.editor.nudge({ kind: 'obstacle', index: 0 }, 120, 0));
  await settled(page);
  assert.notEqual(await assertExact(page, 'after the edit'), painted, 'the edit changed the picture');
  assert.notDeepEqual(await pixel(), was, 'the moved obstacle no longer covers the point');
  await page.evaluate(() => /** @type {any} */ (window).turnpath.editor.undo());
  await settled(page);
  assert.equal(await assertExact(page, 'after undo'), painted, 'undo gives the picture before the edit back');
  assert.deepEqual(problems, []);
  await context.close();
});
