//! The JSON entry points answer exactly like the CLI. Natively, the test runs the
//! `turnpath` binary and compares its output with the golden files in
//! `tests/data/expected/`; in the wasm build (under Node), it calls `detect_json` /
//! `plan_json` and compares with the same files. `TURNPATH_BLESS=1 cargo test --test
//! wasm_api` rewrites the golden files from the CLI.
//!
//! Numbers are compared to 1e-9 relative: the builds use different `libm`s for the few
//! trigonometric calls, and that may move a last bit. Everything else must be equal.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use serde_json::Value;
use turnpath::geom::pt;
use turnpath::raster::{render_polygons, DARK, WHITE};

const SCENES: [(&str, &str); 3] = [
    ("figure9", include_str!("data/figure9.json")),
    ("case2a", include_str!("data/case2a.json")),
    ("case2b", include_str!("data/case2b.json")),
];

const GOLDEN_PLAN: [&str; 3] = [
    include_str!("data/expected/figure9.plan.json"),
    include_str!("data/expected/case2a.plan.json"),
    include_str!("data/expected/case2b.plan.json"),
];
const GOLDEN_DETECT: &str = include_str!("data/expected/table1.detect.json");
const GOLDEN_MAP_SCENE: &str = include_str!("data/expected/rooms.scene.json");
const GOLDEN_BAD_SCENE: &str = include_str!("data/expected/bad_scene.err.txt");
const BAD_SCENE: &str = r#"{"start":[0,0],"goal":[9,9],"obstacles":[[[1,1],[2,2]]]}"#;

/// The paper's Table 1 polygons, rendered antialiased at 320×240.
fn table1_rgba() -> (Vec<u8>, u32, u32) {
    let data: Value = serde_json::from_str(include_str!("data/table1.json")).expect("data");
    let polygons: Vec<Vec<_>> = data["objects"]
        .as_array()
        .expect("objects")
        .iter()
        .map(|o| {
            o.as_array()
                .expect("object")
                .iter()
                .map(|v| pt(v[0].as_f64().expect("x"), v[1].as_f64().expect("y")))
                .collect()
        })
        .collect();
    (
        render_polygons(&polygons, 320, 240, DARK, WHITE, true),
        320,
        240,
    )
}

fn assert_same_json(what: &str, actual: &str, expected: &str) {
    let a: Value = serde_json::from_str(actual).expect("actual is JSON");
    let e: Value = serde_json::from_str(expected).expect("golden is JSON");
    assert_close(what, &a, &e, "$");
}

fn assert_close(what: &str, a: &Value, e: &Value, at: &str) {
    match (a, e) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().expect("f64"), y.as_f64().expect("f64"));
            let tol = 1e-9 * x.abs().max(y.abs()).max(1.0);
            assert!((x - y).abs() <= tol, "{what} {at}: {x} ≠ {y}");
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{what} {at}: lengths differ");
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                assert_close(what, p, q, &format!("{at}[{i}]"));
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            let kx: Vec<_> = x.keys().collect();
            let ky: Vec<_> = y.keys().collect();
            assert_eq!(kx, ky, "{what} {at}: keys differ");
            for (k, p) in x {
                assert_close(what, p, &y[k], &format!("{at}.{k}"));
            }
        }
        _ => assert_eq!(a, e, "{what} {at}"),
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod entry {
    //! Natively the entry points are the CLI itself.
    use std::process::Command;

    fn run(args: &[&str], stdin: Option<&str>) -> (bool, String, String) {
        use std::io::Write;
        let mut child = Command::new(env!("CARGO_BIN_EXE_turnpath"))
            .args(args)
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("run turnpath");
        if let Some(text) = stdin {
            child
                .stdin
                .take()
                .expect("stdin")
                .write_all(text.as_bytes())
                .expect("write");
        }
        drop(child.stdin.take());
        let out = child.wait_with_output().expect("wait");
        (
            out.status.success(),
            String::from_utf8(out.stdout).expect("utf8"),
            String::from_utf8(out.stderr).expect("utf8"),
        )
    }

    pub fn plan_json(scene: &str) -> Result<String, String> {
        match run(&["plan", "-"], Some(scene)) {
            (true, out, _) => Ok(out.trim_end().to_string()),
            (false, _, err) => Err(err.trim_end().trim_start_matches("turnpath: ").to_string()),
        }
    }

    pub fn detect_json(rgba: &[u8], width: u32, height: u32) -> Result<String, String> {
        let dir = std::env::temp_dir().join(format!("turnpath-wasm-api-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("table1.png");
        image::save_buffer(&path, rgba, width, height, image::ExtendedColorType::Rgba8)
            .expect("write png");
        let (ok, out, err) = run(&["detect", path.to_str().expect("path")], None);
        std::fs::remove_dir_all(&dir).ok();
        if ok {
            Ok(out.trim_end().to_string())
        } else {
            Err(err)
        }
    }

    /// `turnpath scene` on the pixels saved as a PNG (the map picture's scene).
    pub fn picture_scene(rgba: &[u8], width: u32, height: u32) -> String {
        let dir =
            std::env::temp_dir().join(format!("turnpath-wasm-api-map-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("rooms.png");
        image::save_buffer(&path, rgba, width, height, image::ExtendedColorType::Rgba8)
            .expect("write png");
        let (ok, out, err) = run(&["scene", path.to_str().expect("path")], None);
        std::fs::remove_dir_all(&dir).ok();
        assert!(ok, "{err}");
        out.trim_end().to_string()
    }

    /// With TURNPATH_BLESS set, rewrite a golden file and say so.
    pub fn bless(name: &str, text: &str) -> bool {
        if std::env::var_os("TURNPATH_BLESS").is_none() {
            return false;
        }
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/expected")
            .join(name);
        std::fs::write(path, format!("{text}\n")).expect("write golden");
        true
    }
}

#[cfg(target_arch = "wasm32")]
mod entry {
    //! In the wasm build the entry points are the `#[wasm_bindgen]` functions.
    use wasm_bindgen::JsValue;

    fn message(e: wasm_bindgen::JsError) -> String {
        let v: JsValue = e.into();
        js_sys::Error::from(v).message().into()
    }

    pub fn plan_json(scene: &str) -> Result<String, String> {
        turnpath::wasm::plan_json(scene).map_err(message)
    }

    pub fn detect_json(rgba: &[u8], width: u32, height: u32) -> Result<String, String> {
        turnpath::wasm::detect_json(rgba, width, height, "{}").map_err(message)
    }

    /// The app's path: `Engine::detect`, then `Engine::picture_scene`.
    pub fn picture_scene(rgba: &[u8], width: u32, height: u32) -> String {
        let mut e = turnpath::wasm::Engine::new();
        e.detect(rgba, width, height, "{}")
            .map_err(message)
            .expect("detect");
        let v: serde_json::Value =
            serde_json::from_str(&e.picture_scene("{}").map_err(message).expect("scene"))
                .expect("json");
        assert_eq!(v["kind"], "map", "{v}");
        v["scene"].to_string()
    }

    pub fn bless(_: &str, _: &str) -> bool {
        false
    }
}

/// A map picture: a walled floor, a room with a door, a closed room, an antialiased grey
/// fringe and a pillar, 40×30.
fn rooms_rgba() -> (Vec<u8>, u32, u32) {
    let (w, h) = (40u32, 30u32);
    let rgba = (0..w * h)
        .flat_map(|i| {
            let (x, y) = (i % w, i / w);
            let wall = x == 0
                || y == 0
                || x == w - 1
                || y == h - 1
                || (x == 14 && y != 8)
                || ((26..=36).contains(&x) && (y == 5 || y == 15))
                || ((x == 26 || x == 36) && (5..=15).contains(&y));
            let g = if wall {
                0
            } else if (x == 15 && y % 3 == 0) || (x, y) == (7, 20) {
                180
            } else {
                255
            };
            [g, g, g, 255]
        })
        .collect();
    (rgba, w, h)
}

#[test]
fn the_engine_and_the_cli_read_a_map_picture_as_one_scene() {
    let (rgba, w, h) = rooms_rgba();
    let out = entry::picture_scene(&rgba, w, h);
    if !entry::bless("rooms.scene.json", &out) {
        assert_same_json("rooms", &out, GOLDEN_MAP_SCENE);
    }
    let v: Value = serde_json::from_str(&out).expect("json");
    assert_eq!(
        (&v["version"], &v["map"]),
        (&Value::from(3), &Value::Bool(true))
    );
    // The floor is the hole of the outer wall (the door joins both sides); the closed room
    // is the hole of its own walls; the grey (180) fringe and pixel block, as map_server.
    for i in [0, 1] {
        assert_eq!(
            v["obstacles"][i]["holes"].as_array().map(Vec::len),
            Some(1),
            "{v}"
        );
    }
    assert_eq!(v["obstacles"].as_array().map(Vec::len), Some(3), "{v}");
}

#[test]
fn plan_json_matches_the_cli() {
    for ((name, scene), golden) in SCENES.iter().zip(GOLDEN_PLAN) {
        let out = entry::plan_json(scene).expect("plan");
        if !entry::bless(&format!("{name}.plan.json"), &out) {
            assert_same_json(name, &out, golden);
        }
    }
}

#[test]
fn figure9_golden_is_the_papers_path() {
    // The golden file itself must hold the paper's answer, so blessing cannot hide a bug.
    let v: Value = serde_json::from_str(GOLDEN_PLAN[0]).expect("json");
    assert_eq!(v["reachable"], Value::Bool(true));
    let length = v["length"].as_f64().expect("length");
    assert!((length - 37.4346).abs() < 5e-5, "{length}");
}

#[test]
fn detect_json_matches_the_cli() {
    let (rgba, w, h) = table1_rgba();
    let out = entry::detect_json(&rgba, w, h).expect("detect");
    if !entry::bless("table1.detect.json", &out) {
        assert_same_json("table1", &out, GOLDEN_DETECT);
    }
    let v: Value = serde_json::from_str(&out).expect("json");
    assert_eq!(v["objects"].as_array().map(Vec::len), Some(5));
}

#[test]
fn errors_carry_the_cli_message() {
    let err = entry::plan_json(BAD_SCENE).expect_err("a two-vertex obstacle is refused");
    if !entry::bless("bad_scene.err.txt", &err) {
        assert_eq!(err, GOLDEN_BAD_SCENE.trim_end());
    }
    assert!(err.contains("obstacles[0]"), "{err}");
}

/// A thrown engine error carries, as data, the field its message names and the reason
/// without that name (the page marks the field from these, parsing no text); an error
/// naming nothing has `field: null`.
#[cfg(target_arch = "wasm32")]
#[test]
fn a_thrown_error_names_its_field() {
    use wasm_bindgen::JsValue;
    let get = |e: &JsValue, k: &str| js_sys::Reflect::get(e, &k.into()).expect(k);
    let err: JsValue = turnpath::wasm::plan_json(BAD_SCENE)
        .expect_err("a two-vertex obstacle is refused")
        .into();
    assert_eq!(
        get(&err, "field").as_string().as_deref(),
        Some("obstacles[0]")
    );
    let reason = get(&err, "reason").as_string().expect("a reason");
    let message = String::from(js_sys::Error::from(err.clone()).message());
    assert_eq!(message, format!("scene: obstacles[0]: {reason}"));

    let err: JsValue = turnpath::wasm::detect_json(&[], 0, 0, "{}")
        .expect_err("an empty image is refused")
        .into();
    assert!(get(&err, "field").is_null(), "{err:?}");
    assert!(get(&err, "reason").is_null(), "{err:?}");
}

/// `www/types.gen.d.ts` (tests/types_gen/), generated from the JSON the engine writes (natively; the wasm
/// build writes the same bytes, which the tests above compare).
#[cfg(not(target_arch = "wasm32"))]
mod types_gen;
