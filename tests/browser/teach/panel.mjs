// What the teaching panel's browser tests read and wait for (teach.test.mjs on a fixture
// host, teach-app.test.mjs in the app): the label table, the worker's answers, the stage
// views, the step-through's end and how much a canvas has drawn.

/** Text of a label-table row: [node, (x, y), source, cost, mode]. */
export async function row(page, n) {
  return page
    .locator(`.teach-labels tr[data-node="${n}"]`)
    .evaluate((tr) => [...tr.children].map((c) => c.textContent));
}

/** Wait for the step-through's trace from the worker (`method`: with that search). */
export async function traced(page, method = '') {
  await page.waitForSelector(method ? `.teach-stepper[data-trace="${method}"]` : '.teach-stepper[data-trace]', {
    timeout: 60000,
  });
}

/** Wait for the worker's answer about `key` ('segment:a,b' or 'node:n', 0-based) in the why-forbidden section. */
export async function explained(page, key) {
  await page.waitForSelector(`.teach-explain[data-shown="${key}"]`, { timeout: 60000 });
  return page.locator('.teach-explain').textContent();
}

/** Pick stage view `id` and wait until it has drawn (a plan view waits for the worker's lesson). */
export async function stageShown(page, id) {
  await page.selectOption('.teach-stage-pick', id);
  await page.waitForSelector(`figure.teach-stage[data-stage="${id}"][data-rendered="true"]`, { timeout: 60000 });
}

/** Press Step until it is disabled (the trace's end); returns the number of steps. */
export async function stepToEnd(page) {
  await traced(page);
  return page.evaluate(() => {
    const b = [...document.querySelectorAll('.teach-stepper button')].find((x) => x.textContent === 'Step');
    let n = 0;
    while (b && !b.disabled && n < 100000) {
      b.click();
      n++;
    }
    return n;
  });
}

/** Count non-white pixels of a canvas. */
export async function inked(page, selector) {
  return page.locator(selector).evaluate((c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 250 || d[i + 1] < 250 || d[i + 2] < 250) n++;
    return n;
  });
}

/** Wait until a canvas has more than `min` non-white pixels (animations draw over frames). */
export async function waitInked(page, selector, min) {
  await page.waitForFunction(
    ([sel, m]) => {
      const c = document.querySelector(sel);
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] < 250 || d[i + 1] < 250 || d[i + 2] < 250) n++;
      return n > m;
    },
    [selector, min],
    { timeout: 5000 },
  );
  return true;
}
