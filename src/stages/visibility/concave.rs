//! Stage 8, exact build for concave obstacles (`convexify: false`): the grid build and
//! Lee's sweep over obstacle edges.

use super::edges::Corner;
use super::grid::{clear_for_sweep, NodeScratch, WorkBudget};
use super::index::ObstacleIndex;
use super::sweep::{angle_order, nearer_on_ray, sort_events, RayTreap, SweepEvent};
use super::taut::{taut, taut_side};
use super::{neighbours_of, push_edge, tangent_at, VisibilityGraph, MAX_GRID_WORK_PER_N2_LOG_N};
use crate::geom::{into_interior, orient, Bbox, Orientation, Point, Ring, Vector};

/// The exact build for concave obstacles: every pair tangent at both ends, each tested
/// on the grid. Past the same work budget as the convex build it hands over to a
/// rotational sweep over the obstacles' edges (Lee's algorithm), O(n² log n), when the
/// obstacles are simple polygons; otherwise it goes on up to
/// [`MAX_GRID_WORK_PER_N2_LOG_N`] and stops there, the graph `truncated`. Past `cap`
/// work units in all (grid build and sweep) it is `truncated` too. A polygon with holes
/// (a wall around rooms) stays on the grid build: the sweep reads every ring as a solid
/// polygon, and a room's ring bounds free space.
pub(super) fn build_exact_general(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Ring],
    budget_factor: f64,
    cap: u64,
) {
    let k = g.nodes.len();
    let budget = WorkBudget::new(k, budget_factor);
    // Whether the sweep can take over (asked once, the first time the budget runs out).
    let mut sweepable: Option<bool> = None;
    index.work = 0;
    let bound = WorkBudget::new(k, MAX_GRID_WORK_PER_N2_LOG_N);
    for u in 0..k {
        general_edges_from_node(g, index, u, u + 1, None);
        g.grid_work = budget.fraction(index.work);
        if index.work > cap {
            g.truncated = true;
            return;
        }
        let over_bound = index.work > bound.limit;
        if !over_bound && index.work <= budget.limit {
            continue;
        }
        if *sweepable.get_or_insert_with(|| {
            // (The sweep reads every ring as a solid polygon: not a hole.)
            !index.has_holes() && index.polygons.iter().all(|p| crate::geom::is_simple(p))
        }) {
            clear_for_sweep(g);
            build_general_sweep(g, index, inflated, cap);
            return;
        }
        if over_bound {
            g.truncated = true;
            return;
        }
    }
}

/// What decides, in the concave build's pass from node `u`, whether a node is a
/// candidate (tangent at both ends, allowed by the taut rule); the lazy graph's obstacle
/// edits ask it again for the targets an edit touches ([`PassFrom::candidate`]).
pub(super) struct PassFrom {
    u: usize,
    pu: Point,
    cu: Option<Corner>,
    /// Only corners a path can turn at, the start and goal left out from a corner.
    on_demand: bool,
    corner_on_demand: bool,
    /// The taut rule (a search reached u from this point): successors on one side only.
    taut_rule: Option<(Point, Orientation)>,
}

impl PassFrom {
    /// The pass from `u` (`first`: 0 on demand, `u + 1` in a full build); `None` when
    /// `u` has none (blocked, or on demand a corner no shortest path turns at).
    pub(super) fn new(
        g: &VisibilityGraph,
        index: &ObstacleIndex,
        u: usize,
        first: usize,
        from: Option<Point>,
    ) -> Option<PassFrom> {
        if g.blocked[u] {
            return None;
        }
        let k = g.nodes.len();
        let pu = g.nodes[u];
        // On demand, only corners a path can turn at (the full build keeps the edges along
        // the outline to the other corners, which the teaching layers draw).
        let on_demand = first == 0;
        let cu = corner_of(index, k, u);
        if on_demand && cu.is_some_and(|c| !c.turns) {
            return None;
        }
        let taut_rule = match (from, &cu) {
            (Some(f), Some(c)) if f != pu => taut_side(f, pu, c.prev, c.next).map(|s| (f, s)),
            _ => None,
        };
        Some(PassFrom {
            u,
            pu,
            cu,
            on_demand,
            // An on-demand pass from a corner leaves out the start and the goal: their own
            // passes find those edges (and their long segments are the costly ones).
            corner_on_demand: on_demand && u != 0 && u != k - 1,
            taut_rule,
        })
    }

    /// Whether node `v` is one this pass tests for visibility (before the nearest-along-
    /// axes filter of an on-demand pass without bridges).
    pub(super) fn candidate(&self, g: &VisibilityGraph, index: &ObstacleIndex, v: usize) -> bool {
        let k = g.nodes.len();
        if v == self.u || g.blocked[v] || (self.corner_on_demand && (v == 0 || v == k - 1)) {
            return false;
        }
        // What needs only v's point first (u's tangent, the taut rule: most nodes of a big
        // map fail one), then v's corner from the table (a load per node passed).
        let (pu, pv) = (self.pu, g.nodes[v]);
        if self
            .cu
            .as_ref()
            .is_some_and(|c| !tangent_at(pu, pv, c.prev, c.next))
            || self
                .taut_rule
                .is_some_and(|(f, side)| !taut(f, pu, pv, side))
        {
            return false;
        }
        let cv = corner_of(index, k, v);
        if self.on_demand && cv.as_ref().is_some_and(|c| !c.turns) {
            return false;
        }
        cv.is_none_or(|c| tangent_at(pv, pu, c.prev, c.next))
    }

    /// Whether no node v whose segment from u meets box `b` is a candidate, by u's end
    /// alone: every point of the box lies strictly off u's tangent lines (its neighbours
    /// strictly on either side) or strictly on the side the taut rule leaves out. Each
    /// test is the sign of orient(u, w, ·) or orient(from, u, w), linear in w: strict at
    /// the box's four corners, it holds over the box, and at every such v (u + t (w − u),
    /// t ≥ 1, for a point w of the box), so the edit path need not look behind the box.
    pub(super) fn rules_out_box(&self, b: &Bbox) -> bool {
        use Orientation::{Clockwise as Cw, CounterClockwise as Ccw};
        let corners = b.corners();
        let pu = self.pu;
        let off_tangent = self.cu.as_ref().is_some_and(|c| {
            let sides = |w: &Point| (orient(pu, *w, c.prev), orient(pu, *w, c.next));
            let first = sides(&corners[0]);
            matches!(first, (Ccw, Cw) | (Cw, Ccw)) && corners[1..].iter().all(|w| sides(w) == first)
        });
        off_tangent
            || self.taut_rule.is_some_and(|(f, side)| {
                let other = if side == Ccw { Cw } else { Ccw };
                side != Orientation::Collinear && corners.iter().all(|&w| orient(f, pu, w) == other)
            })
    }
}

/// Node v's corner in the concave corner table (`None` for the start and the goal):
/// node v > 0 is obstacle vertex v − 1 of the table (v < k − 1).
fn corner_of(index: &ObstacleIndex, k: usize, v: usize) -> Option<Corner> {
    (v != 0 && v != k - 1).then(|| *index.edge_grid.corner(v - 1))
}

/// Whether the segment between nodes `u` and `v` is free, as every concave pass tests it:
/// from the lower-numbered end (the test must not depend on which end asks: near a
/// bridge's crossing the two directions could round apart).
pub(super) fn general_visible(
    g: &VisibilityGraph,
    index: &mut ObstacleIndex,
    u: usize,
    v: usize,
) -> bool {
    let (pu, pv) = (g.nodes[u], g.nodes[v]);
    let (a, b) = if u < v { (pu, pv) } else { (pv, pu) };
    pu == pv || !index.segment_blocked(a, b, [u32::MAX, u32::MAX])
}

/// The concave build's pass from node `u`: every node from `first` on (but `u`) that is
/// tangent at both ends and not blocked, tested on the grid; the visible ones pushed as
/// edges. A full build passes `u + 1` (each pair once), an on-demand one 0. The
/// corners' neighbours come from the index's table, built from the same banded polygons.
pub(super) fn general_edges_from_node(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    u: usize,
    first: usize,
    from: Option<Point>,
) {
    let Some(targets) = pass_targets(g, index, u, first, from) else {
        return;
    };
    let pu = g.nodes[u];
    // Tested in angular order around u, so that the edge that blocked one segment (the
    // index tries it first) blocks the next; pushed in the targets' order.
    let angles: Vec<f64> = targets
        .iter()
        .map(|&v| pseudo_angle(g.nodes[v] - pu))
        .collect();
    let mut visible = vec![false; targets.len()];
    for i in crate::geom::order_by(&angles) {
        let i = i as usize;
        visible[i] = general_visible(g, index, u, targets[i]);
    }
    g.candidates += targets.len();
    for (&v, seen) in targets.iter().zip(visible) {
        if seen {
            push_edge(g, u, v);
        } else {
            g.forbidden += 1;
        }
    }
}

/// The nodes the concave pass from `u` tests (see [`general_edges_from_node`]): from
/// `first` on, the candidates of [`PassFrom`], on demand only the nearest along each axis;
/// `None` when `u` has no pass. Its work is counted.
pub(super) fn pass_targets(
    g: &VisibilityGraph,
    index: &mut ObstacleIndex,
    u: usize,
    first: usize,
    from: Option<Point>,
) -> Option<Vec<usize>> {
    let k = g.nodes.len();
    let pass = PassFrom::new(g, index, u, first, from)?;
    index.work += (k - first) as u64;
    let mut targets: Vec<usize> = (first..k)
        .filter(|&v| pass.candidate(g, index, v))
        .collect();
    if pass.on_demand && !index.bridged {
        nearest_along_axes(g.nodes[u], &g.nodes, &mut targets);
    }
    Some(targets)
}

/// A number that grows with the direction's angle (in [0, 4), no trigonometry); only
/// the order matters.
fn pseudo_angle(d: Vector) -> f64 {
    let s = d.x.abs() + d.y.abs();
    if s == 0.0 {
        return 0.0;
    }
    let p = d.x / s; // 1 at 0°, −1 at 180°
    if d.y >= 0.0 {
        1.0 - p
    } else {
        3.0 + p
    }
}

/// The targets of an on-demand pass from `p` that are worth a segment test: of those
/// straight along an axis from `p` only the nearest in each of the four directions (all
/// of them at that distance). A farther one's segment runs through the nearest, which the
/// search reaches for the same length and whose own pass goes on along the line. Maps
/// and combs line their corners up along axes: a tooth's tip otherwise tested a segment
/// to every other tip, each running past all the tips between (O(n) passes of O(n)
/// segments of O(n)). Other directions are rarely shared and kept as they are. Not used
/// where a ring visits a point twice (an outline kept whole across its crossings): such
/// a corner on the line need not carry the line on. (Rooms are rings of their own, no
/// longer bridged in with rounded ends, and take the filter.)
fn nearest_along_axes(p: Point, nodes: &[Point], targets: &mut Vec<usize>) {
    // Per direction (+x, −x, +y, −y): the nearest distance and the targets at it.
    let mut best: [(f64, Vec<usize>); 4] = Default::default();
    for b in best.iter_mut() {
        b.0 = f64::INFINITY;
    }
    targets.retain(|&v| {
        let Some((slot, dist)) = axis_slot(nodes[v] - p) else {
            return true;
        };
        let b = &mut best[slot];
        if dist < b.0 {
            *b = (dist, vec![v]);
        } else if dist == b.0 {
            b.1.push(v);
        }
        false
    });
    for (_, vs) in best {
        targets.extend(vs);
    }
}

/// The axis direction `d` runs straight along (0: +x, 1: −x, 2: +y, 3: −y) and its
/// length; `None` off the axes (or zero).
pub(super) fn axis_slot(d: Vector) -> Option<(usize, f64)> {
    match (d.x, d.y) {
        (x, y) if y == 0.0 && x > 0.0 => Some((0, x)),
        (x, y) if y == 0.0 && x < 0.0 => Some((1, -x)),
        (x, y) if x == 0.0 && y > 0.0 => Some((2, y)),
        (x, y) if x == 0.0 && y < 0.0 => Some((3, -y)),
        _ => None,
    }
}

pub(super) fn flip(o: Orientation) -> Orientation {
    match o {
        Orientation::CounterClockwise => Orientation::Clockwise,
        Orientation::Clockwise => Orientation::CounterClockwise,
        Orientation::Collinear => Orientation::Collinear,
    }
}

/// The concave build's sweep: around each node u, the obstacle edges the ray crosses
/// strictly, nearest first, in a treap (simple, pairwise disjoint polygons: edges meet
/// only at shared vertices, so their order along rays never changes); the vertices on
/// the ray itself are taken nearest first, each closing the ray beyond it if the ray
/// passes into an interior there. Each node's pass counts the nodes and events it looks
/// at as work; past `cap` in all the graph is `truncated`.
fn build_general_sweep(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Ring],
    cap: u64,
) {
    let k = g.nodes.len();
    let sweep = GeneralSweep::new(g, index, inflated);
    let mut state = SweepState {
        events: Vec::new(),
        tree: RayTreap::default(),
        in_tree: vec![false; sweep.edges.len()],
    };
    for u in 0..k - 1 {
        if g.blocked[u] {
            continue;
        }
        let pu = g.nodes[u];
        let candidate = tangent_candidates(g, inflated, u);
        if g.node_polygon[u].is_none() && sweep.on_boundary(pu) {
            // A start on an obstacle's boundary: its few segments are tested one by one.
            for v in (u + 1..k).filter(|&v| candidate[v]) {
                g.candidates += 1;
                if pu == g.nodes[v] || !index.segment_blocked(pu, g.nodes[v], [u32::MAX; 2]) {
                    push_edge(g, u, v);
                } else {
                    g.forbidden += 1;
                }
            }
            continue;
        }
        sweep.events_around(g, u, &candidate, &mut state.events);
        index.work += (k + state.events.len()) as u64;
        if index.work > cap {
            g.truncated = true;
            return;
        }
        sweep.sweep_around(g, index, u, &candidate, &mut state);
    }
}

/// The nodes v > u that node u may join: not blocked, and tangent at both ends.
fn tangent_candidates(g: &VisibilityGraph, inflated: &[Ring], u: usize) -> Vec<bool> {
    let pu = g.nodes[u];
    let nbu = g.node_polygon[u].map(|pv| neighbours_of(inflated, pv));
    (0..g.nodes.len())
        .map(|v| {
            v > u
                && !g.blocked[v]
                && nbu.is_none_or(|(a, b)| tangent_at(pu, g.nodes[v], a, b))
                && g.node_polygon[v].is_none_or(|pvv| {
                    let (a, b) = neighbours_of(inflated, pvv);
                    tangent_at(g.nodes[v], pu, a, b)
                })
        })
        .collect()
}

/// What the concave sweep reads: the index's counter-clockwise polygons (copies, so the
/// index stays free for the few segment tests done one by one), their edges and nodes.
struct GeneralSweep {
    polys: Vec<Ring>,
    reversed: Vec<bool>,
    first_node: Vec<usize>,
    /// Edges as (polygon, j): q_j → q_{j+1} of the counter-clockwise copy.
    edges: Vec<(u32, u32)>,
    /// Whether the goal lies on an obstacle's boundary (its segments are then tested
    /// one by one).
    goal_on_boundary: bool,
}

/// The sweep's buffers, kept from node to node.
struct SweepState {
    events: Vec<SweepEvent>,
    tree: RayTreap,
    in_tree: Vec<bool>,
}

impl GeneralSweep {
    fn new(g: &VisibilityGraph, index: &ObstacleIndex, inflated: &[Ring]) -> GeneralSweep {
        let polys: Vec<Ring> = index.polygons.clone();
        let mut edges: Vec<(u32, u32)> = Vec::new();
        for (qi, q) in polys.iter().enumerate() {
            edges.extend((0..q.len() as u32).map(|j| (qi as u32, j)));
        }
        let mut sweep = GeneralSweep {
            polys,
            reversed: index.reversed.clone(),
            first_node: NodeScratch::new(inflated).first_node,
            edges,
            goal_on_boundary: false,
        };
        sweep.goal_on_boundary = sweep.on_boundary(g.nodes[g.nodes.len() - 1]);
        sweep
    }

    fn ends(&self, e: u32) -> (Point, Point) {
        let (qi, j) = self.edges[e as usize];
        let q = &self.polys[qi as usize];
        (q[j as usize], q[(j as usize + 1) % q.len()])
    }

    /// Node of vertex j of the counter-clockwise copy of polygon qi.
    fn node_of(&self, qi: usize, j: usize) -> usize {
        let m = self.polys[qi].len();
        self.first_node[qi] + if self.reversed[qi] { m - 1 - j } else { j }
    }

    /// The neighbours of vertex j of the counter-clockwise copy of polygon qi.
    fn around(&self, qi: usize, j: usize) -> (Point, Point) {
        let q = &self.polys[qi];
        let m = q.len();
        (q[(j + m - 1) % m], q[(j + 1) % m])
    }

    fn on_boundary(&self, p: Point) -> bool {
        self.polys.iter().any(|q| {
            let m = q.len();
            (0..m).any(|j| crate::geom::on_segment(p, q[j], q[(j + 1) % m]))
        })
    }

    /// The edge e (from its start or end point p on the current ray from pu) before edge f?
    fn before_edge(&self, pu: Point, e: u32, p: Point, f: u32) -> bool {
        let (fa, fb) = self.ends(f);
        let (ea, eb) = self.ends(e);
        let other = if ea == p { eb } else { ea };
        if fa == p || fb == p {
            // A shared vertex: the edge whose far end lies on u's side of the other is nearer.
            let f_other = if fa == p { fb } else { fa };
            return orient(p, other, f_other) != orient(p, other, pu);
        }
        let (fs, fe) = if orient(pu, fa, fb) == Orientation::CounterClockwise {
            (fa, fb)
        } else {
            (fb, fa)
        };
        for t in [fs, fe] {
            if orient(pu, t, p) == Orientation::Collinear && angle_order(pu, t, p).is_eq() {
                return nearer_on_ray(pu, p, t);
            }
        }
        orient(fa, fb, p) != flip(orient(fa, fb, pu))
    }

    /// The events around node u, in angular order: each edge's start (kind 2) and end
    /// (kind 0), and every vertex and the goal (kind 1, nearest first on a ray). A goal
    /// at u itself is joined here.
    fn events_around(
        &self,
        g: &mut VisibilityGraph,
        u: usize,
        candidate: &[bool],
        events: &mut Vec<SweepEvent>,
    ) {
        let goal = g.nodes.len() - 1;
        let pu = g.nodes[u];
        events.clear();
        for e in 0..self.edges.len() {
            let (a, b) = self.ends(e as u32);
            let (s, t) = match orient(pu, a, b) {
                Orientation::Collinear => continue,
                Orientation::CounterClockwise => (a, b),
                Orientation::Clockwise => (b, a),
            };
            let poly = e as u32;
            events.push(SweepEvent {
                p: s,
                kind: 2,
                poly,
                node: 0,
            });
            events.push(SweepEvent {
                p: t,
                kind: 0,
                poly,
                node: 0,
            });
        }
        for (qi, q) in self.polys.iter().enumerate() {
            for (j, &w) in q.iter().enumerate() {
                if w != pu {
                    events.push(SweepEvent {
                        p: w,
                        kind: 1,
                        poly: qi as u32,
                        node: j as u32,
                    });
                }
            }
        }
        if g.nodes[goal] != pu {
            events.push(SweepEvent {
                p: g.nodes[goal],
                kind: 1,
                poly: u32::MAX,
                node: 0,
            });
        } else if candidate[goal] {
            g.candidates += 1;
            push_edge(g, u, goal);
        }
        sort_events(pu, events);
    }

    /// Two laps of the ray around node u over `state.events`: the first fills the treap
    /// with the edges the ray crosses at its start, the second joins u to each candidate
    /// vertex it meets unblocked.
    fn sweep_around(
        &self,
        g: &mut VisibilityGraph,
        index: &mut ObstacleIndex,
        u: usize,
        candidate: &[bool],
        state: &mut SweepState,
    ) {
        let goal = g.nodes.len() - 1;
        let pu = g.nodes[u];
        let SweepState {
            events,
            tree,
            in_tree,
        } = state;
        tree.clear();
        in_tree.iter_mut().for_each(|x| *x = false);
        // u's own corner: the wedge of its polygon's interior at u.
        let own_wedge = g.node_polygon[u].map(|(pi, vi)| {
            let m = self.polys[pi as usize].len();
            let j = if self.reversed[pi as usize] {
                m - 1 - vi as usize
            } else {
                vi as usize
            };
            self.around(pi as usize, j)
        });
        for lap in 0..2 {
            let mut ray_closed = false;
            let mut last_ray: Option<Point> = None;
            for ev in events.iter() {
                match ev.kind {
                    0 if in_tree[ev.poly as usize] => {
                        tree.remove(ev.poly, |f| self.before_edge(pu, ev.poly, ev.p, f));
                        in_tree[ev.poly as usize] = false;
                    }
                    2 => {
                        tree.insert(ev.poly, |f| self.before_edge(pu, ev.poly, ev.p, f));
                        in_tree[ev.poly as usize] = true;
                    }
                    1 if lap == 1 => {
                        if last_ray.is_none_or(|r| !angle_order(pu, r, ev.p).is_eq()) {
                            ray_closed = false;
                        }
                        last_ray = Some(ev.p);
                        let v = if ev.poly == u32::MAX {
                            goal
                        } else {
                            self.node_of(ev.poly as usize, ev.node as usize)
                        };
                        if candidate[v] {
                            g.candidates += 1;
                            let blocked = if v == goal && self.goal_on_boundary {
                                index.segment_blocked(pu, ev.p, [u32::MAX; 2])
                            } else {
                                ray_closed || self.blocked_on_ray(pu, ev, tree.first(), own_wedge)
                            };
                            if blocked {
                                g.forbidden += 1;
                            } else {
                                push_edge(g, u, v);
                            }
                        }
                        if ev.poly != u32::MAX && !ray_closed {
                            ray_closed = self.closes_ray(pu, ev);
                        }
                    }
                    _ => {}
                }
            }
        }
    }

    /// Whether the segment from pu to the vertex event `ev` (the ray still open before
    /// it) is blocked: by the nearest edge the ray crosses (`first`), or by running into
    /// the interior at either end (`own_wedge`: pu's neighbours when pu is a corner).
    fn blocked_on_ray(
        &self,
        pu: Point,
        ev: &SweepEvent,
        first: Option<u32>,
        own_wedge: Option<(Point, Point)>,
    ) -> bool {
        let pv = ev.p;
        first.is_some_and(|f| {
            let (fa, fb) = self.ends(f);
            orient(fa, fb, pv) == flip(orient(fa, fb, pu))
        }) || own_wedge.is_some_and(|(prev, next)| {
            into_interior(
                orient(prev, pu, next),
                orient(pu, next, pv),
                orient(pu, pv, prev),
            )
        }) || (ev.poly != u32::MAX && {
            let (prev, next) = self.around(ev.poly as usize, ev.node as usize);
            into_interior(
                orient(prev, pv, next),
                orient(pv, next, pu),
                orient(pv, pu, prev),
            )
        })
    }

    /// Whether the ray from pu, passing through the vertex event `ev`, goes into an
    /// interior on either side there (then it is closed beyond).
    fn closes_ray(&self, pu: Point, ev: &SweepEvent) -> bool {
        let pv = ev.p;
        let (prev, next) = self.around(ev.poly as usize, ev.node as usize);
        let turn = orient(prev, pv, next);
        let (a, b) = (orient(pv, next, pu), orient(pv, pu, prev));
        into_interior(turn, a, b) || into_interior(turn, flip(a), flip(b))
    }
}
