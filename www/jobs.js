// @ts-check
// The detection jobs: one vision worker, requests numbered so that only the newest result
// lands, and the re-detection state machine (at most one job in the worker; a settings
// change while one runs waits for it, and is dropped if the map is edited after it).
import { messageOf } from './engine.js';

/**
 * @typedef {import('./types.js').DetectSettings} DetectSettings
 * @typedef {import('./types.js').DetectReply} DetectReply
 * @typedef {import('./types.js').Point} Point
 * @typedef {import('./engine.js').DetectOptionsJson} DetectOptionsJson
 * @typedef {{type:'file', file:Blob} | {type:'rgba', rgba:Uint8Array, width:number, height:number}
 *   | {type:'redetect'} | {type:'debug-panic-job', message:string}} JobMessage  (the last: the tests' panic)
 * @typedef {{start:Point, goal:Point}} Endpoints
 * @typedef {{source:number, key:string, settings:DetectSettings}} JobOrigin  the image's source id and
 *   the settings used (as the engine's options JSON and as the panel's)
 * @typedef {{
 *   settings: () => DetectSettings,
 *   version: () => number,
 *   dragging: () => boolean,
 *   use: (r: DetectReply, endpoints: Endpoints|undefined, again: boolean, from: JobOrigin) => void,
 *   dropped: () => void,
 *   failed: (message: string) => void,
 *   progress: (text: string|null, fraction?: number) => void,
 * }} JobHost  what the app lends the jobs
 */

/** The detection settings as the engine's options JSON. @param {DetectSettings} d @returns {DetectOptionsJson} */
export function detectOptions(d) {
  /** @type {DetectOptionsJson} */
  const o = {
    k: d.k,
    c: d.c,
    radius: d.radius,
    obstacles: d.obstacles === 'light' ? 'light' : 'dark',
    threshold: typeof d.threshold === 'number' ? d.threshold : 'otsu',
  };
  if (d.tb != null) o.tb = d.tb;
  if (d.kind === 'map' || d.kind === 'photo') o.kind = d.kind; // else the engine's rule
  return o;
}

export class DetectionJobs {
  /** @param {JobHost} host */
  constructor(host) {
    this.host = host;
    /** @type {Worker|null} */ this.worker = null;
    this.requestSeq = 0;
    /** @type {Map<number, {resolve:(v:DetectReply)=>void, reject:(e:Error)=>void}>} */
    this.pending = new Map();
    /** Jobs in the worker; a settings change while one runs waits for it. */
    this.running = 0;
    this.wanted = false;
    /** The editor's version when the waiting change was made: an edit after it cancels it. */
    this.wantedAt = 0;
    /** Images get a source id; the worker keeps the pixels of the last one it read. */
    this.sourceSeq = 0;
    this.workerSource = 0;
    /** Settings that already failed on a source: not sent again. */
    this.failed = { source: 0, key: '' };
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
      if (m.type === 'progress') this.host.progress(m.text, m.fraction);
      else {
        this.pending.delete(m.id);
        if (m.panic) this.replaceWorker();
        if (m.type === 'error')
          p.reject(new Error(m.panic ? `${m.message}. The image worker was restarted` : m.message));
        else p.resolve(m);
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
   * The worker's engine panicked (it is unusable now): the next job starts a fresh worker,
   * which holds no pixels, so a re-detection sends the image again (detection.js).
   */
  replaceWorker() {
    this.worker?.terminate();
    this.worker = null;
    this.workerSource = 0;
  }

  /**
   * Run detection in the worker and hand the result to the app. On failure the map stays
   * and the app alerts.
   * @param {JobMessage} msg
   * @param {Endpoints} [endpoints]
   * @param {{source:number}} [again] re-detection in this source's pixels with the current settings
   */
  async run(msg, endpoints, again) {
    const id = ++this.requestSeq;
    const source = again ? again.source : ++this.sourceSeq;
    const settings = { ...this.host.settings() };
    const options = detectOptions(settings);
    const key = JSON.stringify(options);
    // A re-detection replaces the map; an edit made meanwhile must not be lost.
    const version = this.host.version();
    const worker = this.getWorker();
    const big =
      (msg.type === 'file' && msg.file.size > 500_000) || (msg.type === 'rgba' && msg.width * msg.height > 2_000_000);
    if (big) this.host.progress('Reading the image…', 0.02);
    /** @type {Promise<DetectReply>} */
    const result = new Promise((resolve, reject) => this.pending.set(id, { resolve, reject }));
    const transfer = msg.type === 'rgba' ? [msg.rgba.buffer] : [];
    this.running++;
    worker.postMessage({ ...msg, id, source, options }, transfer);
    try {
      const r = await result;
      if (id !== this.requestSeq) return; // a newer request superseded this one
      if (again && (this.host.version() !== version || this.host.dragging())) {
        if (!(this.wanted && this.wantedAt === this.host.version())) this.host.dropped();
        return;
      }
      // A change that waits for this job was made on the map this result replaces: it
      // still applies to the new map.
      const wanted = this.wanted && this.wantedAt === this.host.version();
      this.host.use(r, endpoints, !!again, { source, key, settings });
      if (wanted) this.wantedAt = this.host.version();
    } catch (e) {
      if (again) this.failed = { source, key };
      if (id === this.requestSeq) this.host.failed(messageOf(e));
    } finally {
      if (id === this.requestSeq) this.host.progress(null);
      this.running--;
      // Settings changed while the worker was busy: detect once more with the latest ones,
      // unless the map was edited after that change (it was meant for the map before).
      if (this.running === 0 && this.wanted) {
        if (this.wantedAt === this.host.version()) this.onIdle?.();
        else this.wanted = false;
      }
    }
  }

  /**
   * Whether a re-detection may start now; if a job runs, remember the wish (the latest
   * settings run when it ends, through `onIdle`).
   */
  mayStart() {
    if (this.running > 0) {
      this.wanted = true;
      this.wantedAt = this.host.version();
      return false;
    }
    this.wanted = false;
    return true;
  }

  /**
   * The tests' hook: a job during which the vision worker's engine panics with `message`,
   * answered as a detection's panic is (the worker replaced, the app told, the map kept).
   * @param {string} message
   */
  debugPanic(message) {
    return this.run({ type: 'debug-panic-job', message });
  }

  /** @type {(() => void) | undefined} called when a waiting re-detection may run */
  onIdle = undefined;
}
