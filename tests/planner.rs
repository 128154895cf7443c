//! Planner reference cases (paper Figure 9, Case 2, formula 7), degenerate geometry and
//! the paper's sampled test's blind spots, checked against the brute-force oracle of
//! tests/common/oracle.rs. The property tests over random scenes are in planner/planner_props.rs; the
//! files in tests/planner/ are modules of this binary (listed at the end).

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use turnpath::geom::{dist_segment_segment, orient, pt, Orientation, Point, Ring};
use turnpath::plan::{plan, plan_with, Plan, PlanOptions};
use turnpath::scene::{Scene, SearchMethod, VisibilityMethod};
use turnpath::stages::margin::Vehicle;
use turnpath::stages::path::LabelMode;
use turnpath::teach::Teaching;

#[path = "common/oracle.rs"]
mod oracle;
use oracle::*;
// The benchmark's grid maps, the scene the importer makes of each (too_large.rs,
// planner_props.rs, edits.rs).
#[path = "../benches/common/grid_maps.rs"]
#[allow(dead_code)]
mod grid_maps;

const FIGURE9: &str = include_str!("data/figure9.json");
const CASE2A: &str = include_str!("data/case2a.json");
const CASE2B: &str = include_str!("data/case2b.json");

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

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Ring {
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
    assert_eq!(p.reason.as_deref(), Some("start is inside obstacle 1"));
    s.start = pt(-1.0, 5.0);
    s.goal = pt(29.0, 35.0);
    s.margin = Some(2.0);
    let p = check_plan(&s);
    // Both ends are in a band: both are named (the goal is 1 px from obstacle 2).
    let both = "start is inside obstacle 1 (with its safety margin); goal is inside obstacle 2 (with its safety margin)";
    assert_eq!(p.reason.as_deref(), Some(both));
    assert!(p.to_json().starts_with(&format!(
        r#"{{"reachable":false,"reason":"{both}","length":null,"path":[]"#
    )));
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
fn u_shape() -> Ring {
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
    assert_eq!(p.reason.as_deref(), Some("goal is inside obstacle 1"));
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

fn l_shape(x: f64, y: f64) -> Ring {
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
    assert_eq!(*p.obstacle_sources, vec![vec![0, 1]]);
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
            *p.obstacle_sources,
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
fn four_l_shapes_touching_at_corners_are_one_wall() {
    // Found by touching_concave_shapes_match_the_oracle: four L shapes touching at (10, 30),
    // (20, 25) and (30, 30) wall the start's pocket off from the goal, so the path goes round
    // the left one's foot. The oracle had a shorter "path" (56.44 against 61.99) along
    // (29.99999, 30)–(10, 20), straight through the lower right L: that segment passes
    // within rounding distance of a pinch cut's vertex, and its one rounded midpoint landed
    // on that vertex's edge, so the piece was taken as boundary.
    let j = r#"{"version":1,"width":50,"height":50,"start":[18.36038772970849,29.495195127407857],"goal":[0,0],"obstacles":[[[0,30],[10,30],[10,35],[5,35],[5,40],[0,40]],[[30,30],[20,30],[20,25],[25,25],[25,20],[30,20]],[[10,20],[20,20],[20,25],[15,25],[15,30],[10,30]],[[30,40],[30,30],[35,30],[35,35],[40,35],[40,40]]],"convexify":false,"margin":0}"#;
    let s = Scene::from_json(j).unwrap();
    let p = check_plan(&s);
    assert_eq!(*p.obstacle_sources, vec![vec![0, 1, 2, 3]]);
    // Down out of the pocket, round (5, 40) and (0, 40), and up the left edge.
    let want = (pt(5.0, 40.0) - s.start).norm() + 5.0 + 40.0;
    assert!(
        (oracle_length(&p) - want).abs() < 1e-9,
        "{}",
        oracle_length(&p)
    );
    assert!((p.length - want).abs() < 1e-9, "{}", p.length);
    // (The pinch cut at (30, 30) was then in the free sector left of and below it, y down;
    // the pinch rule, geom::pinch_sector, now keeps that one and cuts the one right of and
    // above it: the cut's vertices are on obstacle 2's edge x = 30 and obstacle 4's y = 30.)
    let cut: Vec<Point> = (p.nodes.iter())
        .copied()
        .filter(|&q| q != pt(30.0, 30.0) && (q - pt(30.0, 30.0)).norm() < 1e-4)
        .collect();
    assert_eq!(cut.len(), 2, "the pinch cut's vertices: {cut:?}");
    assert!(inside(pt(25.0, 27.5), &p.inflated[0]));
    for near in cut {
        assert!(
            oracle_blocked(near, pt(10.0, 20.0), &p.inflated),
            "{near:?}"
        );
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
        assert_eq!(*p.obstacle_sources, vec![vec![0, 1]], "margin {margin}");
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
    // One band: its exterior, then the room as a ring of its own.
    assert_eq!(p.inflated.len(), 2);
    assert_eq!(p.inflated_holes.of, vec![0]);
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
    let t = p.to_json_with(turnpath::plan::PlanJsonExtras {
        timings: Some(&p.timings),
        why: None,
    });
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
    let row = |dx: f64| -> Vec<Ring> {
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
            &obs.rings(),
            &VisibilityOptions::new(VisibilityMethod::Exact, true),
        );
        let full = build_visibility(
            s,
            g,
            &obs.rings(),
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

#[test]
fn reshaped_says_which_obstacles_the_planner_changed() {
    let square = |x: f64, y: f64| {
        vec![
            pt(x, y),
            pt(x + 10.0, y),
            pt(x + 10.0, y + 10.0),
            pt(x, y + 10.0),
        ]
    };
    let ell = vec![
        pt(50.0, 0.0),
        pt(70.0, 0.0),
        pt(70.0, 5.0),
        pt(55.0, 5.0),
        pt(55.0, 20.0),
        pt(50.0, 20.0),
    ];
    // A square alone, an L (convexified), two overlapping squares (merged).
    let obstacles = vec![
        square(0.0, 0.0),
        ell,
        square(100.0, 0.0),
        square(105.0, 5.0),
    ];
    let s = scene(pt(-10.0, -10.0), pt(200.0, 50.0), obstacles.clone());
    let p = plan(&s);
    let by_source: Vec<(Vec<usize>, bool)> = p
        .obstacle_sources
        .iter()
        .cloned()
        .zip(p.reshaped(&s.obstacles))
        .collect();
    assert!(by_source.contains(&(vec![0], false)), "{by_source:?}");
    assert!(by_source.contains(&(vec![1], true)), "{by_source:?}");
    assert!(by_source.contains(&(vec![2, 3], true)), "{by_source:?}");
    // Without convexify the L is planned as drawn.
    let mut c = s.clone();
    c.convexify = false;
    let p = plan(&c);
    let i = p
        .obstacle_sources
        .iter()
        .position(|s| s == &vec![1])
        .unwrap();
    assert!(!p.reshaped(&c.obstacles)[i]);
}

// The planner's other test files, modules of this one binary (one link per topic, not six:
// link time is most of a test build on two cores). Each keeps its own imports and names.
#[path = "planner/guard.rs"]
mod guard;
// The bench's obstacle edits (planner/edits.rs; its grid maps are `grid_maps` above).
#[cfg(not(target_arch = "wasm32"))]
#[path = "../benches/common/map_edits.rs"]
#[allow(dead_code)]
mod map_edits;
#[cfg(not(target_arch = "wasm32"))]
#[path = "planner/edits.rs"]
mod edits;
#[path = "planner/holes.rs"]
mod holes;
#[path = "planner/planner_props.rs"]
mod planner_props;
#[path = "planner/planner_wasm.rs"]
mod planner_wasm;
#[path = "planner/smooth.rs"]
mod smooth;
#[path = "planner/too_large.rs"]
mod too_large;
#[path = "planner/touching.rs"]
mod touching;
#[path = "planner/lattice_props.rs"]
mod lattice_props;
#[path = "planner/edge_ends.rs"]
mod edge_ends;
#[path = "planner/drag.rs"]
mod drag;
