// @ts-check
// Pointer (mouse, touch, pen), wheel and keyboard gestures on the map canvas. Pointer
// moves are only recorded here; the app applies the latest one in its animation frame.
// The keyboard reaches every item: N / Shift+N step through start, goal and obstacles,
// C / Shift+C through the selected obstacle's corners, arrows move the item.
import { openKeys, performKey, keyOf } from './actions.js';
import { cursorText } from './maps.js';
import { nudgeText, obstacleLabel } from './units.js';
import { outerRing } from './engine.js';

/**
 * @typedef {import('./editor.js').Hit} Hit
 * @typedef {import('./editor.js').Origin} Origin
 * @typedef {{hit:Hit, origin:Origin, down:number[], pushed:boolean}} Drag
 * @typedef {import('./main.js').App} App
 */

/**
 * What the map's pointer and keys read and call (main.js's App is one): the canvas and
 * its view, the editor's hit tests and edits, the hover and the selection, the hint line,
 * notices, and the few app commands the keys run.
 * @typedef {Pick<App, 'canvas' | 'hover' | 'hint' | 'notice' | 'redraw' | 'select' | 'requestCompute' |
 *   'regularAt' | 'regularRadius' | 'edited' | 'undo' | 'redo' | 'fit'> & {
 *   view: Pick<import('./view.js').View, 'toWorld' | 'scale' | 'zoomAt' | 'pan' | 'width' | 'height'>,
 *   editor: Pick<import('./editor.js').Editor, 'scene' | 'selected' | 'hitTest' | 'deleteVertex' |
 *     'insertVertexNear' | 'originOf' | 'clamp' | 'push' | 'moveTo' | 'addObstacle' | 'nudge' |
 *     'deleteSelected' | 'canUndo' | 'canRedo'>,
 * }} InputHost
 */

const HANDLE_PX = 9;

export class Input {
  /** @param {InputHost} app */
  constructor(app) {
    this.app = app;
    this.canvas = app.canvas;
    /** The selected item (keyboard or last pressed): arrows move it, Delete removes it. @type {Hit|null} */
    this.item = null;
    /** @type {'move'|'polygon'|'regular'} */ this.tool = 'move';
    /** @type {Map<number, number[]>} */ this.pointers = new Map();
    /** @type {Drag|null} */ this.drag = null;
    /** @type {number[]|null} screen point of a pan in progress */ this.panFrom = null;
    /** @type {{dist:number, mid:number[]}|null} */ this.pinch = null;
    /** @type {number[]|null} latest world point of a drag, applied in the next frame */ this.pending = null;
    /** @type {number[][]|null} */ this.draft = null;
    /** @type {number[]|null} */ this.draftCursor = null;
    /** @type {number[]|null} */ this.regularCentre = null;
    /** @type {number[]|null} */ this.downAt = null;
    this.moved = false;
    /** What the action table (actions.js) acts on. @type {import('./actions.js').ActionHost} */
    this.host = this.actionHost();
    this.bind();
  }

  /** @param {PointerEvent | WheelEvent | MouseEvent} e */
  local(e) {
    const r = this.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  /** @param {'move'|'polygon'|'regular'} tool */
  setTool(tool) {
    if (this.tool === 'polygon' && tool !== 'polygon') this.cancelDraft();
    this.tool = tool;
    this.canvas.className = tool === 'move' ? '' : 'crosshair';
    for (const b of document.querySelectorAll('[data-tool]')) {
      b.setAttribute('aria-pressed', String(b.getAttribute('data-tool') === tool));
    }
    this.app.hint(
      tool === 'polygon'
        ? 'Click the corners; click the first corner or press Enter to finish, Esc to cancel.'
        : tool === 'regular'
          ? 'Press at the centre and drag out the radius (or just click for the set radius).'
          : '',
    );
    this.app.redraw();
  }

  cancelDraft() {
    this.draft = null;
    this.draftCursor = null;
    this.regularCentre = null;
    this.app.redraw();
  }

  finishDraft() {
    const d = this.draft;
    this.draft = null;
    this.draftCursor = null;
    if (d && d.length >= 3) this.app.editor.addObstacle(d);
    this.app.redraw();
  }

  bind() {
    const c = this.canvas;
    c.addEventListener('pointerdown', (e) => this.onDown(e));
    c.addEventListener('pointermove', (e) => this.onMove(e));
    c.addEventListener('pointerup', (e) => this.onUp(e));
    c.addEventListener('pointercancel', (e) => this.onUp(e));
    c.addEventListener('pointerleave', () => {
      if (!this.pointers.size && this.app.hover) {
        this.app.hover = null;
        if (this.tool === 'move') this.app.hint('');
        this.app.redraw();
      }
    });
    c.addEventListener('dblclick', (e) => {
      if (this.tool === 'polygon') {
        e.preventDefault();
        this.finishDraft();
        return;
      }
      if (this.tool !== 'move') return;
      // Double-click a corner to remove it, an edge to add one.
      const [x, y] = this.local(e);
      const w = this.app.view.toWorld(x, y);
      const tol = HANDLE_PX / this.app.view.scale;
      const hit = this.app.editor.hitTest(w, tol);
      if (hit && hit.kind === 'vertex' && hit.vertex !== undefined) this.app.editor.deleteVertex(hit.index, hit.vertex);
      else this.app.editor.insertVertexNear(w, tol);
    });
    c.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        const [x, y] = this.local(e);
        const dy = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaY;
        this.app.view.zoomAt(x, y, Math.exp(-dy * 0.0015));
        this.app.redraw();
      },
      { passive: false },
    );
    c.addEventListener('contextmenu', (e) => e.preventDefault());
    window.addEventListener('keydown', (e) => this.onKey(e));
  }

  /** @param {PointerEvent} e */
  onDown(e) {
    if (e.button !== 0 && e.pointerType === 'mouse' && e.button !== 1) return;
    this.canvas.focus({ preventScroll: true });
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      /* synthetic or already released pointer */
    }
    const p = this.local(e);
    this.pointers.set(e.pointerId, p);
    if (this.pointers.size === 2) {
      // Second finger: stop whatever one finger was doing and pinch instead.
      this.endDrag();
      this.panFrom = null;
      this.regularCentre = null;
      const [a, b] = [...this.pointers.values()];
      this.pinch = { dist: Math.hypot(a[0] - b[0], a[1] - b[1]), mid: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2] };
      return;
    }
    if (this.pointers.size > 2) return;
    this.downAt = p;
    this.moved = false;
    const w = this.app.view.toWorld(p[0], p[1]);
    if (e.button === 1) {
      this.panFrom = p;
      return;
    }
    if (this.tool === 'move') {
      const hit = this.app.editor.hitTest(w, this.tolerance(e));
      if (hit) {
        this.drag = { hit, origin: this.app.editor.originOf(hit), down: w, pushed: false };
        this.item = hit;
        if (hit.kind === 'vertex' || hit.kind === 'obstacle') this.app.select(hit.index);
        else this.app.select(-1, hit);
        this.canvas.className = 'grabbing';
      } else {
        this.panFrom = p;
        this.canvas.className = 'grabbing';
      }
    } else if (this.tool === 'regular') {
      this.regularCentre = this.app.editor.clamp(w);
    }
  }

  /** @param {PointerEvent} e */
  tolerance(e) {
    return (e.pointerType === 'touch' ? HANDLE_PX * 2 : HANDLE_PX) / this.app.view.scale;
  }

  /** @param {PointerEvent} e */
  onMove(e) {
    const p = this.local(e);
    if (!this.pointers.has(e.pointerId)) {
      this.hover(e, p);
      return;
    }
    this.pointers.set(e.pointerId, p);
    if (this.downAt && Math.hypot(p[0] - this.downAt[0], p[1] - this.downAt[1]) > 3) this.moved = true;
    if (this.pinch && this.pointers.size >= 2) {
      const [a, b] = [...this.pointers.values()];
      const dist = Math.hypot(a[0] - b[0], a[1] - b[1]);
      const mid = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
      const v = this.app.view;
      v.pan(mid[0] - this.pinch.mid[0], mid[1] - this.pinch.mid[1]);
      if (this.pinch.dist > 0) v.zoomAt(mid[0], mid[1], dist / this.pinch.dist);
      this.pinch = { dist, mid };
      this.app.redraw();
      return;
    }
    const w = this.app.view.toWorld(p[0], p[1]);
    if (this.drag) {
      if (!this.moved) return;
      this.pending = w;
      this.app.requestCompute();
    } else if (this.panFrom) {
      this.app.view.pan(p[0] - this.panFrom[0], p[1] - this.panFrom[1]);
      this.panFrom = p;
      this.app.redraw();
    } else if (this.regularCentre) {
      const r = Math.hypot(w[0] - this.regularCentre[0], w[1] - this.regularCentre[1]);
      this.draft = this.app.regularAt(this.regularCentre, r);
      this.app.redraw();
    }
  }

  /** @param {PointerEvent} e @param {number[]} p */
  hover(e, p) {
    const w = this.app.view.toWorld(p[0], p[1]);
    if (this.tool === 'polygon') {
      this.draftCursor = this.draft ? this.app.editor.clamp(w) : null;
      if (this.draft) this.app.redraw();
      return;
    }
    if (this.tool !== 'move') return;
    const hit = this.app.editor.hitTest(w, this.tolerance(e));
    const before = JSON.stringify(this.app.hover);
    this.app.hover = hit;
    this.canvas.className = hit ? (hit.kind === 'obstacle' ? 'grab' : 'pointer') : '';
    if (JSON.stringify(hit) !== before) this.app.redraw();
    // Compared as text: after a drag the same item has new coordinates. Over nothing on a
    // map with a frame: where the cursor is, in metres.
    this.app.hint(this.describe(hit) || cursorText(this.app, w));
  }

  /** What the pointer is over, in words (shown in the hint bar). @param {Hit|null} hit */
  describe(hit) {
    if (!hit) return '';
    const s = this.app.editor.scene;
    if (hit.index >= s.obstacles.length) return '';
    if (hit.kind === 'vertex' && !outerRing(s.obstacles[hit.index])[hit.vertex ?? -1]) return '';
    const xy = (/** @type {number[]} */ p) => `(${p[0].toFixed(1)}, ${p[1].toFixed(1)})`;
    const m = (/** @type {number[]} */ p) => {
      const t = cursorText(this.app, p);
      return t ? ` ${t}` : ` ${xy(p)}`;
    };
    if (hit.kind === 'start') return `Start${m(s.start)}: drag to move`;
    if (hit.kind === 'goal') return `Goal${m(s.goal)}: drag to move`;
    if (hit.kind === 'vertex' && hit.vertex !== undefined) {
      return `${obstacleLabel(hit.index)}, corner ${hit.vertex + 1}${m(outerRing(s.obstacles[hit.index])[hit.vertex])}: drag to move, double-click to remove`;
    }
    return `${obstacleLabel(hit.index)} (${outerRing(s.obstacles[hit.index]).length} corners): drag to move, Delete to remove`;
  }

  /** Apply the latest drag position (called by the app at the start of its frame). */
  flush() {
    const d = this.drag,
      w = this.pending;
    this.pending = null;
    if (!d || !w) return false;
    if (!d.pushed) {
      this.app.editor.push();
      d.pushed = true;
    }
    this.app.editor.moveTo(d.hit, d.origin, [w[0] - d.down[0], w[1] - d.down[1]]);
    this.app.hint(this.describe(d.hit));
    return true;
  }

  /** Stop a drag without applying its last move (a cancelled plan undoes it). */
  endDragQuietly() {
    this.drag = null;
    this.pending = null;
    this.panFrom = null;
    this.canvas.className = '';
  }

  /** Select an item (keyboard, the panel's list), or nothing. @param {Hit|null} hit */
  selectItem(hit) {
    const s = this.app.editor.scene;
    if (hit && hit.index >= s.obstacles.length) hit = null;
    this.item = hit;
    this.app.select(hit && (hit.kind === 'obstacle' || hit.kind === 'vertex') ? hit.index : -1, hit);
    // The tip for the device in hand: keys with a keyboard, a finger on a touch screen.
    const how = matchMedia('(hover: none) and (pointer: coarse)').matches
      ? ': drag it with one finger'
      : `: arrows move it ${nudgeText(s)}`;
    this.app.hint(hit ? this.describe(hit).replace(/: drag.*$/, how) : '');
  }

  /** Step the selection through start, goal and the obstacles. @param {number} dir +1 or -1 */
  stepItem(dir) {
    const s = this.app.editor.scene;
    const n = 2 + s.obstacles.length;
    const it = this.item;
    const at = !it ? -1 : it.kind === 'start' ? 0 : it.kind === 'goal' ? 1 : 2 + it.index;
    const next = at < 0 ? (dir > 0 ? 0 : n - 1) : (at + dir + n) % n;
    this.selectItem(
      next === 0
        ? { kind: 'start', index: -1 }
        : next === 1
          ? { kind: 'goal', index: -1 }
          : { kind: 'obstacle', index: next - 2 },
    );
  }

  /** Step through the corners of the selected obstacle. @param {number} dir */
  stepCorner(dir) {
    const it = this.item;
    if (!it || it.index < 0) return false;
    const m = outerRing(this.app.editor.scene.obstacles[it.index]).length;
    const v = it.kind === 'vertex' && it.vertex !== undefined ? (it.vertex + dir + m) % m : dir > 0 ? 0 : m - 1;
    this.selectItem({ kind: 'vertex', index: it.index, vertex: v });
    return true;
  }

  /** Remove the selected corner or obstacle (start and goal stay). */
  deleteItem() {
    const it = this.item;
    const ed = this.app.editor;
    if (it && it.kind === 'vertex' && it.vertex !== undefined) {
      if (!ed.deleteVertex(it.index, it.vertex)) {
        this.app.notice('An obstacle keeps at least three corners: delete the obstacle instead.');
        return true;
      }
      this.selectItem({ kind: 'obstacle', index: it.index });
      return true;
    }
    if (it && (it.kind === 'start' || it.kind === 'goal')) {
      this.app.notice(`The ${it.kind} cannot be removed; move it with the arrow keys.`);
      return true;
    }
    const done = ed.deleteSelected();
    if (done) this.selectItem(null);
    return done;
  }

  endDrag() {
    if (this.drag) {
      this.flush();
      if (this.drag.pushed) this.app.edited('drag');
    }
    this.drag = null;
  }

  /** @param {PointerEvent} e */
  onUp(e) {
    if (!this.pointers.has(e.pointerId)) return;
    const p = this.local(e);
    this.pointers.delete(e.pointerId);
    if (this.pinch) {
      if (this.pointers.size < 2) this.pinch = null;
      return;
    }
    const w = this.app.view.toWorld(p[0], p[1]);
    if (this.tool === 'move') {
      const wasDrag = this.drag;
      this.endDrag();
      if (this.panFrom && !this.moved) this.app.select(-1);
      if (wasDrag && !this.moved && wasDrag.hit.kind !== 'start' && wasDrag.hit.kind !== 'goal')
        this.app.select(wasDrag.hit.index);
      this.panFrom = null;
      this.canvas.className = '';
      this.hover(e, p);
    } else if (this.tool === 'polygon') {
      if (e.type === 'pointercancel') return;
      const q = this.app.editor.clamp(w);
      this.draft ??= [];
      const first = this.draft[0];
      if (this.draft.length >= 3 && first && Math.hypot(first[0] - q[0], first[1] - q[1]) * this.app.view.scale < 10) {
        this.finishDraft();
        return;
      }
      const last = this.draft[this.draft.length - 1];
      if (!last || Math.hypot(last[0] - q[0], last[1] - q[1]) * this.app.view.scale > 2)
        this.draft.push(q.map((/** @type {number} */ v) => Math.round(v * 100) / 100));
      this.app.redraw();
    } else if (this.tool === 'regular' && this.regularCentre) {
      const c = this.regularCentre;
      const r = this.moved ? Math.hypot(w[0] - c[0], w[1] - c[1]) : this.app.regularRadius();
      this.regularCentre = null;
      this.draft = null;
      // At least 3 screen pixels across, in the scene's units (the paper's are ~20 px each).
      if (r * this.app.view.scale > 3) this.app.editor.addObstacle(this.app.regularAt(c, r));
      this.app.redraw();
    }
    this.downAt = null;
  }

  /** The few things the map's actions need (actions.js). @returns {import('./actions.js').ActionHost} */
  actionHost() {
    const app = this.app;
    return {
      undo: () => app.undo(),
      redo: () => app.redo(),
      canUndo: () => app.editor.canUndo(),
      canRedo: () => app.editor.canRedo(),
      zoom: (f) => {
        app.view.zoomAt(app.view.width / 2, app.view.height / 2, f);
        app.redraw();
      },
      fit: () => app.fit(),
      pan: (dx, dy) => {
        app.view.pan(dx, dy);
        app.redraw();
      },
      setTool: (t) => this.setTool(t),
      drafting: () => this.tool === 'polygon' && !!this.draft?.length,
      finishDraft: () => {
        if (this.tool !== 'polygon') return false;
        this.finishDraft();
        return true;
      },
      popDraft: () => {
        this.draft?.pop();
        app.redraw();
        return true;
      },
      cancel: () => {
        this.cancelDraft();
        this.setTool('move');
        this.selectItem(null);
      },
      stepItem: (dir) => this.stepItem(dir),
      stepCorner: (dir) => this.stepCorner(dir),
      nudge: (dx, dy) => {
        if (!this.item || !app.editor.nudge(this.item, dx, dy)) return false;
        app.hint(this.describe(this.item).replace(/: drag.*$/, ''));
        return true;
      },
      deleteItem: () => this.deleteItem(),
      hasSelection: () => !!this.item || app.editor.selected >= 0,
      showKeys: openKeys,
    };
  }

  /** A key on the page: the action table's, unless a field or the key sheet has the focus. @param {KeyboardEvent} e */
  onKey(e) {
    const t = /** @type {HTMLElement} */ (e.target);
    // The key sheet (a modal dialog) has its own keys: Esc closes it.
    if (t?.closest?.('dialog')) return;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
    if (performKey(keyOf(e), this.host, t === this.canvas)) e.preventDefault();
  }
}
