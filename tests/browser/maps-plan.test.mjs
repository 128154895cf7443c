// Planning on maps in the app: no path names and marks what blocks the way, with the setting
// that would change it, on one header line (issue 11); dense layers follow one capping rule,
// a big map's first plan answers over its mesh, and a band with rooms draws as the engine's
// rings (issue 25 item 4, issue 27 item 4). Opening maps is maps.test.mjs, editing them
// maps-edit.test.mjs; the maps are made here and in maps-fixtures.mjs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useServerAndBrowser, openReady, screenshot, settled, chooseMap, frames, summaryText } from './harness.mjs';
import { pgmFile, yamlFile, setBand } from './maps-fixtures.mjs';

const site = useServerAndBrowser();

const open = (viewport) => openReady(site, viewport);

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
