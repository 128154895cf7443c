// @ts-check
// Detection results into maps: a detection from the worker becomes the editor's map (its
// polygons, ends kept or placed, one undo step for re-detections in a row), re-detection
// with the panel's settings, and the note when an edit made a running one stale.
// Coordinates are the pixel-area frame of the image (pixel i covers [i, i+1], y down).
import { makeScene } from './examples.js';
import { ringsOf } from './engine.js';
import { detectOptions } from './jobs.js';
import { syncControls } from './controls.js';

/**
 * @typedef {import('./main.js').App} App
 * @typedef {import('./render.js').DetectionView} DetectionView
 * @typedef {import('./types.js').DetectReply} DetectReply
 * @typedef {import('./jobs.js').Endpoints} Endpoints
 * @typedef {import('./editor.js').Editor} Editor
 */

/**
 * What a detection's result reads and writes of the app (main.js's App is one): the
 * editor's map and its undo state, the detections kept per image, the panel (through
 * controls.js), notices, and the worker's jobs for a re-detection.
 * @typedef {import('./controls.js').ControlsHost & Pick<App, 'notice' | 'lastTimings' | 'newMap' |
 *   'lastRedetect' | 'imageSeq' | 'detections'> & {
 *   editor: Pick<Editor, 'detect' | 'scene' | 'imageId' | 'version' | 'canRedo' | 'load'>,
 * }} DetectionHost
 * @typedef {Pick<App, 'detection' | 'ui' | 'imageData' | 'detectImage'> & {
 *   jobs: Pick<App['jobs'], 'mayStart' | 'failed' | 'workerSource'>,
 * }} RedetectHost  what a re-detection reads: the map's detection, the panel's settings,
 *   the worker's jobs and the image's pixels
 */

/** @param {string} id */
const el = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

/**
 * The map was edited while a re-detection ran: keep the user's map, drop the result and
 * show the settings the map was made with again, unless a setting changed after the edit
 * (that detection runs next).
 * @param {DetectionHost} app
 */
export function dropDetection(app) {
  if (app.editor.detect) app.ui.detect = { ...app.editor.detect };
  syncControls(app);
  app.notice(
    'Detection not applied: the map was edited while it ran, so your map stays. Change a setting to detect again.',
  );
}

/**
 * @param {DetectionHost} app @param {DetectReply} r worker result @param {Endpoints|undefined} endpoints
 * @param {boolean} keepEnds a re-detection of the current image
 * @param {import('./jobs.js').JobOrigin} from the image's source id and the settings used
 */
export function useDetection(app, r, endpoints, keepEnds, from) {
  /** @type {DetectionView} */
  const det = {
    width: r.width,
    height: r.height,
    image: r.image,
    binary: r.binary,
    edges: r.edges,
    boundaryPoints: r.boundaryPoints,
    boundaryOffsets: r.boundaryOffsets,
    turningPoints: r.turningPoints,
    turningOffsets: r.turningOffsets,
    threshold: r.threshold,
    timings: r.timings,
    source: from.source,
    optionsKey: from.key,
  };
  // The scene and its ends come from the engine (Rust reads the picture as a map, with
  // its rooms, or a photo); the page only counts what it shows.
  const pic = r.picture;
  let left = 0;
  for (let i = 0; i + 1 < r.turningOffsets.length; i++) if (r.turningOffsets[i + 1] - r.turningOffsets[i] < 3) left++;
  if (pic.kind === 'map') left = 0; // a map drops nothing
  const used = pic.scene.obstacles.flatMap(ringsOf).reduce((n, ring) => n + ring.length, 0);
  const polys = pic.scene.obstacles;
  const old = app.editor.scene;
  const same = old && old.width === r.width && old.height === r.height;
  const ends =
    endpoints ??
    (same && (keepEnds || app.editor.imageId)
      ? { start: old.start, goal: old.goal }
      : { start: pic.scene.start, goal: pic.scene.goal });
  // Re-detections in a row (say, while typing a value) share one undo step: the map
  // before the first of them. Any edit in between starts a new step.
  const collapse = keepEnds && !app.editor.canRedo() && app.lastRedetect === app.editor.version;
  const replaced = app.editor.imageId;
  const imageId = ++app.imageSeq;
  if (collapse) app.detections.delete(replaced);
  app.detections.set(imageId, det);
  if (app.detections.size > 4) app.detections.delete(/** @type {number} */ (app.detections.keys().next().value));
  const settings = old
    ? { vehicle: old.vehicle, scale_m_per_px: old.scale_m_per_px, visibility: old.visibility, search: old.search }
    : {};
  const placed = { start: ends.start.slice(), goal: ends.goal.slice() };
  // A photo is the paper's model (version 1, convexified); a map keeps the engine's scene
  // (version 3: rooms as holes, bounded, the map marker) and opens with the band the panel
  // then shows: an explicit 0 (a map's doors are often narrower than a vehicle's band;
  // "auto" turns L_min on).
  const scene =
    pic.kind === 'photo'
      ? makeScene(/** @type {any} */ ({ ...settings, ...pic.scene, ...placed }))
      : { ...settings, ...pic.scene, ...placed, margin: 0 };
  app.lastTimings.detect = r.timings;
  const tc = Number.isFinite(r.tc) ? `, Tc = ${r.tc.toFixed(3)}` : '';
  // The counts of what the map uses, as the summary counts them.
  const out = left ? ` (left out: ${left} object${left === 1 ? '' : 's'} with fewer than 3 turning points)` : '';
  const reading = ` Read as a ${pic.kind}: ${pic.reason}.`;
  el('detect-info').textContent =
    `Threshold ${r.threshold}${from.settings.threshold === 'otsu' ? ' (Otsu)' : ''}${tc}; ${polys.length} object${polys.length === 1 ? '' : 's'}, ${used} turning points${out}.${reading}`;
  if (r.downscaledFrom)
    app.notice(
      `The image was ${r.downscaledFrom[0]}×${r.downscaledFrom[1]} pixels; it was scaled down to ${r.width}×${r.height} to fit 4096×4096.`,
    );
  app.newMap = !keepEnds;
  app.editor.load(scene, true, !collapse, imageId, from.settings);
  app.lastRedetect = keepEnds ? app.editor.version : -1;
}

/**
 * Detect again in the current map's image with the panel's settings. At most one job is
 * in the worker: a change while one runs is remembered, and when it ends one more job
 * runs with the settings of that moment, so the latest settings win and no older result
 * lands after a newer one.
 * @param {RedetectHost} app
 */
export function redetect(app) {
  const det = app.detection;
  if (!det) return;
  if (!app.jobs.mayStart()) return;
  const key = JSON.stringify(detectOptions(app.ui.detect));
  if (key === det.optionsKey) return; // the map already shows these settings
  if (app.jobs.failed.source === det.source && app.jobs.failed.key === key) return; // already refused
  const source = det.source ?? 0;
  // After undo across images the worker may hold another image's pixels: send these.
  if (source && source === app.jobs.workerSource) app.detectImage({ type: 'redetect' }, undefined, { source });
  else {
    const px = app.imageData();
    if (!px) return;
    const rgba = new Uint8Array(px.data.buffer);
    app.detectImage({ type: 'rgba', rgba, width: px.width, height: px.height }, undefined, { source });
  }
}
