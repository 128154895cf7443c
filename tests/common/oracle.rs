//! The planner tests' brute-force oracle: O(n³) segment-against-every-edge tests and a
//! Dijkstra over them, written independently of the planner (pixel-area frame), and
//! `check_plan`, which compares a plan with it. Shared by tests/planner.rs and
//! tests/planner/planner_props.rs.

// Each test file uses part of it.
#![allow(dead_code)]

use turnpath::geom::{
    dist_point_segment, dist_segment_segment, orient, winding_number, Orientation, Point, Ring,
};
use turnpath::plan::{plan, plan_with, GraphMode, Plan, PlanOptions};
use turnpath::scene::{Scene, SearchMethod, VisibilityMethod};

/// A property's case count: `default` in `make test`, `PROPTEST_CASES` when set (a
/// config made by `ProptestConfig::with_cases` would ignore the variable).
pub fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

pub fn proper_cross(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o = |p, q, r| orient(p, q, r);
    let (o1, o2, o3, o4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
    [o1, o2, o3, o4]
        .iter()
        .all(|&x| x != Orientation::Collinear)
        && o1 != o2
        && o3 != o4
}

pub fn on_seg(p: Point, a: Point, b: Point) -> bool {
    orient(a, b, p) == Orientation::Collinear
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
}

pub fn inside(p: Point, poly: &[Point]) -> bool {
    let n = poly.len();
    !(0..n).any(|i| on_seg(p, poly[i], poly[(i + 1) % n])) && winding_number(p, poly) != 0
}

/// Brute force: the open segment meets some polygon's interior. Every edge of every
/// polygon is examined (O(n) per segment, O(n³) for the graph).
pub fn oracle_blocked(a: Point, b: Point, polys: &[Ring]) -> bool {
    polys
        .iter()
        .any(|p| oracle_blocked_region(a, b, std::slice::from_ref(p)))
}

/// Whether `p` is in a region given as its exterior ring and its holes: strictly inside
/// the exterior, not in a hole (a hole's rim is free).
pub fn inside_region(p: Point, rings: &[Ring]) -> bool {
    inside(p, &rings[0])
        && !rings[1..]
            .iter()
            .any(|h| inside(p, h) || (0..h.len()).any(|i| on_seg(p, h[i], h[(i + 1) % h.len()])))
}

/// [`oracle_blocked`] for one region: `rings[0]` its exterior, the rest its holes. The
/// segment is cut at every ring's vertices on it; a proper crossing of any ring's edge,
/// or a piece whose sample is inside the region, blocks it.
pub fn oracle_blocked_region(a: Point, b: Point, rings: &[Ring]) -> bool {
    if a == b || rings[0].len() < 3 {
        return false;
    }
    let t_of = |c: Point| (c - a).dot(&(b - a)) / (b - a).norm_squared();
    let mut ts = vec![0.0, 1.0];
    let mut along = Vec::new();
    for poly in rings {
        let n = poly.len();
        for i in 0..n {
            let (c, d) = (poly[i], poly[(i + 1) % n]);
            if proper_cross(a, b, c, d) {
                return true;
            }
            if on_seg(c, a, b) {
                ts.push(t_of(c));
            }
            if orient(a, b, c) == Orientation::Collinear
                && orient(a, b, d) == Orientation::Collinear
            {
                along.push((t_of(c).min(t_of(d)), t_of(c).max(t_of(d))));
            }
        }
    }
    ts.sort_by(f64::total_cmp);
    let all: Ring = rings.iter().flatten().copied().collect();
    for w in ts.windows(2) {
        let on_edge = along.iter().any(|&(lo, hi)| lo <= w[0] && w[1] <= hi);
        // (The sample keeps clear of every ring's vertices and of the exterior's edges.)
        let sample = piece_sample(
            a,
            b,
            w[0],
            w[1],
            if rings.len() > 1 { &all } else { &rings[0] },
        );
        if w[1] > w[0] && !on_edge && inside_region(sample, rings) {
            return true;
        }
    }
    false
}

/// A plan's banded obstacles as regions (exterior, then its rooms).
pub fn band_regions(p: &Plan) -> Vec<Vec<Ring>> {
    let first_hole = p.inflated.len() - p.inflated_holes.of.len();
    let mut out: Vec<Vec<Ring>> = p.inflated[..first_hole]
        .iter()
        .map(|r| vec![r.clone()])
        .collect();
    for (h, &o) in p.inflated[first_hole..].iter().zip(&p.inflated_holes.of) {
        out[o as usize].push(h.clone());
    }
    out
}

/// A point of the piece t0..t1 of a–b to decide it by: with no crossing and no vertex
/// inside the piece, all of it is inside or all outside, but a rounded sample where the
/// piece passes within rounding distance of a vertex (a pinch cut's 1e-6 triangle) can
/// land on the boundary or across it. So of several samples, the one farthest from the
/// boundary.
pub fn piece_sample(a: Point, b: Point, t0: f64, t1: f64, poly: &[Point]) -> Point {
    let n = poly.len();
    let clearance = |p: Point| {
        (0..n)
            .map(|i| dist_point_segment(p, poly[i], poly[(i + 1) % n]))
            .fold(f64::INFINITY, f64::min)
    };
    [0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875]
        .iter()
        .map(|f| a + (b - a) * (t0 + (t1 - t0) * f))
        .map(|p| (clearance(p), p))
        .max_by(|x, y| x.0.total_cmp(&y.0))
        .map(|(_, p)| p)
        .expect("samples")
}

/// Shortest path length over the full visibility graph of the plan's nodes and banded
/// obstacles, by O(n²) Dijkstra on a dense matrix.
pub fn oracle_length(p: &Plan) -> f64 {
    let k = p.nodes.len();
    let regions = band_regions(p);
    let blocked = |u: Point, v: Point| regions.iter().any(|r| oracle_blocked_region(u, v, r));
    let ok: Vec<bool> = p
        .nodes
        .iter()
        .map(|&v| !regions.iter().any(|r| inside_region(v, r)))
        .collect();
    let mut dist = vec![f64::INFINITY; k];
    let mut done = vec![false; k];
    if !ok[0] || !ok[k - 1] {
        return f64::INFINITY;
    }
    dist[0] = 0.0;
    for _ in 0..k {
        let u = match (0..k)
            .filter(|&i| !done[i] && dist[i].is_finite())
            .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))
        {
            Some(u) => u,
            None => break,
        };
        done[u] = true;
        for v in 0..k {
            if !done[v] && ok[v] && !blocked(p.nodes[u], p.nodes[v]) {
                let d = dist[u] + (p.nodes[v] - p.nodes[u]).norm();
                if d < dist[v] {
                    dist[v] = d;
                }
            }
        }
    }
    dist[k - 1]
}

pub fn dist_segment_polygon(a: Point, b: Point, poly: &[Point]) -> f64 {
    let n = poly.len();
    if oracle_blocked(a, b, &[poly.to_vec()]) || inside(a, poly) {
        return 0.0;
    }
    (0..n)
        .map(|i| dist_segment_segment(a, b, poly[i], poly[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
}

/// Everything a plan must satisfy, checked against the oracle.
pub fn check_plan(scene: &Scene) -> Plan {
    let p = plan(scene);
    let want = oracle_length(&p);
    if want.is_finite() {
        assert!(
            p.reachable,
            "oracle finds {want}, planner says {:?}",
            p.reason
        );
        assert!(
            (p.length - want).abs() <= 1e-9 * want.max(1.0),
            "length {} vs oracle {want}",
            p.length
        );
        let measured: f64 = p.path.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        assert!((measured - p.length).abs() <= 1e-9 * want.max(1.0));
        assert_eq!(p.path.first(), Some(&scene.start));
        assert_eq!(p.path.last(), Some(&scene.goal));
        let regions = band_regions(&p);
        let rooms = p.obstacles.len() - p.obstacle_holes.of.len();
        for w in p.path.windows(2) {
            assert!(
                !regions.iter().any(|r| oracle_blocked_region(w[0], w[1], r)),
                "segment {:?} enters an obstacle",
                w
            );
            for (oi, o) in p.obstacles.iter().enumerate() {
                // (A room's ring: the distance to its edges, the room being free.)
                let d = if oi < rooms {
                    dist_segment_polygon(w[0], w[1], o)
                } else {
                    (0..o.len())
                        .map(|i| dist_segment_segment(w[0], w[1], o[i], o[(i + 1) % o.len()]))
                        .fold(f64::INFINITY, f64::min)
                };
                assert!(
                    d >= p.margin - 1e-9 * p.margin.max(1.0),
                    "clearance {d} < margin {} at obstacle {oi}",
                    p.margin
                );
            }
        }
    } else {
        assert!(
            !p.reachable,
            "planner found {} where the oracle finds none",
            p.length
        );
        assert!(p.reason.is_some());
    }
    // The query (A* over the graph on demand) and Dijkstra over the full graph agree.
    let full = plan_with(
        scene,
        &PlanOptions {
            graph: GraphMode::Full,
            ..Default::default()
        },
    );
    if scene.visibility == VisibilityMethod::Exact && scene.search == SearchMethod::Dijkstra {
        assert_eq!(p.graph, GraphMode::Query, "the default plan is the query");
    }
    assert_eq!(full.reachable, p.reachable);
    if p.reachable {
        assert!(
            (full.length - p.length).abs() <= 1e-9 * p.length.max(1.0),
            "query {} vs full graph {}",
            p.length,
            full.length
        );
    }
    let mut m = scene.clone();
    m.search = SearchMethod::Modified;
    let pm = plan(&m);
    assert_eq!(pm.reachable, p.reachable);
    if p.reachable {
        assert!(
            (pm.length - p.length).abs() <= 1e-9 * p.length.max(1.0),
            "modified {} vs dijkstra {}",
            pm.length,
            p.length
        );
    }
    p
}

pub fn scene(start: Point, goal: Point, obstacles: Vec<Ring>) -> Scene {
    Scene::new(start, goal, obstacles)
}

/// The plans of `scene` on the query graph and on the full graph, with their mode.
pub fn plans_on_both_graphs(scene: &Scene) -> [(GraphMode, Plan); 2] {
    [GraphMode::Query, GraphMode::Full].map(|graph| {
        let options = PlanOptions {
            graph,
            ..Default::default()
        };
        (graph, plan_with(scene, &options))
    })
}
