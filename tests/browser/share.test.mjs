// Share links in the real page (dist/ in headless Chromium):
// - a map opened from a link, copied with the "Copy link" button and opened in a fresh page
//   gives the same #summary text (same obstacles, same path length);
// - a link pasted into the hash of an open tab loads (hashchange); a bad one alerts;
// - dist/ served under /some/sub/path/ loads and restores links;
// - every kind of bad link shows a role="alert" message, loads the default map (its #summary)
//   and leaves the page usable, with no page errors.
// Page elements relied on: #summary (role="status"; its text names "N obstacles"), an element
// with role="alert", and a button named "Copy link". The codec itself is tested in tests/link.rs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage } from './harness.mjs';

/** The paper's Table 2 star map (60 true vertices, 1024×768). */
const STARS = [
  [733, 41, 698, 149, 583, 150, 676, 218, 641, 328, 734, 260, 827, 327, 791, 218, 884, 150, 769, 150],
  [149, 54, 132, 84, 96, 85, 113, 114, 96, 146, 132, 146, 149, 176, 166, 146, 202, 146, 185, 117, 202, 85, 166, 84],
  [
    404, 158, 382, 196, 337, 197, 359, 235, 337, 274, 382, 275, 404, 314, 426, 276, 471, 275, 451, 239, 471, 199, 427,
    197,
  ],
  [245, 361, 203, 488, 65, 491, 176, 572, 134, 700, 244, 622, 355, 702, 315, 570, 424, 491, 287, 491],
  [
    758, 381, 706, 432, 631, 433, 631, 507, 579, 559, 631, 611, 631, 685, 706, 686, 757, 737, 809, 686, 884, 685, 884,
    611, 936, 559, 885, 508, 884, 433, 810, 433,
  ],
];
const STAR_SCENE = {
  version: 1,
  width: 1024,
  height: 768,
  start: [10.25, 10.5],
  goal: [1010, 750],
  obstacles: STARS.map((s) => Array.from({ length: s.length / 2 }, (_, i) => [s[2 * i], s[2 * i + 1]])),
  convexify: true,
  margin: 6.5,
};
const STAR_UI = { fromImage: true, layers: { labels: true, forbidden: true } };

let server;
let subServer;
let browser;
before(async () => {
  server = await serveDist('/');
  subServer = await serveDist('/some/sub/path/');
  browser = await launch();
});
after(async () => {
  await browser?.close();
  await server?.close();
  await subServer?.close();
});

/** Wait for the app to show a map and return its #summary text. */
async function summaryOf(page) {
  // Ready once the first map's plan (made in the worker) is drawn.
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  // The new map's own plan: until it lands the summary says "planning…" (never the last map's path).
  await page.waitForFunction(() =>
    /\d+ obstacles.* · (path|no path)/.test(document.querySelector('#summary')?.textContent ?? ''),
  );
  return (await page.locator('#summary').textContent())?.trim() ?? '';
}

/** The text of the page's role="alert" elements (they may be empty). */
async function alertText(page) {
  const texts = await page.locator('[role="alert"]').allTextContents();
  return texts.join(' ').trim();
}

/** A share link (`v1.…`) made by the page's own wasm module. */
async function makeLink(page, scene, ui) {
  return page.evaluate(
    async ([sceneJson, uiJson]) => {
      const wasm = await import(new URL('pkg/turnpath.js', document.baseURI).href);
      await wasm.default();
      return wasm.encode_link(sceneJson, uiJson);
    },
    [JSON.stringify(scene), JSON.stringify(ui)],
  );
}

/** Open `url` in a fresh context that may use the clipboard. */
async function fresh(url) {
  const opened = await openPage(browser, url);
  await opened.context.grantPermissions(['clipboard-read', 'clipboard-write'], {
    origin: new URL(url).origin,
  });
  return opened;
}

/** Click "Copy link" and return what landed on the clipboard. */
async function copyLinkOn(page) {
  await page.getByRole('button', { name: /copy link/i }).click();
  await page.waitForFunction(async () => {
    try {
      return (await navigator.clipboard.readText()).includes('#v1.');
    } catch {
      return false;
    }
  });
  return page.evaluate(() => navigator.clipboard.readText());
}

test('a copied link opened in a fresh page shows the same map and summary', async () => {
  const home = await fresh(server.url);
  const defaultSummary = await summaryOf(home.page);
  const code = await makeLink(home.page, STAR_SCENE, STAR_UI);
  assert.match(code, /^v1\.[A-Za-z0-9_-]+$/);
  assert.ok(code.length + 1 <= 500, `Table 2 star link is ${code.length + 1} characters`);
  await home.context.close();

  const first = await fresh(`${server.url}#${code}`);
  const summary = await summaryOf(first.page);
  assert.match(summary, /\b5 obstacles\b/);
  assert.notEqual(summary, defaultSummary);
  assert.equal(await alertText(first.page), '');
  const copied = await copyLinkOn(first.page);
  assert.ok(copied.startsWith(server.url), copied);
  // The page says the link carries the detected polygons, not the image.
  await first.page.waitForFunction(() => /polygons, not the image/.test(document.body.textContent ?? ''));
  assert.deepEqual(first.problems, []);
  await first.context.close();

  const second = await fresh(copied);
  assert.equal(await summaryOf(second.page), summary);
  assert.equal(await alertText(second.page), '');
  assert.deepEqual(second.problems, []);
  await second.context.close();
});

test('the hash follows edits without adding history entries', async () => {
  const code = await (async () => {
    const home = await fresh(server.url);
    await summaryOf(home.page);
    const c = await makeLink(home.page, STAR_SCENE, {});
    await home.context.close();
    return c;
  })();
  const { page, context, problems } = await fresh(`${server.url}#${code}`);
  await summaryOf(page);
  const historyLength = await page.evaluate(() => history.length);
  // Re-copying after load gives a hash that decodes to the same map (the app rewrote it).
  const copied = await copyLinkOn(page);
  assert.equal(await page.evaluate(() => location.href), copied);
  assert.equal(await page.evaluate(() => history.length), historyLength);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a link pasted into the address bar of an open tab loads it; a bad one alerts and keeps the map', async () => {
  const { page, context, problems } = await fresh(server.url);
  const defaultSummary = await summaryOf(page);
  const code = await makeLink(page, STAR_SCENE, {});
  // Editing the hash in place fires hashchange (no reload).
  await page.evaluate((c) => {
    location.hash = c;
  }, code);
  await page.waitForFunction(() => /\b5 obstacles\b/.test(document.querySelector('#summary')?.textContent ?? ''));
  const summary = await summaryOf(page);
  assert.notEqual(summary, defaultSummary);
  assert.equal(await alertText(page), '');
  await page.evaluate(() => {
    location.hash = '#hello-world';
  });
  await page.waitForFunction(() =>
    [...document.querySelectorAll('[role="alert"]')].some((e) => (e.textContent ?? '').trim() !== ''),
  );
  assert.match(await alertText(page), /share link cannot be opened/);
  assert.equal(await summaryOf(page), summary, 'the star map stays');
  assert.deepEqual(problems, []);
  await context.close();
});

test('dist/ served under /some/sub/path/ loads and restores a link', async () => {
  assert.ok(subServer.url.endsWith('/some/sub/path/'));
  const home = await fresh(subServer.url);
  const defaultSummary = await summaryOf(home.page);
  assert.match(defaultSummary, /\d+ obstacles/);
  const code = await makeLink(home.page, STAR_SCENE, {});
  assert.deepEqual(home.problems, []);
  await home.context.close();

  const opened = await fresh(`${subServer.url}#${code}`);
  assert.match(await summaryOf(opened.page), /\b5 obstacles\b/);
  const copied = await copyLinkOn(opened.page);
  assert.ok(copied.startsWith(subServer.url), `link keeps the sub-path: ${copied}`);
  assert.deepEqual(opened.problems, []);
  await opened.context.close();
});

test('every kind of bad link gives an alert, the default map and a usable page', async () => {
  const home = await fresh(server.url);
  const defaultSummary = await summaryOf(home.page);
  const good = await makeLink(home.page, STAR_SCENE, {});
  await home.context.close();

  const kinds = {
    truncated: `#${good.slice(0, Math.floor(good.length / 2))}`,
    'cut by one character': `#${good.slice(0, -1)}`,
    garbage: '#hello-world',
    'garbage payload': '#v1.!!!notbase64!!!',
    'wrong version': `#v0.${good.slice(3)}`,
    'future version': `#v4.${good.slice(3)}`,
    'over 100 KB': `#v1.${'A'.repeat(100_001)}`,
    'invalid percent-encoding': '#v1.%zz%4',
    'invalid unicode': '#v1.%FF%FE%FD',
    'non-ASCII text': '#v1.é€✓',
  };
  for (const [kind, hash] of Object.entries(kinds)) {
    const { page, context, problems } = await fresh(`${server.url}${hash}`);
    const summary = await summaryOf(page);
    assert.equal(summary, defaultSummary, `${kind}: the default map is loaded`);
    await page.waitForFunction(() =>
      [...document.querySelectorAll('[role="alert"]')].some((e) => (e.textContent ?? '').trim() !== ''),
    );
    const message = await alertText(page);
    assert.match(message, /share link cannot be opened/, `${kind}: ${message}`);
    // Nothing from the hash became markup.
    assert.equal(await page.locator('[role="alert"] *').count(), 0, `${kind}: alert is plain text`);
    // Still usable: the default map can be shared.
    const copied = await copyLinkOn(page);
    assert.match(copied, /#v[12]\.[A-Za-z0-9_-]+$/, `${kind}: copy link works`);
    assert.deepEqual(problems, [], `${kind}: no page errors`);
    await context.close();
  }
});

test('markup in the hash is never inserted as HTML', async () => {
  const hash = `#${encodeURIComponent('<img src=x onerror="window.__pwned=1"><b>bold</b>')}`;
  const { page, context, problems } = await fresh(`${server.url}${hash}`);
  await summaryOf(page);
  await page.waitForFunction(() =>
    [...document.querySelectorAll('[role="alert"]')].some((e) => (e.textContent ?? '').trim() !== ''),
  );
  assert.equal(await page.evaluate(() => /** @type {any} */ (window).__pwned), undefined);
  assert.equal(await page.locator('b').count(), 0);
  assert.equal(await page.locator('img[src="x"]').count(), 0);
  assert.deepEqual(problems, []);
  await context.close();
});

// ---- www/share.js on its own (a stub codec; no app or wasm needed) --------------------------

const STUB_ORIGIN = 'http://127.0.0.1:9';
const STUB_PAGE = `<!doctype html><meta charset="utf-8"><title>share.js</title>
<script type="module">
import * as share from './www/share.js';
window.share = share;
window.alerts = [];
window.encodes = 0;
window.api = {
  decodeLink(hash) {
    if (hash.startsWith('#v1.')) return JSON.stringify({ scene: JSON.parse(atob(hash.slice(4))), ui: {} });
    if (hash === '#notjson') return 'oops';
    throw new Error('this share link cannot be opened: stub says no');
  },
  encodeLink(sceneJson, uiJson) {
    window.encodes += 1;
    if (JSON.parse(sceneJson).tooBig) throw new Error('too many obstacles');
    return 'v1.' + btoa(sceneJson).replace(/=+$/, '');
  },
  alert(message) { window.alerts.push(message); },
};
window.ready = true;
</script>`;

/** A page at STUB_ORIGIN serving www/share.js and the stub page (via request routing). */
async function stubPage(hash = '') {
  const { readFile } = await import('node:fs/promises');
  const source = await readFile(new URL('../../www/share.js', import.meta.url), 'utf8');
  const context = await browser.newContext();
  const problems = [];
  await context.route(`${STUB_ORIGIN}/**`, (route) => {
    const path = new URL(route.request().url()).pathname;
    if (path.endsWith('/www/share.js')) {
      return route.fulfill({ contentType: 'text/javascript', body: source });
    }
    return route.fulfill({ contentType: 'text/html', body: STUB_PAGE });
  });
  const page = await context.newPage();
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  await page.goto(`${STUB_ORIGIN}/app/${hash}`);
  await page.waitForFunction(() => /** @type {any} */ (window).ready === true);
  return { page, context, problems };
}

test('share.js: readHash reads a good hash and alerts (never throws) on a bad one', async () => {
  const good = `#v1.${Buffer.from(JSON.stringify({ width: 5 }))
    .toString('base64')
    .replace(/=+$/, '')}`;
  const cases = [
    ['', null, 0],
    [good, { scene: { width: 5 }, ui: {} }, 0],
    ['#garbage', null, 1],
    ['#notjson', null, 1],
  ];
  for (const [hash, expected, alerts] of cases) {
    const { page, context, problems } = await stubPage(hash);
    const result = await page.evaluate(async () => {
      const w = /** @type {any} */ (window);
      const map = w.share.readHash(w.api);
      const sync = w.alerts.length;
      await Promise.resolve();
      return { map, sync, alerts: w.alerts };
    });
    assert.equal(result.sync, 0, 'the alert comes after the caller loaded its default map');
    assert.deepEqual(result.map, expected, hash);
    assert.equal(result.alerts.length, alerts, hash);
    if (alerts) assert.match(result.alerts[0], /cannot be opened/);
    // An alert that throws is survived too.
    const survived = await page.evaluate(() => {
      const w = /** @type {any} */ (window);
      return w.share.readHash({
        decodeLink: () => {
          throw 42;
        },
        encodeLink: () => '',
        alert: () => {
          throw new Error('x');
        },
      });
    });
    assert.equal(survived, null);
    assert.deepEqual(problems, []);
    await context.close();
  }
});

test('share.js: followEdits debounces into one replaceState and clears an unsharable map', async () => {
  const { page, context, problems } = await stubPage();
  const result = await page.evaluate(async () => {
    const w = /** @type {any} */ (window);
    const state = { scene: { width: 1 }, ui: {} };
    const before = history.length;
    const follower = w.share.followEdits(state, w.api);
    for (let i = 2; i <= 30; i++) {
      state.scene = { width: i };
      follower.schedule();
      await new Promise((ok) => setTimeout(ok, 10));
    }
    const during = location.hash;
    await new Promise((ok) => setTimeout(ok, w.share.HASH_DEBOUNCE_MS + 100));
    const after = location.hash;
    const encodes = w.encodes;
    state.scene = { tooBig: true };
    follower.flush();
    const cleared = location.href;
    follower.stop();
    return { before, length: history.length, during, after, encodes, cleared };
  });
  assert.equal(result.during, '', 'nothing written while dragging');
  assert.equal(
    result.after,
    `#v1.${Buffer.from(JSON.stringify({ width: 30 }))
      .toString('base64')
      .replace(/=+$/, '')}`,
  );
  assert.equal(result.encodes, 1, 'one encode per pause');
  assert.equal(result.length, result.before, 'no history entries added');
  assert.equal(result.cleared, `${STUB_ORIGIN}/app/`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('share.js: copyLink copies the URL, says when the image is not included, falls back to a field', async () => {
  const { page, context, problems } = await stubPage();
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: STUB_ORIGIN });
  const result = await page.evaluate(async () => {
    const w = /** @type {any} */ (window);
    const fromImage = await w.share.copyLink({ scene: { width: 7 }, ui: { fromImage: true } }, w.api);
    const clipboard = await navigator.clipboard.readText();
    const drawn = await w.share.copyLink({ scene: { width: 8 }, ui: '{"fromImage":false}' }, w.api);
    const tooBig = await w.share.copyLink({ scene: { tooBig: true }, ui: {} }, w.api);
    return { fromImage, clipboard, drawn, tooBig, href: location.href };
  });
  assert.equal(result.fromImage.url, result.clipboard);
  assert.ok(result.fromImage.url.startsWith(`${STUB_ORIGIN}/app/#v1.`));
  assert.ok(result.fromImage.copied);
  assert.match(result.fromImage.message, /detected polygons, not the image/);
  assert.doesNotMatch(result.drawn.message, /image/);
  assert.equal(result.href, result.drawn.url, 'the address bar shows the copied link');
  assert.equal(result.tooBig.url, null);
  assert.match(result.tooBig.message, /cannot be shared.*too many obstacles/);
  assert.deepEqual(problems, []);
  await context.close();

  // Without clipboard permission the link is selected in the given field instead.
  const denied = await stubPage();
  const fallback = await denied.page.evaluate(async () => {
    const w = /** @type {any} */ (window);
    Object.defineProperty(navigator, 'clipboard', { value: { writeText: () => Promise.reject(new Error('denied')) } });
    const field = document.createElement('input');
    document.body.append(field);
    const r = await w.share.copyLink({ scene: { width: 9 }, ui: {} }, w.api, field);
    return { r, value: field.value, selected: field.selectionEnd - field.selectionStart };
  });
  assert.equal(fallback.value, fallback.r.url);
  assert.equal(fallback.selected, fallback.r.url.length);
  assert.equal(fallback.r.copied, false);
  assert.match(fallback.r.message, /Ctrl\+C/);
  assert.deepEqual(denied.problems, []);
  await denied.context.close();
});

test("share.js: the app's calling style (engine wrapper, followEdits(state) per edit; the UI goes to the codec as is)", async () => {
  const { page, context, problems } = await stubPage('#garbage');
  const result = await page.evaluate(async () => {
    const w = /** @type {any} */ (window);
    const seen = [];
    const engine = {
      decodeLink: (/** @type {string} */ h) => w.api.decodeLink(h),
      encodeLink: (/** @type {string} */ s, /** @type {string} */ u) => {
        seen.push(JSON.parse(u));
        return w.api.encodeLink(s, u);
      },
    };
    const messages = [];
    const restored = w.share.readHash(engine, (/** @type {string} */ m) => messages.push(m));
    const ui = {
      layers: { turningPoints: false, path: true, labels: true },
      detect: { k: 5, threshold: 'otsu' },
      fromImage: true,
    };
    // The default map loads and is edited: the app calls followEdits(state) each time.
    for (let i = 0; i < 5; i++) w.share.followEdits({ scene: { width: i }, ui });
    const first = location.hash;
    await new Promise((ok) => setTimeout(ok, w.share.HASH_DEBOUNCE_MS + 100));
    const copy = await w.share.copyLink({ scene: { width: 4 }, ui });
    return { restored, messages, first, last: location.hash, seen, copy };
  });
  assert.equal(result.restored, null);
  assert.equal(result.messages.length, 1);
  assert.match(result.messages[0], /^this share link cannot be opened: .*default map is loaded instead\.$/);
  assert.equal(
    result.first,
    `#v1.${Buffer.from(JSON.stringify({ width: 0 }))
      .toString('base64')
      .replace(/=+$/, '')}`,
    'the bad hash is replaced at once by the default map',
  );
  assert.equal(
    result.last,
    `#v1.${Buffer.from(JSON.stringify({ width: 4 }))
      .toString('base64')
      .replace(/=+$/, '')}`,
  );
  assert.deepEqual(result.seen.at(-1), {
    layers: { turningPoints: false, path: true, labels: true },
    detect: { k: 5, threshold: 'otsu' },
    fromImage: true,
  });
  assert.match(result.copy.message, /not the image/);
  assert.deepEqual(problems, []);
  await context.close();
});
