// A test double for the wasm package, served in place of pkg/turnpath.js by the teaching
// panel's fixture tests: the planner accessors the panel reads, computed with the panel's
// own JS geometry (margin 0, obstacles as given, nodes D1 = start, vertices, Dk = goal).
// It lets the panel's DOM and canvas behaviour be tested apart from the real engine.
import { visiblePairs, paperTest, explainExact } from '../www/teach/geometry.js';
import { dijkstraTrace, stateAt } from '../www/teach/search.js';

export default async function init() {}

export class Engine {
  constructor() {
    this.scene = null;
    this.p = null;
  }
  set_scene(json) {
    this.scene = JSON.parse(json);
  }
  plan() {
    const s = this.scene;
    const obstacles = s.obstacles;
    const nodes = [s.start, ...obstacles.flat(), s.goal];
    const exact = visiblePairs(nodes, obstacles);
    /** @type {[number, number][]} */
    let vis = exact;
    if (s.visibility === 'paper') {
      vis = [];
      for (let i = 0; i < nodes.length; i++)
        for (let j = i + 1; j < nodes.length; j++) if (!paperTest(nodes[i], nodes[j], obstacles).forbidden) vis.push([i, j]);
    }
    const ev = dijkstraTrace(nodes, vis);
    const st = stateAt(ev, ev.length, nodes.length);
    this.p = { nodes, obstacles, vis, exact, path: st.path ?? [], cost: st.labels[nodes.length - 1].cost };
  }
  nodes() {
    return new Float64Array(this.p.nodes.flat());
  }
  visible_edges() {
    return new Uint32Array(this.p.vis.flat());
  }
  forbidden_edges(max) {
    const k = this.p.nodes.length;
    if (k > max) return new Uint32Array();
    const set = new Set(this.p.vis.map(([a, b]) => `${a},${b}`));
    const out = [];
    for (let i = 0; i < k; i++) for (let j = i + 1; j < k; j++) if (!set.has(`${i},${j}`)) out.push(i, j);
    return new Uint32Array(out);
  }
  visible_from(n) {
    return new Uint32Array(this.p.vis.filter(([a, b]) => a === n || b === n).map(([a, b]) => (a === n ? b : a)));
  }
  disagreements() {
    const nodes = this.p.nodes;
    const out = [];
    for (let i = 0; i < nodes.length; i++)
      for (let j = i + 1; j < nodes.length; j++) {
        const ex = explainExact(nodes[i], nodes[j], this.p.obstacles) !== null;
        if (ex !== paperTest(nodes[i], nodes[j], this.p.obstacles).forbidden) out.push(i, j);
      }
    return new Uint32Array(out);
  }
  inflated_points() {
    return new Float64Array(this.p.obstacles.flat(2));
  }
  inflated_offsets() {
    const o = [0];
    for (const p of this.p.obstacles) o.push(o[o.length - 1] + p.length);
    return new Uint32Array(o);
  }
  path_nodes() {
    return new Uint32Array(this.p.path);
  }
  length() {
    return this.p.cost ?? 0;
  }
  margin() {
    return 0;
  }
  free() {}
}

export function vehicle_limits(r, tread, steer) {
  const rmin = r / Math.tan((steer * Math.PI) / 180) - tread;
  return new Float64Array([rmin, rmin]);
}
