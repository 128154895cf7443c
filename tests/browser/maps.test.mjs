// Real maps in the app (issue 11, items 4–6): a ROS map's PGM alone, or with its YAML
// chosen or dropped together, and a Moving AI grid open through the file picker and the
// drop zone; broken files alert and keep the map; with a map frame the start, goal, path
// and cursor read in metres and the path downloads as waypoints; no path names and marks
// what blocks the way, with the setting that would change it, on one header line.
// The maps are made here (a room with a wall and a door), not copied from anywhere.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  useServerAndBrowser,
  openPage,
  openReady,
  screenshot,
  settled,
  chooseMap,
  waitReady,
  frames,
  summaryText,
  screenOf,
} from './harness.mjs';

const site = useServerAndBrowser();

const W = 60,
  H = 40,
  RES = 0.05,
  ORIGIN = [-1.5, -2.0];

/**
 * A binary P5 PGM: a 60 × 40 room, 2-px walls all round, and an inner wall at x 28–31 with
 * a door at y 30–35 (6 px), off the straight line between the default ends; free 254, occupied 0.
 */
function roomPgm(door = true) {
  const px = new Uint8Array(W * H).fill(254);
  for (let y = 0; y < H; y++)
    for (let x = 0; x < W; x++) {
      const edge = x < 2 || y < 2 || x >= W - 2 || y >= H - 2;
      const wall = x >= 28 && x < 32 && !(door && y >= 30 && y < 36);
      if (edge || wall) px[y * W + x] = 0;
    }
  return Buffer.concat([Buffer.from(`P5\n${W} ${H}\n255\n`), Buffer.from(px)]);
}

const YAML = `image: room.pgm\nresolution: ${RES}\norigin: [${ORIGIN[0]}, ${ORIGIN[1]}, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n`;

/** The ROS map_server convention, written out here: pixel-area (x, y down) → metres (y up). */
const toMetres = (p) => [ORIGIN[0] + p[0] * RES, ORIGIN[1] + (H - p[1]) * RES];

const open = (viewport) => openReady(site, viewport);

const pgmFile = (door = true) => ({ name: 'room.pgm', mimeType: 'image/x-portable-graymap', buffer: roomPgm(door) });
const yamlFile = { name: 'room.yaml', mimeType: 'application/yaml', buffer: Buffer.from(YAML) };

test('a PGM with its YAML opens as a map in metres: start, goal, path and cursor', async () => {
  const { page, problems, context } = await open();
  await chooseMap(page, [pgmFile(), yamlFile]);
  const scene = await page.evaluate(() => window.turnpath.editor.scene);
  assert.equal(scene.version, 3);
  assert.equal(scene.map, true);
  assert.equal(scene.width, W);
  assert.equal(scene.scale_m_per_px, RES);
  const summary = await summaryText(page);
  const m = /path (\d+\.\d\d) m \((\d+\.\d\d) px\)$/.exec(summary);
  assert.ok(m, summary);
  assert.ok(Math.abs(Number(m[1]) - Number(m[2]) * RES) < 0.01, summary);
  // Through the door: longer than the straight line, and no wall crossed (the planner's own
  // tests check exactness; here the app must show what it planned).
  const frame = await page.locator('#map-frame-text').textContent();
  const [s, g] = [toMetres(scene.start), toMetres(scene.goal)];
  const f = (v) => `(${v[0].toFixed(2)}, ${v[1].toFixed(2)}) m`;
  assert.ok(frame.includes(`start ${f(s)}`), `${frame} vs ${f(s)}`);
  assert.ok(frame.includes(`goal ${f(g)}`), `${frame} vs ${f(g)}`);
  assert.ok(frame.includes(`path ${m[1]} m`), frame);
  // The cursor over free floor reads in metres, pixels beside.
  const [cx, cy] = await screenOf(page, [10.5, 30.5]);
  await page.mouse.move(cx, cy);
  const hint = await page.locator('#hint').textContent();
  assert.equal(hint, `${f(toMetres([10.5, 30.5]))} · (10.5, 30.5) px`);
  await screenshot(page, 'maps-ros-1280');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the path downloads as CSV and YAML waypoints in metres from start to goal', async () => {
  const { page, problems, context } = await open();
  await chooseMap(page, [pgmFile(), yamlFile]);
  const scene = await page.evaluate(() => window.turnpath.editor.scene);
  const save = async (format) => {
    await page.locator('#waypoints-format').selectOption(format);
    const [dl] = await Promise.all([page.waitForEvent('download'), page.locator('#export-waypoints').click()]);
    const stream = await dl.createReadStream();
    let text = '';
    for await (const chunk of stream) text += chunk;
    return { name: dl.suggestedFilename(), text };
  };
  const csv = await save('csv');
  assert.equal(csv.name, 'turnpath-waypoints.csv');
  const rows = csv.text.trim().split('\n');
  assert.equal(rows[0], 'x,y,yaw');
  const pts = rows.slice(1).map((r) => r.split(',').map(Number));
  assert.ok(pts.length >= 3, 'the door makes the path turn');
  const near = (a, b) => Math.abs(a[0] - b[0]) < 1e-3 && Math.abs(a[1] - b[1]) < 1e-3;
  assert.ok(near(pts[0], toMetres(scene.start)), `${pts[0]} vs start`);
  assert.ok(near(pts.at(-1), toMetres(scene.goal)), `${pts.at(-1)} vs goal`);
  // Each heading points to the next waypoint (map frame, y up).
  for (let i = 0; i + 1 < pts.length; i++) {
    const yaw = Math.atan2(pts[i + 1][1] - pts[i][1], pts[i + 1][0] - pts[i][0]);
    assert.ok(Math.abs(yaw - pts[i][2]) < 1e-3, `yaw ${i}: ${pts[i][2]} vs ${yaw}`);
  }
  const yaml = await save('yaml');
  assert.equal(yaml.name, 'turnpath-waypoints.yaml');
  assert.match(yaml.text, /^frame_id: map\nposes:\n/);
  assert.equal((yaml.text.match(/position: \{x: /g) ?? []).length, pts.length);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a PGM alone, a dropped PGM + YAML pair and a Moving AI grid open; broken files keep the map', async () => {
  const { page, problems, context } = await open();
  // The PGM alone: a map in pixels (no scale, so no metres).
  await chooseMap(page, [pgmFile()]);
  assert.equal(await page.locator('#map-frame').isVisible(), false);
  assert.match(await summaryText(page), /path \d+\.\d\d px$/);
  // Both dropped at once on the map.
  await page.evaluate(
    async ([pgm, yaml]) => {
      const dt = new DataTransfer();
      dt.items.add(new File([new Uint8Array(pgm)], 'room.pgm'));
      dt.items.add(new File([yaml], 'room.yaml'));
      const stage = document.getElementById('stage');
      stage.dispatchEvent(new DragEvent('dragenter', { dataTransfer: dt, bubbles: true }));
      stage.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    },
    [[...roomPgm()], YAML],
  );
  await page.waitForFunction(() => /m \(\d+\.\d\d px\)$/.test(document.querySelector('#summary')?.textContent ?? ''));
  assert.equal(await page.locator('#map-frame').isVisible(), true);
  // A Moving AI grid: 20 × 12 cells of 2 px, a wall with a gap.
  const rows = [];
  for (let y = 0; y < 12; y++) {
    let r = '';
    for (let x = 0; x < 20; x++) r += x === 10 && y > 3 ? '@' : '.';
    rows.push(r);
  }
  const grid = `type octile\nheight 12\nwidth 20\nmap\n${rows.join('\n')}\n`;
  await chooseMap(page, [{ name: 'gap.map', mimeType: 'text/plain', buffer: Buffer.from(grid) }]);
  const s = await page.evaluate(() => window.turnpath.editor.scene);
  assert.deepEqual([s.width, s.height], [40, 24]);
  // In cells, the pixels beside (2 px a cell).
  const cells = /path (\d+\.\d\d) cells \((\d+\.\d\d) px\)$/.exec(await summaryText(page));
  assert.ok(cells, await summaryText(page));
  assert.ok(Math.abs(2 * Number(cells[1]) - Number(cells[2])) < 0.011, cells[0]);
  const good = await summaryText(page);
  // Broken files: an alert naming the file, the map kept.
  const alert = page.locator('#alert');
  const bad = async (files, re) => {
    await page.locator('#open-map').setInputFiles(files);
    await page.waitForFunction(() => (document.querySelector('#alert')?.textContent ?? '').length > 0);
    assert.match((await alert.textContent()) ?? '', re);
    await settled(page);
    assert.equal(await summaryText(page), good, 'the map stays');
    await page.evaluate(() => window.turnpath.alert(''));
  };
  await bad(
    [{ name: 'cut.pgm', mimeType: 'image/x-portable-graymap', buffer: roomPgm().subarray(0, 500) }],
    /“cut\.pgm” cannot be opened as a map: .+\. The map is unchanged\./,
  );
  await bad(
    [{ name: 'junk.map', mimeType: 'text/plain', buffer: Buffer.from('type octile\nheight x\n') }],
    /“junk\.map” cannot be opened as a map/,
  );
  await bad(
    [{ name: 'room.yaml', mimeType: 'application/yaml', buffer: Buffer.from('image: [unclosed\n') }],
    /“room\.yaml” cannot be opened as a map/,
  );
  await bad([yamlFile], /“room\.yaml” names the image “room\.pgm”: choose or drop both files together/);
  assert.deepEqual(problems, []);
  await context.close();
});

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

/** A v2 scene: two walls with a 6-px door and a band of `margin` px. */
function doorScene(margin, start = [5, 20]) {
  return {
    version: 2,
    width: 40,
    height: 40,
    bounded: true,
    convexify: false,
    margin,
    start,
    goal: [35, 20],
    obstacles: [
      [
        [18, 0],
        [22, 0],
        [22, 17],
        [18, 17],
      ],
      [
        [18, 23],
        [22, 23],
        [22, 40],
        [18, 40],
      ],
    ],
  };
}

async function openScene(page, scene) {
  await page
    .locator('#open-scene')
    .setInputFiles({ name: 'door.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scene)) });
  await page.waitForFunction(
    ([m, st]) => {
      const s = window.turnpath.editor.scene;
      return s?.margin === m && s.start[0] === st[0] && s.start[1] === st[1];
    },
    [scene.margin, scene.start],
  );
  await settled(page);
}

/** Pixels of the diagnosis's red (#dc2626, stroked) on the canvas. */
async function redPixels(page) {
  return page.evaluate(() => {
    const c = document.getElementById('view');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 200 && d[i + 1] < 60 && d[i + 2] < 60) n++;
    return n;
  });
}

for (const viewport of [
  { width: 1280, height: 800 },
  { width: 390, height: 844 },
]) {
  test(`no path names the closed door and the start in a wall, marks them, on one line (${viewport.width} px)`, async () => {
    const { page, problems, context } = await open(viewport);
    const barHeight = async () => (await page.locator('.bar').boundingBox()).height;
    const before = await barHeight();
    await openScene(page, doorScene(2));
    assert.match(await summaryText(page), /path \d+\.\d\d px$/);
    const redOk = await redPixels(page);
    assert.equal(await page.locator('#why-note').isVisible(), false);
    // A 4-px band on each side closes the 6-px door.
    await openScene(page, doorScene(4));
    const summary = page.locator('#summary');
    assert.match(
      await summaryText(page),
      /no path: the safety band closes the 6\.0 px gap between obstacle 1 and obstacle 2$/,
    );
    const title = await summary.getAttribute('title');
    assert.match(title, /Try: lower the band from 4\.0 px to below 3\.0 px \(half the gap\)/);
    // Its box whatever it says (one line on a desktop, two on a phone's own row): the
    // header keeps its height, and the text fits it (units.test.mjs: never a word cut).
    assert.equal(await barHeight(), before);
    const lines = await summary.evaluate((e) =>
      Math.round(e.getBoundingClientRect().height / parseFloat(getComputedStyle(e).lineHeight || '20')),
    );
    assert.ok(lines <= (viewport.width < 760 ? 2 : 1), `summary lines ${lines}`);
    assert.ok(await summary.evaluate((e) => e.scrollWidth <= e.clientWidth && e.scrollHeight <= e.clientHeight + 1));
    // A phone's header shows the answer first: the counts before it are left out there.
    const shown = await summary.evaluate((e) => /** @type {HTMLElement} */ (e).innerText);
    assert.match(shown, viewport.width < 760 ? /^no path: / : /^\d+ obstacles? · no path: /);
    // The panel says it in full; the map marks both walls and the door.
    assert.equal(await page.locator('#why-note').isVisible(), true);
    assert.match(await page.locator('#why-note').textContent(), /^No path: .*Try: .*lower the band/);
    const why = await page.evaluate(() => window.turnpath.plan.why);
    await screenshot(page, `maps-why-door-${viewport.width}`);
    assert.equal(why.kind, 'door_closed');
    assert.deepEqual(why.obstacles, [0, 1]);
    const red = await redPixels(page);
    assert.ok(red > redOk + 200, `the blocking walls are highlighted (${redOk} → ${red} red pixels)`);
    // The start inside a wall: named, with the move that fixes it.
    await openScene(page, doorScene(1, [20, 5]));
    assert.match(await summaryText(page), /no path: the start is inside obstacle 1$/);
    assert.match(await page.locator('#why-note').textContent(), /Try: move the start off obstacle 1\./);
    assert.equal(await barHeight(), before);
    await screenshot(page, `maps-why-inside-${viewport.width}`);
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('a map whose rooms have no door says which end is walled in and marks the wall, not the whole map', async () => {
  const { page, problems, context } = await open();
  await chooseMap(page, [pgmFile(false), yamlFile]);
  // The map's own ends lie in its largest room; one end goes to the other room.
  await page.evaluate(() => {
    const e = window.turnpath.editor;
    e.nudge({ kind: 'start', index: -1 }, 10.5 - e.scene.start[0], 20.5 - e.scene.start[1]);
    e.nudge({ kind: 'goal', index: -1 }, 45.5 - e.scene.goal[0], 20.5 - e.scene.goal[1]);
  });
  await settled(page);
  assert.match(await summaryText(page), /no path: the (start|goal) is in a closed room of obstacle 1$/);
  const why = await page.evaluate(() => window.turnpath.plan.why);
  assert.equal(why.kind, 'walled_in');
  assert.deepEqual(why.obstacles, [0]);
  assert.match(
    await page.locator('#why-note').textContent(),
    /Try: move the (start|goal) into the (start|goal)’?'?s area, or open a door in obstacle 1\./,
  );
  // The wall is marked: red on its solid part, the rooms (most of the map) left clear.
  const red = await redPixels(page);
  const box = await page.evaluate(() => {
    const a = window.turnpath;
    const [x0, y0] = a.view.toScreen(0, 0);
    const [x1, y1] = a.view.toScreen(a.editor.scene.width, a.editor.scene.height);
    return Math.abs((x1 - x0) * (y1 - y0)) * a.view.dpr ** 2;
  });
  assert.ok(red > 500 && red < box * 0.5, `${red} red pixels of ${box}`);
  await screenshot(page, 'maps-why-walled-1280');
  assert.deepEqual(problems, []);
  await context.close();
});

/**
 * A map picture (RGBA) made here: 80 × 50, 2-px walls all round, an inner wall at x 38–41
 * with a door at y 10–19, and in the right room a closed 11 × 7 block of 1-px walls (a
 * wall with a room); black on white, with a grey (180) fringe beside the inner wall that
 * map_server's rule blocks.
 */
const PW = 80,
  PH = 50;
function mapPictureRgba() {
  const px = new Uint8Array(PW * PH * 4);
  for (let y = 0; y < PH; y++)
    for (let x = 0; x < PW; x++) {
      const frame = x < 2 || y < 2 || x >= PW - 2 || y >= PH - 2;
      const inner = x >= 38 && x < 42 && !(y >= 10 && y < 20);
      const block = x >= 50 && x <= 60 && y >= 3 && y <= 9 && (x === 50 || x === 60 || y === 3 || y === 9);
      const fringe = x === 37 && y >= 24;
      const g = frame || inner || block ? 0 : fringe ? 180 : 255;
      px.set([g, g, g, 255], 4 * (y * PW + x));
    }
  return px;
}

test('a dropped PNG map opens ready: rooms kept, ends from the engine, a wall with rooms selects and moves', async () => {
  const { page, problems, context } = await open();
  // The PNG made in the page from the pixels, then dropped on the map.
  await page.evaluate(
    async ({ rgba, w, h }) => {
      const c = new OffscreenCanvas(w, h);
      c.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(rgba), w, h), 0, 0);
      const blob = await c.convertToBlob({ type: 'image/png' });
      const dt = new DataTransfer();
      dt.items.add(new File([blob], 'plan.png', { type: 'image/png' }));
      const stage = document.getElementById('stage');
      stage.dispatchEvent(new DragEvent('dragenter', { dataTransfer: dt, bubbles: true }));
      stage.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    },
    { rgba: [...mapPictureRgba()], w: PW, h: PH },
  );
  await page.waitForFunction(() => window.turnpath.editor.scene?.map === true, null, { timeout: 15000 });
  await settled(page);
  const scene = await page.evaluate(() => window.turnpath.editor.scene);
  assert.equal(scene.version, 3);
  assert.equal(scene.width, PW);
  assert.equal(scene.convexify, false);
  assert.equal(scene.margin, 0, 'the band the panel shows: 0, not "auto" over nothing');
  assert.equal(await page.locator('#v-margin').inputValue(), '0');
  assert.match((await page.locator('#detect-info').textContent()) ?? '', / Read as a map: [^.]+\.$/);
  assert.equal(await page.locator('#p-kind').inputValue(), 'auto');
  // The ends the engine chose: on free floor, far apart, and a path between them.
  const free = (p) => {
    const [x, y] = [Math.floor(p[0]), Math.floor(p[1])];
    return mapPictureRgba()[4 * (y * PW + x)] === 255;
  };
  assert.ok(free(scene.start) && free(scene.goal), `${scene.start} ${scene.goal}`);
  assert.ok(Math.hypot(scene.goal[0] - scene.start[0], scene.goal[1] - scene.start[1]) > 40);
  assert.match(await summaryText(page), /path \d+\.\d\d px$/);
  // The wall with a room: choosing it in the Selected list draws it (this threw once).
  // (Not the map's frame, whose outer ring runs outside the image.)
  const holed = scene.obstacles.findIndex((o) => !Array.isArray(o) && o.outer.every((q) => q[0] > 0 && q[1] > 0));
  assert.ok(holed >= 0, JSON.stringify(scene.obstacles.map((o) => (Array.isArray(o) ? 'ring' : 'holed'))));
  await page.locator('#item-select').selectOption({ label: `Obstacle ${holed + 1}` });
  await frames(page, 2);
  await page.evaluate((i) => window.turnpath.editor.nudge({ kind: 'obstacle', index: i }, 3, 0), holed);
  await settled(page);
  const moved = await page.evaluate((i) => window.turnpath.editor.scene.obstacles[i], holed);
  const shift = (o) => [o.outer[0][0], o.holes[0][0][0]];
  assert.deepEqual(
    shift(moved),
    shift(scene.obstacles[holed]).map((v) => v + 3),
    'its room moves with it',
  );
  // The ends into the two rooms: through the door, round its lower corners (38, 20) and
  // (42, 20); the room's fringe and the moved block are off that path.
  const setEnd = (kind, p) =>
    page.evaluate(
      ([kind, p]) => {
        const e = window.turnpath.editor;
        const at = e.scene[kind];
        e.nudge({ kind, index: -1 }, p[0] - at[0], p[1] - at[1]);
      },
      [kind, p],
    );
  await setEnd('start', [10.5, 40.5]);
  await setEnd('goal', [70.5, 40.5]);
  await settled(page);
  const want = Math.hypot(38 - 10.5, 40.5 - 20) + 4 + Math.hypot(70.5 - 42, 40.5 - 20);
  assert.match(await summaryText(page), new RegExp(`path ${want.toFixed(2).replace('.', '\\.')} px$`));
  await screenshot(page, 'maps-png-picture-1280');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a ROS YAML naming a PNG opens with its picture, in metres', async () => {
  const { page, problems, context } = await open();
  // The room PGM's grey values as a PNG (made in the page), and a YAML naming it.
  const png = await page.evaluate(
    async ({ grey, w, h }) => {
      const rgba = new Uint8ClampedArray(w * h * 4);
      grey.forEach((g, i) => rgba.set([g, g, g, 255], 4 * i));
      const c = new OffscreenCanvas(w, h);
      c.getContext('2d').putImageData(new ImageData(rgba, w, h), 0, 0);
      return [...new Uint8Array(await (await c.convertToBlob({ type: 'image/png' })).arrayBuffer())];
    },
    { grey: [...roomPgm().subarray(-W * H)], w: W, h: H },
  );
  const yaml = YAML.replace('room.pgm', 'room.png');
  await chooseMap(page, [
    { name: 'room.yaml', mimeType: 'application/yaml', buffer: Buffer.from(yaml) },
    { name: 'room.png', mimeType: 'image/png', buffer: Buffer.from(png) },
  ]);
  const scene = await page.evaluate(() => window.turnpath.editor.scene);
  assert.equal(scene.map, true);
  assert.equal(scene.units, 'm');
  assert.equal(scene.frame.resolution, RES);
  assert.match(await summaryText(page), /path \d+\.\d\d m \(\d+\.\d\d px\)$/);
  // The same map as the PGM with its YAML: the same obstacles.
  const fromPng = JSON.stringify(scene.obstacles);
  await chooseMap(page, [pgmFile(), yamlFile]);
  assert.equal(await page.evaluate(() => JSON.stringify(window.turnpath.editor.scene.obstacles)), fromPng);
  assert.deepEqual(problems, []);
  await context.close();
});

// ---- #27 items 5 and 6: maps in their own units, Fit to the known area, links keep the frame ----

/** A Moving AI grid, 20 × 12 cells: a wall at x = 10 from y = 4 down, a 4-cell gap above it. */
function gapGrid() {
  const rows = [];
  for (let y = 0; y < 12; y++) {
    let r = '';
    for (let x = 0; x < 20; x++) r += x === 10 && y > 3 ? '@' : '.';
    rows.push(r);
  }
  return {
    name: 'gap.map',
    mimeType: 'text/plain',
    buffer: Buffer.from(`type octile\nheight 12\nwidth 20\nmap\n${rows.join('\n')}\n`),
  };
}

/** Set the band field as a user does: `shown` in the map's unit, `px` for the engine. */
async function setBand(page, shown, px) {
  await page.locator('#vehicle-params').evaluate((d) => /** @type {HTMLDetailsElement} */ (d.open = true));
  await page.locator('#v-margin').fill(String(shown));
  await page.locator('#v-margin').dispatchEvent('change');
  await page.waitForFunction((m) => window.turnpath.editor.scene.margin === m, px);
  await settled(page);
}

test('a Moving AI map reads in cells and a framed ROS map in metres: header, size, cursor, no-path advice', async () => {
  const { page, problems, context } = await open();
  await chooseMap(page, [gapGrid()]);
  assert.match(await page.locator('#example-note').textContent(), /^Map from gap\.map: 20×12 cells \(40×24 px\)\./);
  assert.match(await summaryText(page), /path \d+\.\d\d cells \(\d+\.\d\d px\)$/);
  const [cx, cy] = await screenOf(page, [11, 21]);
  await page.mouse.move(cx, cy);
  assert.equal(await page.locator('#hint').textContent(), '(5.5, 10.5) cells · (11.0, 21.0) px');
  // A 5-px band (2.5 cells in the field) closes the 8-px gap (or takes an end): the advice
  // is in cells, never px.
  await setBand(page, 2.5, 5);
  await page.waitForFunction(() => /no path/.test(document.querySelector('#summary')?.textContent ?? ''));
  const cellsWhy = await page.locator('#why-note').textContent();
  assert.match(cellsWhy, /No path: .+ Try: .*\d+\.\d cells/, cellsWhy);
  assert.doesNotMatch(cellsWhy, / px\b/, cellsWhy);
  await screenshot(page, 'maps-movingai-cells');

  // The ROS room with its YAML (0.05 m a pixel): a 4-px band closes its 6-px door.
  await chooseMap(page, [pgmFile(), yamlFile]);
  assert.match(
    await page.locator('#example-note').textContent(),
    /^Map from room\.(pgm|yaml): 3×2 m \(60×40 px\), 0\.05 m a pixel\./,
  );
  assert.match(await summaryText(page), /path \d+\.\d\d m \(\d+\.\d\d px\)$/);
  await setBand(page, 0.2, 4); // the field in metres: 0.2 m is 4 px
  await page.waitForFunction(() => /no path/.test(document.querySelector('#summary')?.textContent ?? ''));
  const metresWhy = await page.locator('#why-note').textContent();
  assert.match(metresWhy, /No path: .+ Try: .*\d\.\d\d m\b/, metresWhy);
  assert.doesNotMatch(metresWhy, / px\b/, metresWhy);
  assert.deepEqual(problems, []);
  await context.close();
});

/** A ROS map mostly unknown: 200 × 150 px of unknown grey, a 40 × 30 walled room at (120, 90). */
function islandPgm() {
  const [w, h] = [200, 150];
  const px = new Uint8Array(w * h).fill(205);
  for (let y = 90; y < 120; y++)
    for (let x = 120; x < 160; x++) px[y * w + x] = x < 122 || y < 92 || x >= 158 || y >= 118 ? 0 : 254;
  return {
    name: 'island.pgm',
    mimeType: 'image/x-portable-graymap',
    buffer: Buffer.concat([Buffer.from(`P5\n${w} ${h}\n255\n`), Buffer.from(px)]),
  };
}
const islandYaml = {
  name: 'island.yaml',
  mimeType: 'application/yaml',
  buffer: Buffer.from(
    'image: island.pgm\nresolution: 0.05\norigin: [-3.0, -4.5, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n',
  ),
};

/** The canvas box (CSS px) of world box [x0, y0, x1, y1] in the current view, and the canvas size. */
async function viewBoxOf(page, b) {
  return page.evaluate((box) => {
    const v = window.turnpath.view;
    const [ax, ay] = v.toScreen(box[0], box[1]);
    const [bx, by] = v.toScreen(box[2], box[3]);
    return {
      w: Math.abs(bx - ax),
      h: Math.abs(by - ay),
      left: Math.min(ax, bx),
      right: Math.max(ax, bx),
      cw: v.width,
      ch: v.height,
    };
  }, b);
}

test('Fit frames a ROS map’s known area, not its unknown border; a share link keeps the frame and the box', async () => {
  const { page, problems, context } = await open();
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(site.server.url).origin });
  await chooseMap(page, [islandPgm(), islandYaml]);
  const scene = await page.evaluate(() => window.turnpath.editor.scene);
  assert.deepEqual(scene.known, [120, 90, 160, 120]);
  const fitted = async () => {
    const b = await viewBoxOf(page, scene.known);
    // The known box fills the view's width (minus the 18-px pads) or its height, centred.
    assert.ok(b.w >= b.cw - 2 * 18 - 1 || b.h >= b.ch * 0.75, JSON.stringify(b));
    assert.ok(Math.abs(b.left + b.right - b.cw) < 2, `centred: ${JSON.stringify(b)}`);
    // The whole 200 × 150 picture does not fit: its corners are off the canvas.
    const all = await viewBoxOf(page, [0, 0, scene.width, scene.height]);
    assert.ok(all.w > all.cw, JSON.stringify(all));
  };
  await fitted();
  // Zoom away, then Fit: the same box again.
  await page.evaluate(() => window.turnpath.view.zoomAt(100, 100, 0.3));
  await page.locator('#fit').click();
  await fitted();
  await screenshot(page, 'maps-ros-known-fit');
  // Share: the link carries the frame (metres, waypoints) and the known box.
  await page.getByRole('button', { name: /copy link/i }).click();
  await page.waitForFunction(async () => {
    try {
      return (await navigator.clipboard.readText()).includes('#v3.');
    } catch {
      return false;
    }
  });
  const link = await page.evaluate(() => navigator.clipboard.readText());
  const frameText = await page.locator('#map-frame-text').textContent();
  assert.deepEqual(problems, []);
  await context.close();

  const again = await openPage(site.browser, link);
  await waitReady(again.page);
  await settled(again.page);
  const back = await again.page.evaluate(() => window.turnpath.editor.scene);
  assert.deepEqual(back.frame, scene.frame);
  assert.deepEqual(back.known, scene.known);
  assert.equal(await again.page.locator('#map-frame').isVisible(), true);
  assert.equal(await again.page.locator('#map-frame-text').textContent(), frameText);
  assert.match(await summaryText(again.page), /path \d+\.\d\d m \(\d+\.\d\d px\)$/);
  assert.equal(await again.page.locator('#export-waypoints').isDisabled(), false);
  const b = await viewBoxOf(again.page, back.known);
  assert.ok(
    b.w >= b.cw - 2 * 18 - 1 || b.h >= b.ch * 0.75,
    `the reopened map fits its known box: ${JSON.stringify(b)}`,
  );
  assert.deepEqual(again.problems, []);
  await again.context.close();
});

// ---- #25 item 4, #27 item 4: the one capping rule of dense layers ----

test('dense layers follow one capping rule: the segments nearest the view’s centre, and a note saying how many', async () => {
  const { page, problems, context } = await open();
  const r = await page.evaluate(async () => {
    const { capNearest, capNote, MAX_DRAWN } = await import('./www/dense.js');
    const v = window.turnpath.view;
    // A row of 3 × MAX_DRAWN short vertical segments across x; the view's centre is over one x.
    const n = 3 * MAX_DRAWN;
    const nodes = new Float64Array(4 * n);
    const pairs = new Uint32Array(2 * n);
    for (let i = 0; i < n; i++) {
      nodes.set([i, 0, i, 1], 4 * i);
      pairs.set([2 * i, 2 * i + 1], 2 * i);
    }
    const [cx] = v.toWorld(v.width / 2, v.height / 2);
    const c = capNearest(nodes, pairs, v);
    const xs = [];
    for (let k = 0; k < c.pairs.length; k += 2) xs.push(nodes[2 * c.pairs[k]]);
    const worstIn = Math.max(...xs.map((x) => Math.abs(x - cx)));
    const kept = new Set(xs);
    let bestOut = Infinity;
    for (let i = 0; i < n; i++) if (!kept.has(i)) bestOut = Math.min(bestOut, Math.abs(i - cx));
    const small = capNearest(nodes, pairs.subarray(0, 20), v);
    return {
      shown: c.pairs.length / 2,
      total: c.total,
      worstIn,
      bestOut,
      smallWhole: small.pairs.length === 20,
      note: capNote('Visibility graph', c.pairs.length / 2, c.total),
      max: MAX_DRAWN,
    };
  });
  assert.equal(r.shown, r.max);
  assert.equal(r.total, 3 * r.max);
  assert.ok(r.worstIn <= r.bestOut + 1e-9, `nearest first: ${r.worstIn} vs ${r.bestOut}`);
  assert.ok(r.smallWhole, 'below the cap every segment is drawn');
  assert.equal(
    r.note,
    `Visibility graph: showing ${r.max.toLocaleString('en-US')} of ${(3 * r.max).toLocaleString('en-US')} segments, nearest the view’s centre`,
  );
  assert.deepEqual(problems, []);
  await context.close();
});

test('a big map’s first plan answers the query alone, over its mesh (the dense layers off before it), and no link JSON is written', async () => {
  const { page, problems, context } = await open();
  // 200 × 200 cells with a one-cell pillar every 3 cells: 4,356 pillars, 17,424 corners
  // (past the link's 2,000 obstacles and 10,000 vertices, and the dense layers' 300 nodes).
  const n = 200;
  const rows = [];
  for (let y = 0; y < n; y++) {
    let row = '';
    for (let x = 0; x < n; x++) row += x % 3 === 1 && y % 3 === 1 ? '@' : '.';
    rows.push(row);
  }
  const grid = `type octile\nheight ${n}\nwidth ${n}\nmap\n${rows.join('\n')}\n`;
  await page.evaluate(() => {
    const app = window.turnpath;
    const seen = (window.__seen = { graphs: /** @type {string[]} */ ([]), encoded: 0 });
    app.plannedHooks.push(() => seen.graphs.push(app.plan.graph));
    const encode = app.shareApi.encodeLink;
    app.shareApi.encodeLink = (s, u) => {
      // Only the big map's link counts (the panel's defaults go through the codec with a bare scene).
      if (JSON.parse(s).obstacles.length > 2000) seen.encoded++;
      return encode(s, u);
    };
  });
  assert.equal(await page.locator('#layer-visibility').isChecked(), true, 'the default map shows the graph');
  await chooseMap(page, [{ name: 'pillars.map', mimeType: 'text/plain', buffer: Buffer.from(grid) }]);
  await frames(page, 20); // the link's write, queued after the load
  const r = await page.evaluate(() => ({
    seen: window.__seen,
    corners: window.turnpath.editor.scene.obstacles.reduce(
      (k, o) => k + (Array.isArray(o) ? o.length : o.outer.length),
      0,
    ),
    reachable: window.turnpath.plan.reachable,
    hash: location.hash,
  }));
  assert.ok(r.corners > 10_000, `${r.corners} corners`);
  assert.equal(r.seen.graphs[0], 'mesh', `the first plan of the map built ${r.seen.graphs[0]}`);
  assert.ok(r.reachable);
  assert.equal(await page.locator('#layer-visibility').isChecked(), false);
  assert.match(
    await page.locator('#dense-note').textContent(),
    /^\d+ nodes: the visibility graph and forbidden paths start off/,
  );
  assert.equal(r.seen.encoded, 0, 'a map over the link limits is refused before its JSON is written');
  assert.equal(r.hash, '', 'no stale link of the map before');
  // Sharing it still says why it cannot be.
  await page.locator('#copy-link').click();
  await page.waitForFunction(() => /vertices|obstacles/.test(document.querySelector('#share-note')?.textContent ?? ''));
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

test('a map with rooms draws its band as the engine’s rings, each closed on itself: no bridge edge', async () => {
  const { page, problems, context } = await open();
  await chooseMap(page, [pgmFile(), yamlFile]);
  await setBand(page, 0.1, 2); // the field in metres: 0.1 m is 2 px
  // The rings of the paths the next frame fills in the band's paint (dashed, amber).
  const { drawn, rings, holeOf } = await page.evaluate(async () => {
    const P = CanvasRenderingContext2D.prototype;
    const saved = { beginPath: P.beginPath, moveTo: P.moveTo, lineTo: P.lineTo, fill: P.fill };
    /** @type {number[][][]} */
    let path = [];
    /** @type {number[][][][]} */
    const bands = [];
    P.beginPath = function () {
      path = [];
      return saved.beginPath.call(this);
    };
    P.moveTo = function (x, y) {
      path.push([[x, y]]);
      return saved.moveTo.call(this, x, y);
    };
    P.lineTo = function (x, y) {
      path.at(-1)?.push([x, y]);
      return saved.lineTo.call(this, x, y);
    };
    P.fill = function (...a) {
      if (this.getLineDash().length > 0 && String(this.fillStyle).includes('251, 191, 36')) bands.push(path);
      return saved.fill.apply(this, a);
    };
    const app = /** @type {any} */ (window).turnpath;
    app.redraw();
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    Object.assign(P, saved);
    const o = app.plan.inflated;
    const rings = [];
    for (let i = 0; i + 1 < o.offsets.length; i++) {
      const ring = [];
      for (let j = o.offsets[i]; j < o.offsets[i + 1]; j++) ring.push([o.xy[2 * j], o.xy[2 * j + 1]]);
      rings.push(ring);
    }
    return { drawn: bands, rings, holeOf: [...(o.holeOf ?? [])] };
  });
  // The map's walls are one polygon whose floor is a room: its exterior, then the room.
  assert.ok(holeOf.length >= 1, `rooms: ${holeOf}`);
  assert.equal(drawn.length, rings.length - holeOf.length, 'one path per band, its rooms in it');
  const flat = drawn.flat();
  assert.equal(flat.length, rings.length, 'every ring drawn once');
  const key = (/** @type {number[][]} */ r) => JSON.stringify(r);
  const want = new Set(rings.map(key));
  for (const r of flat) {
    // Each drawn ring is one of the engine's, closed on itself; a keyhole ring (a bridge
    // to a room) would visit its bridge's ends twice.
    assert.ok(want.has(key(r)), `a drawn ring of ${r.length} points is not the engine's`);
    assert.equal(new Set(r.map((q) => q.join())).size, r.length, 'a ring visits a point twice');
  }
  await screenshot(page, 'maps-band-rooms-1280');
  assert.deepEqual(problems, []);
  await context.close();
});
