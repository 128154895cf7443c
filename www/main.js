// @ts-check
// Boots the app: one App owns the engine handle, the editing model, the view, the
// planning worker (planner.js) and the detection jobs (jobs.js); an edit is sent to the
// planner in the next animation frame and drawn when its plan arrives.
import {
  loadEngine,
  messageOf,
  errorOf,
  panicOf,
  onPanic,
  detectionLimits,
  startingLayers,
  nodesOf,
} from './engine.js';
import { Editor } from './editor.js';
import { View } from './view.js';
import { draw, setStageColour } from './render.js';
import { Input } from './input.js';
import { syncButtons } from './actions.js';
import { readField, sharedDetect } from './settings.js';
import { setupControls, syncControls, syncItems, syncLayers } from './controls.js';
import { EXAMPLES, IMAGE_ENDPOINTS, exampleById, cloneScene, regularPolygon } from './examples.js';
import { showExampleOf } from './example-select.js';
import * as io from './io.js';
import { Planner, QUICK_MS, DENSE_LAYERS, planFlags } from './planner.js';
import { DetectionJobs } from './jobs.js';
import * as share from './share.js';
import { loadOptional, mountTeach, registerServiceWorker } from './mount.js';
import { dropDetection, useDetection, redetect } from './detection.js';
import { showStatus } from './status.js';
import { isMapFile, openMapFiles, setupMaps } from './maps.js';
import { Opening } from './opening.js';

/**
 * @typedef {import('./render.js').DetectionView} DetectionView
 * @typedef {import('./types.js').Scene} Scene
 * @typedef {import('./types.js').DetectSettings} DetectSettings
 * @typedef {import('./types.js').DetectReply} DetectReply
 * @typedef {import('./types.js').PlanView} PlanView
 * @typedef {import('./types.js').SharedMap} SharedMap
 * @typedef {import('./jobs.js').Endpoints} Endpoints
 */

/** @param {string} id */
const el = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

/** Above this many graph nodes the dense layers (visibility graph, forbidden paths) start off. */
export const DENSE_NODES = 300;

/** The panel's names and inputs for the scene fields the engine names in its errors (`field`). */
const FIELDS = /** @type {Record<string, [string, string]>} */ ({
  'vehicle.wheelbase_m': ['The wheelbase', 'v-wheelbase'],
  'vehicle.tread_m': ['The tread', 'v-tread'],
  'vehicle.max_steer_deg': ['The maximum steering angle', 'v-steer'],
  'vehicle.length_m': ['The body length', 'v-length'],
  'vehicle.width_m': ['The body width', 'v-width'],
  'vehicle.turn_angle_deg': ['The turning angle', 'v-turn'],
  scale_m_per_px: ['Metres per pixel', 'v-scale'],
  margin: ['The band', 'v-margin'],
});

/**
 * An engine error in the panel's words ("The maximum steering angle must be positive"),
 * from the field it names as data; the field's input is marked invalid until it is edited.
 * @param {import('./engine.js').EngineError} e
 */
function humanize(e) {
  const known = e.field ? FIELDS[e.field] : undefined;
  if (!known) return e.message;
  const input = document.getElementById(known[1]);
  input?.setAttribute('aria-invalid', 'true');
  input?.addEventListener('input', () => input.removeAttribute('aria-invalid'), { once: true });
  return e.reason ? `${known[0]} ${e.reason}` : e.message;
}

/** The detection panel's starting values: the engine's defaults (the CLI's too). @returns {DetectSettings} */
function defaultDetect() {
  const l = detectionLimits();
  return {
    k: l.k.default,
    c: l.c.default,
    radius: l.radius.default,
    tb: l.tb.default,
    threshold: l.threshold.default,
    obstacles: l.obstacles.default,
  };
}

export class App {
  /** @param {import('./engine.js').EngineApi} engine */
  constructor(engine) {
    this.engine = engine;
    this.limits = detectionLimits();
    this.canvas = /** @type {HTMLCanvasElement} */ (el('view'));
    this.ctx = /** @type {CanvasRenderingContext2D} */ (this.canvas.getContext('2d', { alpha: false }));
    this.view = new View();
    this.editor = new Editor((why) => this.edited(why));
    this.ui = {
      layers: startingLayers(),
      detect: defaultDetect(),
      fromImage: false,
    };
    /** Layers the user set by hand (a dense map does not turn those off). @type {Set<string>} */
    this.layersTouched = new Set();
    /** @type {PlanView|null} */ this.plan = null;
    /** @type {number[]} the start and goal `plan` was made for (x, y, x, y) */ this.planEnds = [];
    this.planner = new Planner({
      planned: (plan, req, ms) => this.planned(plan, req, ms),
      failed: (message, _req, error) => this.planFailed(message, error),
      slow: (since) => this.showPlanning(since),
      panicked: (message) => this.planPanicked(message),
    });
    /** Round-trip milliseconds of the last plans, newest last (see `frame`). @type {number[]} */
    this.roundTrips = [];
    /** Round-trip milliseconds of the plan that landed since the last frame (for frameTimes). @type {number|null} */
    this.landed = null;
    /** The next 'load' is a new map that gets its own history entry (Back returns to the one before). */
    this.newMap = false;
    this.jobs = new DetectionJobs({
      settings: () => this.ui.detect,
      version: () => this.editor.version,
      dragging: () => !!this.input.drag,
      use: (r, endpoints, again, from) => this.useDetection(r, endpoints, again, from),
      dropped: () => this.dropDetection(),
      failed: (m) => this.alert(m),
      progress: (t, f) => this.progress(t, f),
    });
    this.jobs.onIdle = () => this.redetect();
    /** @type {DetectionView|null} */ this.detection = null;
    /** Detections by image id, so undo across an image load brings its layers back. @type {Map<number, DetectionView>} */
    this.detections = new Map();
    /** @type {import('./editor.js').Hit|null} */ this.hover = null;
    /** Drawing hooks for teaching overlays (the Learn panel). @type {import('./render.js').Overlay[]} */
    this.overlays = [];
    /** The app's own overlays, drawn under the teaching one (maps.js: what blocks the way). @type {import('./render.js').Overlay[]} */
    this.baseOverlays = [];
    this.needCompute = false;
    this.needDraw = false;
    this.frameRequested = false;
    /** A map file being opened, until its first path is drawn (opening.js). @type {Opening|null} */
    this.opening = null;
    /** compute + draw milliseconds of recent frames (read by the browser benchmark). @type {number[]} */
    this.frameTimes = [];
    /** Main-thread milliseconds of each drag frame (apply the move, post it, draw). @type {number[]} */
    this.mainTimes = [];
    /** Time inside the worker of each plan that landed (ms). @type {number[]} */
    this.workerTimes = [];
    this.lastTimings = {
      plan: /** @type {number[]|null} */ (null),
      detect: /** @type {number[]|null} */ (null),
      frame: 0,
    };
    /** @type {import('./share.js').Follower|null} */ this.follower = null;
    /** Read again on every write: always the current map. @type {SharedMap} */
    this.shareState = {
      get scene() {
        return app.editor.scene;
      },
      get ui() {
        return app.uiState();
      },
    };
    const app = this;
    /** What share.js needs from the engine and the page. @type {import('./share.js').ShareApi} */
    this.shareApi = {
      decodeLink: (h) => engine.decodeLink(h),
      encodeLink: (s, u) => engine.encodeLink(s, u),
      checkCounts: (s) => engine.checkLinkCounts(s),
      alert: (m) => this.alert(m),
    };
    /** @type {unknown} */ this.teach = null;
    /** Called after every plan (the teaching panel listens). @type {(() => void)[]} */
    this.plannedHooks = [];
    /** Called when a new map opens (the teaching panel starts afresh). @type {(() => void)[]} */
    this.newMapHooks = [];
    /** @type {string|null} */ this.planError = null;
    /** The planning worker panicked and the map was planned once more since the last plan. */
    this.panicRetried = false;
    /** @type {ReturnType<typeof setTimeout>|undefined} */ this.alertTimer = undefined;
    /** @type {ReturnType<typeof setTimeout>|undefined} */ this.noticeTimer = undefined;
    /** @type {ReturnType<typeof setInterval>|undefined} */ this.planningTimer = undefined;
    this.fitted = false;
    this.dims = '';
    this.imageSeq = 0;
    /** The editor's version right after the last re-detection (consecutive ones share one undo step). */
    this.lastRedetect = -1;
    this.input = new Input(this);
    setupControls(this);
    this.observeSize();
    this.followTheme();
    io.setupIO(this);
    setupMaps(this);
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
    const t00 = performance.now();
    const dragged = this.input.flush();
    if (this.needCompute || dragged) this.compute();
    this.needCompute = false;
    this.needDraw = false;
    // A drag whose plans come back quickly is drawn when its plan lands, edit and path
    // together (drawing the edit now would show the old path across the moved shape, and
    // the worker's answer would wait behind this draw); slow plans show the edit at once,
    // and a plan that landed since the last draw is drawn now (a hand moving every frame
    // would otherwise never see one).
    if (dragged && this.landed === null && this.planner.busy() && this.typicalRoundTrip() <= QUICK_MS) {
      this.mainTimes.push(performance.now() - t00);
      this.showStatus();
      return;
    }
    const t0 = performance.now();
    this.render();
    const dt = performance.now() - t0;
    if (this.opening?.drawn(t0)) this.openEnded(true);
    if (dragged) this.mainTimes.push(performance.now() - t00);
    if (this.landed !== null) {
      // A plan landed: its round trip through the worker (compute + transfer) plus this draw.
      const total = this.landed + dt;
      this.frameTimes.push(total);
      if (this.frameTimes.length > 2000) this.frameTimes.splice(0, 1000);
      this.lastTimings.frame = total;
      this.landed = null;
    }
    this.showStatus();
  }

  /** A map file's open starts: it ends at its first path drawn (opening.js). */
  openStarts() {
    this.openEnded(); // an open before this one ends here
    this.opening = new Opening(() => this.follower?.push());
  }

  /** The open of a map file ended (its first path `drawn`: its link is written after that frame; refused, cancelled, edited). @param {boolean} [drawn] */
  openEnded(drawn = false) {
    this.opening?.end(drawn);
    this.opening = null;
  }

  /** Send the current map to the planning worker; the last good plan stays until it answers. */
  compute() {
    const s = this.editor.scene;
    this.planner.request({
      scene: s,
      ...planFlags(this.ui.layers),
      // Copied now: a drag moves the scene's ends before this plan lands.
      ends: s ? [s.start[0], s.start[1], s.goal[0], s.goal[1]] : [],
      shapes: this.editor.shapes,
    });
  }

  /**
   * The median of the last plans' round trips (Infinity before one): one slow plan does
   * not switch a quick drag to drawing every frame, which would slow the next plans too.
   */
  typicalRoundTrip() {
    const t = [...this.roundTrips].sort((a, b) => a - b);
    return t.length ? t[t.length >> 1] : Infinity;
  }

  /** A plan arrived from the worker. @param {PlanView} plan @param {import('./planner.js').PlanRequest} req @param {number} ms */
  planned(plan, req, ms) {
    this.plan = plan;
    this.opening?.planned();
    this.planEnds = req.ends ?? [];
    this.lastTimings.plan = plan.timings;
    this.landed = ms;
    this.roundTrips.push(ms);
    if (this.roundTrips.length > 8) this.roundTrips.shift();
    this.workerTimes.push(this.planner.workerMs);
    if (this.workerTimes.length > 2000) this.workerTimes.splice(0, 1000);
    if (this.mainTimes.length > 2000) this.mainTimes.splice(0, 1000);
    if (this.planError) this.alert('');
    this.planError = null;
    this.panicRetried = false;
    // A mesh's plan holds the path's own nodes: the graph layers would show the band's corners.
    this.calmDenseLayers(plan.graph === 'mesh' ? plan.inflated.xy.length / 2 + 2 : plan.nodes.length / 2);
    this.afterPlan();
  }

  /**
   * A whole new map: the last plan belongs to the one before, and its path would be drawn,
   * and its length named, over the new map until the worker answers. (An edit or a
   * re-detection of the same map keeps it: the path stays put while the hand moves.)
   */
  dropPlan() {
    this.plan = null;
    this.planEnds = [];
  }

  /**
   * The worker refused the map (the engine says why, and which field): the last good plan stays.
   * @param {string} message @param {import('./engine.js').EngineError} [error]
   */
  planFailed(message, error) {
    this.openEnded();
    this.planError = message;
    this.alert(`That shape cannot be planned: ${humanize(error ?? { message, field: null, reason: null })}`);
    this.afterPlan();
  }

  /**
   * The planning worker's engine panicked: say so with its message; the planner has already
   * started a fresh worker with this map, which plans it once more (not again if that
   * panics too: the user's next edit does).
   * @param {string} message
   */
  planPanicked(message) {
    this.openEnded();
    const retry = !this.panicRetried;
    this.panicRetried = true;
    this.alert(
      `The engine stopped on an internal error: ${message}. It was restarted with this map${retry ? '' : '; edit the map to plan again'}.`,
    );
    if (retry) this.requestCompute();
  }

  /**
   * The page's engine panicked (the Learn panel's, or a map being opened): a new one is
   * made with the map it held; a page reload is the fallback when even that fails.
   * @param {string} message
   */
  enginePanicked(message) {
    const ok = this.engine.revive();
    this.alert(
      `The engine stopped on an internal error: ${message}. ${ok ? 'It was restarted with this map.' : 'Reloading the page…'}`,
    );
    if (!ok) setTimeout(() => location.reload(), 3000);
  }

  afterPlan() {
    syncLayers(this); // a layer this plan has nothing for says so
    for (const cb of this.plannedHooks) {
      try {
        cb();
      } catch (e) {
        console.warn(e);
      }
    }
    this.redraw();
  }

  /** Resolves once the planner has answered for the latest map (tests and benchmarks). */
  async settled() {
    while (this.needCompute || this.frameRequested || this.planner.busy()) {
      await this.planner.idle();
      await new Promise((ok) => requestAnimationFrame(() => ok(undefined)));
    }
  }

  /**
   * Show or hide the "Planning…" line with its Cancel button.
   * @param {number|null} since when the slow plan was sent (null: it ended)
   */
  showPlanning(since) {
    const box = el('planning');
    clearInterval(this.planningTimer);
    box.hidden = since === null;
    if (since === null) return;
    const tick = () => {
      el('planning-text').textContent = `Planning… ${((performance.now() - since) / 1000).toFixed(1)} s`;
    };
    tick();
    this.planningTimer = setInterval(tick, 100);
  }

  /**
   * Stop a slow plan: the worker restarts holding this map, which stays as it is, without a
   * path (the last one was for the map before the change).
   */
  cancelPlan() {
    if (!this.planner.cancel()) return;
    this.openEnded();
    this.input.endDragQuietly();
    this.dropPlan();
    this.redraw();
    this.notice(
      'Planning cancelled: the map is kept, without a path. Edit it or move the start or goal to plan again.',
    );
  }

  /**
   * On a dense map the visibility graph and forbidden paths hide everything else: above
   * DENSE_NODES nodes they start off (unless the user set them), with a note saying so.
   * Asked when a map loads (its corners and ends, so that the first plan of a big map does
   * not build the whole graph only for a layer that then turns off) and after each plan.
   * @param {number} nodes
   */
  calmDenseLayers(nodes) {
    const note = el('dense-note');
    if (nodes <= DENSE_NODES) {
      note.textContent = '';
      return;
    }
    const off = DENSE_LAYERS.filter((id) => this.ui.layers[id] && !this.layersTouched.has(id));
    // The note written at the load names the plan's own count once it lands.
    if (!off.length && !note.textContent) return;
    for (const id of off) this.ui.layers[id] = false;
    if (off.length) syncControls(this);
    note.textContent = `${nodes} nodes: the visibility graph and forbidden paths start off on a map this dense (they would cover it). Turn them on under Layers.`;
  }

  render() {
    draw(this.ctx, this.view, {
      scene: this.editor.scene,
      plan: this.plan,
      detection: this.detection,
      layers: this.ui.layers,
      selected: this.editor.selected,
      hover: this.hover ?? this.input.item,
      draft: this.input.draft,
      draftCursor: this.input.draftCursor,
      overlays: this.overlays,
      sceneVersion: this.editor.shapes, // keeps the map's static layer while only the ends move
    });
  }

  /** The canvas's surroundings follow the page's light or dark theme. */
  followTheme() {
    const apply = () => {
      setStageColour(getComputedStyle(document.documentElement).getPropertyValue('--stage').trim());
      this.redraw();
    };
    matchMedia('(prefers-color-scheme: dark)').addEventListener('change', apply);
    apply();
  }

  observeSize() {
    const ro = new ResizeObserver(() => this.resize());
    ro.observe(this.canvas);
    this.resize();
  }

  resize() {
    const r = this.canvas.getBoundingClientRect();
    const dpr = Math.min(window.devicePixelRatio || 1, 3);
    const w = Math.max(1, Math.round(r.width)),
      h = Math.max(1, Math.round(r.height));
    const first = this.view.width <= 1;
    if (w === this.view.width && h === this.view.height && dpr === this.view.dpr) return;
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    this.view.width = w;
    this.view.height = h;
    this.view.dpr = dpr;
    if (first || this.fitted) this.fit();
    else this.redraw();
  }

  fit() {
    const s = this.editor.scene;
    if (!s) return;
    const bar = document.querySelector('.toolbar');
    const top = bar ? bar.getBoundingClientRect().bottom - this.canvas.getBoundingClientRect().top + 10 : 60;
    this.view.yUp = s.y_up === true; // the scene's orientation (the paper's figures: y up)
    // A map frames its known area (the engine's box of cells that are not unknown), not the
    // whole picture: a ROS map is mostly unknown border.
    this.view.fitBox(s.known ?? [0, 0, s.width, s.height], Math.max(20, top));
    this.fitted = true;
    this.redraw();
  }

  // ---- edits ---------------------------------------------------------------------------

  /** Called by the editor after every change. @param {string} why @returns {void} */
  edited(why) {
    this.ui.fromImage = this.editor.fromImage;
    // The selected item follows the editor's selection (an added obstacle, a delete, undo).
    const sel = this.editor.selected,
      it = this.input.item;
    if (sel < 0 && it && it.index >= 0) this.input.item = null;
    else if (sel >= 0 && (!it || it.index !== sel)) this.input.item = { kind: 'obstacle', index: sel };
    const pushed = why === 'load' && this.newMap && !!this.follower;
    // An edit or another map before an opened map's first path: its link goes into its own entry first.
    if (this.opening && !(why === 'load' && this.opening.fresh)) this.openEnded();
    if (why === 'load' && this.newMap) {
      this.dropPlan();
      // An opened map's link waits for its first path (opening.js).
      if (this.opening) this.opening.pushing = true;
      else this.follower?.push();
      for (const cb of this.newMapHooks) cb();
    }
    this.newMap = false;
    if (this.opening) this.opening.fresh = false;
    if (why === 'load' || why === 'undo' || why === 'redo') this.attachDetection();
    if (why === 'load') this.calmDenseLayers(nodesOf(this.editor.scene));
    // The panel shows the settings the restored map was detected with (no new detection:
    // they are the ones its image layers show).
    if ((why === 'undo' || why === 'redo') && this.editor.detect) this.ui.detect = { ...this.editor.detect };
    const s = this.editor.scene;
    const dims = `${s.width}x${s.height}`;
    if (why === 'load' || dims !== this.dims) this.fit(); // a new map, or undo back to one of another size
    this.dims = dims;
    if (why === 'settings') {
      // A setting the engine refuses (it says why, at once: set_scene checks the fields
      // without planning): keep the map the user had.
      try {
        this.engine.update(this.editor.scene);
      } catch (e) {
        if (this.editor.revertLast()) {
          this.alert(`${humanize(errorOf(e))}. The setting was not applied.`);
          return this.edited('revert');
        }
      }
    }
    if (why === 'load') {
      // Sent now, not at the next frame: the link's write (a microtask after this load)
      // then encodes while the worker plans, not before it is asked.
      this.compute();
      this.redraw();
    } else this.requestCompute();
    syncControls(this);
    showExampleOf(this);
    // A new map's link is written by push(), once.
    if (!pushed) this.follower?.schedule();
  }

  /** The image layers belong to the map they were detected from. */
  attachDetection() {
    this.detection = this.detections.get(this.editor.imageId) ?? null;
  }

  /**
   * Select obstacle i (-1: none) and remember the item (a corner of it, start or goal).
   * @param {number} i @param {import('./editor.js').Hit|null} [item] defaults to the obstacle
   */
  select(i, item) {
    this.editor.selected = i;
    this.input.item = item !== undefined ? item : i >= 0 ? { kind: 'obstacle', index: i } : null;
    syncButtons(this.input.host);
    syncItems(this);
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
    this.layersTouched.add(id);
    if (id === 'forbidden' || id === 'visibility') this.requestCompute();
    else this.redraw();
    this.follower?.schedule();
  }

  /**
   * The radius a click (no drag) gives, in the scene's units: the panel's value, but at
   * most a tenth of the map's smaller side (40 is a fine size in pixels, not on the paper's
   * 25 × 25 units).
   */
  regularRadius() {
    const v = /** @type {number} */ (readField('reg-radius')); // px (the field shows the map's unit)
    const s = this.editor.scene;
    const cap = s ? Math.min(s.width, s.height) / 10 : 40;
    return Math.min(v > 0 ? v : 40, cap);
  }

  /** A regular polygon about c, its first corner at the top of the screen (y up or down). @param {number[]} c @param {number} r */
  regularAt(c, r) {
    const n = Math.min(
      24,
      Math.max(3, Math.round(/** @type {HTMLInputElement} */ (el('reg-sides')).valueAsNumber || 6)),
    );
    const yUp = this.editor.scene?.y_up === true;
    return regularPolygon(c[0], c[1], r, n, yUp).map((q) => this.editor.clamp(q));
  }

  /** The view settings a share link carries (the codec's UI JSON). */
  uiState() {
    return { layers: { ...this.ui.layers }, detect: { ...this.ui.detect }, fromImage: this.ui.fromImage };
  }

  /** Start following edits into the URL hash (share.js), and load a link pasted into it. */
  startSharing() {
    this.follower = share.followEdits(this.shareState, this.shareApi);
    share.watchHash(this.shareApi, (map) => this.openShared(map));
  }

  /**
   * Load a shared map: its layers and detection settings, then the map itself.
   * @param {{scene: Scene, ui: Partial<import('./types.js').UiState>}} restored
   * @param {boolean} undoable false at boot
   */
  openShared(restored, undoable = true) {
    const ui = restored.ui && typeof restored.ui === 'object' ? restored.ui : {};
    for (const [k, v] of Object.entries(ui.layers ?? {}))
      if (k in this.ui.layers && typeof v === 'boolean') this.ui.layers[k] = v;
    if (ui.detect) this.ui.detect = sharedDetect(ui.detect, this.limits, this.ui.detect); // the settings table's ranges
    this.dropPlan();
    this.editor.load(restored.scene, !!ui.fromImage, undoable, 0, ui.fromImage ? this.ui.detect : null);
    for (const cb of this.newMapHooks) cb(); // a shared map (a link, Back or Forward) is a new map too
    // The load named the example when the link holds one unchanged (Back to Figure 9).
    if (/** @type {HTMLSelectElement} */ (el('example')).value === 'custom')
      el('example-note').textContent = 'A shared map. Drag anything to edit it.';
  }

  // ---- maps ----------------------------------------------------------------------------

  /** @param {string} id */
  async loadExample(id) {
    const ex = exampleById(id);
    if (!ex) return;
    el('example-note').textContent = ex.note;
    this.newMap = true;
    if (ex.scene) {
      this.editor.load(cloneScene(ex.scene), false);
      return;
    }
    if (ex.image) {
      const { width, height, polygons } = ex.image;
      const xy = new Float64Array(polygons.flat(2));
      const offsets = new Uint32Array(polygons.length + 1);
      let n = 0;
      polygons.forEach((p, i) => {
        n += p.length;
        offsets[i + 1] = n;
      });
      const rgba = this.engine.renderPolygons(xy, offsets, width, height, true);
      await this.detectImage({ type: 'rgba', rgba, width, height }, IMAGE_ENDPOINTS[id]);
    }
  }

  /**
   * Detect in the worker and turn the result into the map (jobs.js runs the job).
   * @param {import('./jobs.js').JobMessage} msg @param {Endpoints} [endpoints]
   * @param {{source:number}} [again] re-detection in this source's pixels with the current settings
   */
  detectImage(msg, endpoints, again) {
    return this.jobs.run(msg, endpoints, again);
  }

  /** The image progress box (null hides it). @param {string|null} text @param {number} [fraction] */
  progress(text, fraction = 0) {
    const bar = el('progress');
    bar.hidden = text === null;
    if (text === null) return;
    el('progress-text').textContent = text;
    /** @type {HTMLProgressElement} */ (bar.querySelector('progress')).value = fraction;
  }

  /** The map was edited while a re-detection ran (detection.js). */
  dropDetection() {
    dropDetection(this);
  }

  /** A detection arrived: it becomes the map (detection.js). @param {DetectReply} r @param {Endpoints|undefined} endpoints @param {boolean} keepEnds @param {import('./jobs.js').JobOrigin} from */
  useDetection(r, endpoints, keepEnds, from) {
    useDetection(this, r, endpoints, keepEnds, from);
  }

  /** Detect again with the panel's settings (detection.js). */
  redetect() {
    redetect(this);
  }

  /**
   * Files chosen or dropped together: map files (a PGM with its YAML) open as one map,
   * anything else one file at a time (the first).
   * @param {File[]} files
   */
  async openFiles(files) {
    // A YAML keeps every file: it may name a PNG or JPEG as its image.
    const yaml = files.some((f) => /\.ya?ml$/i.test(f.name));
    if (files.some(isMapFile)) return openMapFiles(this, yaml ? files : files.filter(isMapFile));
    if (files[0]) return this.openFile(files[0]);
  }

  /** @param {File|Blob} file */
  async openFile(file) {
    const name = /** @type {File} */ (file).name ?? '';
    if (isMapFile(/** @type {File} */ (file))) return openMapFiles(this, [/** @type {File} */ (file)]);
    if (/\.json$/i.test(name) || file.type === 'application/json') return io.openSceneFile(this, file);
    if (/\.svg$/i.test(name) || file.type === 'image/svg+xml') return io.openSvgFile(this, file);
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
    if (text)
      this.alertTimer = setTimeout(() => {
        el('alert').textContent = '';
      }, 9000);
  }

  /** @param {string} text */
  notice(text) {
    el('notice').textContent = text;
    clearTimeout(this.noticeTimer);
    if (text)
      this.noticeTimer = setTimeout(() => {
        el('notice').textContent = '';
      }, 8000);
  }

  /** @param {string} text */
  hint(text) {
    el('hint').textContent = text;
  }

  showStatus() {
    showStatus(this);
  }
}

/** The shell's globals the tests and benchmarks read. @typedef {Window & {turnpath?: App, turnpathFirstPaint?: number, turnpathReadyAt?: number}} ShellWindow */

async function boot() {
  const t0 = performance.now();
  const win = /** @type {ShellWindow} */ (window);
  let engine;
  try {
    engine = await loadEngine();
  } catch (e) {
    el('summary').textContent = 'The engine could not start.';
    el('alert').textContent =
      `This browser could not start turnpath’s engine (${messageOf(e)}). Try a current Chrome, Firefox or Safari.`;
    return;
  }
  const app = new App(engine);
  win.turnpath = app;
  // A panic of the page's engine, wherever it is read (messageOf, panicOf), is shown and
  // the engine replaced; one nobody caught is read here.
  onPanic((message) => app.enginePanicked(message));
  window.addEventListener('error', (ev) => panicOf(ev.error));
  window.addEventListener('unhandledrejection', (ev) => panicOf(ev.reason));
  const restored = location.hash.length > 1 ? share.readHash(app.shareApi) : null;
  if (restored && restored.scene) {
    app.openShared(restored, false);
  } else {
    const ex = EXAMPLES[0];
    el('example-note').textContent = ex.note;
    if (ex.scene) app.editor.load(cloneScene(ex.scene), false, false);
  }
  app.frame();
  await app.settled();
  /** First useful paint: engine loaded, default map planned and drawn. */
  win.turnpathFirstPaint = performance.now() - t0;
  /** Since navigation start (the benchmark's "first useful paint"). */
  win.turnpathReadyAt = performance.now();
  app.startSharing();
  registerServiceWorker();
  try {
    mountTeach(app, await loadOptional('./teach/index.js'));
  } catch (e) {
    console.warn('turnpath: the teaching panel could not start:', e);
  }
  document.documentElement.dataset.ready = 'true';
}

boot();
