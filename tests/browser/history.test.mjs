// The editor's undo history (www/editor.js) under Node, no browser: undo and redo over
// random edit sequences give back every earlier map exactly (its JSON, key order
// included), checked against a list of the maps seen, and the history of 200 edits on a
// big map holds what changed, not copies of the map.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Editor, NUDGE_BURST_MS } from '../../www/editor.js';

/** A small seeded generator (mulberry32). @param {number} seed */
function rng(seed) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  return {
    next,
    int: (/** @type {number} */ n) => Math.floor(next() * n),
    pick: (a) => a[Math.floor(next() * a.length)],
  };
}

/** A map of `n` squares in a grid, one of them a wall with a room (`{outer, holes}`). */
function gridScene(n, cell = 40) {
  const side = Math.ceil(Math.sqrt(n));
  const obstacles = [];
  for (let i = 0; i < n; i++) {
    const x = (i % side) * cell + 10,
      y = Math.floor(i / side) * cell + 10;
    const ring = [
      [x, y],
      [x + 20, y],
      [x + 20, y + 10],
      [x + 20, y + 20],
      [x + 10, y + 20],
      [x, y + 20],
    ];
    obstacles.push(
      i === 1
        ? {
            outer: ring,
            holes: [
              [
                [x + 5, y + 5],
                [x + 15, y + 5],
                [x + 15, y + 15],
                [x + 5, y + 15],
              ],
            ],
          }
        : ring,
    );
  }
  return {
    version: 1,
    width: side * cell + 20,
    height: side * cell + 20,
    start: [2, 2],
    goal: [side * cell + 15, side * cell + 15],
    obstacles,
    convexify: true,
    visibility: 'exact',
  };
}

/** Everything undo brings back: the scene's JSON and where the map came from. */
const stateOf = (ed) => JSON.stringify({ s: ed.scene, f: ed.fromImage, i: ed.imageId, d: ed.detect });

const HITS = (ed, r) => {
  const n = ed.scene.obstacles.length;
  const i = r.int(n);
  return r.pick([
    { kind: 'start', index: -1 },
    { kind: 'goal', index: -1 },
    { kind: 'obstacle', index: i },
    { kind: 'vertex', index: i, vertex: 0 },
  ]);
};

/**
 * One random edit. Returns whether it made a new undo step or joined the last one (a nudge
 * of the same item within the burst), by the documented rule, not by asking the editor.
 */
function randomEdit(ed, r, clock, last) {
  const k = ed.scene.obstacles.length ? r.int(10) : 4; // an empty map gets an obstacle first
  if (k <= 2) {
    // A nudge, often of the same item as the last one and soon after it.
    const hit = last.nudge && r.next() < 0.6 ? last.nudge.hit : HITS(ed, r);
    const gap = r.pick([50, 300, NUDGE_BURST_MS - 1, NUDGE_BURST_MS + 500]);
    clock.t += gap;
    const same = last.nudge && JSON.stringify(last.nudge.hit) === JSON.stringify(hit) && gap <= NUDGE_BURST_MS;
    ed.nudge(hit, r.int(21) - 10, r.int(21) - 10, clock.t);
    return { joined: !!same, nudge: { hit } };
  }
  clock.t += NUDGE_BURST_MS * 2;
  if (k === 3) {
    // A drag: one step, however many frames.
    const hit = HITS(ed, r);
    const origin = ed.originOf(hit);
    ed.push();
    for (let f = 0; f < 1 + r.int(4); f++) ed.moveTo(hit, origin, [r.int(31) - 15, r.int(31) - 15]);
  } else if (k === 4) {
    const [x, y] = [r.int(ed.scene.width - 30), r.int(ed.scene.height - 30)];
    ed.addObstacle([
      [x, y],
      [x + 25, y],
      [x + 12, y + 20],
    ]);
  } else if (k === 5) {
    ed.selected = r.int(ed.scene.obstacles.length);
    if (!ed.deleteSelected()) return { joined: true };
  } else if (k === 6) {
    const i = r.int(ed.scene.obstacles.length);
    const ring = Array.isArray(ed.scene.obstacles[i]) ? ed.scene.obstacles[i] : ed.scene.obstacles[i].outer;
    if (!ed.deleteVertex(i, r.int(ring.length))) return { joined: true };
  } else if (k === 7) {
    const i = r.int(ed.scene.obstacles.length);
    const ring = Array.isArray(ed.scene.obstacles[i]) ? ed.scene.obstacles[i] : ed.scene.obstacles[i].outer;
    const [a, b] = [ring[0], ring[1]];
    if (!ed.insertVertexNear([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], 1)) return { joined: true };
  } else if (k === 8) {
    // Settings: fields added, changed and removed (key order must come back too).
    ed.setFields(
      r.pick([
        { margin: r.int(9) },
        { margin: undefined },
        { search: r.pick(['dijkstra', 'modified']) },
        { vehicle: { wheelbase_m: 1 + r.int(3) }, scale_m_per_px: 0.05, margin: undefined },
        { convexify: r.next() < 0.5, smooth: undefined },
      ]),
    );
  } else {
    // A whole new map; sometimes followed by a re-detection that amends it (one step).
    ed.load(gridScene(2 + r.int(6)), true, true, r.int(3), { k: r.int(9) });
    if (r.next() < 0.5) ed.load(gridScene(3), true, false, 7, { k: 1 });
  }
  return { joined: false };
}

test('undo and redo over random edits give back every earlier map exactly', () => {
  for (let seed = 1; seed <= 40; seed++) {
    const r = rng(seed);
    const ed = new Editor(() => {});
    ed.load(gridScene(6), false, false);
    const clock = { t: 0 };
    /** The maps after each step, the current one at `at`. */
    let seen = [stateOf(ed)];
    let at = 0;
    let last = {};
    for (let n = 0; n < 150; n++) {
      const k = r.int(10);
      if (k < 6 || at === 0) {
        last = randomEdit(ed, r, clock, last);
        if (last.joined) seen[at] = stateOf(ed);
        else {
          seen = seen.slice(0, at + 1);
          seen.push(stateOf(ed));
          at++;
        }
      } else if (k < 9) {
        assert.equal(ed.undo(), true);
        at--;
        last = {};
        assert.equal(stateOf(ed), seen[at], `seed ${seed}, op ${n}: undo`);
      } else if (at + 1 < seen.length) {
        assert.equal(ed.redo(), true);
        at++;
        last = {};
        assert.equal(stateOf(ed), seen[at], `seed ${seed}, op ${n}: redo`);
      }
      assert.equal(ed.canUndo(), at > 0, `seed ${seed}, op ${n}: canUndo`);
      assert.equal(ed.canRedo(), at + 1 < seen.length, `seed ${seed}, op ${n}: canRedo`);
    }
    // All the way back, then all the way forward.
    while (at > 0) {
      ed.undo();
      assert.equal(stateOf(ed), seen[--at], `seed ${seed}: back to ${at}`);
    }
    assert.equal(ed.undo(), false);
    while (at + 1 < seen.length) {
      ed.redo();
      assert.equal(stateOf(ed), seen[++at], `seed ${seed}: forward to ${at}`);
    }
    assert.equal(ed.redo(), false);
  }
});

test('nudges of one item in a burst are one undo step; a pause or another item starts a new one', () => {
  const ed = new Editor(() => {});
  ed.load(gridScene(4), false, false);
  const before = stateOf(ed);
  const hit = { kind: 'obstacle', index: 0 };
  for (let i = 0; i < 5; i++) ed.nudge(hit, 10, 0, 100 + i * 200);
  assert.equal(ed.undoStack.length, 1, 'five Shift+Arrow moves: one step');
  assert.deepEqual(ed.scene.obstacles[0][0], [60, 10]);
  ed.nudge(hit, 1, 0, 100 + 4 * 200 + NUDGE_BURST_MS + 1);
  assert.equal(ed.undoStack.length, 2, 'after a pause: a new step');
  ed.nudge({ kind: 'start', index: -1 }, 1, 0, 1500);
  assert.equal(ed.undoStack.length, 3, 'another item: a new step');
  ed.undo();
  ed.undo();
  ed.undo();
  assert.equal(stateOf(ed), before);
  // An undo in between ends the burst: the next nudge is a step of its own.
  ed.redo();
  ed.nudge(hit, 1, 0, 100 + 4 * 200 + 10);
  assert.equal(ed.undoStack.length, 2);
});

test('the history of 200 edits on a big map holds the changes, not 200 copies of the map', (t) => {
  const ed = new Editor(() => {});
  const big = gridScene(6000, 30);
  ed.load(big, false, false);
  const mapBytes = JSON.stringify(ed.scene).length;
  const r = rng(7);
  let clock = 0;
  for (let n = 0; n < 200; n++) {
    clock += NUDGE_BURST_MS * 2;
    const i = r.int(ed.scene.obstacles.length);
    const e = n % 5;
    if (e === 0) ed.nudge({ kind: 'obstacle', index: i }, 1, 0, clock);
    else if (e === 1) ed.nudge({ kind: 'vertex', index: i, vertex: 0 }, 0, 1, clock);
    else if (e === 2)
      ed.addObstacle([
        [5, 5],
        [9, 5],
        [7, 8],
      ]);
    else if (e === 3) {
      ed.selected = i;
      ed.deleteSelected();
    } else ed.setFields({ margin: n % 9 });
  }
  // One new map too: the old one is kept by reference, not serialised.
  const edited = stateOf(ed);
  ed.load(gridScene(6000, 30), false, true);
  const size = ed.historySize();
  assert.equal(size.steps, 200, 'capped at 200 steps');
  assert.equal(size.maps, 1);
  const snapshots = 200 * mapBytes;
  t.diagnostic(
    `map ${mapBytes} B of JSON (6000 obstacles); history of 200 edits: ${size.bytes} B of changes + ${size.maps} map by reference (snapshots were ${snapshots} B)`,
  );
  assert.ok(size.bytes < snapshots / 1000, `${size.bytes} B against ${snapshots} B of snapshots`);
  // And it still undoes: back through the load to the edited big map.
  ed.undo();
  assert.equal(stateOf(ed), edited);
});
