// Opening real maps in the app (issue 11, items 4–6; issue 27, items 5 and 6): a ROS map's
// PGM alone, or with its YAML chosen or dropped together, a PNG map, and a Moving AI grid open
// through the file picker and the drop zone; broken files alert and keep the map; with a map
// frame the start, goal, path and cursor read in metres and the path downloads as waypoints;
// maps read in their own units, Fit frames their known area and a link keeps the frame.
// Planning on maps is maps-plan.test.mjs, editing them maps-edit.test.mjs; the maps are made
// here and in maps-fixtures.mjs, not copied from anywhere.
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
import { W, H, RES, roomPgm, YAML, toMetres, pgmFile, yamlFile, setBand, gapGrid } from './maps-fixtures.mjs';

const site = useServerAndBrowser();

const open = (viewport) => openReady(site, viewport);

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
  await chooseMap(page, [gapGrid()]);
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
