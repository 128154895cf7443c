// Opening a map file (issue 25 item 4): the import runs once, in the planning worker, which
// then holds the scene it made, so the page neither imports nor checks it and the first
// plan sends no geometry back; on a dense map the worker plans it at once, unasked, and the
// page takes that plan as its first; a broken file after it, undo and an edit keep the
// worker's map and the page's the same; the worker's warm-up (a map of its own, planned
// before any file is chosen) leaves the page's map its own. The grids are made here.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useServerAndBrowser, openReady, settled, chooseMap, summaryText } from './harness.mjs';

const site = useServerAndBrowser();

/** A Moving AI grid `w` × `h` cells: a walled room with a pillar and a wall with a door at `door`. */
function grid(w, h, door) {
  const rows = [];
  for (let y = 0; y < h; y++) {
    let r = '';
    for (let x = 0; x < w; x++) {
      const edge = x === 0 || y === 0 || x === w - 1 || y === h - 1;
      const wall = x === w >> 1 && Math.abs(y - door) > 1;
      const pillar = x >= 4 && x < 7 && y >= 4 && y < 7;
      r += edge || wall || pillar ? '@' : '.';
    }
    rows.push(r);
  }
  return {
    name: `room${w}.map`,
    mimeType: 'text/plain',
    buffer: Buffer.from(`type octile\nheight ${h}\nwidth ${w}\nmap\n${rows.join('\n')}\n`),
  };
}

/** A Moving AI grid `w` × `h` cells of one-cell pillars every third cell: four corners each, a dense map. */
function pillars(w, h) {
  const rows = [];
  for (let y = 0; y < h; y++) {
    let r = '';
    for (let x = 0; x < w; x++) r += x % 3 === 1 && y % 3 === 1 ? '@' : '.';
    rows.push(r);
  }
  return {
    name: `pillars${w}.map`,
    mimeType: 'text/plain',
    buffer: Buffer.from(`type octile\nheight ${h}\nwidth ${w}\nmap\n${rows.join('\n')}\n`),
  };
}

/** Record the types of the messages the page posts to its planning worker (in `window.posted`). */
async function recordPosts(page) {
  await page.evaluate(() => {
    const w = window.turnpath.planner.getWorker();
    const post = w.postMessage.bind(w);
    window.posted = [];
    w.postMessage = (m, t) => {
      window.posted.push(m.type);
      return post(m, t);
    };
  });
}

/** The `open:` measures (www/phases.js) of the page and of every worker, by name. */
async function measures(page) {
  const read = () =>
    performance
      .getEntriesByType('measure')
      .filter((m) => m.name.startsWith('open:'))
      .map((m) => m.name.slice(6));
  const all = { page: await page.evaluate(read), workers: /** @type {string[]} */ ([]) };
  for (const w of page.workers()) all.workers.push(...(await w.evaluate(read).catch(() => [])));
  return all;
}

async function clearMeasures(page) {
  await page.evaluate(() => performance.clearMeasures());
  for (const w of page.workers()) await w.evaluate(() => performance.clearMeasures()).catch(() => {});
}

const count = (list, name) => list.filter((n) => n === name).length;

test('a map is imported and checked once, in the planning worker, and its first plan sends no geometry', async () => {
  const { page, problems, context } = await openReady(site);
  await clearMeasures(page);
  await chooseMap(page, [grid(40, 24, 18)]);
  const m = await measures(page);
  // The page asked the worker and loaded what came back; it imported and checked nothing.
  assert.equal(count(m.page, 'the map imported and checked in the planning worker'), 1, JSON.stringify(m));
  assert.ok(!m.page.some((n) => /Rust import|engine\.update|structured clone/.test(n)), JSON.stringify(m));
  // The file went to the worker as it was, and was read there, not on the page.
  assert.equal(count(m.workers, 'read the file (in the worker)'), 1, JSON.stringify(m));
  assert.ok(!m.page.some((n) => /read the file/.test(n)), JSON.stringify(m));
  // The worker read the file once and took its scene once: the plan that followed sent none.
  assert.equal(count(m.workers, 'the file → scene in the worker (Rust import, check, JSON)'), 1, JSON.stringify(m));
  assert.equal(count(m.workers, 'worker takes the scene (its importer kept it; set_ends)'), 1, JSON.stringify(m));
  assert.equal(count(m.workers, 'worker takes the scene (JSON + set_scene)'), 0, JSON.stringify(m));
  // Its plan at once (as a dense map's first plan), then the page's with the layers of a map this small.
  assert.equal(count(m.workers, 'worker plans and reads the arrays'), 2, JSON.stringify(m));
  const s = await page.evaluate(() => window.turnpath.editor.scene);
  assert.deepEqual([s.width, s.height, s.map, s.margin, s.units], [80, 48, true, 0, 'cell']);
  assert.match(await summaryText(page), /path \d+\.\d\d cells \(\d+\.\d\d px\)$/);
  // The path goes through the door: the worker planned the map the page shows.
  const path = await page.evaluate(() => Array.from(window.turnpath.plan.path));
  const door = [];
  for (let i = 0; i + 1 < path.length / 2; i++) {
    const [x0, y0, x1, y1] = path.slice(2 * i, 2 * i + 4);
    if ((x0 - 40) * (x1 - 40) <= 0 && x0 !== x1) door.push(y0 + ((40 - x0) * (y1 - y0)) / (x1 - x0));
  }
  assert.ok(door.length > 0 && door.every((y) => y >= 34 && y <= 40), `${door} ${path}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a dense map is planned in the worker at once: the page asks no plan of it, and its path is the map shown', async () => {
  const { page, problems, context } = await openReady(site);
  await clearMeasures(page);
  await recordPosts(page);
  await chooseMap(page, [pillars(60, 45)]);
  // The open, the page's key for the scene it parsed; no plan asked (the worker's was taken).
  assert.deepEqual(await page.evaluate(() => window.posted), ['open', 'key']);
  const m = await measures(page);
  assert.equal(count(m.workers, 'worker plans and reads the arrays'), 1, JSON.stringify(m));
  for (const name of [
    'the scene posted back to the page',
    'the scene JSON parsed on the page',
    'the plan posted back to the page',
    'the first draw with the path (app.render)',
  ])
    assert.equal(count(m.page, name), 1, `${name}: ${JSON.stringify(m)}`);
  const app = await page.evaluate(() => ({
    nodes: window.turnpath.editor.scene.obstacles.reduce(
      (n, o) => n + (Array.isArray(o) ? o.length : o.outer.length),
      2,
    ),
    layers: [window.turnpath.ui.layers.visibility, window.turnpath.ui.layers.forbidden],
    ends: window.turnpath.planEnds,
    scene: [...window.turnpath.editor.scene.start, ...window.turnpath.editor.scene.goal],
    graph: window.turnpath.plan.graph,
  }));
  assert.ok(app.nodes > 300, `${app.nodes} nodes`);
  assert.deepEqual(app.layers, [false, false], 'the dense layers turned off, as the worker guessed');
  assert.deepEqual(app.ends, app.scene, 'the plan is of the ends shown');
  assert.equal(app.graph, 'mesh');
  assert.match(await summaryText(page), /path \d+\.\d\d cells/);
  // A drag of the goal after it sends the ends alone (the worker took the page's key).
  const moved = await page.evaluate(async () => {
    const app = window.turnpath;
    window.posted.length = 0;
    app.editor.nudge({ kind: 'goal', index: -1 }, -3, 0);
    await app.settled();
    return {
      posted: window.posted,
      ends: app.planEnds,
      goal: app.editor.scene.goal,
      alert: document.querySelector('#alert')?.textContent ?? '',
    };
  });
  assert.deepEqual(moved.posted, ['plan']);
  assert.deepEqual(moved.ends.slice(2), moved.goal);
  assert.equal(moved.alert, '');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a map that is not dense is planned with the layers shown: the worker’s guess is not taken', async () => {
  const { page, problems, context } = await openReady(site);
  await recordPosts(page);
  await chooseMap(page, [grid(40, 24, 18)]);
  assert.deepEqual(await page.evaluate(() => window.posted), ['open', 'key', 'plan']);
  const p = await page.evaluate(() => ({
    graph: window.turnpath.plan.graph,
    edges: window.turnpath.plan.visible.length,
  }));
  assert.equal(p.graph, 'full', 'the visibility layer is on: the whole graph');
  assert.ok(p.edges > 0);
  assert.deepEqual(problems, []);
  await context.close();
});

test('after an opened map, a broken file, undo and an edit keep the page and the planning worker on one map', async () => {
  const { page, problems, context } = await openReady(site);
  await chooseMap(page, [grid(40, 24, 18)]);
  const first = await summaryText(page);
  await chooseMap(page, [grid(30, 20, 4)]);
  await page.waitForFunction(() => window.turnpath.editor.scene.width === 60);
  await settled(page);
  const second = await summaryText(page);
  assert.notEqual(second, first);
  // A broken grid: the engine's message naming the row, the second map kept and still planned.
  const bad = Buffer.from('type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n');
  await page.locator('#open-map').setInputFiles([{ name: 'bad.map', mimeType: 'text/plain', buffer: bad }]);
  await page.waitForFunction(() => (document.querySelector('#alert')?.textContent ?? '').length > 0);
  const alert = (await page.locator('#alert').textContent()) ?? '';
  assert.match(alert, /“bad\.map” cannot be opened as a map: .*row 1, column 1.*\. The map is unchanged\./);
  await page.evaluate(() => window.turnpath.alert(''));
  await settled(page);
  assert.equal(await summaryText(page), second);
  // An edit after the refusal: the worker still holds the second map (the goal moves on it).
  const moved = await page.evaluate(async () => {
    const app = window.turnpath;
    const g = app.editor.scene.goal;
    app.editor.nudge({ kind: 'goal', index: -1 }, -4, 0);
    await app.settled();
    return {
      goal: app.editor.scene.goal,
      was: g,
      ends: app.planEnds,
      alert: document.querySelector('#alert')?.textContent ?? '',
    };
  });
  assert.equal(moved.alert, '');
  assert.deepEqual(moved.ends.slice(2), moved.goal);
  assert.notDeepEqual(moved.goal, moved.was);
  // Undo twice: back to the first map, planned again in the worker (sent whole: its settings changed).
  await page.evaluate(async () => {
    const app = window.turnpath;
    app.undo();
    app.undo();
    await app.settled();
  });
  const back = await page.evaluate(() => ({
    width: window.turnpath.editor.scene.width,
    alert: document.querySelector('#alert')?.textContent ?? '',
  }));
  assert.deepEqual(back, { width: 80, alert: '' });
  assert.equal(await summaryText(page), first);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the planning worker warms up on an engine of its own once it planned the first map: the map it holds stays the page’s', async () => {
  const { page, problems, context } = await openReady(site);
  const before = await page.evaluate(() => ({
    length: window.turnpath.plan.length,
    goal: window.turnpath.editor.scene.goal,
  }));
  const warmed = await page.evaluate(
    () =>
      new Promise((ok) => {
        const wait = () => (window.turnpath.planner.warmed ? ok(window.turnpath.planner.warmed) : setTimeout(wait, 50));
        wait();
      }),
  );
  assert.equal(warmed.message, null, 'the warm-up map opened and planned');
  assert.ok(warmed.ms > 0, JSON.stringify(warmed));
  await recordPosts(page);
  // The goal moved and back: the worker plans the page's map from the ends alone, as before.
  const after = await page.evaluate(async () => {
    const app = window.turnpath;
    app.editor.nudge({ kind: 'goal', index: -1 }, -1, 0);
    await app.settled();
    app.editor.nudge({ kind: 'goal', index: -1 }, 1, 0);
    await app.settled();
    return {
      length: app.plan.length,
      goal: app.editor.scene.goal,
      ends: app.planEnds,
      alert: document.querySelector('#alert')?.textContent ?? '',
    };
  });
  assert.deepEqual(after.goal, before.goal);
  assert.deepEqual(after.ends.slice(2), before.goal);
  assert.equal(after.length, before.length);
  assert.equal(after.alert, '');
  assert.deepEqual(await page.evaluate(() => window.posted), ['plan', 'plan']);
  // A map opened after it is the worker's as before (its file read there, its path shown).
  await chooseMap(page, [grid(40, 24, 18)]);
  assert.match(await summaryText(page), /path \d+\.\d\d cells/);
  assert.deepEqual(problems, []);
  await context.close();
});
