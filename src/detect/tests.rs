//! Unit tests of the vision pipeline.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use super::*;

#[test]
fn options_parse_and_reject() {
    let o = DetectOptions::from_json(
        r#"{"k":5,"c":1.5,"radius":4,"tb":20,"threshold":100,"obstacles":"light","raw":true}"#,
    )
    .unwrap();
    assert_eq!(
        (o.k, o.c, o.radius, o.tb, o.raw),
        (5, 1.5, 4, Some(20), true)
    );
    assert_eq!(
        (o.threshold, o.polarity),
        (ThresholdMode::Manual(100), Polarity::Light)
    );
    assert_eq!(
        DetectOptions::from_json("{}").unwrap(),
        DetectOptions::default()
    );
    assert_eq!(
        DetectOptions::from_json(r#"{"tb":null,"threshold":"otsu"}"#).unwrap(),
        DetectOptions::default()
    );
    for (text, name) in [
        (r#"{"k":0}"#, "k"),
        (r#"{"k":65}"#, "k"),
        (r#"{"c":100.5}"#, "c"),
        (r#"{"radius":1001}"#, "radius"),
        (r#"{"tb":100000001}"#, "tb"),
        (r#"{"k":2.5}"#, "k"),
        (r#"{"c":-1}"#, "c"),
        (r#"{"threshold":256}"#, "threshold"),
        (r#"{"threshold":"mean"}"#, "threshold"),
        (r#"{"obstacles":"grey"}"#, "obstacles"),
        (r#"{"raw":1}"#, "raw"),
        (r#"{"kk":4}"#, "kk"),
        ("[1]", "options"),
        ("{", "options"),
    ] {
        match DetectOptions::from_json(text) {
            Err(Error::BadOption { name: n, .. }) => assert_eq!(n, name, "{text}"),
            other => panic!("{text}: {other:?}"),
        }
    }
}

#[test]
fn limits_are_the_validated_ranges() {
    let l: serde_json::Value = serde_json::from_str(&DetectOptions::limits_json()).unwrap();
    let d = DetectOptions::default();
    assert_eq!(l["k"]["default"], d.k);
    assert_eq!(l["c"]["default"], d.c);
    assert_eq!(l["radius"]["default"], d.radius);
    // Each bound is accepted and one step past it is refused.
    for (field, lo, hi) in [("k", 1, 64), ("radius", 0, 1000)] {
        assert_eq!(l[field]["min"], lo);
        assert_eq!(l[field]["max"], hi);
        for (v, ok) in [(lo, true), (hi, true), (hi + 1, false)] {
            let r = DetectOptions::from_json(&format!("{{\"{field}\":{v}}}"));
            assert_eq!(r.is_ok(), ok, "{field} = {v}");
        }
    }
    assert!(DetectOptions::from_json(r#"{"c":100}"#).is_ok());
    // The maps' corner simplification, which the app's map panel shows.
    assert_eq!(l["simplify"]["default"], crate::detect::SIMPLIFY_PX_DEFAULT);
    assert_eq!(l["simplify"]["max"], crate::detect::SIMPLIFY_PX_MAX);
    for (v, ok) in [
        (0.0, true),
        (crate::detect::SIMPLIFY_PX_MAX, true),
        (2.5, false),
    ] {
        let r = DetectOptions::from_json(&format!("{{\"simplify\":{v}}}"));
        assert_eq!(r.is_ok(), ok, "simplify = {v}");
    }
}

#[test]
fn bad_images_are_errors() {
    let mut d = Detector::new();
    let o = DetectOptions::default();
    assert_eq!(d.detect(&[], 0, 5, &o), Err(Error::EmptyImage));
    assert_eq!(
        d.detect(&[0; 4], 4097, 1, &o),
        Err(Error::ImageTooLarge {
            width: 4097,
            height: 1
        })
    );
    assert_eq!(
        d.detect(&[0; 7], 1, 2, &o),
        Err(Error::RgbaLength {
            expected: 8,
            actual: 7
        })
    );
}

#[test]
fn uniform_images_are_empty() {
    let mut d = Detector::new();
    for level in [0u8, 255, 90] {
        let rgba: Vec<u8> = (0..40 * 30)
            .flat_map(|_| [level, level, level, 255])
            .collect();
        let r = d.detect(&rgba, 40, 30, &DetectOptions::default()).unwrap();
        assert!(r.objects.is_empty());
        assert!(d.binary().iter().all(|&b| b == 0));
        assert_eq!(
            r.to_json(),
            format!(
                r#"{{"width":40,"height":30,"threshold":{level},"objects":[],"kind":"photo","reason":"one grey level: nothing stands out from the ground"}}"#
            )
        );
    }
}

#[test]
fn json_has_the_cli_shape() {
    let mut rgba = vec![255u8; 20 * 20 * 4];
    for y in 4..16 {
        for x in 4..16 {
            rgba[(y * 20 + x) * 4..(y * 20 + x) * 4 + 3].fill(0);
        }
    }
    let mut d = Detector::new();
    let photo = DetectOptions {
        kind: ImageKind::Photo,
        ..DetectOptions::default()
    };
    let r = d.detect(&rgba, 20, 20, &photo).unwrap();
    assert_eq!(
        r.to_json(),
        r#"{"width":20,"height":20,"threshold":127,"objects":[{"edge_points":44,"turning_points":[[4.0,4.0],[4.0,16.0],[16.0,16.0],[16.0,4.0]],"holes":[]}],"kind":"photo","reason":"chosen: read as a photo"}"#
    );
    // Read as a map: the same square, exact, from its pixel outline.
    let map = DetectOptions {
        kind: ImageKind::Map,
        ..DetectOptions::default()
    };
    let m = Detector::new().detect(&rgba, 20, 20, &map).unwrap();
    assert!(m.map);
    assert_eq!(m.objects[0].polygon.exterior, r.objects[0].polygon.exterior);
    let t = DetectTimings {
        total: 1.5,
        gray: 0.25,
        ..Default::default()
    };
    assert!(r.to_json_with_timings(&t).ends_with(
        r#"]}],"kind":"photo","reason":"chosen: read as a photo","timing_ms":{"total":1.5,"gray":0.25,"threshold":0.0,"edges":0.0,"boundaries":0.0,"corners":0.0}}"#
    ));
    let parsed: serde_json::Value = serde_json::from_str(&r.to_json_with_timings(&t)).unwrap();
    assert_eq!(parsed["objects"][0]["edge_points"], 44);
    assert_eq!(d.histogram()[0], 144);
    assert_eq!(d.edges().iter().filter(|&&e| e == 1).count(), 44);
}

/// A `w × h` obstacle mask drawn by `blocked(x, y)`.
fn mask(w: usize, h: usize, blocked: impl Fn(usize, usize) -> bool) -> Vec<u8> {
    (0..w * h).map(|i| blocked(i % w, i / w) as u8).collect()
}

#[test]
fn the_map_rule_reads_shapes_not_grey_levels() {
    let (w, h) = (120, 90);
    let read = |m: &[u8]| classify_obstacles(m, w, h);
    // The paper's kind of picture: a few compact blobs (a disc, a square) off the edge.
    let blobs = mask(w, h, |x, y| {
        let (dx, dy) = (x as f64 - 30.0, y as f64 - 30.0);
        dx * dx + dy * dy < 300.0 || ((70..95).contains(&x) && (50..75).contains(&y))
    });
    let r = read(&blobs);
    assert!(!r.map, "{r:?}");
    assert_eq!(
        r.reason,
        "2 compact objects on a plain ground, none at the image edge"
    );
    // The same square touching the edge: blocked space runs to the edge.
    let edge = mask(w, h, |x, y| (70..120).contains(&x) && (50..75).contains(&y));
    assert!(read(&edge)
        .reason
        .starts_with("blocked space runs to the image edge"));
    // A wall network off the edge (a floor plan with a white margin), 2 px thick.
    let walls = mask(w, h, |x, y| {
        (5..115).contains(&x)
            && (5..85).contains(&y)
            && (x % 40 < 2 || y % 40 < 2 || x >= 113 || y >= 83)
    });
    let r = read(&walls);
    assert!(r.map && r.reason.starts_with("thin walls"), "{r:?}");
    // A dashed wall alone (dashes under the speck size) and many small blocks.
    let dashes = mask(w, h, |x, y| y == 45 && (10..110).contains(&x) && x % 4 < 2);
    assert!(
        read(&dashes).reason.starts_with("most blocked pixels"),
        "{:?}",
        read(&dashes)
    );
    let many = mask(w, h, |x, y| {
        (5..115).contains(&x) && (5..85).contains(&y) && x % 12 < 6 && y % 12 < 6
    });
    assert!(
        read(&many).reason.contains("separate obstacles"),
        "{:?}",
        read(&many)
    );
    assert!(!read(&mask(w, h, |_, _| false)).map);
}
