// @ts-check
// A map file being opened, from its load to its first path drawn: the last of the open's
// phases (phases.js: the plan landed → its frame, the draws) and the map's link, which is
// written once that path is shown (share.js `push`: the link's deflate of a few thousand
// corners held the main thread while the path came back from the planning worker, and then
// the frame that drew it).
import { measured } from './phases.js';

export class Opening {
  /** @param {() => void} push writes the map's link as a history entry */
  constructor(push) {
    this.push = push;
    /** When its first plan landed (NaN until then). */
    this.landed = NaN;
    /** The map was drawn before its path. */
    this.bare = false;
    /** Its link waits to be written. */
    this.pushing = false;
    /** Until its own load (another load or an edit before its path ends it). */
    this.fresh = true;
  }

  /** A plan landed (the first is the map's). */
  planned() {
    if (Number.isNaN(this.landed)) this.landed = performance.now();
  }

  /**
   * A frame drew the map (its draw began at `t0`): true when that was the first path
   * drawn, which ends the open.
   * @param {number} t0
   */
  drawn(t0) {
    if (Number.isNaN(this.landed)) {
      // The map drawn while the worker plans (it holds the main thread if the plan lands meanwhile).
      if (!this.bare) measured('open: the map drawn before its path (app.render)', t0);
      this.bare = true;
      return false;
    }
    measured('open: the plan landed → its frame', this.landed, undefined, t0);
    measured('open: the first draw with the path (app.render)', t0);
    return true;
  }

  /**
   * The open ended (its path drawn, refused, cancelled, or the map edited): its link is
   * written; `later`, in a task after this one (the frame that drew the path is shown
   * first: the link's deflate of a 512-cell city held that frame 100–200 ms).
   * @param {boolean} [later]
   */
  end(later = false) {
    if (this.pushing) {
      if (later) setTimeout(this.push, 0);
      else this.push();
    }
    this.pushing = false;
  }
}
