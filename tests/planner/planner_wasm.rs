//! The planner's wasm API (src/wasm/planner.rs) under Node: the same answers as
//! the core, in the flat layouts the front end reads.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::wasm_bindgen_test as test;

use turnpath::geom::pt;
use turnpath::plan::{GraphMode, PlanOptions};
use turnpath::scene::Scene;
use turnpath::wasm::{plan_json, vehicle_limits, Engine};

const FIGURE9: &str = include_str!("../data/figure9.json");

#[test]
fn plan_json_is_the_cli_json() {
    let want = turnpath::plan::plan(&Scene::from_json(FIGURE9).unwrap()).to_json();
    assert_eq!(plan_json(FIGURE9).ok().unwrap(), want);
    assert!(plan_json("{}").is_err());
}

#[test]
fn engine_figure9() {
    let mut e = Engine::new();
    e.set_scene(FIGURE9).ok().unwrap();
    e.plan().ok().unwrap();
    assert!(e.reachable());
    assert!((e.length() - 37.4346).abs() < 5e-5);
    assert_eq!(e.path_nodes(), vec![0, 6, 12, 11, 13]);
    assert_eq!(
        e.path_points(),
        vec![0.0, 0.0, 10.0, 5.0, 22.0, 15.0, 23.0, 16.0, 25.0, 25.0]
    );
    assert_eq!(e.nodes().len(), 28);
    assert_eq!(e.obstacle_offsets(), vec![0, 6, 12]);
    assert_eq!(e.inflated_offsets(), vec![0, 6, 12]);
    assert_eq!(e.visible_edges().len() % 2, 0);
    assert!(e.visible_from(6).contains(&12));
    let labels = e.labels_json();
    assert!(labels.contains(r#"{"node":6,"source":7,"#), "{labels}");
    assert!(e.search_trace_json().contains(r#""event":"reverse""#));
    let owners = e.node_obstacles();
    assert_eq!(owners.len(), 28);
    assert_eq!(
        (&owners[..4], &owners[24..]),
        (&[-1, -1, 0, 0][..], &[1, 5, -1, -1][..])
    );
    assert_eq!(e.plan_timings().len(), 4);
    // The paper's test disagrees with the exact one on D13–D14.
    let d = e.disagreements();
    assert!(d.chunks(2).any(|p| p == [12, 13]));
    assert!(e
        .explain_segment_json(12, 13)
        .contains(r#""exact":{"obstacle":1"#));
    assert!(!e.forbidden_edges(300).is_empty());
    assert!(e.forbidden_edges(5).is_empty());
}

#[test]
fn set_geometry_validates_and_keeps_the_scene() {
    let mut e = Engine::new();
    e.set_scene(FIGURE9).ok().unwrap();
    let before = e.scene_json();
    assert!(e
        .set_geometry(
            &[0.0, 0.0, 10.0, 0.0],
            &[4.0, -1.0, 6.0, -1.0, f64::NAN, 1.0],
            &[0, 3]
        )
        .is_err());
    assert!(e
        .set_geometry(&[0.0, 0.0, 10.0, 0.0], &[4.0, -1.0, 6.0, -1.0], &[0, 2])
        .is_err());
    assert_eq!(e.scene_json(), before);
    e.set_geometry(
        &[0.0, 0.0, 10.0, 0.0],
        &[4.0, -1.0, 6.0, -1.0, 6.0, 1.0, 4.0, 1.0],
        &[0, 4],
    )
    .ok()
    .unwrap();
    e.plan().ok().unwrap();
    assert!((e.length() - (2.0 * 17f64.sqrt() + 2.0)).abs() < 1e-12);
    // Settings survive a geometry update.
    assert!(e.scene_json().contains(r#""search":"modified""#));
}

#[test]
fn set_geometry_checks_the_moved_obstacle_and_puts_it_back_on_an_error() {
    // Two obstacles, one dragged (the drag frame's narrow check): a bad frame leaves the
    // stored scene as it was, its error naming the moved obstacle's field; a good one
    // moves it, the other kept.
    let mut e = Engine::new();
    let ends = [0.0, 0.0, 40.0, 0.0];
    let a = [10.0, -2.0, 14.0, -2.0, 14.0, 2.0, 10.0, 2.0];
    let b = [20.0, -2.0, 24.0, -2.0, 24.0, 2.0, 20.0, 2.0];
    let both = |a: &[f64], b: &[f64]| [a, b].concat();
    e.set_geometry(&ends, &both(&a, &b), &[0, 4, 8])
        .ok()
        .unwrap();
    let before = e.scene_json();
    let mut bad = b;
    bad[3] = 2.0e9;
    let err = e
        .set_geometry(&ends, &both(&a, &bad), &[0, 4, 8])
        .err()
        .unwrap();
    let err = wasm_bindgen::JsValue::from(err);
    let field = js_sys::Reflect::get(&err, &"field".into()).expect("field");
    assert_eq!(field.as_string().as_deref(), Some("obstacles[1][1][1]"));
    assert_eq!(e.scene_json(), before);
    let mut moved = b;
    moved[0] = 19.0;
    e.set_geometry(&[1.0, 0.0, 40.0, 0.0], &both(&a, &moved), &[0, 4, 8])
        .ok()
        .unwrap();
    e.plan().ok().unwrap();
    let s = Scene::from_json(&e.scene_json()).unwrap();
    assert_eq!(s.obstacles[1].exterior[0], pt(19.0, -2.0));
    assert_eq!(s.obstacles[0].exterior[0], pt(10.0, -2.0));
    assert_eq!(s.start, pt(1.0, 0.0));
}

#[test]
fn set_ends_moves_only_the_ends() {
    let mut e = Engine::new();
    assert!(e.set_ends(&[0.0, 0.0, 1.0, 1.0]).is_err(), "no scene yet");
    e.set_scene(FIGURE9).ok().unwrap();
    e.plan().ok().unwrap();
    let before = e.scene_json();
    assert!(e.set_ends(&[0.0, 0.0, f64::NAN, 1.0]).is_err());
    assert!(e.set_ends(&[0.0, 0.0, 1e300, 1.0]).is_err());
    assert!(e.set_ends(&[0.0, 0.0]).is_err());
    assert_eq!(e.scene_json(), before);
    e.set_ends(&[0.0, 0.0, 24.0, 25.0]).ok().unwrap();
    e.plan().ok().unwrap();
    let mut moved = Scene::from_json(FIGURE9).unwrap();
    moved.goal = turnpath::geom::pt(24.0, 25.0);
    let want = turnpath::plan::plan(&moved);
    assert!((e.length() - want.length).abs() <= 1e-12 * want.length);
}

#[test]
fn vehicle_limits_formula_7_and_10() {
    let v = vehicle_limits(1.5, 0.75, 25.0, 2.0, 1.0, 90.0);
    assert!((v[0] - 2.46676).abs() < 1e-4);
    let s = (45f64).to_radians().sin();
    assert!((v[1] - (v[0] * (1.0 - s) + (5f64).sqrt() / 2.0 * s)).abs() < 1e-12);
    assert!(vehicle_limits(1.5, 10.0, 25.0, 2.0, 1.0, 90.0)[0].is_nan());
}

#[test]
fn engine_drag_reuses_the_graph_and_plans_the_same() {
    // Move Figure 9's second obstacle step by step, as a drag does: the Engine keeps the
    // graph of the rest, and every plan equals a fresh one.
    let mut scene = Scene::from_json(FIGURE9).unwrap();
    let mut e = Engine::new();
    let mut builds = Vec::new();
    for step in 0..4 {
        for p in scene.obstacles[1].exterior.iter_mut() {
            p.x += 0.5 * step as f64;
        }
        e.set_scene(&scene.to_json()).ok().unwrap();
        e.plan().ok().unwrap();
        builds.push(e.visibility_build());
        let fresh = turnpath::plan::plan(&scene);
        assert_eq!(e.length(), fresh.length, "step {step}");
        assert_eq!(
            e.visible_edges().len(),
            2 * fresh.visible.len(),
            "step {step}"
        );
    }
    assert_eq!(builds, ["full", "new base", "reused", "reused"]);
}

#[test]
fn reshaped_obstacles_marks_the_hull_not_the_square() {
    // A square (kept as drawn) and an L (replaced by its hull with convexify).
    let mut e = Engine::new();
    e.set_scene(
        r#"{"start":[-10,-10],"goal":[100,40],"obstacles":[[[0,0],[10,0],[10,10],[0,10]],
        [[50,0],[70,0],[70,5],[55,5],[55,20],[50,20]]]}"#,
    )
    .ok()
    .unwrap();
    e.plan().ok().unwrap();
    assert_eq!(e.reshaped_obstacles(), vec![0, 1]);
    assert_eq!(e.obstacle_offsets().len(), 3);
}

#[test]
fn moved_ends_after_a_moved_obstacle_plan_the_moved_obstacle() {
    // set_ends alone lets the next plan keep the obstacles without comparing them; a
    // set_geometry before it must not: the wall moved onto the straight line.
    let mut e = Engine::new();
    e.set_scene(
        r#"{"start":[0,0],"goal":[100,0],"obstacles":[[[40,10],[60,10],[60,30],[40,30]]]}"#,
    )
    .ok()
    .unwrap();
    e.plan().ok().unwrap();
    assert_eq!(e.length(), 100.0);
    e.set_ends(&[0.0, 0.0, 100.0, 1.0]).ok().unwrap();
    e.plan().ok().unwrap();
    let straight = (100.0f64 * 100.0 + 1.0).sqrt();
    assert!((e.length() - straight).abs() < 1e-9);
    let wall = [40.0, -10.0, 60.0, -10.0, 60.0, 30.0, 40.0, 30.0];
    e.set_geometry(&[0.0, 0.0, 100.0, 1.0], &wall, &[0, 4])
        .ok()
        .unwrap();
    e.set_ends(&[0.0, 0.0, 100.0, 0.0]).ok().unwrap();
    e.plan().ok().unwrap();
    let want = turnpath::plan::plan(
        &Scene::from_json(
            r#"{"start":[0,0],"goal":[100,0],"obstacles":[[[40,-10],[60,-10],[60,30],[40,30]]]}"#,
        )
        .unwrap(),
    );
    assert!(
        (e.length() - want.length).abs() < 1e-9 && e.length() > 100.0,
        "{} vs {}",
        e.length(),
        want.length
    );
}

#[test]
fn an_opened_map_is_the_stored_scene_and_plans_without_set_scene() {
    // A 12 × 8 room (2 px a cell) with a wall and a gap: opened, then planned at once.
    let mut rows = vec!["@".repeat(12)];
    for y in 1..7 {
        let row: String = (0..12)
            .map(|x| {
                if x == 0 || x == 11 || (x == 6 && y > 2) {
                    '@'
                } else {
                    '.'
                }
            })
            .collect();
        rows.push(row);
    }
    rows.push("@".repeat(12));
    let text = format!(
        "type octile\nheight 8\nwidth 12\nmap\n{}\n",
        rows.join("\n")
    );
    let mut e = Engine::new();
    let json = e
        .open_movingai(&text, 0, r#"{"simplify":1}"#, &[])
        .ok()
        .unwrap();
    // The engine holds what it returned, as set_scene would have read it.
    assert_eq!(e.scene_json(), Scene::from_json(&json).unwrap().to_json());
    e.plan().ok().unwrap();
    let want = turnpath::plan::plan(&Scene::from_json(&json).unwrap());
    assert!(e.reachable() && want.reachable);
    assert!(
        (e.length() - want.length).abs() < 1e-9,
        "{} vs {}",
        e.length(),
        want.length
    );
    // A broken file keeps it.
    assert!(e
        .open_movingai("type octile\nheight x\n", 0, "{}", &[])
        .is_err());
    assert_eq!(e.scene_json(), Scene::from_json(&json).unwrap().to_json());
    // Ends given (a share link's, a problem's) are the scene's, nothing else changes; a bad
    // ends array is refused naming its field and the map opened before stays.
    let given = e
        .open_movingai(&text, 0, r#"{"simplify":1}"#, &[3.0, 4.5, 20.0, 11.0])
        .ok()
        .unwrap();
    let mut want = Scene::from_json(&json).unwrap();
    (want.start, want.goal) = (pt(3.0, 4.5), pt(20.0, 11.0));
    assert_eq!(Scene::from_json(&given).unwrap().to_json(), want.to_json());
    for (bad, field) in [
        (vec![1.0, 2.0, 3.0], "start_goal"),
        (vec![1.0, f64::NAN, 3.0, 4.0], "start[1]"),
        (vec![1.0, 2.0, 24.5, 4.0], "goal"),
        (vec![1.0, -2.0, 3.0, 4.0], "start"),
    ] {
        let err = wasm_bindgen::JsValue::from(e.open_movingai(&text, 0, "{}", &bad).err().unwrap());
        let named = js_sys::Reflect::get(&err, &"field".into()).unwrap();
        assert_eq!(named.as_string().as_deref(), Some(field), "{bad:?}");
        assert_eq!(e.scene_json(), want.to_json(), "{bad:?}");
    }
}

/// An opened map's first plan skips the tangle check (its exact crack rings never cross
/// themselves): on a blocked region whose outer ring touches itself at a corner (a free
/// pocket that meets the rest of the floor only there), from inside the pocket, it
/// answers as the same scene read from its JSON, every check run, and as natively.
#[test]
fn an_opened_map_whose_ring_touches_itself_plans_as_its_checked_scene() {
    // Cells (x, y): the blocked C round the pocket (2, 2), closed but for the corner
    // where (3, 2) and (2, 3) meet, at which the free (3, 3) touches the pocket.
    let blocked = [(1, 1), (2, 1), (3, 1), (1, 2), (3, 2), (1, 3), (2, 3)];
    let rows: Vec<String> = (0..10)
        .map(|y| {
            (0..10)
                .map(|x| if blocked.contains(&(x, y)) { '@' } else { '.' })
                .collect()
        })
        .collect();
    let text = format!(
        "type octile\nheight 10\nwidth 10\nmap\n{}\n",
        rows.join("\n")
    );
    let ends = [5.0, 5.0, 17.0, 3.0];
    let mut opened = Engine::new();
    opened.set_full_graph(false);
    let json = opened
        .open_movingai(&text, 2, r#"{"simplify":0}"#, &ends)
        .ok()
        .unwrap();
    opened.plan().ok().unwrap();
    let mut checked = Engine::new();
    checked.set_full_graph(false);
    checked.set_scene(&json).ok().unwrap();
    checked.plan().ok().unwrap();
    let native = turnpath::plan::plan(&Scene::from_json(&json).unwrap());
    assert_eq!(opened.reason(), checked.reason());
    assert_eq!(opened.reachable(), checked.reachable());
    assert_eq!(opened.reachable(), native.reachable);
    // (Through the corner or not, the three agree; a length where there is a path.)
    let lengths = if native.reachable {
        vec![checked.length(), native.length]
    } else {
        Vec::new()
    };
    for l in lengths {
        assert!(
            (opened.length() - l).abs() <= 1e-9 * l.max(1.0),
            "{} vs {l}",
            opened.length()
        );
    }
}

/// A 40 × 30-cell Moving AI map (2 px a cell): a wall across the middle with a gap at
/// its foot, and a block (cells 8–11 × 10–13) beside the way round it.
fn wall_and_block_map() -> String {
    let mut rows = Vec::new();
    for y in 0..30 {
        let row: String = (0..40)
            .map(|x| {
                let wall = x == 20 && y < 24;
                let block = (8..12).contains(&x) && (10..14).contains(&y);
                if wall || block {
                    '@'
                } else {
                    '.'
                }
            })
            .collect();
        rows.push(row);
    }
    format!(
        "type octile\nheight 30\nwidth 40\nmap\n{}\n",
        rows.join("\n")
    )
}

#[test]
fn a_map_plans_over_its_mesh_and_a_drawn_scene_over_the_query_graph() {
    let text = wall_and_block_map();
    let mut e = Engine::new();
    e.set_full_graph(false);
    let json = e
        .open_movingai(&text, 2, r#"{"simplify":0}"#, &[])
        .ok()
        .unwrap();
    e.set_scene(&json).ok().unwrap();
    let mut scene = Scene::from_json(&json).unwrap();
    assert!(scene.is_map());
    // The query graph's length, natively, for ends (sx, sy, gx, gy).
    let query = |scene: &mut Scene, [sx, sy, gx, gy]: [f64; 4]| {
        (scene.start, scene.goal) = (pt(sx, sy), pt(gx, gy));
        let options = PlanOptions {
            graph: GraphMode::Query,
            ..Default::default()
        };
        turnpath::plan::plan_with(scene, &options)
    };
    let mut builds = Vec::new();
    // The way round the wall, then the goal dragged, as a drag of an end sends it.
    for ends in [
        [5.0, 5.0, 75.0, 5.0],
        [5.0, 5.0, 74.0, 6.0],
        [5.0, 5.0, 73.0, 7.5],
    ] {
        e.set_ends(&ends).ok().unwrap();
        e.plan().ok().unwrap();
        assert_eq!(e.graph_mode(), "mesh", "{ends:?}");
        builds.push(e.query_build());
        let want = query(&mut scene, ends);
        assert!(want.reachable && e.reachable(), "{ends:?}");
        assert!(
            (e.length() - want.length).abs() <= 1e-9 * want.length,
            "{ends:?}"
        );
        assert_eq!(e.path_points().len(), 2 * want.path.len(), "{ends:?}");
    }
    assert_eq!(builds, ["mesh", "mesh reused", "mesh reused"]);
    // The goal dragged off the map: no path, said by the mesh's plan, the mesh kept.
    e.set_ends(&[5.0, 5.0, 85.0, 7.5]).ok().unwrap();
    e.plan().ok().unwrap();
    assert!(!e.reachable());
    assert_eq!(
        (e.graph_mode(), e.query_build()),
        ("mesh".into(), "mesh reused".into())
    );
    let want = query(&mut scene, [5.0, 5.0, 85.0, 7.5]);
    assert_eq!(e.reason(), want.reason);
    assert!(
        e.reason().unwrap().contains("off the map"),
        "{:?}",
        e.reason()
    );
    // The graph layers ask for the whole visibility graph: the paper's, not the mesh.
    e.set_full_graph(true);
    e.set_ends(&[5.0, 5.0, 75.0, 5.0]).ok().unwrap();
    e.plan().ok().unwrap();
    assert_eq!(e.graph_mode(), "full");
    assert!(e.visible_edges().len() > 2 * e.path_nodes().len());
    // A drawn scene (not a map) plans over the query graph (Figure 9 asks for the paper's
    // search, which needs the whole graph: case 2a does not).
    let case2a = include_str!("../data/case2a.json");
    let mut drawn = Engine::new();
    drawn.set_full_graph(false);
    drawn.set_scene(case2a).ok().unwrap();
    drawn.plan().ok().unwrap();
    assert_eq!(drawn.graph_mode(), "query");
    let want = turnpath::plan::plan(&Scene::from_json(case2a).unwrap());
    assert_eq!(drawn.length(), want.length);
}

#[test]
fn a_map_on_its_mesh_at_margin_0_reads_its_own_rings_not_the_obstacle_stage() {
    // A 30 × 20-cell Moving AI map (2 px a cell): a block, and a walled room (a wall
    // round free floor: an obstacle with a hole).
    let rows: Vec<String> = (0..20)
        .map(|y| {
            (0..30)
                .map(|x| {
                    let block = (4..8).contains(&x) && (4..8).contains(&y);
                    let room = (14..22).contains(&x) && (4..12).contains(&y);
                    let inside = (15..21).contains(&x) && (5..11).contains(&y);
                    if block || (room && !inside) {
                        '@'
                    } else {
                        '.'
                    }
                })
                .collect()
        })
        .collect();
    let text = format!(
        "type octile\nheight 20\nwidth 30\nmap\n{}\n",
        rows.join("\n")
    );
    let mut e = Engine::new();
    e.set_full_graph(false);
    let json = e
        .open_movingai(&text, 2, r#"{"simplify":0}"#, &[])
        .ok()
        .unwrap();
    let scene = Scene::from_json(&json).unwrap();
    e.plan().ok().unwrap();
    assert_eq!(e.graph_mode(), "mesh");
    assert!(e.reachable());
    // The plan did not need the obstacle stage: the band is the scene's own rings (what
    // the mesh avoided), the merged obstacles are not made for the read.
    let (rings, holes) = turnpath::geom::Holes::flatten(&scene.obstacles);
    assert!(holes.any(), "the room is a hole of its wall");
    let own: Vec<f64> = rings.iter().flatten().flat_map(|p| [p.x, p.y]).collect();
    assert_eq!(e.inflated_points(), own);
    assert_eq!(e.inflated_offsets().len(), rings.len() + 1);
    assert_eq!(e.inflated_hole_of(), holes.of);
    assert!(e.obstacle_points().is_empty());
    assert_eq!(e.obstacle_offsets(), vec![0]);
    assert!(e.reshaped_obstacles().is_empty());
    // With a band the mesh avoids the stage's rings: they are read.
    let mut banded = scene.clone();
    banded.margin = Some(1.5);
    e.set_scene(&banded.to_json()).ok().unwrap();
    e.plan().ok().unwrap();
    assert_eq!(e.graph_mode(), "mesh");
    assert!(!e.obstacle_points().is_empty());
    assert_ne!(e.inflated_points(), own);
}

#[test]
fn an_obstacle_dragged_on_a_map_patches_the_mesh_and_plans_as_a_fresh_planner() {
    let mut e = Engine::new();
    e.set_full_graph(false);
    let json = e
        .open_movingai(&wall_and_block_map(), 2, r#"{"simplify":0}"#, &[])
        .ok()
        .unwrap();
    let mut scene = Scene::from_json(&json).unwrap();
    (scene.start, scene.goal) = (pt(5.0, 5.0), pt(75.0, 5.0));
    e.set_scene(&scene.to_json()).ok().unwrap();
    e.plan().ok().unwrap();
    assert_eq!(
        (e.graph_mode(), e.query_build()),
        ("mesh".into(), "mesh".into())
    );
    // The block (px 16–24 × 20–28) lies across the way from the start to the wall's gap.
    let block = (scene.obstacles.iter())
        .position(|o| o.exterior.iter().all(|p| (16.0..=24.0).contains(&p.x)))
        .expect("the block is an obstacle of its own");
    let mut lengths = Vec::new();
    // Dragged down and right in half-cell steps, through the app's live-edit path
    // (set_geometry with the outer rings, as www/engine.js sends a drag).
    for k in 1..=4 {
        for p in &mut scene.obstacles[block].exterior {
            (p.x, p.y) = (p.x + 1.0, p.y + 0.5 * k as f64);
        }
        let offsets: Vec<u32> = std::iter::once(0)
            .chain(scene.obstacles.iter().scan(0, |n, o| {
                *n += o.exterior.len() as u32;
                Some(*n)
            }))
            .collect();
        let xy: Vec<f64> = (scene.obstacles.iter())
            .flat_map(|o| o.exterior.iter().flat_map(|p| [p.x, p.y]))
            .collect();
        e.set_geometry(&[5.0, 5.0, 75.0, 5.0], &xy, &offsets)
            .ok()
            .unwrap();
        e.plan().ok().unwrap();
        assert_eq!(
            (e.graph_mode(), e.query_build()),
            ("mesh".into(), "mesh patched".into()),
            "frame {k}"
        );
        let fresh = turnpath::plan::plan(&scene);
        assert!(fresh.reachable && e.reachable(), "frame {k}");
        assert!(
            (e.length() - fresh.length).abs() <= 1e-9 * fresh.length,
            "frame {k}: patched {} vs fresh {}",
            e.length(),
            fresh.length
        );
        lengths.push(e.length());
    }
    // The block was in the way: moving it changed the path.
    assert!(lengths.windows(2).any(|w| w[0] != w[1]), "{lengths:?}");
}
