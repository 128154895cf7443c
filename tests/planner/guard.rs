//! The standing guard: random small scenes (convex and star polygons, integer and float
//! coordinates, overlapping, starts and goals on the obstacles' vertices and edges)
//! planned without `convexify` and compared with an O(n³) oracle over the *original*
//! polygons, not the planner's merged outlines (its Dijkstra here, its segment test that
//! of tests/common/oracle.rs): a point is blocked iff it is
//! strictly inside some obstacle, a segment iff it passes through some obstacle's
//! interior. (For overlapping polygons in general position that is exactly "the interior
//! of their union"; polygons that only touch are the planner tests' concern.)

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use turnpath::geom::{pt, Point, Ring};
use turnpath::plan::plan;
use turnpath::scene::Scene;

// The planner tests' segment and point tests (exact predicates; a piece of segment between
// the vertices on it is decided at a rounded sample point), applied here to the original
// polygons.
// The planner binary's one copy of the oracle (tests/planner.rs loads it).
use crate::oracle;
use oracle::{inside as strictly_inside, oracle_blocked};
// Only the property tests (native only) use it.
#[cfg(not(target_arch = "wasm32"))]
use oracle::on_seg;

/// Shortest start → goal length over the original polygons (∞: no path), by dense
/// Dijkstra over start, goal and every vertex not strictly inside an obstacle.
fn oracle(start: Point, goal: Point, polys: &[Ring]) -> f64 {
    let blocked = |p: Point| polys.iter().any(|q| strictly_inside(p, q));
    if blocked(start) || blocked(goal) {
        return f64::INFINITY;
    }
    let mut nodes = vec![start];
    nodes.extend(polys.iter().flatten().copied().filter(|&p| !blocked(p)));
    nodes.push(goal);
    let k = nodes.len();
    let mut dist = vec![f64::INFINITY; k];
    let mut done = vec![false; k];
    dist[0] = 0.0;
    while let Some(u) = (0..k)
        .filter(|&i| !done[i] && dist[i].is_finite())
        .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))
    {
        done[u] = true;
        for v in 0..k {
            let (a, b) = (nodes[u], nodes[v]);
            if done[v] || oracle_blocked(a, b, polys) {
                continue;
            }
            dist[v] = dist[v].min(dist[u] + (b - a).norm());
        }
    }
    dist[k - 1]
}

fn concave_scene(start: Point, goal: Point, polys: Vec<Ring>) -> Scene {
    let mut s = Scene::new(start, goal, polys);
    s.convexify = false;
    s.margin = Some(0.0);
    s
}

/// Plan and compare with the oracle: same reachability, same length.
fn agree(s: &Scene) -> Result<(), String> {
    let p = plan(s);
    assert!(!s.has_holes(), "the oracle reads rings without holes");
    let rings: Vec<Ring> = s.obstacles.iter().map(|o| o.exterior.clone()).collect();
    let want = oracle(s.start, s.goal, &rings);
    let ok = if want.is_finite() {
        p.reachable && (p.length - want).abs() <= 1e-9 * want.max(1.0)
    } else {
        !p.reachable
    };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "oracle {want}, planner {} ({:?}) for {}",
            p.length,
            p.reason,
            s.to_json()
        ))
    }
}

#[test]
fn start_on_the_outline_of_two_overlapping_triangles() {
    // The issue's example: start (10, 17) on the edge (13, 15)–(7, 19) of one triangle,
    // on the merged outline of two overlapping ones; it was "inside obstacle 0 (merged
    // with 1)" because the crossing of the two outlines rounded outward.
    let a = vec![pt(13.0, 15.0), pt(7.0, 19.0), pt(6.0, 11.0)];
    for b in [
        vec![pt(9.0, 21.0), pt(5.0, 14.0), pt(11.0, 13.0)],
        // Before the fix this one gave "start is inside obstacle 0 (merged with 1)".
        vec![pt(8.0, 20.0), pt(3.0, 17.0), pt(7.0, 12.0)],
        vec![pt(8.0, 16.0), pt(9.0, 21.0), pt(3.0, 20.0)],
    ] {
        for goal in [pt(20.0, 30.0), pt(0.0, 0.0), pt(2.0, 25.0)] {
            let s = concave_scene(pt(10.0, 17.0), goal, vec![a.clone(), b.clone()]);
            assert_eq!(agree(&s), Ok(()));
            let p = plan(&s);
            assert!(p.reachable, "{:?} {:?}: {:?}", b, goal, p.reason);
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod props {
    use super::*;
    use proptest::prelude::*;
    use turnpath::geom::{orient, Orientation};

    /// A convex n-gon or an n-pointed star around (cx, cy), coordinates rounded to
    /// integers or kept as floats.
    fn polygon(cx: f64, cy: f64, r: f64, n: usize, rot: f64, star: bool, int: bool) -> Ring {
        let m = if star { 2 * n } else { n };
        (0..m)
            .map(|j| {
                let a = rot + std::f64::consts::TAU * j as f64 / m as f64;
                let rr = if star && j % 2 == 1 { r * 0.45 } else { r };
                let (x, y) = (cx + rr * a.cos(), cy + rr * a.sin());
                if int {
                    pt(x.round(), y.round())
                } else {
                    pt(x, y)
                }
            })
            .collect()
    }

    /// A point on polygon `poly`: vertex `k`, or the midpoint of edge `k` when that is
    /// exact (integer vertices; a rounded float midpoint may be an ulp off the edge, where
    /// this oracle's rounded piece midpoints cannot decide).
    fn on_outline(poly: &[Point], k: usize, vertex: bool) -> Point {
        let (a, b) = (poly[k % poly.len()], poly[(k + 1) % poly.len()]);
        let m = pt((a.x + b.x) / 2.0, (a.y + b.y) / 2.0);
        if vertex || orient(a, b, m) != Orientation::Collinear {
            a
        } else {
            m
        }
    }

    fn shape() -> impl Strategy<Value = (f64, f64, f64, usize, f64, bool)> {
        (
            10.0..50.0f64,
            10.0..50.0f64,
            6.0..16.0f64,
            3usize..7,
            0.0..6.3f64,
            any::<bool>(),
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(crate::oracle::cases(160)))]

        // It found a start on the rim of a free pocket (a star's notch closed off by an
        // overlapping triangle) escaping along the pocket's bridge or a rounded crossing:
        // the planner now keeps paths within one free region (`Obstacles::faces`).
        #[test]
        fn outlines_of_overlapping_polygons_match_the_oracle(
            shapes in prop::collection::vec(shape(), 2..5),
            int in any::<bool>(),
            ends in ((0usize..5, 0usize..12, any::<bool>()), (0usize..5, 0usize..12, any::<bool>())),
            free_goal in prop_oneof![Just(None), (0.0..60.0f64, 0.0..60.0f64).prop_map(Some)],
        ) {
            let polys: Vec<Ring> = shapes
                .iter()
                .map(|&(x, y, r, n, a, star)| polygon(x, y, r, n, a, star, int))
                .collect();
            prop_assume!(polys.iter().all(|p| turnpath::geom::is_simple(p)));
            // Overlapping polygons only: where one's vertex lies on another's outline they
            // touch, and touching obstacles act as one (no path through the contact), which
            // this oracle does not model.
            let touch = polys.iter().enumerate().any(|(a, p)| {
                polys.iter().enumerate().any(|(b, q)| {
                    a != b && p.iter().any(|&v| (0..q.len()).any(|e| on_seg(v, q[e], q[(e + 1) % q.len()])))
                })
            });
            prop_assume!(!touch);
            let ((i, k, v), (j, l, w)) = ends;
            let start = on_outline(&polys[i % polys.len()], k, v);
            let goal = match free_goal {
                Some((x, y)) => pt(x, y),
                None => on_outline(&polys[j % polys.len()], l, w),
            };
            let s = concave_scene(start, goal, polys);
            prop_assert_eq!(agree(&s), Ok(()));
        }
    }
}

#[test]
fn a_pocket_closed_by_an_overlapping_star_is_not_entered_along_its_bridge() {
    // Found by the proptest below. Star 3's arm closes a pocket in star 0's notch; the goal
    // sits on the pocket's rim. The path used to slip in along star 0's edge through a
    // rounded crossing (12.50); the pocket is closed.
    let j = r#"{"version":1,"width":42,"height":50,"start":[40.45105194156372,40.13016256928776],"goal":[33.072268214390974,41.51621407268286],"obstacles":[[[40.45105194156372,40.13016256928776],[38.62995409954076,43.839805683123785],[41.098851987860165,47.1537749948863],[37.00802154971234,46.568150790660646],[34.619180845825554,49.940285051585825],[33.91200643486053,45.868706274903744],[29.966723797829868,44.638830551021],[33.62049641402713,42.7080806833844],[33.57101835300414,38.57584142316131],[36.536348427942706,41.45415115786961]],[[16,10],[7.000000000000002,15.196152422706632],[6.999999999999997,4.80384757729337]],[[8.16003197210909,15.710912156244328],[5.9741890078565,5.551084867573155],[15.865779020034406,8.738002976182512]],[[25.810191034526564,34.859813536954704],[28.846756763058295,37.6869767738934],[32.17889867297186,35.21505167709361],[31.24878635340337,39.25837635673264],[35.055607238441084,40.908133351332694],[31.088929190340863,42.12429479403302],[31.563608165465002,46.24597688543287],[28.527042436933275,43.41881364849417],[25.1949005270197,45.890738745293966],[26.125012846588195,41.84741406565493],[22.318191961550482,40.19765707105488],[26.284870009650703,38.98149562835455]]],"convexify":false,"margin":0}"#;
    let s = Scene::from_json(j).unwrap();
    assert_eq!(agree(&s), Ok(()));
    let p = plan(&s);
    assert!(!p.reachable);
    assert_eq!(p.reason.as_deref(), Some("goal is walled in by obstacles"));
}

#[test]
fn a_path_does_not_cut_through_an_obstacle_via_a_bridge_end() {
    // Found by the proptest below: a pocket between a quadrilateral and a star is bridged
    // in, and the bridge's far end (on the pocket's rim, just inside the quadrilateral)
    // served as a turning point for a path through the quadrilateral (18.83 against 24.35).
    let j = r#"{"version":1,"width":51,"height":57,"start":[32,32],"goal":[21,36],"obstacles":[[[19,30],[30,26],[34,38],[23,42]],[[31,57],[32,47],[23,41],[33,39],[36,29],[41,38],[51,38],[44,45],[48,55],[39,51]]],"convexify":false,"margin":0}"#;
    let s = Scene::from_json(j).unwrap();
    assert_eq!(agree(&s), Ok(()));
    assert!((plan(&s).length - 24.353810551393146).abs() < 1e-9);
}

/// The fuzz target's find: a bow-tie outline (it crosses itself) whose lobe holds the
/// start. By the nonzero rule the start is inside; the full graph used to find a path of
/// 177.7 out of it (the union kept one lobe), the query a wrong reason.
#[test]
fn a_start_inside_a_lobe_of_a_bow_tie_is_inside() {
    for margin in [0.0, 4.5] {
        let j = format!(
            r#"{{"version":1,"width":127.5,"height":127.5,"start":[20.5,20.5],"goal":[5,63],
            "obstacles":[[[5,127.5],[127.5,127.5],[0,33],[33,5]]],"convexify":false,"margin":{margin}}}"#
        );
        let s = Scene::from_json(&j).unwrap();
        for graph in [
            turnpath::plan::GraphMode::Query,
            turnpath::plan::GraphMode::Full,
        ] {
            let opts = turnpath::plan::PlanOptions {
                graph,
                ..Default::default()
            };
            let p = turnpath::plan::plan_with(&s, &opts);
            assert!(!p.reachable, "margin {margin}, {graph:?}: {}", p.length);
            assert_eq!(p.reason.as_deref(), Some("start is inside obstacle 1"));
        }
    }
    // Both lobes block: a goal beyond the crossing is reached around them.
    let j = r#"{"version":1,"start":[0,0],"goal":[40,20],"obstacles":[[[10,0],[30,20],[30,0],[10,20]]],"convexify":false,"margin":0}"#;
    let s = Scene::from_json(j).unwrap();
    assert_eq!(agree(&s), Ok(()));
    let p = plan(&s);
    assert!(p.reachable && p.length > 40.0, "{}", p.length);
}

#[cfg(not(target_arch = "wasm32"))]
mod self_crossing {
    use super::*;
    use oracle::dist_segment_polygon;
    use proptest::prelude::*;
    use turnpath::geom::on_boundary;

    /// A random outline on a small integer grid (most cross themselves), with no vertex
    /// on another edge and no repeated vertex: a touch is a pinch the planner closes and
    /// this oracle does not model (as for touching obstacles above).
    fn ring() -> impl Strategy<Value = Ring> {
        prop::collection::vec((0i32..24, 0i32..24), 4..9).prop_map(|v| {
            v.into_iter()
                .map(|(x, y)| pt(x as f64 + 4.0, y as f64 + 4.0))
                .collect()
        })
    }

    fn touches_itself(p: &[Point]) -> bool {
        let n = p.len();
        (0..n).any(|v| {
            (0..n).any(|e| {
                let (a, b) = (p[e], p[(e + 1) % n]);
                v != e && v != (e + 1) % n && on_seg(p[v], a, b)
            })
        })
    }

    fn end() -> impl Strategy<Value = Point> {
        (0i32..64, 0i32..64).prop_map(|(x, y)| pt(x as f64 * 0.5 + 0.25, y as f64 * 0.5 + 0.125))
    }

    proptest! {
        // About a third of the random outlines are simple or touch themselves.
        #![proptest_config(ProptestConfig { cases: 200, max_global_rejects: 1 << 20, ..ProptestConfig::default() })]

        /// Without a band: the same reachability and length as the oracle over the
        /// outline itself (nonzero winding, exact segment tests).
        #[test]
        fn self_crossing_outlines_match_the_oracle(ring in ring(), start in end(), goal in end()) {
            prop_assume!(!turnpath::geom::is_simple(&ring) && !touches_itself(&ring));
            prop_assume!(!on_boundary(start, &ring) && !on_boundary(goal, &ring));
            let s = concave_scene(start, goal, vec![ring]);
            prop_assert_eq!(agree(&s), Ok(()));
        }

        /// With a band: a path never enters the outline's region and keeps the margin
        /// from it; an end inside the region has no path.
        #[test]
        fn self_crossing_outlines_keep_their_band(ring in ring(), start in end(), goal in end(), margin in 0.25..2.0f64) {
            prop_assume!(!turnpath::geom::is_simple(&ring) && !touches_itself(&ring));
            let mut s = concave_scene(start, goal, vec![ring.clone()]);
            s.margin = Some(margin);
            let p = plan(&s);
            if strictly_inside(start, &ring) || strictly_inside(goal, &ring) {
                prop_assert!(!p.reachable, "{}", s.to_json());
            }
            if p.reachable {
                for w in p.path.windows(2) {
                    let d = dist_segment_polygon(w[0], w[1], &ring);
                    prop_assert!(d >= margin * (1.0 - 1e-9), "{} at {:?}: {}", d, w, s.to_json());
                }
            }
        }
    }
}
