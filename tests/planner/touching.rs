//! Touching is closed (issue 28's repros, by hand): obstacles that share an edge or a point,
//! and obstacles touching a bounded scene's box, are one blocked region. The random lattice
//! scenes against an exact oracle are in lattice_props.rs.

use super::*;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// The repros of issue 28: obstacles that share an edge or a point, and obstacles touching
/// a bounded scene's box, are one blocked region; an end on a shared edge is inside, one on
/// the merged outline is on it; the map nudge is for maps only.
#[test]
fn touching_obstacles_and_the_box_close_the_way() {
    // (file, Some(reason's start) for no path, None for a path)
    let cases: [(&str, &str, Option<&str>); 7] = [
        (
            "path_through_shared_edge",
            include_str!("../data/repros/path_through_shared_edge.json"),
            Some("goal is walled in"),
        ),
        (
            "pinch_squeeze",
            include_str!("../data/repros/pinch_squeeze.json"),
            Some("start is walled in"),
        ),
        (
            "start_on_internal_edge",
            include_str!("../data/repros/start_on_internal_edge.json"),
            Some("start is inside obstacle"),
        ),
        (
            "pinch_pocket_goal_on_edge",
            include_str!("../data/repros/pinch_pocket_goal_on_edge.json"),
            None,
        ),
        (
            "v2_wall_spans_box",
            include_str!("../data/repros/v2_wall_spans_box.json"),
            Some("goal is walled in"),
        ),
        (
            "v2_diamond_touches_box",
            include_str!("../data/repros/v2_diamond_touches_box.json"),
            Some("goal is walled in"),
        ),
        (
            "v2_goal_inside_nudged",
            include_str!("../data/repros/v2_goal_inside_nudged.json"),
            Some("goal is inside obstacle"),
        ),
    ];
    for (name, json, want) in cases {
        let s = Scene::from_json(json).unwrap();
        for (graph, p) in plans_on_both_graphs(&s) {
            match want {
                Some(reason) => {
                    assert!(!p.reachable, "{name} {graph:?}: a path {:?}", p.path);
                    let r = p.reason.clone().unwrap_or_default();
                    assert!(r.starts_with(reason), "{name} {graph:?}: {r}");
                    assert_eq!(p.nudged, [None, None], "{name}");
                }
                None => {
                    assert!(p.reachable, "{name} {graph:?}: {:?}", p.reason);
                    assert_eq!((p.path[0], *p.path.last().unwrap()), (s.start, s.goal));
                }
            }
        }
    }
    // Without a band the why names the obstacles the start is on, not a band.
    let s = Scene::from_json(include_str!("../data/repros/start_on_internal_edge.json")).unwrap();
    let why = turnpath::why::diagnose(&s, &plan(&s)).expect("why").message;
    assert!(
        why.contains("obstacle 1 and obstacle 2") && !why.contains("band"),
        "{why}"
    );
    // The goal on the merged outline next to the pinch: the length is the oracle's.
    let s = Scene::from_json(include_str!(
        "../data/repros/pinch_pocket_goal_on_edge.json"
    ))
    .unwrap();
    check_plan(&s);
}

/// An end on a bounded scene's edge where an obstacle touches it is inside the wall the
/// two make (issue 28): the reason names the map's edge and the obstacle, not "an obstacle".
#[test]
fn an_end_where_an_obstacle_touches_the_box_is_inside_the_edge() {
    let bounded = |start: &str, obstacle: &str| {
        Scene::from_json(&format!(
            r#"{{"version":2,"width":8,"height":8,"bounded":true,"start":{start},"goal":[4,4],"obstacles":[{obstacle}]}}"#
        ))
        .unwrap()
    };
    // On an edge the obstacle shares with the box: a triangle's base, and its side.
    for (start, obstacle) in [
        ("[1,0]", "[[0,0],[4,0],[2,2]]"),
        ("[0,3]", "[[0,2],[2,3],[0,4]]"),
    ] {
        let p = plan(&bounded(start, obstacle));
        assert!(!p.reachable, "{start}");
        assert_eq!(
            p.reason.as_deref(),
            Some("start is inside the map's edge where obstacle 1 touches it (the edge of a bounded scene is a wall)"),
            "{start}"
        );
    }
    // On the box's edge beside the obstacle (on the outline, not in it) the start is fine.
    assert!(plan(&bounded("[0,2]", "[[0,2],[2,3],[0,4]]")).reachable);
}
