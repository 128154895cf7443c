// The map's action table (www/actions.js) in headless Chromium: every key the "?" sheet
// lists does what the sheet says (driven by the sheet's own rows: a row without a check
// here fails), a toolbar button and its key are one action (one perform, greyed
// together), and arrow-key nudges in a burst are one undo step.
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
