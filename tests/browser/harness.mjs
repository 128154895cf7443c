// Shared pieces of the browser tests: a static server over dist/ (optionally under a
// sub-path, as on a GitHub Pages project site) and headless Debian Chromium through
// playwright-core, failing on any page error or console error.
import { createServer } from 'node:http';
import { readFile, mkdir } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { before, after } from 'node:test';

export const ROOT = fileURLToPath(new URL('../../', import.meta.url));
export const DIST = join(ROOT, 'dist');
export const SHOTS = join(ROOT, 'target', 'screenshots');

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.webmanifest': 'application/manifest+json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
};

/** Serve dist/ on 127.0.0.1 at a free port, under `prefix` ('/' or '/a/b/'). */
export async function serveDist(prefix = '/') {
  const server = createServer(async (req, res) => {
    const url = new URL(req.url ?? '/', 'http://x');
    if (!url.pathname.startsWith(prefix)) {
      res.writeHead(404).end('not found');
      return;
    }
    let rel = decodeURIComponent(url.pathname.slice(prefix.length)) || 'index.html';
    if (rel.endsWith('/')) rel += 'index.html';
    const file = normalize(join(DIST, rel));
    if (!file.startsWith(DIST)) {
      res.writeHead(403).end();
      return;
    }
    try {
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
      res.end(body);
    } catch {
      res.writeHead(404).end('not found');
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', () => ok(undefined)));
  const address = server.address();
  const port = typeof address === 'object' && address ? address.port : 0;
  return { url: `http://127.0.0.1:${port}${prefix}`, close: () => new Promise((ok) => server.close(ok)) };
}

export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
    ],
  });
}

/** A new page that records page errors and console errors into `problems`. */
export async function openPage(browser, url, viewport = { width: 1280, height: 800 }) {
  const context = await browser.newContext({ viewport });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error' && !missingOptional(m)) problems.push(`console.error: ${m.text()}`);
  });
  await page.goto(url);
  return { page, context, problems };
}

export async function screenshot(page, name) {
  await mkdir(SHOTS, { recursive: true });
  const path = join(SHOTS, `${name}.png`);
  await page.screenshot({ path });
  return path;
}

// Modules the page loads only when the build has them (share links, teaching panel); a
// branch without them gets one 404 per module, which is not an error of the page.
const OPTIONAL = ['www/share.js', 'www/teach/index.js', 'www/teach.css'];

function missingOptional(m) {
  const url = m.location()?.url ?? '';
  return (
    /Failed to load resource/.test(m.text()) &&
    OPTIONAL.some((p) => url.endsWith(`/${p}`) && !existsSync(join(DIST, p)))
  );
}

/** Wait until the app has booted and drawn its first map. */
export async function waitReady(page) {
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', null, { timeout: 15000 });
}

/** Let `n` animation frames pass (edits are planned and drawn in the next frame). */
export async function frames(page, n = 2) {
  await page.evaluate(
    (k) =>
      new Promise((ok) => {
        const step = (i) => (i <= 0 ? ok(undefined) : requestAnimationFrame(() => step(i - 1)));
        step(k);
      }),
    n,
  );
}

/** A cheap fingerprint of the map canvas's pixels. */
export async function canvasHash(page, selector = '#view') {
  return page.evaluate((sel) => {
    const c = document.querySelector(sel);
    const g = c.getContext('2d');
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let h1 = 0x811c9dc5,
      h2 = 0;
    for (let i = 0; i < d.length; i += 1) {
      h1 = Math.imul(h1 ^ d[i], 16777619);
      h2 = (h2 + d[i] * (i % 251)) >>> 0;
    }
    return `${(h1 >>> 0).toString(16)}-${h2.toString(16)}`;
  }, selector);
}

/** Open the app (a new context at `viewport`) and wait until it is ready. @param {{browser: any, server: {url: string}}} site */
export async function openReady(site, viewport) {
  const o = await openPage(site.browser, site.server.url, viewport);
  await waitReady(o.page);
  return o;
}

/** Wait for the engine's answer to the last edit and its frames. */
export async function settled(page) {
  await page.evaluate(() => window.turnpath.settled());
  await frames(page, 2);
}

/** Open map files through the "Open map…" picker and wait for the map's plan. */
export async function chooseMap(page, files) {
  // The note is the open's last step; blank it first so that a second open waits for its
  // own note, not the previous map's (seen: the summary read before the new map's plan).
  await page.evaluate(() => {
    const note = document.querySelector('#example-note');
    if (note) note.textContent = '';
  });
  await page.locator('#open-map').setInputFiles(files);
  await page.waitForFunction(() => document.querySelector('#example-note')?.textContent?.startsWith('Map from'));
  await settled(page);
}

/** The summary sentence. */
export async function summaryText(page) {
  return (await page.locator('#summary').textContent()) ?? '';
}

/** Page coordinates of a world point on the map canvas. */
export async function screenOf(page, world) {
  return page.evaluate(([x, y]) => {
    const app = window.turnpath;
    const r = app.canvas.getBoundingClientRect();
    const [sx, sy] = app.view.toScreen(x, y);
    return [r.left + sx, r.top + sy];
  }, world);
}

/**
 * Start a server (dist/ at the root unless `start` says otherwise) and a browser before
 * the tests of the calling scope, and close both after them. The returned object's
 * `server` and `browser` are set once the hook has run.
 * @param {() => Promise<{url: string, close: () => Promise<unknown>}>} [start]
 */
export function useServerAndBrowser(start = () => serveDist('/')) {
  /** @type {{server: any, browser: any}} */
  const ctx = { server: undefined, browser: undefined };
  before(async () => {
    ctx.server = await start();
    ctx.browser = await launch();
  });
  after(async () => {
    await ctx.browser?.close();
    await ctx.server?.close();
  });
  return ctx;
}
