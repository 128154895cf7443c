// The app with its teaching panel mounted and the Learn card open (teach and present tests).
import { openPage } from '../harness.mjs';

/** @param {{browser: any, server: {url: string}}} site */
export async function openTeachApp(site, viewport) {
  const o = await openPage(site.browser, site.server.url, viewport);
  await o.page.waitForFunction(
    () => document.documentElement.dataset.ready === 'true' && !!document.querySelector('.teach'),
    null,
    { timeout: 20000 },
  );
  await o.page.locator('#teach > summary').click();
  return o;
}
