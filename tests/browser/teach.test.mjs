// The teaching panel on a fixture host (a bare canvas standing in for the app, paper
// coordinates), always on the real engine (the wasm in dist/): every trace, reason and
// detection point it shows comes from Rust, so these tests check the engine's answers as a
// learner reads them. The panel inside the app: teach-app.test.mjs.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import { ROOT, DIST, useServerAndBrowser, openPage, screenshot } from './harness.mjs';
import { row, traced, explained, stageShown, stepToEnd, inked, waitInked } from './teach/panel.mjs';

// ---- the panel on a fixture host ----------------------------------------------------------

const TYPES = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.mjs': 'text/javascript',
  '.css': 'text/css',
  '.wasm': 'application/wasm',
};

/** Serve the built site (dist/: the page's modules and the real wasm) and the fixture host under /tests/. */
async function serveFixture() {
  const server = createServer(async (req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const base = path.startsWith('/tests/') ? ROOT : DIST;
    const file = normalize(join(base, path.slice(1)));
    if (!file.startsWith(base)) return void res.writeHead(403).end();
    try {
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(body);
    } catch {
      res.writeHead(404).end('not found');
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', () => ok(undefined)));
  const a = server.address();
  return {
    url: `http://127.0.0.1:${typeof a === 'object' && a ? a.port : 0}/`,
    close: () => new Promise((ok) => server.close(ok)),
  };
}

describe('the panel on a fixture host, on the engine', () => {
  const site = useServerAndBrowser(() => serveFixture());

  /** @param {string} scene */
  async function open(scene) {
    const o = await openPage(site.browser, `${site.server.url}tests/browser/teach/fixture.html?scene=${scene}`);
    await o.page.waitForSelector('body[data-ready="true"]');
    return o;
  }

  test('step-through of Figure 9: Dijkstra, then the modified search', async () => {
    const { page, problems, context } = await open('figure9');
    await page.locator('#teach-step > summary').click();
    await page.selectOption('.teach-method', 'dijkstra');
    await traced(page, 'dijkstra');
    const before = await inked(page, '#view');
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.match(await page.locator('.teach-counter').textContent(), /^Step 2 of \d+$/);
    const n = await stepToEnd(page);
    assert.ok(n > 10);
    assert.deepEqual((await row(page, 14)).slice(2, 4), ['D12', '37.43']);
    assert.match(await page.locator('.teach-narration').textContent(), /D1 → D7 → D13 → D12 → D14, length 37\.43/);
    await page.waitForTimeout(50);
    assert.ok((await inked(page, '#view')) > before, 'the traced path is drawn on the canvas');
    // Before the whole path: the hops read back from D14, one step each.
    const back = page.getByRole('button', { name: 'Back' });
    await back.click();
    assert.match(
      await page.locator('.teach-narration').textContent(),
      /^Reading back: L\(7\) names D1 as the source of D7/,
    );
    for (let i = 0; i < 3; i++) await back.click();
    assert.match(
      await page.locator('.teach-narration').textContent(),
      /^Reading back: L\(14\) names D12 as the source of D14/,
    );
    assert.equal(await page.locator('tr.teach-on-path').count(), 2);
    await back.click();
    assert.equal(await page.locator('tr.teach-on-path').count(), 0, 'before the read-back no node is on the path');

    await page.selectOption('.teach-method', 'modified');
    await traced(page, 'modified');
    await stepToEnd(page);
    assert.deepEqual((await row(page, 6)).slice(2), ['D7', '15.65', 'reverse']);
    assert.deepEqual((await row(page, 12)).slice(2), ['D13', '28.22', 'reverse']);
    assert.deepEqual((await row(page, 14)).slice(2, 4), ['D12', '37.43']);
    assert.equal(await page.locator('tr.teach-on-path').count(), 5);
    await screenshot(page, 'teach-fixture-step');
    await page.getByRole('button', { name: 'Reset' }).click();
    assert.deepEqual((await row(page, 14)).slice(2, 4), ['–', '∞']);
    await page.getByRole('button', { name: 'Next label' }).click();
    await page.getByRole('button', { name: 'Next label' }).click();
    // The engine's graph keeps only segments a shortest path can use: D1–D2 is not one, so
    // the first label after D1's is D3's.
    assert.match(
      await page.locator('.teach-narration').textContent(),
      /^D3 gets the label L = \[D1, 9\.49\] in forward mode\.$/,
    );
    assert.match(await page.locator('.teach-mode').textContent(), /forward mode/);
    await page.getByRole('button', { name: 'Reset' }).click();
    // Run animates to the end by itself.
    await page.getByRole('button', { name: 'Run' }).click();
    await page.waitForFunction(() => document.querySelectorAll('tr.teach-on-path').length === 5, null, {
      timeout: 60000,
    });
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('why forbidden: hovering a blocked segment names the obstacle and its half-plane', async () => {
    const { page, problems, context } = await open('figure9');
    await page.locator('#teach-why > summary').click();
    // D1–D5 (the paper's own example): point at its middle, away from every node.
    const [x, y] = await page.evaluate(() => window.worldToClient(7.5, 9.75));
    await page.mouse.move(x, y);
    const out = page.locator('.teach-explain');
    const text = await explained(page, 'segment:0,4');
    assert.match(text, /D1 \(0, 0\) – D5 \(10, 13\)/);
    assert.match(text, /runs through obstacle O1, so M\(1, 5\) = ∞/);
    assert.match(text, /line of edge D\d+–D\d+ at \([\d.]+, [\d.]+\) into that edge’s half-plane/);
    assert.match(text, /all 6 inequalities/);
    assert.match(text, /detection point|Dt = /);
    // Hovering a node lists what it sees.
    const [nx, ny] = await page.evaluate(() => window.worldToClient(10, 5));
    await page.mouse.move(nx, ny);
    await page.waitForFunction(() =>
      /D7 \(10, 5\) sees \d+ nodes/.test(document.querySelector('.teach-explain')?.textContent ?? ''),
    );
    assert.match(await out.textContent(), /D1/);
    // The keyboard routes: a select of nodes and one of forbidden segments.
    await page.selectOption('.teach-node-pick', '6');
    assert.match(await explained(page, 'node:6'), /D7 \(10, 5\) sees \d+ nodes/);
    const options = await page.locator('.teach-forbidden-pick option').count();
    assert.ok(options > 10);
    await page.selectOption('.teach-forbidden-pick', '1,5');
    assert.match(await explained(page, 'segment:1,5'), /D2 \(5, 5\) – D6 \(12, 9\)/);
    await screenshot(page, 'teach-fixture-why');
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('paper vs exact: the vertical segment through the square is a disagreement', async () => {
    const { page, problems, context } = await open('vertical');
    await page.locator('#teach-compare > summary').click();
    const before = await inked(page, '#view');
    await page.locator('.teach-compare-toggle').check();
    await page.waitForSelector('.teach-disagree-count');
    assert.match(await page.locator('.teach-disagree-count').textContent(), /disagree on \d+ segment/);
    assert.match(
      await page.locator('.teach-disagree-list').textContent(),
      /D1 – D6: the paper allows it, but it crosses an obstacle/,
    );
    assert.match(
      await page.locator('.teach-paper-len').textContent(),
      /path 180\.00 px.*its step D1 → D6 cuts through obstacle O1/,
    );
    assert.match(await page.locator('.teach-exact-len').textContent(), /path \d+\.\d\d px/);
    await page.waitForTimeout(50);
    assert.ok((await inked(page, '#view')) > before);
    await screenshot(page, 'teach-fixture-compare');
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('explain views: the planner stages render from the plan', async () => {
    const { page, problems, context } = await open('figure9');
    await page.locator('#teach-explain > summary').click();
    for (const id of ['band', 'visibility', 'path']) {
      await stageShown(page, id);
      const fig = page.locator(`figure.teach-stage[data-stage="${id}"]`);
      assert.equal(await fig.getAttribute('data-rendered'), 'true', id);
      assert.ok((await fig.locator('.teach-formula').textContent()).length > 10);
      assert.ok((await inked(page, '.teach-stage-canvas')) > 200, id);
    }
    assert.match(await page.locator('figure.teach-stage').textContent(), /D1 → D7 → D13 → D12 → D14/);
    assert.deepEqual(problems, []);
    await context.close();
  });
});

describe('the panel on a fixture host: the engine’s own trace and reasons', () => {
  const site = useServerAndBrowser(() => serveFixture());

  test('Figure 9 stepped to the end on the engine’s own trace: D14 from D12 at 37.43; D6, D12 reverse', async () => {
    const { page, problems, context } = await openPage(
      site.browser,
      `${site.server.url}tests/browser/teach/fixture.html?scene=figure9`,
    );
    await page.waitForSelector('body[data-ready="true"]');
    await page.locator('#teach-step > summary').click();
    await page.selectOption('.teach-method', 'dijkstra');
    await traced(page, 'dijkstra');
    assert.match(await page.locator('.teach-stepper').textContent(), /Steps from the engine’s own search/);
    await stepToEnd(page);
    assert.deepEqual((await row(page, 14)).slice(2, 4), ['D12', '37.43']);
    assert.equal((await row(page, 14))[4], 'Dijkstra');
    await page.selectOption('.teach-method', 'modified');
    await traced(page, 'modified');
    assert.match(await page.locator('.teach-stepper').textContent(), /Steps from the engine’s own search/);
    await stepToEnd(page);
    assert.deepEqual((await row(page, 6)).slice(2), ['D7', '15.65', 'reverse']);
    assert.deepEqual((await row(page, 12)).slice(2), ['D13', '28.22', 'reverse']);
    assert.deepEqual((await row(page, 14)).slice(2, 4), ['D12', '37.43']);
    assert.match(await page.locator('.teach-narration').textContent(), /D1 → D7 → D13 → D12 → D14, length 37\.43/);
    // The reverse switches are in the trace, where the paper puts them (c7 < c6, c13 < c12).
    await page.getByRole('button', { name: 'Reset' }).click();
    const narrations = await page.evaluate(() => {
      const b = [...document.querySelectorAll('.teach-stepper button')].find((x) => x.textContent === 'Step');
      const out = [];
      while (b && !b.disabled) {
        b.click();
        out.push(document.querySelector('.teach-narration')?.textContent ?? '');
      }
      return out;
    });
    assert.ok(
      narrations.includes(
        'c7 came out smaller than c6: switch to reverse mode and re-evaluate the earlier nodes from the later ones.',
      ),
    );
    assert.ok(
      narrations.includes(
        'c13 came out smaller than c12: switch to reverse mode and re-evaluate the earlier nodes from the later ones.',
      ),
    );
    await screenshot(page, 'teach-fixture-real-step');
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('why forbidden and paper vs exact on the engine’s answers', async () => {
    const { page, problems, context } = await openPage(
      site.browser,
      `${site.server.url}tests/browser/teach/fixture.html?scene=figure9`,
    );
    await page.waitForSelector('body[data-ready="true"]');
    await page.locator('#teach-why > summary').click();
    await page.selectOption('.teach-forbidden-pick', '0,4');
    const text = await explained(page, 'segment:0,4');
    assert.match(text, /Forbidden: the straight line from D1 to D5 passes through obstacle O1/);
    assert.match(text, /runs through obstacle O1, so M\(1, 5\) = ∞/);
    // The engine's entering edge is O1's first, D2–D3, crossed at (4.55, 5.91).
    assert.match(text, /crosses the line of edge D2–D3 at \(4\.55, 5\.91\) into that edge’s half-plane/);
    assert.match(text, /Dt = \(5, 6\.50\) falls inside O1/);
    await page.selectOption('.teach-node-pick', '0');
    assert.match(await explained(page, 'node:0'), /D1 \(0, 0\) sees \d+ nodes in the graph/);
    await page.locator('#teach-compare > summary').click();
    await page.locator('.teach-compare-toggle').check();
    await page.waitForSelector('.teach-disagree-list');
    // D2–D4 and D5–D7 are vertical chords of O1: the paper's sampling misses both.
    const list = await page.locator('.teach-disagree-list').textContent();
    assert.match(list, /D2 – D4: the paper allows it, but it crosses an obstacle/);
    assert.match(list, /D5 – D7: the paper allows it, but it crosses an obstacle/);
    assert.match(await page.locator('.teach-exact-len').textContent(), /path 37\.43 px/);
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('the vision explain views render from a picture of the drawn Figure 9 map', async () => {
    const { page, problems, context } = await openPage(
      site.browser,
      `${site.server.url}tests/browser/teach/fixture.html?scene=figure9`,
    );
    await page.waitForSelector('body[data-ready="true"]');
    await page.locator('#teach-explain > summary').click();
    for (const id of ['gray', 'binary', 'edges', 'boundaries', 'curvature', 'turning']) {
      await page.selectOption('.teach-stage-pick', id);
      const fig = page.locator(`figure.teach-stage[data-stage="${id}"]`);
      assert.equal(await fig.getAttribute('data-rendered'), 'true', id);
      assert.match(await fig.textContent(), /drawn, not photographed/, id);
      assert.ok(await waitInked(page, '.teach-stage-canvas', 100), id);
    }
    await page.selectOption('.teach-stage-pick', 'binary');
    assert.ok((await inked(page, '.teach-histogram')) > 50, 'histogram drawn');
    assert.match(await page.locator('figure.teach-stage').textContent(), /Threshold t = \d+/);
    await page.selectOption('.teach-stage-pick', 'curvature');
    // O1 is a hexagon with no short side: six turning points on its boundary.
    assert.match(
      await page.locator('figure.teach-stage').textContent(),
      /Boundary 1: \d+ candidates above Tc, 6 turning points kept/,
    );
    await page.selectOption('.teach-boundary-pick', '1');
    assert.match(
      await page.locator('figure.teach-stage').textContent(),
      /Boundary 2: \d+ candidates above Tc, \d turning points kept/,
    );
    await page.selectOption('.teach-stage-pick', 'boundaries');
    assert.match(await page.locator('figure.teach-stage').textContent(), /2 objects, \d+ boundary points/);
    await screenshot(page, 'teach-fixture-vision');
    assert.deepEqual(problems, []);
    await context.close();
  });
});
