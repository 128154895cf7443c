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

/** The texts of the map as exported (the app's own drawing, recorded as SVG). */
export async function mapTexts(page) {
  return page.evaluate(async () => {
    const { sceneSVG } = await import('./www/export.js');
    const { exportState } = await import('./www/io.js');
    const app = window.turnpath;
    const { svg } = sceneSVG(app.view, exportState(app));
    app.redraw();
    return [...new DOMParser().parseFromString(svg, 'image/svg+xml').querySelectorAll('text')].map(
      (t) => t.textContent,
    );
  });
}
