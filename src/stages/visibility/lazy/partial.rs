//! Partial expansion of the concave passes ([`LazyGraph::successors`], for
//! [`crate::stages::path::astar_partial`]): a corner's pass finds its targets (tangent at
//! both ends, the taut rule) cell by cell of the corners' grid (`cells.rs`), the cells in
//! the order of the least |uv| + |v goal| they can hold (what a path through the target
//! adds to the corner's cost, at least), and tests a target's segment only when the
//! search's bound reaches it. On a big map a corner off the best path then looks at the
//! few corners towards the goal and tests their segments, not the thousands of the map:
//! both follow the path's ellipse, not the map. Every query runs its passes in parts; one
//! whose goal moved more than a grid cell keys the targets found and the cells' frontier
//! again when it meets a pass (less, as a drag's frame moves it: the old keys less the
//! move, [`Partial::rekey`]). Obstacle edits run whole passes, and first test the rest of
//! every pass in parts ([`LazyGraph::finish_partials`]: the edit asks again only what it
//! may change in whole lists); a caller with idle time after a path may finish them all
//! ([`crate::plan::Planner::finish_passes`]).

use super::cells::{f32_below, CellScan, NodeGrid};
use super::{Known, LazyGraph};
use crate::geom::{total_order_key, Point};
use crate::stages::path::Expand;
use crate::stages::visibility::angles;
use crate::stages::visibility::concave::{axis_slot, general_visible, PassFrom};
use crate::stages::visibility::taut::taut;
use crate::stages::visibility::{push_edge, ObstacleIndex, VisibilityGraph};
use std::sync::Arc;

/// Targets tested together at least (fewer, smaller parts; one angular order). One in
/// the unit tests, so that small maps' passes come in many parts too.
#[cfg(not(test))]
const BATCH: usize = 32;
#[cfg(test)]
const BATCH: usize = 1;

/// A corner's pass in parts.
#[derive(Debug, Clone)]
pub(super) struct Partial {
    /// The node the pass looks on from (the taut rule), or every direction.
    pub(super) from: Option<u32>,
    /// The goal the keys are for (a goal moved more than a cell keys them again, see
    /// [`Partial::rekey`]).
    goal: Point,
    /// The cells whose corners were looked at (the pass's targets found in them are in
    /// `order` or tested), and the frontier of those not yet.
    cells: CellScan,
    /// The targets found and not tested yet, each with its key |uv| + |v goal| rounded
    /// down ([`f32_below`]), in no order (a part takes those due by one linear partition:
    /// a sort or a heap of all of them cost more than testing the few a search takes).
    order: Vec<(f32, u32)>,
    /// The least key in `order` (∞ when it is empty).
    least: f64,
    /// The targets found visible so far.
    pub(super) found: Vec<u32>,
    /// The nearest target found so far straight along each axis from u (+x, −x, +y, −y):
    /// a farther one there is no target (see `nearest_along_axes` in `concave.rs`; `None`
    /// where a polygon has a room bridged in, as there).
    axis: Option<[f64; 4]>,
}

impl Partial {
    /// Move the targets due (key ≤ `limit`, and at least [`BATCH`]) to the end of `order`
    /// and return how many; `least` becomes the least key of the others.
    fn take_due(&mut self, limit: f64) -> usize {
        let o = &mut self.order;
        let mut keep = 0;
        for i in 0..o.len() {
            if f64::from(o[i].0) > limit {
                o.swap(i, keep);
                keep += 1;
            }
        }
        if o.len() - keep < BATCH && keep > 0 {
            // Too few due: the batch's rest are the least of the others.
            let more = (BATCH - (o.len() - keep)).min(keep);
            o[..keep].select_nth_unstable_by(keep - more, |a, b| b.0.total_cmp(&a.0));
            keep -= more;
        }
        self.least = o[..keep]
            .iter()
            .fold(f64::INFINITY, |m, t| m.min(f64::from(t.0)));
        o.len() - keep
    }

    /// Key the targets and the cells for `goal` if it moved more than a cell since they
    /// were keyed; returns by how much the kept keys may exceed the new ones (0 when keyed
    /// anew): a goal moved by d changes each |v goal| by at most d, so a key less d is a
    /// lower bound for the new goal (a drag's frame then costs a pass nothing here).
    fn rekey(&mut self, grid: &NodeGrid, nodes: &[Point], pu: Point, goal: Point) -> f64 {
        let d = (goal - self.goal).norm();
        if d <= grid.cell {
            // Guards for the float distances (the triangle inequality holds exactly).
            return if d == 0.0 {
                0.0
            } else {
                d * (1.0 + 1e-9) + 1e-9
            };
        }
        self.goal = goal;
        self.least = f64::INFINITY;
        for t in self.order.iter_mut() {
            t.0 = f32_below(key(nodes, pu, t.1, goal));
            self.least = self.least.min(f64::from(t.0));
        }
        self.cells.rekey(grid, pu, goal);
        0.0
    }

    /// The least key of the targets not tested yet, found or in cells not looked at (a
    /// lower bound there: the cells' [`NodeGrid`] bound); ∞ when none is left.
    fn rest(&self) -> f64 {
        self.least.min(self.cells.least())
    }
}

/// |uv| + |v goal|: what a path through target v adds to u's cost, at least.
fn key(nodes: &[Point], pu: Point, v: u32, goal: Point) -> f64 {
    let pv = nodes[v as usize];
    (pv - pu).norm() + (goal - pv).norm()
}

/// Whether target `pv` of a pass from `pu` stays one under the nearest-along-axes rule,
/// `axis` holding the nearest found so far straight along each axis (updated). A farther
/// one found before the nearest stays (one more segment tested, an edge of the full graph).
fn along_axes_keeps(axis: &mut [f64; 4], pu: Point, pv: Point) -> bool {
    let Some((slot, dist)) = axis_slot(pv - pu) else {
        return true;
    };
    if dist > axis[slot] {
        return false;
    }
    axis[slot] = dist;
    true
}

/// Look at the corners of every cell of `p`'s scan whose bound is at most `limit` (and at
/// least [`BATCH`] corners): the targets of `pass` among them go onto `p.order`, keyed.
/// Returns the work (cells and corners looked at).
fn scan_within(
    p: &mut Partial,
    grid: &NodeGrid,
    g: &VisibilityGraph,
    index: &ObstacleIndex,
    (pass, pu): (&PassFrom, Point),
    limit: f64,
) -> u64 {
    let (mut work, mut looked) = (0, 0);
    // At least a batch of corners a part, past the limit if need be: a part that found
    // none due would come back for the next cell alone, each time through the heap.
    loop {
        let within = if looked < BATCH { f64::INFINITY } else { limit };
        let Some(c) = p.cells.next_within(grid, pu, p.goal, within) else {
            break;
        };
        looked += grid.corners(c).len();
        work += take_cell(p, grid, g, index, (pass, pu), c);
    }
    work
}

/// Corners a part may look at past its due ones ([`look_ahead`]).
const LOOK_AHEAD: usize = 4 * BATCH;

/// Look at more cells of `p`'s scan while the least bound of those left is below the
/// least key of the targets found and not tested (up to [`LOOK_AHEAD`] corners): then the
/// part's rest is most often a target's key, not a cell's bound, and the search comes
/// back when a target is due rather than for each next cell. Returns the work.
fn look_ahead(
    p: &mut Partial,
    grid: &NodeGrid,
    g: &VisibilityGraph,
    index: &ObstacleIndex,
    (pass, pu): (&PassFrom, Point),
) -> u64 {
    let (mut work, mut looked) = (0, 0);
    while looked < LOOK_AHEAD && p.cells.least() < p.least {
        let Some(c) = p.cells.next_within(grid, pu, p.goal, f64::INFINITY) else {
            break;
        };
        looked += grid.corners(c).len();
        work += take_cell(p, grid, g, index, (pass, pu), c);
    }
    work
}

/// Put the targets of `pass` in cell `c` onto `p.order`, keyed; returns the work.
fn take_cell(
    p: &mut Partial,
    grid: &NodeGrid,
    g: &VisibilityGraph,
    index: &ObstacleIndex,
    (pass, pu): (&PassFrom, Point),
    c: usize,
) -> u64 {
    let corners = grid.corners(c);
    for &v in corners {
        if !pass.candidate(g, index, v as usize) {
            continue;
        }
        if let Some(axis) = p.axis.as_mut() {
            if !along_axes_keeps(axis, pu, g.nodes[v as usize]) {
                continue;
            }
        }
        let t = f32_below(key(&g.nodes, pu, v, p.goal));
        p.least = p.least.min(f64::from(t));
        p.order.push((t, v));
    }
    1 + corners.len() as u64
}

impl LazyGraph {
    /// The successors of node `u` that `ask` says are due (see
    /// [`crate::stages::path::astar_partial`]), into `out` (cleared first); returns a lower
    /// bound of the least |uv| + |v goal| of those not given yet (∞: none). The goal and
    /// convex obstacles' corners and start give every neighbour at once
    /// ([`Self::neighbours`]); on concave obstacles the start's pass and a corner's are
    /// tested in parts, their targets found cell by cell of the corners' grid as the
    /// search's bound reaches them.
    pub fn successors(&mut self, u: usize, ask: Expand, out: &mut Vec<u32>) -> f64 {
        let k = self.len();
        self.mark_asked(u);
        let whole = match &self.corners[u] {
            Some(Known::All(_)) => true,
            Some(Known::From(f, _)) => ask.from == Some(*f as usize),
            _ => false,
        };
        if !self.in_parts || self.index.convex || u == k - 1 || whole {
            if !ask.resume {
                self.neighbours(u, ask.from, out);
            } else {
                out.clear();
            }
            return f64::INFINITY;
        }
        out.clear();
        let kept = match self.corners[u].take() {
            Some(Known::Partial(p))
                if p.from.is_none() || p.from.map(|f| f as usize) == ask.from =>
            {
                Some(p)
            }
            other => {
                self.corners[u] = other;
                None
            }
        };
        let (pu, goal) = (self.graph.nodes[u], self.graph.nodes[k - 1]);
        let grid = self.node_grid();
        let grid = &*grid;
        let mut p = match kept {
            Some(p) => p,
            None => {
                // A first pass from a predecessor looks one way; a second looks everywhere.
                let via = ask.from.filter(|_| self.corners[u].is_none());
                self.passes += 1;
                let at = via.map(|f| self.graph.nodes[f]);
                if PassFrom::new(&self.graph, &self.index, u, 0, at).is_none() {
                    self.corners[u] = Some(match via {
                        Some(f) => Known::From(f as u32, Vec::new()),
                        None => Known::All(Vec::new()),
                    });
                    return f64::INFINITY;
                }
                Box::new(Partial {
                    from: via.map(|f| f as u32),
                    goal,
                    cells: CellScan::new(grid, pu, goal),
                    order: Vec::new(),
                    least: f64::INFINITY,
                    found: Vec::new(),
                    axis: (!self.index.bridged).then_some([f64::INFINITY; 4]),
                })
            }
        };
        let drift = p.rekey(grid, &self.graph.nodes, pu, goal);
        // A pass in every direction serves any predecessor: its taut rule filters.
        let rule = self.taut_from(u, ask.from).filter(|_| p.from.is_none());
        let allowed = |nodes: &[Point], v: u32| {
            rule.is_none_or(|(f, side)| taut(f, pu, nodes[v as usize], side))
        };
        if !ask.resume {
            let nodes = &self.graph.nodes;
            out.extend(p.found.iter().copied().filter(|&v| allowed(nodes, v)));
            if self.goal_in_sight(u) {
                out.push(k as u32 - 1);
            }
        }
        // Due: every target whose key may be within the search's bound (guards for the
        // float sums, which round apart), found in the cells the bound reaches, and at
        // least a batch, tested in angular order around u (the segment test tries first
        // the edge that blocked the last segment). Keys are the pass's goal's: the limit
        // grows by the drift.
        let limit = ask.slack * (1.0 + 1e-9) + 1e-9 + drift;
        let from = p.from.map(|f| self.graph.nodes[f as usize]);
        let pass = PassFrom::new(&self.graph, &self.index, u, 0, from);
        if let Some(pass) = &pass {
            self.index.work +=
                scan_within(&mut p, grid, &self.graph, &self.index, (pass, pu), limit);
        }
        let at = p.order.len() - p.take_due(limit);
        let before = p.found.len();
        self.test_from(u, p.order.drain(at..), &mut p.found);
        if let Some(pass) = &pass {
            self.index.work += look_ahead(&mut p, grid, &self.graph, &self.index, (pass, pu));
        }
        if p.order.capacity() > 2 * p.order.len() + BATCH {
            // The tested part's room given back: a big map's first plan holds thousands
            // of passes in parts, most never asked again (kept, their room was 3/4 empty).
            p.order.shrink_to_fit();
        }
        let nodes = &self.graph.nodes;
        out.extend(
            p.found[before..]
                .iter()
                .copied()
                .filter(|&v| allowed(nodes, v)),
        );
        let rest = p.rest() - drift;
        self.corners[u] = Some(if rest.is_finite() {
            Known::Partial(p)
        } else {
            whole_list(*p)
        });
        rest
    }

    /// The corners' grid of this graph's polygons, made if there is none (a new graph, or
    /// an obstacle edit renumbered the nodes).
    fn node_grid(&mut self) -> Arc<NodeGrid> {
        match &self.cells {
            Some(c) if c.is_of(&self.inflated) => Arc::clone(c),
            _ => Arc::clone(
                self.cells
                    .insert(Arc::new(NodeGrid::new(&self.graph.nodes, &self.inflated))),
            ),
        }
    }

    /// Test the rest of every corner's pass in parts, so each corner's list is whole (an
    /// obstacle edit asks again only what the edit may change in whole lists; a caller
    /// with time to spare after a first path, so that later queries find whole lists).
    pub fn finish_partials(&mut self) {
        for u in 0..self.corners.len() {
            self.finish_partial(u);
        }
    }

    /// Test the rest of corner `u`'s pass in parts (if it has one): every cell not looked
    /// at yet, then every target not tested.
    pub(super) fn finish_partial(&mut self, u: usize) {
        if !matches!(self.corners[u], Some(Known::Partial(_))) {
            return;
        }
        let Some(Known::Partial(mut p)) = self.corners[u].take() else {
            return;
        };
        let pu = self.graph.nodes[u];
        let from = p.from.map(|f| self.graph.nodes[f as usize]);
        let pass = PassFrom::new(&self.graph, &self.index, u, 0, from);
        if let Some(pass) = pass {
            let grid = self.node_grid();
            for c in p.cells.take_rest(&grid) {
                self.index.work +=
                    take_cell(&mut p, &grid, &self.graph, &self.index, (&pass, pu), c);
            }
        }
        self.test_from(u, std::mem::take(&mut p.order).into_iter(), &mut p.found);
        self.corners[u] = Some(whole_list(*p));
    }

    /// Test the segments from corner `u` to `targets`, in angular order around u (the
    /// segment test tries first the edge that blocked the last segment); the visible ones
    /// become edges and go onto `found`.
    fn test_from(
        &mut self,
        u: usize,
        targets: impl Iterator<Item = (f32, u32)>,
        found: &mut Vec<u32>,
    ) {
        let pu = self.graph.nodes[u];
        // (Angle as a total-order key, node): the one (u64, u64) sort, no closure's copy.
        let mut due: Vec<(u64, u64)> = targets
            .map(|(_, v)| {
                let a = angles::pseudo(self.graph.nodes[v as usize] - pu);
                (total_order_key(a), u64::from(v))
            })
            .collect();
        due.sort_unstable();
        for (_, v) in due {
            self.graph.candidates += 1;
            if general_visible(&self.graph, &mut self.index, u, v as usize) {
                push_edge(&mut self.graph, u, v as usize);
                found.push(v as u32);
            } else {
                self.graph.forbidden += 1;
            }
        }
    }
}

/// A pass in parts once every target is tested: a whole list.
fn whole_list(p: Partial) -> Known {
    match p.from {
        Some(f) => Known::From(f, p.found),
        None => Known::All(p.found),
    }
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use crate::geom::{lcg, pt};
    use crate::plan::{plan_with, GraphMode, PlanOptions, Planner, QueryBuild};

    /// Random-fill grid maps (2 px cells, the map's edge a wall): a new graph's first plan
    /// runs its passes in parts (one target a part here, so small maps' passes come in
    /// many parts too); then, on the same planner, the ends jump, the goal moves within
    /// its cell as a drag's frame moves it, and a cell is blocked or freed (later queries
    /// and edits finish the parts they meet). Each plan has the full exact graph's length.
    #[test]
    fn passes_in_parts_plan_the_full_graphs_length() {
        let mut r = lcg(25);
        let (mut parts, mut plans) = (0, 0);
        // (Fewer maps under the wasm test runner, which is slower.)
        let maps = if cfg!(target_arch = "wasm32") {
            60
        } else {
            400
        };
        for map in 0..maps {
            let (w, h) = (10 + r(14) as usize, 8 + r(12) as usize);
            let density = 8 + r(25);
            let mut cells: Vec<u8> = (0..w * h).map(|_| u8::from(r(100) < density)).collect();
            let px = |cells: &[u8]| -> Vec<u8> {
                (0..4 * w * h)
                    .map(|i| cells[(i / (2 * w) / 2) * w + (i % (2 * w)) / 2])
                    .collect()
            };
            let scene_of = |cells: &[u8]| {
                let m = crate::scene::occupancy::mask_obstacles(&px(cells), 2 * w, 2 * h, 0.0);
                let json = m
                    .scene(2 * w, 2 * h, pt(1.0, 1.0), pt(3.0, 1.0), None, None)
                    .to_json();
                crate::scene::Scene::from_json(&json).unwrap()
            };
            let mut s = scene_of(&cells);
            let free: Vec<usize> = (0..w * h).filter(|&i| cells[i] == 0).collect();
            if free.len() < 2 {
                continue;
            }
            let centre = |i: usize| pt(2.0 * (i % w) as f64 + 1.0, 2.0 * (i / w) as f64 + 1.0);
            let mut planner = Planner::default();
            for step in 0..8 {
                match (step, r(4)) {
                    (0, _) | (_, 0) => {
                        s.start = centre(free[r(free.len() as u64) as usize]);
                        s.goal = centre(free[r(free.len() as u64) as usize]);
                    }
                    (_, 1) if step > 2 => {
                        // A blocked cell freed or a free one blocked, away from the ends.
                        let c = r((w * h) as u64) as usize;
                        let at = centre(c);
                        if (at - s.start).norm() > 3.0 && (at - s.goal).norm() > 3.0 {
                            cells[c] ^= 1;
                            let moved = scene_of(&cells);
                            s.obstacles = moved.obstacles;
                        }
                    }
                    _ => {
                        // A drag's frame: the goal moved within its free cell (2 px), or
                        // into a free cell up to three away (the passes' kept keys then
                        // drift by the move, or are keyed again past a grid cell).
                        let near: Vec<usize> = free
                            .iter()
                            .copied()
                            .filter(|&i| (centre(i) - s.goal).norm() <= 6.5)
                            .collect();
                        let c = match r(2) {
                            0 => pt(
                                (s.goal.x / 2.0).floor() * 2.0 + 1.0,
                                (s.goal.y / 2.0).floor() * 2.0 + 1.0,
                            ),
                            _ => centre(near[r(near.len() as u64) as usize]),
                        };
                        let mut d = |n: u64| (r(n) as f64 / n as f64 - 0.5) * 1.8;
                        s.goal = pt(c.x + d(97), c.y + d(89));
                    }
                }
                // (The query graph asked for: a map's default is the mesh.)
                let query = PlanOptions {
                    graph: GraphMode::Query,
                    ..Default::default()
                };
                let kept = planner.plan(&s, &query);
                let full = plan_with(
                    &s,
                    &PlanOptions {
                        graph: GraphMode::Full,
                        ..Default::default()
                    },
                );
                assert_eq!(kept.graph, GraphMode::Query, "map {map} step {step}");
                assert_eq!(kept.reachable, full.reachable, "map {map} step {step}");
                if full.reachable {
                    let tol = 1e-9 * full.length.max(1.0);
                    assert!(
                        (kept.length - full.length).abs() <= tol,
                        "map {map} step {step} ({:?}): {} vs {}",
                        planner.last_query,
                        kept.length,
                        full.length
                    );
                    plans += 1;
                    parts += usize::from(step == 0 && planner.last_query == QueryBuild::New);
                }
            }
        }
        // Most maps' first plans were a new graph's, in parts (some maps have no two free cells).
        assert!(
            plans > 2 * maps && parts * 4 > 3 * maps,
            "{parts} first plans of {plans}"
        );
    }
}
