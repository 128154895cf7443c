// Issue 15 in the browser: an Inkscape SVG opens (and drops) as a map, a curve is refused
// naming the element with the map kept; a floor plan's page, stroked walls and donut read by
// the one paint rule, as its note says (issue 27, item 7); an engine panic shows its message; and the app and
// the CLI read the same pictures the same way (a transparent PNG, a colour-profiled JPEG).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { deflateSync, crc32 } from 'node:zlib';
import { useServerAndBrowser, openPage, waitReady, ROOT } from './harness.mjs';

const site = useServerAndBrowser();
const INKSCAPE = readFileSync(join(ROOT, 'tests', 'data', 'inkscape_map.svg'), 'utf8');

/** The CLI next to the app: the same engine, natively. */
function cli() {
  const bin = join(ROOT, 'target', 'debug', 'turnpath');
  if (!existsSync(bin))
    execFileSync('cargo', ['build', '--quiet', '--bin', 'turnpath'], { cwd: ROOT, stdio: 'inherit' });
  return bin;
}

/** `turnpath detect` on bytes: { threshold, corners: [[x, y], …] per object }. */
function cliDetect(/** @type {Uint8Array} */ bytes, /** @type {string} */ name) {
  const dir = mkdtempSync(join(tmpdir(), 'turnpath-eco-'));
  try {
    const file = join(dir, name);
    writeFileSync(file, bytes);
    const r = JSON.parse(execFileSync(cli(), ['detect', file], { encoding: 'utf8' }));
    return { threshold: r.threshold, corners: r.objects.map((/** @type {any} */ o) => o.turning_points) };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** Open a file through "Open image…" and wait for the map to come from it. */
async function openThroughInput(page, name, mimeType, buffer) {
  const before = await page.evaluate(() => window.turnpath.imageSeq);
  await page.setInputFiles('#open-image', { name, mimeType, buffer: Buffer.from(buffer) });
  await page.waitForFunction((b) => window.turnpath.imageSeq > b && window.turnpath.jobs.running === 0, before, {
    timeout: 15000,
  });
  return page.evaluate(() => {
    const d = window.turnpath.detection;
    const corners = [];
    for (let i = 0; i + 1 < d.turningOffsets.length; i++) {
      const p = [];
      for (let j = d.turningOffsets[i]; j < d.turningOffsets[i + 1]; j++)
        p.push([d.turningPoints[2 * j], d.turningPoints[2 * j + 1]]);
      corners.push(p);
    }
    return { threshold: d.threshold, corners };
  });
}

function assertSameCorners(app, native, what, tolerance) {
  assert.equal(
    app.corners.length,
    native.corners.length,
    `${what}: objects ${JSON.stringify(app)} vs ${JSON.stringify(native)}`,
  );
  for (let i = 0; i < app.corners.length; i++) {
    assert.equal(app.corners[i].length, native.corners[i].length, `${what}: object ${i}`);
    app.corners[i].forEach((p, j) => {
      const q = native.corners[i][j];
      assert.ok(
        Math.hypot(p[0] - q[0], p[1] - q[1]) <= tolerance,
        `${what}: object ${i} corner ${j}: app ${p} vs CLI ${q}`,
      );
    });
  }
}

/** An RGBA PNG, encoded here (no image library in the tests). */
function png(w, h, rgba) {
  const chunk = (type, data) => {
    const b = Buffer.alloc(12 + data.length);
    b.writeUInt32BE(data.length, 0);
    b.write(type, 4, 'latin1');
    data.copy(b, 8);
    b.writeUInt32BE(crc32(b.subarray(4, 8 + data.length)), 8 + data.length);
    return b;
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0);
  ihdr.writeUInt32BE(h, 4);
  ihdr[8] = 8;
  ihdr[9] = 6; // 8-bit RGBA
  const raw = Buffer.alloc(h * (1 + 4 * w));
  for (let y = 0; y < h; y++) Buffer.from(rgba.buffer, y * 4 * w, 4 * w).copy(raw, y * (1 + 4 * w) + 1);
  return Buffer.concat([
    Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]),
    chunk('IHDR', ihdr),
    chunk('IDAT', deflateSync(raw)),
    chunk('IEND', Buffer.alloc(0)),
  ]);
}

/** Coverage of a pentagon per pixel (4×4 samples), so its edges are partly transparent. */
function pentagonCoverage(w, h) {
  const P = [
    [30, 12],
    [62, 22],
    [58, 52],
    [24, 56],
    [14, 30],
  ];
  const inside = (x, y) => {
    let c = false;
    for (let i = 0, j = P.length - 1; i < P.length; j = i++) {
      const [xi, yi] = P[i],
        [xj, yj] = P[j];
      if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) c = !c;
    }
    return c;
  };
  const cov = new Float64Array(w * h);
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      let n = 0;
      for (let sy = 0; sy < 4; sy++)
        for (let sx = 0; sx < 4; sx++) n += inside(x + (sx + 0.5) / 4, y + (sy + 0.5) / 4) ? 1 : 0;
      cov[y * w + x] = n / 16;
    }
  return cov;
}

/** A minimal ICC v2 display profile: sRGB primaries with a linear (gamma 1) curve. */
function linearIcc() {
  const s15 = (v) => Math.round(v * 65536);
  const xyz = (x, y, z) => {
    const b = Buffer.alloc(20);
    b.write('XYZ ', 0, 'latin1');
    b.writeInt32BE(s15(x), 8);
    b.writeInt32BE(s15(y), 12);
    b.writeInt32BE(s15(z), 16);
    return b;
  };
  const curv = Buffer.alloc(16);
  curv.write('curv', 0, 'latin1');
  curv.writeUInt32BE(1, 8);
  curv.writeUInt16BE(0x0100, 12);
  const tags = [
    ['wtpt', xyz(0.9642, 1, 0.8249)],
    ['rXYZ', xyz(0.4361, 0.2225, 0.0139)],
    ['gXYZ', xyz(0.3851, 0.7169, 0.0971)],
    ['bXYZ', xyz(0.1431, 0.0606, 0.7141)],
    ['rTRC', curv],
    ['gTRC', curv],
    ['bTRC', curv],
  ];
  let offset = 128 + 4 + 12 * tags.length;
  const table = Buffer.alloc(4 + 12 * tags.length);
  table.writeUInt32BE(tags.length, 0);
  const data = [];
  tags.forEach(([sig, b], i) => {
    table.write(sig, 4 + 12 * i, 'latin1');
    table.writeUInt32BE(offset, 8 + 12 * i);
    table.writeUInt32BE(b.length, 12 + 12 * i);
    data.push(b);
    offset += b.length;
  });
  const header = Buffer.alloc(128);
  header.writeUInt32BE(offset, 0);
  header.writeUInt32BE(0x02100000, 8);
  header.write('mntr', 12, 'latin1');
  header.write('RGB ', 16, 'latin1');
  header.write('XYZ ', 20, 'latin1');
  header.write('acsp', 36, 'latin1');
  header.writeInt32BE(s15(0.9642), 68);
  header.writeInt32BE(s15(1), 72);
  header.writeInt32BE(s15(0.8249), 76);
  return Buffer.concat([header, table, ...data]);
}

/** The JPEG with an APP2 ICC_PROFILE segment after its JFIF header. */
function withIcc(jpeg, icc) {
  let at = 2;
  if (jpeg[2] === 0xff && jpeg[3] === 0xe0) at = 4 + jpeg.readUInt16BE(4);
  const body = Buffer.concat([Buffer.from('ICC_PROFILE\0', 'latin1'), Buffer.from([1, 1]), icc]);
  const seg = Buffer.alloc(4);
  seg[0] = 0xff;
  seg[1] = 0xe2;
  seg.writeUInt16BE(body.length + 2, 2);
  return Buffer.concat([jpeg.subarray(0, at), seg, body, jpeg.subarray(at)]);
}

test('an Inkscape SVG opens and drops as a map; a curve is refused naming the element', async () => {
  const { page, context, problems } = await openPage(site.browser, site.server.url);
  await waitReady(page);
  await page.setInputFiles('#open-image', {
    name: 'classroom.svg',
    mimeType: 'image/svg+xml',
    buffer: Buffer.from(INKSCAPE),
  });
  await page.waitForFunction(() => window.turnpath.editor.scene.obstacles.length === 7 && window.turnpath.plan, null, {
    timeout: 15000,
  });
  const opened = await page.evaluate(() => {
    const a = window.turnpath;
    a.frame?.();
    return {
      start: a.editor.scene.start,
      goal: a.editor.scene.goal,
      w: a.editor.scene.width,
      h: a.editor.scene.height,
      desk: a.editor.scene.obstacles[0],
    };
  });
  assert.deepEqual(opened, {
    start: [5, 60],
    goal: [195, 60],
    w: 200,
    h: 120,
    desk: [
      [30, 40],
      [70, 40],
      [70, 60],
      [30, 60],
    ],
  });
  await page.waitForFunction(() => window.turnpath.plan && Math.abs(window.turnpath.plan.length - 190) < 1e-9, null, {
    timeout: 15000,
  });

  // A drawing with a curve: one clear alert, and the classroom stays.
  await page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(
      new File(['<svg viewBox="0 0 50 50">\n<path id="pond" d="M 0 0 Q 25 40 50 0 Z"/></svg>'], 'pond.svg', {
        type: 'image/svg+xml',
      }),
    );
    document
      .getElementById('stage')
      .dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  });
  await page.waitForFunction(() => /pond/.test(document.getElementById('alert').textContent), null, { timeout: 15000 });
  const alert = await page.locator('#alert').textContent();
  assert.match(alert, /^That drawing cannot be a map: svg: path#pond \(line 2\): curves \(Q\) are not supported/);
  // Six shapes and the floor line's stroke (a wall 1 px wide).
  assert.equal(await page.evaluate(() => window.turnpath.editor.scene.obstacles.length), 7);

  // Dropping the drawing works as opening it does.
  await page.evaluate((svg) => {
    const dt = new DataTransfer();
    dt.items.add(
      new File([svg.replace('id="desk" width="40"', 'id="desk" width="20"')], 'narrow.svg', { type: 'image/svg+xml' }),
    );
    document
      .getElementById('stage')
      .dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, INKSCAPE);
  await page.waitForFunction(() => window.turnpath.editor.scene.obstacles[0][1][0] === 50, null, { timeout: 15000 });
  assert.deepEqual(problems, []);
  await context.close();
});

test('a floor plan SVG: the white page is no obstacle, strokes are walls, the note says what was read how', async () => {
  const { page, context, problems } = await openPage(site.browser, site.server.url);
  await waitReady(page);
  // A Moving AI map first: its note must not stay once the drawing is shown.
  const rows = Array.from({ length: 6 }, (_, r) => (r === 3 ? '..@@@@....' : '..........'));
  await page.locator('#open-map').setInputFiles({
    name: 'grid.map',
    mimeType: 'text/plain',
    buffer: Buffer.from(`type octile\nheight 6\nwidth 10\nmap\n${rows.join('\n')}\n`),
  });
  await page.waitForFunction(() => /^Map from grid\.map/.test(document.querySelector('#example-note').textContent));
  await page.setInputFiles('#open-image', {
    name: 'floor_plan.svg',
    mimeType: 'image/svg+xml',
    buffer: readFileSync(join(ROOT, 'tests', 'data', 'floor_plan.svg')),
  });
  await page.waitForFunction(() => window.turnpath.editor.scene.width === 400, null, { timeout: 15000 });
  await page.evaluate(() => window.turnpath.settled());
  const map = await page.evaluate(() => {
    const s = window.turnpath.editor.scene;
    const box = (ring) => {
      const xs = ring.map((p) => p[0]);
      const ys = ring.map((p) => p[1]);
      return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
    };
    return {
      boxes: s.obstacles.map((o) => box(Array.isArray(o) ? o : o.outer)),
      holes: s.obstacles.map((o) => (Array.isArray(o) ? 0 : (o.holes ?? []).length)),
      summary: document.querySelector('#summary').textContent,
      note: document.querySelector('#example-note').textContent,
    };
  });
  // The page rect (0 0 400 300) is not among them; the outer wall is the stroke's ring, 6 wide.
  assert.equal(map.boxes.length, 6, JSON.stringify(map.boxes));
  assert.ok(!map.boxes.some((b) => b[0] <= 0 && b[1] <= 0 && b[2] >= 400 && b[3] >= 300), 'no obstacle is the page');
  assert.deepEqual(map.boxes[0], [7, 7, 393, 293], 'the outer wall: the stroke, half its width each side');
  assert.deepEqual(map.boxes[5], [270, 200, 285, 240], 'the table 1.5e1 wide');
  assert.equal(
    map.holes.reduce((a, b) => a + b, 0),
    2,
    'the room inside the outer wall and the donut’s hole are free',
  );
  assert.match(map.summary, /^6 obstacles · path \d+\.\d\d px$/);
  assert.equal(
    map.note,
    'Drawing floor_plan.svg. Read: 2 filled shapes, 3 strokes as walls of their width, 2 free insides (holes), ' +
      'rect#page (line 3) as the page, not an obstacle, 1 shape no darker than the page left out. Drag anything to edit it.',
  );
  // The next map has its own note.
  await page.setInputFiles('#open-image', {
    name: 'classroom.svg',
    mimeType: 'image/svg+xml',
    buffer: Buffer.from(INKSCAPE),
  });
  await page.waitForFunction(() =>
    /^Drawing classroom\.svg\. Read: /.test(document.querySelector('#example-note').textContent),
  );
  assert.deepEqual(problems, []);
  await context.close();
});

test('an engine panic shows its message in the alert and the console', async () => {
  const { page, context, problems } = await openPage(site.browser, site.server.url);
  await waitReady(page);
  const logged = [];
  page.on('console', (m) => {
    if (m.type() === 'error') logged.push(m.text());
  });
  await page.evaluate(async () => {
    // The module the page already runs (same URL, same instance).
    const wasm = await import(new URL('pkg/turnpath.js', document.baseURI).href);
    setTimeout(() => wasm.debug_panic('ecosystem test panic 42'));
  });
  await page.waitForFunction(() => /ecosystem test panic 42/.test(document.getElementById('alert').textContent), null, {
    timeout: 10000,
  });
  const alert = await page.locator('#alert').textContent();
  assert.match(
    alert,
    /^The engine stopped on an internal error: ecosystem test panic 42 \(at src\/wasm\/mod\.rs:\d+\)\. It was restarted with this map/,
  );
  assert.ok(
    logged.some((t) => t.includes('turnpath engine panicked: ecosystem test panic 42')),
    logged.join('\n'),
  );
  assert.ok(
    problems.every((p) => /unreachable|panicked/.test(p)),
    problems.join('\n'),
  );
  await context.close();
});

test('the app and the CLI see the same corners in a transparent PNG and a colour-profiled JPEG', async () => {
  const { page, context, problems } = await openPage(site.browser, site.server.url);
  await waitReady(page);
  const [w, h] = [80, 64];
  const cov = pentagonCoverage(w, h);

  // Transparent background, the pentagon dark with partly transparent edges.
  const rgba = new Uint8Array(4 * w * h);
  cov.forEach((c, i) => {
    rgba.set([40, 40, 40, Math.round(255 * c)], 4 * i);
  });
  const transparent = png(w, h, rgba);
  const appPng = await openThroughInput(page, 'transparent.png', 'image/png', transparent);
  const cliPng = cliDetect(transparent, 'transparent.png');
  assert.equal(appPng.corners.length, 1, 'one pentagon, not an all-obstacle picture');
  assert.equal(appPng.threshold, cliPng.threshold);
  assertSameCorners(appPng, cliPng, 'transparent PNG', 0.05);

  // A JPEG (grey 100 on 230) carrying a linear-gamma profile, which a browser would
  // otherwise convert to sRGB (100 → about 168).
  const grey = new Uint8Array(4 * w * h);
  cov.forEach((c, i) => {
    const v = Math.round(230 - 130 * c);
    grey.set([v, v, v, 255], 4 * i);
  });
  const plain = Buffer.from(
    await page.evaluate(
      async ([px, w, h]) => {
        const c = new OffscreenCanvas(w, h);
        c.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(px), w, h), 0, 0);
        return Array.from(
          new Uint8Array(await (await c.convertToBlob({ type: 'image/jpeg', quality: 0.95 })).arrayBuffer()),
        );
      },
      [Array.from(grey), w, h],
    ),
  );
  const jpeg = withIcc(plain, linearIcc());
  // The profile matters to this browser: converted, the obstacle's grey is far lighter.
  const centre = await page.evaluate(async (bytes) => {
    const blob = new Blob([new Uint8Array(bytes)], { type: 'image/jpeg' });
    const read = async (opts) => {
      const b = await createImageBitmap(blob, opts);
      const c = new OffscreenCanvas(b.width, b.height);
      const g = c.getContext('2d');
      g.drawImage(b, 0, 0);
      return g.getImageData(38, 34, 1, 1).data[0];
    };
    return { converted: await read({}), raw: await read({ colorSpaceConversion: 'none' }) };
  }, Array.from(jpeg));
  assert.ok(Math.abs(centre.raw - 100) <= 3, `raw ${centre.raw}`);
  assert.ok(centre.converted - centre.raw > 40, `the profile is applied by default: ${JSON.stringify(centre)}`);

  const appJpeg = await openThroughInput(page, 'profiled.jpg', 'image/jpeg', jpeg);
  const cliJpeg = cliDetect(jpeg, 'profiled.jpg');
  assert.ok(
    Math.abs(appJpeg.threshold - cliJpeg.threshold) <= 2,
    `thresholds ${appJpeg.threshold} vs ${cliJpeg.threshold}`,
  );
  assertSameCorners(appJpeg, cliJpeg, 'colour-profiled JPEG', 0.25);
  assert.deepEqual(problems, []);
  await context.close();
});
