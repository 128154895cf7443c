// @ts-check
// Share links: the URL hash is the map (`#v1.…`, made and read by the Rust codec through
// the wasm functions `encode_link` / `decode_link`). Nothing read from the hash is ever
// inserted as HTML: the decoded map goes back to the app as data, and messages are shown
// by the app as text.

/**
 * @typedef {{ scene: unknown, ui: unknown }} SharedMap
 *   The scene JSON (Scene::from_json form) and the UI JSON (ViewSettings::from_json form),
 *   as objects or as JSON text.
 * @typedef {{ decode_link: (hash: string) => string, alert: (message: string) => void }} ReadApi
 * @typedef {{ encode_link: (sceneJson: string, uiJson: string) => string }} WriteApi
 * @typedef {{ schedule: () => void, flush: () => void, stop: () => void }} Follower
 */

/** Wait this long after the last edit before rewriting the URL (one write per drag). */
export const HASH_DEBOUNCE_MS = 250;
/** Hashes longer than this are refused before they reach the decoder (it refuses 100 KB). */
const MAX_HASH_CHARS = 300_000;
/** How the codec's messages start (Error::BadLink's Display in Rust). */
const LINK_ERROR_PREFIX = 'this share link cannot be opened: ';

/** @param {unknown} e */
function messageOf(e) {
  if (e instanceof Error && e.message) return e.message;
  return String(e);
}

/** @param {unknown} value */
function asJson(value) {
  return typeof value === 'string' ? value : JSON.stringify(value);
}

/**
 * The map in the current URL's hash, or null when there is none or it cannot be read; in
 * that case `api.alert` gets a message a person understands, and the app loads its default
 * map. Never throws.
 * @param {ReadApi} api
 * @returns {{ scene: any, ui: any } | null}
 */
export function readHash(api) {
  let hash = '';
  try {
    hash = location.hash;
  } catch {
    return null;
  }
  if (hash === '' || hash === '#') return null;
  try {
    if (hash.length > MAX_HASH_CHARS) {
      throw new Error(`${LINK_ERROR_PREFIX}it is ${Math.ceil(hash.length / 1000)} KB long; links longer than 100 KB are refused`);
    }
    const decoded = api.decode_link(hash);
    const parsed = safeParse(decoded);
    if (!parsed || typeof parsed !== 'object' || !('scene' in parsed) || !('ui' in parsed)) {
      throw new Error(`${LINK_ERROR_PREFIX}it decoded to something that is not a map`);
    }
    return { scene: parsed.scene, ui: parsed.ui };
  } catch (e) {
    let message = messageOf(e);
    if (!message.startsWith(LINK_ERROR_PREFIX)) message = `${LINK_ERROR_PREFIX}${message}`;
    try {
      api.alert(`${message}. The default map is loaded instead.`);
    } catch {
      // The app's alert failing must not stop it from loading the default map.
    }
    return null;
  }
}

/**
 * The share code (`v1.…`) for the current map, or an Error saying why there is none.
 * @param {SharedMap} state
 * @param {WriteApi} api
 * @returns {string | Error}
 */
function codeFor(state, api) {
  try {
    return api.encode_link(asJson(state.scene), asJson(state.ui ?? {}));
  } catch (e) {
    return e instanceof Error ? e : new Error(messageOf(e));
  }
}

/** The page's URL without the hash (keeps any sub-path and query). */
function baseUrl() {
  return location.href.replace(/#.*$/s, '');
}

/**
 * Keep the URL hash equal to the current map. Call `schedule()` after every edit (drag,
 * parameter, layer toggle): the hash is rewritten with `history.replaceState` once the
 * edits pause for {@link HASH_DEBOUNCE_MS}, so a drag adds no history entries. If `state`
 * is an EventTarget, its `change` events schedule too. A map the link cannot carry (over
 * the limits) clears the hash rather than leave a stale one. A hash present at start
 * (a good link, or a bad one now replaced by the default map) is rewritten at once.
 * @param {SharedMap} state read again on every write, so the app may mutate it
 * @param {WriteApi} api
 * @returns {Follower}
 */
export function followEdits(state, api) {
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let timer;
  let stopped = false;

  const write = () => {
    timer = undefined;
    if (stopped) return;
    const code = codeFor(state, api);
    const next = typeof code === 'string' ? `${baseUrl()}#${code}` : baseUrl();
    if (next !== location.href) {
      try {
        history.replaceState(history.state, '', next);
      } catch {
        // Some hosts (file://, sandboxed frames) refuse; the link button still works.
      }
    }
  };
  const schedule = () => {
    if (stopped) return;
    if (timer !== undefined) clearTimeout(timer);
    timer = setTimeout(write, HASH_DEBOUNCE_MS);
  };
  const flush = () => {
    if (timer !== undefined) clearTimeout(timer);
    write();
  };
  const onHidden = () => {
    if (document.visibilityState === 'hidden' && timer !== undefined) flush();
  };
  const target = /** @type {EventTarget | null} */ (
    state && typeof (/** @type {any} */ (state).addEventListener) === 'function' ? state : null
  );
  target?.addEventListener('change', schedule);
  document.addEventListener('visibilitychange', onHidden);
  window.addEventListener('pagehide', flush);
  const stop = () => {
    stopped = true;
    if (timer !== undefined) clearTimeout(timer);
    target?.removeEventListener('change', schedule);
    document.removeEventListener('visibilitychange', onHidden);
    window.removeEventListener('pagehide', flush);
  };
  if (location.hash !== '' && location.hash !== '#') flush();
  return { schedule, flush, stop };
}

/**
 * Copy a link to the current map. Uses the async clipboard; where that is refused, the link
 * is put into `field` (or a temporary read-only text field) and selected for Ctrl+C.
 * Resolves to the URL (null when the map cannot be shared) and a message for the app to
 * show as text; never rejects. A map detected from an image says that the link carries the
 * detected polygons, not the image.
 * @param {SharedMap} state
 * @param {WriteApi} api
 * @param {HTMLInputElement | HTMLTextAreaElement} [field]
 * @returns {Promise<{ url: string | null, message: string, copied: boolean }>}
 */
export async function copyLink(state, api, field) {
  const code = codeFor(state, api);
  if (typeof code !== 'string') {
    return { url: null, message: `This map cannot be shared as a link: ${code.message}`, copied: false };
  }
  const url = `${baseUrl()}#${code}`;
  try {
    if (url !== location.href) history.replaceState(history.state, '', url);
  } catch {
    // Ignored: the copied text is what matters.
  }
  const ui = /** @type {any} */ (typeof state.ui === 'string' ? safeParse(state.ui) : state.ui);
  const note = ui && ui.fromImage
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
  if (copied) {
    return { url, message: `Link copied (${url.length} characters).${note}`, copied };
  }
  if (selectInField(url, field)) {
    return { url, message: `Link copied (${url.length} characters).${note}`, copied: true };
  }
  return { url, message: `Press Ctrl+C (⌘C) to copy the selected link.${note}`, copied: false };
}

/** @param {string} text */
function safeParse(text) {
  try {
    return JSON.parse(text);
  } catch {
    return null;
  }
}

/**
 * Put `url` in a text field and select it; with no field given, a temporary one is used
 * and `document.execCommand('copy')` tried (older browsers without the async clipboard).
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
 * Call `onMap` when the user edits or pastes a different link into the address bar (our own
 * replaceState writes fire no hashchange). A bad link alerts as in {@link readHash}.
 * @param {ReadApi} api
 * @param {(map: { scene: any, ui: any }) => void} onMap
 * @returns {() => void} stops watching
 */
export function watchHash(api, onMap) {
  const onChange = () => {
    const map = readHash(api);
    if (map) onMap(map);
  };
  window.addEventListener('hashchange', onChange);
  return () => window.removeEventListener('hashchange', onChange);
}
