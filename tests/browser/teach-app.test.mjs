// The teaching panel inside the app, as a user would use it, always on the real engine (the
// wasm in dist/): the paper's own units (y up), presentation mode, overlays that never
// collide, and nothing planned on the page. The panel on a fixture host: teach.test.mjs.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { useServerAndBrowser, screenshot, screenOf, canvasHash, frames } from './harness.mjs';
import { VERTICAL } from './teach/scenes.js';
import { openTeachApp, mapTexts } from './teach/app.mjs';
import { row, traced, explained, stageShown, stepToEnd, inked, waitInked } from './teach/panel.mjs';

// ---- the panel inside the app, on the real engine ----------------------------------------

describe('the panel in the app', () => {
  const site = useServerAndBrowser();

  const openApp = () => openTeachApp(site);

  /** Load a scene through the app's "Open scene…" input, as a user would. */
  async function openScene(page, scene) {
    await page.setInputFiles('#open-scene', {
      name: 'map.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify(scene)),
    });
    await page.waitForFunction(
      (n) => (document.querySelector('#summary')?.textContent ?? '').startsWith(`${n} obstacle`),
      scene.obstacles.length,
    );
  }

  test('Figure 9 stepped to the end: D14 from D12; the modified search marks D6 and D12 reverse', async () => {
    const { page, problems, context } = await openApp();
    await page.selectOption('#example', 'figure9');
    await page.locator('#teach-step > summary').click();
    await page.selectOption('.teach-method', 'dijkstra');
    await traced(page, 'dijkstra');
    await stepToEnd(page);
    // The app's Figure 9 is the paper's own map, in its units: D14 = 37.43.
    assert.deepEqual((await row(page, 14)).slice(2, 4), ['D12', '37.43']);
    await page.selectOption('.teach-method', 'modified');
    await traced(page, 'modified');
    await stepToEnd(page);
    assert.deepEqual([(await row(page, 6))[2], (await row(page, 6))[4]], ['D7', 'reverse']);
    assert.deepEqual([(await row(page, 12))[2], (await row(page, 12))[4]], ['D13', 'reverse']);
    assert.deepEqual((await row(page, 14)).slice(2, 4), ['D12', '37.43']);
    assert.match(await page.locator('.teach-narration').textContent(), /D1 → D7 → D13 → D12 → D14, length 37\.43\./);
    await screenshot(page, 'teach-app-step');
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('the disagreement overlay appears where the paper’s test fails (a vertical segment)', async () => {
    const { page, problems, context } = await openApp();
    await openScene(page, VERTICAL);
    await page.locator('#teach-compare > summary').click();
    const before = await inked(page, '#view');
    await page.locator('.teach-compare-toggle').check();
    await page.waitForSelector('.teach-disagree-count');
    assert.match(
      await page.locator('.teach-disagree-list').textContent(),
      /D1 – D6: the paper allows it, but it crosses an obstacle/,
    );
    assert.match(await page.locator('.teach-paper-len').textContent(), /path 180\.00 px/);
    assert.doesNotMatch(await page.locator('.teach-exact-len').textContent(), /180\.00/);
    await new Promise((ok) => setTimeout(ok, 100));
    assert.notEqual(await inked(page, '#view'), before);
    await screenshot(page, 'teach-app-compare');
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('why forbidden on the real engine: the obstacle, its half-plane and the paper’s detection point', async () => {
    const { page, problems, context } = await openApp();
    await page.selectOption('#example', 'figure9');
    await page.locator('#teach-why > summary').click();
    await page.selectOption('.teach-forbidden-pick', '0,4');
    const text = await explained(page, 'segment:0,4');
    assert.match(text, /Forbidden: the straight line from D1 to D5 passes through obstacle O1/);
    assert.match(text, /line of edge D\d+–D\d+ at .* into that edge’s half-plane/);
    assert.match(text, /Dt = \(/);
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('every example map: all four sections work without an error', async () => {
    const { page, problems, context } = await openApp();
    const examples = await page
      .locator('#example option')
      .evaluateAll((os) => os.map((o) => o.value).filter((v) => v && v !== 'custom'));
    assert.ok(examples.length >= 4);
    for (const s of ['#teach-step', '#teach-why', '#teach-compare', '#teach-explain'])
      await page.locator(`${s} > summary`).click();
    await page.locator('.teach-compare-toggle').check();
    for (const id of examples) {
      await page.selectOption('#example', id);
      await page.waitForFunction(() => /obstacle/.test(document.querySelector('#summary')?.textContent ?? ''), null, {
        timeout: 20000,
      });
      await new Promise((ok) => setTimeout(ok, 300)); // the panel asks the worker after the edit settles
      await traced(page);
      await page.getByRole('button', { name: 'Run' }).click();
      await page.getByRole('button', { name: 'Run' }).click(); // pause again
      await stepToEnd(page);
      const last = await page.locator('.teach-narration').textContent();
      assert.match(last, /Follow the sources back|no path|too many/, id);
      const stages = await page.locator('.teach-stage-pick option').evaluateAll((os) => os.map((o) => o.value));
      for (const st of stages) await page.selectOption('.teach-stage-pick', st);
      await page.waitForSelector('figure.teach-stage[data-rendered="true"]');
      const options = await page.locator('.teach-forbidden-pick option').count();
      if (options > 1) await page.selectOption('.teach-forbidden-pick', { index: 1 });
      assert.match(await page.locator('.teach-disagree-count').textContent(), /agree|disagree/, id);
    }
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('nothing planned on the page: Figure 9 and a 512-cell map (1,026 nodes) stepped through and hovered, all the worker’s answers', async () => {
    const { page, problems, context } = await openApp();
    const count = () => page.evaluate(async () => ({ ...(await import('./www/engine.js')).engines }));
    await page.selectOption('#example', 'figure9');
    for (const s of ['#teach-step', '#teach-why', '#teach-compare', '#teach-explain'])
      await page.locator(`${s} > summary`).click();
    await page.locator('.teach-compare-toggle').check();
    await page.waitForSelector('.teach-disagree-count');
    await stepToEnd(page);
    assert.match(await page.locator('.teach-narration').textContent(), /length 37\.43/);
    await stageShown(page, 'path');
    const small = await count();
    // The app's engine is the only one on the page (the planning and vision engines are the
    // workers'), and nothing is planned on it: the step-through, the segments, the stages
    // and Paper vs exact are the planning worker's answers.
    assert.deepEqual([small.made, small.live, small.plans], [1, 1, 0], JSON.stringify(small));
    assert.match(await page.locator('.teach-exact-len').textContent(), /path 37\.43/);
    // A generated 512 × 512 Moving AI map: 8-cell pillars every 32 cells (4 corners each).
    const rows = [];
    for (let y = 0; y < 512; y++) {
      let r = '';
      for (let x = 0; x < 512; x++) r += x % 32 >= 12 && x % 32 < 20 && y % 32 >= 12 && y % 32 < 20 ? '@' : '.';
      rows.push(r);
    }
    const text = `type octile\nheight 512\nwidth 512\nmap\n${rows.join('\n')}\n`;
    await page
      .locator('#open-map')
      .setInputFiles({ name: 'pillars.map', mimeType: 'text/plain', buffer: Buffer.from(text) });
    await page.waitForFunction(() => document.querySelector('#example-note')?.textContent?.startsWith('Map from'));
    await page.evaluate(() => window.turnpath.settled());
    assert.match(await page.locator('#summary').textContent(), /^256 obstacles · path/);
    const appLength = await page.evaluate(async () => {
      const { lengthText } = await import('./www/units.js');
      const app = window.turnpath;
      return lengthText(app.editor.scene, app.plan.length);
    });
    // The step-through: the worker's plan and trace of all 1,026 nodes, read back to the app's length.
    const t0 = Date.now();
    await traced(page);
    const traceMs = Date.now() - t0;
    assert.match(await page.locator('#teach-step .teach-answer').textContent(), /shortest path is [\d.]+ cells/);
    assert.match(await page.locator('.teach-stepper').textContent(), /Steps from the engine’s own search/);
    const steps = Number((await page.locator('.teach-counter').textContent()).match(/of (\d+)/)?.[1]);
    assert.ok(steps > 1026, `a step per event: ${steps}`);
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.match(await page.locator('.teach-counter').textContent(), /^Step 1 of \d+$/);
    await page.getByRole('button', { name: 'End', exact: true }).click();
    assert.match(
      await page.locator('.teach-narration').textContent(),
      new RegExp(`length ${appLength.split(' ')[0].replace('.', '\\.')}\\.$`),
    );
    assert.equal(await page.locator('.teach-labels tbody tr').count(), 401, '400 rows and a row saying how many more');
    // The hover: pointing at a node asks the worker what it sees (no forbidden list above 400 nodes).
    assert.match(
      await page.locator('.teach-forbidden > .teach-answer').textContent(),
      /1026 nodes: too many to list its forbidden segments/,
    );
    const at = await page.evaluate(() => {
      const app = window.turnpath;
      const nodes = app.teach.forbidden.plan().nodes;
      const r = app.canvas.getBoundingClientRect();
      // The node nearest the canvas's middle (on screen, clear of the panels).
      let best = 0;
      let bestD = Infinity;
      nodes.forEach((q, i) => {
        const [x, y] = app.view.toScreen(q[0], q[1]);
        const d = Math.hypot(x - r.width / 2, y - r.height / 2);
        if (d < bestD) [best, bestD] = [i, d];
      });
      const [x, y] = app.view.toScreen(...nodes[best]);
      return { n: best, x: r.left + x, y: r.top + y };
    });
    await page.mouse.move(at.x, at.y);
    const why = await explained(page, `node:${at.n}`);
    assert.match(why, new RegExp(`^D${at.n + 1} \\([\\d., ]+\\) sees \\d+ nodes? in the graph`));
    // Moving on: the latest node pointed at is the one answered.
    await page.mouse.move(at.x + 200, at.y + 200);
    await page.mouse.move(at.x, at.y + 1);
    assert.match(await explained(page, `node:${at.n}`), /sees \d+ node/);
    // The stages read the same lesson; Paper vs exact the worker's two plans.
    await stageShown(page, 'visibility');
    assert.match(await page.locator('figure.teach-stage').textContent(), /1026 nodes, \d+ pairs: \d+ joined/);
    await page.waitForFunction(
      () => /^Paper’s test: path [\d.]+ cells/.test(document.querySelector('.teach-paper-len')?.textContent ?? ''),
      null,
      { timeout: 120000 },
    );
    const exactText = await page.locator('.teach-exact-len').textContent();
    assert.ok(exactText.startsWith(`Exact test: path ${appLength} through `), `${exactText} vs ${appLength}`);
    const big = await count();
    assert.deepEqual([big.made, big.live, big.plans], [1, 1, 0], JSON.stringify(big));
    console.log(
      `# 512-cell map, 1,026 nodes: the worker's lesson (full graph and trace) in ${traceMs} ms, ${steps} steps`,
    );
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('explain views of an image map use the picture itself', async () => {
    const { page, problems, context } = await openApp();
    await page.selectOption('#example', 'table1');
    await page.waitForFunction(
      () => /turning points/.test(document.querySelector('#summary')?.textContent ?? ''),
      null,
      { timeout: 20000 },
    );
    await page.locator('#teach-explain > summary').click();
    await page.selectOption('.teach-stage-pick', 'gray');
    const fig = page.locator('figure.teach-stage[data-stage="gray"]');
    assert.equal(await fig.getAttribute('data-rendered'), 'true');
    assert.doesNotMatch(await fig.textContent(), /drawn, not photographed/);
    await page.selectOption('.teach-stage-pick', 'boundaries');
    // Table 1 has five objects.
    assert.match(await page.locator('figure.teach-stage').textContent(), /5 objects, \d+ boundary points/);
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('hovering the map explains a forbidden segment and a node, and dragging still edits', async () => {
    const { page, problems, context } = await openApp();
    await page.selectOption('#example', 'figure9');
    await page.locator('#teach-why > summary').click();
    await new Promise((ok) => setTimeout(ok, 300));
    // On D1 (0, 0) – D5 (10, 13), the paper's own forbidden example, away from the nodes.
    const [x, y] = await screenOf(page, [6, 7.8]);
    await page.mouse.move(x, y);
    await page.waitForFunction(() => /Forbidden/.test(document.querySelector('.teach-explain')?.textContent ?? ''));
    const text = await page.locator('.teach-explain').textContent();
    assert.match(text, /D1 \(0, 0\) – D5 \(10, 13\)/);
    assert.match(text, /runs through obstacle O1, so M\(1, 5\) = ∞/);
    const [nx, ny] = await screenOf(page, [10, 5]);
    await page.mouse.move(nx, ny);
    await page.waitForFunction(() =>
      /D7 \(10, 5\) sees \d+ node/.test(document.querySelector('.teach-explain')?.textContent ?? ''),
    );
    await screenshot(page, 'teach-app-why');
    // Folding the Learn card takes the overlay off the map; unfolding brings it back.
    // (The pointer goes back to the node each time: the app highlights what is under it.)
    await frames(page, 3);
    const withOverlay = await canvasHash(page);
    await page.locator('#teach > summary').click();
    await page.mouse.move(nx, ny);
    await frames(page, 3);
    assert.notEqual(await canvasHash(page), withOverlay);
    await page.locator('#teach > summary').click();
    await page.mouse.move(nx, ny);
    await frames(page, 3);
    assert.equal(await canvasHash(page), withOverlay);
    // The goal can still be dragged with the section open.
    const before = await page.locator('#summary').textContent();
    const [gx, gy] = await screenOf(page, [25, 25]);
    await page.mouse.move(gx, gy);
    await page.mouse.down();
    await page.mouse.move(gx - 60, gy + 40, { steps: 5 });
    await page.mouse.up();
    await page.waitForFunction((b) => document.querySelector('#summary')?.textContent !== b, before);
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('each explain view renders', async () => {
    const { page, problems, context } = await openApp();
    await page.locator('#teach-explain > summary').click();
    const ids = await page.locator('.teach-stage-pick option').evaluateAll((os) => os.map((o) => o.value));
    assert.equal(ids.length, 9);
    for (const id of ids) {
      await page.selectOption('.teach-stage-pick', id);
      const fig = page.locator(`figure.teach-stage[data-stage="${id}"]`);
      assert.equal(await fig.getAttribute('data-rendered'), 'true', id);
      assert.ok(await waitInked(page, '.teach-stage-canvas', 100), id);
      assert.ok(((await fig.locator('.teach-formula').textContent()) ?? '').length > 10, id);
    }
    await page.selectOption('.teach-stage-pick', 'binary');
    assert.ok((await inked(page, '.teach-histogram')) > 100, 'the Otsu histogram is drawn');
    await page.selectOption('.teach-stage-pick', 'curvature');
    assert.match(await page.locator('figure.teach-stage').textContent(), /Tc|candidates above Tc/);
    // The default map's vehicle: R_min and L_min from the engine (formulas 7 and 10).
    await page.selectOption('.teach-stage-pick', 'band');
    assert.match(
      await page.locator('figure.teach-stage').textContent(),
      /This vehicle: R_min = \d+\.\d\d m, L_min = \d+\.\d\d m\./,
    );
    await screenshot(page, 'teach-app-explain');
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('Figure 9 in the paper’s units, y up: D2 = (5, 5), D14 = 37.43, and the paper’s test takes D13 → D14 at 37.24', async () => {
    const { page, problems, context } = await openApp();
    await page.selectOption('#example', 'figure9');
    await page.waitForFunction(
      () => (document.querySelector('#summary')?.textContent ?? '') === '2 obstacles · path 37.43',
    );
    // y points up: the start (0, 0) is drawn below (25, 25) and left of it, and the map fits the view.
    const [sx, sy] = await screenOf(page, [0, 0]);
    const [tx, ty] = await screenOf(page, [25, 25]);
    assert.ok(sy > ty + 100 && tx > sx + 100, `${sx},${sy} ${tx},${ty}`);
    const box = await page.locator('#view').boundingBox();
    assert.ok(sy <= box.y + box.height && ty >= box.y && sx >= box.x && tx <= box.x + box.width, 'zoomed to fit');
    await page.locator('#teach-step > summary').click();
    assert.deepEqual((await row(page, 2)).slice(0, 2), ['D2', '(5, 5)']);
    await stepToEnd(page);
    assert.deepEqual((await row(page, 14)).slice(2, 4), ['D12', '37.43']);
    assert.match(await page.locator('.teach-narration').textContent(), /length 37\.43\./);
    await page.locator('#teach-compare > summary').click();
    await page.locator('.teach-compare-toggle').check();
    await page.waitForSelector('.teach-paper-len');
    assert.match(
      await page.locator('.teach-exact-len').textContent(),
      /Exact test: path 37\.43 through 5 nodes \(D1 → D7 → D13 → D12 → D14\)/,
    );
    assert.match(
      await page.locator('.teach-paper-len').textContent(),
      /Paper’s test: path 37\.24 through 4 nodes \(D1 → D7 → D13 → D14\) — its step D13 → D14 cuts through obstacle O2/,
    );
    assert.match(
      await page.locator('.teach-disagree-list').textContent(),
      /D13 – D14: the paper allows it, but it crosses an obstacle/,
    );
    // Why D13 → D14 is forbidden: straight from D13, O2's corner, into O2, out across D11–D12.
    await page.locator('#teach-why > summary').click();
    await page.selectOption('.teach-forbidden-pick', '12,13');
    const why = await explained(page, 'segment:12,13'); // the worker's answer, not the box before it
    assert.match(
      why,
      /It leaves D13, a corner of O2, straight into its interior\.It leaves across edge D11–D12 at \(22\.54, 16\.80\)/,
    );
    assert.match(
      why,
      /The paper’s test calls it free: no detection point lands inside an obstacle\. Here the paper’s method is wrong/,
    );
    await screenshot(page, 'teach-app-figure9-paper');
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('each section opens with its answer; why forbidden beside the pointer, plain words first; O1… on the map', async () => {
    const { page, problems, context } = await openApp();
    await page.selectOption('#example', 'figure9');
    await page.waitForFunction(() => /37\.43/.test(document.querySelector('#summary')?.textContent ?? ''));
    await page.locator('#teach-step > summary').click();
    const stepAnswer = page.locator('#teach-step .teach-stepper > .teach-answer');
    await page.waitForFunction(() =>
      /37\.43/.test(document.querySelector('#teach-step .teach-answer')?.textContent ?? ''),
    );
    assert.match(await stepAnswer.textContent(), /shortest path is 37\.43, through 5 nodes D1 → D7 → D13 → D12 → D14/);
    assert.equal(
      await page.locator('#teach-step .teach-stepper').evaluate((e) => e.firstElementChild.className),
      'teach-answer',
    );
    // Paper vs exact: both lengths and node sequences before any box is ticked.
    await page.locator('#teach-compare > summary').click();
    const cmp = page.locator('.teach-compare-answer');
    await page.waitForFunction(() => /37\.24/.test(document.querySelector('.teach-compare-answer')?.textContent ?? ''));
    assert.equal(await cmp.isVisible(), true);
    assert.match(await cmp.textContent(), /Exact test: path 37\.43 through 5 nodes \(D1 → D7 → D13 → D12 → D14\)/);
    assert.match(await cmp.textContent(), /Paper’s test: path 37\.24 .* cuts through obstacle O2/);
    assert.equal(
      await page.locator('.teach-compare').evaluate((e) => e.firstElementChild.classList[0]),
      'teach-answer',
    );
    await page.locator('.teach-compare-toggle').check();
    await frames(page, 2);
    assert.ok((await mapTexts(page)).includes('O2'), 'the obstacle the answer names is named on the map');
    await page.locator('#teach-compare > summary').click();
    // Why forbidden: the count first; pointing at D1–D5 puts the plain answer beside the pointer.
    await page.locator('#teach-why > summary').click();
    // (The section's toggle event comes after the click: wait for its answer.)
    await page.waitForFunction(() =>
      /of the 91 segments/.test(document.querySelector('.teach-forbidden > .teach-answer')?.textContent ?? ''),
    );
    assert.match(
      await page.locator('.teach-forbidden > .teach-answer').textContent(),
      /^The answer: \d+ of the 91 segments between the 14 nodes are forbidden/,
    );
    await new Promise((ok) => setTimeout(ok, 300));
    const [x, y] = await screenOf(page, [6, 7.8]);
    await page.mouse.move(x, y);
    const callout = page.locator('.teach-callout');
    await callout.waitFor({ state: 'visible' });
    const said = await callout.textContent();
    assert.match(said, /^Forbidden: the straight line from D1 to D5 passes through obstacle O1/);
    assert.doesNotMatch(said, /M\(|aᵀ|formula/, 'plain words, no notation');
    const box = await callout.boundingBox();
    const canvas = await page.locator('#view').boundingBox();
    const near = Math.min(Math.abs(box.x - x), Math.abs(box.x + box.width - x)) < 60 && Math.abs(box.y - y) < 120;
    assert.ok(near, `beside the pointer: ${JSON.stringify(box)} ${x},${y}`);
    assert.ok(
      box.x >= canvas.x &&
        box.x + box.width <= canvas.x + canvas.width &&
        box.y + box.height <= canvas.y + canvas.height,
    );
    // The panel's text: the same plain line first, the paper's notation after it.
    const paras = await page.locator('.teach-explain p').allTextContents();
    const plain = paras.findIndex((t) => t.startsWith('Forbidden: the straight line'));
    const notation = paras.findIndex((t) => /M\(1, 5\) = ∞/.test(t));
    assert.ok(plain >= 0 && notation > plain, JSON.stringify(paras));
    await frames(page, 2);
    assert.ok((await mapTexts(page)).includes('O1'), 'O1 named on the map');
    await screenshot(page, 'teach-why-callout');
    // Closing the section takes the callout away.
    await page.locator('#teach-why > summary').click();
    await callout.waitFor({ state: 'hidden', timeout: 2000 });
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('overlays never collide: one section draws at a time, and labels keep apart', async () => {
    const { page, problems, context } = await openApp();
    await page.selectOption('#example', 'figure9');
    await page.locator('#teach-compare > summary').click();
    await page.locator('.teach-compare-toggle').check();
    await page.waitForSelector('.teach-paper-len');
    await frames(page, 2);
    const compareOnly = await canvasHash(page);
    await page.locator('#teach-why > summary').click();
    await page.selectOption('.teach-forbidden-pick', '0,4');
    await frames(page, 2);
    const whyOnly = await canvasHash(page);
    assert.notEqual(whyOnly, compareOnly);
    // Closing the why section brings the comparison back exactly: they never drew together.
    await page.locator('#teach-why > summary').click();
    await frames(page, 2);
    assert.equal(await canvasHash(page), compareOnly);
    // Tags at one spot go to different, non-overlapping places.
    const boxes = await page.evaluate(async () => {
      const d = await import('./www/teach/draw.js');
      const c = document.createElement('canvas');
      c.width = 400;
      c.height = 400;
      const g = c.getContext('2d');
      const v = { toScreen: (x, y) => [x, y], scale: 1 };
      d.beginLabels([[200, 200, 260, 215]]);
      const drawn = ['D14: 37.43', 'exact 37.43', 'paper 37.24', 'L(14) = [D12, 37.43]'].map((t) =>
        d.tag(g, v, [200, 220], t, '#000'),
      );
      return { drawn, taken: d.placedLabels() };
    });
    assert.deepEqual(boxes.drawn, [true, true, true, true]);
    const t = boxes.taken;
    for (let i = 0; i < t.length; i++)
      for (let j = i + 1; j < t.length; j++) {
        const [a, b] = [t[i], t[j]];
        assert.ok(!(a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]), `labels ${i} and ${j} overlap`);
      }
    assert.deepEqual(problems, []);
    await context.close();
  });
});
