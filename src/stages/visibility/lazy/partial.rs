//! Partial expansion of the concave passes ([`LazyGraph::successors`], for
//! [`crate::stages::path::astar_partial`]): a corner's pass finds its targets (tangent at
//! both ends, the taut rule) once, orders them by |uv| + |v goal| (what a path through the
//! target adds to the corner's cost, at least), and tests a target's segment only when
//! the search's bound reaches it. On a big map a corner off the best path then tests the
//! few targets towards the goal, not the hundreds behind it: the visibility tests follow
//! the path's ellipse, not the map. Parts are for a new graph's first query (the map just
//! opened): that is where a search meets most new corners at once. Later queries (the ends
//! moved) and obstacle edits run whole passes as before, and first test the rest of a pass
//! in parts they meet ([`LazyGraph::finish_partials`]: the edit asks again only what it
//! may change in whole lists); a caller with idle time after the first path may finish
//! them all ([`crate::plan::Planner::finish_passes`]).

use super::{Known, LazyGraph};
use crate::geom::Point;
use crate::stages::path::Expand;
use crate::stages::visibility::angles;
use crate::stages::visibility::concave::{general_visible, pass_targets};
use crate::stages::visibility::push_edge;
use crate::stages::visibility::taut::taut;

/// Targets tested together at least (fewer, smaller parts; one angular order). One in
/// the unit tests, so that small maps' passes come in many parts too.
#[cfg(not(test))]
const BATCH: usize = 32;
#[cfg(test)]
const BATCH: usize = 1;

/// A corner's pass in parts.
///
/// Only the targets whose key is within a horizon are held (a big map's pass has tens of
/// thousands of targets, nearly all far beyond what its search reaches: held whole, the
/// first plan of a 1024-cell city held 1.1 GB of them). When the search's bound passes
/// the horizon, the pass's targets are found again (the same ones: the same corner, its
/// predecessor's point, the map unchanged) and those in the wider horizon are added.
#[derive(Debug, Clone)]
pub(super) struct Partial {
    /// The node the pass looks on from (the taut rule), or every direction.
    pub(super) from: Option<u32>,
    /// That node's point when the pass was made (its targets are found again from it).
    at: Option<Point>,
    /// The goal the keys were measured to.
    goal: Point,
    /// The held targets not tested yet, each with its key |uv| + |v goal| rounded down to
    /// an `f32` (half the bytes; a key a little low only tests its target a little early),
    /// in no order (a part takes those due by one linear partition: a sort or a heap of all
    /// of them cost more than testing the few a search takes).
    order: Vec<(f32, u32)>,
    /// The least key in `order` (∞ when it is empty).
    least: f64,
    /// The least key of all the pass's targets, and the horizon: every target keyed at
    /// most `horizon` has been held; the others wait, the least of them keyed `beyond`
    /// (∞: none).
    base: f64,
    horizon: f64,
    beyond: f64,
    /// The targets found visible so far.
    found: Vec<u32>,
}

/// A part due by `limit` needs every target keyed within it and at least [`BATCH`] of
/// the least others: held targets are all keyed below those waiting, so enough are held
/// when the waiting ones are beyond the limit and a batch is held.
fn needs_more(p: &Partial, limit: f64) -> bool {
    p.beyond.is_finite() && (p.beyond <= limit || p.order.len() < BATCH)
}

impl Partial {
    /// The least key of the targets not tested yet, held or waiting (∞: none).
    fn rest(&self) -> f64 {
        self.least.min(self.beyond)
    }

    /// Hold the targets keyed past the horizon and at most `upto` (the horizon becomes
    /// `upto`); the others' least key is `beyond`.
    fn hold(&mut self, targets: &[usize], nodes: &[Point], u: usize, upto: f64) {
        let (pu, goal) = (nodes[u], self.goal);
        let key = |v: usize| (nodes[v] - pu).norm() + (goal - nodes[v]).norm();
        // Counted first, so `order` grows once to its size (doubling left up to half unused).
        let (mut more, mut beyond) = (0, f64::INFINITY);
        for &v in targets {
            let k = key(v);
            self.base = self.base.min(k);
            if k > upto {
                beyond = beyond.min(k);
            } else if k > self.horizon {
                more += 1;
            }
        }
        self.order.reserve_exact(more);
        for &v in targets {
            let k = key(v);
            if k <= upto && k > self.horizon {
                let low = down_f32(k);
                self.order.push((low, v as u32));
                self.least = self.least.min(f64::from(low));
            }
        }
        self.beyond = beyond;
        self.horizon = upto;
    }

    /// The next horizon for a part due by `limit`: past it and the least waiting key,
    /// twice as far above the pass's least key (a few refills per corner at most).
    fn next_horizon(&self, limit: f64) -> f64 {
        let reach = limit.max(self.beyond).max(self.base);
        reach + (reach - self.base) + self.base / 8.0
    }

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
}

impl LazyGraph {
    /// The successors of node `u` that `ask` says are due (see
    /// [`crate::stages::path::astar_partial`]), into `out` (cleared first); returns the
    /// least |uv| + |v goal| of those not given yet (∞: none). The start, the goal and
    /// convex obstacles' corners give every neighbour at once ([`Self::neighbours`]); a
    /// concave corner's pass is tested in parts in a new graph's first query (later
    /// queries and edits ask whole passes, finishing those in parts they meet).
    pub fn successors(&mut self, u: usize, ask: Expand, out: &mut Vec<u32>) -> f64 {
        let k = self.len();
        let whole = match &self.corners[u] {
            Some(Known::All(_)) => true,
            Some(Known::From(f, _)) => ask.from == Some(*f as usize),
            _ => false,
        };
        if !self.in_parts || self.index.convex || u == 0 || u == k - 1 || whole {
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
        let mut fresh = None;
        let mut p = match kept {
            Some(p) => p,
            None => {
                // A first pass from a predecessor looks one way; a second looks everywhere.
                let via = ask.from.filter(|_| self.corners[u].is_none());
                let at = via.map(|f| self.graph.nodes[f]);
                self.passes += 1;
                let Some(targets) = pass_targets(&self.graph, &mut self.index, u, 0, at) else {
                    self.corners[u] = Some(match via {
                        Some(f) => Known::From(f as u32, Vec::new()),
                        None => Known::All(Vec::new()),
                    });
                    return f64::INFINITY;
                };
                let mut p = Box::new(Partial {
                    from: via.map(|f| f as u32),
                    at,
                    goal: self.graph.nodes[k - 1],
                    order: Vec::new(),
                    least: f64::INFINITY,
                    base: f64::INFINITY,
                    horizon: f64::NEG_INFINITY,
                    beyond: f64::INFINITY,
                    found: Vec::new(),
                });
                // None held yet: the least key, for the first horizon.
                p.hold(&targets, &self.graph.nodes, u, f64::NEG_INFINITY);
                fresh = Some(targets);
                p
            }
        };
        // A pass in every direction serves any predecessor: its taut rule filters.
        let rule = self.taut_from(u, ask.from).filter(|_| p.from.is_none());
        let pu = self.graph.nodes[u];
        let allowed = |nodes: &[Point], v: u32| {
            rule.is_none_or(|(f, side)| taut(f, pu, nodes[v as usize], side))
        };
        if !ask.resume {
            let nodes = &self.graph.nodes;
            out.extend(p.found.iter().copied().filter(|&v| allowed(nodes, v)));
            if self.sees_goal[u] {
                out.push(k as u32 - 1);
            }
        }
        // Due: every target whose key may be within the search's bound (guards for the
        // float sums, which round apart), and at least a batch, tested in angular order
        // around u (the segment test tries first the edge that blocked the last segment).
        let limit = ask.slack * (1.0 + 1e-9) + 1e-9;
        if needs_more(&p, limit) {
            let targets = fresh.unwrap_or_else(|| self.targets_again(u, p.at));
            while needs_more(&p, limit) {
                let upto = p.next_horizon(limit);
                p.hold(&targets, &self.graph.nodes, u, upto);
            }
        }
        let at = p.order.len() - p.take_due(limit);
        let before = p.found.len();
        self.test_from(u, p.order.drain(at..), &mut p.found);
        if p.order.capacity() > 2 * p.order.len() + BATCH {
            p.order.shrink_to_fit(); // the tested part's room, given back
        }
        let nodes = &self.graph.nodes;
        out.extend(
            p.found[before..]
                .iter()
                .copied()
                .filter(|&v| allowed(nodes, v)),
        );
        let rest = p.rest();
        self.corners[u] = Some(if rest.is_finite() {
            Known::Partial(p)
        } else {
            whole_list(*p)
        });
        rest
    }

    /// Test the rest of every corner's pass in parts, so each corner's list is whole (an
    /// obstacle edit asks again only what the edit may change in whole lists; a caller
    /// with time to spare after a first path, so that later queries find whole lists).
    pub fn finish_partials(&mut self) {
        for u in 0..self.corners.len() {
            self.finish_partial(u);
        }
    }

    /// Test the rest of corner `u`'s pass in parts (if it has one).
    pub(super) fn finish_partial(&mut self, u: usize) {
        if !matches!(self.corners[u], Some(Known::Partial(_))) {
            return;
        }
        let Some(Known::Partial(mut p)) = self.corners[u].take() else {
            return;
        };
        if p.beyond.is_finite() {
            let targets = self.targets_again(u, p.at);
            p.hold(&targets, &self.graph.nodes, u, f64::INFINITY);
        }
        self.test_from(u, std::mem::take(&mut p.order).into_iter(), &mut p.found);
        self.corners[u] = Some(whole_list(*p));
    }

    /// Corner `u`'s pass targets found again, for a pass in parts whose search went past
    /// its horizon: the map and the corner are those of the first time (an edit finishes
    /// the passes in parts before it changes them; a pass from a start that moves is
    /// dropped), so they are the same targets. Their work is not counted again: the work
    /// cap stays the measure of the passes and tests themselves, as before horizons.
    fn targets_again(&mut self, u: usize, at: Option<Point>) -> Vec<usize> {
        let work = self.index.work;
        let targets = pass_targets(&self.graph, &mut self.index, u, 0, at);
        self.index.work = work;
        targets.unwrap_or_default()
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
        let mut due: Vec<(f64, u32)> = targets
            .map(|(_, v)| (angles::pseudo(self.graph.nodes[v as usize] - pu), v))
            .collect();
        due.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        for (_, v) in due {
            self.graph.candidates += 1;
            if general_visible(&self.graph, &mut self.index, u, v as usize) {
                push_edge(&mut self.graph, u, v as usize);
                found.push(v);
            } else {
                self.graph.forbidden += 1;
            }
        }
    }
}

/// The `f32` at most `x` (x ≥ 0) nearest it: a held key stays a lower bound.
fn down_f32(x: f64) -> f32 {
    let f = x as f32;
    if f64::from(f) > x {
        f.next_down()
    } else {
        f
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
                        // A drag's frame: the goal moved within its free cell (2 px).
                        let c = pt(
                            (s.goal.x / 2.0).floor() * 2.0 + 1.0,
                            (s.goal.y / 2.0).floor() * 2.0 + 1.0,
                        );
                        let mut d = |n: u64| (r(n) as f64 / n as f64 - 0.5) * 1.8;
                        s.goal = pt(c.x + d(97), c.y + d(89));
                    }
                }
                let kept = planner.plan(&s, &PlanOptions::default());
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
