//! Stage 8, exact convex build on the uniform grid: tangent candidates per node, each
//! tested against the polygons in the cells it crosses (paper formulas 13–15, exact).

use super::*;

/// Which other nodes a node's pass looks at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Targets {
    /// Polygons after the node's own, and the goal (a full build takes each pair once).
    Later,
    /// Every other polygon, the start and the goal (a node whose edges are rebuilt alone).
    All,
}

/// Scratch buffers for [`edges_from_node`], reused across nodes.
#[derive(Debug, Clone, Default)]
pub(super) struct NodeScratch {
    pub(super) first_node: Vec<usize>,
    pub(super) signs: Vec<i8>,
    pub(super) cands: Vec<(usize, usize)>,
    pub(super) occluders: Vec<(f64, f64)>,
    pub(super) near: Vec<usize>,
    /// The scanned polygons' inscribed disks as (distance the polygon lies within,
    /// angular interval), and the merged rings of occluders built from them.
    pub(super) far: Vec<(f64, f64, f64)>,
    pub(super) rings: Vec<(f64, Vec<(f64, f64)>)>,
}

/// Each ring of occluders reaches this many times farther than the one before it.
const RING_STEP: f64 = 3.0;
/// Most rings of occluders beyond the first.
const MAX_RINGS: usize = 6;

impl NodeScratch {
    pub(super) fn new(inflated: &[Polygon]) -> NodeScratch {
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
/// use 0.07 (1,000 vertices) and 0.03 (5,000) of n² ⌈log₂ n⌉, so the fallback is for
/// inputs that defeat the grid (long slivers crowding every cell), where it bounds the
/// whole build by O(n² log n).
pub const GRID_WORK_PER_N2_LOG_N: f64 = 0.5;

/// The exact convex build: the grid build while its work stays within
/// `budget_factor` · (n² ⌈log₂ n⌉ + 2¹⁶), else the rotational sweep, so O(n² log n) on
/// every input.
pub(super) fn build_exact_convex(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Polygon],
    budget_factor: f64,
) {
    let goal = g.nodes.len() - 1;
    let budget = WorkBudget::new(g.nodes.len(), budget_factor);
    let mut s = NodeScratch::new(inflated);
    index.work = 0;
    for u in 0..goal {
        edges_from_node(g, index, inflated, u, Targets::Later, &mut s);
        g.grid_work = budget.fraction(index.work);
        if index.work > budget.limit {
            clear_for_sweep(g);
            build_exact_sweep(g, index, inflated);
            return;
        }
    }
}

/// The grid builds' work budget for k nodes: `factor` · (k² ⌈log₂ k⌉ + 2¹⁶) units.
#[derive(Debug, Clone, Copy)]
pub(super) struct WorkBudget {
    /// k² ⌈log₂ k⌉.
    pub(super) scale: f64,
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
/// each tested, the visible ones pushed as edges.
pub(super) fn edges_from_node(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Polygon],
    u: usize,
    targets: Targets,
    s: &mut NodeScratch,
) {
    let k = g.nodes.len();
    let goal = k - 1;
    if g.blocked[u] {
        return;
    }
    let NodeScratch {
        first_node,
        signs,
        cands,
        occluders,
        near,
        far,
        rings,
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
                if (nv > u || targets == Targets::All) && !cands.contains(&(nv, usize::MAX)) {
                    cands.push((nv, usize::MAX));
                }
            }
            match targets {
                Targets::Later => pi as usize + 1,
                Targets::All => 0,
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
        let th = dc.y.atan2(dc.x);
        let half = (rin / d).asin();
        push_interval(occluders, th - half, th + half);
    }
    merge_intervals(occluders);
    index.work += (index.polygons.len() + near.len()) as u64;
    let use_rings = rings_pay(index, r0);
    let mut scanned = 0usize;
    for (qi, q) in index.polygons.iter().enumerate().skip(first_poly) {
        if qi == own_poly {
            continue;
        }
        let m = q.len();
        let rev = index.reversed[qi];
        // Rays in u's cone never meet a polygon whose circle lies outside it.
        if index.outside_cone(qi, pu, cone) {
            continue;
        }
        if !occluders.is_empty() {
            // A far polygon wholly hidden behind the occluders has no visible tangent.
            let (c, r) = index.circles[qi];
            let dc = c - pu;
            let d = dc.norm();
            if d - r >= r0 {
                let th = dc.y.atan2(dc.x);
                let half = (r / d).asin();
                if covered(occluders, th - half, th + half) {
                    continue;
                }
            }
        }
        scanned += m;
        // This polygon occludes what lies beyond it (see the rings below).
        let rin = index.inner_radius[qi];
        if use_rings && rin > 0.0 {
            let (c, r) = index.circles[qi];
            let dc = c - pu;
            let d = dc.norm();
            // Those wholly within r0 are near occluders already.
            if d > rin && d + r >= r0 {
                let th = dc.y.atan2(dc.x);
                let half = (rin / d).asin();
                let (before, key) = (occluders.len(), d + r);
                push_interval(occluders, th - half, th + half);
                far.extend(occluders.drain(before..).map(|(a, b)| (key, a, b)));
            }
        }
        edge_signs(pu, q, signs);
        for j in 0..m {
            let before = signs[(j + m - 1) % m];
            if before * signs[j] <= 0 {
                cands.push((first_node[qi] + if rev { m - 1 - j } else { j }, qi));
            }
        }
    }
    index.work += scanned as u64;
    // Rings of occluders beyond r0: ring i holds the near occluders and every scanned
    // polygon's inscribed disk lying wholly within r0 · 3^(i+1) of u. A candidate at
    // least that far whose direction is strictly inside one of them passes through that
    // polygon's interior before reaching it, so it is forbidden without a walk (the
    // polygon cannot hold the candidate: it lies nearer). This only skips segments the
    // exact test would reject; float angles carry the same guard as the near occluders.
    let mut used = 0;
    if !far.is_empty() {
        far.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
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
                .extend_from_slice(prev.last().map_or(&occluders[..], |p| &p.1[..]));
            while taken < far.len() && far[taken].0 < reach {
                ring.1.push((far[taken].1, far[taken].2));
                taken += 1;
            }
            merge_intervals(&mut ring.1);
            used += 1;
        }
        far.clear();
    }
    let rings = &rings[..used];
    if u != goal {
        cands.push((goal, usize::MAX));
    }
    if targets == Targets::All && u != 0 {
        cands.push((0, usize::MAX));
    }
    for &(v, _) in cands.iter() {
        if g.blocked[v] {
            continue;
        }
        let pv = g.nodes[v];
        if let Some((prev, next)) = nb {
            if !tangent_at(pu, pv, prev, next) {
                continue;
            }
        }
        let skip_u = own.map_or(u32::MAX, |o| o.0);
        let skip_v = g.node_polygon[v].map_or(u32::MAX, |o| o.0);
        g.candidates += 1;
        if !occluders.is_empty() || !rings.is_empty() {
            let w = pv - pu;
            let dist = w.norm();
            if dist >= r0 {
                let th = w.y.atan2(w.x);
                // The farthest ring the candidate lies beyond (each holds the ones before).
                let ring = rings
                    .iter()
                    .rev()
                    .find(|r| dist >= r.0)
                    .map_or(&occluders[..], |r| &r.1[..]);
                if covered(ring, th, th) {
                    g.forbidden += 1;
                    continue;
                }
            }
        }
        if pu == pv || !index.segment_blocked(pu, pv, [skip_u, skip_v]) {
            push_edge(g, u, v);
        } else {
            g.forbidden += 1;
        }
    }
}

/// Angle guard (radians) for the float occlusion shortcut.
const ANGLE_GUARD: f64 = 1e-9;

/// Add the angular interval [a, b] (b − a < π), split at ±π.
fn push_interval(out: &mut Vec<(f64, f64)>, a: f64, b: f64) {
    use std::f64::consts::PI;
    if a < -PI {
        out.push((a + 2.0 * PI, PI));
        out.push((-PI, b));
    } else if b > PI {
        out.push((a, PI));
        out.push((-PI, b - 2.0 * PI));
    } else {
        out.push((a, b));
    }
}

/// Sort and merge intervals that overlap by more than the guard.
fn merge_intervals(v: &mut Vec<(f64, f64)>) {
    v.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(v.len());
    for &(a, b) in v.iter() {
        match out.last_mut() {
            Some(last) if a < last.1 - ANGLE_GUARD => last.1 = last.1.max(b),
            _ => out.push((a, b)),
        }
    }
    *v = out;
}

/// Whether [a, b] lies strictly inside one merged interval, with the guard to spare.
fn covered(v: &[(f64, f64)], a: f64, b: f64) -> bool {
    let i = v.partition_point(|iv| iv.0 <= a - ANGLE_GUARD);
    (i >= 1 && b + ANGLE_GUARD <= v[i - 1].1) || (i >= 2 && b + ANGLE_GUARD <= v[i - 2].1)
}
