// @ts-check
// The Example list names the map shown: an example when the scene is one (as typed, or as
// a share link, Back or Forward gives it back), "Your map" once it is edited. One idea
// apart from the App: which example a scene is.
import { EXAMPLES, exampleById } from './examples.js';

/**
 * @typedef {{
 *   engine: Pick<import('./engine.js').EngineApi, 'encodeLink' | 'decodeLink'>,
 *   editor: Pick<import('./editor.js').Editor, 'scene' | 'imageId' | 'fromImage'>,
 *   uiState: () => import('./types.js').UiState,
 * }} ExampleHost  what naming the shown example reads (main.js's App is one)
 */

/** @param {string} id */
const el = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

/** The examples' scenes as a share link gives them back ({@link linkForm}). @type {Map<string, string>} */
const LINK_FORMS = new Map();

/**
 * An example's scene as a share link gives it back (the engine's JSON: its field order,
 * its defaults filled in), so a map opened from a link, or by Back and Forward, is
 * recognised as the example it is. Once per example.
 * @param {ExampleHost} app @param {import('./examples.js').Example} ex
 */
function linkForm(app, ex) {
  let form = LINK_FORMS.get(ex.id);
  if (form === undefined) {
    try {
      const code = app.engine.encodeLink(JSON.stringify(ex.scene), JSON.stringify(app.uiState()));
      form = JSON.stringify(JSON.parse(app.engine.decodeLink(code)).scene);
    } catch {
      form = ''; // an example too large for a link is never opened from one
    }
    LINK_FORMS.set(ex.id, form);
  }
  return form;
}

/** Name the shown map in the Example list and its note. @param {ExampleHost} app */
export function showExampleOf(app) {
  const select = /** @type {HTMLSelectElement} */ (el('example'));
  const s = app.editor.scene;
  // No example is a map (a grid or ROS map's scene): a map's JSON (a city's is 240 KB, on
  // every drag frame) is not written to be compared.
  const maybe = EXAMPLES.filter((e) => e.scene && !e.scene.map === !s.map);
  const json = maybe.length ? JSON.stringify(s) : '';
  const match = maybe.find((e) => JSON.stringify(e.scene) === json || linkForm(app, e) === json);
  if (match) select.value = match.id;
  else if (!app.editor.imageId || app.editor.fromImage === false) {
    if (select.value !== 'custom')
      el('example-note').textContent = 'Your map: drag the start, the goal, any corner or a whole obstacle.';
    select.value = 'custom';
  }
  const ex = exampleById(select.value);
  if (ex && match) el('example-note').textContent = ex.note;
}
