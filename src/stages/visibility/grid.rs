//! Stage 8, exact convex build on the uniform grid: tangent candidates per node, each
//! tested against the polygons in the cells it crosses (paper formulas 13–15, exact).

use super::angles::{self, covered, merge as merge_intervals, Dirs};
use super::index::ObstacleIndex;
use super::outward::{own_wedges, visit_outward, Reach, Shadows};
use super::sweep::build_exact_sweep;
use super::taut::{cover_other_side, pass_rule, taut};
use super::{edge_signs, neighbours_of, push_edge, tangent_at, VisibilityGraph};
use crate::geom::{Point, Ring, Vector};

/// Which other nodes a node's pass looks at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Targets {
    /// Polygons after the node's own, and the goal (a full build takes each pair once).
    Later,
    /// Every other polygon, the start and the goal (a node whose edges are rebuilt alone).
    All,
    /// As `All`, for a node a search reached from the given point: only the edges a
    /// shortest path through it can take (the taut rule, [`taut_side`]).
    From(Point),
}

/// Scratch buffers for [`edges_from_node`], reused across nodes.
#[derive(Debug, Clone, Default)]
pub(super) struct NodeScratch {
    pub(super) first_node: Vec<usize>,
    pub(super) signs: Vec<i8>,
    cands: Vec<(usize, usize)>,
    occluders: Vec<(f64, f64)>,
    pub(super) near: Vec<usize>,
    /// The scanned polygons' shadows as (distance the polygon lies within,
    /// angular interval), and the merged rings of occluders built from them.
    pub(super) far: Vec<(f64, f64, f64)>,
    pub(super) rings: Vec<(f64, Vec<(f64, f64)>)>,
    /// The outward visit's covered directions and its occluders not yet near enough.
    pub(super) covered: Vec<(f64, f64)>,
    pub(super) pending: Vec<(f64, f64, f64)>,
    /// The outward visit's covered directions with the ones leaving the box added.
    pub(super) probe: Vec<(f64, f64)>,
    /// The last outward pass's shadows, every visited polygon's (see [`window_hidden`]).
    pub(super) seen: Vec<(f64, f64, f64)>,
}

/// Each ring of occluders reaches this many times farther than the one before it.
const RING_STEP: f64 = 3.0;
/// Most rings of occluders beyond the first.
const MAX_RINGS: usize = 6;

impl NodeScratch {
    pub(super) fn new(inflated: &[Ring]) -> NodeScratch {
        let mut first_node = Vec::with_capacity(inflated.len() + 1);
        let mut acc = 1usize;
        for p in inflated {
            first_node.push(acc);
            acc += p.len();
        }
        first_node.push(acc);
        NodeScratch {
            first_node,
            ..Default::default()
        }
    }
}

/// Work units (cells visited, polygons and vertices looked at) the grid build may spend
/// per n² ⌈log₂ n⌉ before it hands over to the rotational sweep. The benchmarks' scenes
/// use 0.055 (1,000 vertices) and 0.023 (5,000) of n² ⌈log₂ n⌉, so the fallback is for
/// inputs that defeat the grid (long slivers crowding every cell), where it bounds the
/// whole build by O(n² log n).
pub const GRID_WORK_PER_N2_LOG_N: f64 = 0.5;

/// The exact convex build: the grid build while its work stays within
/// `budget_factor` · (n² ⌈log₂ n⌉ + 2¹⁶), else the rotational sweep, so O(n² log n) on
/// every input; past `cap` work units in all the graph is `truncated`.
pub(super) fn build_exact_convex(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Ring],
    budget_factor: f64,
    cap: u64,
) {
    let goal = g.nodes.len() - 1;
    let budget = WorkBudget::new(g.nodes.len(), budget_factor);
    let mut s = NodeScratch::new(inflated);
    index.work = 0;
    for u in 0..goal {
        edges_from_node(g, index, inflated, u, Targets::Later, &mut s, &[]);
        g.grid_work = budget.fraction(index.work);
        if index.work > cap {
            g.truncated = true;
            return;
        }
        if index.work > budget.limit {
            clear_for_sweep(g);
            build_exact_sweep(g, index, inflated, cap);
            return;
        }
    }
}

/// The grid builds' work budget for k nodes: `factor` · (k² ⌈log₂ k⌉ + 2¹⁶) units.
#[derive(Debug, Clone, Copy)]
pub(super) struct WorkBudget {
    /// k² ⌈log₂ k⌉.
    scale: f64,
    pub(super) limit: u64,
}

impl WorkBudget {
    pub(super) fn new(k: usize, factor: f64) -> WorkBudget {
        let n = k as f64;
        let scale = n * n * n.log2().ceil().max(1.0);
        // Plus a constant, so small maps (where either build is instant) keep the grid build.
        WorkBudget {
            scale,
            limit: (factor * (scale + 65536.0)) as u64,
        }
    }

    pub(super) fn fraction(&self, work: u64) -> f64 {
        work as f64 / self.scale
    }
}

/// Drop what a grid build found so far: the sweep builds the whole graph again.
pub(super) fn clear_for_sweep(g: &mut VisibilityGraph) {
    g.edges.clear();
    g.lengths.clear();
    g.candidates = 0;
    g.forbidden = 0;
    g.swept = true;
}

/// The near occluders' reach r0 around a node: four times the grid's area per polygon
/// as a length.
pub(super) fn near_radius(index: &ObstacleIndex, polygons: usize) -> f64 {
    4.0 * ((index.nx as f64 * index.ny as f64 * index.cell * index.cell) / polygons.max(1) as f64)
        .sqrt()
}

/// Whether rings of far occluders pay: only where candidates can lie several rings out,
/// on scenes at least RING_STEP² · r0 across (on small ones they cost more than they save).
pub(super) fn rings_pay(index: &ObstacleIndex, r0: f64) -> bool {
    let (wx, wy) = (index.nx as f64 * index.cell, index.ny as f64 * index.cell);
    wx.hypot(wy) >= RING_STEP * RING_STEP * r0
}

/// The exact convex test's pass from node `u`: its tangent candidates among `targets`,
/// each tested, the visible ones pushed as edges; an outward pass (`All`, `From`) does not
/// look in the directions `skip` (merged intervals, as a set of blocked directions: a
/// re-asked window, [`super::LazyGraph::edit_obstacles`]). Returns the pass's reach: an outward
/// pass (`All`, `From`) stopped once every direction it looks in was blocked within a
/// distance by polygons it visited (or left the polygons' box), see [`Reach`] (unbounded
/// when it never stopped, or for `Later`).
pub(super) fn edges_from_node(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Ring],
    u: usize,
    targets: Targets,
    s: &mut NodeScratch,
    skip: &[(f64, f64)],
) -> Reach {
    let k = g.nodes.len();
    let goal = k - 1;
    if g.blocked[u] {
        return Reach::UNBOUNDED;
    }
    let NodeScratch {
        first_node,
        signs,
        cands,
        occluders,
        near,
        far,
        rings,
        covered: dirs,
        pending,
        probe,
        seen,
    } = s;
    let pu = g.nodes[u];
    let own = g.node_polygon[u];
    let own_poly = own.map_or(usize::MAX, |o| o.0 as usize);
    let nb = own.map(|pv| neighbours_of(inflated, pv));
    cands.clear();
    let first_poly = match own {
        Some((pi, vi)) => {
            // The polygon's own edges (edge lines support a convex polygon).
            let n = inflated[pi as usize].len();
            let f = first_node[pi as usize];
            for nv in [f + (vi as usize + 1) % n, f + (vi as usize + n - 1) % n] {
                if (nv > u || targets != Targets::Later) && !cands.contains(&(nv, usize::MAX)) {
                    cands.push((nv, usize::MAX));
                }
            }
            match targets {
                Targets::Later => pi as usize + 1,
                Targets::All | Targets::From(_) => 0,
            }
        }
        None => 0,
    };
    // u's tangent double cone: directions d with prev and next on one side of d.
    let cone = nb.map(|(prev, next)| (prev - pu, next - pu));
    // Occluders: polygons wholly within r0 of u. A ray strictly inside one's angular
    // interval enters it before reaching anything farther than r0, so such far
    // candidates are forbidden without a walk (float angles with a guard; a ray near
    // an interval's end is left to the exact test).
    let r0 = near_radius(index, inflated.len());
    // The outward visit filters candidates by the shadows nearer than them, finer than
    // the near occluders and rings the full build's linear scan uses.
    let outward = targets != Targets::Later;
    // The taut rule: from a node reached from `from`, only one side of the line.
    let taut_rule = pass_rule(targets, pu, nb);
    occluders.clear();
    if !outward {
        near_occluders(index, pu, own_poly, r0, near, occluders);
    }
    let use_rings = !outward && rings_pay(index, r0);
    let view = PassView {
        pu,
        own_poly,
        cone,
        r0,
        use_rings,
    };
    let mut scanned = 0usize;
    let mut reach = Reach::UNBOUNDED;
    let mut scan = |index: &ObstacleIndex, qi: usize, shadowed: Shadows| {
        scan_polygon(
            index,
            qi,
            &view,
            (occluders, shadowed),
            first_node,
            signs,
            cands,
            far,
            &mut scanned,
        )
    };
    match targets {
        Targets::Later => {
            index.work += (index.polygons.len() + near.len()) as u64;
            for qi in first_poly..index.polygons.len() {
                scan(index, qi, Shadows::default());
            }
        }
        Targets::All | Targets::From(_) => {
            own_wedges(pu, nb, dirs);
            if let Some(rule) = taut_rule {
                cover_other_side(dirs, pu, rule);
            }
            if !skip.is_empty() {
                dirs.extend_from_slice(skip);
                merge_intervals(dirs);
            }
            reach = visit_outward(index, pu, own_poly, (dirs, pending, probe, seen), scan);
        }
    }
    index.work += scanned as u64;
    // Rings of occluders beyond r0: ring i holds the near occluders and every scanned
    // polygon's shadow lying wholly within r0 · 3^(i+1) of u. A candidate at
    // least that far whose direction is strictly inside one of them passes through that
    // polygon's interior before reaching it, so it is forbidden without a walk (the
    // polygon cannot hold the candidate: it lies nearer). This only skips segments the
    // exact test would reject; float angles carry the same guard as the near occluders.
    let used = build_rings(far, occluders, rings, r0);
    let rings = &rings[..used];
    if u != goal {
        cands.push((goal, usize::MAX));
    }
    if targets != Targets::Later && u != 0 {
        cands.push((0, usize::MAX));
    }
    for &(v, _) in cands.iter() {
        if g.blocked[v] {
            continue;
        }
        let pv = g.nodes[v];
        if taut_rule.is_some_and(|(from, side)| !taut(from, pu, pv, side))
            || nb.is_some_and(|(prev, next)| !tangent_at(pu, pv, prev, next))
        {
            continue;
        }
        let skip_u = own.map_or(u32::MAX, |o| o.0);
        let skip_v = g.node_polygon[v].map_or(u32::MAX, |o| o.0);
        g.candidates += 1;
        if ring_hides(occluders, rings, r0, pv - pu) {
            g.forbidden += 1;
            continue;
        }
        if pu == pv || !index.segment_blocked(pu, pv, [skip_u, skip_v]) {
            push_edge(g, u, v);
        } else {
            g.forbidden += 1;
        }
    }
    reach
}

/// Whether a candidate at offset `w` from the pass's node lies strictly behind the near
/// occluders (beyond `r0`) or behind the farthest ring of occluders it lies beyond (each
/// ring holds the ones before).
fn ring_hides(occluders: &Dirs, rings: &[(f64, Vec<(f64, f64)>)], r0: f64, w: Vector) -> bool {
    if occluders.is_empty() && rings.is_empty() {
        return false;
    }
    let dist = w.norm();
    if dist < r0 {
        return false;
    }
    let ring = rings
        .iter()
        .rev()
        .find(|r| dist >= r.0)
        .map_or(occluders, |r| &r.1[..]);
    let th = angles::pseudo(w);
    covered(ring, th, th)
}

/// The near occluders of a pass from `pu`: the inscribed disks' angular intervals of
/// the polygons wholly within `r0` (merged, into `occluders`; `near` is scratch).
fn near_occluders(
    index: &mut ObstacleIndex,
    pu: Point,
    own_poly: usize,
    r0: f64,
    near: &mut Vec<usize>,
    occluders: &mut Vec<(f64, f64)>,
) {
    occluders.clear();
    near.clear();
    index.polygons_within(pu, r0, near);
    for &qi in near.iter() {
        if qi == own_poly {
            continue;
        }
        let (c, r) = index.circles[qi];
        let dc = c - pu;
        let d = dc.norm();
        if d <= r || d + r >= r0 {
            continue;
        }
        // The inscribed disk's angular interval: rays inside it hit the interior.
        let rin = index.inner_radius[qi];
        if rin <= 0.0 {
            continue;
        }
        let (lo, hi) = angles::disk_span(dc, d, rin);
        angles::push(occluders, lo, hi);
    }
    merge_intervals(occluders);
}

/// Sort the scanned polygons' shadows `far` into rings of occluders (see the candidate
/// test in [`edges_from_node`]), each holding the one before; returns how many rings.
fn build_rings(
    far: &mut Vec<(f64, f64, f64)>,
    occluders: &[(f64, f64)],
    rings: &mut Vec<(f64, Vec<(f64, f64)>)>,
    r0: f64,
) -> usize {
    let mut used = 0;
    if !far.is_empty() {
        crate::geom::sort_by_f64_key(far, |a| a.0);
        let mut taken = 0;
        let mut reach = r0;
        while used < MAX_RINGS && taken < far.len() {
            reach *= RING_STEP;
            if used == rings.len() {
                rings.push((0.0, Vec::new()));
            }
            let (prev, rest) = rings.split_at_mut(used);
            let ring = &mut rest[0];
            ring.0 = reach;
            ring.1.clear();
            ring.1
                .extend_from_slice(prev.last().map_or(occluders, |p| &p.1[..]));
            while taken < far.len() && far[taken].0 < reach {
                ring.1.push((far[taken].1, far[taken].2));
                taken += 1;
            }
            merge_intervals(&mut ring.1);
            used += 1;
        }
        far.clear();
    }
    used
}

/// What a pass's polygon scan needs from its setup.
struct PassView {
    pu: Point,
    own_poly: usize,
    cone: Option<(Vector, Vector)>,
    r0: f64,
    use_rings: bool,
}

/// Scan polygon `qi` from the pass's node: nothing when it cannot hold a visible tangent
/// vertex (outside the node's cone, or hidden behind the near occluders), else its
/// tangent vertices pushed as candidates (but those strictly inside `shadowed`,
/// directions blocked nearer than anything of this polygon) and its shadow (see
/// [`shadow`]) pushed to `far` for the candidate test's rings and returned. Counts the
/// vertices scanned.
#[allow(clippy::too_many_arguments)]
fn scan_polygon(
    index: &ObstacleIndex,
    qi: usize,
    view: &PassView,
    (occluders, shadowed): (&Dirs, Shadows),
    first_node: &[usize],
    signs: &mut Vec<i8>,
    cands: &mut Vec<(usize, usize)>,
    far: &mut Vec<(f64, f64, f64)>,
    scanned: &mut usize,
) -> Option<(f64, f64, f64)> {
    let pu = view.pu;
    if qi == view.own_poly || index.outside_cone(qi, pu, view.cone) {
        return None;
    }
    let (c, r) = index.circles[qi];
    let dc = c - pu;
    let d = dc.norm();
    // A far polygon wholly hidden behind the near occluders has no visible tangent.
    if !occluders.is_empty() && d - r >= view.r0 {
        let (lo, hi) = angles::disk_span(dc, d, r);
        if covered(occluders, lo, hi) {
            return None;
        }
    }
    let q = &index.polygons[qi];
    let m = q.len();
    *scanned += m;
    let rev = index.reversed[qi];
    edge_signs(pu, q, signs);
    for j in 0..m {
        let before = signs[(j + m - 1) % m];
        if before * signs[j] > 0 {
            continue;
        }
        if !shadowed.dirs.is_empty() || !shadowed.pending.is_empty() {
            let w = q[j] - pu;
            let th = angles::pseudo(w);
            let d2 = w.norm_squared();
            if covered(shadowed.dirs, th, th)
                || shadowed
                    .pending
                    .iter()
                    .any(|&(key, a, b)| key * key <= d2 && covered(&[(a, b)], th, th))
            {
                continue;
            }
        }
        cands.push((first_node[qi] + if rev { m - 1 - j } else { j }, qi));
    }
    // This polygon occludes what lies beyond it.
    let sh = (d > r && index.inner_radius[qi] > 0.0).then(|| shadow(pu, q));
    if let (true, Some((key, a, b))) = (view.use_rings, sh) {
        let (pieces, n) = angles::pieces(a, b);
        far.extend(pieces[..n].iter().map(|&(a, b)| (key, a, b)));
    }
    sh
}

/// The shadow of a convex polygon `q` with an interior, seen from a point `pu` outside
/// its bounding circle: (a distance every point of `q` lies within, the directions
/// (pseudo-angles) of the rays from `pu` through its extreme vertices, counter-clockwise). A ray strictly inside
/// the interval crosses q's interior, all of it nearer than that distance, so it is
/// blocked before anything farther. The vertices lie within 90° of the circle's
/// direction, where cross products order them.
fn shadow(pu: Point, q: &[Point]) -> (f64, f64, f64) {
    let cross = |a: Vector, b: Vector| a.x * b.y - a.y * b.x;
    let (mut lo, mut hi) = (q[0] - pu, q[0] - pu);
    let mut far2: f64 = 0.0;
    for &v in q {
        let w = v - pu;
        let w2 = w.norm_squared();
        if w2 > far2 {
            far2 = w2;
        }
        if cross(lo, w) < 0.0 {
            lo = w;
        }
        if cross(hi, w) > 0.0 {
            hi = w;
        }
    }
    (
        far2.sqrt() * (1.0 + 1e-9),
        angles::pseudo(lo),
        angles::pseudo(hi),
    )
}
