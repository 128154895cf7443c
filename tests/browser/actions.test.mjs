// The panel's tables in headless Chromium. The map's actions (www/actions.js): every key
// the "?" sheet lists does what the sheet says (driven by the sheet's own rows: a row
// without a check here fails), a toolbar button and its key are one action (one perform,
// greyed together), arrow-key nudges in a burst are one undo step. The settings
// (www/settings.js): every field built from the table with the engine's ranges and
// defaults. And the Example list after Back/Forward, and why a greyed layer box is idle.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useServerAndBrowser, openPage, waitReady, screenOf } from './harness.mjs';

const site = useServerAndBrowser();

async function open() {
  const o = await openPage(site.browser, site.server.url);
  await waitReady(o.page);
  await o.page.evaluate(() => window.turnpath.settled());
  return o;
}

/** The table's key spelling ("Ctrl+Shift+Z", "N", "+") as Playwright presses it. */
function playwrightKey(key) {
  if (key.length === 1) return /^[A-Z]$/.test(key) ? `Key${key}` : key;
  const parts = key.split('+');
  const last = /** @type {string} */ (parts.pop());
  const mods = parts.map((p) => (p === 'Ctrl' ? 'Control' : p));
  return [...mods, /^[A-Z]$/.test(last) ? `Key${last}` : last].join('+');
}

const state = (page) =>
  page.evaluate(() => {
    const app = window.turnpath;
    return {
      scene: structuredClone(app.editor.scene),
      item: app.input.item,
      tool: app.input.tool,
      draft: app.input.draft?.length ?? 0,
      scale: app.view.scale,
      tx: app.view.tx,
      ty: app.view.ty,
      sheet: document.getElementById('keys').open,
      focus: document.activeElement?.id ?? '',
    };
  });

/** Click an empty spot of the map `n` times, a little apart (polygon corners). */
async function clickCorners(page, n) {
  const s = await state(page);
  for (let i = 0; i < n; i++) {
    const [x, y] = await screenOf(page, [s.scene.width * (0.1 + 0.05 * i), s.scene.height * (0.9 - (i % 2) * 0.05)]);
    await page.mouse.click(x, y);
  }
}

/** A fresh start for each check: nothing selected, the Move tool, the map focused. */
async function reset(page) {
  await page.locator('#view').focus();
  await page.keyboard.press('Escape');
  await page.keyboard.press('0');
}

/** What each of the table's actions must do when its key is pressed. */
const CHECKS = {
  async focus(page) {
    await page.evaluate(() => document.activeElement?.blur());
    for (let i = 0; i < 40 && (await state(page)).focus !== 'view'; i++) await page.keyboard.press('Tab');
    assert.equal((await state(page)).focus, 'view', 'Tab reaches the map');
  },
  async 'select-item'(page, key) {
    await page.keyboard.press(playwrightKey(key));
    const s = await state(page);
    if (key === 'N') assert.deepEqual(s.item, { kind: 'start', index: -1 });
    else assert.deepEqual(s.item, { kind: 'obstacle', index: s.scene.obstacles.length - 1 });
  },
  async 'select-corner'(page, key) {
    for (const k of ['KeyN', 'KeyN', 'KeyN']) await page.keyboard.press(k); // obstacle 1
    await page.keyboard.press(playwrightKey(key));
    const s = await state(page);
    const n = s.scene.obstacles[0].length;
    assert.deepEqual(s.item, { kind: 'vertex', index: 0, vertex: key === 'C' ? 0 : n - 1 });
  },
  async move(page, key) {
    // The start in the middle of the map (not clamped at an edge), then selected.
    await page.evaluate(() => {
      const s = window.turnpath.editor.scene;
      window.turnpath.editor.setFields({ start: [Math.round(s.width / 2), Math.round(s.height / 2)] });
    });
    await page.keyboard.press('KeyN');
    const before = await state(page);
    await page.keyboard.press(playwrightKey(key));
    const after = await state(page);
    const d = key.startsWith('Shift+') ? 10 : 1;
    const k = key.replace('Shift+', '');
    const dx = k === 'ArrowLeft' ? -d : k === 'ArrowRight' ? d : 0;
    const dy = k === 'ArrowUp' ? -d : k === 'ArrowDown' ? d : 0;
    assert.deepEqual(after.scene.start, [before.scene.start[0] + dx, before.scene.start[1] + dy], key);
    // With nothing selected the same key pans.
    await page.keyboard.press('Escape');
    const v0 = await state(page);
    await page.keyboard.press(playwrightKey(key));
    const v1 = await state(page);
    assert.ok(v1.tx !== v0.tx || v1.ty !== v0.ty, `${key} pans`);
    assert.deepEqual(v1.scene.start, v0.scene.start);
    await page.keyboard.press('Control+KeyZ');
  },
  async 'draft-back'(page, key) {
    await page.keyboard.press('KeyP');
    await clickCorners(page, 2);
    assert.equal((await state(page)).draft, 2);
    await page.locator('#view').focus();
    await page.keyboard.press(playwrightKey(key));
    assert.equal((await state(page)).draft, 1, `${key} removes the last drawn corner`);
  },
  async delete(page, key) {
    for (const k of ['KeyN', 'KeyN', 'KeyN']) await page.keyboard.press(k);
    const n = (await state(page)).scene.obstacles.length;
    assert.equal(await page.locator('#delete').isDisabled(), false);
    await page.keyboard.press(playwrightKey(key));
    assert.equal((await state(page)).scene.obstacles.length, n - 1);
    assert.equal(await page.locator('#delete').isDisabled(), true, 'nothing left selected');
    await page.keyboard.press('Control+KeyZ');
    assert.equal((await state(page)).scene.obstacles.length, n);
  },
  async undo(page, key) {
    await page.keyboard.press('KeyN');
    const before = await state(page);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press(playwrightKey(key));
    assert.deepEqual((await state(page)).scene, before.scene);
  },
  async redo(page, key) {
    await page.keyboard.press('KeyN');
    await page.keyboard.press('ArrowDown');
    const after = await state(page);
    await page.keyboard.press('Control+KeyZ');
    await page.keyboard.press(playwrightKey(key));
    assert.deepEqual((await state(page)).scene, after.scene);
    await page.keyboard.press('Control+KeyZ');
  },
  async 'tool-move'(page, key) {
    await page.keyboard.press('KeyP');
    await page.keyboard.press(playwrightKey(key));
    assert.equal((await state(page)).tool, 'move');
  },
  async 'tool-polygon'(page, key) {
    await page.keyboard.press(playwrightKey(key));
    assert.equal((await state(page)).tool, 'polygon');
  },
  async 'tool-regular'(page, key) {
    await page.keyboard.press(playwrightKey(key));
    assert.equal((await state(page)).tool, 'regular');
  },
  async finish(page, key) {
    const n = (await state(page)).scene.obstacles.length;
    await page.keyboard.press('KeyP');
    await clickCorners(page, 3);
    await page.locator('#view').focus();
    await page.keyboard.press(playwrightKey(key));
    const s = await state(page);
    assert.equal(s.scene.obstacles.length, n + 1, 'Enter finishes the polygon');
    assert.equal(s.draft, 0);
    await page.keyboard.press('Control+KeyZ');
  },
  async cancel(page, key) {
    await page.keyboard.press('KeyN');
    await page.keyboard.press('KeyP');
    await clickCorners(page, 2);
    await page.locator('#view').focus();
    await page.keyboard.press(playwrightKey(key));
    const s = await state(page);
    assert.equal(s.draft, 0);
    assert.equal(s.tool, 'move');
    assert.equal(s.item, null);
  },
  async 'zoom-in'(page, key) {
    const a = (await state(page)).scale;
    await page.keyboard.press(playwrightKey(key));
    assert.ok((await state(page)).scale > a * 1.2, `${key} zooms in`);
  },
  async 'zoom-out'(page, key) {
    const a = (await state(page)).scale;
    await page.keyboard.press(playwrightKey(key));
    assert.ok((await state(page)).scale < a * 0.85, `${key} zooms out`);
  },
  async fit(page, key) {
    const fitted = (await state(page)).scale;
    await page.keyboard.press('Equal');
    await page.keyboard.press('Equal');
    await page.keyboard.press(playwrightKey(key));
    assert.equal((await state(page)).scale, fitted);
  },
  async keys(page, key) {
    await page.keyboard.press(playwrightKey(key));
    assert.equal((await state(page)).sheet, true);
    await page.keyboard.press('Escape');
    assert.equal((await state(page)).sheet, false);
  },
};

test('every key the "?" sheet lists for the map does what the sheet says', async () => {
  const { page, problems, context } = await open();
  await page.locator('#view').focus();
  await page.keyboard.press('?');
  const rows = await page.evaluate(() =>
    [...document.querySelectorAll('#keys-list dl')].flatMap((dl) =>
      [...dl.querySelectorAll('dt')].map((dt) => ({
        section: dl.previousElementSibling?.textContent,
        label: dt.textContent,
        what: dt.nextElementSibling?.textContent,
        action: dt.dataset.action,
        press: dt.dataset.press ? JSON.parse(dt.dataset.press) : null,
      })),
    ),
  );
  await page.keyboard.press('Escape');
  const map = rows.filter((r) => r.section === 'On the map');
  assert.ok(map.length >= 15, `${map.length} rows for the map`);
  for (const r of map) {
    assert.ok(r.action && r.press?.length, `row “${r.label}” names its action and keys`);
    const check = CHECKS[r.action];
    assert.ok(check, `a check for “${r.label}: ${r.what}”`);
    for (const key of r.press) {
      await reset(page);
      await check(page, key);
    }
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('a button and its key are one action: one perform, greyed together, the key in the tooltip', async () => {
  const { page, problems, context } = await open();
  // Count the calls of the table's undo and redo (the module the page runs).
  await page.evaluate(async () => {
    const m = await import('./www/actions.js');
    window.calls = { undo: 0, redo: 0 };
    for (const name of ['undo', 'redo']) {
      const a = m.ACTIONS.find((x) => x.name === name);
      const inner = a.perform;
      a.perform = (h, key) => {
        window.calls[name]++;
        return inner(h, key);
      };
    }
  });
  const calls = () => page.evaluate(() => ({ ...window.calls }));
  const undo = page.locator('#undo');
  assert.equal(await undo.isDisabled(), true, 'nothing to undo');
  assert.match(await undo.getAttribute('title'), /\(Ctrl\+Z\)$/);
  assert.match(await page.locator('#redo').getAttribute('title'), /\(Ctrl\+Shift\+Z\)$/);
  await page.locator('#view').focus();
  await page.keyboard.press('Control+KeyZ');
  assert.deepEqual(await calls(), { undo: 0, redo: 0 }, 'a greyed action does not run from its key either');
  const s0 = await page.evaluate(() => structuredClone(window.turnpath.editor.scene));
  await page.keyboard.press('KeyN');
  await page.keyboard.press('ArrowRight');
  assert.equal(await undo.isDisabled(), false);
  await undo.click();
  assert.deepEqual(await calls(), { undo: 1, redo: 0 });
  assert.deepEqual(await page.evaluate(() => window.turnpath.editor.scene), s0);
  assert.equal(await undo.isDisabled(), true, 'the button greys when the history is empty');
  await page.locator('#view').focus();
  await page.keyboard.press('Control+Shift+KeyZ');
  assert.deepEqual(await calls(), { undo: 1, redo: 1 });
  assert.equal(await page.locator('#redo').isDisabled(), true);
  await page.keyboard.press('Control+KeyZ');
  assert.deepEqual(await calls(), { undo: 2, redo: 1 });
  await page.locator('#redo').click();
  assert.deepEqual(await calls(), { undo: 2, redo: 2 });
  // Delete: the button greys with nothing selected, and so does the key.
  await page.keyboard.press('Escape');
  assert.equal(await page.locator('#delete').isDisabled(), true);
  await page.locator('#view').focus();
  await page.keyboard.press('KeyN');
  await page.keyboard.press('KeyN');
  await page.keyboard.press('KeyN');
  assert.equal(await page.locator('#delete').isDisabled(), false);
  const n = await page.evaluate(() => window.turnpath.editor.scene.obstacles.length);
  await page.locator('#delete').click();
  assert.equal(await page.evaluate(() => window.turnpath.editor.scene.obstacles.length), n - 1);
  assert.equal(await page.locator('#delete').isDisabled(), true);
  assert.deepEqual(problems, []);
  await context.close();
});

test('five Shift+Arrow moves in a row are one undo step; after a pause a move is a step of its own', async () => {
  const { page, problems, context } = await open();
  const start = () => page.evaluate(() => window.turnpath.editor.scene.start);
  await page.locator('#view').focus();
  await page.keyboard.press('KeyN');
  const s0 = await start();
  for (let i = 0; i < 5; i++) await page.keyboard.press('Shift+ArrowRight');
  assert.deepEqual(await start(), [s0[0] + 50, s0[1]]);
  await page.waitForTimeout(1200); // longer than the burst (NUDGE_BURST_MS)
  await page.keyboard.press('ArrowDown');
  assert.deepEqual(await start(), [s0[0] + 50, s0[1] + 1]);
  await page.keyboard.press('Control+KeyZ');
  assert.deepEqual(await start(), [s0[0] + 50, s0[1]], 'the move after the pause alone');
  await page.keyboard.press('Control+KeyZ');
  assert.deepEqual(await start(), s0, 'the five moves together');
  assert.equal(await page.locator('#undo').isDisabled(), true);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the settings fields are built from the table, ranges and defaults from the engine', async () => {
  const { page, problems, context } = await open();
  const r = await page.evaluate(async () => {
    const { SETTINGS } = await import('./www/settings.js');
    const { unitOf } = await import('./www/units.js');
    const app = window.turnpath;
    const wasm = await import('./pkg/turnpath.js');
    const lim = JSON.parse(wasm.detectLimits());
    const fields = SETTINGS.map((s) => {
      const els =
        s.kind === 'radio'
          ? [...document.querySelectorAll(`input[name="${s.name}"]`)]
          : [document.getElementById(s.id)].filter(Boolean);
      return {
        id: s.id,
        kind: s.kind,
        count: els.length,
        label:
          s.kind === 'radio'
            ? els[0]?.closest('fieldset')?.querySelector('legend')?.textContent
            : [...(els[0]?.labels?.[0]?.childNodes ?? [])]
                .filter((n) => n.nodeType === Node.TEXT_NODE)
                .map((n) => n.textContent)
                .join('')
                .trim(),
        // A length's label says the unit the scene shows it in (units.test.mjs).
        want: s.length ? `${s.label} (${unitOf(app.editor.scene) || 'units'})` : s.label,
        min: els[0]?.min,
        max: els[0]?.max,
        range: s.range ? s.range(lim) : null,
        step: els[0]?.step,
      };
    });
    // A scene that names none of the methods: the panel shows the engine's defaults.
    const bare = structuredClone(app.editor.scene);
    for (const k of ['visibility', 'search', 'convexify', 'smooth']) delete bare[k];
    app.editor.load(bare, false);
    const shown = {
      visibility: document.querySelector('input[name="visibility"]:checked')?.value,
      search: document.querySelector('input[name="search"]:checked')?.value,
      convexify: document.getElementById('m-convexify').checked,
      smooth: document.getElementById('m-smooth').checked,
    };
    const code = wasm.encode_link(JSON.stringify(bare), '{}');
    const engine = JSON.parse(wasm.decode_link(code)).scene;
    return { fields, shown, engine, lim };
  });
  assert.ok(r.fields.length >= 20, `${r.fields.length} settings`);
  for (const f of r.fields) {
    assert.ok(f.count >= 1, `${f.id} is in the panel`);
    assert.equal(f.label, f.want, `${f.id} is labelled as the table says`);
    if (f.range) {
      const min = f.range.min + (f.range.minExclusive ? Number(f.step) : 0);
      assert.equal(Number(f.min), min, `${f.id}: min from the engine`);
      assert.equal(Number(f.max), f.range.max, `${f.id}: max from the engine`);
    }
  }
  assert.deepEqual(r.shown, {
    visibility: r.engine.visibility,
    search: r.engine.search,
    convexify: r.engine.convexify,
    smooth: r.engine.smooth,
  });
  // The share link's detection settings go through the table's ranges: k out of range is
  // refused, C in range taken.
  await page.evaluate(
    ({ k }) =>
      window.turnpath.openShared({
        scene: structuredClone(window.turnpath.editor.scene),
        ui: { detect: { k, c: 2.5, radius: 3, threshold: 'otsu', obstacles: 'light' } },
      }),
    { k: r.lim.k.max + 1 },
  );
  const d = await page.evaluate(() => window.turnpath.ui.detect);
  assert.equal(d.k, r.lim.k.default);
  assert.equal(d.c, 2.5);
  assert.equal(d.obstacles, 'light');
  assert.equal(await page.locator('#p-c').inputValue(), '2.5');
  assert.deepEqual(problems, []);
  await context.close();
});

test('after Back and Forward the Example list names the example shown; an idle layer box says why', async () => {
  const { page, problems, context } = await open();
  await page.waitForFunction(() => location.hash.length > 4);
  const example = () => page.locator('#example').inputValue();
  await page.getByLabel('Example').selectOption('figure9');
  await page.waitForFunction(
    () => location.hash.length > 4 && /37\.43/.test(document.querySelector('#summary').textContent),
  );
  await page.getByLabel('Example').selectOption('maze');
  await page.waitForFunction(() => document.getElementById('example').value === 'maze');
  await page.goBack();
  await page.waitForFunction(() => window.turnpath.editor.scene.y_up === true);
  assert.equal(await example(), 'figure9', 'Back to Figure 9 names it');
  assert.doesNotMatch(await page.locator('#example-note').textContent(), /shared map|Your map/);
  await page.goForward();
  await page.waitForFunction(() => window.turnpath.editor.scene.y_up !== true);
  assert.equal(await example(), 'maze');
  // Not from a picture: the image layers are ticked but idle, and say why.
  const image = page.locator('#layer-image');
  assert.equal(await image.isChecked(), true);
  assert.match(await image.getAttribute('aria-description'), /Open an image/);
  assert.match(await page.locator('label:has(#layer-image)').getAttribute('title'), /Open an image/);
  assert.equal(await page.locator('label:has(#layer-image)').evaluate((l) => l.classList.contains('inactive')), true);
  assert.equal(await page.locator('#layer-path').getAttribute('aria-description'), null, 'the path layer draws');
  // From a picture: they draw, and say nothing.
  await page.getByLabel('Example').selectOption({ label: 'Table 1 polygons' });
  await page.waitForFunction(() => /turning points/.test(document.querySelector('#summary').textContent), null, {
    timeout: 20000,
  });
  assert.equal(await image.getAttribute('aria-description'), null);
  assert.equal(await page.locator('label:has(#layer-image)').evaluate((l) => l.classList.contains('inactive')), false);
  assert.deepEqual(problems, []);
  await context.close();
});

test('every key the sheet lists for Learn steps the step-through as it says', async () => {
  const { page, problems, context } = await open();
  await page.selectOption('#example', 'figure9');
  await page.waitForFunction(() => /37\.43/.test(document.querySelector('#summary')?.textContent ?? ''));
  await page.locator('#learn-open').click();
  await page.locator('#teach-step > summary').click();
  const stepper = page.locator('#teach-step .teach-stepper');
  await stepper.waitFor();
  await page.locator('#view').focus();
  await page.keyboard.press('?');
  const rows = await page.evaluate(() =>
    [...document.querySelectorAll('#keys-list h3')]
      .filter((h) => /^Learn/.test(h.textContent))
      .flatMap((h) =>
        [...h.nextElementSibling.querySelectorAll('dt')].map((dt) => ({
          label: dt.textContent,
          what: dt.nextElementSibling?.textContent,
        })),
      ),
  );
  await page.keyboard.press('Escape');
  // The sheet's rows are the step-through's table (STEP_ACTIONS), one each.
  const table = await page.evaluate(async () =>
    (await import('./www/teach/stepper.js')).STEP_ACTIONS.map((a) => ({
      id: a.id,
      label: a.label,
      keys: a.keys,
      what: a.what,
    })),
  );
  assert.equal(rows.length, table.length);
  const counter = stepper.locator('.teach-counter');
  const at = async () => {
    const [, n, total] = /^Step (\d+) of (\d+)$/.exec(await counter.textContent()) ?? [];
    return { n: Number(n), total: Number(total) };
  };
  const button = (name) => stepper.getByRole('button', { name, exact: true });
  for (const row of rows) {
    const a = table.find((t) => t.label === row.label && t.what === row.what);
    assert.ok(a, `the sheet's row “${row.label}: ${row.what}” is one of the step-through's actions`);
    for (const key of a.keys) {
      // From step 2, with the focus in the step-through (not on a button: Space presses that).
      if (await button('Reset').isEnabled()) await button('Reset').click();
      await button('Step').click();
      await button('Step').click();
      await stepper.locator('.teach-narration').evaluate((p) => {
        p.tabIndex = -1;
        p.focus();
      });
      const before = await at();
      assert.equal(before.n, 2);
      await page.keyboard.press(key === ' ' ? 'Space' : /^[a-z]$/i.test(key) ? `Key${key.toUpperCase()}` : key);
      const after = await at();
      const want = { step: 3, back: 1, reset: 0, end: before.total }[a.id];
      if (want !== undefined) assert.equal(after.n, want, `${a.id} (${JSON.stringify(key)})`);
      else if (a.id === 'nextLabel') assert.ok(after.n > before.n, `${a.id}: ${after.n} after ${before.n}`);
      else if (a.id === 'run') {
        await button('Pause').waitFor({ timeout: 2000 });
        await page.keyboard.press(`Key${key.toUpperCase()}`); // again: pause
        await button('Run').waitFor({ timeout: 2000 });
      } else assert.fail(`no check for the step-through's ${a.id}`);
    }
  }
  assert.deepEqual(problems, []);
  await context.close();
});
