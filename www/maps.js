// @ts-check
// Real maps in the app: opening ROS map_server maps (a PGM alone or with its YAML, both
// chosen or dropped at once) and Moving AI grids through the engine's importers; the map
// frame's read-outs in metres (cursor, start, goal, path) and the waypoint downloads; and
// "no path" made useful: the blocking obstacle or closed door highlighted on the map with
// the setting that would change it (the engine's diagnosis, src/why.rs).
// Coordinates on the map are the pixel-area frame (pixel i covers [i, i+1], y down); the
// engine turns them into map metres through the scene's frame (nalgebra Isometry2).
import { messageOf, ringsOf } from './engine.js';
import { detectOptions } from './jobs.js';
import { fieldValue, inPixels, lengthAndPx, lengthText, pointText, sizeText, unitOf } from './units.js';
import { readField, round, settingOf, writeField } from './settings.js';
import { phase } from './phases.js';
import { firstPlanFlags } from './planner.js';

/** @param {string} id */
const el = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

/** @typedef {import('./main.js').App} App */
/** @typedef {import('./types.js').Why} Why  the plan JSON's `why` (Rust `why::Why`) */
/** @typedef {import('./engine.js').EngineApi} EngineApi */
/**
 * What the no-path words and marks read (main.js's App is one): the map and its plan, with
 * the ends it was planned for.
 * @typedef {Pick<App, 'plan' | 'planEnds'> & {editor: Pick<App['editor'], 'scene'>}} PlanHost
 */
/**
 * The map frame's read-out: the plan, and the engine's metres through the scene's frame.
 * @typedef {PlanHost & {engine: Pick<EngineApi, 'metresPerPixel'>}} FrameHost
 */
/**
 * What opening a map, the simplification field, the waypoints and the no-path overlay read
 * and call: the editor's load, the planning worker's importers (the planner's open),
 * alerts, the engine's limits and the panel's detection settings, the app's overlays.
 * @typedef {FrameHost & Pick<App, 'alert' | 'alertTimer' | 'limits' | 'newMap' | 'baseOverlays' | 'overlays' | 'layersTouched' | 'openStarts'> & {
 *   ui: Pick<App['ui'], 'detect' | 'layers'>,
 *   editor: Pick<App['editor'], 'scene' | 'load'>,
 *   engine: Pick<EngineApi, 'metresPerPixel' | 'yamlImage' | 'key' | 'waypoints' | 'engine'>,
 *   planner: Pick<import('./planner.js').Planner, 'open'>,
 * }} MapsHost
 */

const MAX_MAP_BYTES = 50_000_000;

/**
 * The map files opened last and the scene they made (the editor's object, edited in place
 * while the start or goal moves), so a new corner simplification re-opens the map that is
 * still shown, and no other. @type {{files: File[], scene: object}|null}
 */
let last = null;

/** The corner simplification field's value (px), the engine's default until it is changed. @param {Pick<MapsHost, 'limits'>} app */
function simplifyPx(app) {
  const v = /** @type {number} */ (readField('map-simplify'));
  return Number.isFinite(v) ? v : app.limits.simplify.default;
}

/** Whether a file is one the map importers read (by its name). @param {{name?:string}} f */
export function isMapFile(f) {
  return /\.(pgm|ya?ml|map)$/i.test(f.name ?? '');
}

/**
 * Open map files chosen or dropped together: a Moving AI `.map`, or a PGM with or without
 * the YAML that names it. A broken file gets an alert naming it and the map stays.
 * `ends`: keep this start and goal (a re-open with a new simplification) instead of the
 * map's own.
 * @param {MapsHost} app @param {File[]} files @param {{start:number[], goal:number[]}|null} [ends]
 */
export async function openMapFiles(app, files, ends = null) {
  const of = (/** @type {RegExp} */ re) => files.filter((f) => re.test(f.name));
  const [yamls, pgms, grids] = [of(/\.ya?ml$/i), of(/\.pgm$/i), of(/\.map$/i)];
  const big = files.find((f) => f.size > MAX_MAP_BYTES);
  if (big) {
    app.alert(`“${big.name}” is too large for a map (over 50 MB); the map is unchanged.`);
    return;
  }
  const options = { ...detectOptions(app.ui.detect), simplify: simplifyPx(app) };
  let what = files[0]?.name ?? 'That file';
  // What the planning worker's importer reads (planner.js `open`), its buffers moved there.
  /** @type {import('./planner.js').OpenRequest} */ let request;
  /** @type {Transferable[]} */ let transfer = [];
  try {
    if (grids.length) {
      what = grids[0].name;
      // The file itself: the worker reads its text (a File crosses as a handle, not copied).
      request = { kind: 'movingai', text: grids[0], options, ends };
    } else {
      let yaml = '';
      /** @type {File|undefined} */ let pgm = pgms[0];
      /** @type {File|undefined} */ let picture;
      if (yamls.length) {
        what = yamls[0].name;
        yaml = await yamls[0].text();
        const image = app.engine.yamlImage(yaml).split(/[\\/]/).pop() ?? '';
        // A YAML may name any picture (PNG, JPEG, BMP…): read as the PGM would be.
        if (!/\.pgm$/i.test(image)) picture = files.find((f) => f.name === image);
        pgm = pgms.find((f) => f.name === image) ?? (pgms.length === 1 ? pgms[0] : undefined);
        if (!pgm && !picture) {
          app.alert(`“${what}” names the image “${image}”: choose or drop both files together. The map is unchanged.`);
          return;
        }
      }
      if (picture) {
        what = picture.name;
        const px = await pictureRgba(picture);
        request = { kind: 'picture', ...px, yaml, options, ends };
        transfer = [px.rgba.buffer];
      } else {
        if (!pgm) return;
        what = pgm.name;
        const bytes = new Uint8Array(await pgm.arrayBuffer());
        request = { kind: 'pgm', bytes, yaml, options, ends };
        transfer = [bytes.buffer];
      }
    }
  } catch (e) {
    app.alert(`“${what}” cannot be opened as a map: ${messageOf(e)}. The map is unchanged.`);
    return;
  }
  // The import and the engine's check run once, in the planning worker, which then holds
  // the map (the first plan of it sends no geometry); the page's engine is not given it (a
  // 1024-cell map's JSON written and read on the main thread) and is sent it whole at its
  // next use (no key: it holds the map before).
  // The worker plans the map at once, as the page's first plan of a big map would ask.
  request.firstPlan = firstPlanFlags(app.ui.layers, app.layersTouched);
  const opened = await phase('open: the map imported and checked in the planning worker', () =>
    app.planner.open(request, transfer),
  );
  if (!opened) {
    app.alert(`“${what}” was not opened: the planning worker was restarted. The map is unchanged.`);
    return;
  }
  if ('error' in opened) {
    app.alert(`“${what}” cannot be opened as a map: ${opened.error.message}. The map is unchanged.`);
    return;
  }
  const scene = opened.scene;
  app.engine.key = null;
  app.newMap = !ends;
  app.openStarts(); // its first path drawn is the open's last phase (opening.js)
  phase('open: editor.load (history, fit, sent to the worker)', () => app.editor.load(scene, false));
  last = { files, scene };
  /** @type {HTMLSelectElement} */ (el('example')).value = 'custom';
  const scale = scene.scale_m_per_px ? `, ${scene.scale_m_per_px} m a pixel` : '';
  el('example-note').textContent =
    `Map from ${what}: ${sizeText(scene, scene.width, scene.height)}${scale}. Drag the start or the goal.`;
}

/**
 * A picture's RGBA pixels as the worker reads them for detection (no colour-profile
 * conversion, the EXIF orientation applied, transparency composited on white).
 * @param {Blob} file
 */
async function pictureRgba(file) {
  const bitmap = await createImageBitmap(file, { colorSpaceConversion: 'none', imageOrientation: 'from-image' });
  const { width, height } = bitmap;
  const canvas = new OffscreenCanvas(width, height);
  const g = /** @type {OffscreenCanvasRenderingContext2D} */ (canvas.getContext('2d', { willReadFrequently: true }));
  g.fillStyle = '#fff';
  g.fillRect(0, 0, width, height);
  g.drawImage(bitmap, 0, 0);
  bitmap.close();
  return { rgba: new Uint8Array(g.getImageData(0, 0, width, height).data.buffer), width, height };
}

/**
 * The map frame's read-out in the panel: start, goal and path length in metres (pixels
 * beside them); hidden when the scene has no frame or scale.
 * @param {FrameHost} app
 */
export function showFrame(app) {
  const s = app.editor.scene,
    p = app.plan;
  const box = el('map-frame');
  const res = s ? app.engine.metresPerPixel(s) : null;
  box.hidden = res === null;
  el('export-waypoints').toggleAttribute('disabled', res === null || !p?.reachable);
  if (res === null) return;
  // Places and the length in the scene's unit (metres through the frame): the engine's words.
  const at = (/** @type {number[]} */ q) => pointText(s, q[0], q[1]);
  const path = p && p.reachable ? ` · path ${lengthAndPx(s, p.length)}` : '';
  const text = `Map frame, ${res} m a pixel: start ${at(s.start)} · goal ${at(s.goal)}${path}`;
  if (el('map-frame-text').textContent !== text) el('map-frame-text').textContent = text;
}

/**
 * The cursor's place for the hint line in the map's own unit (cells, metres in its frame),
 * the pixels beside; '' on a scene in plain pixels (or the paper's units).
 * @param {{editor: {scene: import('./types.js').Scene}}} app @param {number[]} w
 */
export function cursorText(app, w) {
  const s = app.editor.scene;
  if (!s || inPixels(s) || s.px_per_unit === undefined) return '';
  return `${pointText(s, w[0], w[1])} · (${w[0].toFixed(1)}, ${w[1].toFixed(1)}) px`;
}

/** Save the path as waypoints in metres with headings. @param {MapsHost} app @param {boolean} yaml */
function exportWaypoints(app, yaml) {
  let text = '';
  try {
    text = app.engine.waypoints(app.editor.scene, yaml);
  } catch (e) {
    app.alert(`The waypoints could not be made: ${messageOf(e)}`);
  }
  app.engine.engine.set_full_graph(true); // back to the engine's default (whole graphs)
  if (!text) {
    if (!app.alertTimer) app.alert('There are no waypoints: the map has no frame in metres or no path.');
    return;
  }
  const blob = new Blob([text], { type: yaml ? 'application/yaml' : 'text/csv' });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = yaml ? 'turnpath-waypoints.yaml' : 'turnpath-waypoints.csv';
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/**
 * The corner simplification field: its range and default from the engine; a change
 * re-opens the last map with it (keeping the start and goal), a bad value is refused with
 * a message naming the field and the map stays.
 * @param {MapsHost} app
 */
function setupSimplify(app) {
  const input = /** @type {HTMLInputElement} */ (el('map-simplify'));
  const lim = app.limits.simplify;
  // The engine's range into the table (px), which shows it in the map's unit.
  Object.assign(settingOf('map-simplify'), { min: lim.min, max: lim.max });
  input.min = String(lim.min);
  input.max = String(lim.max);
  writeField('map-simplify', lim.default);
  let good = lim.default;
  input.addEventListener('change', async () => {
    const v = /** @type {number} */ (readField('map-simplify'));
    if (!(v >= lim.min && v <= lim.max)) {
      const s = app.editor.scene;
      const [lo, hi, now] = [lim.min, lim.max, good].map((px) => round(fieldValue(s, px), 4));
      app.alert(
        `Map corner simplification must be a number of ${unitOf(s) || 'units'} from ${lo} to ${hi}; it stays ${now}.`,
      );
      writeField('map-simplify', good);
      return;
    }
    good = v;
    const s = app.editor.scene;
    if (last && s && last.scene === s)
      await openMapFiles(app, last.files, { start: s.start.slice(), goal: s.goal.slice() });
  });
}

/** The waypoint buttons, the simplification field and the diagnosis overlay. @param {MapsHost} app */
export function setupMaps(app) {
  setupSimplify(app);
  el('export-waypoints').addEventListener('click', () => {
    const yaml = /** @type {HTMLSelectElement} */ (el('waypoints-format')).value === 'yaml';
    exportWaypoints(app, yaml);
  });
  /** @type {import('./render.js').Overlay} */
  const why = (ctx, view) => drawWhy(ctx, view, app);
  app.baseOverlays.push(why);
  app.overlays.push(why);
}

/** The diagnosis of the current plan, if it found no path. @param {Pick<App, 'plan'>} app @returns {Why|null} */
export function whyOf(app) {
  const p = /** @type {any} */ (app.plan);
  return p && !p.reachable && p.why ? p.why : null;
}

/** The header's words for no path, and the panel's fuller note with the suggestion. @param {PlanHost} app */
export function whyText(app) {
  const p = app.plan;
  const why = whyOf(app);
  const short = why ? why.message : (p?.reason ?? 'the goal cannot be reached');
  const note = el('why-note');
  const full = why ? `No path: ${why.message}. Try: ${why.suggestion}.` : '';
  const text = full || (p?.reachable ? movedEnds(app) : '');
  note.hidden = !text;
  note.classList.toggle('info', !full);
  if (note.textContent !== text) note.textContent = text;
  return { short, full: full || `No path: ${short}` };
}

/**
 * When the engine planned from beside a start or goal (on a map, free floor that a
 * simplified wall's chord covers: Rust `plan/nudge.rs`), it says where (`nudged`); the
 * path still begins and ends at the real ends, with the step to the wall's edge.
 * @param {PlanHost} app
 */
function movedEnds(app) {
  const e = app.planEnds,
    n = app.plan?.nudged;
  if (!n || n.length < 4 || e.length < 4) return '';
  const ends = /** @type {const} */ ([
    ['start', e[0], e[1], n[0], n[1]],
    ['goal', e[2], e[3], n[2], n[3]],
  ]);
  // An end on a chord moves by a hair only (rounding): not worth a word.
  const moved = ends
    .filter(([, , , x]) => !Number.isNaN(x))
    .map(([name, ax, ay, x, y]) => ({ name, d: Math.hypot(x - ax, y - ay) }))
    .filter((m) => m.d >= 0.01);
  if (!moved.length) return '';
  const s = app.editor.scene;
  const what = moved.map((m) => `the ${m.name} from ${lengthText(s, m.d)} away`);
  return `Planned ${what.join(' and ')}, on the wall's edge: the map's corner simplification covers that spot of free floor (at 0 it stays whole).`;
}

/**
 * Highlight what blocks the way: the named obstacles outlined in the alert colour, the
 * map's edge when it is one side, and a ring at the end or the closed door. Drawn in
 * screen pixels (overlays run after the markers, as the SVG export records them too).
 * @param {CanvasRenderingContext2D} ctx @param {import('./view.js').View} view @param {PlanHost} app
 */
function drawWhy(ctx, view, app) {
  const why = whyOf(app);
  const s = app.editor.scene;
  if (!why || !s) return;
  /** @param {number[][]} ring */
  const path = (ring) => {
    ring.forEach((q, j) => {
      const [x, y] = view.toScreen(q[0], q[1]);
      if (j) ctx.lineTo(x, y);
      else ctx.moveTo(x, y);
    });
    ctx.closePath();
  };
  ctx.save();
  ctx.strokeStyle = '#dc2626';
  ctx.fillStyle = 'rgba(220, 38, 38, 0.22)';
  ctx.lineWidth = 3;
  ctx.setLineDash([]);
  for (const i of why.obstacles) {
    // A wall with rooms: its solid part only (the rooms cut out, even-odd), not its outline.
    const rings = ringsOf(s.obstacles[i]);
    ctx.beginPath();
    for (const ring of rings) if (ring.length >= 2) path(ring);
    ctx.fill('evenodd');
    ctx.stroke();
  }
  if (why.map_edge) {
    ctx.setLineDash([8, 6]);
    ctx.beginPath();
    path([
      [0, 0],
      [s.width, 0],
      [s.width, s.height],
      [0, s.height],
    ]);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  // A ring at every place the engine marks: the end, both ends when both are blocked, or the door.
  const r = Math.max(12, ((why.gap ?? 0) / 2) * view.scale);
  ctx.lineWidth = 2.5;
  for (const m of why.marks ?? [why.point]) {
    const [x, y] = view.toScreen(m[0], m[1]);
    ctx.setLineDash([]);
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.setLineDash([4, 4]);
    ctx.beginPath();
    ctx.arc(x, y, r + 6, 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.restore();
}
