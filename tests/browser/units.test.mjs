// Maps in their own units (#27 items 5 and 8): on a Moving AI map (cells of 2 px) and a
// framed ROS map (metres) the Learn stepper's cost table, the panel's length fields and
// the no-path header speak the scene's unit; both blocked ends are named and ringed; the
// header never cuts a word or a number, on a desktop and on a 390 × 844 phone.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  useServerAndBrowser,
  openReady,
  settled,
  chooseMap,
  screenshot,
  frames,
  summaryText,
  screenOf,
  ROOT,
} from './harness.mjs';

const site = useServerAndBrowser();

/** A Moving AI grid, 20 × 12 cells: wall 1 at x = 15 above y = 8, wall 2 at x = 5 below y = 3. */
function wallsGrid() {
  const rows = Array.from({ length: 12 }, (_, y) =>
    Array.from({ length: 20 }, (_, x) => ((x === 5 && y > 3) || (x === 15 && y < 8) ? '@' : '.')).join(''),
  );
  const text = `type octile\nheight 12\nwidth 20\nmap\n${rows.join('\n')}\n`;
  return { name: 'walls.map', mimeType: 'text/plain', buffer: Buffer.from(text) };
}

/** The framed ROS map of tests/data: a 20 × 10 PNG at 5 cm a pixel, with its YAML. */
const rosFiles = () => [
  { name: 'room.png', mimeType: 'image/png', buffer: readFileSync(join(ROOT, 'tests/data/room.png')) },
  { name: 'room_png.yaml', mimeType: 'application/yaml', buffer: readFileSync(join(ROOT, 'tests/data/room_png.yaml')) },
];

const open = (viewport) => openReady(site, viewport);

/** Put the start and the goal at `s` and `g` (px), as dragging them does. */
async function moveEnds(page, s, g) {
  await page.evaluate(
    ([s, g]) => {
      const e = window.turnpath.editor;
      e.nudge({ kind: 'start' }, s[0] - e.scene.start[0], s[1] - e.scene.start[1]);
      e.nudge({ kind: 'goal' }, g[0] - e.scene.goal[0], g[1] - e.scene.goal[1]);
    },
    [s, g],
  );
  await settled(page);
}

/** The stepper's cost head and the goal's cost after End. */
async function goalCost(page) {
  await page.locator('.teach-stepper button', { hasText: /^End$/ }).click();
  await frames(page, 2);
  return page.evaluate(() => {
    const head = [...document.querySelectorAll('.teach-labels thead th')].map((t) => t.textContent);
    const rows = [...document.querySelectorAll('.teach-labels tbody tr[data-node]')];
    return { head, goal: rows[rows.length - 1].children[3].textContent };
  });
}

test('Learn’s cost table reads in cells on a Moving AI map and in metres on a framed ROS map', async () => {
  const { page, problems, context } = await open();
  await page.locator('#teach > summary').click();
  await page.locator('#teach-step > summary').click();
  await chooseMap(page, [wallsGrid()]);
  const cells = /path (\d+\.\d\d) cells \((\d+\.\d\d) px\)$/.exec(await summaryText(page));
  assert.ok(cells, await summaryText(page));
  let t = await goalCost(page);
  assert.deepEqual(t.head, ['Node', '(x, y) px', 'Source', 'Cost (cells)', 'Mode']);
  // The goal's cost is the path's length in cells (half its px), not in px.
  assert.ok(Math.abs(Number(t.goal) - Number(cells[1])) < 0.011, `${t.goal} vs ${cells[0]}`);
  assert.ok(Math.abs(2 * Number(t.goal) - Number(cells[2])) < 0.03, `${t.goal} vs ${cells[0]}`);
  await screenshot(page, 'units-learn-cells');

  await chooseMap(page, rosFiles());
  const metres = /path (\d+\.\d\d) m \((\d+\.\d\d) px\)$/.exec(await summaryText(page));
  assert.ok(metres, await summaryText(page));
  t = await goalCost(page);
  assert.equal(t.head[3], 'Cost (m)');
  assert.ok(Math.abs(Number(t.goal) - Number(metres[1])) < 0.011, `${t.goal} vs ${metres[0]}`);
  assert.ok(Number(t.goal) < Number(metres[2]) / 10, `metres, not px: ${t.goal}`);
  assert.deepEqual(problems, []);
  await context.close();
});

/** Red (#dc2626) pixels of the canvas within `r` px of each page point. */
async function redNear(page, points, r = 30) {
  return page.evaluate(
    ([points, r]) => {
      const c = document.getElementById('view');
      const box = c.getBoundingClientRect();
      const k = c.width / box.width;
      const g = c.getContext('2d');
      return points.map(([x, y]) => {
        const [cx, cy] = [(x - box.left) * k, (y - box.top) * k];
        const d = g.getImageData(cx - r * k, cy - r * k, 2 * r * k, 2 * r * k).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i] > 200 && d[i + 1] < 60 && d[i + 2] < 60) n++;
        return n;
      });
    },
    [points, r],
  );
}

/** What the summary shows (its out-of-view words left out) and whether it fits its box. */
async function shown(page) {
  return page.locator('#summary').evaluate((e) => ({
    full: e.textContent ?? '',
    seen: /** @type {HTMLElement} */ (e).innerText,
    fits: e.scrollWidth <= e.clientWidth && e.scrollHeight <= e.clientHeight + 1,
    cut: !!e.querySelector('.summary-more'),
  }));
}

for (const viewport of [
  { width: 1280, height: 800 },
  { width: 800, height: 700 },
  { width: 390, height: 844 },
]) {
  test(`both blocked ends of a Moving AI map are named and ringed; the header fits whole words (${viewport.width} px)`, async () => {
    const { page, problems, context } = await open(viewport);
    await chooseMap(page, [wallsGrid()]);
    const barHeight = async () => (await page.locator('.bar').boundingBox()).height;
    const before = await barHeight();
    // The start in wall 2's pixels, the goal in wall 1's.
    const [start, goal] = [
      [11, 17],
      [31, 5],
    ];
    await moveEnds(page, start, goal);
    const why = await page.evaluate(() => window.turnpath.plan.why);
    assert.equal(why.message, 'the start is inside obstacle 2, and the goal is inside obstacle 1');
    assert.deepEqual(why.marks, [start, goal]);
    const s = await shown(page);
    assert.equal(s.full.replace(/^.* · no path/, 'no path'), `no path: ${why.message}`);
    assert.ok(s.fits, `the summary fits its box: ${JSON.stringify(s)}`);
    // Whatever is left out is whole words: what shows is the full answer's first words.
    const words = s.seen
      .replace(/^.* · /, '')
      .trim()
      .split(/\s+/);
    const all = `no path: ${why.message}`.split(/\s+/);
    assert.deepEqual(words, all.slice(0, words.length), s.seen);
    if (viewport.width !== 800) assert.equal(words.length, all.length, `the whole answer shows: ${s.seen}`);
    else assert.ok(s.cut || words.length === all.length, s.seen);
    assert.equal(await barHeight(), before, 'the header keeps its height');
    // Both ends carry the red ring, the goal as well as the start.
    const red = await redNear(page, [await screenOf(page, start), await screenOf(page, goal)], 26);
    const far = await redNear(page, [await screenOf(page, [20, 22])], 26);
    assert.ok(red[0] > 150 && red[1] > 150, `rings at both ends: ${red}`);
    assert.ok(far[0] < 20, `no ring elsewhere: ${far}`);
    await screenshot(page, `units-both-blocked-${viewport.width}`);
    assert.deepEqual(problems, []);
    await context.close();
  });
}

/** A field's label text (its own text, the input's value not included). */
const labelOf = (page, id) =>
  page.locator(`#${id}`).evaluate((e) =>
    [.../** @type {HTMLInputElement} */ (e.labels?.[0]?.childNodes ?? [])]
      .filter((n) => n.nodeType === Node.TEXT_NODE)
      .map((n) => n.textContent)
      .join('')
      .trim(),
  );

test('the panel’s length fields show the scene’s unit and give the engine px', async () => {
  const { page, problems, context } = await open();
  const limits = await page.evaluate(() => window.turnpath.limits.simplify);
  await chooseMap(page, [wallsGrid()]);
  assert.equal(await labelOf(page, 'v-margin'), 'Band (cells)');
  assert.equal(await labelOf(page, 'map-simplify'), 'Map corner simplification (cells)');
  assert.equal(await labelOf(page, 'reg-radius'), 'Radius (cells)');
  assert.equal(Number(await page.locator('#map-simplify').inputValue()), limits.default / 2);
  assert.equal(await page.locator('#v-margin').getAttribute('step'), '0.25');
  // The arrow keys' steps (px) said in cells too.
  assert.match(
    (await page.locator('#item-note').textContent()) ?? '',
    /1 px = 0\.50 cells \(Shift: 10 px = 5\.00 cells\)/,
  );
  // The vehicle's limits beside their metres in cells, not px.
  assert.match(
    (await page.locator('#limits').textContent()) ?? '',
    /^R_min \d+\.\d+ m \(\d+(\.\d)? cells\) · L_min \d+\.\d+ m \(\d+(\.\d)? cells\)$/,
  );
  // A band typed in cells reaches the engine in px (2 px a cell).
  await page.locator('#vehicle-params').evaluate((d) => /** @type {HTMLDetailsElement} */ (d.open = true));
  await page.locator('#v-margin').fill('1.5');
  await page.locator('#v-margin').dispatchEvent('change');
  await page.waitForFunction(() => window.turnpath.editor.scene.margin === 3);
  await settled(page);
  assert.equal(await page.locator('#v-margin').inputValue(), '1.5');
  // A click's regular polygon takes the radius in cells: 1 cell is 2 px (under the cap of
  // a tenth of the map's 24 px).
  await page.locator('#reg-radius').fill('1');
  assert.equal(await page.evaluate(() => window.turnpath.regularRadius()), 2);

  // The framed ROS map: metres (20 px a metre); the band shows its px in metres.
  await chooseMap(page, rosFiles());
  assert.equal(await labelOf(page, 'v-margin'), 'Band (m)');
  assert.match((await page.locator('#item-note').textContent()) ?? '', /1 px = 0\.05 m \(Shift: 10 px = 0\.50 m\)/);
  assert.equal(await labelOf(page, 'map-simplify'), 'Map corner simplification (m)');
  assert.match((await page.locator('#limits').textContent()) ?? '', /^R_min \d+\.\d+ m · L_min \d+\.\d+ m$/);
  assert.equal(Number(await page.locator('#map-simplify').inputValue()), limits.default / 20);
  const margin = await page.evaluate(() => window.turnpath.editor.scene.margin);
  assert.equal(Number(await page.locator('#v-margin').inputValue()), margin / 20);
  // A simplification out of range is refused in the unit shown, the field put back.
  await page.locator('#map-simplify').fill('99');
  await page.locator('#map-simplify').dispatchEvent('change');
  assert.match(
    (await page.locator('#alert').textContent()) ?? '',
    new RegExp(
      `must be a number of m from ${limits.min / 20} to ${limits.max / 20}; it stays ${limits.default / 20}\\.`,
    ),
  );
  assert.equal(Number(await page.locator('#map-simplify').inputValue()), limits.default / 20);

  // A drawn example is in px again: the typed px come back as they were.
  await page.selectOption('#example', { index: 1 });
  await settled(page);
  const unit = await page.evaluate(async () => (await import('./www/units.js')).unitOf(window.turnpath.editor.scene));
  assert.equal(await labelOf(page, 'v-margin'), `Band (${unit || 'units'})`);
  assert.equal(Number(await page.locator('#map-simplify').inputValue()), limits.default);
  assert.deepEqual(problems, []);
  await context.close();
});
