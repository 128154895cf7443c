//! The "too large" stop (issue #16, bounded work): where the rotational sweep cannot take
//! over (walls around rooms), the concave grid build stops at its work cap and the plan
//! says the map is too large instead of giving a path that may not be the shortest. The
//! cap is a plan option (`PlanOptions::max_work`, the engine's constant by default), so a
//! small room map reaches it at a cap of 0: the plan, its JSON (what `plan_json` returns
//! to the app) and the CLI are tested on it.

#[cfg(not(target_arch = "wasm32"))]
#[path = "../common/cli.rs"]
mod common_cli;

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
fn a_simple_polygon_is_swept_past_the_cap_not_stopped() {
    let scene = Scene::from_json(BLOCK).unwrap();
    let want = plan_with(&scene, &full(None));
    let p = plan_with(&scene, &full(Some(0.0)));
    assert!(!p.truncated && p.reachable, "{:?}", p.reason);
    assert!((p.length - want.length).abs() <= 1e-9 * want.length);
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

        // The default cap answers; so does the query graph, whose own budget this map
        // stays within.
        for args in [vec!["plan", &f], vec!["plan", &f, "--max-work", "0"]] {
            let (code, out, err) = run(&args);
            assert_eq!(code, 0, "{err}");
            assert!(out.contains(r#""reachable":true"#), "{out}");
        }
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
