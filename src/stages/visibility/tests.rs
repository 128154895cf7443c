use super::*;
use crate::geom::pt;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn square(x: f64, y: f64, s: f64) -> Polygon {
    vec![pt(x, y), pt(x + s, y), pt(x + s, y + s), pt(x, y + s)]
}

#[test]
fn vertical_segment_blocked_exactly_but_not_by_the_paper() {
    let obs = vec![square(-1.0, 4.0, 2.0)];
    let mut idx = ObstacleIndex::new(&obs, true);
    assert!(idx.segment_blocked(pt(0.0, 0.0), pt(0.0, 10.0), [u32::MAX; 2]));
    assert!(idx.paper_detection(pt(0.0, 0.0), pt(0.0, 10.0)).is_none());
    // Along an edge is allowed.
    assert!(!idx.segment_blocked(pt(-1.0, 0.0), pt(-1.0, 10.0), [u32::MAX; 2]));
}

#[test]
fn sliver_thinner_than_a_step() {
    // A wall 0.2 px thick between detection points x = 1 and x = 2.
    let obs = vec![vec![
        pt(1.4, -5.0),
        pt(1.6, -5.0),
        pt(1.6, 5.0),
        pt(1.4, 5.0),
    ]];
    let mut idx = ObstacleIndex::new(&obs, true);
    assert!(idx.segment_blocked(pt(0.0, 0.0), pt(3.0, 0.0), [u32::MAX; 2]));
    assert!(idx.paper_detection(pt(0.0, 0.0), pt(3.0, 0.0)).is_none());
    let why = explain_exact(pt(0.0, 0.0), pt(3.0, 0.0), &obs, true).unwrap();
    assert_eq!(why.edge, Some(3)); // enters through the left side x = 1.4
    assert!((why.point.x - 1.4).abs() < 1e-12);
}

#[test]
fn exact_graph_matches_naive_on_a_small_scene() {
    let obs = vec![
        square(2.0, 2.0, 2.0),
        square(6.0, 0.0, 3.0),
        square(3.0, 6.0, 1.0),
    ];
    let g = build_visibility(
        pt(0.0, 0.0),
        pt(10.0, 8.0),
        &obs,
        &VisibilityOptions::new(VisibilityMethod::Exact, true),
    );
    let naive = build_visibility(
        pt(0.0, 0.0),
        pt(10.0, 8.0),
        &obs,
        &VisibilityOptions {
            build: ExactBuild::Naive,
            ..VisibilityOptions::default()
        },
    );
    // Every pruned edge is visible in the full graph.
    for e in &g.edges {
        assert!(naive.edges.contains(e), "{e:?}");
    }
    let general = build_visibility(
        pt(0.0, 0.0),
        pt(10.0, 8.0),
        &obs,
        &VisibilityOptions::new(VisibilityMethod::Exact, false),
    );
    for e in &general.edges {
        assert!(naive.edges.contains(e), "{e:?}");
    }
}
