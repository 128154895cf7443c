// @ts-check
// Share links: the URL hash is the map (`#v1.…`, made and read by the Rust codec through
// the wasm functions `encode_link` / `decode_link`). Nothing read from the hash is ever
// inserted as HTML: the decoded map goes back to the app as data, and messages are handed
// to the app, which shows them as text.

/**
 * @typedef {import('./types.js').SharedMap} SharedMap
 *   The scene (Scene::from_json form) and the UI state (ViewSettings::from_json form), as
 *   objects or as JSON text.
 * @typedef {{
 *   decodeLink: (hash: string) => string,
 *   encodeLink: (sceneJson: string, uiJson: string) => string,
 *   checkCounts?: (scene: import('./types.js').Scene) => void,
 *   alert?: (message: string) => void,
 * }} ShareApi
 *   The codec: engine.js's EngineApi methods (the Rust codec through wasm; `checkCounts`
 *   throws the encoder's message for a map over the link's counts, before any JSON is
 *   written), and where messages go. Where none is given, the last one handed over is used.
 * @typedef {{ schedule: () => void, flush: () => void, push: () => void, stop: () => void }} Follower
 * @typedef {import('./types.gen.js').SharedMap} DecodedMap
 */

/** Wait this long after the last edit before rewriting the URL (one write per drag). */
export const HASH_DEBOUNCE_MS = 250;
/** Hashes longer than this are refused before they reach the decoder (it refuses 100 KB). */
const MAX_HASH_CHARS = 300_000;
/** How the codec's messages start (Error::BadLink's Display in Rust). */
const LINK_ERROR_PREFIX = 'this share link cannot be opened: ';

/** @type {ShareApi | null} */
let rememberedApi = null;

/** @param {ShareApi | null | undefined} api */
function codecOf(api) {
  const a = api ?? rememberedApi;
  if (a) rememberedApi = a;
  return a;
}

/** @param {unknown} e */
function messageOf(e) {
  if (e instanceof Error && e.message) return e.message;
  return String(e);
}

/** @param {string} text */
function safeParse(text) {
  try {
    return JSON.parse(text);
  } catch {
    return null;
  }
}

/** @param {unknown} value */
function asJson(value) {
  return typeof value === 'string' ? value : JSON.stringify(value);
}

/**
 * The map in the current URL's hash, or null when there is none or it cannot be read; then
 * the alert gets a message a person understands, and the app loads its default map. The
 * message is delivered in a microtask, after the caller has synchronously loaded its default
 * map (which may clear older messages). Never throws.
 * @param {ShareApi} api the codec; its `alert`, else `alertFn`, shows the message
 * @param {(message: string) => void} [alertFn]
 * @param {string} [instead] what happens to the map when the link is bad
 * @returns {DecodedMap | null}
 */
export function readHash(api, alertFn, instead = 'The default map is loaded instead.') {
  const codec = codecOf(api);
  let hash = '';
  try {
    hash = location.hash;
  } catch {
    return null;
  }
  if (hash === '' || hash === '#') return null;
  try {
    if (hash.length > MAX_HASH_CHARS) {
      throw new Error(
        `${LINK_ERROR_PREFIX}it is ${Math.ceil(hash.length / 1000)} KB long; links longer than 100 KB are refused`,
      );
    }
    if (!codec) throw new Error(`${LINK_ERROR_PREFIX}this build has no link decoder`);
    const parsed = safeParse(codec.decodeLink(hash));
    if (!parsed || typeof parsed !== 'object' || !('scene' in parsed) || !('ui' in parsed)) {
      throw new Error(`${LINK_ERROR_PREFIX}it decoded to something that is not a map`);
    }
    return { scene: parsed.scene, ui: parsed.ui ?? {} };
  } catch (e) {
    let message = messageOf(e);
    if (!message.startsWith(LINK_ERROR_PREFIX)) message = `${LINK_ERROR_PREFIX}${message}`;
    const show = api && typeof api.alert === 'function' ? api.alert.bind(api) : alertFn;
    queueMicrotask(() => {
      try {
        show?.(`${message}. ${instead}`);
      } catch {
        // The app's alert failing must not stop it from loading the default map.
      }
    });
    return null;
  }
}

/**
 * The share code (`v1.…`) for a map, or an Error saying why there is none.
 * @param {SharedMap} state
 * @param {ShareApi | null | undefined} api
 * @returns {string | Error}
 */
function codeFor(state, api) {
  try {
    const codec = codecOf(api);
    if (!codec) throw new Error('this build has no link encoder');
    // A big map over the counts: refused without writing its JSON (megabytes, twice).
    if (state.scene && typeof state.scene === 'object') codec.checkCounts?.(state.scene);
    return codec.encodeLink(asJson(state.scene), asJson(state.ui ?? {}));
  } catch (e) {
    return e instanceof Error ? e : new Error(messageOf(e));
  }
}

/** The page's URL without the hash (keeps any sub-path and query). */
function baseUrl() {
  return location.href.replace(/#.*$/s, '');
}

/** The one follower of this page, with the state and codec of the latest call. */
let follower = /** @type {Follower | null} */ (null);
let followedState = /** @type {SharedMap | null} */ (null);
let followedApi = /** @type {ShareApi | null} */ (null);

/**
 * The address this module last wrote or read: when the address bar holds another, it was
 * changed from outside (a pasted link whose hashchange has not run yet) and a waiting
 * write must not overwrite it. @type {string|null}
 */
let ownHref = null;

/**
 * Keep the URL hash equal to the current map. Call it after every edit (drag, parameter,
 * layer toggle) with the current state, or once and then `schedule()` on the returned
 * follower: the hash is rewritten with `history.replaceState` once the edits pause for
 * {@link HASH_DEBOUNCE_MS}, so a drag adds no history entries; `push()` writes the map at
 * once as a new history entry (a whole new map: Back returns to the one before). If `state` is an EventTarget,
 * its `change` events schedule too. A map the link cannot carry (over the limits) clears the
 * hash rather than leave a stale one. A hash present at the first call (a good link, or a
 * bad one the default map replaced) is rewritten at once.
 * @param {SharedMap} state read again on every write, so the app may mutate it
 * @param {ShareApi} [api] the codec (see ShareApi for what is used without one)
 * @returns {Follower}
 */
export function followEdits(state, api) {
  followedState = state;
  if (api) followedApi = api;
  if (follower) {
    follower.schedule();
    return follower;
  }
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let timer;
  let stopped = false;

  const write = (push = false, force = false) => {
    timer = undefined;
    if (stopped || !followedState) return;
    if (!force && ownHref !== null && location.href !== ownHref) return; // see ownHref
    const code = codeFor(followedState, followedApi);
    const next = typeof code === 'string' ? `${baseUrl()}#${code}` : baseUrl();
    if (next !== location.href) {
      try {
        if (push) history.pushState(null, '', next);
        else history.replaceState(history.state, '', next);
      } catch {
        // Some hosts (file://, sandboxed frames) refuse; the copy button still works.
      }
    }
    ownHref = location.href;
  };
  const schedule = () => {
    if (stopped) return;
    if (timer !== undefined) clearTimeout(timer);
    timer = setTimeout(write, HASH_DEBOUNCE_MS);
  };
  const flush = () => {
    if (timer !== undefined) clearTimeout(timer);
    write(false, true);
  };
  const push = () => {
    if (stopped) return;
    // A drag's write still waiting belongs to the map before: it goes into that entry first.
    if (timer !== undefined) {
      clearTimeout(timer);
      timer = undefined;
    }
    // Written after the caller's load has finished (the app loads, then calls push).
    queueMicrotask(() => write(true, true));
  };
  const onHidden = () => {
    if (document.visibilityState === 'hidden' && timer !== undefined) flush();
  };
  const onPageHide = () => {
    if (timer !== undefined) flush();
  };
  const target = /** @type {EventTarget | null} */ (
    state && typeof (/** @type {Partial<EventTarget>} */ (state).addEventListener) === 'function'
      ? /** @type {EventTarget} */ (/** @type {unknown} */ (state))
      : null
  );
  target?.addEventListener('change', schedule);
  document.addEventListener('visibilitychange', onHidden);
  window.addEventListener('pagehide', onPageHide);
  const stop = () => {
    stopped = true;
    if (timer !== undefined) clearTimeout(timer);
    target?.removeEventListener('change', schedule);
    document.removeEventListener('visibilitychange', onHidden);
    window.removeEventListener('pagehide', onPageHide);
    follower = null;
    followedState = null;
    followedApi = null;
  };
  follower = { schedule, flush, push, stop };
  ownHref = location.href;
  if (location.hash !== '' && location.hash !== '#') flush();
  else schedule();
  return follower;
}

/**
 * Copy a link to the current map. Uses the async clipboard; where that is refused, the link
 * is put into `field` (or a temporary read-only text field) and selected for Ctrl+C. Also
 * puts the link in the address bar. Resolves to the URL (null when the map cannot be
 * shared) and a message for the app to show as text; never rejects. A map detected from an
 * image says that the link carries the detected polygons, not the image.
 * @param {SharedMap} state
 * @param {ShareApi} [api] the codec (see ShareApi for what is used without one)
 * @param {HTMLInputElement | HTMLTextAreaElement} [field]
 * @returns {Promise<{ url: string | null, message: string, copied: boolean }>}
 */
export async function copyLink(state, api, field) {
  const code = codeFor(state, api ?? followedApi);
  if (typeof code !== 'string') {
    return { url: null, message: `This map cannot be shared as a link: ${code.message}`, copied: false };
  }
  const url = `${baseUrl()}#${code}`;
  try {
    if (url !== location.href) history.replaceState(history.state, '', url);
    ownHref = location.href;
  } catch {
    // Ignored: the copied text is what matters.
  }
  const ui = typeof state.ui === 'string' ? safeParse(state.ui) : state.ui;
  const note =
    ui && typeof ui === 'object' && /** @type {{fromImage?: boolean}} */ (ui).fromImage
      ? ' It carries the detected polygons, not the image: whoever opens it sees the obstacles without the picture.'
      : '';
  let copied = false;
  try {
    if (navigator.clipboard && window.isSecureContext) {
      await navigator.clipboard.writeText(url);
      copied = true;
    }
  } catch {
    copied = false;
  }
  if (copied || selectInField(url, field)) {
    return { url, message: `Link copied (${url.length} characters).${note}`, copied: true };
  }
  return { url, message: `Press Ctrl+C (⌘C) to copy the selected link.${note}`, copied: false };
}

/**
 * Put `url` in a text field and select it; with no field given, a temporary one is used
 * and `document.execCommand('copy')` tried (browsers without the async clipboard).
 * @param {string} url
 * @param {HTMLInputElement | HTMLTextAreaElement} [field]
 * @returns {boolean} whether the text was copied (only ever with the temporary field)
 */
function selectInField(url, field) {
  try {
    if (field) {
      field.value = url;
      field.hidden = false;
      field.focus();
      field.select();
      return false;
    }
    const temp = document.createElement('textarea');
    temp.value = url;
    temp.readOnly = true;
    temp.setAttribute('aria-hidden', 'true');
    temp.style.position = 'fixed';
    temp.style.opacity = '0';
    document.body.append(temp);
    temp.select();
    const copied = document.execCommand('copy');
    temp.remove();
    return copied;
  } catch {
    // Nothing more to try; the message tells the user what to do.
    return false;
  }
}

/**
 * Call `onMap` when the user edits or pastes a different link into the address bar, or
 * goes Back or Forward to another map (our own pushState / replaceState writes fire no
 * hashchange). A bad link alerts as in {@link readHash}, the map stays, and the address bar
 * shows the map again.
 * @param {ShareApi} api
 * @param {(map: DecodedMap) => void} onMap
 * @param {(message: string) => void} [alertFn]
 * @returns {() => void} stops watching
 */
export function watchHash(api, onMap, alertFn) {
  const onChange = () => {
    ownHref = location.href; // the pasted address is read now: writes may follow it
    if (location.hash === '' || location.hash === '#') return;
    const map = readHash(api, alertFn, 'Your map stays.');
    if (map) onMap(map);
    else follower?.flush();
  };
  window.addEventListener('hashchange', onChange);
  return () => window.removeEventListener('hashchange', onChange);
}
