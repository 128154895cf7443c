// The app as a new user meets it, in headless Chromium: the default map's path, the
// examples, dragging, undo/redo, adding and deleting obstacles, layer toggles, images,
// bad files, scene files, small screens and accessible names.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  serveDist,
  useServerAndBrowser,
  openPage,
  screenshot,
  waitReady,
  frames,
  canvasHash,
  summaryText,
  screenOf,
  settled,
} from './harness.mjs';

const site = useServerAndBrowser();

const PATH_RE = /^(\d+) obstacles? · (?:(\d+) turning points · )?path (\d+\.\d\d) px$/;

async function open(viewport) {
  const o = await openPage(site.browser, site.server.url, viewport);
  await waitReady(o.page);
  return o;
}

async function pathLength(page) {
  const m = PATH_RE.exec(await summaryText(page));
  assert.ok(m, `summary should report a path, got: ${await summaryText(page)}`);
  return Number(m[3]);
}

async function chooseExample(page, label) {
  await page.getByLabel('Example').selectOption({ label });
  await frames(page, 3);
}

/** Table 1's polygons drawn by the browser itself into a PNG (not by the engine). */
async function table1Png(page) {
  const bytes = await page.evaluate(async () => {
    const polys = [
      [
        [31, 23],
        [31, 75],
        [131, 75],
        [131, 23],
      ],
      [
        [215, 59],
        [215, 113],
        [299, 113],
        [299, 59],
      ],
      [
        [153, 84],
        [112, 125],
        [153, 166],
        [194, 125],
      ],
      [
        [254, 135],
        [205, 170],
        [224, 227],
        [283, 226],
        [302, 170],
      ],
      [
        [41, 158],
        [41, 226],
        [110, 226],
        [110, 157],
      ],
    ];
    const c = new OffscreenCanvas(320, 240);
    const g = c.getContext('2d');
    g.fillStyle = '#fff';
    g.fillRect(0, 0, 320, 240);
    g.fillStyle = '#222';
    for (const p of polys) {
      g.beginPath();
      p.forEach(([x, y]) => g.lineTo(x, y));
      g.closePath();
      g.fill();
    }
    const blob = await c.convertToBlob({ type: 'image/png' });
    return Array.from(new Uint8Array(await blob.arrayBuffer()));
  });
  return Buffer.from(bytes);
}

test('the default map (Case 2) shows a path, fast, without errors', async () => {
  const { page, problems, context } = await open();
  const m = PATH_RE.exec(await summaryText(page));
  assert.ok(m, await summaryText(page));
  assert.equal(m[1], '3');
  assert.equal(m[2], undefined, 'no turning points part for a drawn map');
  assert.equal(await page.locator('#summary').getAttribute('role'), 'status');
  assert.match((await page.locator('#timings').textContent()) ?? '', /plan [\d.]+ ms/);
  const firstPaint = await page.evaluate(() => window.turnpathFirstPaint);
  assert.ok(firstPaint > 0 && firstPaint < 5000, `first paint ${firstPaint} ms`);
  await screenshot(page, 'app-default');
  assert.deepEqual(problems, []);
  await context.close();
});

test('Figure 9 reproduces the paper’s path length (37.4346, in the paper’s units)', async () => {
  const { page, problems, context } = await open();
  await chooseExample(page, 'Figure 9');
  assert.equal(await summaryText(page), '2 obstacles · path 37.43');
  // D1 → D7 → D13 → D12 → D14 in the paper's own coordinates (the map says y up).
  const path = await page.evaluate(() => Array.from(window.turnpath.plan.path, (v) => Math.round(v * 100) / 100));
  assert.deepEqual(
    path,
    [
      [0, 0],
      [10, 5],
      [22, 15],
      [23, 16],
      [25, 25],
    ].flat(),
  );
  // The engine keeps the paper's node numbering.
  assert.deepEqual(
    await page.evaluate(() => Array.from(window.turnpath.plan.pathNodes, (i) => i + 1)),
    [1, 7, 13, 12, 14],
  );
  await page.getByRole('checkbox', { name: 'Node labels D1…Dk' }).check();
  await frames(page);
  await screenshot(page, 'app-figure9');
  assert.deepEqual(problems, []);
  await context.close();
});

test('every drawn example plans; the concave U needs exact (non-convex) planning', async () => {
  const { page, problems, context } = await open();
  for (const label of ['Maze of staggered walls', 'Concave U', 'Case 2 in pixels']) {
    await chooseExample(page, label);
    await pathLength(page);
  }
  await chooseExample(page, 'Maze of staggered walls');
  await page.evaluate(() => window.turnpath.settled());
  // The walls touch the map's top and bottom: the path weaves between them on the map
  // (it used to run round their ends below the map, at y = 407.5 of 400).
  const maze = await page.evaluate(() => {
    const { plan, editor } = window.turnpath;
    return { path: Array.from(plan.path), width: editor.scene.width, height: editor.scene.height };
  });
  assert.ok(maze.path.length >= 14, `the path turns at the walls' ends: ${maze.path}`);
  maze.path.forEach((v, i) => {
    const side = i % 2 ? maze.height : maze.width;
    assert.ok(v >= 0 && v <= side, `path coordinate ${i} = ${v} is off the ${maze.width}×${maze.height} map`);
  });
  await screenshot(page, 'app-maze');
  await chooseExample(page, 'Concave U');
  await screenshot(page, 'app-concave-u');
  await page.getByText('Methods', { exact: true }).click();
  await page.getByLabel('Make obstacles convex (the paper’s model)').check();
  await frames(page, 3);
  assert.match(await summaryText(page), /^1 obstacle · no path: .+/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('dragging the goal changes the path; undo and redo restore it', async () => {
  const { page, problems, context } = await open();
  const before = await pathLength(page);
  const goal = await page.evaluate(() => window.turnpath.editor.scene.goal.slice());
  const [gx, gy] = await screenOf(page, goal);
  const [tx, ty] = await screenOf(page, [goal[0] - 120, goal[1] - 40]);
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  await page.mouse.move(tx, ty, { steps: 12 });
  await page.mouse.up();
  await frames(page, 3);
  const after1 = await pathLength(page);
  assert.notEqual(after1, before);
  const moved = await page.evaluate(() => window.turnpath.editor.scene.goal.slice());
  assert.ok(Math.abs(moved[0] - (goal[0] - 120)) < 2 && Math.abs(moved[1] - (goal[1] - 40)) < 2, `goal at ${moved}`);
  await screenshot(page, 'app-dragged-goal');

  await page.getByRole('button', { name: 'Undo' }).click();
  await frames(page, 3);
  assert.equal(await pathLength(page), before);
  assert.deepEqual(await page.evaluate(() => window.turnpath.editor.scene.goal), goal);
  await page.getByRole('button', { name: 'Redo' }).click();
  await frames(page, 3);
  assert.equal(await pathLength(page), after1);
  await page.locator('#view').focus();
  await page.keyboard.press('Control+z');
  await frames(page, 3);
  assert.equal(await pathLength(page), before);
  await page.keyboard.press('Control+Shift+z');
  await frames(page, 3);
  assert.equal(await pathLength(page), after1);
  assert.deepEqual(problems, []);
  await context.close();
});

test('dragging a whole obstacle moves all its corners; a vertex moves alone', async () => {
  const { page, problems, context } = await open();
  const before = await page.evaluate(() => window.turnpath.editor.scene.obstacles.map((p) => p.map((q) => q.slice())));
  const pagePlans = () => page.evaluate(async () => (await import('./www/engine.js')).engines.plans);
  const plans0 = await pagePlans();
  // The pentagon's centre (300, 300) is inside it.
  const [cx, cy] = await screenOf(page, [300, 300]);
  const [dx, dy] = await screenOf(page, [240, 300]);
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(dx, dy, { steps: 8 });
  await page.mouse.up();
  await frames(page, 3);
  const after = await page.evaluate(() => window.turnpath.editor.scene.obstacles);
  for (let j = 0; j < before[1].length; j++) {
    assert.ok(Math.abs(after[1][j][0] - (before[1][j][0] - 60)) < 1.5, 'moved by −60 in x');
    assert.ok(Math.abs(after[1][j][1] - before[1][j][1]) < 1.5);
  }
  assert.deepEqual(after[0], before[0]);
  // One corner of the triangle.
  const v = before[0][0];
  const [vx, vy] = await screenOf(page, v);
  const [wx, wy] = await screenOf(page, [v[0] + 30, v[1] - 20]);
  await page.mouse.move(vx, vy);
  await page.mouse.down();
  await page.mouse.move(wx, wy, { steps: 5 });
  await page.mouse.up();
  await frames(page, 3);
  const tri = await page.evaluate(() => window.turnpath.editor.scene.obstacles[0]);
  assert.ok(Math.abs(tri[0][0] - (v[0] + 30)) < 1.5 && Math.abs(tri[0][1] - (v[1] - 20)) < 1.5);
  assert.deepEqual(tri.slice(1), before[0].slice(1));
  // Plans run in the worker: with no teaching section drawing on the map, the page's
  // engine (the Learn panel's) has planned none of the edited maps.
  assert.equal(await pagePlans(), plans0);
  assert.deepEqual(problems, []);
  await context.close();
});

test('add an obstacle by its corners and a regular polygon; delete; undo', async () => {
  const { page, problems, context } = await open();
  const count = () => page.evaluate(() => window.turnpath.editor.scene.obstacles.length);
  assert.equal(await count(), 3);
  await page.getByRole('button', { name: 'Add polygon' }).click();
  for (const p of [
    [400, 60],
    [470, 60],
    [470, 140],
    [400, 60],
  ]) {
    const [x, y] = await screenOf(page, p);
    await page.mouse.click(x, y);
  }
  await frames(page, 3);
  assert.equal(await count(), 4);
  assert.match(await summaryText(page), /^4 obstacles · /);

  await page.getByRole('button', { name: 'Add regular' }).click();
  await page.getByLabel('Sides').fill('8');
  await page.getByLabel('Sides').press('Tab');
  const [cx, cy] = await screenOf(page, [100, 400]);
  const [rx, ry] = await screenOf(page, [130, 400]);
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(rx, ry, { steps: 4 });
  await page.mouse.up();
  await frames(page, 3);
  assert.equal(await count(), 5);
  const oct = await page.evaluate(() => window.turnpath.editor.scene.obstacles[4]);
  assert.equal(oct.length, 8);
  for (const [x, y] of oct) assert.ok(Math.abs(Math.hypot(x - 100, y - 400) - 30) < 1.5);
  await screenshot(page, 'app-added');

  // The new one is selected; Delete removes it, undo brings it back.
  await page.getByRole('button', { name: 'Move' }).click();
  await page.getByRole('button', { name: 'Delete' }).click();
  await frames(page, 3);
  assert.equal(await count(), 4);
  await page.getByRole('button', { name: 'Undo' }).click();
  await frames(page, 3);
  assert.equal(await count(), 5);
  assert.deepEqual(problems, []);
  await context.close();
});

test('each layer toggle changes the canvas', async () => {
  const { page, problems, context } = await open();
  const planLayers = ['Obstacles', 'Safety margin', 'Visibility graph', 'Forbidden paths', 'Path', 'Node labels D1…Dk'];
  const imageLayers = ['Image', 'Binary', 'Edges', 'Boundaries', 'Turning points'];
  await chooseExample(page, 'Table 1 polygons');
  await page.waitForFunction(() => /turning points/.test(document.querySelector('#summary').textContent));
  for (const name of [...imageLayers, ...planLayers]) {
    const box = page.getByRole('checkbox', { name, exact: true });
    const was = await box.isChecked();
    const h0 = await canvasHash(page);
    await box.setChecked(!was);
    await frames(page, 3);
    const h1 = await canvasHash(page);
    assert.notEqual(h1, h0, `toggling ${name} changes the canvas`);
    await box.setChecked(was);
    await frames(page, 3);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('uploading a rendered image gives the expected obstacles and turning points', async () => {
  const { page, problems, context } = await open();
  await page
    .locator('#open-image')
    .setInputFiles({ name: 'table1.png', mimeType: 'image/png', buffer: await table1Png(page) });
  await page.waitForFunction(() => /turning points/.test(document.querySelector('#summary').textContent), null, {
    timeout: 15000,
  });
  await settled(page); // the detection shows first; its map's path lands after
  const m = PATH_RE.exec(await summaryText(page));
  assert.ok(m, await summaryText(page));
  assert.equal(m[1], '5');
  assert.equal(m[2], '21');
  for (const name of ['Binary', 'Edges']) await page.getByRole('checkbox', { name, exact: true }).check();
  await frames(page, 3);
  await screenshot(page, 'app-table1-upload');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the Table 2 stars example detects 5 stars with 60 turning points', async () => {
  const { page, problems, context } = await open();
  await chooseExample(page, 'Table 2 stars');
  await page.waitForFunction(() => /turning points/.test(document.querySelector('#summary').textContent), null, {
    timeout: 15000,
  });
  await settled(page); // the detection shows first; its map's path lands after
  const text = await summaryText(page);
  await screenshot(page, 'app-table2');
  assert.match(text, /^5 obstacles · 60 turning points · (path \d+\.\d\d px|no path: .+)$/);
  // The forbidden-paths layer joins the nodes the summary counts (60 turning points, the
  // start and the goal: one node per corner), not the band's extra vertices (#27 item 4).
  await page.getByRole('checkbox', { name: 'Forbidden paths', exact: true }).check();
  await page.waitForFunction(() => (window.turnpath.plan?.forbidden?.length ?? 0) > 0);
  const layer = await page.evaluate(() => {
    const p = window.turnpath.plan;
    return { ends: [...new Set(p.forbidden)].length, nodes: p.nodes.length / 2, pairs: p.forbidden.length / 2 };
  });
  assert.ok(layer.ends <= 60 + 2, JSON.stringify(layer));
  assert.ok(layer.nodes > 62, `the band adds nodes: ${JSON.stringify(layer)}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a bad file raises an alert and keeps the map', async () => {
  const { page, problems, context } = await open();
  const before = await summaryText(page);
  const scene = await page.evaluate(() => JSON.stringify(window.turnpath.editor.scene));
  await page
    .locator('#open-image')
    .setInputFiles({ name: 'broken.png', mimeType: 'image/png', buffer: Buffer.from('this is not a PNG at all') });
  const alert = page.getByRole('alert');
  await page.waitForFunction(() => (document.querySelector('#alert').textContent ?? '').length > 0, null, {
    timeout: 10000,
  });
  assert.match((await alert.textContent()) ?? '', /not an image/i);
  assert.equal(await summaryText(page), before);
  assert.equal(await page.evaluate(() => JSON.stringify(window.turnpath.editor.scene)), scene);
  await screenshot(page, 'app-bad-file');

  await page
    .locator('#open-scene')
    .setInputFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('{"start": [1, 2]') });
  await page.waitForFunction(() => /JSON/.test(document.querySelector('#alert').textContent ?? ''));
  assert.equal(await summaryText(page), before);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a scene JSON file restores its map', async () => {
  const { page, problems, context } = await open();
  await chooseExample(page, 'Figure 9');
  const json = await page.evaluate(() => JSON.stringify(window.turnpath.editor.scene));
  await chooseExample(page, 'Case 2 in pixels');
  assert.notEqual(await summaryText(page), '2 obstacles · path 37.43');
  assert.equal(await page.evaluate(() => window.turnpath.view.yUp), false);
  await page
    .locator('#open-scene')
    .setInputFiles({ name: 'fig9.json', mimeType: 'application/json', buffer: Buffer.from(json) });
  await page.waitForFunction(() => document.querySelector('#summary').textContent === '2 obstacles · path 37.43');
  // The file says y points up (the paper's figure), and the view follows it.
  assert.equal(await page.evaluate(() => window.turnpath.view.yUp), true);
  assert.deepEqual(problems, []);
  await context.close();
});

test('exports: PNG, SVG and scene JSON downloads', async () => {
  const { page, problems, context } = await open();
  await page.getByText('Export & share').click();
  for (const [name, ext] of [
    ['PNG of map', '.png'],
    ['SVG of map', '.svg'],
    ['Scene JSON', '.json'],
  ]) {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name }).click()]);
    assert.ok(dl.suggestedFilename().endsWith(ext));
    const path = await dl.path();
    assert.ok(path);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('a 360 px phone gets the whole map and a usable panel; every control has a name', async () => {
  const { page, problems, context } = await open({ width: 360, height: 740 });
  await pathLength(page);
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 0, `no sideways scrolling (${overflow} px)`);
  await screenshot(page, 'app-phone');
  const unnamed = await page.evaluate(() => {
    const out = [];
    for (const e of document.querySelectorAll('button, input, select, canvas, summary')) {
      const named = e.getAttribute('aria-label') || (e.labels && e.labels.length) || (e.textContent ?? '').trim();
      if (!named) out.push(e.outerHTML.slice(0, 80));
    }
    return out;
  });
  assert.deepEqual(unnamed, []);
  assert.deepEqual(problems, []);
  await context.close();
});

test('wheel zooms about the pointer and the Fit button restores the view', async () => {
  const { page, problems, context } = await open();
  const v0 = await page.evaluate(() => ({ ...window.turnpath.view }));
  const [x, y] = await screenOf(page, [250, 250]);
  await page.mouse.move(x, y);
  await page.mouse.wheel(0, -400);
  await frames(page, 2);
  const v1 = await page.evaluate(() => ({ ...window.turnpath.view }));
  assert.ok(v1.scale > v0.scale * 1.5);
  const [x1, y1] = await screenOf(page, [250, 250]);
  assert.ok(Math.abs(x1 - x) < 1 && Math.abs(y1 - y) < 1, 'the point under the pointer stays put');
  await page.getByRole('button', { name: 'Fit' }).click();
  await frames(page, 2);
  const v2 = await page.evaluate(() => ({ ...window.turnpath.view }));
  assert.ok(Math.abs(v2.scale - v0.scale) < 1e-9);
  assert.deepEqual(problems, []);
  await context.close();
});

/** Make a PNG File in the page (dark rectangles on white) and stash it on window.__file. */
async function makeFile(page, w, h, rects, name = 'map.png') {
  await page.evaluate(
    async ({ w, h, rects, name }) => {
      const c = new OffscreenCanvas(w, h);
      const g = c.getContext('2d');
      g.fillStyle = '#fff';
      g.fillRect(0, 0, w, h);
      g.fillStyle = '#111';
      for (const [x, y, rw, rh] of rects) g.fillRect(x, y, rw, rh);
      const blob = await c.convertToBlob({ type: 'image/png' });
      window.__file = new File([blob], name, { type: 'image/png' });
    },
    { w, h, rects, name },
  );
}

test('paste and drag-and-drop of an image both detect its obstacles', async () => {
  const { page, problems, context } = await open();
  await makeFile(page, 400, 300, [
    [60, 60, 80, 60],
    [240, 150, 90, 70],
  ]);
  await page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(window.__file);
    window.dispatchEvent(new ClipboardEvent('paste', { clipboardData: dt }));
  });
  await page.waitForFunction(
    () => /^2 obstacles · 8 turning points · /.test(document.querySelector('#summary').textContent),
    null,
    { timeout: 15000 },
  );
  await makeFile(
    page,
    400,
    300,
    [
      [40, 40, 60, 60],
      [160, 40, 60, 60],
      [280, 180, 60, 60],
    ],
    'three.png',
  );
  await page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(window.__file);
    const stage = document.getElementById('stage');
    stage.dispatchEvent(new DragEvent('dragenter', { dataTransfer: dt, bubbles: true }));
    stage.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  });
  await page.waitForFunction(
    () => /^3 obstacles · 12 turning points · /.test(document.querySelector('#summary').textContent),
    null,
    { timeout: 15000 },
  );
  assert.equal(await page.locator('#drop').isHidden(), true);
  // Undo goes back to the pasted map, with its image layers.
  await page.getByRole('button', { name: 'Undo' }).click();
  await frames(page, 3);
  assert.match(await summaryText(page), /^2 obstacles · 8 turning points · /);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a huge image is scaled down to 4096 px with a notice; big images show progress', async () => {
  const { page, problems, context } = await open();
  await page.evaluate(() => {
    window.__progressShown = false;
    new MutationObserver(() => {
      if (!document.getElementById('progress').hidden) window.__progressShown = true;
    }).observe(document.getElementById('progress'), { attributes: true });
  });
  await makeFile(
    page,
    5000,
    600,
    [
      [400, 100, 600, 300],
      [3000, 100, 800, 300],
    ],
    'wide.png',
  );
  await page.evaluate(() => window.turnpath.openFile(window.__file));
  await page.waitForFunction(() => /turning points/.test(document.querySelector('#summary').textContent), null, {
    timeout: 30000,
  });
  const notice = (await page.locator('#notice').textContent()) ?? '';
  assert.match(notice, /5000×600/);
  assert.match(notice, /4096×492/);
  assert.deepEqual(
    await page.evaluate(() => [window.turnpath.editor.scene.width, window.turnpath.editor.scene.height]),
    [4096, 492],
  );
  assert.match(await summaryText(page), /^2 obstacles · 8 turning points · /);
  assert.equal(await page.evaluate(() => window.__progressShown), true, 'a 2-megapixel image shows progress');
  assert.equal(await page.locator('#progress').isHidden(), true);
  assert.deepEqual(problems, []);
  await context.close();
});

test('keyboard: Tab reaches the controls with a visible focus ring; arrows nudge the selected obstacle', async () => {
  const { page, problems, context } = await open();
  await page.keyboard.press('Tab');
  const seen = new Set();
  for (let i = 0; i < 12; i++) {
    const info = await page.evaluate(() => {
      const e = document.activeElement;
      const cs = getComputedStyle(e);
      return {
        id: e.id || e.textContent?.trim().slice(0, 20),
        outline: cs.outlineStyle !== 'none' && parseFloat(cs.outlineWidth) > 0,
      };
    });
    assert.ok(info.outline, `focus ring on ${info.id}`);
    seen.add(info.id);
    await page.keyboard.press('Tab');
  }
  assert.ok(seen.has('view'), 'the map canvas takes focus');
  assert.ok(seen.has('Move') && seen.has('Add polygon'), 'the tools are reachable');
  // Select the pentagon by clicking it, then nudge it with the keyboard.
  const before = await page.evaluate(() => window.turnpath.editor.scene.obstacles[1][0].slice());
  const [x, y] = await screenOf(page, [300, 300]);
  await page.mouse.click(x, y);
  await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('ArrowDown');
  await frames(page, 3);
  const after = await page.evaluate(() => window.turnpath.editor.scene.obstacles[1][0]);
  assert.ok(
    Math.abs(after[0] - before[0] - 10) < 0.01 && Math.abs(after[1] - before[1] - 1) < 0.01,
    `${before} → ${after}`,
  );
  await page.keyboard.press('Delete');
  await frames(page, 2);
  assert.match(await summaryText(page), /^2 obstacles · /);
  assert.deepEqual(problems, []);
  await context.close();
});

test('two-finger pinch zooms the view', async () => {
  const { page, problems, context } = await open({ width: 390, height: 800 });
  const s0 = await page.evaluate(() => window.turnpath.view.scale);
  const before = await summaryText(page);
  await page.evaluate(() => {
    const c = document.getElementById('view');
    const r = c.getBoundingClientRect();
    const cx = r.left + r.width / 2,
      cy = r.top + r.height / 2;
    const ev = (type, id, x, y) =>
      c.dispatchEvent(
        new PointerEvent(type, {
          pointerId: id,
          pointerType: 'touch',
          clientX: x,
          clientY: y,
          isPrimary: id === 1,
          bubbles: true,
          button: 0,
          buttons: type === 'pointerup' ? 0 : 1,
        }),
      );
    ev('pointerdown', 1, cx - 20, cy);
    ev('pointerdown', 2, cx + 20, cy);
    for (let i = 1; i <= 10; i++) {
      ev('pointermove', 1, cx - 20 - 6 * i, cy);
      ev('pointermove', 2, cx + 20 + 6 * i, cy);
    }
    ev('pointerup', 1, cx - 80, cy);
    ev('pointerup', 2, cx + 80, cy);
  });
  await frames(page, 2);
  const s1 = await page.evaluate(() => window.turnpath.view.scale);
  assert.ok(s1 > s0 * 3.5 && s1 < s0 * 4.5, `scale ${s0} → ${s1} (fingers 40 → 160 px apart)`);
  // The map is unchanged by a pinch.
  assert.equal(await summaryText(page), before);
  assert.deepEqual(problems, []);
  await context.close();
});

test('double-click an edge adds a corner; double-click a corner removes it', async () => {
  const { page, problems, context } = await open();
  const tri = await page.evaluate(() => window.turnpath.editor.scene.obstacles[0].map((q) => q.slice()));
  const mid = [(tri[1][0] + tri[2][0]) / 2, (tri[1][1] + tri[2][1]) / 2];
  const [x, y] = await screenOf(page, mid);
  await page.mouse.dblclick(x, y);
  await frames(page, 3);
  const four = await page.evaluate(() => window.turnpath.editor.scene.obstacles[0]);
  assert.equal(four.length, 4);
  assert.ok(Math.hypot(four[2][0] - mid[0], four[2][1] - mid[1]) < 1);
  const [vx, vy] = await screenOf(page, four[2]);
  await page.mouse.dblclick(vx, vy);
  await frames(page, 3);
  assert.deepEqual(await page.evaluate(() => window.turnpath.editor.scene.obstacles[0]), tri);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the paper’s methods (sampled forbidden-path test, modified Dijkstra) find Figure 9’s path too', async () => {
  const { page, problems, context } = await open();
  await chooseExample(page, 'Figure 9');
  await page.getByText('Methods', { exact: true }).click();
  await page.getByLabel('Paper’s detection points').check();
  await frames(page, 3);
  // In the paper's units its unit x steps miss O2's corner: D13 → D14 cuts it (37.24).
  assert.equal(await summaryText(page), '2 obstacles · path 37.24');
  await page.getByLabel('Paper’s modified Dijkstra').check();
  await frames(page, 3);
  assert.equal(await summaryText(page), '2 obstacles · path 37.24');
  assert.equal(await page.evaluate(() => window.turnpath.editor.scene.search), 'modified');
  assert.equal(await page.evaluate(() => window.turnpath.editor.scene.visibility), 'paper');
  // Settings are edits too: undo goes back to Dijkstra.
  await page.getByRole('button', { name: 'Undo' }).click();
  await frames(page, 2);
  assert.equal(await page.evaluate(() => window.turnpath.editor.scene.search), 'dijkstra');
  assert.equal(await page.getByLabel('Dijkstra', { exact: true }).isChecked(), true);
  assert.deepEqual(problems, []);
  await context.close();
});

test('vehicle settings show R_min and L_min live and size the band', async () => {
  const { page, problems, context } = await open();
  await page.getByText('Vehicle & safety band').click();
  const limits = page.locator('#limits');
  assert.match((await limits.textContent()) ?? '', /R_min 0\.41 m .* L_min 0\.38 m \(7\.5 px\)/);
  await page.getByRole('button', { name: 'Paper’s vehicle' }).click();
  await frames(page, 3);
  // Paper: R_min = 1.5·cot 25° − 0.75 = 2.47 m.
  assert.match((await limits.textContent()) ?? '', /R_min 2\.47 m/);
  assert.ok(Number(await page.locator('#v-margin').inputValue()) > 20);
  const wide = await page.evaluate(() => window.turnpath.plan.margin);
  await page.getByLabel('Metres per pixel').fill('0.2');
  await page.getByLabel('Metres per pixel').press('Enter');
  await frames(page, 3);
  const narrow = await page.evaluate(() => window.turnpath.plan.margin);
  assert.ok(Math.abs(narrow * 4 - wide) < 0.01, `band ${wide} px at 5 cm/px, ${narrow} px at 20 cm/px`);
  assert.deepEqual(problems, []);
  await context.close();
});

/** A 24-bit BMP (bottom-up rows) of dark rectangles on white, written here byte by byte. */
function bmp(w, h, rects) {
  const row = Math.ceil((w * 3) / 4) * 4;
  const buf = Buffer.alloc(54 + row * h, 0);
  buf.write('BM', 0, 'ascii');
  buf.writeUInt32LE(buf.length, 2);
  buf.writeUInt32LE(54, 10);
  buf.writeUInt32LE(40, 14);
  buf.writeInt32LE(w, 18);
  buf.writeInt32LE(h, 22);
  buf.writeUInt16LE(1, 26);
  buf.writeUInt16LE(24, 28);
  buf.writeUInt32LE(row * h, 34);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const dark = rects.some(([rx, ry, rw, rh]) => x >= rx && x < rx + rw && y >= ry && y < ry + rh);
      const o = 54 + (h - 1 - y) * row + 3 * x;
      buf.fill(dark ? 20 : 255, o, o + 3);
    }
  }
  return buf;
}

test('JPEG, WebP and BMP images are read too', async () => {
  const { page, problems, context } = await open();
  const rects = [
    [50, 50, 100, 70],
    [220, 140, 110, 90],
  ];
  for (const type of ['image/jpeg', 'image/webp']) {
    const bytes = await page.evaluate(
      async ({ rects, type }) => {
        const c = new OffscreenCanvas(400, 300);
        const g = c.getContext('2d');
        g.fillStyle = '#fff';
        g.fillRect(0, 0, 400, 300);
        g.fillStyle = '#111';
        for (const [x, y, w, h] of rects) g.fillRect(x, y, w, h);
        const blob = await c.convertToBlob({ type, quality: 0.92 });
        return Array.from(new Uint8Array(await blob.arrayBuffer()));
      },
      { rects, type },
    );
    await page
      .locator('#open-image')
      .setInputFiles({ name: `map.${type.split('/')[1]}`, mimeType: type, buffer: Buffer.from(bytes) });
    await page.waitForFunction(
      () => /^2 obstacles · 8 turning points · /.test(document.querySelector('#summary').textContent),
      null,
      { timeout: 15000 },
    );
    await page.getByLabel('Example').selectOption({ label: 'Case 2 in pixels' });
    await frames(page, 2);
  }
  await page
    .locator('#open-image')
    .setInputFiles({ name: 'map.bmp', mimeType: 'image/bmp', buffer: bmp(400, 300, rects) });
  await page.waitForFunction(
    () => /^2 obstacles · 8 turning points · /.test(document.querySelector('#summary').textContent),
    null,
    { timeout: 15000 },
  );
  assert.deepEqual(problems, []);
  await context.close();
});

test('under a sub-path the page, its worker and the wasm all load', async () => {
  const sub = await serveDist('/some/sub/path/');
  try {
    const { page, problems, context } = await openPage(site.browser, sub.url);
    await waitReady(page);
    await pathLength(page);
    await chooseExample(page, 'Table 1 polygons');
    await page.waitForFunction(
      () => /^5 obstacles · 21 turning points · /.test(document.querySelector('#summary').textContent),
      null,
      { timeout: 15000 },
    );
    assert.deepEqual(problems, []);
    await context.close();
  } finally {
    await sub.close();
  }
});

test('a setting the engine refuses raises an alert and keeps the map', async () => {
  const { page, problems, context } = await open();
  const before = await summaryText(page);
  await page.getByText('Vehicle & safety band').click();
  await page.getByLabel('Max steering (°)').fill('0');
  await page.getByLabel('Max steering (°)').press('Enter');
  await page.waitForFunction(() => (document.querySelector('#alert').textContent ?? '').length > 0);
  assert.match((await page.getByRole('alert').textContent()) ?? '', /not applied/);
  await frames(page, 2);
  assert.equal(await summaryText(page), before);
  assert.equal(await page.evaluate(() => window.turnpath.editor.scene.vehicle.max_steer_deg), 35);
  assert.equal(await page.locator('#v-steer').inputValue(), '35');
  assert.deepEqual(problems, []);
  await context.close();
});
