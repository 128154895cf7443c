//! Stage 8, exact convex build by Lee's rotational sweep: the O(n² log n) fallback.

use super::grid::NodeScratch;
use super::index::ObstacleIndex;
use super::{edge_signs, neighbours_of, push_edge, tangent_at, VisibilityGraph};
use crate::geom::{orient, segment_enters_convex, Orientation, Point, Ring, Vector};

// ---- the rotational sweep (Lee): the exact convex build in O(n² log n) -----------------

/// How a polygon looks from the sweep's centre u: its vertex at the least angle (`lo`)
/// and at the greatest (`hi`, counter-clockwise), the near chain running from `hi` to `lo`.
#[derive(Debug, Clone, Copy, Default)]
struct SeenFrom {
    lo: u32,
    hi: u32,
}

/// A sweep event: at the angle of `p`, a polygon ends (0), a candidate is asked (1) or a
/// polygon starts (2); ties are taken in that order.
#[derive(Debug, Clone, Copy)]
pub(super) struct SweepEvent {
    pub(super) p: Point,
    pub(super) kind: u8,
    pub(super) poly: u32,
    pub(super) node: u32,
}

/// A treap of the polygons the sweep ray crosses, nearest first. Its order is set by
/// comparisons at the ray of each insertion or removal; disjoint convex polygons keep
/// their order along every ray that meets both, so it stays right as the ray turns.
#[derive(Debug, Default)]
pub(super) struct RayTreap {
    pub(super) poly: Vec<u32>,
    pub(super) left: Vec<u32>,
    pub(super) right: Vec<u32>,
    prio: Vec<u32>,
    root: u32,
    pub(super) seed: u32,
}

const NIL: u32 = u32::MAX;

impl RayTreap {
    pub(super) fn clear(&mut self) {
        self.poly.clear();
        self.left.clear();
        self.right.clear();
        self.prio.clear();
        self.root = NIL;
        if self.seed == 0 {
            self.seed = 0x9E37_79B9;
        }
    }

    /// `before(y)`: whether the key goes before the polygon y.
    pub(super) fn split(&mut self, t: u32, before: &mut impl FnMut(u32) -> bool) -> (u32, u32) {
        if t == NIL {
            return (NIL, NIL);
        }
        let i = t as usize;
        if before(self.poly[i]) {
            let (l, r) = self.split(self.left[i], before);
            self.left[i] = r;
            (l, t)
        } else {
            let (l, r) = self.split(self.right[i], before);
            self.right[i] = l;
            (t, r)
        }
    }

    pub(super) fn merge(&mut self, a: u32, b: u32) -> u32 {
        if a == NIL {
            return b;
        }
        if b == NIL {
            return a;
        }
        if self.prio[a as usize] > self.prio[b as usize] {
            let r = self.merge(self.right[a as usize], b);
            self.right[a as usize] = r;
            a
        } else {
            let l = self.merge(a, self.left[b as usize]);
            self.left[b as usize] = l;
            b
        }
    }

    pub(super) fn insert(&mut self, poly: u32, mut before: impl FnMut(u32) -> bool) {
        // xorshift32 priorities: expected O(log n) depth whatever the insertion order.
        self.seed ^= self.seed << 13;
        self.seed ^= self.seed >> 17;
        self.seed ^= self.seed << 5;
        let node = self.poly.len() as u32;
        self.poly.push(poly);
        self.left.push(NIL);
        self.right.push(NIL);
        self.prio.push(self.seed);
        let (l, r) = self.split(self.root, &mut before);
        let m = self.merge(l, node);
        self.root = self.merge(m, r);
    }

    pub(super) fn remove(&mut self, poly: u32, mut before: impl FnMut(u32) -> bool) {
        self.root = self.remove_from(self.root, poly, &mut before);
    }

    fn remove_from(&mut self, t: u32, poly: u32, before: &mut impl FnMut(u32) -> bool) -> u32 {
        if t == NIL {
            debug_assert!(false, "removing a polygon the sweep does not hold");
            return NIL;
        }
        let i = t as usize;
        if self.poly[i] == poly {
            return self.merge(self.left[i], self.right[i]);
        }
        if before(self.poly[i]) {
            let l = self.remove_from(self.left[i], poly, before);
            self.left[i] = l;
        } else {
            let r = self.remove_from(self.right[i], poly, before);
            self.right[i] = r;
        }
        t
    }

    pub(super) fn first(&self) -> Option<u32> {
        let mut t = self.root;
        if t == NIL {
            return None;
        }
        while self.left[t as usize] != NIL {
            t = self.left[t as usize];
        }
        Some(self.poly[t as usize])
    }
}

/// Angle order around u, exact: the half-plane (from +x counter-clockwise in maths axes),
/// then orientation.
pub(super) fn angle_order(u: Point, a: Point, b: Point) -> std::cmp::Ordering {
    let half = |p: Point| u8::from(!(p.y > u.y || (p.y == u.y && p.x > u.x)));
    half(a).cmp(&half(b)).then_with(|| match orient(u, a, b) {
        Orientation::CounterClockwise => std::cmp::Ordering::Less,
        Orientation::Clockwise => std::cmp::Ordering::Greater,
        Orientation::Collinear => std::cmp::Ordering::Equal,
    })
}

/// Sort sweep events around `u`: by angle, ties by kind, candidates on one ray nearest
/// first. The one event sort of both sweeps (the convex one takes such ties in any
/// order): each sort closure is a whole copy of a sort in the wasm.
pub(super) fn sort_events(u: Point, events: &mut [SweepEvent]) {
    events.sort_unstable_by(|a, b| {
        angle_order(u, a.p, b.p)
            .then(a.kind.cmp(&b.kind))
            .then_with(|| {
                if a.kind != 1 || a.p == b.p {
                    std::cmp::Ordering::Equal
                } else if nearer_on_ray(u, a.p, b.p) {
                    std::cmp::Ordering::Less
                } else {
                    std::cmp::Ordering::Greater
                }
            })
    });
}

/// For p, q on one ray from u: whether p is nearer (exact: one coordinate moves along it).
pub(super) fn nearer_on_ray(u: Point, p: Point, q: Point) -> bool {
    if p.x != u.x {
        if p.x > u.x {
            p.x < q.x
        } else {
            p.x > q.x
        }
    } else if p.y > u.y {
        p.y < q.y
    } else {
        p.y > q.y
    }
}

/// The near-chain edge of polygon `q` (seen from u as `sf`) that the ray u → e crosses,
/// e's direction strictly inside the polygon's angular interval (binary search).
fn crossed_edge(u: Point, e: Point, q: &[Point], sf: SeenFrom) -> (Point, Point) {
    let m = q.len();
    let len = (sf.lo as usize + m - sf.hi as usize) % m;
    let at = |t: usize| q[(sf.hi as usize + t) % m];
    // Largest t with chain vertex t strictly counter-clockwise of the ray.
    let (mut lo, mut hi) = (0usize, len);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if orient(u, e, at(mid)) == Orientation::CounterClockwise {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (at(lo), at(lo + 1))
}

/// Whether point e (on no polygon's interior) lies before polygon q along the ray u → e,
/// where the ray meets q (crossing it, or touching it at an end of its interval).
fn before_polygon(u: Point, e: Point, q: &[Point], sf: SeenFrom) -> bool {
    let (lo, hi) = (q[sf.lo as usize], q[sf.hi as usize]);
    if orient(u, lo, e) == Orientation::Collinear {
        return nearer_on_ray(u, e, lo);
    }
    if orient(u, e, hi) == Orientation::Collinear {
        return nearer_on_ray(u, e, hi);
    }
    let (a, b) = crossed_edge(u, e, q, sf);
    // The near chain has u on its clockwise side; on the edge line counts as before.
    orient(a, b, e) != Orientation::CounterClockwise
}

/// Scratch for [`edges_from_node_sweep`].
#[derive(Default)]
struct SweepScratch {
    first_node: Vec<usize>,
    seen: Vec<SeenFrom>,
    in_tree: Vec<bool>,
    signs: Vec<i8>,
    events: Vec<SweepEvent>,
    touching: Vec<usize>,
    tree: RayTreap,
}

/// The exact convex build by a rotational sweep around every node: O(n log n) per node
/// (the tangent scan is linear; events sort in O(P log P) for P polygons, and each treap
/// step compares in O(log m)), so O(n² log n) in all, whatever the scene. Same graph as
/// [`build_exact_convex`]; the grid build is faster on typical maps, and falls back to
/// this one when its work passes the bound (see [`build_visibility`]). Each node's pass
/// counts the nodes it scans as work; past `cap` in all the graph is `truncated`.
pub(super) fn build_exact_sweep(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Ring],
    cap: u64,
) {
    let goal = g.nodes.len() - 1;
    let mut s = SweepScratch {
        first_node: NodeScratch::new(inflated).first_node,
        seen: vec![SeenFrom::default(); inflated.len()],
        in_tree: vec![false; inflated.len()],
        ..Default::default()
    };
    for u in 0..goal {
        edges_from_node_sweep(g, index, inflated, u, &mut s);
        // The tangent scan looks at every polygon's vertices.
        index.work += goal as u64 + 1;
        if index.work > cap {
            g.truncated = true;
            return;
        }
    }
}

/// The sweep's pass from node u: edges to later polygons' vertices and the goal.
fn edges_from_node_sweep(
    g: &mut VisibilityGraph,
    index: &ObstacleIndex,
    inflated: &[Ring],
    u: usize,
    s: &mut SweepScratch,
) {
    let goal = g.nodes.len() - 1;
    if g.blocked[u] {
        return;
    }
    let pu = g.nodes[u];
    let own = g.node_polygon[u];
    let nb = own.map(|pv| neighbours_of(inflated, pv));
    let pass = Pass {
        u,
        pu,
        own_poly: own.map_or(usize::MAX, |o| o.0 as usize),
        first_poly: own.map_or(0, |o| o.0 as usize + 1),
        nb,
        cone: nb.map(|(prev, next)| (prev - pu, next - pu)),
    };
    if let Some((pi, vi)) = own {
        let n = inflated[pi as usize].len();
        let f = s.first_node[pi as usize];
        let (a, b) = (f + (vi as usize + 1) % n, f + (vi as usize + n - 1) % n);
        for nv in [a, b] {
            if nv > u && (nv != b || a != b) {
                g.candidates += 1;
                push_edge(g, u, nv);
            }
        }
    }
    s.events.clear();
    s.touching.clear();
    for qi in 0..index.polygons.len() {
        // Rays in u's cone never meet a polygon whose circle lies outside it.
        if qi != pass.own_poly && !index.outside_cone(qi, pu, pass.cone) {
            polygon_events(g, index, s, &pass, qi);
        }
    }
    if !g.blocked[goal] && u != goal {
        let pv = g.nodes[goal];
        if pv == pu {
            g.candidates += 1;
            push_edge(g, u, goal);
        } else if nb.is_none() || nb.is_some_and(|(p, n)| tangent_at(pu, pv, p, n)) {
            s.events.push(SweepEvent {
                p: pv,
                kind: 1,
                poly: u32::MAX,
                node: goal as u32,
            });
        }
    }
    sort_events(pu, &mut s.events);
    sweep_events(g, index, s, &pass);
}

/// What one node's sweep pass knows of its node: index, position, polygon and the
/// cone between its polygon neighbours (none for the start, the goal or a free node).
struct Pass {
    u: usize,
    pu: Point,
    /// u's polygon (`usize::MAX`: none), and the first polygon whose vertices it joins.
    own_poly: usize,
    first_poly: usize,
    nb: Option<(Point, Point)>,
    cone: Option<(Vector, Vector)>,
}

/// Ring qi's events for the pass: its near chain's ends (the chain enters the tree
/// between them), and its tangent vertices as candidate targets (later polygons only).
/// A polygon with no near chain has u on its boundary and goes to `touching`.
fn polygon_events(
    g: &mut VisibilityGraph,
    index: &ObstacleIndex,
    s: &mut SweepScratch,
    pass: &Pass,
    qi: usize,
) {
    let (pu, nb) = (pass.pu, pass.nb);
    let q = &index.polygons[qi];
    let m = q.len();
    let signs = &mut s.signs;
    edge_signs(pu, q, signs);
    let hi = (0..m).find(|&j| signs[(j + m - 1) % m] >= 0 && signs[j] < 0);
    let lo = (0..m).find(|&j| signs[(j + m - 1) % m] < 0 && signs[j] >= 0);
    match (lo, hi) {
        (Some(lo), Some(hi)) => {
            s.seen[qi] = SeenFrom {
                lo: lo as u32,
                hi: hi as u32,
            };
            s.events.push(SweepEvent {
                p: q[lo],
                kind: 2,
                poly: qi as u32,
                node: 0,
            });
            s.events.push(SweepEvent {
                p: q[hi],
                kind: 0,
                poly: qi as u32,
                node: 0,
            });
        }
        // No near chain: u is on the boundary (a start or goal on an obstacle), and
        // segments from u are tested against this polygon directly.
        _ => s.touching.push(qi),
    }
    if qi < pass.first_poly {
        return;
    }
    let rev = index.reversed[qi];
    for (j, &w) in q.iter().enumerate() {
        if s.signs[(j + m - 1) % m] * s.signs[j] > 0 {
            continue;
        }
        let v = s.first_node[qi] + if rev { m - 1 - j } else { j };
        if g.blocked[v] || nb.is_some_and(|(p, n)| !tangent_at(pu, w, p, n)) {
            continue;
        }
        if w == pu {
            // A start or goal on this vertex: no direction to sort by, nothing between.
            g.candidates += 1;
            push_edge(g, pass.u, v);
            continue;
        }
        s.events.push(SweepEvent {
            p: w,
            kind: 1,
            poly: qi as u32,
            node: v as u32,
        });
    }
}

/// The rotational sweep over the sorted events: near chains enter and leave the treap,
/// and each candidate is kept unless the nearest chain (or a touching polygon) hides it.
fn sweep_events(g: &mut VisibilityGraph, index: &ObstacleIndex, s: &mut SweepScratch, pass: &Pass) {
    let SweepScratch {
        seen,
        in_tree,
        events,
        touching,
        tree,
        ..
    } = s;
    let pu = pass.pu;
    tree.clear();
    for &qi in events.iter().filter(|e| e.kind != 1).map(|e| &e.poly) {
        in_tree[qi as usize] = false;
    }
    let polys = &index.polygons;
    // Two laps: the first only sets up the polygons that cross the starting ray.
    for lap in 0..2 {
        for e in events.iter() {
            match e.kind {
                0 if in_tree[e.poly as usize] => {
                    tree.remove(e.poly, |y| {
                        before_polygon(pu, e.p, &polys[y as usize], seen[y as usize])
                    });
                    in_tree[e.poly as usize] = false;
                }
                2 => {
                    debug_assert!(!in_tree[e.poly as usize]);
                    tree.insert(e.poly, |y| {
                        before_polygon(pu, e.p, &polys[y as usize], seen[y as usize])
                    });
                    in_tree[e.poly as usize] = true;
                }
                1 if lap == 1 => {
                    let v = e.node as usize;
                    g.candidates += 1;
                    let pv = e.p;
                    let hidden = tree.first().is_some_and(|y| {
                        let (a, b) = crossed_edge(pu, pv, &polys[y as usize], seen[y as usize]);
                        orient(a, b, pv) == Orientation::CounterClockwise
                    }) || touching
                        .iter()
                        .any(|&t| segment_enters_convex(pu, pv, &polys[t]));
                    if hidden {
                        g.forbidden += 1;
                    } else {
                        push_edge(g, pass.u, v);
                    }
                }
                _ => {}
            }
        }
    }
}
