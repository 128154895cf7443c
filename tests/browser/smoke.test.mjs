// The foundation's smoke test: dist/ loads in headless Chromium, the default map's
// summary appears, nothing errors, and a screenshot is saved under target/.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useServerAndBrowser, openPage, screenshot } from './harness.mjs';

const site = useServerAndBrowser();

test('default map loads with a summary and no errors', async () => {
  const { page, problems, context } = await openPage(site.browser, site.server.url);
  const summary = page.locator('#summary');
  await summary.waitFor();
  await page.waitForFunction(() => /obstacles/.test(document.querySelector('#summary')?.textContent ?? ''));
  const text = await summary.textContent();
  assert.match(text ?? '', /\d+ obstacles/);
  assert.equal(await summary.getAttribute('role'), 'status');
  await screenshot(page, 'smoke-default');
  assert.deepEqual(problems, []);
  await context.close();
});
