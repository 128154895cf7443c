//! The sample values each generated type is the union of: what the engine writes for
//! scenes, plans, detections, pictures, links and defaults, made here with the library's
//! own functions (the wasm entry points are thin wrappers of them: src/wasm*.rs).

use super::{Export, Rules};
use serde_json::Value;
use turnpath::detect::{DetectOptions, Detector};
use turnpath::scene::link::{decode_link, encode_link, ViewSettings};
use turnpath::scene::Scene;

fn json(text: &str) -> Value {
    serde_json::from_str(text).expect("the engine writes JSON")
}

/// Scenes that between them set every field the scene JSON has (v1, v2 with holes and a
/// bounded map, v3 maps with a vehicle, frame and units) and every visibility and search.
const SCENES: [&str; 8] = [
    include_str!("../data/figure9.json"),
    r#"{"start":[1,1],"goal":[9,9],"obstacles":[]}"#,
    r#"{"version":2,"width":40,"height":30,"bounded":true,"start":[2,2],"goal":[38,28],
        "obstacles":[{"outer":[[10,10],[30,10],[30,20],[10,20]],"holes":[[[12,12],[12,18],[28,18],[28,12]]]},
                     [[32,2],[36,2],[34,6]]],
        "visibility":"paper","search":"modified","convexify":true,"margin":1.5}"#,
    r#"{"version":3,"width":30,"height":30,"map":true,"px_per_unit":20,"units":"m","y_up":true,
        "start":[5.2,4.6],"goal":[20,20],"obstacles":[[[0,0],[10,0],[0,10]]],
        "scale_m_per_px":0.05,"smooth":true,"search":"dijkstra","visibility":"exact",
        "vehicle":{"wheelbase_m":0.3,"tread_m":0.2,"max_steer_deg":30,"length_m":0.4,
                   "width_m":0.3,"turn_angle_deg":90},
        "frame":{"origin":[-1,-2,0.5],"resolution":0.05,"height_px":30},"known":[2,3,28,29]}"#,
    r#"{"version":3,"width":30,"height":30,"map":true,"start":[20,20],"goal":[5.2,4.6],
        "obstacles":[[[0,0],[10,0],[0,10]]]}"#,
    r#"{"width":200,"height":150,"start":[10,10],"goal":[190,140],"smooth":true,"scale_m_per_px":0.05,
        "obstacles":[[[80,40],[120,40],[120,110],[80,110]]],
        "vehicle":{"wheelbase_m":0.3,"tread_m":0.2,"max_steer_deg":30,"length_m":0.4,
                   "width_m":0.3,"turn_angle_deg":90}}"#,
    include_str!("../data/case2a.json"),
    include_str!("../data/case2b.json"),
];

/// Scenes whose plans have no path, one for each kind of diagnosis: the goal in a wall,
/// the start off a bounded map, a closed door (the band shuts a 2 px gap) and a closed room.
const NO_PATH: [&str; 4] = [
    r#"{"start":[30,30],"goal":[5,5],"obstacles":[[[2,2],[8,2],[8,8],[2,8]]]}"#,
    r#"{"version":2,"bounded":true,"width":40,"height":40,"start":[-5,5],"goal":[30,30],"obstacles":[]}"#,
    r#"{"version":2,"bounded":true,"width":40,"height":40,"margin":2,"start":[5,20],"goal":[35,20],
        "obstacles":[[[19,0],[21,0],[21,19],[19,19]],[[19,21],[21,21],[21,40],[19,40]]]}"#,
    r#"{"version":2,"width":40,"height":40,"start":[20,20],"goal":[2,2],
        "obstacles":[{"outer":[[10,10],[30,10],[30,30],[10,30]],"holes":[[[12,12],[12,28],[28,28],[28,12]]]}]}"#,
];

fn scenes() -> Vec<Scene> {
    SCENES
        .iter()
        .map(|t| Scene::from_json(t).expect("sample scene"))
        .collect()
}

/// A key is optional in a scene when the reader accepts some sample without it.
fn optional_scene_keys(rules: &mut Rules, samples: &[Value]) {
    for s in samples {
        for key in s.as_object().expect("scene").keys() {
            let mut less = s.clone();
            less.as_object_mut().expect("scene").remove(key);
            if Scene::from_json(&less.to_string()).is_ok() {
                rules.optional.insert(format!("Scene.{key}"));
            }
        }
    }
}

fn plans() -> Vec<Value> {
    let mut out: Vec<Value> = scenes()
        .iter()
        .map(|s| json(&turnpath::why::plan_json(s, &turnpath::plan::plan(s), None)))
        .collect();
    let mut kinds = std::collections::BTreeSet::new();
    for t in NO_PATH {
        let s = Scene::from_json(t).expect("scene");
        let p = json(&turnpath::why::plan_json(
            &s,
            &turnpath::plan::plan(&s),
            None,
        ));
        assert_eq!(p["reachable"], false, "{t}: {p}");
        kinds.insert(p["why"]["kind"].as_str().expect("why.kind").to_string());
        out.push(p);
    }
    assert_eq!(kinds.len(), NO_PATH.len(), "one of each kind: {kinds:?}");
    assert!(
        out.iter().any(|p| p.get("nudged").is_some()),
        "the map sample's start is nudged"
    );
    assert!(
        out.iter().any(|p| p.get("smooth").is_some()),
        "the vehicle sample is smoothed"
    );
    out
}

/// A grid of n × n 5-px squares 20 px apart (4n² corners), the ends at its far corners.
fn squares(n: usize) -> Scene {
    let squares: Vec<String> = (0..n * n)
        .map(|i| {
            let (x, y) = (10 + 20 * (i % n), 10 + 20 * (i / n));
            let (x1, y1) = (x + 5, y + 5);
            format!("[[{x},{y}],[{x1},{y}],[{x1},{y1}],[{x},{y1}]]")
        })
        .collect();
    let side = 20 * n + 20;
    let grid = format!(
        r#"{{"width":{side},"height":{side},"start":[2,2],"goal":[{g},{g}],"obstacles":[{}]}}"#,
        squares.join(","),
        g = side - 2
    );
    Scene::from_json(&grid).expect("grid scene")
}

/// What the planning worker posts for the Learn panel's "Paper vs exact"
/// (`Engine.comparison_json`): every sample scene, one without a path, and one over the
/// paper's node limit (no paper plan, a note instead).
fn comparisons() -> Vec<Value> {
    use turnpath::teach::compare::{Comparison, PAPER_MAX_NODES};
    let mut out: Vec<Value> = scenes()
        .iter()
        .map(|s| json(&Comparison::of(s, PAPER_MAX_NODES).to_json()))
        .collect();
    let no_path = Scene::from_json(NO_PATH[0]).expect("scene");
    out.push(json(&Comparison::of(&no_path, PAPER_MAX_NODES).to_json()));
    out.push(json(&Comparison::of(&scenes()[0], 0).to_json()));
    // Over the disagreements' 300 nodes: 81 squares (324 corners), the paper's test left out.
    let grid = squares(9);
    out.push(json(&Comparison::of(&grid, 0).to_json()));
    assert!(
        out.iter().any(|c| c["cut"].is_object()),
        "a sample's paper path cuts through an obstacle"
    );
    assert!(out
        .iter()
        .any(|c| c["disagreements"].as_array().is_some_and(|d| !d.is_empty())));
    out
}

/// What the planning worker posts for the Learn panel's lesson (`teach::lesson`, the
/// worker's 'teach' message): the plan views (both searches, one without a path, one over
/// the lesson's node limit: no graph, no trace), every segment's explanation and every
/// node's sight on Figure 9 and the vertical square, and the big lesson's sights.
fn lessons() -> (Vec<Value>, Vec<Value>, Vec<Value>) {
    use turnpath::stages::path::SearchMethod;
    use turnpath::teach::lesson::{to_json, Lesson, LESSON_MAX_NODES};
    let (mut views, mut explanations, mut sights) = (Vec::new(), Vec::new(), Vec::new());
    let figure9 = Scene::from_json(SCENES[0]).expect("figure 9");
    let vertical = Scene::from_json(
        r#"{"width":200,"height":200,"start":[100,10],"goal":[100,190],"margin":0,
            "obstacles":[[[80,80],[120,80],[120,120],[80,120]]]}"#,
    )
    .expect("scene");
    let no_path = Scene::from_json(NO_PATH[0]).expect("scene");
    let cases = [
        (&figure9, Some(SearchMethod::Modified), LESSON_MAX_NODES),
        (&figure9, Some(SearchMethod::Dijkstra), LESSON_MAX_NODES),
        (&vertical, None, LESSON_MAX_NODES),
        (&no_path, None, LESSON_MAX_NODES),
        (&figure9, None, 3),
    ];
    // Over the forbidden list's 400 nodes (100 squares, the query graph): `forbidden` null.
    let grid = squares(10);
    let mut big = Lesson::of(&grid, None, 0);
    let view = json(&to_json(&big.view()));
    assert!(view["forbidden"].is_null() && view["trace"].is_null());
    views.push(view);
    sights.push(json(&to_json(&big.sight(0))));
    for (scene, search, max) in cases {
        let mut l = Lesson::of(scene, search, max);
        views.push(json(&to_json(&l.view())));
        let k = l.plan().nodes.len();
        for a in 0..k {
            sights.push(json(&to_json(&l.sight(a))));
            for b in a + 1..k {
                explanations.push(json(&to_json(&l.explain(a, b))));
            }
        }
    }
    (views, explanations, sights)
}

/// The map picture (tests/wasm_api.rs's rooms) and the paper's Table 1 photo.
fn pictures() -> (Vec<Value>, Vec<Value>) {
    let (mut detections, mut pictures) = (Vec::new(), Vec::new());
    for (rgba, w, h) in [super::super::rooms_rgba(), super::super::table1_rgba()] {
        let opts = DetectOptions::default();
        let mut detector = Detector::new();
        let found = detector.detect(&rgba, w, h, &opts).expect("detect");
        detections.push(json(&found.to_json()));
        let scene = turnpath::scene::picture::detected_scene(&found, &detector, &opts);
        pictures.push(json(&scene.to_json()));
    }
    (detections, pictures)
}

/// What `decode_link` returns (src/wasm_convert.rs's `link_json`: the scene and the UI).
fn shared_maps() -> Vec<Value> {
    let uis = [
        "{}",
        r#"{"detect":{"threshold":120,"obstacles":"light","tb":9},"fromImage":true}"#,
    ];
    scenes()
        .iter()
        .zip(uis.iter().cycle())
        .map(|(scene, ui)| {
            let view = ViewSettings::from_json(ui).expect("ui");
            let (scene, view) = decode_link(&encode_link(scene, &view)).expect("link");
            serde_json::json!({"scene": json(&scene.to_json()), "ui": json(&view.to_json())})
        })
        .collect()
}

pub(super) fn all() -> (Vec<Export>, Rules) {
    let mut rules = Rules::default();
    let scene_samples: Vec<Value> = scenes().iter().map(|s| json(&s.to_json())).collect();
    optional_scene_keys(&mut rules, &scene_samples);
    // The reader takes the size from the content; the page's scenes always carry it.
    rules.required.insert("Scene.width".into());
    rules.required.insert("Scene.height".into());
    // Strings whose every value a sample holds (the plans assert all four kinds).
    for closed in [
        "Scene.visibility",
        "Scene.search",
        "Plan.why.kind",
        "Plan.why.end",
        "Detection.kind",
        "PictureScene.kind",
        "SharedMap.ui.detect.obstacles",
        "SharedMap.ui.detect.threshold",
        // The engine's defaults, one value each: what the panel starts from.
        "DetectLimits.obstacles.default",
        "DetectLimits.threshold.default",
    ] {
        rules.closed.insert(closed.into());
    }
    let (detections, pictures) = pictures();
    let (lesson_views, explanations, sights) = lessons();
    let links = shared_maps();
    // The scenes inside are Scenes: their samples join the Scene type's.
    let mut scene_samples = scene_samples;
    for outer in pictures.iter().chain(&links) {
        scene_samples.push(outer["scene"].clone());
    }
    for at in ["PictureScene.scene", "SharedMap.scene"] {
        rules.refs.insert(at.into(), "Scene".into());
    }
    let exports = vec![
        Export {
            name: "Scene",
            doc: "A scene as `Scene::to_json` writes it and `Scene::from_json` reads it (optional: what the reader does without).",
            samples: scene_samples,
        },
        Export {
            name: "Plan",
            doc: "The plan JSON (`Plan::to_json`, the CLI's and `plan_json`'s): `why` when there is no path, `nudged` when a map's wall covered an end.",
            samples: plans(),
        },
        Export {
            name: "Detection",
            doc: "The detection JSON (`Detection::to_json`, the CLI's and `detect_json`'s).",
            samples: detections,
        },
        Export {
            name: "PictureScene",
            doc: "A detected picture's scene and how it was read (`PictureScene::to_json`, `Engine.picture_scene`).",
            samples: pictures,
        },
        Export {
            name: "SharedMap",
            doc: "What a share link decodes to (`decode_link`): the scene and the UI state (`ViewSettings::to_json`).",
            samples: links,
        },
        Export {
            name: "Comparison",
            doc: "The Learn panel's paper vs exact (`teach::compare::Comparison`, `Engine.comparison_json`): both tests' paths as node indices, their disagreements (`null` above 300 nodes), the paper's first step through an obstacle.",
            samples: comparisons(),
        },
        Export {
            name: "LessonView",
            doc: "The Learn panel's lesson on a map (`teach::lesson::LessonView`, the worker's 'teach' answer): the plan with the whole graph and the search's steps (`null` above `LESSON_MAX_NODES`), the forbidden pairs (`null` above 400 nodes).",
            samples: lesson_views,
        },
        Export {
            name: "SegmentExplanation",
            doc: "Why a segment is or is not forbidden, by both tests (`teach::SegmentExplanation`, the lesson's `explain`).",
            samples: explanations,
        },
        Export {
            name: "Sight",
            doc: "What a node sees (`teach::lesson::Sight`, the lesson's `sight`): its graph neighbours and the clear lines the graph leaves out.",
            samples: sights,
        },
        Export {
            name: "DetectLimits",
            doc: "The detection fields' ranges and defaults (`DetectOptions::limits_json`, `detectLimits`).",
            samples: vec![json(&DetectOptions::limits_json())],
        },
    ];
    (exports, rules)
}
