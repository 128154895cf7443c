// The paper's examples in the paper's units (issue 14, item 1 leftovers): Case 2 opens as
// the paper draws it (25 × 25 units, y up, tests/data/case2a.json's length), its share link
// reopens with y up and the same numbers, the Add-regular-polygon tool places and orients
// its polygon on the y-up map, and presentation mode shows the stage views enlarged.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import {
  ROOT,
  useServerAndBrowser,
  openPage,
  screenshot,
  waitReady,
  frames,
  summaryText,
  screenOf,
} from './harness.mjs';

const site = useServerAndBrowser();

/** The CLI's length for the paper's Case 2 (the golden file the Rust tests keep). */
async function case2Length() {
  const golden = JSON.parse(await readFile(join(ROOT, 'tests/data/expected/case2a.plan.json'), 'utf8'));
  return golden.length;
}

async function open(url = site.server.url, viewport) {
  const o = await openPage(site.browser, url, viewport);
  await waitReady(o.page);
  return o;
}

async function settled(page) {
  await page.evaluate(() => window.turnpath.settled());
  await frames(page, 2);
}

test('Case 2 opens in the paper’s units, y up, with the paper’s length; its link reopens the same', async () => {
  const { page, problems, context } = await open();
  await page.selectOption('#example', 'case2-paper');
  await settled(page);
  const want = (await case2Length()).toFixed(2);
  const summary = await summaryText(page);
  // The paper's unnamed units: no "px" after the length.
  assert.match(summary, new RegExp(`^3 obstacles · path ${want.replace('.', '\\.')}$`));
  const s = await page.evaluate(() => ({
    scene: window.turnpath.editor.scene,
    yUp: window.turnpath.view.yUp,
  }));
  assert.equal(s.yUp, true);
  assert.equal(s.scene.units, 'paper');
  assert.deepEqual([s.scene.width, s.scene.height], [25, 25]);
  // The triangle's apex is up on the screen, as in the paper's figure: world (10, 8).
  const apex = s.scene.obstacles[0][0];
  assert.deepEqual(apex, [10, 8]);
  const [, apexY] = await screenOf(page, apex);
  const [, baseY] = await screenOf(page, [10, 3.5]);
  assert.ok(apexY < baseY, `apex ${apexY} above base ${baseY} on screen`);
  await screenshot(page, 'paper-case2-1280');
  // The share link the hash follows reopens with y up and the paper's numbers.
  await page.waitForFunction(() => location.hash.length > 10);
  await page.waitForTimeout(600); // the follower's debounce
  const url = await page.evaluate(() => location.href);
  await context.close();
  const again = await open(url);
  await settled(again.page);
  assert.equal(await summaryText(again.page), summary);
  const t = await again.page.evaluate(() => ({
    scene: window.turnpath.editor.scene,
    yUp: window.turnpath.view.yUp,
  }));
  assert.equal(t.yUp, true);
  assert.equal(t.scene.y_up, true);
  assert.equal(t.scene.units, 'paper');
  assert.deepEqual(t.scene.obstacles, s.scene.obstacles);
  assert.deepEqual(problems, []);
  assert.deepEqual(again.problems, []);
  await again.context.close();
});

test('Figure 9’s link keeps y up and 37.43 too', async () => {
  const { page, context } = await open();
  await page.selectOption('#example', 'figure9');
  await settled(page);
  assert.match(await summaryText(page), /path 37\.43$/);
  await page.waitForFunction(() => location.hash.length > 10);
  await page.waitForTimeout(600);
  const url = await page.evaluate(() => location.href);
  await context.close();
  const again = await open(url);
  await settled(again.page);
  assert.match(await summaryText(again.page), /path 37\.43$/);
  assert.equal(await again.page.evaluate(() => window.turnpath.view.yUp), true);
  assert.deepEqual(again.problems, []);
  await again.context.close();
});

test('Add regular polygon on a y-up map: centred where clicked, a corner up, sized to the map', async () => {
  const { page, problems, context } = await open();
  await page.selectOption('#example', 'case2-paper');
  await settled(page);
  // The radius field is in the map's units: the paper's have no name.
  assert.equal(
    await page.locator('label:has(#reg-radius)').evaluate((l) => l.firstChild?.textContent?.trim()),
    'Radius (units)',
  );
  await page.locator('[data-tool="regular"]').click();
  await page.locator('#reg-sides').fill('4');
  const c = [5, 20];
  const [x, y] = await screenOf(page, c);
  await page.mouse.click(x, y); // a click without a drag: the panel's radius, capped at a tenth of the map
  await settled(page);
  const poly = await page.evaluate(() => window.turnpath.editor.scene.obstacles.at(-1));
  assert.equal(poly.length, 4);
  const cx = poly.reduce((a, q) => a + q[0], 0) / 4,
    cy = poly.reduce((a, q) => a + q[1], 0) / 4;
  assert.ok(Math.abs(cx - c[0]) < 0.05 && Math.abs(cy - c[1]) < 0.05, `centre (${cx}, ${cy})`);
  // A corner straight up on the screen (world y larger on a y-up map), radius 2.5 units.
  assert.ok(Math.abs(poly[0][0] - cx) < 0.02 && Math.abs(poly[0][1] - cy - 2.5) < 0.02, JSON.stringify(poly));
  const [, topY] = await screenOf(page, poly[0]);
  assert.ok(topY < y - 5, 'the first corner is above the centre on screen');
  // Dragged out: the radius follows the pointer in the map's units.
  const [x2, y2] = await screenOf(page, [20, 5]);
  const [x3] = await screenOf(page, [22, 5]);
  await page.mouse.move(x2, y2);
  await page.mouse.down();
  await page.mouse.move(x3, y2, { steps: 4 });
  await page.mouse.up();
  await settled(page);
  const dragged = await page.evaluate(() => window.turnpath.editor.scene.obstacles.at(-1));
  assert.ok(Math.abs(dragged[0][0] - 20) < 0.05 && Math.abs(dragged[0][1] - 7) < 0.1, JSON.stringify(dragged[0]));
  assert.deepEqual(problems, []);
  await context.close();
});

test('presentation mode shows the stage views enlarged, and puts them back', async () => {
  const { page, problems, context } = await open();
  await page.selectOption('#example', 'figure9');
  await settled(page);
  await page.waitForSelector('#present:not([hidden])');
  await page.locator('#present').click();
  await page.waitForSelector('body.tp-present .teach-dock');
  await page.locator('.teach-dock-stages > summary').click();
  await page.waitForSelector('.teach-dock .teach-stage-canvas');
  await frames(page, 3);
  const w = (await page.locator('.teach-dock .teach-stage-canvas').first().boundingBox()).width;
  assert.ok(w > 340, `stage view ${w}px wide (the panel's are at most 320)`);
  await screenshot(page, 'paper-present-stages-1280');
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.body.classList.contains('tp-present'));
  assert.equal(await page.locator('#teach-explain .teach-stages').count(), 1, 'the stage views are back in the panel');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the stage views draw a y-up map the way up the map is drawn', async () => {
  const { page, problems, context } = await open();
  /** Correlation of the dark pixels' x and y in the first stage view (Gray). */
  const slope = () =>
    page.evaluate(() => {
      const c = document.querySelector('#teach-explain .teach-stage-canvas');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0,
        sx = 0,
        sy = 0,
        sxy = 0,
        sxx = 0;
      for (let y = 0; y < c.height; y++)
        for (let x = 0; x < c.width; x++) {
          if (d[4 * (y * c.width + x)] > 100) continue;
          n++;
          sx += x;
          sy += y;
          sxy += x * y;
          sxx += x * x;
        }
      return n > 50 ? (sxy / n - (sx / n) * (sy / n)) / (sxx / n - (sx / n) ** 2) : null;
    });
  await page.locator('#learn-open').click();
  await page.locator('#teach-explain > summary').click();
  // Case 2 in pixels (y down): the obstacles run from top left to bottom right on screen.
  await page.waitForSelector('#teach-explain .teach-stage-canvas');
  await frames(page, 3);
  const down = await slope();
  assert.ok(down > 0, `y down: slope ${down}`);
  // The paper's Case 2 (y up): bottom left to top right, as the main canvas draws it.
  await page.selectOption('#example', 'case2-paper');
  await settled(page);
  // The view redraws after the new map's plan lands (the teaching panel's hook).
  let up = await slope();
  for (let i = 0; i < 40 && !(up < 0); i++) {
    await frames(page, 3);
    up = await slope();
  }
  assert.ok(up < 0, `y up: slope ${up}`);
  await screenshot(page, 'paper-stage-yup-1280');
  assert.deepEqual(problems, []);
  await context.close();
});
