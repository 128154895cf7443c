//! Planner reference cases (paper Figure 9, Case 2, formula 7), degenerate geometry,
//! the paper's sampled test's blind spots, and (natively) property tests against a
//! brute-force O(n³) oracle written here independently of the planner.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use turnpath::geom::{
    dist_segment_segment, orient, pt, winding_number, Orientation, Point, Polygon, Vector,
};
use turnpath::plan::{plan, plan_with, GraphMode, Plan, PlanOptions, Planner, QueryBuild};
use turnpath::scene::{Scene, SearchMethod, VisibilityMethod};
use turnpath::stages::margin::Vehicle;
use turnpath::stages::path::LabelMode;

const FIGURE9: &str = include_str!("data/figure9.json");
const CASE2A: &str = include_str!("data/case2a.json");
const CASE2B: &str = include_str!("data/case2b.json");

// ---- the oracle -------------------------------------------------------------------

fn proper_cross(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o = |p, q, r| orient(p, q, r);
    let (o1, o2, o3, o4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
    [o1, o2, o3, o4]
        .iter()
        .all(|&x| x != Orientation::Collinear)
        && o1 != o2
        && o3 != o4
}

fn on_seg(p: Point, a: Point, b: Point) -> bool {
    orient(a, b, p) == Orientation::Collinear
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
}

fn inside(p: Point, poly: &[Point]) -> bool {
    let n = poly.len();
    !(0..n).any(|i| on_seg(p, poly[i], poly[(i + 1) % n])) && winding_number(p, poly) != 0
}

/// Brute force: the open segment meets some polygon's interior. Every edge of every
/// polygon is examined (O(n) per segment, O(n³) for the graph).
fn oracle_blocked(a: Point, b: Point, polys: &[Polygon]) -> bool {
    if a == b {
        return false;
    }
    for poly in polys {
        let n = poly.len();
        if n < 3 {
            continue;
        }
        let t_of = |c: Point| (c - a).dot(&(b - a)) / (b - a).norm_squared();
        let mut ts = vec![0.0, 1.0];
        let mut along = Vec::new();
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
        ts.sort_by(f64::total_cmp);
        for w in ts.windows(2) {
            let on_edge = along.iter().any(|&(lo, hi)| lo <= w[0] && w[1] <= hi);
            if w[1] > w[0] && !on_edge && inside(a + (b - a) * ((w[0] + w[1]) / 2.0), poly) {
                return true;
            }
        }
    }
    false
}

/// Shortest path length over the full visibility graph of the plan's nodes and banded
/// obstacles, by O(n²) Dijkstra on a dense matrix.
fn oracle_length(p: &Plan) -> f64 {
    let k = p.nodes.len();
    let ok: Vec<bool> = p
        .nodes
        .iter()
        .map(|&v| !p.inflated.iter().any(|poly| inside(v, poly)))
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
            if !done[v] && ok[v] && !oracle_blocked(p.nodes[u], p.nodes[v], &p.inflated) {
                let d = dist[u] + (p.nodes[v] - p.nodes[u]).norm();
                if d < dist[v] {
                    dist[v] = d;
                }
            }
        }
    }
    dist[k - 1]
}

fn dist_segment_polygon(a: Point, b: Point, poly: &[Point]) -> f64 {
    let n = poly.len();
    if oracle_blocked(a, b, &[poly.to_vec()]) || inside(a, poly) {
        return 0.0;
    }
    (0..n)
        .map(|i| dist_segment_segment(a, b, poly[i], poly[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
}

/// Everything a plan must satisfy, checked against the oracle.
fn check_plan(scene: &Scene) -> Plan {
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
        for w in p.path.windows(2) {
            assert!(
                !oracle_blocked(w[0], w[1], &p.inflated),
                "segment {:?} enters an obstacle",
                w
            );
            for (oi, o) in p.obstacles.iter().enumerate() {
                let d = dist_segment_polygon(w[0], w[1], o);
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

// ---- paper reference cases -----------------------------------------------------------

#[test]
fn figure9_shortest_path() {
    let scene = Scene::from_json(FIGURE9).unwrap();
    assert_eq!(scene.search, SearchMethod::Modified);
    for search in [SearchMethod::Dijkstra, SearchMethod::Modified] {
        let mut s = scene.clone();
        s.search = search;
        let p = check_plan(&s);
        assert_eq!(p.nodes.len(), 14);
        // D1 → D7 → D13 → D12 → D14 (0-based node indices).
        assert_eq!(p.path_nodes, vec![0, 6, 12, 11, 13], "{search:?}");
        assert!((p.length - 37.4346).abs() < 5e-5, "{}", p.length);
    }
}

#[test]
fn figure9_reverse_mode_labels() {
    let scene = Scene::from_json(FIGURE9).unwrap();
    let p = plan_with(
        &scene,
        &PlanOptions {
            trace: true,
            ..Default::default()
        },
    );
    // "Worth noting are nodes D6 and D12. A reverse search found that when source nodes
    // were D7 and D13, it obtained the cost function with the shortest path."
    let d6 = p.labels[5];
    assert_eq!((d6.source, d6.mode), (Some(6), LabelMode::Reverse));
    let d12 = p.labels[11];
    assert_eq!((d12.source, d12.mode), (Some(12), LabelMode::Reverse));
    // c7 < c6 and c13 < c12, and D14's source is D12.
    assert!(p.labels[6].cost < p.labels[5].cost && p.labels[12].cost < p.labels[11].cost);
    assert_eq!(p.labels[13].source, Some(11));
    assert!(p.sweeps >= 1);
    let labels = p.labels_json();
    assert!(
        labels.contains(r#"{"node":6,"source":7,"#) && labels.contains(r#""mode":"reverse"}"#),
        "{labels}"
    );
    // The trace is 0-based: D7 is node 6. Reverse mode starts at D7 and at D13 after a
    // drop (c7 < c6, c13 < c12), and D6 takes D7 as its source there.
    let trace = p.search_trace_json();
    assert!(
        trace.contains(r#"{"event":"reverse","at":6,"closing":false}"#),
        "{trace}"
    );
    assert!(trace.contains(r#"{"event":"reverse","at":12,"closing":false}"#));
    assert!(trace.contains(r#"{"event":"label","node":5,"source":6,"#));
    assert!(
        trace.ends_with(r#"{"event":"path","nodes":[0,6,12,11,13],"length":37.43459725897824}]"#),
        "{trace}"
    );
}

#[test]
fn figure9_with_the_papers_test() {
    let mut scene = Scene::from_json(FIGURE9).unwrap();
    scene.visibility = VisibilityMethod::Paper;
    let p = plan(&scene);
    // The paper's build tests every pair.
    assert_eq!(p.candidates, 14 * 13 / 2);
    // Its unit x steps miss the corner D13–D12–D11 of O2 (the segment is inside it only
    // for 22 < x < 22.5): it accepts D13 → D14 through the obstacle and cuts D12 out.
    assert_eq!(p.path_nodes, vec![0, 6, 12, 13]);
    assert!(p.length < 37.4346);
    assert!(p.disagreements(300).contains(&[12, 13]));
    let why = p.explain_segment_json(12, 13);
    assert!(why.contains(r#""visible":true,"#), "{why}");
    assert!(why.contains(r#""exact":{"obstacle":1,"#), "{why}");
    // The exact test's reason: from D13, O2's corner, straight into O2, out across D11–D12.
    let e = p.explain_exact_why(12, 13).unwrap();
    assert_eq!(e.entry.point, [22.0, 15.0]);
    assert_eq!(
        e.entry.edge, None,
        "it leaves D13, O2's corner, into the interior"
    );
    assert_eq!(e.exit.edge, Some(3));
    assert_eq!(e.exit.edge_nodes, Some([10, 11]));
    let exact = p.explain_exact(12, 13).unwrap();
    // It enters at D13 itself, across the line of edge D12 → D13 (edge 4 of O2).
    assert_eq!(exact.point, pt(22.0, 15.0));
    assert_eq!(exact.edge, Some(4));
    assert_eq!(
        (exact.edge_from, exact.edge_to),
        (Some(pt(23.0, 16.0)), Some(pt(22.0, 15.0)))
    );
    assert!(p.explain_paper(12, 13).is_none());
}

#[test]
fn case2_scenes() {
    let a = check_plan(&Scene::from_json(CASE2A).unwrap());
    let b = check_plan(&Scene::from_json(CASE2B).unwrap());
    assert_eq!(a.nodes.len(), 3 + 5 + 6 + 2);
    let polys = |p: &Plan| -> Vec<usize> {
        let mut v: Vec<usize> = p.path_nodes[1..p.path_nodes.len() - 1]
            .iter()
            .map(|&i| match i {
                1..=3 => 0,
                4..=8 => 1,
                _ => 2,
            })
            .collect();
        v.dedup();
        v
    };
    // (15,15): start → a pentagon vertex → a hexagon vertex → goal, like the paper's
    // D1 → D9 → D15 → D19; moved to (12,15) the route changes completely.
    assert_eq!(polys(&a), vec![1, 2], "{:?}", a.path_nodes);
    assert_ne!(
        polys(&a),
        polys(&b),
        "{:?} {:?}",
        a.path_nodes,
        b.path_nodes
    );
}

#[test]
fn formula7_example() {
    let v = Vehicle {
        wheelbase_m: 1.5,
        tread_m: 0.75,
        max_steer_deg: 25.0,
        length_m: 2.0,
        width_m: 1.0,
        turn_angle_deg: 90.0,
    };
    assert!((v.r_min_m() - 2.47).abs() < 5e-3);
    // The band from the vehicle when no margin is given: L_min / scale.
    let mut s = Scene::from_json(FIGURE9).unwrap();
    s.vehicle = Some(v);
    s.scale_m_per_px = Some(0.5);
    let p = check_plan(&s);
    assert!((p.margin - v.l_min_m() / 0.5).abs() < 1e-12);
}

// ---- degenerate geometry ---------------------------------------------------------------

fn scene(start: Point, goal: Point, obstacles: Vec<Polygon>) -> Scene {
    Scene::new(start, goal, obstacles)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
    vec![pt(x0, y0), pt(x1, y0), pt(x1, y1), pt(x0, y1)]
}

#[test]
fn vertical_segment_through_an_obstacle() {
    let s = scene(
        pt(0.0, 0.0),
        pt(0.0, 20.0),
        vec![rect(-2.0, 8.0, 2.0, 12.0)],
    );
    let exact = check_plan(&s);
    assert!(exact.length > 20.0 + 1e-9);
    // The paper's detection points never sample a vertical segment: it drives straight through.
    let mut paper = s.clone();
    paper.visibility = VisibilityMethod::Paper;
    let p = plan(&paper);
    assert_eq!(p.path_nodes, vec![0, 5]);
    assert_eq!(p.length, 20.0);
    assert!(p.disagreements(300).contains(&[0, 5]));
    let why = p.explain_segment_json(0, 5);
    assert!(why.contains(r#""visible":true,"#), "{why}");
    assert!(why.contains(r#""exact":{"obstacle":0,"#), "{why}");
    assert!(
        why.ends_with(r#""paper":{"forbidden":false,"detection_point":null,"obstacle":null,"samples":[],"unsampled":true}}"#),
        "{why}"
    );
}

#[test]
fn sliver_thinner_than_a_pixel() {
    // A 0.3 px wall the paper's unit x steps jump over.
    let s = scene(pt(0.0, 0.0), pt(10.0, 0.0), vec![rect(4.6, -5.0, 4.9, 5.0)]);
    let exact = check_plan(&s);
    assert!(exact.length > 10.0 + 1e-9);
    let mut paper = s.clone();
    paper.visibility = VisibilityMethod::Paper;
    assert_eq!(plan(&paper).length, 10.0);
}

#[test]
fn collinear_vertices_and_running_along_edges() {
    // Three squares in a row with aligned edges: the path may run along the edge line
    // and through the vertices.
    let s = scene(
        pt(0.0, 0.0),
        pt(30.0, 0.0),
        vec![
            rect(5.0, 0.0, 8.0, 3.0),
            rect(12.0, 0.0, 15.0, 3.0),
            rect(20.0, -3.0, 23.0, 0.0),
        ],
    );
    let p = check_plan(&s);
    assert_eq!(p.length, 30.0);
    // Collinear input vertices are cleaned away.
    let s2 = scene(
        pt(0.0, 0.0),
        pt(10.0, 10.0),
        vec![vec![
            pt(3.0, 3.0),
            pt(5.0, 3.0),
            pt(7.0, 3.0),
            pt(7.0, 7.0),
            pt(3.0, 7.0),
        ]],
    );
    let p2 = check_plan(&s2);
    assert_eq!(p2.obstacles[0].len(), 4);
}

#[test]
fn start_and_goal_on_boundaries() {
    // Start on an edge, goal on a vertex: both allowed.
    let s = scene(pt(2.0, 0.0), pt(4.0, 4.0), vec![rect(0.0, 0.0, 4.0, 4.0)]);
    let p = check_plan(&s);
    assert!(p.reachable);
    assert!((p.length - 2.0 - 4.0).abs() < 1e-12);
    // Start on a vertex and goal across the square: around two sides.
    let s = scene(pt(0.0, 0.0), pt(4.0, 4.0), vec![rect(0.0, 0.0, 4.0, 4.0)]);
    assert_eq!(check_plan(&s).length, 8.0);
}

#[test]
fn touching_obstacles_act_as_one() {
    // Two squares touching at a corner: no path squeezes through the corner.
    let s = scene(
        pt(0.0, 10.0),
        pt(10.0, 0.0),
        vec![rect(0.0, 0.0, 5.0, 5.0), rect(5.0, 5.0, 10.0, 10.0)],
    );
    let p = check_plan(&s);
    assert_eq!(p.obstacles.len(), 1);
    assert!(p.length > 10.0 * 2f64.sqrt() + 1e-9);
}

#[test]
fn unreachable_reasons() {
    let mut s = scene(
        pt(5.0, 5.0),
        pt(20.0, 20.0),
        vec![rect(0.0, 0.0, 10.0, 10.0), rect(30.0, 30.0, 40.0, 40.0)],
    );
    let p = check_plan(&s);
    assert!(!p.reachable);
    assert_eq!(p.reason.as_deref(), Some("start is inside obstacle 0"));
    s.start = pt(-1.0, 5.0);
    s.goal = pt(29.0, 35.0);
    s.margin = Some(2.0);
    let p = check_plan(&s);
    assert_eq!(
        p.reason.as_deref(),
        Some("start is inside obstacle 0 (with its safety margin)")
    );
    assert!(p.to_json().starts_with(r#"{"reachable":false,"reason":"start is inside obstacle 0 (with its safety margin)","length":null,"path":[]"#));
    // A concave ring around the goal (convexify off): walled in.
    let ring = vec![
        pt(0.0, 0.0),
        pt(20.0, 0.0),
        pt(20.0, 20.0),
        pt(0.0, 20.0),
        pt(0.0, 12.0),
        pt(2.0, 12.0),
        pt(2.0, 18.0),
        pt(18.0, 18.0),
        pt(18.0, 2.0),
        pt(2.0, 2.0),
        pt(2.0, 8.0),
        pt(0.0, 8.0),
    ];
    let mut w = scene(
        pt(-10.0, 10.0),
        pt(10.0, 10.0),
        vec![ring, rect(-1.0, 7.0, 1.0, 13.0)],
    );
    w.convexify = false;
    let p = check_plan(&w);
    assert!(!p.reachable);
    assert_eq!(p.reason.as_deref(), Some("goal is walled in by obstacles"));
}

/// A U opening upward: prongs 2 wide, a pocket 6 wide and 8 deep.
fn u_shape() -> Polygon {
    vec![
        pt(0.0, 0.0),
        pt(10.0, 0.0),
        pt(10.0, 10.0),
        pt(8.0, 10.0),
        pt(8.0, 2.0),
        pt(2.0, 2.0),
        pt(2.0, 10.0),
        pt(0.0, 10.0),
    ]
}

#[test]
fn concave_obstacle_planned_exactly() {
    // A U-shaped obstacle opening upward; the goal sits in its pocket.
    let u = u_shape();
    let mut s = scene(pt(5.0, -5.0), pt(5.0, 5.0), vec![u]);
    s.convexify = false;
    let p = check_plan(&s);
    assert!(p.reachable);
    // With the paper's convex model the pocket is filled: the goal is inside.
    s.convexify = true;
    let p = plan(&s);
    assert!(!p.reachable);
    assert_eq!(p.reason.as_deref(), Some("goal is inside obstacle 0"));
}

/// Every pair of non-neighbouring edges of `poly` is disjoint, and neighbours share only
/// their vertex: a simple polygon.
fn assert_simple(poly: &[Point]) {
    use turnpath::geom::segments_intersect;
    let n = poly.len();
    for i in 0..n {
        for j in i + 1..n {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let (c, d) = (poly[j], poly[(j + 1) % n]);
            if j == i + 1 || (i == 0 && j == n - 1) {
                let (x, y) = if j == i + 1 { (a, d) } else { (b, c) };
                let shared = if j == i + 1 { b } else { a };
                assert!(
                    !(orient(x, shared, y) == Orientation::Collinear
                        && (x - shared).dot(&(y - shared)) > 0.0),
                    "edges {i} and {j} fold back"
                );
            } else {
                assert!(!segments_intersect(a, b, c, d), "edges {i} and {j} meet");
            }
        }
    }
}

/// The band holds the obstacle and its boundary keeps at least `margin` from it.
fn assert_band_clear(band: &[Point], obstacle: &[Point], margin: f64) {
    let (nb, no) = (band.len(), obstacle.len());
    for &v in obstacle {
        assert!(inside(v, band), "obstacle vertex {v:?} outside the band");
    }
    for i in 0..nb {
        for j in 0..no {
            let d = dist_segment_segment(
                band[i],
                band[(i + 1) % nb],
                obstacle[j],
                obstacle[(j + 1) % no],
            );
            assert!(
                d >= margin - 1e-9,
                "band edge {i} is {d} from obstacle edge {j}"
            );
        }
    }
}

#[test]
fn narrow_u_band_fills_its_gap_without_overlapping_itself() {
    // Gap 6 between the prongs, margin 4: the raw offset's inner walls cross.
    let u = u_shape();
    let mut s = scene(pt(5.0, -10.0), pt(5.0, 25.0), vec![u.clone()]);
    s.convexify = false;
    s.margin = Some(4.0);
    let p = check_plan(&s);
    assert!(p.reachable);
    assert_eq!(p.inflated.len(), 1);
    assert_simple(&p.inflated[0]);
    assert_band_clear(&p.inflated[0], &u, 4.0);
    // The pocket (every point of it within 3 of a wall) is filled in.
    assert!(inside(pt(5.0, 9.0), &p.inflated[0]));
    // A deep notch narrower than twice the margin fills in too.
    let notch = vec![
        pt(0.0, 0.0),
        pt(10.0, 0.0),
        pt(10.0, 10.0),
        pt(5.5, 10.0),
        pt(5.0, 1.0),
        pt(4.5, 10.0),
        pt(0.0, 10.0),
    ];
    let mut s = scene(pt(5.0, 20.0), pt(5.0, -10.0), vec![notch.clone()]);
    s.convexify = false;
    s.margin = Some(2.0);
    let p = check_plan(&s);
    assert_simple(&p.inflated[0]);
    assert_band_clear(&p.inflated[0], &notch, 2.0);
    assert!(inside(pt(5.0, 5.0), &p.inflated[0]));
}

fn l_shape(x: f64, y: f64) -> Polygon {
    vec![
        pt(x, y),
        pt(x + 4.0, y),
        pt(x + 4.0, y + 1.0),
        pt(x + 1.0, y + 1.0),
        pt(x + 1.0, y + 4.0),
        pt(x, y + 4.0),
    ]
}

#[test]
fn concave_shapes_touching_at_a_point_act_as_one() {
    // Two L shapes corner to corner at (4, 1); the straight line from (2, 2) to (6, 0)
    // runs through that point with free space on both sides of it.
    let x = pt(4.0, 1.0);
    let mut s = scene(
        pt(2.0, 2.0),
        pt(6.0, 0.0),
        vec![l_shape(0.0, 0.0), l_shape(4.0, 1.0)],
    );
    s.convexify = false;
    let p = check_plan(&s);
    assert!(p.reachable);
    assert_eq!(p.obstacle_sources, vec![vec![0, 1]]);
    assert!(p.length > 20f64.sqrt() + 1e-6, "{}", p.length);
    for w in p.path.windows(2) {
        assert!(
            dist_segment_segment(w[0], w[1], x, x) > 1e-3,
            "path {:?} touches {x:?}",
            p.path
        );
    }
    // Two squares touching at a vertex, in both obstacle models.
    for convexify in [true, false] {
        let mut s = scene(
            pt(0.0, 10.0),
            pt(10.0, 0.0),
            vec![rect(0.0, 0.0, 5.0, 5.0), rect(5.0, 5.0, 10.0, 10.0)],
        );
        s.convexify = convexify;
        let p = check_plan(&s);
        assert_eq!(
            p.obstacle_sources,
            vec![vec![0, 1]],
            "convexify {convexify}"
        );
        assert!(
            p.length > 10.0 * 2f64.sqrt() + 1e-6,
            "convexify {convexify}"
        );
        assert!(!p.path.contains(&pt(5.0, 5.0)));
    }
}

#[test]
fn concave_bands_that_touch_or_overlap_act_as_one() {
    // Two L shapes 2 apart (facing edges x = 4 and x = 6): margin 1 makes their bands
    // touch along x = 5, margin 1.5 makes them overlap; either way the gap is closed.
    for margin in [1.0, 1.5] {
        let mut s = scene(
            pt(5.0, -10.0),
            pt(5.0, 20.0),
            vec![
                l_shape(0.0, 0.0),
                vec![
                    pt(6.0, 0.0),
                    pt(10.0, 0.0),
                    pt(10.0, 4.0),
                    pt(9.0, 4.0),
                    pt(9.0, 1.0),
                    pt(6.0, 1.0),
                ],
            ],
        );
        s.convexify = false;
        s.margin = Some(margin);
        let p = check_plan(&s);
        assert!(p.reachable);
        assert_eq!(p.obstacle_sources, vec![vec![0, 1]], "margin {margin}");
        assert_simple(&p.inflated[0]);
        // Around the outside, not up the gap at x = 5.
        assert!(p.length > 30.0 + 1.0, "margin {margin}: {}", p.length);
        assert!(p
            .path
            .iter()
            .all(|q| (q.x - 5.0).abs() > 1.0 || q.y < -5.0 || q.y > 15.0));
    }
    // Below touching they stay apart and the path goes up the gap.
    let mut s = scene(
        pt(5.0, -10.0),
        pt(5.0, 20.0),
        vec![l_shape(0.0, 0.0), rect(6.0, 0.0, 10.0, 1.0)],
    );
    s.convexify = false;
    s.margin = Some(0.9);
    let p = check_plan(&s);
    assert_eq!(p.inflated.len(), 2);
    assert!((p.length - 30.0).abs() < 1e-9);
}

#[test]
fn enclosed_room_stays_reachable_from_inside() {
    // Four overlapping walls around a room: start and goal both inside it can meet;
    // from outside the room is walled in.
    let walls = vec![
        rect(0.0, 0.0, 20.0, 2.0),
        rect(18.0, 0.0, 20.0, 20.0),
        rect(0.0, 18.0, 20.0, 20.0),
        rect(0.0, 0.0, 2.0, 20.0),
    ];
    let mut s = scene(pt(5.0, 5.0), pt(15.0, 15.0), walls);
    s.convexify = false;
    s.margin = Some(1.0);
    let p = check_plan(&s);
    assert_eq!(p.inflated.len(), 1);
    assert!((p.length - 200f64.sqrt()).abs() < 1e-9);
    s.start = pt(-5.0, 10.0);
    let p = check_plan(&s);
    assert!(!p.reachable);
    assert_eq!(p.reason.as_deref(), Some("goal is walled in by obstacles"));
}

#[test]
fn json_output_shape() {
    let p = plan(&Scene::from_json(FIGURE9).unwrap());
    let j = p.to_json();
    assert!(
        j.starts_with(r#"{"reachable":true,"reason":null,"length":37.434"#),
        "{j}"
    );
    assert!(
        j.contains(r#""path":[[0,0],[10,5],[22,15],[23,16],[25,25]],"nodes":14,"#),
        "{j}"
    );
    let v: serde_json::Value = serde_json::from_str(&j).unwrap();
    assert_eq!(
        v["visible_edges"].as_u64().unwrap() as usize,
        p.visible.len()
    );
    assert_eq!(v["forbidden_edges"].as_u64().unwrap() as usize, p.forbidden);
    let t = p.to_json_with_timings(&p.timings);
    assert!(
        t.ends_with(r#","timing_ms":{"total":0,"obstacles":0,"visibility":0,"search":0}}"#),
        "{t}"
    );
}

#[test]
fn smoothing_keeps_clear_and_names_corners() {
    let mut s = Scene::from_json(CASE2A).unwrap();
    s.vehicle = Some(Vehicle {
        wheelbase_m: 1.5,
        tread_m: 0.75,
        max_steer_deg: 25.0,
        length_m: 2.0,
        width_m: 1.0,
        turn_angle_deg: 60.0,
    });
    s.scale_m_per_px = Some(1.0);
    s.smooth = true;
    let p = plan(&s);
    let sm = p.smoothed.clone().expect("smoothing requested");
    assert_eq!(sm.arcs.len() + sm.infeasible.len(), p.path.len() - 2);
    for a in &sm.arcs {
        assert!(a.radius >= p.r_min_px - 1e-12);
    }
    // Sampled smoothed path stays outside every original obstacle.
    for w in sm.points.windows(2) {
        assert!(!oracle_blocked(w[0], w[1], &p.obstacles));
    }
    assert!(p.to_json().contains(r#","smooth":{"length":"#));
}

#[test]
fn drag_reuses_the_graph_through_a_merge() {
    use turnpath::stages::obstacles::build_obstacles;
    use turnpath::stages::visibility::{
        build_visibility, CachedBuild, VisibilityCache, VisibilityOptions,
    };
    // A row of squares; the second is dragged right into the third (they merge) and back.
    let row = |dx: f64| -> Vec<Polygon> {
        (0..4)
            .map(|i| {
                let x = 30.0 * i as f64 + if i == 1 { dx } else { 0.0 };
                rect(x, 0.0, x + 12.0, 12.0)
            })
            .collect()
    };
    let (s, g) = (pt(-20.0, 30.0), pt(120.0, -20.0));
    let mut cache = VisibilityCache::default();
    let mut kinds = Vec::new();
    for dx in [0.0, 4.0, 8.0, 20.0, 22.0, 8.0, 4.0] {
        let obs = build_obstacles(&row(dx), true, 2.0);
        let cached = cache.build(
            s,
            g,
            &obs.inflated,
            &VisibilityOptions::new(VisibilityMethod::Exact, true),
        );
        let full = build_visibility(
            s,
            g,
            &obs.inflated,
            &VisibilityOptions::new(VisibilityMethod::Exact, true),
        );
        assert_eq!(cached.edges, full.edges, "dx = {dx}");
        assert_eq!(cached.lengths, full.lengths, "dx = {dx}");
        kinds.push((obs.inflated.len(), cache.last_build));
    }
    use CachedBuild::*;
    assert_eq!(
        kinds,
        [
            (4, Full),
            (4, NewBase),
            (4, Reused),
            (3, Reused),
            (3, Reused),
            (4, Reused),
            (4, Reused)
        ]
    );
}

// ---- properties over random scenes (native only) -----------------------------------------

#[cfg(not(target_arch = "wasm32"))]
mod props {
    use super::*;
    use proptest::prelude::*;

    fn regular(cx: f64, cy: f64, r: f64, n: usize, rot: f64) -> Polygon {
        (0..n)
            .map(|j| {
                let a = rot + std::f64::consts::TAU * j as f64 / n as f64;
                pt((cx + r * a.cos()).round(), (cy + r * a.sin()).round())
            })
            .collect()
    }

    fn star(cx: f64, cy: f64, r: f64, n: usize, rot: f64) -> Polygon {
        (0..2 * n)
            .map(|j| {
                let a = rot + std::f64::consts::PI * j as f64 / n as f64;
                let rr = if j % 2 == 0 { r } else { r * 0.45 };
                pt(cx + rr * a.cos(), cy + rr * a.sin())
            })
            .collect()
    }

    fn obstacle() -> impl Strategy<Value = (f64, f64, f64, usize, f64)> {
        (
            0.0..100.0f64,
            0.0..100.0f64,
            3.0..18.0f64,
            3usize..9,
            0.0..6.3f64,
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(96))]

        #[test]
        fn convex_scenes_match_the_oracle(
            obs in prop::collection::vec(obstacle(), 0..7),
            start in (0.0..100.0f64, 0.0..100.0f64),
            goal in (0.0..100.0f64, 0.0..100.0f64),
            margin in prop_oneof![Just(0.0), 0.0..4.0f64],
        ) {
            let polys: Vec<Polygon> = obs.iter().map(|&(x, y, r, n, a)| regular(x, y, r, n, a)).collect();
            let mut s = scene(pt(start.0, start.1), pt(goal.0, goal.1), polys);
            s.margin = Some(margin);
            check_plan(&s);
        }

        #[test]
        fn dense_grids_match_the_oracle(
            jitter in prop::collection::vec((-8.0..8.0f64, -8.0..8.0f64, 5.0..14.0f64, 3usize..7, 0.0..6.3f64), 36),
            start in (-20.0..200.0f64, -20.0..200.0f64),
            goal in (-20.0..200.0f64, -20.0..200.0f64),
        ) {
            // Many polygons on a 6×6 grid: exercises the occlusion shortcut of the exact build.
            let polys: Vec<Polygon> = jitter
                .iter()
                .enumerate()
                .map(|(i, &(dx, dy, r, n, a))| regular(15.0 + 30.0 * (i % 6) as f64 + dx, 15.0 + 30.0 * (i / 6) as f64 + dy, r, n, a))
                .collect();
            check_plan(&scene(pt(start.0, start.1), pt(goal.0, goal.1), polys));
        }

        #[test]
        fn cached_builds_equal_full_builds(
            jitter in prop::collection::vec((-6.0..6.0f64, -6.0..6.0f64, 5.0..12.0f64, 3usize..8, 0.0..6.3f64), 25),
            start in (-10.0..160.0f64, -10.0..160.0f64),
            goal in (-10.0..160.0f64, -10.0..160.0f64),
            margin in prop_oneof![Just(0.0), 0.5..3.0f64],
            moves in prop::collection::vec((0usize..27, -9.0..9.0f64, -9.0..9.0f64), 1..12),
        ) {
            use turnpath::stages::obstacles::build_obstacles;
            use turnpath::stages::visibility::{build_visibility, VisibilityCache, VisibilityOptions};
            // A drag: each move shifts the start (0), the goal (1) or one obstacle, and the
            // cached build must give exactly the full build's graph.
            let mut polys: Vec<Polygon> = jitter
                .iter()
                .enumerate()
                .map(|(i, &(dx, dy, r, n, a))| regular(15.0 + 30.0 * (i % 5) as f64 + dx, 15.0 + 30.0 * (i / 5) as f64 + dy, r, n, a))
                .collect();
            let (mut s, mut g) = (pt(start.0, start.1), pt(goal.0, goal.1));
            let mut cache = VisibilityCache::default();
            for step in 0..=moves.len() {
                if step > 0 {
                    let (what, dx, dy) = moves[step - 1];
                    match what {
                        0 => s += Vector::new(dx, dy),
                        1 => g += Vector::new(dx, dy),
                        i => {
                            let i = (i - 2) % polys.len();
                            for q in polys[i].iter_mut() {
                                *q += Vector::new(dx.round(), dy.round());
                            }
                        }
                    }
                }
                let obs = build_obstacles(&polys, true, margin);
                let cached = cache.build(s, g, &obs.inflated, &VisibilityOptions::new(VisibilityMethod::Exact, true));
                let full = build_visibility(s, g, &obs.inflated, &VisibilityOptions::new(VisibilityMethod::Exact, true));
                prop_assert_eq!(&cached.edges, &full.edges, "step {} ({:?})", step, cache.last_build);
                prop_assert_eq!(&cached.lengths, &full.lengths);
                prop_assert_eq!(&cached.blocked, &full.blocked);
                prop_assert_eq!(&cached.nodes, &full.nodes);
            }
        }

        #[test]
        fn query_reuse_on_a_static_map_equals_fresh_plans(
            jitter in prop::collection::vec((-6.0..6.0f64, -6.0..6.0f64, 5.0..12.0f64, 3usize..8, 0.0..6.3f64), 25),
            convexify in any::<bool>(),
            margin in prop_oneof![Just(0.0), 0.5..3.0f64],
            ends in prop::collection::vec(((-10.0..160.0f64, -10.0..160.0f64), (-10.0..160.0f64, -10.0..160.0f64), 0usize..3), 1..8),
        ) {
            // The start and goal move over a static map (onto vertices and edge midpoints
            // too): the kept query graph plans what a fresh planner plans.
            let polys: Vec<Polygon> = jitter
                .iter()
                .enumerate()
                .map(|(i, &(dx, dy, r, n, a))| regular(15.0 + 30.0 * (i % 5) as f64 + dx, 15.0 + 30.0 * (i / 5) as f64 + dy, r, n, a))
                .collect();
            let mut s = scene(pt(0.0, 0.0), pt(1.0, 1.0), polys);
            s.convexify = convexify;
            s.margin = Some(margin);
            let mut planner = Planner::default();
            let bands = plan(&s).inflated;
            let mut queried = false;
            for (step, &(a, b, on)) in ends.iter().enumerate() {
                s.start = pt(a.0, a.1);
                s.goal = pt(b.0, b.1);
                if on > 0 && !bands.is_empty() {
                    let q = &bands[step % bands.len()];
                    s.start = if on == 1 { q[0] } else { pt((q[0].x + q[1].x) / 2.0, (q[0].y + q[1].y) / 2.0) };
                }
                let kept = planner.plan(&s, &PlanOptions::default());
                if queried {
                    // (A query past its work budget falls back to the full build.)
                    prop_assert_eq!(planner.last_query, QueryBuild::Reused);
                }
                queried = kept.graph == GraphMode::Query;
                let fresh = plan_with(&s, &PlanOptions { graph: GraphMode::Full, ..Default::default() });
                prop_assert_eq!(kept.reachable, fresh.reachable, "step {}", step);
                if fresh.reachable {
                    prop_assert!((kept.length - fresh.length).abs() <= 1e-9 * fresh.length.max(1.0), "step {}: {} vs {}", step, kept.length, fresh.length);
                }
            }
        }

        #[test]
        fn rotational_sweep_equals_the_grid_build(
            jitter in prop::collection::vec((-8.0..8.0f64, -8.0..8.0f64, 3.0..14.0f64, 3usize..9, 0.0..6.3f64), 1..30),
            start in (-20.0..200.0f64, -20.0..200.0f64),
            goal in (-20.0..200.0f64, -20.0..200.0f64),
            margin in prop_oneof![Just(0.0), 0.5..3.0f64],
            on_boundary in 0usize..3,
        ) {
            use turnpath::stages::obstacles::build_obstacles;
            use turnpath::stages::visibility::{build_visibility, ExactBuild, VisibilityOptions};
            let polys: Vec<Polygon> = jitter
                .iter()
                .enumerate()
                .map(|(i, &(dx, dy, r, n, a))| regular(15.0 + 30.0 * (i % 6) as f64 + dx, 15.0 + 30.0 * (i / 6) as f64 + dy, r, n, a))
                .collect();
            let obs = build_obstacles(&polys, true, margin);
            let mut s = pt(start.0, start.1);
            let g = pt(goal.0, goal.1);
            if on_boundary > 0 {
                // The start on a banded obstacle's vertex or edge midpoint.
                let q = &obs.inflated[0];
                s = if on_boundary == 1 { q[0] } else { pt((q[0].x + q[1].x) / 2.0, (q[0].y + q[1].y) / 2.0) };
            }
            let grid = build_visibility(s, g, &obs.inflated, &VisibilityOptions::new(VisibilityMethod::Exact, true));
            let sweep = build_visibility(s, g, &obs.inflated, &VisibilityOptions { build: ExactBuild::Sweep, ..VisibilityOptions::default() });
            prop_assert_eq!(&sweep.edges, &grid.edges);
            // A spent budget hands over to the sweep mid-build: same graph.
            let handed = build_visibility(s, g, &obs.inflated, &VisibilityOptions { build: ExactBuild::Grid { budget: 0.0 }, ..VisibilityOptions::new(VisibilityMethod::Exact, true) });
            prop_assert!(handed.swept);
            prop_assert_eq!(&handed.edges, &grid.edges);
            prop_assert_eq!(&handed.lengths, &grid.lengths);
        }

        #[test]
        fn concave_sweep_equals_the_grid_build(
            obs in prop::collection::vec(obstacle(), 1..7),
            start in (0.0..100.0f64, 0.0..100.0f64),
            goal in (0.0..100.0f64, 0.0..100.0f64),
            margin in prop_oneof![Just(0.0), 0.5..3.0f64],
            on_boundary in 0usize..3,
        ) {
            use turnpath::stages::obstacles::build_obstacles;
            use turnpath::stages::visibility::{build_visibility, ExactBuild, VisibilityOptions};
            let polys: Vec<Polygon> = obs.iter().map(|&(x, y, r, n, a)| star(x, y, r, n, a)).collect();
            let bands = build_obstacles(&polys, false, margin);
            prop_assume!(bands.inflated.iter().all(|p| turnpath::stages::obstacles::is_simple(p)));
            let mut s = pt(start.0, start.1);
            let g = pt(goal.0, goal.1);
            // The start on a band's vertex, or an edge's rounded midpoint (on it or an ulp
            // off it: both builds decide exactly).
            if on_boundary > 0 {
                let q = &bands.inflated[0];
                s = if on_boundary == 1 { q[0] } else { pt((q[0].x + q[1].x) / 2.0, (q[0].y + q[1].y) / 2.0) };
            }
            let grid = build_visibility(s, g, &bands.inflated, &VisibilityOptions::new(VisibilityMethod::Exact, false));
            let sweep = build_visibility(s, g, &bands.inflated, &VisibilityOptions { build: ExactBuild::Grid { budget: 0.0 }, ..VisibilityOptions::new(VisibilityMethod::Exact, false) });
            prop_assert!(sweep.swept);
            prop_assert_eq!(&sweep.edges, &grid.edges);
        }

        #[test]
        fn concave_scenes_match_the_oracle(
            obs in prop::collection::vec(obstacle(), 0..5),
            start in (0.0..100.0f64, 0.0..100.0f64),
            goal in (0.0..100.0f64, 0.0..100.0f64),
        ) {
            let polys: Vec<Polygon> = obs.iter().map(|&(x, y, r, n, a)| star(x, y, r, n, a)).collect();
            let mut s = scene(pt(start.0, start.1), pt(goal.0, goal.1), polys);
            s.convexify = false;
            check_plan(&s);
        }

        #[test]
        fn concave_scenes_with_bands_match_the_oracle(
            obs in prop::collection::vec(obstacle(), 1..5),
            start in (0.0..100.0f64, 0.0..100.0f64),
            goal in (0.0..100.0f64, 0.0..100.0f64),
            margin in 0.5..6.0f64,
        ) {
            // Stars' notches are often narrower than the band: the bands overlap
            // themselves and each other.
            let polys: Vec<Polygon> = obs.iter().map(|&(x, y, r, n, a)| star(x, y, r, n, a)).collect();
            let mut s = scene(pt(start.0, start.1), pt(goal.0, goal.1), polys.clone());
            s.convexify = false;
            s.margin = Some(margin);
            let p = check_plan(&s);
            // Every band edge with free space on one side keeps the margin from every
            // obstacle. The edges that bridge an enclosed free room into its band run
            // through the band's inside (band on both sides) and are not boundary.
            for band in &p.inflated {
                let nb = band.len();
                let edge = |j: usize| (band[j], band[(j + 1) % nb]);
                for j in 0..nb {
                    let (a, b) = edge(j);
                    let (m, t) = (a + (b - a) * 0.5, b - a);
                    let n = Vector::new(-t.y, t.x) * (1e-6 / t.norm().max(1e-300));
                    let inside = |q: Point| p.inflated.iter().any(|o| winding_number(q, o) != 0);
                    if inside(m + n) && inside(m - n) {
                        continue;
                    }
                    for (i, o) in polys.iter().enumerate() {
                        let d = dist_segment_polygon(a, b, o);
                        prop_assert!(d >= margin - 1e-9, "band edge {j} is {d} from obstacle {i}");
                    }
                }
            }
        }

        #[test]
        fn touching_concave_shapes_match_the_oracle(
            cells in prop::collection::vec((0usize..4, 0usize..4, 0usize..4), 2..7),
            start in (-5.0..45.0f64, -5.0..45.0f64),
            goal in (-5.0..45.0f64, -5.0..45.0f64),
            margin in prop_oneof![Just(0.0), 0.0..3.0f64],
        ) {
            // L shapes on a 10-unit grid in four turns: they touch at corners and along
            // edges, and overlap.
            let polys: Vec<Polygon> = cells
                .iter()
                .map(|&(cx, cy, turn)| {
                    let (x, y) = (10.0 * cx as f64, 10.0 * cy as f64);
                    let l = [(0.0, 0.0), (10.0, 0.0), (10.0, 5.0), (5.0, 5.0), (5.0, 10.0), (0.0, 10.0)];
                    l.iter()
                        .map(|&(u, v)| {
                            let (u, v) = match turn {
                                0 => (u, v),
                                1 => (10.0 - v, u),
                                2 => (10.0 - u, 10.0 - v),
                                _ => (v, 10.0 - u),
                            };
                            pt(x + u, y + v)
                        })
                        .collect()
                })
                .collect();
            let mut s = scene(pt(start.0, start.1), pt(goal.0, goal.1), polys);
            s.convexify = false;
            s.margin = Some(margin);
            let p = check_plan(&s);
            // The rotational sweep (forced) gives the grid build's graph on these unions too.
            use turnpath::stages::visibility::{build_visibility, ExactBuild, VisibilityOptions};
            let grid = build_visibility(s.start, s.goal, &p.inflated, &VisibilityOptions::new(VisibilityMethod::Exact, false));
            let sweep = build_visibility(s.start, s.goal, &p.inflated, &VisibilityOptions { build: ExactBuild::Grid { budget: 0.0 }, ..VisibilityOptions::new(VisibilityMethod::Exact, false) });
            let simple = p.inflated.iter().all(|q| turnpath::stages::obstacles::is_simple(q));
            prop_assert_eq!(sweep.swept, simple);
            prop_assert_eq!(&sweep.edges, &grid.edges);
        }

        #[test]
        fn band_is_within_three_percent_of_the_round_offset(
            obs in prop::collection::vec(obstacle(), 1..5),
            margin in 0.5..5.0f64,
        ) {
            use turnpath::stages::margin::inflate_convex_with_step;
            let polys: Vec<Polygon> = obs.iter().map(|&(x, y, r, n, a)| regular(x, y, r, n, a)).collect();
            let mut s = scene(pt(-30.0, -30.0), pt(130.0, 130.0), polys);
            s.margin = Some(margin);
            let p = plan(&s);
            prop_assume!(p.reachable);
            // Near-round offset of the same obstacles (1° steps) as the reference optimum.
            let fine: Vec<Polygon> = p.obstacles.iter().map(|o| inflate_convex_with_step(o, margin, 1f64.to_radians())).collect();
            let g = turnpath::stages::visibility::build_visibility(s.start, s.goal, &fine, &turnpath::stages::visibility::VisibilityOptions::new(VisibilityMethod::Exact, true));
            let opt = turnpath::stages::path::dijkstra(g.nodes.len(), &g.edges, &g.lengths, false).length;
            prop_assume!(opt.is_finite());
            prop_assert!(p.length <= opt * 1.03, "{} vs {}", p.length, opt);
        }
    }
}
