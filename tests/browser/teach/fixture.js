// The teaching panel's fixture host: a bare canvas and panel standing in for the app, so
// the panel can be tested through exactly the ctx the app passes (mountTeaching's contract).
import { Engine } from '/pkg/turnpath.js';
import { mountTeaching } from '/www/teach/index.js';

const params = new URLSearchParams(location.search);
const SCENES = {
  // The paper's Figure 9 (its maths coordinates; the y flip does not change any distance).
  figure9: {
    version: 1,
    width: 25,
    height: 25,
    start: [0, 0],
    goal: [25, 25],
    obstacles: [
      [
        [5, 5],
        [3, 9],
        [5, 13],
        [10, 13],
        [12, 9],
        [10, 5],
      ],
      [
        [14, 15],
        [13, 16],
        [17, 23],
        [19, 23],
        [23, 16],
        [22, 15],
      ],
    ],
    margin: 0,
    convexify: true,
  },
  // A vertical segment from start to goal through a square: the paper's test misses it.
  vertical: {
    version: 1,
    width: 200,
    height: 200,
    start: [100, 10],
    goal: [100, 190],
    obstacles: [
      [
        [80, 80],
        [120, 80],
        [120, 120],
        [80, 120],
      ],
    ],
    margin: 0,
    convexify: true,
  },
};
const scene = SCENES[params.get('scene') ?? 'figure9'];
const canvas = document.querySelector('canvas');
const g = canvas.getContext('2d');
const pad = 20;
const scale = Math.min((canvas.width - 2 * pad) / scene.width, (canvas.height - 2 * pad) / scene.height);
const toScreen = (x, y) => [pad + x * scale, pad + y * scale];
const planned = [];
let overlay = null;
await import('/pkg/turnpath.js').then((m) => m.default());
const engine = new Engine();
function replan() {
  try {
    engine.set_scene(JSON.stringify(scene));
    engine.plan();
  } catch (e) {
    // An engine build without the planner: the vision views still work.
    console.info(`fixture: no plan (${e.message})`);
  }
  for (const cb of planned) cb();
  draw();
}
function draw() {
  g.fillStyle = '#fff';
  g.fillRect(0, 0, canvas.width, canvas.height);
  g.fillStyle = '#374151';
  for (const o of scene.obstacles) {
    g.beginPath();
    o.forEach(([x, y], i) => (i ? g.lineTo(...toScreen(x, y)) : g.moveTo(...toScreen(x, y))));
    g.fill();
  }
  overlay?.(g, { toScreen, scale });
}
window.teach = mountTeaching(document.querySelector('#panel'), {
  engine,
  getScene: () => JSON.stringify(scene),
  onPlanned: (cb) => planned.push(cb),
  requestRedraw: () => requestAnimationFrame(draw),
  setOverlay: (d) => (overlay = d),
  canvasEl: canvas,
  toWorld: (cx, cy) => {
    const r = canvas.getBoundingClientRect();
    return [(cx - r.left - pad) / scale, (cy - r.top - pad) / scale];
  },
});
window.moveGoal = (x, y) => {
  scene.goal = [x, y];
  replan();
};
window.worldToClient = (x, y) => {
  const r = canvas.getBoundingClientRect();
  const [sx, sy] = toScreen(x, y);
  return [r.left + sx, r.top + sy];
};
await window.teach.ready;
replan();
document.body.dataset.ready = 'true';
