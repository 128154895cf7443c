//! Stage 8, exact build for concave obstacles (`convexify: false`): the grid build and
//! Lee's sweep over obstacle edges.

use super::*;

/// The exact build for concave obstacles: every pair tangent at both ends, each tested
/// on the grid. Past the same work budget as the convex build it hands over to a
/// rotational sweep over the obstacles' edges (Lee's algorithm), O(n² log n), when the
/// obstacles are simple polygons. A band with a room bridge (an obstacle with holes, or
/// bands enclosing a room) is not, and stays on the grid build: its two bridge edges
/// cross each other, so along rays through the crossing their order flips, and the
/// sweep's treap, ordered by comparisons made at each insertion's ray, would then hold a
/// wrong nearest edge. Taking them needs the bridge as a zero-width slit whose two visits
/// of each end act as one vertex (a segment along the slit runs through the wall on both
/// sides), which the sweep's per-vertex wedge tests do not model yet.
pub(super) fn build_exact_general(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Polygon],
    budget_factor: f64,
) {
    let k = g.nodes.len();
    let budget = WorkBudget::new(k, budget_factor);
    // Whether the sweep can take over (asked once, the first time the budget runs out).
    let mut sweepable: Option<bool> = None;
    index.work = 0;
    let cap = WorkBudget::new(k, MAX_GRID_WORK_PER_N2_LOG_N);
    for u in 0..k {
        general_edges_from_node(g, index, inflated, u, u + 1);
        g.grid_work = budget.fraction(index.work);
        if index.work > cap.limit {
            g.truncated = true;
            return;
        }
        if index.work > budget.limit
            && *sweepable.get_or_insert_with(|| {
                index
                    .polygons
                    .iter()
                    .all(|p| crate::stages::obstacles::is_simple(p))
            })
        {
            clear_for_sweep(g);
            build_general_sweep(g, index, inflated);
            return;
        }
    }
}

/// The concave build's pass from node `u`: every node from `first` on (but `u`) that is
/// tangent at both ends and not blocked, tested on the grid; the visible ones pushed as
/// edges. A full build passes `u + 1` (each pair once), an on-demand one 0. The
/// corners' neighbours come from the index's table, built from the same banded polygons.
pub(super) fn general_edges_from_node(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    _inflated: &[Polygon],
    u: usize,
    first: usize,
) {
    let k = g.nodes.len();
    if g.blocked[u] {
        return;
    }
    let pu = g.nodes[u];
    // On demand, only corners a path can turn at (the full build keeps the edges along
    // the outline to the other corners, which the teaching layers draw).
    let on_demand = first == 0;
    // Node v > 0 is obstacle vertex v − 1 of the grid's corner table (v < k − 1).
    let grid = &index.edge_grid;
    let corner = |v: usize| (v != 0 && v != k - 1).then(|| grid.corner(v - 1));
    let cu = corner(u);
    if on_demand && cu.is_some_and(|c| !c.turns) {
        return;
    }
    index.work += (k - first) as u64;
    let mut targets: Vec<usize> = Vec::new();
    // An on-demand pass from a corner leaves out the start and the goal: their own passes
    // find those edges (and their long segments are the costly ones).
    let corner_on_demand = on_demand && u != 0 && u != k - 1;
    for v in first..k {
        if v == u || g.blocked[v] || (corner_on_demand && (v == 0 || v == k - 1)) {
            continue;
        }
        let cv = corner(v);
        if on_demand && cv.is_some_and(|c| !c.turns) {
            continue;
        }
        let pv = g.nodes[v];
        if cu.is_some_and(|c| !tangent_at(pu, pv, c.prev, c.next))
            || cv.is_some_and(|c| !tangent_at(pv, pu, c.prev, c.next))
        {
            continue;
        }
        targets.push(v);
    }
    if on_demand && !index.bridged {
        nearest_along_axes(pu, &g.nodes, &mut targets);
    }
    // Tested in angular order around u, so that the edge that blocked one segment (the
    // index tries it first) blocks the next; pushed in the targets' order.
    let mut order: Vec<(f64, usize)> = targets
        .iter()
        .enumerate()
        .map(|(i, &v)| (pseudo_angle(g.nodes[v] - pu), i))
        .collect();
    order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let mut visible = vec![false; targets.len()];
    for &(_, i) in &order {
        let pv = g.nodes[targets[i]];
        // Tested from the lower-numbered end, as the full build does, so an on-demand
        // pass finds the full graph's edges (the test must not depend on which end asks:
        // near a bridge's crossing the two directions could round apart).
        let (a, b) = if u < targets[i] { (pu, pv) } else { (pv, pu) };
        visible[i] = pu == pv || !index.segment_blocked(a, b, [u32::MAX, u32::MAX]);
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
/// where a polygon has a room bridged in: a bridge's ends are rounded a few ulps into
/// the wall and a room's rim belongs to another region, so such a corner on the line
/// need not carry the line on (a random room map found a longer path).
fn nearest_along_axes(p: Point, nodes: &[Point], targets: &mut Vec<usize>) {
    // Per direction (+x, −x, +y, −y): the nearest distance and the targets at it.
    let mut best: [(f64, Vec<usize>); 4] = Default::default();
    for b in best.iter_mut() {
        b.0 = f64::INFINITY;
    }
    targets.retain(|&v| {
        let d = nodes[v] - p;
        let (slot, dist) = match (d.x, d.y) {
            (x, y) if y == 0.0 && x > 0.0 => (0, x),
            (x, y) if y == 0.0 && x < 0.0 => (1, -x),
            (x, y) if x == 0.0 && y > 0.0 => (2, y),
            (x, y) if x == 0.0 && y < 0.0 => (3, -y),
            _ => return true,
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
/// passes into an interior there.
pub(super) fn build_general_sweep(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Polygon],
) {
    let k = g.nodes.len();
    let goal = k - 1;
    // Copies, so the index stays free for the few segment tests done one by one.
    let polys: Vec<Polygon> = index.polygons.clone();
    let reversed: Vec<bool> = index.reversed.clone();
    let polys = &polys;
    let first_node = NodeScratch::new(inflated).first_node;
    // Edges as (polygon, j): q_j → q_{j+1} of the counter-clockwise copy.
    let mut edges: Vec<(u32, u32)> = Vec::new();
    for (qi, q) in polys.iter().enumerate() {
        edges.extend((0..q.len() as u32).map(|j| (qi as u32, j)));
    }
    let ends = |e: u32| {
        let (qi, j) = edges[e as usize];
        let q = &polys[qi as usize];
        (q[j as usize], q[(j as usize + 1) % q.len()])
    };
    // Node of vertex j of the counter-clockwise copy of polygon qi.
    let node_of = |qi: usize, j: usize| {
        let m = polys[qi].len();
        first_node[qi] + if reversed[qi] { m - 1 - j } else { j }
    };
    let ccw_index = |qi: usize, vi: usize| {
        let m = polys[qi].len();
        if reversed[qi] {
            m - 1 - vi
        } else {
            vi
        }
    };
    let on_boundary = |p: Point| {
        polys.iter().any(|q| {
            let m = q.len();
            (0..m).any(|j| crate::geom::on_segment(p, q[j], q[(j + 1) % m]))
        })
    };
    let goal_on_boundary = on_boundary(g.nodes[goal]);
    let mut events: Vec<SweepEvent> = Vec::new();
    let mut tree = RayTreap::default();
    let mut in_tree = vec![false; edges.len()];
    // The edge e (from its start or end point p on the current ray) before edge f?
    let before_edge = |pu: Point, e: u32, p: Point, f: u32| -> bool {
        let (fa, fb) = ends(f);
        let (ea, eb) = ends(e);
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
    };
    for u in 0..goal {
        if g.blocked[u] {
            continue;
        }
        let pu = g.nodes[u];
        let own = g.node_polygon[u];
        let nbu = own.map(|pv| neighbours_of(inflated, pv));
        // Pairs once (v > u), not blocked, tangent at both ends.
        let is_candidate: Vec<bool> = (0..k)
            .map(|v| {
                v > u
                    && !g.blocked[v]
                    && nbu.is_none_or(|(a, b)| tangent_at(pu, g.nodes[v], a, b))
                    && g.node_polygon[v].is_none_or(|pvv| {
                        let (a, b) = neighbours_of(inflated, pvv);
                        tangent_at(g.nodes[v], pu, a, b)
                    })
            })
            .collect();
        let candidate = |v: usize| is_candidate[v];
        if own.is_none() && on_boundary(pu) {
            // A start on an obstacle's boundary: its few segments are tested one by one.
            for v in u + 1..k {
                if candidate(v) {
                    g.candidates += 1;
                    if pu == g.nodes[v] || !index.segment_blocked(pu, g.nodes[v], [u32::MAX; 2]) {
                        push_edge(g, u, v);
                    } else {
                        g.forbidden += 1;
                    }
                }
            }
            continue;
        }
        events.clear();
        for e in 0..edges.len() {
            let (a, b) = ends(e as u32);
            let (s, t) = match orient(pu, a, b) {
                Orientation::Collinear => continue,
                Orientation::CounterClockwise => (a, b),
                Orientation::Clockwise => (b, a),
            };
            events.push(SweepEvent {
                p: s,
                kind: 2,
                poly: e as u32,
                node: 0,
            });
            events.push(SweepEvent {
                p: t,
                kind: 0,
                poly: e as u32,
                node: 0,
            });
        }
        for (qi, q) in polys.iter().enumerate() {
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
        } else if candidate(goal) {
            g.candidates += 1;
            push_edge(g, u, goal);
        }
        events.sort_unstable_by(|a, b| {
            angle_order(pu, a.p, b.p)
                .then(a.kind.cmp(&b.kind))
                .then_with(|| {
                    if a.kind != 1 || a.p == b.p {
                        std::cmp::Ordering::Equal
                    } else if nearer_on_ray(pu, a.p, b.p) {
                        std::cmp::Ordering::Less
                    } else {
                        std::cmp::Ordering::Greater
                    }
                })
        });
        tree.clear();
        in_tree.iter_mut().for_each(|x| *x = false);
        let own_wedge = own.map(|(pi, vi)| {
            let q = &polys[pi as usize];
            let m = q.len();
            let j = ccw_index(pi as usize, vi as usize);
            (q[(j + m - 1) % m], q[(j + 1) % m], pi as usize)
        });
        for lap in 0..2 {
            let mut ray_closed = false;
            let mut last_ray: Option<Point> = None;
            for ev in events.iter() {
                match ev.kind {
                    0 if in_tree[ev.poly as usize] => {
                        tree.remove(ev.poly, |f| before_edge(pu, ev.poly, ev.p, f));
                        in_tree[ev.poly as usize] = false;
                    }
                    2 => {
                        tree.insert(ev.poly, |f| before_edge(pu, ev.poly, ev.p, f));
                        in_tree[ev.poly as usize] = true;
                    }
                    1 if lap == 1 => {
                        if last_ray.is_none_or(|r| !angle_order(pu, r, ev.p).is_eq()) {
                            ray_closed = false;
                        }
                        last_ray = Some(ev.p);
                        let pv = ev.p;
                        let v = if ev.poly == u32::MAX {
                            goal
                        } else {
                            node_of(ev.poly as usize, ev.node as usize)
                        };
                        if candidate(v) {
                            g.candidates += 1;
                            let blocked = if v == goal && goal_on_boundary {
                                index.segment_blocked(pu, pv, [u32::MAX; 2])
                            } else {
                                ray_closed
                                    || tree.first().is_some_and(|f| {
                                        let (fa, fb) = ends(f);
                                        orient(fa, fb, pv) == flip(orient(fa, fb, pu))
                                    })
                                    || own_wedge.is_some_and(|(prev, next, _)| {
                                        into_interior(
                                            orient(prev, pu, next),
                                            orient(pu, next, pv),
                                            orient(pu, pv, prev),
                                        )
                                    })
                                    || (ev.poly != u32::MAX && {
                                        let q = &polys[ev.poly as usize];
                                        let m = q.len();
                                        let j = ev.node as usize;
                                        let (prev, next) = (q[(j + m - 1) % m], q[(j + 1) % m]);
                                        into_interior(
                                            orient(prev, pv, next),
                                            orient(pv, next, pu),
                                            orient(pv, pu, prev),
                                        )
                                    })
                            };
                            if blocked {
                                g.forbidden += 1;
                            } else {
                                push_edge(g, u, v);
                            }
                        }
                        if ev.poly != u32::MAX && !ray_closed {
                            // Passing through this vertex: into an interior on either side?
                            let q = &polys[ev.poly as usize];
                            let m = q.len();
                            let j = ev.node as usize;
                            let (prev, next) = (q[(j + m - 1) % m], q[(j + 1) % m]);
                            let turn = orient(prev, pv, next);
                            let (a, b) = (orient(pv, next, pu), orient(pv, pu, prev));
                            ray_closed =
                                into_interior(turn, a, b) || into_interior(turn, flip(a), flip(b));
                        }
                    }
                    _ => {}
                }
            }
        }
    }
}
