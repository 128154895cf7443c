// The teaching panel's fixture host: a bare canvas and panel standing in for the app, so
// the panel can be tested through exactly the ctx the app passes (mountTeaching's contract).
import { loadEngine } from '/www/engine.js';
import { Planner } from '/www/planner.js';
import { mountTeaching } from '/www/teach/index.js';
import { exampleById } from '/www/examples.js';
import { VERTICAL } from './scenes.js';

const params = new URLSearchParams(location.search);
// The paper's Figure 9 from the app's examples, drawn here in its maths coordinates without
// the y flip (which changes no distance) and without the app's vehicle, scale or units.
const { units, y_up, vehicle, scale_m_per_px, ...figure9 } = exampleById('figure9').scene;
const SCENES = { figure9, vertical: VERTICAL };
// A private copy: the tests move the goal.
const scene = structuredClone(SCENES[params.get('scene') ?? 'figure9']);
const canvas = document.querySelector('canvas');
const g = canvas.getContext('2d');
const pad = 20;
const scale = Math.min((canvas.width - 2 * pad) / scene.width, (canvas.height - 2 * pad) / scene.height);
const toScreen = (x, y) => [pad + x * scale, pad + y * scale];
const planned = [];
let overlay = null;
// The page's one engine, as the app hands it over (the panel's vision views detect on it).
const engine = await loadEngine();
// A planning worker, as the app's: it is sent each map, and Paper vs exact and the lesson
// (step-through, why forbidden, stages) are its answers on the map it holds.
const planner = new Planner({ planned: () => {}, failed: () => {}, slow: () => {} });
async function replan() {
  planner.request({ scene: structuredClone(scene), forbidden: false, graph: false });
  await planner.idle();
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
  compare: () => planner.compare(),
  teach: (q) => planner.teach(q),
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
  return replan();
};
window.worldToClient = (x, y) => {
  const r = canvas.getBoundingClientRect();
  const [sx, sy] = toScreen(x, y);
  return [r.left + sx, r.top + sy];
};
await window.teach.ready;
await replan();
document.body.dataset.ready = 'true';
