//! The "too large" stop (issue #16, bounded work): where the rotational sweep cannot take
//! over (walls around rooms), the concave grid build stops at its work cap and the plan
//! says the map is too large instead of giving a path that may not be the shortest. The
//! cap is a plan option (`PlanOptions::max_work`, the engine's constant by default), so a
//! small room map reaches it at a cap of 0: the plan, its JSON (what `plan_json` returns
//! to the app) and the CLI are tested on it.

#[cfg(not(target_arch = "wasm32"))]
#[path = "../common/cli.rs"]
mod common_cli;

use crate::grid_maps;

use turnpath::plan::{plan_with, GraphMode, PlanOptions};
use turnpath::scene::Scene;

/// A square wall 20..80 with a room 30..70 inside (a band with a bridge: not a simple
/// polygon, so the concave build cannot hand over to the sweep); start and goal outside.
const ROOM: &str = r#"{"version":2,"start":[0,0],"goal":[100,100],"width":100,"height":100,
  "obstacles":[{"outer":[[20,20],[80,20],[80,80],[20,80]],"holes":[[[30,30],[70,30],[70,70],[30,70]]]}],
  "convexify":false,"margin":0}"#;

/// The same wall without its room: a simple polygon, which the sweep takes.
const BLOCK: &str = r#"{"start":[0,0],"goal":[100,100],"width":100,"height":100,
  "obstacles":[[[20,20],[80,20],[80,80],[20,80]]],"convexify":false,"margin":0}"#;

const TOO_LARGE: &str = "the map is too large to plan exactly";

fn full(max_work: Option<f64>) -> PlanOptions<'static> {
    PlanOptions {
        graph: GraphMode::Full,
        max_work,
        ..Default::default()
    }
}

#[test]
fn past_the_cap_a_room_map_has_no_path_and_says_too_large() {
    let scene = Scene::from_json(ROOM).unwrap();
    // Within the default cap the map plans (around the wall's corners).
    let ok = plan_with(&scene, &full(None));
    assert!(ok.reachable && !ok.truncated, "{:?}", ok.reason);
    let want = 2.0 * (20f64.hypot(80.0)); // (0,0) → (80,20) → (100,100)
    assert!((ok.length - want).abs() < 1e-9, "{}", ok.length);

    let p = plan_with(&scene, &full(Some(0.0)));
    assert!(p.truncated);
    assert!(!p.reachable && p.path.is_empty() && p.length.is_infinite());
    let reason = p.reason.clone().unwrap_or_default();
    assert!(reason.starts_with(TOO_LARGE), "{reason}");
    assert!(!reason.contains('\n'), "one line: {reason}");
    assert!(
        reason.contains(&format!("its {} corners", p.nodes.len() - 2)),
        "{reason}"
    );
    // No diagnosis of a blocking obstacle: nothing is known to block.
    assert!(turnpath::why::diagnose(&scene, &p).is_none());

    // The plan JSON (the CLI's and plan_json's) carries the reason.
    let v: serde_json::Value = serde_json::from_str(&p.to_json()).unwrap();
    assert_eq!(v["reachable"], false);
    assert_eq!(v["reason"].as_str(), Some(reason.as_str()));
    assert_eq!(v["path"], serde_json::json!([]));
}

#[test]
fn the_cap_bounds_the_sweep_of_a_simple_polygon_too() {
    let scene = Scene::from_json(BLOCK).unwrap();
    let want = plan_with(&scene, &full(None));
    assert!(!want.truncated && want.reachable, "{:?}", want.reason);
    // A cap of 0 stops the grid build and the sweep it would hand over to alike.
    let p = plan_with(&scene, &full(Some(0.0)));
    assert!(p.truncated && !p.reachable, "{:?}", p.reason);
    // A cap above what it needs plans as the default does (the sweep's own cap is
    // tested in the visibility stage's unit tests).
    let p = plan_with(&scene, &full(Some(1e6)));
    assert!(!p.truncated && p.reachable, "{:?}", p.reason);
    assert!((p.length - want.length).abs() <= 1e-9 * want.length);
}

/// A generated Moving AI map's scene (as the importer reads `.map` files) with the ends at
/// the centres of its longest problem's cells.
fn map_scene(g: &grid_maps::Grid, rng: &mut grid_maps::Rng) -> Scene {
    let mut scene = g.scene();
    let [sx, sy, gx, gy] = g.long_problems(1, rng)[0];
    let c = grid_maps::cell_centre;
    (scene.start, scene.goal) = (c(sx, sy), c(gx, gy));
    scene
}

#[test]
fn a_noisy_map_past_a_small_cap_is_too_large_in_both_graphs() {
    let mut rng = grid_maps::Rng(28);
    let g = grid_maps::random(64, 30, &mut rng);
    let scene = map_scene(&g, &mut rng);
    let ok = plan_with(&scene, &PlanOptions::default());
    assert!(ok.reachable && !ok.truncated, "{:?}", ok.reason);
    for graph in [GraphMode::Query, GraphMode::Full] {
        let options = PlanOptions {
            graph,
            max_work: Some(1000.0),
            ..Default::default()
        };
        let p = plan_with(&scene, &options);
        assert!(
            p.truncated && !p.reachable && p.path.is_empty(),
            "{graph:?}"
        );
        let reason = p.reason.unwrap_or_default();
        assert!(reason.starts_with(TOO_LARGE), "{graph:?}: {reason}");
    }
    // The map's default, the mesh: its cap counts the interval search's expanded nodes;
    // at what it needs it plans, one below it stops the same way.
    assert_eq!(ok.graph, GraphMode::Mesh);
    assert!(ok.expanded > 1, "{}", ok.expanded);
    let capped = |max_work| {
        plan_with(
            &scene,
            &PlanOptions {
                max_work: Some(max_work),
                ..Default::default()
            },
        )
    };
    let p = capped(ok.expanded as f64);
    assert!(p.reachable && (p.length - ok.length).abs() <= 1e-9 * ok.length);
    let p = capped((ok.expanded - 1) as f64);
    assert!(p.truncated && !p.reachable && p.path.is_empty());
    let reason = p.reason.unwrap_or_default();
    assert!(reason.starts_with(TOO_LARGE), "mesh: {reason}");
    assert!(
        reason.contains(&format!("its {} corners", ok_corners(&scene))),
        "{reason}"
    );
}

/// The banded obstacles' vertices of `scene`'s plan (what the too-large reason counts).
fn ok_corners(scene: &Scene) -> usize {
    let p = plan_with(scene, &full(None));
    p.nodes.len() - 2
}

#[test]
fn the_default_cap_plans_maps_of_the_ten_shared_kinds() {
    // The kinds of benches/big_maps.rs's generated maps (a city, a maze, 10 % random,
    // rooms with doors), smaller: the default cap must not refuse them.
    let mut rng = grid_maps::Rng(20251224);
    let n = 128;
    let grids = [
        grid_maps::city(n, &mut rng),
        grid_maps::maze(n, 6, &mut rng),
        grid_maps::random(n, 10, &mut rng),
        grid_maps::rooms(n, 31, &mut rng),
    ];
    for (i, g) in grids.iter().enumerate() {
        let scene = map_scene(g, &mut rng);
        let p = plan_with(&scene, &PlanOptions::default());
        assert!(p.reachable && !p.truncated, "map {i}: {:?}", p.reason);
        assert_eq!(p.graph, GraphMode::Mesh, "map {i}: a map's default");
    }
}

#[test]
fn an_outline_crossing_itself_too_often_is_refused_as_too_tangled() {
    use turnpath::geom::pt;
    use turnpath::stages::nonzero::MAX_SELF_CROSSINGS;
    // A zigzag across a thin bar, crossing it twice per tooth.
    let k = MAX_SELF_CROSSINGS / 2 + 2;
    let mut ring = vec![pt(0.0, 10.0)];
    for i in 0..k {
        let x = 2.0 * i as f64 + 1.0;
        ring.push(pt(x, 5.0));
        ring.push(pt(x + 1.0, 15.0));
    }
    ring.extend([
        pt(2.0 * k as f64 + 1.0, 10.0),
        pt(2.0 * k as f64 + 1.0, 11.0),
        pt(0.0, 11.0),
    ]);
    let mut scene = Scene::new(pt(-5.0, 0.0), pt(-5.0, 20.0), vec![ring.clone()]);
    scene.convexify = false;
    scene.margin = Some(0.0);
    scene.validate().unwrap();
    for graph in [GraphMode::Query, GraphMode::Full] {
        let p = plan_with(
            &scene,
            &PlanOptions {
                graph,
                ..Default::default()
            },
        );
        assert!(!p.reachable && p.truncated, "{graph:?}");
        let reason = p.reason.unwrap_or_default();
        assert!(
            reason.starts_with("obstacles[0] crosses itself more than 1000 times"),
            "{reason}"
        );
    }
    // With a tenth of the teeth it plans (around the bar and the teeth).
    ring.drain(2 * (k / 10)..2 * k + 1);
    let mut few = Scene::new(pt(-5.0, 0.0), pt(-5.0, 20.0), vec![ring]);
    few.convexify = false;
    few.margin = Some(0.0);
    let p = plan_with(&few, &PlanOptions::default());
    assert!(p.reachable && !p.truncated, "{:?}", p.reason);
}

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use super::*;

    use super::common_cli::run;

    fn room_file() -> (std::path::PathBuf, String) {
        let d = std::env::temp_dir().join(format!("turnpath-too-large-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let f = d.join("room.json");
        std::fs::write(&f, ROOM).unwrap();
        let s = f.to_string_lossy().into_owned();
        (d, s)
    }

    #[test]
    fn the_cli_exits_1_with_one_line_and_no_json() {
        let (d, f) = room_file();
        let svg = d.join("room.svg").to_string_lossy().into_owned();
        let (code, out, err) = run(&["plan", &f, "--max-work", "0", "--svg", &svg]);
        assert_eq!(code, 1, "{err}");
        assert!(out.is_empty(), "{out}");
        assert!(err.starts_with(&format!("turnpath: {TOO_LARGE}")), "{err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        // The message names the flag that raises the cap (issue 28 item 6).
        assert!(
            err.trim_end().ends_with("or raise --max-work (now 0)"),
            "{err}"
        );

        // The default cap answers, and so does the query graph; at a cap of 0 it stops too.
        for args in [vec!["plan", &f], vec!["plan", &f, "--svg", &svg]] {
            let (code, out, err) = run(&args);
            assert_eq!(code, 0, "{err}");
            assert!(out.contains(r#""reachable":true"#), "{out}");
        }
        let (code, out, err) = run(&["plan", &f, "--max-work", "0"]);
        assert_eq!(code, 1, "{err}");
        assert!(out.is_empty() && err.contains("--max-work"), "{err}");
    }

    #[test]
    fn a_map_over_the_old_size_limit_is_too_large_not_bad_input() {
        // A 700 × 700 noisy map: more corners than the scene reader's old limit (200,000
        // vertices, a scene-field error, exit 2). The reader takes it; past the planner's
        // cap it is too large to plan (exit 1, naming --max-work).
        let d = std::env::temp_dir().join(format!("turnpath-big-map-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let mut rng = grid_maps::Rng(700);
        let g = grid_maps::random(700, 35, &mut rng);
        let map = d.join("noisy.map");
        std::fs::write(&map, g.map_text()).unwrap();
        let (code, text, err) = run(&["scene", &map.to_string_lossy()]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let rings = |o: &serde_json::Value| match o {
            serde_json::Value::Array(r) => r.len(),
            o => {
                let holes = o["holes"].as_array().map_or(0, |h| {
                    h.iter().map(|r| r.as_array().map_or(0, Vec::len)).sum()
                });
                o["outer"].as_array().map_or(0, Vec::len) + holes
            }
        };
        let vertices: usize = v["obstacles"].as_array().unwrap().iter().map(rings).sum();
        assert!(
            vertices > 200_000,
            "a map this noisy has many corners: {vertices}"
        );
        let scene = d.join("noisy.json");
        std::fs::write(&scene, &text).unwrap();
        let scene = scene.to_string_lossy();
        // A map's default is the mesh, whose cap counts the search's expanded nodes: a
        // million is plenty; none at all is too few.
        let (_, _, err) = run(&["plan", &scene, "--max-work", "1000000"]);
        assert!(!err.contains(TOO_LARGE), "{err}");
        let (code, out, err) = run(&["plan", &scene, "--max-work", "0"]);
        assert_eq!(code, 1, "{err}");
        assert!(out.is_empty(), "{out}");
        assert!(err.starts_with(&format!("turnpath: {TOO_LARGE}")), "{err}");
        assert!(err.contains("--max-work"), "{err}");
        std::fs::remove_dir_all(&d).ok();
    }

    #[test]
    fn a_bad_max_work_is_named() {
        let (_, f) = room_file();
        for bad in ["-1", "NaN", "inf", "x"] {
            let (code, out, err) = run(&["plan", &f, "--max-work", bad]);
            assert_eq!(code, 2, "{bad}: {err}");
            assert!(out.is_empty());
            assert!(err.contains("--max-work"), "{bad}: {err}");
            assert_eq!(err.trim_end().lines().count(), 1, "{bad}: {err}");
        }
    }
}
