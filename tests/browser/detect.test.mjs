// Detection settings are live: every "input" event on k, C, r, Tb, the threshold and the
// polarity re-detects, with at most one job in the worker and the latest settings winning.
// Also a GIF (made here by tests/browser/gif.mjs) opened through "Open image…".
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useServerAndBrowser, openPage, waitReady, frames, summaryText, screenOf } from './harness.mjs';
import { encodeGif, rasterize } from './gif.mjs';
import { mapTexts } from './teach/app.mjs';

const site = useServerAndBrowser();

const SUMMARY_RE = /^(\d+) obstacles? · (\d+) turning points · /;

/** A page showing the Table 1 example (detected from its rendered image). */
async function openTable1() {
  const o = await openPage(site.browser, site.server.url);
  await waitReady(o.page);
  await o.page.getByLabel('Example').selectOption({ label: 'Table 1 polygons' });
  await o.page.waitForFunction(() => /turning points/.test(document.querySelector('#summary').textContent), null, {
    timeout: 15000,
  });
  await o.page.getByText('Detection', { exact: true }).click();
  // Count "change" events on the panel, to prove the tests below never send one, and
  // watch what the page sends to the worker.
  await o.page.evaluate(() => {
    const w = /** @type {any} */ (window);
    w.__changes = 0;
    document.getElementById('detect-params').addEventListener(
      'change',
      () => {
        w.__changes++;
      },
      true,
    );
    const app = w.turnpath;
    const worker = app.jobs.getWorker();
    const post = worker.postMessage.bind(worker);
    w.__posts = 0;
    w.__maxInFlight = 0;
    // While `__holding`, jobs wait here (the app counts them as running) until `__release()`.
    w.__holding = false;
    /** @type {any[][]} */ const held = [];
    w.__held = () => held.length;
    w.__release = () => {
      w.__holding = false;
      for (const args of held.splice(0)) post(...args);
    };
    worker.postMessage = (/** @type {any[]} */ ...args) => {
      w.__posts++;
      w.__maxInFlight = Math.max(w.__maxInFlight, app.jobs.pending.size);
      if (w.__holding) held.push(args);
      else post(...args);
    };
  });
  return o;
}

/** Set a field's value and send only an "input" event, as typing or a spinner does. */
async function inputOnly(page, id, value) {
  await page.evaluate(
    ([id, value]) => {
      const el = /** @type {HTMLInputElement} */ (document.getElementById(id));
      el.value = value;
      el.dispatchEvent(new Event('input', { bubbles: true }));
    },
    [id, value],
  );
}

/** Wait until no detection job is in the worker or waiting, then let the frame draw. */
async function settled(page) {
  await page.waitForFunction(() => window.turnpath.jobs.running === 0 && !window.turnpath.jobs.wanted, null, {
    timeout: 15000,
  });
  await frames(page, 2);
}

/** What the engine itself finds (on the main thread) in the current map's image with these options. */
async function engineCounts(page, options) {
  return page.evaluate((options) => {
    const app = window.turnpath;
    const px = app.imageData();
    const d = app.engine.detect(new Uint8Array(px.data.buffer), px.width, px.height, options);
    // The map keeps the objects with 3 or more turning points.
    let obstacles = 0,
      turningPoints = 0;
    for (let i = 0; i + 1 < d.turningOffsets.length; i++) {
      const n = d.turningOffsets[i + 1] - d.turningOffsets[i];
      if (n >= 3) {
        obstacles++;
        turningPoints += n;
      }
    }
    return { obstacles, turningPoints };
  }, options);
}

// The engine's defaults (DetectOptions; the CLI's too).
const DEFAULTS = { k: 4, c: 6, radius: 6, threshold: 'otsu', obstacles: 'dark' };

async function counts(page) {
  const m = SUMMARY_RE.exec(await summaryText(page));
  assert.ok(m, `summary: ${await summaryText(page)}`);
  return { obstacles: Number(m[1]), turningPoints: Number(m[2]) };
}

async function sceneJson(page) {
  return page.evaluate(() => JSON.stringify(window.turnpath.editor.scene));
}

test('an input event alone (no change event) re-detects: Tb, r and the manual threshold', async () => {
  const { page, problems, context } = await openTable1();
  const start = await counts(page);
  assert.deepEqual(start, await engineCounts(page, DEFAULTS));

  // Tb drops objects with fewer edge points.
  await inputOnly(page, 'p-tb', '200');
  await settled(page);
  const tb = await engineCounts(page, { ...DEFAULTS, tb: 200 });
  assert.notDeepEqual(
    tb,
    { obstacles: start.obstacles, turningPoints: start.turningPoints },
    'Tb 200 should change the counts here',
  );
  assert.deepEqual(await counts(page), { obstacles: tb.obstacles, turningPoints: tb.turningPoints });

  // r (suppression radius) changes the turning points.
  await inputOnly(page, 'p-tb', '');
  await inputOnly(page, 'p-radius', '40');
  await settled(page);
  const r40 = await engineCounts(page, { ...DEFAULTS, radius: 40 });
  assert.notEqual(r40.turningPoints, start.turningPoints, 'r 40 should change the turning points here');
  assert.deepEqual(await counts(page), { obstacles: r40.obstacles, turningPoints: r40.turningPoints });

  // The manual threshold shows in the detection status.
  await inputOnly(page, 'p-radius', '6');
  await inputOnly(page, 'p-threshold-mode', 'manual');
  await inputOnly(page, 'p-threshold', '77');
  await settled(page);
  assert.equal(await page.locator('#detect-info').getAttribute('role'), 'status');
  assert.match((await page.locator('#detect-info').textContent()) ?? '', /^Threshold 77[;,]/);
  assert.equal(await page.evaluate(() => window.turnpath.detection.threshold), 77);

  assert.equal(await page.evaluate(() => window.__changes), 0, 'no change event was sent');
  assert.equal(await page.evaluate(() => window.__maxInFlight), 1, 'one job at a time in the worker');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a burst of 20 input events ends in the state of the last value, with one job in flight', async () => {
  // The reference: the last value on its own.
  const ref = await openTable1();
  await inputOnly(ref.page, 'p-tb', '280');
  await settled(ref.page);
  const want = {
    scene: await sceneJson(ref.page),
    summary: await summaryText(ref.page),
    info: await ref.page.locator('#detect-info').textContent(),
  };
  await ref.context.close();

  const { page, problems, context } = await openTable1();
  // Values whose maps differ from the last one's, so a stale result landing last would show.
  const values = [];
  for (let i = 0; i < 19; i++) values.push(['330', '200', '0', ''][i % 4]);
  values.push('280');
  /** Send the 20 values to Tb as input events; `gaps` waits between them. */
  const burst = (gaps) =>
    page.evaluate(
      async ({ values, gaps }) => {
        window.__posts = 0;
        for (const [i, v] of values.entries()) {
          const el = /** @type {HTMLInputElement} */ (document.getElementById('p-tb'));
          el.value = v;
          el.dispatchEvent(new Event('input', { bubbles: true }));
          // Irregular gaps: some events land while a job runs, some between jobs.
          if (gaps) await new Promise((ok) => setTimeout(ok, (i * 7) % 11));
        }
      },
      { values, gaps },
    );

  // All in one go: the first value starts a job, the other 19 wait, and when it ends one
  // job runs with the last value. Nothing else is sent.
  await burst(false);
  await settled(page);
  assert.equal(await page.evaluate(() => window.__posts), 2, 'jobs for 20 events sent at once');
  assert.equal(await sceneJson(page), want.scene);
  assert.equal(await summaryText(page), want.summary);
  assert.equal(await page.locator('#detect-info').textContent(), want.info);

  // Spread out, from another starting value.
  await inputOnly(page, 'p-tb', '');
  await settled(page);
  assert.notEqual(await sceneJson(page), want.scene);
  await burst(true);
  await settled(page);
  assert.equal(await sceneJson(page), want.scene);
  assert.equal(await summaryText(page), want.summary);
  assert.equal(await page.locator('#detect-info').textContent(), want.info);
  assert.equal(await page.evaluate(() => window.__maxInFlight), 1, 'one job at a time in the worker');
  assert.equal(await page.evaluate(() => window.__changes), 0);
  // The whole burst is one undo step: back to the map before it.
  await page.getByRole('button', { name: 'Undo' }).click();
  await frames(page, 3);
  assert.deepEqual(await counts(page), await engineCounts(page, DEFAULTS));
  assert.deepEqual(problems, []);
  await context.close();
});

test('typing a value key by key is not overwritten by the results that arrive meanwhile', async () => {
  const { page, problems, context } = await openTable1();
  await page.getByLabel('C (Tc = cos 2·atan C)').click();
  await page.keyboard.press('Control+a');
  // "1" and "1." arrive first (each may start a detection); the field must end as typed.
  await page.keyboard.type('1.5', { delay: 80 });
  await settled(page);
  assert.equal(await page.locator('#p-c').inputValue(), '1.5');
  const want = await engineCounts(page, { ...DEFAULTS, c: 1.5 });
  assert.deepEqual(await counts(page), { obstacles: want.obstacles, turningPoints: want.turningPoints });

  // The field emptied while a job for its previous value runs: the result must not put
  // that value back under the cursor (the next key would append to it).
  await page.evaluate(() => {
    const el = /** @type {HTMLInputElement} */ (document.getElementById('p-c'));
    el.focus();
    el.value = '2';
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.value = '';
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await settled(page);
  assert.equal(await page.locator('#p-c').inputValue(), '');
  await page.keyboard.type('7');
  await settled(page);
  assert.equal(await page.locator('#p-c').inputValue(), '7');
  const seven = await engineCounts(page, { ...DEFAULTS, c: 7 });
  assert.deepEqual(await counts(page), { obstacles: seven.obstacles, turningPoints: seven.turningPoints });
  // Leaving the field empty shows the value in use again.
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Tab');
  assert.equal(await page.locator('#p-c').inputValue(), '7');
  assert.deepEqual(problems, []);
  await context.close();
});

test('settings the engine refuses raise an alert and keep the map; a good value then works', async () => {
  const { page, problems, context } = await openTable1();
  const before = await sceneJson(page);
  await inputOnly(page, 'p-c', '500'); // C must be at most 100
  await page.waitForFunction(() => (document.querySelector('#alert').textContent ?? '').length > 0, null, {
    timeout: 15000,
  });
  await settled(page);
  assert.match((await page.getByRole('alert').textContent()) ?? '', /\bc\b.*100/i);
  assert.equal(await sceneJson(page), before);
  await inputOnly(page, 'p-c', '1.5');
  await settled(page);
  const want = await engineCounts(page, { ...DEFAULTS, c: 1.5 });
  assert.deepEqual(await counts(page), { obstacles: want.obstacles, turningPoints: want.turningPoints });
  assert.deepEqual(problems, []);
  await context.close();
});

test('after undo back to an earlier image, new settings detect in that image', async () => {
  const { page, problems, context } = await openTable1();
  const table1 = await counts(page);
  // Another image, through the file input.
  const w = 200,
    h = 150;
  const gif = encodeGif(
    w,
    h,
    rasterize(
      w,
      h,
      [
        [
          [20, 20],
          [90, 20],
          [90, 70],
          [20, 70],
        ],
      ],
      2,
    ),
    [
      [255, 255, 255],
      [30, 30, 30],
    ],
  );
  await page.locator('#open-image').setInputFiles({ name: 'one.gif', mimeType: 'image/gif', buffer: gif });
  await page.waitForFunction(
    () => /^1 obstacle · 4 turning points · /.test(document.querySelector('#summary').textContent),
    null,
    { timeout: 15000 },
  );
  await page.getByRole('button', { name: 'Undo' }).click();
  await frames(page, 3);
  assert.deepEqual(await counts(page), table1);
  await inputOnly(page, 'p-tb', '200');
  await settled(page);
  const want = await engineCounts(page, { ...DEFAULTS, tb: 200 });
  assert.deepEqual(
    await page.evaluate(() => [window.turnpath.editor.scene.width, window.turnpath.editor.scene.height]),
    [320, 240],
  );
  assert.deepEqual(await counts(page), { obstacles: want.obstacles, turningPoints: want.turningPoints });
  assert.deepEqual(problems, []);
  await context.close();
});

/** Chromium's decoding of an image file, as RGBA. */
async function decodeInPage(page, bytes, w, h) {
  return page.evaluate(
    async ({ bytes, w, h }) => {
      const bmp = await createImageBitmap(new Blob([new Uint8Array(bytes)], { type: 'image/gif' }));
      const c = new OffscreenCanvas(w, h);
      const g = c.getContext('2d');
      g.drawImage(bmp, 0, 0);
      return Array.from(g.getImageData(0, 0, w, h).data);
    },
    { bytes: Array.from(bytes), w, h },
  );
}

/** How many pixels of `rgba` are not their index's palette colour. */
function wrongPixels(rgba, indices, palette) {
  let wrong = 0;
  for (let i = 0; i < indices.length; i++) {
    const [r, g, b] = palette[indices[i]];
    if (rgba[4 * i] !== r || rgba[4 * i + 1] !== g || rgba[4 * i + 2] !== b || rgba[4 * i + 3] !== 255) wrong++;
  }
  return wrong;
}

test('a GIF opened with “Open image…” gives its polygons as obstacles', async () => {
  const o = await openPage(site.browser, site.server.url);
  const { page, problems, context } = o;
  await waitReady(page);
  const w = 360,
    h = 270;
  const polygons = [
    [
      [30, 30],
      [130, 30],
      [130, 90],
      [30, 90],
    ],
    [
      [200, 40],
      [320, 60],
      [290, 130],
      [190, 110],
    ],
    [
      [60, 150],
      [150, 240],
      [30, 230],
    ],
    [
      [220, 170],
      [330, 170],
      [330, 250],
      [220, 250],
    ],
  ];
  // White and three dark colours: a 4-entry global colour table.
  const palette = [
    [255, 255, 255],
    [25, 25, 25],
    [30, 30, 90],
    [80, 30, 20],
  ];
  const indices = rasterize(w, h, polygons, palette.length);
  const gif = encodeGif(w, h, indices, palette);
  assert.equal(gif.subarray(0, 6).toString('ascii'), 'GIF89a');

  // The browser decodes our GIF to exactly the pixels we drew.
  const decoded = await decodeInPage(page, gif, w, h);
  assert.equal(wrongPixels(decoded, indices, palette), 0, 'pixels that decode to another colour');
  // Also when the LZW dictionary fills and restarts (noise does that; the map above does not).
  let seed = 7;
  const noise = Uint8Array.from(
    { length: 200 * 150 },
    () => ((seed = (seed * 1103515245 + 12345) >>> 0) >>> 16) % palette.length,
  );
  assert.equal(wrongPixels(await decodeInPage(page, encodeGif(200, 150, noise, palette), 200, 150), noise, palette), 0);

  await page.locator('#open-image').setInputFiles({ name: 'polygons.gif', mimeType: 'image/gif', buffer: gif });
  await page.waitForFunction(() => /turning points/.test(document.querySelector('#summary').textContent), null, {
    timeout: 15000,
  });
  const got = await counts(page);
  assert.equal(got.obstacles, polygons.length);
  assert.equal(await page.evaluate(() => window.turnpath.editor.scene.width), w);
  const fromGif = await page.evaluate(() => JSON.stringify(window.turnpath.editor.scene.obstacles));
  assert.match((await page.locator('#example-note').textContent()) ?? '', /polygons\.gif/);

  // The same pixels as a PNG give the same map.
  const png = await page.evaluate(
    async ({ rgba, w, h }) => {
      const c = new OffscreenCanvas(w, h);
      c.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(rgba), w, h), 0, 0);
      const blob = await c.convertToBlob({ type: 'image/png' });
      return Array.from(new Uint8Array(await blob.arrayBuffer()));
    },
    { rgba: decoded, w, h },
  );
  await page.getByLabel('Example').selectOption({ label: 'Case 2 in pixels' });
  await frames(page, 2);
  await page
    .locator('#open-image')
    .setInputFiles({ name: 'polygons.png', mimeType: 'image/png', buffer: Buffer.from(png) });
  await page.waitForFunction(() => /polygons\.png/.test(document.querySelector('#example-note').textContent), null, {
    timeout: 15000,
  });
  await frames(page, 2); // the summary is written in the frame after the map changes
  assert.deepEqual(await counts(page), got);
  assert.equal(await page.evaluate(() => JSON.stringify(window.turnpath.editor.scene.obstacles)), fromGif);
  assert.deepEqual(problems, []);
  await context.close();
});

/** The detection fields as the panel shows them (the manual threshold only when it is in use). */
async function fields(page) {
  return page.evaluate(() =>
    Object.fromEntries(
      ['p-k', 'p-c', 'p-radius', 'p-tb', 'p-threshold-mode', 'p-threshold', 'p-polarity']
        .map((id) => /** @type {HTMLInputElement} */ (document.getElementById(id)))
        .map((el) => [el.id, el.disabled ? 'disabled' : el.value]),
    ),
  );
}

/** Drag with the mouse from one world point to another. */
async function dragWorld(page, from, to) {
  const [ax, ay] = await screenOf(page, from);
  const [bx, by] = await screenOf(page, to);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  await page.mouse.move(bx, by, { steps: 6 });
  await page.mouse.up();
  await frames(page, 2);
}

/** Edits of the map the user can make while a re-detection runs. */
const EDITS = {
  'drag a corner': async (page) => {
    const v = await page.evaluate(() => window.turnpath.editor.scene.obstacles[0][0]);
    await dragWorld(page, v, [v[0] + 12, v[1] + 9]);
  },
  'move the start': async (page) => {
    const s = await page.evaluate(() => window.turnpath.editor.scene.start);
    await dragWorld(page, s, [s[0] + 15, s[1] + 20]);
  },
  'delete an obstacle': async (page) => {
    await page.evaluate(() => window.turnpath.select(1));
    await page.getByRole('button', { name: 'Delete' }).click();
    await frames(page, 2);
  },
  'add an obstacle': async (page) => {
    await page.getByRole('button', { name: 'Add regular' }).click();
    const [x, y] = await screenOf(page, [180, 20]);
    await page.mouse.click(x, y);
    await frames(page, 2);
    await page.getByRole('button', { name: 'Move', exact: true }).click();
  },
};

test('an edit made while a re-detection runs stays: the result is dropped, with a notice', async () => {
  const { page, problems, context } = await openTable1();
  const original = await sceneJson(page);
  const startFields = await fields(page);
  for (const [name, edit] of Object.entries(EDITS)) {
    const before = await sceneJson(page);
    await page.evaluate(() => {
      window.__holding = true;
    });
    await inputOnly(page, 'p-radius', '40');
    assert.equal(
      await page.evaluate(() => [window.turnpath.jobs.running, window.__held()].join()),
      '1,1',
      `${name}: a job waits`,
    );
    await edit(page);
    const edited = await sceneJson(page);
    assert.notEqual(edited, before, `${name}: the edit changed the map`);
    await page.evaluate(() => window.__release());
    await settled(page);
    assert.equal(await sceneJson(page), edited, `${name}: the edited map stays`);
    assert.match((await page.locator('#notice').textContent()) ?? '', /not applied/i, name);
    assert.equal(await page.locator('#alert').textContent(), '', `${name}: no alert`);
    // The fields show the settings the map was made with again.
    assert.deepEqual(await fields(page), startFields, name);
    // The edit is one undo step, as usual.
    await page.getByRole('button', { name: 'Undo' }).click();
    await frames(page, 2);
    assert.equal(await sceneJson(page), before, `${name}: undo`);
    await page.getByRole('button', { name: 'Redo' }).click();
    await frames(page, 2);
    assert.equal(await sceneJson(page), edited, `${name}: redo`);
  }
  assert.notEqual(await sceneJson(page), original);

  // Two changes in the job's time (the second waits for it), then an edit: neither lands.
  const edited = await sceneJson(page);
  await page.evaluate(() => {
    window.__holding = true;
    window.__posts = 0;
  });
  await inputOnly(page, 'p-radius', '40');
  await inputOnly(page, 'p-radius', '30');
  await EDITS['drag a corner'](page);
  const edited2 = await sceneJson(page);
  assert.notEqual(edited2, edited);
  await page.evaluate(() => window.__release());
  await settled(page);
  assert.equal(await sceneJson(page), edited2);
  assert.equal(await page.evaluate(() => window.__posts), 1, 'the waiting change was for the map before the edit');

  // A setting changed after the edit re-detects as usual.
  await page.evaluate(() => {
    window.__holding = true;
  });
  await inputOnly(page, 'p-radius', '40');
  await EDITS['drag a corner'](page);
  await inputOnly(page, 'p-radius', '30');
  await page.evaluate(() => window.__release());
  await settled(page);
  const r30 = await engineCounts(page, { ...DEFAULTS, radius: 30 });
  assert.deepEqual(await counts(page), r30);
  assert.equal(await page.locator('#p-radius').inputValue(), '30');

  // And so does a later change on its own.
  await inputOnly(page, 'p-radius', '40');
  await settled(page);
  assert.deepEqual(await counts(page), await engineCounts(page, { ...DEFAULTS, radius: 40 }));
  assert.equal(await page.evaluate(() => window.__maxInFlight), 1, 'one job at a time in the worker');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the detection line counts the objects and turning points the map uses, as the summary does', async () => {
  const { page, problems, context } = await openTable1();
  const INFO_RE = /(\d+) objects?, (\d+) turning points/;
  for (const [id, value] of [
    ['p-radius', '40'],
    ['p-radius', '6'],
    ['p-tb', '200'],
    ['p-c', '1.5'],
  ]) {
    await inputOnly(page, id, value);
    await settled(page);
    const info = (await page.locator('#detect-info').textContent()) ?? '';
    const m = INFO_RE.exec(info);
    assert.ok(m, info);
    assert.deepEqual(
      { obstacles: Number(m[1]), turningPoints: Number(m[2]) },
      await counts(page),
      `${id} = ${value}: ${info}`,
    );
  }
  // r = 40 leaves objects with fewer than 3 turning points here; the line says so.
  await inputOnly(page, 'p-tb', '');
  await inputOnly(page, 'p-c', '4');
  await inputOnly(page, 'p-radius', '40');
  await settled(page);
  const dropped = await page.evaluate(() => {
    const d = window.turnpath.detection;
    let n = 0;
    for (let i = 0; i + 1 < d.turningOffsets.length; i++) if (d.turningOffsets[i + 1] - d.turningOffsets[i] < 3) n++;
    return n;
  });
  assert.ok(dropped > 0, 'r = 40 should leave out an object here');
  assert.match(
    (await page.locator('#detect-info').textContent()) ?? '',
    new RegExp(`${dropped} (smaller )?objects? with fewer than 3`),
  );
  assert.deepEqual(problems, []);
  await context.close();
});

test('undo and redo put back the detection settings of the map they restore, without detecting', async () => {
  const { page, problems, context } = await openTable1();
  const s0 = {
    scene: await sceneJson(page),
    fields: await fields(page),
    ui: await page.evaluate(() => JSON.stringify(window.turnpath.ui.detect)),
  };
  await inputOnly(page, 'p-radius', '40');
  await inputOnly(page, 'p-threshold-mode', 'manual');
  await inputOnly(page, 'p-threshold', '90');
  await settled(page);
  const s1 = {
    scene: await sceneJson(page),
    fields: await fields(page),
    ui: await page.evaluate(() => JSON.stringify(window.turnpath.ui.detect)),
  };
  assert.notEqual(s1.scene, s0.scene);
  // An edit, then another re-detection: three undo steps.
  await EDITS['drag a corner'](page);
  const s2 = { scene: await sceneJson(page), fields: await fields(page) };
  await inputOnly(page, 'p-tb', '200');
  await settled(page);
  const s3 = { scene: await sceneJson(page), fields: await fields(page) };
  assert.equal(s3.fields['p-tb'], '200');

  await page.evaluate(() => {
    window.__posts = 0;
  });
  const undo = page.getByRole('button', { name: 'Undo' }),
    redo = page.getByRole('button', { name: 'Redo' });
  const expectState = async (want, label) => {
    await frames(page, 2);
    assert.equal(await sceneJson(page), want.scene, `${label}: map`);
    assert.deepEqual(await fields(page), want.fields, `${label}: fields`);
    assert.equal(await page.evaluate(() => window.turnpath.jobs.running), 0, `${label}: no job`);
  };
  await undo.click();
  await expectState(s2, 'undo 1');
  await undo.click();
  await expectState(s1, 'undo 2');
  assert.equal(await page.evaluate(() => JSON.stringify(window.turnpath.ui.detect)), s1.ui);
  await undo.click();
  await expectState(s0, 'undo 3');
  assert.equal(await page.evaluate(() => JSON.stringify(window.turnpath.ui.detect)), s0.ui);
  assert.equal(await page.locator('#p-threshold').isDisabled(), true, 'Otsu again');
  await redo.click();
  await expectState(s1, 'redo 1');
  await redo.click();
  await expectState(s2, 'redo 2');
  await redo.click();
  await expectState(s3, 'redo 3');
  await frames(page, 3);
  assert.equal(await page.evaluate(() => window.__posts), 0, 'undo and redo sent no detection job');

  // After undo, a change detects from the restored settings.
  await undo.click();
  await undo.click();
  await undo.click();
  await frames(page, 2);
  await inputOnly(page, 'p-c', '1.5');
  await settled(page);
  assert.deepEqual(await counts(page), await engineCounts(page, { ...DEFAULTS, c: 1.5 }));
  assert.deepEqual(problems, []);
  await context.close();
});

test('after an edit the turning-point rings say they are as detected, inside the view; undo back to the detected map makes them current', async () => {
  const { page, problems, context } = await openPage(site.browser, site.server.url);
  await waitReady(page);
  // Table 2's first turning point is near the map's right edge: the tag must not run off it.
  await page.getByLabel('Example').selectOption({ label: 'Table 2 stars' });
  await page.waitForFunction(() => /turning points/.test(document.querySelector('#summary').textContent), null, {
    timeout: 15000,
  });
  const TAG = 'turning points as detected (the map was edited since)';
  const tagged = async () => (await mapTexts(page)).includes(TAG);
  assert.equal(await page.locator('[data-layer="turningPoints"]').isChecked(), true, 'the layer is on');
  assert.equal(await tagged(), false, 'as detected, the rings are the map’s corners');
  // Move obstacle 1 by 40 px from the keyboard (N: start, goal, obstacle 1).
  await page.locator('#view').focus();
  for (let i = 0; i < 3; i++) await page.keyboard.press('n');
  for (let i = 0; i < 4; i++) await page.keyboard.press('Shift+ArrowRight');
  await page.evaluate(() => window.turnpath.settled());
  await frames(page, 2);
  assert.equal(await tagged(), true, 'the rings at the old place are marked');
  // On the screen: the tag's text lies inside the canvas (recorded as the map is drawn).
  const drawn = await page.evaluate(async (tag) => {
    const proto = CanvasRenderingContext2D.prototype;
    const fillText = proto.fillText;
    const seen = [];
    proto.fillText = function (t, x, y, ...rest) {
      if (t === tag && this.canvas.id === 'view') {
        const m = this.getTransform();
        const w = this.measureText(t).width;
        seen.push({ left: m.a * x + m.e, right: m.a * (x + w) + m.e, canvas: this.canvas.width });
      }
      return fillText.call(this, t, x, y, ...rest);
    };
    window.turnpath.redraw();
    await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
    proto.fillText = fillText;
    return seen;
  }, TAG);
  assert.ok(drawn.length >= 1, 'drawn on the canvas');
  for (const d of drawn) assert.ok(d.left >= 0 && d.right <= d.canvas, `inside the canvas: ${JSON.stringify(d)}`);
  await page.keyboard.press('Control+z');
  await page.evaluate(() => window.turnpath.settled());
  await frames(page, 2);
  assert.equal(await tagged(), false, 'undo: the detected map again');
  assert.deepEqual(problems, []);
  await context.close();
});
