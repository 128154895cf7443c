// Editing an open map in the app: the corner simplification field re-opens it and an end
// moved under a chord still plans (issue 27); a drag of the goal on a map sends only its ends
// to the planning worker and re-plans over the kept mesh, a wall's corner moved sends the
// geometry again (issue 25). Opening maps is maps.test.mjs, planning on them
// maps-plan.test.mjs; the maps are made in maps-fixtures.mjs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  useServerAndBrowser,
  openReady,
  screenshot,
  settled,
  chooseMap,
  frames,
  summaryText,
  screenOf,
} from './harness.mjs';
import { W, H, roomPgm, pgmFile, yamlFile } from './maps-fixtures.mjs';

const site = useServerAndBrowser();

const open = (viewport) => openReady(site, viewport);

test('the corner simplification field re-opens the map; a start on free floor that a chord covers plans', async () => {
  const { page, problems, context } = await open();
  // The room with a 2 × 1 bump under its top wall at pixels (10, 2), (11, 2): the default
  // simplification's chord past the bump covers most of the free pixel (9, 2) beside it.
  const px = roomPgm();
  px[px.length - W * H + 2 * W + 10] = 0;
  px[px.length - W * H + 2 * W + 11] = 0;
  await chooseMap(page, [{ name: 'bump.pgm', mimeType: 'image/x-portable-graymap', buffer: px }]);
  const field = page.locator('#map-simplify');
  const limits = await page.evaluate(() => window.turnpath.limits.simplify);
  assert.equal(await field.inputValue(), String(limits.default));
  assert.equal(await field.getAttribute('max'), String(limits.max));
  const setStart = (p) =>
    page.evaluate((p) => {
      const e = window.turnpath.editor;
      e.nudge({ kind: 'start' }, p[0] - e.scene.start[0], p[1] - e.scene.start[1]);
    }, p);
  const pathText = /path \d+\.\d\d px$/;
  // Under the chord but on free floor: planned from the wall's edge in that pixel.
  await setStart([9.5, 2.5]);
  await settled(page);
  assert.match(await summaryText(page), pathText);
  assert.match(
    (await page.locator('#why-note').textContent()) ?? '',
    /^Planned the start from 0\.\d\d px away, on the wall's edge: the map's corner simplification covers/,
  );
  assert.equal(await page.locator('#why-note').getAttribute('class'), 'why-note info'); // not the alert colour
  await screenshot(page, 'maps-simplify-covered-start-1280');
  // In the bump's blocked pixel: refused, the wall named.
  await setStart([10.5, 2.5]);
  await settled(page);
  assert.match(await summaryText(page), /no path: the start is inside obstacle \d+$/);
  assert.equal(await page.locator('#why-note').getAttribute('class'), 'why-note');
  // At 0 the map re-opens from the same file (every free pixel whole), and the start stays.
  await setStart([9.5, 2.5]);
  await settled(page);
  const goal = await page.evaluate(() => window.turnpath.editor.scene.goal.slice());
  await field.fill('0');
  await field.dispatchEvent('change');
  await page.waitForFunction(() => /path \d+\.\d\d px$/.test(document.querySelector('#summary')?.textContent ?? ''));
  await settled(page);
  const s = await page.evaluate(() => window.turnpath.editor.scene);
  assert.deepEqual([s.start, s.goal], [[9.5, 2.5], goal]);
  assert.equal(await page.locator('#why-note').isVisible(), false);
  // Out of range: refused with the field's name and range, the value and the map kept.
  const before = await summaryText(page);
  await field.fill('3');
  await field.dispatchEvent('change');
  await page.waitForFunction(() => (document.querySelector('#alert')?.textContent ?? '').length > 0);
  assert.equal(
    await page.locator('#alert').textContent(),
    `Map corner simplification must be a number of px from ${limits.min} to ${limits.max}; it stays 0.`,
  );
  assert.equal(await field.inputValue(), '0');
  assert.equal(await summaryText(page), before);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a map plans over its mesh and a drawn scene over the query graph; a drag of the goal sends only its ends', async () => {
  const { page, problems, context } = await open();
  // The graph layers off (they ask for the whole graph): the engine answers the query alone.
  for (const id of ['#layer-visibility', '#layer-forbidden']) {
    if (await page.locator(id).isChecked()) await page.locator(id).uncheck();
  }
  await settled(page);
  const drawn = await page.evaluate(() => ({
    graph: window.turnpath.plan.graph,
    map: !!window.turnpath.editor.scene.map,
  }));
  assert.deepEqual(drawn, { graph: 'query', map: false }, 'a drawn scene plans over the query graph');
  await chooseMap(page, [pgmFile(), yamlFile]);
  // What the page posts to the planning worker from here on, and each plan's graph.
  await page.evaluate(() => {
    const app = window.turnpath;
    const seen = (window.__posts = { posts: /** @type {string[]} */ ([]), plans: /** @type {string[]} */ ([]) });
    const w = app.planner.getWorker();
    const post = w.postMessage.bind(w);
    w.postMessage = (m, t) => {
      if (m.type === 'plan') seen.posts.push(m.geometry ? 'geometry' : m.ends?.length === 4 ? 'ends' : 'neither');
      return post(m, t);
    };
    app.plannedHooks.push(() => seen.plans.push(`${app.plan.graph} ${app.plan.query}`));
  });
  const bands = () => {
    const p = window.turnpath.plan;
    return [
      p.obstacles.xy.length,
      p.obstacles.offsets.length,
      p.reshaped.length,
      p.inflated.xy.length,
      p.inflated.holeOf?.length,
    ];
  };
  const plan0 = await page.evaluate(() => ({
    graph: window.turnpath.plan.graph,
    reachable: window.turnpath.plan.reachable,
  }));
  assert.deepEqual(plan0, { graph: 'mesh', reachable: true }, 'a map plans over its navigation mesh');
  const bands0 = await page.evaluate(bands);
  // At margin 0 the mesh plans round the scene's own rings: the band is those rings, and the
  // merged obstacles (the obstacle stage, which the plan did not need) are not made for it.
  assert.ok(bands0[0] === 0 && bands0[1] === 1 && bands0[3] > 0, `the map's obstacles and band: ${bands0}`);
  // The goal dragged a few pixels a frame (the map's own ends lie on free floor).
  const goal = await page.evaluate(() => window.turnpath.editor.scene.goal);
  const [gx, gy] = await screenOf(page, goal);
  const px = await page.evaluate(() => window.turnpath.view.scale ?? 1);
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) {
    await page.mouse.move(gx - i * px, gy);
    await frames(page, 1);
  }
  await page.mouse.up();
  await settled(page);
  const dragged = await page.evaluate(() => ({
    ...window.__posts,
    goal: window.turnpath.editor.scene.goal,
    last: Array.from(window.turnpath.plan.path.slice(-2)),
    reachable: window.turnpath.plan.reachable,
  }));
  assert.ok(dragged.goal[0] < goal[0], `the goal moved: ${dragged.goal} from ${goal}`);
  assert.ok(dragged.posts.length > 0 && dragged.posts.every((k) => k === 'ends'), `posts ${dragged.posts}`);
  assert.ok(dragged.plans.length > 0, 'the drag was planned');
  for (const p of dragged.plans) assert.equal(p, 'mesh mesh reused', `a drag frame's plan: ${dragged.plans}`);
  assert.ok(dragged.reachable);
  assert.deepEqual(dragged.last, dragged.goal, 'the path ends at the dragged goal');
  // The worker left the obstacles' arrays out of those plans: the page kept the last ones.
  assert.deepEqual(await page.evaluate(bands), bands0, 'the drag frames draw the same obstacles and band');
  // A wall's corner moved: its geometry goes again, and the mesh is built again for it.
  await page.evaluate(() => {
    const app = window.turnpath;
    window.__posts.posts.length = window.__posts.plans.length = 0;
    app.editor.nudge({ kind: 'vertex', index: 0, vertex: 0 }, 0, 0.5);
  });
  await settled(page);
  await page.evaluate(() => {
    const e = window.turnpath.editor;
    e.nudge({ kind: 'goal', index: -1 }, -1, 0);
  });
  await settled(page);
  const edited = await page.evaluate(() => window.__posts);
  assert.deepEqual(edited.posts, ['geometry', 'ends'], 'an edit sends the geometry, the next drag of an end its ends');
  assert.deepEqual(edited.plans, ['mesh mesh', 'mesh mesh reused']);
  assert.deepEqual(problems, []);
  await context.close();
});
