//! The `detect` and `scene` subcommands end to end (native only: they read files).
#![cfg(not(target_arch = "wasm32"))]

#[path = "../common/cli.rs"]
mod common_cli;

use std::path::PathBuf;

use turnpath::geom::pt;
use turnpath::raster::{render_polygons, DARK, WHITE};

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("turnpath-vision-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn square_png(name: &str) -> PathBuf {
    let sq = vec![pt(10.0, 8.0), pt(10.0, 30.0), pt(40.0, 30.0), pt(40.0, 8.0)];
    let rgba = render_polygons(&[sq], 64, 48, DARK, WHITE, true);
    let path = dir().join(name);
    image::save_buffer(&path, &rgba, 64, 48, image::ExtendedColorType::Rgba8).unwrap();
    path
}

use common_cli::run;

#[test]
fn detect_prints_the_json() {
    let png = square_png("square.png");
    let (code, out, _) = run(&["detect", png.to_str().unwrap()]);
    assert_eq!(code, 0);
    assert_eq!(
        out.trim(),
        // Two grey levels, but one compact shape off the edge: a photo (the paper's picture).
        r#"{"width":64,"height":48,"threshold":143,"objects":[{"edge_points":100,"turning_points":[[10.0,8.0],[10.0,30.0],[40.0,30.0],[40.0,8.0]],"holes":[]}],"kind":"photo","reason":"1 compact object on a plain ground, none at the image edge"}"#
    );
    // --kind map: the exact pixel outline (no noise rule), free only where grey ≥ 206.
    let (code, out, _) = run(&["detect", png.to_str().unwrap(), "--kind", "map"]);
    assert_eq!(code, 0);
    assert_eq!(
        out.trim(),
        r#"{"width":64,"height":48,"threshold":205,"objects":[{"edge_points":4,"turning_points":[[10.0,8.0],[10.0,30.0],[40.0,30.0],[40.0,8.0]],"holes":[]}],"kind":"map","reason":"chosen: read as a map"}"#
    );
    // A photo (anti-aliased: many grey levels) keeps the paper's pixel corners with --raw.
    let sq = vec![pt(10.2, 8.3), pt(10.0, 30.0), pt(40.0, 30.0), pt(40.0, 8.0)];
    let rgba = render_polygons(&[sq], 64, 48, DARK, WHITE, true);
    let photo = dir().join("photo.png");
    image::save_buffer(&photo, &rgba, 64, 48, image::ExtendedColorType::Rgba8).unwrap();
    let (code, out, _) = run(&["detect", photo.to_str().unwrap(), "--raw", "--bench", "3"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["kind"], serde_json::json!("photo"));
    let first = &v["objects"][0]["turning_points"][0];
    assert_eq!(
        (
            first[0].as_f64().unwrap().fract(),
            first[1].as_f64().unwrap().fract()
        ),
        (0.5, 0.5),
        "{first}"
    );
    for key in [
        "total",
        "gray",
        "threshold",
        "edges",
        "boundaries",
        "corners",
    ] {
        assert!(v["timing_ms"][key].as_f64().unwrap() >= 0.0, "{key}");
    }
}

#[test]
fn stage_pictures_are_written() {
    let png = square_png("stage.png");
    for stage in ["gray", "binary", "edges", "boundaries", "corners"] {
        let out = dir().join(format!("{stage}.png"));
        let (code, _, err) = run(&[
            "detect",
            png.to_str().unwrap(),
            "--stage",
            stage,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{stage}: {err}");
        let img = image::open(&out).unwrap();
        assert_eq!((img.width(), img.height()), (64, 48));
    }
    let img = image::open(dir().join("binary.png")).unwrap().to_luma8();
    assert_eq!(img.get_pixel(20, 20).0[0], 0);
    assert_eq!(img.get_pixel(2, 2).0[0], 255);
}

#[test]
fn scene_holds_the_polygons() {
    let png = square_png("scene.png");
    let (code, out, _) = run(&[
        "scene",
        png.to_str().unwrap(),
        "--start",
        "1,1",
        "--goal",
        "60,40",
    ]);
    assert_eq!(code, 0);
    assert_eq!(
        out.trim(),
        r#"{"version":1,"width":64,"height":48,"start":[1,1],"goal":[60,40],"obstacles":[[[10,8],[10,30],[40,30],[40,8]]],"convexify":true,"visibility":"exact","search":"dijkstra","smooth":false}"#
    );
}

#[test]
fn errors_are_one_line_with_status_2() {
    let png = square_png("err.png");
    let bad = dir().join("truncated.png");
    std::fs::write(&bad, b"\x89PNG\r\n\x1a\nxxxx").unwrap();
    let p = png.to_str().unwrap();
    for args in [
        vec!["detect", bad.to_str().unwrap()],
        vec!["detect", "/no/such/file.png"],
        vec!["detect"],
        vec!["detect", p, "--k", "0"],
        vec!["detect", p, "--threshold", "300"],
        vec!["detect", p, "--obstacles", "grey"],
        vec!["detect", p, "--stage", "gray"],
        vec!["detect", p, "--frobnicate"],
        vec!["scene", p, "--kind", "grid"],
        vec!["scene", p, "--start", "1,1", "--goal", "100,1"],
        vec!["scene", p, "--start", "1;1", "--goal", "2,2"],
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty(), "{args:?}");
        assert!(
            err.starts_with("turnpath: ") && err.trim().lines().count() == 1,
            "{args:?}: {err}"
        );
    }
}

#[test]
fn oversized_images_are_refused_before_decoding() {
    let path = dir().join("wide.png");
    let img = image::GrayImage::new(4097, 2);
    img.save(&path).unwrap();
    let (code, _, err) = run(&["detect", path.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("4096"), "{err}");
}

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");

/// `turnpath scene ARGS | turnpath plan -`: the plan JSON.
fn scene_then_plan(args: &[&str]) -> serde_json::Value {
    let (code, scene, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path = dir().join(format!("scene-{n}.json"));
    std::fs::write(&path, &scene).unwrap();
    let (code, out, err) = run(&["plan", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(out.trim()).unwrap()
}

#[test]
fn a_png_map_keeps_its_room_and_its_edge_is_a_wall() {
    // The repros: a room in a PNG stays free; a wall across a PNG closes it at the edge.
    let room = format!("{DATA}/room.png");
    let p = scene_then_plan(&["scene", &room, "--start", "4.5,4.5", "--goal", "15.5,5.5"]);
    assert_eq!(p["reachable"], true, "{p}");
    let full = format!("{DATA}/fullwall.png");
    let p = scene_then_plan(&["scene", &full, "--start", "2.5,5.5", "--goal", "8.5,5.5"]);
    assert_eq!(p["reachable"], false, "{p}");
    // A ROS YAML naming the PNG: read as map_server reads it, in metres.
    let yaml = format!("{DATA}/room_png.yaml");
    let (code, out, err) = run(&["scene", &yaml]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(
        (&v["version"], &v["map"], &v["units"]),
        (&3.into(), &true.into(), &"m".into())
    );
    assert_eq!(v["px_per_unit"], 20.0);
    assert_eq!(v["frame"]["resolution"], 0.05);
    let p = scene_then_plan(&["scene", &yaml]);
    assert_eq!(p["reachable"], true, "the map's own ends plan: {p}");
}

#[test]
fn the_same_grey_values_as_png_and_as_pgm_give_the_same_scene() {
    // Walls, a room with a door, an unknown band, antialiased-looking greys near 206.
    let (w, h) = (30usize, 20usize);
    let grey: Vec<u8> = (0..w * h)
        .map(|i| {
            let (x, y) = (i % w, i / w);
            if x == 0 || y == 0 || x == w - 1 || y == h - 1 || (x == 12 && y != 9) {
                0
            } else if x > 24 {
                205
            } else if x == 18 {
                [206, 205, 230, 90][y % 4]
            } else {
                254
            }
        })
        .collect();
    let png = dir().join("same.png");
    image::save_buffer(
        &png,
        &grey,
        w as u32,
        h as u32,
        image::ExtendedColorType::L8,
    )
    .unwrap();
    let pgm = dir().join("same.pgm");
    let mut bytes = format!("P5 {w} {h} 255\n").into_bytes();
    bytes.extend_from_slice(&grey);
    std::fs::write(&pgm, bytes).unwrap();
    let scene = |p: &PathBuf| {
        let (code, out, err) = run(&["scene", p.to_str().unwrap()]);
        assert_eq!(code, 0, "{err}");
        out
    };
    let (a, b) = (scene(&png), scene(&pgm));
    assert_eq!(a, b);
    let v: serde_json::Value = serde_json::from_str(a.trim()).unwrap();
    assert_eq!(
        (&v["map"], &v["bounded"], &v["convexify"]),
        (&true.into(), &true.into(), &false.into())
    );
    // --kind photo overrides the rule: the paper's pipeline, convexified.
    let (code, out, _) = run(&["scene", png.to_str().unwrap(), "--kind", "photo"]);
    assert_eq!(code, 0);
    assert!(
        out.starts_with(r#"{"version":1,"#) && out.contains(r#""convexify":true"#),
        "{out}"
    );
}
