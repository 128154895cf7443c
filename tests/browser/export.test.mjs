// Exports for slides, checked by opening the files: the PNG is downloaded and decoded here
// (size and pixels), the SVG parsed and its elements checked.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { inflateSync } from 'node:zlib';
import { writeFile, mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import { useServerAndBrowser, openPage, waitReady, frames, SHOTS } from './harness.mjs';
import { hexagonField } from './teach/scenes.js';

const site = useServerAndBrowser();

/** Decode an 8-bit RGB or RGBA PNG (what Chromium writes): width, height, RGBA pixels. */
function decodePNG(buf) {
  assert.equal(buf.subarray(1, 4).toString('latin1'), 'PNG');
  let pos = 8;
  let width = 0,
    height = 0,
    type = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const kind = buf.subarray(pos + 4, pos + 8).toString('latin1');
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (kind === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      assert.equal(data[8], 8, 'bit depth');
      type = data[9];
      assert.ok(type === 2 || type === 6, `colour type ${type}`);
    } else if (kind === 'IDAT') idat.push(data);
    pos += 12 + len;
  }
  const bpp = type === 6 ? 4 : 3;
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * bpp;
  const out = Buffer.alloc(width * height * 4);
  let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)];
    const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? line[i - bpp] : 0,
        b = prev[i],
        c = i >= bpp ? prev[i - bpp] : 0;
      const p = a + b - c,
        pa = Math.abs(p - a),
        pb = Math.abs(p - b),
        pc = Math.abs(p - c);
      const pred =
        f === 1
          ? a
          : f === 2
            ? b
            : f === 3
              ? (a + b) >> 1
              : f === 4
                ? pa <= pb && pa <= pc
                  ? a
                  : pb <= pc
                    ? b
                    : c
                : 0;
      line[i] = (line[i] + pred) & 255;
    }
    for (let x = 0; x < width; x++) {
      for (let k = 0; k < 3; k++) out[4 * (y * width + x) + k] = line[x * bpp + k];
      out[4 * (y * width + x) + 3] = bpp === 4 ? line[x * bpp + 3] : 255;
    }
    prev = line;
  }
  return { width, height, px: out };
}

/** Pixels near an RGB colour. */
function count(img, [r, g, b], tol = 40) {
  let n = 0;
  for (let i = 0; i < img.px.length; i += 4) {
    if (Math.abs(img.px[i] - r) + Math.abs(img.px[i + 1] - g) + Math.abs(img.px[i + 2] - b) < tol) n++;
  }
  return n;
}

async function download(page, click) {
  const [d] = await Promise.all([page.waitForEvent('download'), click()]);
  return { name: d.suggestedFilename(), bytes: await readFile(await d.path()) };
}

async function openFigure9(page) {
  await waitReady(page);
  await page.selectOption('#example', 'figure9');
  await page.waitForFunction(() => /37\.43/.test(document.querySelector('#summary')?.textContent ?? ''));
  await page.locator('#export > summary').click();
}

test('PNG at 1×, 2× and 4×: the map alone, no page margins or selection, S, G and the path drawn', async () => {
  const { page, problems, context } = await openPage(site.browser, site.server.url);
  await openFigure9(page);
  // Select an obstacle: its highlight must not reach the export.
  await page.evaluate(() => window.turnpath.select(0));
  const sizes = [];
  for (const f of ['1', '2', '4']) {
    await page.fill('#export-scale', f);
    const { name, bytes } = await download(page, () => page.locator('#export-png').click());
    assert.equal(name, `turnpath-map@${f}x.png`);
    const img = decodePNG(bytes);
    sizes.push([img.width, img.height]);
    if (f === '2') {
      // White all round (no grey page margin #e8edf3), the purple path, green S, red G.
      for (const [x, y] of [
        [0, 0],
        [img.width - 1, 0],
        [0, img.height - 1],
        [img.width - 1, img.height - 1],
      ]) {
        const i = 4 * (y * img.width + x);
        assert.deepEqual([...img.px.subarray(i, i + 3)], [255, 255, 255], `corner ${x},${y}`);
      }
      // The whole border is white: no grey page margin, toolbar or other chrome.
      let grey = 0;
      for (let x = 0; x < img.width; x++)
        for (const y of [0, 1, img.height - 2, img.height - 1]) if (img.px[4 * (y * img.width + x)] !== 255) grey++;
      for (let y = 0; y < img.height; y++)
        for (const x of [0, 1, img.width - 2, img.width - 1]) if (img.px[4 * (y * img.width + x)] !== 255) grey++;
      assert.equal(grey, 0, 'no page margin');
      assert.ok(count(img, [0x7c, 0x3a, 0xed]) > 500, 'the path');
      assert.ok(count(img, [0x16, 0xa3, 0x4a]) > 200, 'the S marker');
      assert.ok(count(img, [0xdc, 0x26, 0x26]) > 200, 'the G marker');
    }
  }
  const [one, two, four] = sizes;
  assert.ok(Math.abs(two[0] - 2 * one[0]) <= 2 && Math.abs(four[1] - 4 * one[1]) <= 4, JSON.stringify(sizes));
  // The frame is the map and its markers, not the window.
  const vw = await page.evaluate(() => window.turnpath.view.width);
  assert.ok(one[0] < vw, `${one[0]} < ${vw}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('SVG: every visible layer and overlay, S and G whole, labels and forbidden paths included', async () => {
  const { page, problems, context } = await openPage(site.browser, site.server.url);
  await openFigure9(page);
  for (const name of ['Forbidden paths', 'Node labels D1…Dk']) await page.getByRole('checkbox', { name }).check();
  // A teaching highlight: the step-through a few steps in.
  await page.locator('#teach > summary').click();
  await page.locator('#teach-step > summary').click();
  for (let i = 0; i < 4; i++) await page.getByRole('button', { name: 'Step', exact: true }).click();
  await frames(page, 2);
  const { name, bytes } = await download(page, () => page.locator('#export-svg').click());
  assert.equal(name, 'turnpath-map.svg');
  const facts = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const svg = doc.documentElement;
    const [, , w, h] = svg.getAttribute('viewBox').split(' ').map(Number);
    const texts = [...doc.querySelectorAll('text')].map((t) => t.textContent);
    const strokes = [...doc.querySelectorAll('path')].map((p) => p.getAttribute('stroke'));
    // Every path's points inside the frame.
    let outside = 0;
    for (const p of doc.querySelectorAll('path')) {
      const nums = (p.getAttribute('d').match(/-?\d+(\.\d+)?/g) ?? []).map(Number);
      for (let i = 0; i + 1 < nums.length; i += 2) if (nums[i] < -0.5 || nums[i] > w + 0.5) outside++;
    }
    const parseError = doc.querySelector('parsererror') !== null;
    return { w, h, texts, strokes, outside, parseError, root: svg.nodeName };
  }, bytes.toString('utf8'));
  assert.equal(facts.parseError, false);
  assert.equal(facts.root, 'svg');
  assert.ok(facts.texts.includes('S') && facts.texts.includes('G'), 'the S and G letters');
  assert.ok(facts.texts.includes('D14') && facts.texts.includes('D2'), 'node labels');
  assert.ok(facts.strokes.includes('rgba(239, 68, 68, 0.75)'), 'forbidden paths');
  assert.ok(facts.strokes.includes('#7c3aed'), 'the path');
  assert.ok(facts.strokes.includes('#0f9d8a'), 'the step-through’s Dijkstra-mode highlight');
  assert.ok(
    facts.texts.some((t) => /^D\d+: /.test(t) || /^L\(\d+\)/.test(t) || /^D\d+$/.test(t)),
    'a teaching tag',
  );
  assert.equal(facts.outside, 0, 'nothing outside the frame');
  // S at (0, 0) and G at (25, 25) sit in the corners: their circles are whole.
  const circles = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    return [...doc.querySelectorAll('path')]
      .filter((p) => ['#16a34a', '#dc2626'].includes(p.getAttribute('fill')))
      .map((p) => p.getAttribute('d'));
  }, bytes.toString('utf8'));
  assert.ok(circles.length >= 2, 'S and G discs');
  assert.deepEqual(problems, []);
  await context.close();
});

/** Figure 9 with its node labels and the paper-vs-exact overlay on (the slide). */
async function figure9Compared(page) {
  await openFigure9(page);
  await page.getByRole('checkbox', { name: 'Node labels D1…Dk' }).check();
  await page.locator('#teach > summary').click();
  await page.locator('#teach-compare > summary').click();
  await page.locator('.teach-compare-toggle').check();
  await page.waitForSelector('.teach-paper-len');
  await frames(page, 2);
}

/**
 * Open an exported SVG file itself in Chromium and measure it there: every text element's
 * box (getBBox), the frame, and the polylines of the given strokes.
 */
async function measureSvg(browser, name, svg, strokes) {
  await mkdir(SHOTS, { recursive: true });
  const file = join(SHOTS, name);
  await writeFile(file, svg);
  const context = await browser.newContext({ viewport: { width: 1400, height: 900 } });
  const page = await context.newPage();
  await page.goto(`file://${file}`);
  const facts = await page.evaluate((strokes) => {
    const root = document.documentElement;
    const [, , w, h] = root.getAttribute('viewBox').split(' ').map(Number);
    const texts = [...document.querySelectorAll('text')].map((t) => {
      const b = t.getBBox();
      return { text: t.textContent, box: [b.x, b.y, b.x + b.width, b.y + b.height] };
    });
    const lines = [];
    for (const p of document.querySelectorAll('path')) {
      if (!strokes.includes(p.getAttribute('stroke'))) continue;
      const pts = (p.getAttribute('d').match(/-?\d+(\.\d+)?/g) ?? []).map(Number);
      if (/A/.test(p.getAttribute('d'))) continue; // arcs: markers, not lines
      for (let i = 0; i + 3 < pts.length; i += 2) lines.push([pts[i], pts[i + 1], pts[i + 2], pts[i + 3]]);
    }
    // What is drawn after the S letter: only the G marker (S and G are on top of the map).
    const all = [...root.children];
    const s = all.findIndex((e) => e.nodeName === 'text' && e.textContent === 'S');
    const g = all.findIndex((e) => e.nodeName === 'text' && e.textContent === 'G');
    // (After G come the title, legend and caption, in their own bands.)
    const afterS = all
      .slice(s + 1, g)
      .filter((e) => !(e.nodeName === 'path' && e.getAttribute('fill') !== 'none') && e.textContent !== 'G')
      .map((e) => e.outerHTML.slice(0, 80));
    return { w, h, texts, lines, afterS };
  }, strokes);
  await page.screenshot({ path: file.replace(/\.svg$/, '.png') });
  await context.close();
  return facts;
}

/** Whether segment [ax, ay, bx, by] meets box [x0, y0, x1, y1] (clipped, an independent check). */
function crosses([ax, ay, bx, by], [x0, y0, x1, y1]) {
  const n = Math.max(2, Math.ceil(Math.hypot(bx - ax, by - ay) / 0.25));
  for (let i = 0; i <= n; i++) {
    const x = ax + ((bx - ax) * i) / n,
      y = ay + ((by - ay) * i) / n;
    if (x > x0 && x < x1 && y > y0 && y < y1) return true;
  }
  return false;
}

/** The checks every slide export must pass, measured in the rendered file. */
function assertLaidOut(facts, what) {
  const { w, h, texts } = facts;
  assert.deepEqual(facts.afterS, [], `${what}: nothing drawn over the S and G markers`);
  for (const t of texts) {
    const [x0, y0, x1, y1] = t.box;
    assert.ok(
      x0 >= 0 && y0 >= 0 && x1 <= w && y1 <= h,
      `${what}: “${t.text}” ${t.box.map(Math.round)} inside ${w}×${h}`,
    );
  }
  // Boxes may touch by a fraction of a pixel (font rounding), never overlap.
  const shrink = ([x0, y0, x1, y1]) => [x0 + 0.5, y0 + 0.5, x1 - 0.5, y1 - 0.5];
  for (let i = 0; i < texts.length; i++)
    for (let j = i + 1; j < texts.length; j++) {
      const [a, b] = [shrink(texts[i].box), shrink(texts[j].box)];
      assert.ok(
        !(a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]),
        `${what}: “${texts[i].text}” and “${texts[j].text}” overlap`,
      );
    }
  // No node label under the path, the comparison's paths or an obstacle's or the band's outline.
  for (const t of texts.filter((t) => /^D\d+$/.test(t.text)))
    for (const l of facts.lines)
      assert.ok(!crosses(l, shrink(shrink(t.box))), `${what}: ${t.text} under a line ${l.map(Math.round)}`);
}

const LINES = ['#7c3aed', '#1f6feb', '#d97706', '#1e293b', 'rgba(217, 119, 6, 0.9)'];

test('slide export of Figure 9 (SVG rendered in Chromium): legend with both lengths, every label and S/G inside, none overlapping', async () => {
  const { page, problems, context } = await openPage(site.browser, site.server.url);
  await figure9Compared(page);
  await page.fill('#export-title', 'Figure 9: the exact test against the paper’s detection points');
  await page.fill(
    '#export-caption',
    'The paper’s sampled test lets D13 → D14 through O2, so its path is shorter than the exact one; the labels D1…D14 are the paper’s node names.',
  );
  for (const slide of [false, true]) {
    await page.locator('#export-slide').setChecked(slide);
    const { bytes } = await download(page, () => page.locator('#export-svg').click());
    const name = slide ? 'export-figure9-slide.svg' : 'export-figure9.svg';
    const facts = await measureSvg(site.browser, name, bytes.toString('utf8'), LINES);
    const all = facts.texts.map((t) => t.text);
    for (const t of ['S', 'G', 'D1', 'D7', 'D13', 'D14', 'exact test: path 37.43', 'paper’s test: path 37.24'])
      assert.ok(all.includes(t), `${name}: “${t}” in ${JSON.stringify(all)}`);
    assert.ok(all.some((t) => t.startsWith('Figure 9')) && all.some((t) => t.startsWith('The paper’s sampled')));
    // Every node D1…D14 has its label on this small map (none culled).
    for (let i = 1; i <= 14; i++) assert.ok(all.includes(`D${i}`), `${name}: D${i}`);
    assertLaidOut(facts, name);
    if (slide) assert.equal(facts.w / facts.h, 16 / 9, 'a 16:9 slide');
  }
  // The PNG of the slide at 2×: 2560 × 1440.
  await page.fill('#export-scale', '2');
  const png = decodePNG((await download(page, () => page.locator('#export-png').click())).bytes);
  assert.deepEqual([png.width, png.height], [2560, 1440]);
  await page.fill('#export-scale', '1.5');
  const png15 = decodePNG((await download(page, () => page.locator('#export-png').click())).bytes);
  assert.deepEqual([png15.width, png15.height], [1920, 1080], 'any scale');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the label culling rule on a big map: above 300 nodes only the path’s nodes are labelled, and left-out labels are counted', async () => {
  const { page, problems, context } = await openPage(site.browser, site.server.url);
  await waitReady(page);
  const scene = hexagonField(110, 11, 1200, 1100); // 662 nodes
  await page.evaluate((s) => window.turnpath.editor.load(s, false), scene);
  await page.evaluate(() => window.turnpath.settled());
  await page.getByRole('checkbox', { name: 'Node labels D1…Dk' }).check();
  const facts = await page.evaluate(async () => {
    const { sceneSVG } = await import('./www/export.js');
    const app = window.turnpath;
    const { exportState } = await import('./www/io.js');
    const { svg, dropped } = sceneSVG(app.view, { ...exportState(app), overlays: [] });
    const labels = [...new DOMParser().parseFromString(svg, 'image/svg+xml').querySelectorAll('text')]
      .map((t) => t.textContent)
      .filter((t) => /^D\d+$/.test(t));
    return { nodes: app.plan.nodes.length / 2, path: [...app.plan.pathNodes], labels, dropped };
  });
  assert.ok(facts.nodes > 300, `${facts.nodes} nodes`);
  const onPath = new Set(facts.path.map((i) => `D${i + 1}`));
  assert.ok(facts.labels.length > 0);
  for (const l of facts.labels) assert.ok(onPath.has(l), `${l} is on the path`);
  assert.equal(facts.labels.length + facts.dropped, onPath.size, 'each path node labelled or counted as left out');
  assert.deepEqual(problems, []);
  await context.close();
});
