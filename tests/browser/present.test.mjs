// Presentation mode in the app: the map full window beside the step-through in large
// type, the keys (one action table behind keys, buttons and the key sheet), the narrated
// nodes labelled on the map, and the panel starting afresh on a new map.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useServerAndBrowser, screenshot, canvasHash, frames } from './harness.mjs';
import { openTeachApp, mapTexts } from './teach/app.mjs';

const site = useServerAndBrowser();
const openApp = () => openTeachApp(site);

test('presentation mode: full window, big type, keys step, the path waits for the goal, the row follows', async () => {
  const { page, problems, context } = await openApp();
  await page.selectOption('#example', 'figure9');
  await page.waitForFunction(() => /37\.43/.test(document.querySelector('#summary')?.textContent ?? ''));
  await page.locator('#present').click();
  await page.waitForSelector('body.tp-present .teach-dock .teach-stepper');
  assert.equal(await page.locator('#panel').isVisible(), false, 'the side panel is hidden');
  assert.equal(await page.locator('.bar').isVisible(), false);
  const size = await page
    .locator('.teach-dock .teach-narration')
    .evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
  assert.ok(size >= 20, `narration ${size}px`);
  const cell = await page
    .locator('.teach-dock .teach-labels td')
    .first()
    .evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
  assert.ok(cell >= 16, `table ${cell}px`);
  // The map takes the room the panel had.
  const canvas = await page.locator('#view').boundingBox();
  assert.ok(canvas.width > 700 && canvas.height > 700, JSON.stringify(canvas));
  const counter = page.locator('.teach-counter');
  const hides = () => page.evaluate(() => window.turnpath.overlays.some((o) => o.hidesPath?.()));
  assert.equal(await hides(), true, 'no path before the search reaches the goal');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press(' ');
  assert.match(await counter.textContent(), /^Step 2 of \d+$/);
  await page.keyboard.press('ArrowLeft');
  assert.match(await counter.textContent(), /^Step 1 of \d+$/);
  // The rows follow the search: the evaluated node's row is in the table's view.
  for (let i = 0; i < 20; i++) await page.keyboard.press('ArrowRight');
  const inView = () =>
    page.evaluate(() => {
      const wrap = document.querySelector('.teach-dock .teach-table-wrap');
      const cur = wrap.querySelector('tr.teach-current');
      if (!cur) return null;
      const a = wrap.getBoundingClientRect();
      const b = cur.getBoundingClientRect();
      return b.top >= a.top - 1 && b.bottom <= a.bottom + 1;
    });
  assert.equal(await inView(), true);
  assert.equal(await hides(), true);
  const before = await canvasHash(page);
  await page.keyboard.press('End'); // runs to the end
  await page.waitForFunction(
    () => {
      const m = /^Step (\d+) of (\d+)$/.exec(document.querySelector('.teach-dock .teach-counter')?.textContent ?? '');
      return m && m[1] === m[2];
    },
    null,
    { timeout: 30000 },
  );
  assert.equal(await page.locator('.teach-dock tr.teach-on-path').count(), 5);
  assert.equal(await hides(), false, 'the path shows once the search has reached the goal');
  assert.match(
    await page.locator('.teach-dock .teach-narration').textContent(),
    /D1 → D7 → D13 → D12 → D14, length 37\.43\./,
  );
  await frames(page, 2);
  assert.notEqual(await canvasHash(page), before);
  await screenshot(page, 'teach-present');
  await page.keyboard.press('Home');
  assert.equal(await counter.textContent(), `Step 0 of ${(await counter.textContent()).split(' of ')[1]}`);
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.body.classList.contains('tp-present'));
  assert.equal(await page.locator('#panel').isVisible(), true);
  assert.equal(await page.locator('#teach-step .teach-stepper').count(), 1, 'the step-through is back in the panel');
  assert.equal(await hides(), false, 'the switch is as it was before presenting');
  assert.deepEqual(problems, []);
  await context.close();
});

test('presentation keys: End jumps, Home returns, arrows step wherever focus is, ? lists them; the narrated nodes are labelled; the table fits', async () => {
  const { page, problems, context } = await openApp();
  await page.selectOption('#example', 'figure9');
  await page.waitForFunction(() => /37\.43/.test(document.querySelector('#summary')?.textContent ?? ''));
  await page.locator('#present').click();
  await page.waitForSelector('body.tp-present .teach-dock .teach-stepper');
  await frames(page, 3); // the dock laid out, the canvas resized
  const counter = page.locator('.teach-dock .teach-counter');
  const stepNo = async () => Number(/^Step (\d+)/.exec(await counter.textContent())?.[1]);
  // The label table: every column inside the dock, a screenful of rows.
  const table = await page.evaluate(() => {
    const wrap = document.querySelector('.teach-dock .teach-table-wrap');
    const mode = [...wrap.querySelectorAll('thead th')].pop().getBoundingClientRect();
    const w = wrap.getBoundingClientRect();
    const rows = [...wrap.querySelectorAll('tbody tr')].filter((r) => {
      const b = r.getBoundingClientRect();
      return b.top >= w.top && b.bottom <= w.bottom + 1;
    }).length;
    return { clipped: wrap.scrollWidth > wrap.clientWidth, modeRight: mode.right, wrapRight: w.right, rows };
  });
  assert.equal(table.clipped, false, JSON.stringify(table));
  assert.ok(table.modeRight <= table.wrapRight + 0.5, JSON.stringify(table));
  assert.ok(table.rows >= 8, `${table.rows} rows in view`);
  // Arrows step with the focus on the canvas, on a dock button, or nowhere in particular.
  await page.locator('#view').focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await stepNo(), 1);
  await page.locator('.teach-dock button', { hasText: 'Back' }).focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  assert.equal(await stepNo(), 3);
  await page.keyboard.press('ArrowLeft');
  assert.equal(await stepNo(), 2);
  // Step to a "Try Di → Dj" line: both nodes carry their labels on the map.
  for (let i = 0; i < 40 && !/^Try D/.test(await page.locator('.teach-dock .teach-narration').textContent()); i++)
    await page.keyboard.press('ArrowRight');
  const narration = await page.locator('.teach-dock .teach-narration').textContent();
  assert.match(narration, /^Try D\d+ → D\d+/);
  await frames(page, 2);
  const texts = await mapTexts(page);
  for (const d of narration.match(/D\d+/g))
    assert.ok(
      texts.some((t) => new RegExp(`^${d}(\\D|$)`).test(t)),
      `${d} labelled (${texts.join(' ')})`,
    );
  // End jumps to the last step at once (no animation), Home back to step 0.
  await page.keyboard.press('End');
  const [n, total] = /^Step (\d+) of (\d+)$/.exec(await counter.textContent()).slice(1);
  assert.equal(n, total, 'End is the last step');
  assert.equal(await page.locator('.teach-dock button', { hasText: 'Pause' }).count(), 0, 'nothing runs');
  assert.match(await page.locator('.teach-dock .teach-narration').textContent(), /D1 → D7 → D13 → D12 → D14/);
  await page.keyboard.press('Home');
  assert.equal(await stepNo(), 0);
  // ? lists every key of this mode, and only this mode's.
  await page.keyboard.press('?');
  const sheet = page.locator('#keys');
  assert.equal(await sheet.evaluate((d) => d.open), true);
  const text = await sheet.textContent();
  for (const k of ['→ or Space', '←', 'Home', 'End', 'jump to the last step', 'R', 'Esc', 'leave the presentation'])
    assert.ok(text.includes(k), `${k} in the sheet`);
  assert.doesNotMatch(text, /Select the next \/ previous item/);
  await page.keyboard.press('Escape');
  assert.equal(await sheet.evaluate((d) => d.open), false);
  assert.equal(await page.evaluate(() => document.body.classList.contains('tp-present')), true, 'still presenting');
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.body.classList.contains('tp-present'));
  // In the panel: arrows step while the focus is in the step-through; the sheet lists both modes.
  await page.locator('#teach-step > summary').click();
  await page.locator('#teach-step .teach-stepper button', { hasText: 'Run' }).focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  assert.match(await page.locator('#teach-step .teach-counter').textContent(), /^Step 2 of/);
  await page.locator('#view').focus();
  await page.keyboard.press('?');
  const both = await sheet.textContent();
  assert.match(
    both,
    /On the map.*Select the next \/ previous item.*Learn: in the step-through.*jump to the last step/s,
  );
  await page.keyboard.press('Escape');
  // A new map: the step-through starts again at step 0, its tags gone.
  await page.selectOption('#example', (await page.locator('#example option').nth(0).getAttribute('value')) ?? '');
  await page.waitForFunction(() => /obstacle/.test(document.querySelector('#summary')?.textContent ?? ''));
  await page.waitForFunction(() =>
    /^(Step 0 of \d+)?$/.test(document.querySelector('#teach-step .teach-counter')?.textContent ?? ''),
  );
  assert.doesNotMatch(await page.locator('#teach-step .teach-narration').textContent(), /Try|gets the label/);
  assert.deepEqual(problems, []);
  await context.close();
});
