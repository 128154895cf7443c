// @ts-check
// Boots the app: one App owns the engine handle, the editing model, the view and the
// worker; every edit is planned and drawn in the same animation frame.
import { loadEngine, messageOf } from './engine.js';
import { Editor } from './editor.js';
import { View, unitOf } from './view.js';
import { draw, DEFAULT_LAYERS } from './render.js';
import { Input } from './input.js';
import { setupControls, syncControls } from './controls.js';
import { EXAMPLES, IMAGE_ENDPOINTS, exampleById, cloneScene, regularPolygon, makeScene } from './examples.js';
import * as io from './io.js';

/** @typedef {import('./render.js').DetectionView} DetectionView */

/** @param {string} id */
const el = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

/** The detection settings as the engine's options JSON. @param {any} d */
export function detectOptions(d) {
  /** @type {Record<string, any>} */
  const o = { k: d.k, c: d.c, radius: d.radius, obstacles: d.obstacles === 'light' ? 'light' : 'dark' };
  o.threshold = typeof d.threshold === 'number' ? d.threshold : 'otsu';
  if (d.tb != null) o.tb = d.tb;
  return o;
}

/** The panel's names for the scene fields the engine names in its messages. */
const FIELD_LABELS = /** @type {Record<string, string>} */ ({
  'vehicle.wheelbase_m': 'The wheelbase', 'vehicle.tread_m': 'The tread', 'vehicle.max_steer_deg': 'The maximum steering angle',
  'vehicle.length_m': 'The body length', 'vehicle.width_m': 'The body width', 'vehicle.turn_angle_deg': 'The turning angle',
  scale_m_per_px: 'Metres per pixel', margin: 'The band',
});

/** "scene: vehicle.max_steer_deg: must be positive" → "The maximum steering angle must be positive". @param {string} m */
function humanize(m) {
  const r = /^scene: ([\w.]+): (.*)$/i.exec(m);
  const label = r && FIELD_LABELS[r[1]];
  return label && r ? `${label} ${r[2]}` : m;
}

class App {
  /** @param {import('./engine.js').EngineApi} engine */
  constructor(engine) {
    this.engine = engine;
    this.canvas = /** @type {HTMLCanvasElement} */ (el('view'));
    this.ctx = /** @type {CanvasRenderingContext2D} */ (this.canvas.getContext('2d', { alpha: false }));
    this.view = new View();
    this.editor = new Editor((why) => this.edited(why));
    this.ui = {
      layers: /** @type {Record<string, boolean>} */ ({ ...DEFAULT_LAYERS }),
      detect: { k: 4, c: 4, radius: 6, tb: /** @type {number|null} */ (null), threshold: /** @type {'otsu'|number} */ ('otsu'), obstacles: 'dark' },
      fromImage: false,
    };
    /** @type {import('./engine.js').PlanView|null} */ this.plan = null;
    /** @type {DetectionView|null} */ this.detection = null;
    /** Detections by image id, so undo across an image load brings its layers back. @type {Map<number, DetectionView>} */
    this.detections = new Map();
    /** @type {import('./editor.js').Hit|null} */ this.hover = null;
    /** Drawing hooks for teaching overlays (issue 7). @type {import('./render.js').Overlay[]} */
    this.overlays = [];
    this.needCompute = false;
    this.needDraw = false;
    this.frameRequested = false;
    /** compute + draw milliseconds of recent frames (read by the browser benchmark). @type {number[]} */
    this.frameTimes = [];
    this.lastTimings = { plan: /** @type {number[]|null} */ (null), detect: /** @type {number[]|null} */ (null), frame: 0 };
    /** @type {any} */ this.share = null;
    /** @type {{schedule: () => void}|null} */ this.follower = null;
    /** @type {any} */ this.shareState = null;
    /** What share.js needs from the engine and the page. */
    this.shareApi = {
      decode_link: (/** @type {string} */ h) => engine.decodeLink(h),
      encode_link: (/** @type {string} */ s, /** @type {string} */ u) => engine.encodeLink(s, u),
      alert: (/** @type {string} */ m) => this.alert(m),
    };
    /** @type {any} */ this.teach = null;
    /** Called after every plan (the teaching panel listens). @type {(() => void)[]} */
    this.plannedHooks = [];
    /** @type {string|null} */ this.planError = null;
    /** @type {any} */ this.alertTimer = 0;
    /** @type {any} */ this.noticeTimer = 0;
    this.fitted = false;
    this.dims = '';
    this.imageSeq = 0;
    this.requestSeq = 0;
    /** @type {Map<number, {resolve:(v:any)=>void, reject:(e:any)=>void, onProgress?:(t:string, f:number)=>void}>} */
    this.pending = new Map();
    this.worker = null;
    /** Detection jobs in the worker; a settings change while one runs waits for it. */
    this.jobs = 0;
    this.redetectWanted = false;
    /** The editor's version when the waiting change was made: an edit after it cancels it. */
    this.wantedAt = 0;
    /** Images get a source id; the worker keeps the pixels of the last one it read. */
    this.sourceSeq = 0;
    this.workerSource = 0;
    /** Settings that already failed on a source: not sent again. */
    this.failed = { source: 0, key: '' };
    /** The editor's snapshot right after the last re-detection (consecutive ones share one undo step). */
    this.lastRedetect = '';
    this.input = new Input(this);
    setupControls(this);
    this.observeSize();
    io.setupIO(this);
  }

  // ---- frame loop ----------------------------------------------------------------------

  /** Plan again and draw, in the next animation frame. */
  requestCompute() {
    this.needCompute = true;
    this.schedule();
  }

  redraw() {
    this.needDraw = true;
    this.schedule();
  }

  schedule() {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => this.frame());
  }

  frame() {
    this.frameRequested = false;
    const t0 = performance.now();
    const dragged = this.input.flush();
    const computed = this.needCompute || dragged;
    if (computed) this.compute();
    this.needCompute = false;
    this.needDraw = false;
    this.render();
    const dt = performance.now() - t0;
    if (computed) {
      this.frameTimes.push(dt);
      if (this.frameTimes.length > 2000) this.frameTimes.splice(0, 1000);
      this.lastTimings.frame = dt;
    }
    this.showStatus();
  }

  /** Hand the scene to the engine and plan. On bad geometry the last good plan stays. */
  compute() {
    const scene = this.editor.scene;
    try {
      this.engine.update(scene);
      this.plan = this.engine.plan({ forbidden: this.ui.layers.forbidden });
      this.lastTimings.plan = this.plan.timings;
      this.planError = null;
    } catch (e) {
      // Bad geometry (the engine says why): keep the last good plan on screen.
      this.planError = messageOf(e);
      this.alert(`That shape cannot be planned: ${this.planError}`);
    }
    for (const cb of this.plannedHooks) {
      try { cb(); } catch (e) { console.warn(e); }
    }
  }

  render() {
    draw(this.ctx, this.view, {
      scene: this.editor.scene, plan: this.plan, detection: this.detection, layers: this.ui.layers,
      selected: this.editor.selected, hover: this.hover,
      draft: this.input.draft, draftCursor: this.input.draftCursor, overlays: this.overlays,
    });
  }

  observeSize() {
    const ro = new ResizeObserver(() => this.resize());
    ro.observe(this.canvas);
    this.resize();
  }

  resize() {
    const r = this.canvas.getBoundingClientRect();
    const dpr = Math.min(window.devicePixelRatio || 1, 3);
    const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
    const first = this.view.width <= 1;
    if (w === this.view.width && h === this.view.height && dpr === this.view.dpr) return;
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    this.view.width = w;
    this.view.height = h;
    this.view.dpr = dpr;
    if (first || this.fitted) this.fit(); else this.redraw();
  }

  fit() {
    const s = this.editor.scene;
    if (!s) return;
    const bar = document.querySelector('.toolbar');
    const top = bar ? bar.getBoundingClientRect().bottom - this.canvas.getBoundingClientRect().top + 10 : 60;
    this.view.yUp = s.y_up === true; // the scene's orientation (the paper's figures: y up)
    this.view.fit(s.width, s.height, Math.max(20, top));
    this.fitted = true;
    this.redraw();
  }

  // ---- edits ---------------------------------------------------------------------------

  /** Called by the editor after every change. @param {string} why */
  edited(why) {
    this.ui.fromImage = this.editor.fromImage;
    if (why === 'load' || why === 'undo' || why === 'redo') this.attachDetection();
    // The panel shows the settings the restored map was detected with (no new detection:
    // they are the ones its image layers show).
    if ((why === 'undo' || why === 'redo') && this.editor.detect) this.ui.detect = { ...this.editor.detect };
    const s = this.editor.scene;
    const dims = `${s.width}x${s.height}`;
    if (why === 'load' || dims !== this.dims) this.fit(); // a new map, or undo back to one of another size
    this.dims = dims;
    if (this.planError) this.alert(''); // the edit may have fixed what the engine refused
    this.compute();
    if (this.planError && why === 'settings' && this.editor.revertLast()) {
      // A setting the engine refuses (it says why): keep the map the user had.
      const why2 = humanize(this.planError);
      this.compute();
      this.alert(`${why2}. The setting was not applied.`);
    }
    this.needCompute = false;
    this.redraw();
    syncControls(this);
    this.updateExampleSelect();
    this.follower?.schedule();
  }

  /** The image layers belong to the map they were detected from. */
  attachDetection() {
    this.detection = this.detections.get(this.editor.imageId) ?? null;
  }

  /** @param {number} i */
  select(i) {
    this.editor.selected = i;
    el('delete').toggleAttribute('disabled', i < 0);
    this.redraw();
  }

  undo() {
    this.input.cancelDraft();
    this.editor.undo();
  }

  redo() {
    this.input.cancelDraft();
    this.editor.redo();
  }

  /** The pixels of the image the map came from, if any (for the stage walkthrough). */
  imageData() {
    const d = this.detection;
    if (!d || !d.image) return null;
    const c = new OffscreenCanvas(d.width, d.height);
    const g = /** @type {OffscreenCanvasRenderingContext2D} */ (c.getContext('2d'));
    g.drawImage(d.image, 0, 0);
    return g.getImageData(0, 0, d.width, d.height);
  }

  /** @param {string} id */
  layersChanged(id) {
    if (id === 'forbidden') this.requestCompute(); else this.redraw();
    this.follower?.schedule();
  }

  regularRadius() {
    const v = /** @type {HTMLInputElement} */ (el('reg-radius')).valueAsNumber;
    return v > 0 ? v : 40;
  }

  /** @param {number[]} c @param {number} r */
  regularAt(c, r) {
    const n = Math.min(24, Math.max(3, Math.round(/** @type {HTMLInputElement} */ (el('reg-sides')).valueAsNumber || 6)));
    return regularPolygon(c[0], c[1], r, n).map((q) => this.editor.clamp(q));
  }

  /** The view settings a share link carries (the codec's UI JSON). */
  uiState() {
    return { layers: { ...this.ui.layers }, detect: { ...this.ui.detect }, fromImage: this.ui.fromImage };
  }

  /** Start following edits into the URL hash (share.js). */
  startSharing() {
    const share = this.share;
    if (!share?.followEdits) return;
    const app = this;
    /** Read again on every write: always the current map. */
    this.shareState = {
      get scene() { return app.editor.scene; },
      get ui() { return app.uiState(); },
    };
    this.follower = share.followEdits(this.shareState, this.shareApi);
  }

  // ---- maps ----------------------------------------------------------------------------

  /** @param {string} id */
  async loadExample(id) {
    const ex = exampleById(id);
    if (!ex) return;
    el('example-note').textContent = ex.note;
    if (ex.scene) {
      this.editor.load(cloneScene(ex.scene), false);
      return;
    }
    if (ex.image) {
      const { width, height, polygons } = ex.image;
      const xy = new Float64Array(polygons.flat(2));
      const offsets = new Uint32Array(polygons.length + 1);
      let n = 0;
      polygons.forEach((p, i) => { n += p.length; offsets[i + 1] = n; });
      const rgba = this.engine.renderPolygons(xy, offsets, width, height, true);
      await this.detectImage({ type: 'rgba', rgba, width, height }, IMAGE_ENDPOINTS[id]);
    }
  }

  updateExampleSelect() {
    const select = /** @type {HTMLSelectElement} */ (el('example'));
    const s = this.editor.scene;
    const match = EXAMPLES.find((e) => e.scene && JSON.stringify(e.scene) === JSON.stringify(s));
    if (match) select.value = match.id;
    else if (!this.editor.imageId || this.editor.fromImage === false) {
      if (select.value !== 'custom') el('example-note').textContent = 'Your map: drag the start, the goal, any corner or a whole obstacle.';
      select.value = 'custom';
    }
    const ex = exampleById(select.value);
    if (ex && match) el('example-note').textContent = ex.note;
  }

  /** @returns {Worker} */
  getWorker() {
    if (this.worker) return this.worker;
    const w = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    w.addEventListener('message', (ev) => {
      const m = ev.data;
      if (typeof m.source === 'number') this.workerSource = m.source;
      const p = this.pending.get(m.id);
      if (!p) return;
      if (m.type === 'progress') p.onProgress?.(m.text, m.fraction);
      else {
        this.pending.delete(m.id);
        if (m.type === 'error') p.reject(new Error(m.message)); else p.resolve(m);
      }
    });
    w.addEventListener('error', () => {
      for (const p of this.pending.values()) p.reject(new Error('The image worker stopped unexpectedly.'));
      this.pending.clear();
      this.worker = null;
    });
    this.worker = w;
    return w;
  }

  /**
   * Run detection in the worker and turn the result into the map. On failure the map stays
   * and an alert says why.
   * @param {any} msg {type:'file', file} | {type:'rgba', rgba, width, height} | {type:'redetect'}
   * @param {{start:number[], goal:number[]}} [endpoints]
   * @param {{source:number}} [again] re-detection in this source's pixels with the current settings
   */
  async detectImage(msg, endpoints, again) {
    const id = ++this.requestSeq;
    const source = again ? again.source : ++this.sourceSeq;
    const settings = { ...this.ui.detect };
    const options = detectOptions(settings);
    const key = JSON.stringify(options);
    // A re-detection replaces the map; an edit made meanwhile must not be lost.
    const version = this.editor.version;
    const worker = this.getWorker();
    const big = (msg.file && msg.file.size > 500_000) || (msg.width * msg.height > 2_000_000);
    const bar = el('progress');
    const text = el('progress-text');
    /** @param {string} t @param {number} f */
    const onProgress = (t, f) => {
      bar.hidden = false;
      text.textContent = t;
      /** @type {HTMLProgressElement} */ (bar.querySelector('progress')).value = f;
    };
    if (big) onProgress('Reading the image…', 0.02);
    const result = new Promise((resolve, reject) => this.pending.set(id, { resolve, reject, onProgress }));
    const transfer = msg.rgba ? [msg.rgba.buffer] : [];
    this.jobs++;
    worker.postMessage({ ...msg, id, source, options }, transfer);
    try {
      const r = await result;
      if (id !== this.requestSeq) return; // a newer request superseded this one
      if (again && (this.editor.version !== version || this.input.drag)) {
        this.dropDetection();
        return;
      }
      // A change that waits for this job was made on the map this result replaces: it
      // still applies to the new map.
      const wanted = this.redetectWanted && this.wantedAt === this.editor.version;
      this.useDetection(r, endpoints, !!again, { source, key, settings });
      if (wanted) this.wantedAt = this.editor.version;
    } catch (e) {
      if (again) this.failed = { source, key };
      if (id === this.requestSeq) this.alert(messageOf(e));
    } finally {
      if (id === this.requestSeq) bar.hidden = true;
      this.jobs--;
      // Settings changed while the worker was busy: detect once more with the latest ones,
      // unless the map was edited after that change (it was meant for the map before).
      if (this.jobs === 0 && this.redetectWanted) {
        if (this.wantedAt === this.editor.version) this.redetect();
        else this.redetectWanted = false;
      }
    }
  }

  /**
   * The map was edited while a re-detection ran: keep the user's map, drop the result and
   * show the settings the map was made with again, unless a setting changed after the edit
   * (that detection runs next).
   */
  dropDetection() {
    if (this.redetectWanted && this.wantedAt === this.editor.version) return;
    if (this.editor.detect) this.ui.detect = { ...this.editor.detect };
    syncControls(this);
    this.notice('Detection not applied: the map was edited while it ran, so your map stays. Change a setting to detect again.');
  }

  /**
   * @param {any} r worker result @param {{start:number[], goal:number[]}|undefined} endpoints
   * @param {boolean} keepEnds a re-detection of the current image
   * @param {{source:number, key:string, settings:import('./editor.js').DetectSettings}} from the image's source
   *   id, and the settings used (as the engine's options and as the panel's)
   */
  useDetection(r, endpoints, keepEnds, from) {
    /** @type {DetectionView} */
    const det = {
      width: r.width, height: r.height, image: r.image, binary: r.binary, edges: r.edges,
      boundaryPoints: r.boundaryPoints, boundaryOffsets: r.boundaryOffsets,
      turningPoints: r.turningPoints, turningOffsets: r.turningOffsets, threshold: r.threshold, timings: r.timings,
      source: from.source, optionsKey: from.key,
    };
    const polys = [];
    let used = 0, left = 0;
    for (let i = 0; i + 1 < r.turningOffsets.length; i++) {
      const p = [];
      for (let j = r.turningOffsets[i]; j < r.turningOffsets[i + 1]; j++) {
        p.push([Math.round(r.turningPoints[2 * j] * 100) / 100, Math.round(r.turningPoints[2 * j + 1] * 100) / 100]);
      }
      // Fewer than 3 turning points make no polygon: the map leaves that object out.
      if (p.length >= 3) { polys.push(p); used += p.length; } else left++;
    }
    const old = this.editor.scene;
    const same = old && old.width === r.width && old.height === r.height;
    const ends = endpoints ?? (same && (keepEnds || this.editor.imageId)
      ? { start: old.start, goal: old.goal }
      : { start: [Math.round(r.width * 0.03), Math.round(r.height * 0.03)], goal: [Math.round(r.width * 0.97), Math.round(r.height * 0.97)] });
    // Re-detections in a row (say, while typing a value) share one undo step: the map
    // before the first of them. Any edit in between starts a new step.
    const collapse = keepEnds && !this.editor.canRedo() && this.lastRedetect === this.editor.snapshot();
    const replaced = this.editor.imageId;
    const imageId = ++this.imageSeq;
    if (collapse) this.detections.delete(replaced);
    this.detections.set(imageId, det);
    if (this.detections.size > 4) this.detections.delete(/** @type {number} */ (this.detections.keys().next().value));
    const settings = old ? { vehicle: old.vehicle, scale_m_per_px: old.scale_m_per_px, visibility: old.visibility, search: old.search } : {};
    const scene = makeScene({ ...settings, width: r.width, height: r.height, start: ends.start.slice(), goal: ends.goal.slice(), obstacles: polys });
    this.lastTimings.detect = r.timings;
    const tc = Number.isFinite(r.tc) ? `, Tc = ${r.tc.toFixed(3)}` : '';
    // The counts of what the map uses, as the summary counts them.
    const out = left ? ` (left out: ${left} object${left === 1 ? '' : 's'} with fewer than 3 turning points)` : '';
    el('detect-info').textContent = `Threshold ${r.threshold}${from.settings.threshold === 'otsu' ? ' (Otsu)' : ''}${tc}; ${polys.length} object${polys.length === 1 ? '' : 's'}, ${used} turning points${out}.`;
    if (r.downscaledFrom) this.notice(`The image was ${r.downscaledFrom[0]}×${r.downscaledFrom[1]} pixels; it was scaled down to ${r.width}×${r.height} to fit 4096×4096.`);
    this.editor.load(scene, true, !collapse, imageId, from.settings);
    this.lastRedetect = keepEnds ? this.editor.snapshot() : '';
  }

  /**
   * Detect again in the current map's image with the panel's settings. At most one job is
   * in the worker: a change while one runs is remembered, and when it ends one more job
   * runs with the settings of that moment, so the latest settings win and no older result
   * lands after a newer one.
   */
  redetect() {
    const det = this.detection;
    if (!det) return;
    if (this.jobs > 0) {
      this.redetectWanted = true;
      this.wantedAt = this.editor.version;
      return;
    }
    this.redetectWanted = false;
    const key = JSON.stringify(detectOptions(this.ui.detect));
    if (key === det.optionsKey) return; // the map already shows these settings
    if (this.failed.source === det.source && this.failed.key === key) return; // already refused
    const source = det.source ?? 0;
    // After undo across images the worker may hold another image's pixels: send these.
    if (source && source === this.workerSource) this.detectImage({ type: 'redetect' }, undefined, { source });
    else {
      const px = this.imageData();
      if (!px) return;
      const rgba = new Uint8Array(px.data.buffer);
      this.detectImage({ type: 'rgba', rgba, width: px.width, height: px.height }, undefined, { source });
    }
  }

  /** @param {File|Blob} file */
  async openFile(file) {
    const name = /** @type {File} */ (file).name ?? '';
    if (/\.json$/i.test(name) || file.type === 'application/json') return io.openSceneFile(this, file);
    if (file.type && !file.type.startsWith('image/')) {
      this.alert(`“${name || 'That file'}” is not an image or a scene file; the map is unchanged.`);
      return;
    }
    const select = /** @type {HTMLSelectElement} */ (el('example'));
    const before = this.imageSeq;
    await this.detectImage({ type: 'file', file });
    if (this.imageSeq !== before) {
      select.value = 'custom';
      el('example-note').textContent = `Detected from ${name || 'the pasted image'}. Drag any corner to edit.`;
    }
  }

  // ---- messages ------------------------------------------------------------------------

  /** @param {string} text */
  alert(text) {
    el('alert').textContent = text ? text[0].toUpperCase() + text.slice(1) : '';
    clearTimeout(this.alertTimer);
    if (text) this.alertTimer = setTimeout(() => { el('alert').textContent = ''; }, 9000);
  }

  /** @param {string} text */
  notice(text) {
    el('notice').textContent = text;
    clearTimeout(this.noticeTimer);
    if (text) this.noticeTimer = setTimeout(() => { el('notice').textContent = ''; }, 8000);
  }

  /** @param {string} text */
  hint(text) {
    el('hint').textContent = text;
  }

  showStatus() {
    const s = this.editor.scene, p = this.plan;
    if (!s) return;
    const n = s.obstacles.length;
    const parts = [`${n} obstacle${n === 1 ? '' : 's'}`];
    if (this.ui.fromImage) {
      // The detected polygons' corners are the turning points (also for a shared map, which has no image).
      let m = 0;
      for (const poly of s.obstacles) m += poly.length;
      parts.push(`${m} turning points`);
    }
    if (p && p.reachable) parts.push(`path ${p.length.toFixed(2)}${unitOf(s) ? ` ${unitOf(s)}` : ''}`);
    else if (p) parts.push(`no path: ${p.reason ?? 'the goal cannot be reached'}`);
    const summary = parts.join(' · ');
    if (el('summary').textContent !== summary) el('summary').textContent = summary;
    const t = this.lastTimings;
    const ms = (/** @type {number} */ v) => (v < 10 ? v.toFixed(2) : v.toFixed(1));
    const bits = [];
    if (this.detection && t.detect) bits.push(`detect ${ms(t.detect[5])} ms (gray ${ms(t.detect[0])}, threshold ${ms(t.detect[1])}, edges ${ms(t.detect[2])}, boundaries ${ms(t.detect[3])}, corners ${ms(t.detect[4])})`);
    if (t.plan) bits.push(`plan ${ms(t.plan[3])} ms (obstacles ${ms(t.plan[0])}, visibility ${ms(t.plan[1])}, search ${ms(t.plan[2])})`);
    if (t.frame) bits.push(`frame ${ms(t.frame)} ms`);
    const tt = bits.join(' · ');
    const te = el('timings');
    if (te.textContent !== tt) { te.textContent = tt; te.title = tt; }
  }
}

/**
 * Load an optional module (share links, the teaching panel) when this build has it; the
 * app works without either. @param {string} url relative to this file
 */
async function loadOptional(url) {
  try {
    return await import(url);
  } catch {
    return null;
  }
}

/** Mount the teaching panel (issue 7) into the "Learn" section. @param {App} app @param {any} mod */
function mountTeach(app, mod) {
  if (!mod?.mountTeaching) return;
  const css = document.createElement('link');
  css.rel = 'stylesheet';
  css.href = new URL('./teach.css', import.meta.url).href;
  document.head.append(css);
  const body = el('teach-body');
  body.textContent = '';
  app.teach = mod.mountTeaching(body, {
    engine: app.engine,
    getScene: () => app.editor.scene,
    onPlanned: (/** @type {() => void} */ cb) => app.plannedHooks.push(cb),
    requestRedraw: () => app.redraw(),
    setOverlay: (/** @type {import('./render.js').Overlay} */ fn) => { app.overlays = [fn]; app.redraw(); },
    canvasEl: app.canvas,
    toWorld: (/** @type {number} */ cx, /** @type {number} */ cy) => {
      const r = app.canvas.getBoundingClientRect();
      return app.view.toWorld(cx - r.left, cy - r.top);
    },
    getImageData: () => app.imageData(),
    detectParams: () => ({ k: app.ui.detect.k, c: app.ui.detect.c, r: app.ui.detect.radius }),
  });
}

async function boot() {
  const t0 = performance.now();
  // A shared link decides the first map, so only then wait for the share module.
  const sharePromise = location.hash.length > 1 ? loadOptional('./share.js') : null;
  let engine;
  try {
    engine = await loadEngine();
  } catch (e) {
    el('summary').textContent = 'The engine could not start.';
    el('alert').textContent = `This browser could not start turnpath’s engine (${messageOf(e)}). Try a current Chrome, Firefox or Safari.`;
    return;
  }
  const app = new App(engine);
  /** @type {any} */ (window).turnpath = app;
  let restored = null;
  if (sharePromise) {
    app.share = await sharePromise;
    if (app.share?.readHash) restored = app.share.readHash(app.shareApi);
  }
  if (restored && restored.scene) {
    const ui = restored.ui && typeof restored.ui === 'object' ? restored.ui : {};
    for (const [k, v] of Object.entries(ui.layers ?? {})) if (k in app.ui.layers && typeof v === 'boolean') app.ui.layers[k] = v;
    const d = ui.detect ?? {};
    if (d.k > 0) app.ui.detect.k = d.k;
    if (d.c > 0) app.ui.detect.c = d.c;
    if (d.radius > 0) app.ui.detect.radius = d.radius;
    app.ui.detect.tb = typeof d.tb === 'number' ? d.tb : null;
    if (d.threshold === 'otsu' || typeof d.threshold === 'number') app.ui.detect.threshold = d.threshold;
    if (d.obstacles === 'dark' || d.obstacles === 'light') app.ui.detect.obstacles = d.obstacles;
    app.editor.load(restored.scene, !!ui.fromImage, false, 0, ui.fromImage ? app.ui.detect : null);
    /** @type {HTMLSelectElement} */ (el('example')).value = 'custom';
    el('example-note').textContent = 'A shared map. Drag anything to edit it.';
  } else {
    const ex = EXAMPLES[0];
    el('example-note').textContent = ex.note;
    app.editor.load(cloneScene(/** @type {any} */ (ex.scene)), false, false);
  }
  app.frame();
  /** First useful paint: engine loaded, default map planned and drawn. */
  /** @type {any} */ (window).turnpathFirstPaint = performance.now() - t0;
  /** Since navigation start (the benchmark's "first useful paint"). */
  /** @type {any} */ (window).turnpathReadyAt = performance.now();
  if (engine.missing.length) console.warn(`turnpath: this engine build lacks ${engine.missing.join(', ')}.`);
  // Optional modules after the first paint.
  const [share, teach] = await Promise.all([app.share ? app.share : loadOptional('./share.js'), loadOptional('./teach/index.js')]);
  app.share = share;
  app.startSharing();
  try {
    mountTeach(app, teach);
  } catch (e) {
    console.warn('turnpath: the teaching panel could not start:', e);
  }
  document.documentElement.dataset.ready = 'true';
}

boot();
