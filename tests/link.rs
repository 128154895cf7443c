//! The share-link codec: round trips, size targets (Table 2 star map, 1,000 vertices) and
//! every kind of bad link. Reference cases run natively and in wasm; the property tests
//! (random scenes, random bytes) run natively only.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use turnpath::detect::{DetectOptions, Polarity, ThresholdMode};
use turnpath::geom::{pt, Point, Polygon};
use turnpath::scene::link::{
    decode_link, encode_link, Layers, ViewSettings, MAX_OBSTACLES, MAX_VERTICES,
    MAX_VERTICES_PER_OBSTACLE,
};
use turnpath::scene::{Scene, SearchMethod, VisibilityMethod};
use turnpath::stages::margin::Vehicle;
use turnpath::Error;

/// Vertices over every ring of every obstacle.
fn vertices(scene: &Scene) -> usize {
    scene.obstacles.iter().map(Polygon::vertex_count).sum()
}

fn scene_with(width: f64, height: f64, obstacles: Vec<Vec<Point>>) -> Scene {
    let mut scene = Scene::new(pt(10.0, 10.0), pt(width - 10.0, height - 10.0), obstacles);
    (scene.width, scene.height) = (width, height);
    scene
}

/// The paper's Table 2: five stars (60 true vertices) in a 1024×768 image.
fn table2_stars() -> Scene {
    let data: serde_json::Value =
        serde_json::from_str(include_str!("data/table2.json")).expect("test data");
    let stars = data["objects"].as_array().expect("objects");
    let obstacles = stars
        .iter()
        .map(|s| {
            s.as_array()
                .expect("star")
                .iter()
                .map(|v| pt(v[0].as_f64().expect("x"), v[1].as_f64().expect("y")))
                .collect()
        })
        .collect();
    scene_with(1024.0, 768.0, obstacles)
}

/// Deterministic pseudo-random numbers in [0, 1) (no `rand` in the wasm build).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `count` star-like decagons with sub-pixel (0.01 px) vertices, as detection gives.
fn detected_like(count: usize, seed: u64) -> Scene {
    let mut rng = Lcg(seed);
    let obstacles = (0..count)
        .map(|_| {
            let (cx, cy) = (40.0 + rng.next() * 944.0, 40.0 + rng.next() * 688.0);
            (0..10)
                .map(|i| {
                    let a = i as f64 * std::f64::consts::TAU / 10.0;
                    let r = if i % 2 == 0 { 30.0 } else { 14.0 } + rng.next() * 4.0;
                    let q = |v: f64| (v * 100.0).round() / 100.0;
                    pt(q(cx + r * a.cos()), q(cy + r * a.sin()))
                })
                .collect()
        })
        .collect();
    scene_with(1024.0, 768.0, obstacles)
}

/// The worst case for deltas: vertices uniformly random over the image at 0.01 px.
fn uniform_random(count: usize, seed: u64) -> Scene {
    let mut rng = Lcg(seed);
    let poly = (0..count)
        .map(|_| {
            pt(
                (rng.next() * 102400.0).round() / 100.0,
                (rng.next() * 76800.0).round() / 100.0,
            )
        })
        .collect();
    scene_with(1024.0, 768.0, vec![poly])
}

fn bad_link_message(link: &str) -> String {
    match decode_link(link) {
        Err(Error::BadLink(m)) => m,
        Err(other) => panic!("expected BadLink for {link:.60}, got {other:?}"),
        Ok(_) => panic!("expected an error for {link:.60}"),
    }
}

fn zlib_link(body: &[u8]) -> String {
    let packed = miniz_oxide::deflate::compress_to_vec_zlib(body, 6);
    format!("v1.{}", base64url(&packed))
}

fn base64url(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
    let mut out = String::new();
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        for i in 0..=chunk.len() {
            out.push(A[(n >> (18 - 6 * i) & 63) as usize] as char);
        }
    }
    out
}

// ---- round trips ----------------------------------------------------------------------------

#[test]
fn table2_star_map_round_trips_exactly_in_at_most_500_characters() {
    let scene = table2_stars();
    assert_eq!(vertices(&scene), 60);
    let link = encode_link(&scene, &ViewSettings::default());
    let hash = format!("#{link}");
    eprintln!("Table 2 star map: {} characters", hash.len());
    assert!(
        hash.len() <= 500,
        "Table 2 star map: {} characters",
        hash.len()
    );
    let (back, view) = decode_link(&hash).expect("decodes");
    assert_eq!(back, scene);
    assert_eq!(view, ViewSettings::default());
}

#[test]
fn table2_star_map_with_subpixel_vertices_fits_500_characters() {
    // The same stars as detection reports them: refined to hundredths of a pixel.
    let mut scene = table2_stars();
    let mut rng = Lcg(7);
    for v in scene.obstacles.iter_mut().flat_map(|o| &mut o.exterior) {
        v.x = ((v.x + rng.next() * 2.0 - 1.0) * 100.0).round() / 100.0;
        v.y = ((v.y + rng.next() * 2.0 - 1.0) * 100.0).round() / 100.0;
    }
    let hash = format!("#{}", encode_link(&scene, &ViewSettings::default()));
    eprintln!("sub-pixel star map: {} characters", hash.len());
    assert!(
        hash.len() <= 500,
        "sub-pixel star map: {} characters",
        hash.len()
    );
    assert_eq!(decode_link(&hash).expect("decodes").0, scene);
}

#[test]
fn a_thousand_vertices_fit_6000_characters() {
    for (name, scene) in [
        ("detected-like", detected_like(100, 1)),
        ("uniform random", uniform_random(1000, 2)),
    ] {
        assert_eq!(vertices(&scene), 1000);
        let hash = format!("#{}", encode_link(&scene, &ViewSettings::default()));
        eprintln!("1,000 vertices ({name}): {} characters", hash.len());
        assert!(
            hash.len() <= 6000,
            "1,000 vertices ({name}): {} characters",
            hash.len()
        );
        assert_eq!(decode_link(&hash).expect("decodes").0, scene, "{name}");
    }
}

#[test]
fn a_full_vehicle_and_settings_cost_little() {
    let mut scene = table2_stars();
    scene.margin = Some(12.5);
    scene.vehicle = Some(Vehicle {
        wheelbase_m: 1.5,
        tread_m: 0.75,
        max_steer_deg: 25.0,
        length_m: 2.0,
        width_m: 1.0,
        turn_angle_deg: 90.0,
    });
    scene.scale_m_per_px = Some(0.05);
    let plain = encode_link(&table2_stars(), &ViewSettings::default()).len();
    let full = encode_link(&scene, &ViewSettings::default()).len();
    eprintln!(
        "Table 2 star map with margin, vehicle and scale: {} characters of hash",
        full + 1
    );
    assert!(full < 500 && full - plain <= 40, "{plain} → {full}");
}

#[test]
fn every_field_and_setting_survives() {
    let mut scene = table2_stars();
    scene.width = 1024.5;
    scene.start = pt(12.34, 56.78);
    scene.goal = pt(1000.01, 700.99);
    scene.convexify = false;
    scene.smooth = true;
    scene.margin = Some(7.125);
    scene.vehicle = Some(Vehicle {
        wheelbase_m: 1.5,
        tread_m: 0.75,
        max_steer_deg: 25.0,
        length_m: 2.2,
        width_m: 1.1,
        turn_angle_deg: 90.0,
    });
    scene.scale_m_per_px = Some(std::f64::consts::PI / 1000.0);
    scene.visibility = VisibilityMethod::Paper;
    scene.search = SearchMethod::Modified;
    let view = ViewSettings {
        layers: Layers(Layers::BINARY | Layers::FORBIDDEN | Layers::LABELS),
        detect: DetectOptions {
            k: 6,
            c: 1.75,
            radius: 9,
            tb: Some(40),
            threshold: ThresholdMode::Manual(131),
            polarity: Polarity::Light,
            raw: true,
            ..DetectOptions::default()
        },
        from_image: true,
    };
    let link = encode_link(&scene, &view);
    let (back, back_view) = decode_link(&link).expect("decodes");
    assert_eq!(back, scene);
    assert_eq!(back_view, view);
    // Numbers that are not coordinates are kept bit for bit, even without a short decimal.
    assert_eq!(
        back.scale_m_per_px.map(f64::to_bits),
        scene.scale_m_per_px.map(f64::to_bits)
    );
    assert_eq!(
        encode_link(&back, &back_view),
        link,
        "re-encoding gives the same link"
    );
}

#[test]
fn coordinates_are_quantised_to_hundredths() {
    let scene = scene_with(
        800.0,
        600.0,
        vec![vec![
            pt(100.004, 100.006),
            pt(200.12345, 100.0),
            pt(150.0, 199.995),
        ]],
    );
    let (back, _) = decode_link(&encode_link(&scene, &ViewSettings::default())).expect("decodes");
    let got: Vec<(f64, f64)> = back.obstacles[0]
        .exterior
        .iter()
        .map(|p| (p.x, p.y))
        .collect();
    assert_eq!(got, [(100.0, 100.01), (200.12, 100.0), (150.0, 200.0)]);
}

#[test]
fn empty_map_round_trips() {
    let scene = scene_with(320.0, 240.0, vec![]);
    let (back, _) = decode_link(&encode_link(&scene, &ViewSettings::default())).expect("decodes");
    assert_eq!(back, scene);
}

#[test]
fn hash_sign_percent_encoding_and_whitespace_are_accepted() {
    let scene = table2_stars();
    let link = encode_link(&scene, &ViewSettings::default());
    let encoded: String = link
        .chars()
        .map(|c| {
            if c == '.' || c == '-' || c == 'A' {
                format!("%{:02X}", c as u8)
            } else {
                c.to_string()
            }
        })
        .collect();
    assert_ne!(encoded, link);
    for text in [
        link.clone(),
        format!("#{link}"),
        format!("#{encoded}"),
        format!("  #{link}\n"),
    ] {
        assert_eq!(decode_link(&text).expect("decodes").0, scene);
    }
}

#[test]
fn view_settings_json_round_trips_and_reads_the_documented_form() {
    let json = r#"{"layers":{"image":false,"binary":true,"edges":false,"boundaries":false,
        "turningPoints":true,"obstacles":true,"margin":false,"visibility":true,
        "forbidden":true,"path":true,"labels":true},
        "detect":{"k":5,"c":1.5,"radius":6,"tb":null,"threshold":120,"obstacles":"light","raw":false},
        "fromImage":true}"#;
    let view = ViewSettings::from_json(json).expect("reads");
    assert_eq!(
        view.layers,
        Layers(
            Layers::BINARY
                | Layers::TURNING_POINTS
                | Layers::OBSTACLES
                | Layers::VISIBILITY
                | Layers::FORBIDDEN
                | Layers::PATH
                | Layers::LABELS
        )
    );
    assert_eq!(view.detect.k, 5);
    assert_eq!(view.detect.threshold, ThresholdMode::Manual(120));
    assert_eq!(view.detect.polarity, Polarity::Light);
    assert!(view.from_image);
    assert_eq!(
        ViewSettings::from_json(&view.to_json()).expect("re-reads"),
        view
    );

    let defaults = ViewSettings::from_json("{}").expect("all optional");
    assert_eq!(defaults, ViewSettings::default());
    let otsu: serde_json::Value = serde_json::from_str(&defaults.to_json()).expect("json");
    assert_eq!(otsu["detect"]["threshold"], "otsu");
    assert_eq!(otsu["detect"]["tb"], serde_json::Value::Null);
    assert_eq!(otsu["fromImage"], false);

    assert!(matches!(
        ViewSettings::from_json(r#"{"detect":{"threshold":"mean"}}"#),
        Err(Error::BadOption { .. })
    ));
    assert!(ViewSettings::from_json(r#"{"detect":{"k":0}}"#).is_err());
    assert!(ViewSettings::from_json("not json").is_err());
}

// ---- bad links ------------------------------------------------------------------------------

#[test]
fn truncated_links_are_refused() {
    let link = encode_link(&table2_stars(), &ViewSettings::default());
    for cut in (3..link.len())
        .step_by(7)
        .chain([link.len() - 1, link.len() - 2])
    {
        let m = bad_link_message(&link[..cut]);
        assert!(!m.is_empty());
    }
    assert!(bad_link_message(&link[..link.len() - 1]).contains("damaged or incomplete"));
}

#[test]
fn corrupted_links_are_refused_by_the_checksum() {
    let link = encode_link(&table2_stars(), &ViewSettings::default());
    let mut refused = 0;
    for i in (3..link.len()).step_by(5) {
        let mut bytes = link.clone().into_bytes();
        bytes[i] = if bytes[i] == b'A' { b'B' } else { b'A' };
        let text = String::from_utf8(bytes).expect("ascii");
        if decode_link(&text).is_err() {
            refused += 1;
        }
    }
    // Every single-character change is caught (deflate + Adler-32).
    assert_eq!(refused, (3..link.len()).step_by(5).count());
}

#[test]
fn garbage_is_refused() {
    for text in [
        "", "#", "hello", "#v1.", "#v1.!!!!", "#v1.AAAA", "#v1.é", "#v1x", "#vv.abc", "#v1.a b",
    ] {
        let m = bad_link_message(text);
        assert!(!m.is_empty(), "{text}");
    }
    assert!(bad_link_message("#hello").contains("not a turnpath map link"));
    assert!(bad_link_message("#").contains("no map"));
    assert!(bad_link_message("#v1.ab!cd").contains("'!'"));
}

#[test]
fn wrong_and_future_versions_are_refused_with_their_number() {
    let link = encode_link(&table2_stars(), &ViewSettings::default());
    let payload = &link[3..];
    let future = bad_link_message(&format!("#v4.{payload}"));
    assert!(
        future.contains("newer turnpath") && future.contains("v4"),
        "{future}"
    );
    let old = bad_link_message(&format!("#v0.{payload}"));
    assert!(old.contains("v0"), "{old}");
    assert!(bad_link_message(&format!("#v99999999999.{payload}")).contains("not a turnpath"));
}

/// A walled floor with two rooms (one holding a pillar's room, i.e. holes at depth 2 via
/// a separate obstacle) and sub-pixel hole vertices.
fn rooms() -> Scene {
    let outer = vec![
        pt(0.0, 0.0),
        pt(200.0, 0.0),
        pt(200.0, 100.0),
        pt(0.0, 100.0),
    ];
    let rooms = vec![
        vec![pt(5.0, 5.0), pt(95.0, 5.0), pt(95.0, 95.0), pt(5.0, 95.0)],
        vec![
            pt(105.25, 5.0),
            pt(195.0, 5.0),
            pt(195.0, 95.5),
            pt(105.25, 95.5),
        ],
    ];
    let island = vec![
        pt(30.0, 30.0),
        pt(70.0, 30.0),
        pt(70.0, 70.0),
        pt(30.0, 70.0),
    ];
    let yard = vec![vec![pt(40.0, 40.0), pt(60.0, 40.0), pt(50.0, 60.0)]];
    let mut s = scene_with(200.0, 100.0, vec![]);
    s.obstacles = vec![Polygon::new(outer, rooms), Polygon::new(island, yard)];
    s.bounded = true;
    s.start = pt(10.0, 10.0);
    s.goal = pt(150.0, 50.0);
    s
}

#[test]
fn holes_and_bounded_travel_in_a_v2_link() {
    let scene = rooms();
    let link = encode_link(&scene, &ViewSettings::default());
    assert!(link.starts_with("v2."), "{link}");
    let (back, _) = decode_link(&format!("#{link}")).unwrap();
    assert_eq!(back, scene);
    assert_eq!(back.obstacles[0].interiors.len(), 2);
    // Unbounded with holes and bounded without holes are v2 too, and survive.
    for (bounded, holes) in [(false, true), (true, false)] {
        let mut s = scene.clone();
        s.bounded = bounded;
        if !holes {
            s.obstacles.iter_mut().for_each(|o| o.interiors.clear());
        }
        let link = encode_link(&s, &ViewSettings::default());
        assert!(link.starts_with("v2."));
        assert_eq!(decode_link(&link).unwrap().0, s);
    }
    // A v2 link whose hole was moved onto the outer ring is refused like the JSON.
    let mut bad = scene.clone();
    bad.obstacles[0].interiors[0][0] = pt(0.0, 5.0);
    let msg = bad_link_message(&encode_link(&bad, &ViewSettings::default()));
    assert!(msg.contains("obstacles[0].holes[0]"), "{msg}");
}

#[test]
fn v1_links_still_open() {
    // A scene v1 can carry is still written as v1 (links already shared stay the same),
    // and a v1 body read by this build gives the scene back unbounded and without holes.
    let s = table2_stars();
    let link = encode_link(&s, &ViewSettings::default());
    assert!(link.starts_with("v1."));
    let (back, _) = decode_link(&link).unwrap();
    assert!(!back.bounded && !back.has_holes());
    assert_eq!(back, s);
}

#[test]
fn links_over_100_kb_are_refused() {
    let text = format!("#v1.{}", "A".repeat(100_001));
    assert!(bad_link_message(&text).contains("100 KB"));
}

#[test]
fn invalid_percent_encoding_and_unicode_are_refused() {
    assert!(bad_link_message("#v1.%zzAB").contains("percent-encoding"));
    assert!(bad_link_message("#v1.AB%4").contains("percent-encoding"));
    assert!(bad_link_message("#v1.%FF%FE").contains("UTF-8"));
    assert!(bad_link_message("#v1.%C3").contains("UTF-8"));
    assert!(bad_link_message("#v1.%C3%A9").contains("cannot appear"));
}

#[test]
fn inflate_bombs_are_refused() {
    // 4 MB of zeros deflate to a few kilobytes.
    let link = zlib_link(&vec![0u8; 4 << 20]);
    assert!(link.len() < 100_000);
    assert!(bad_link_message(&link).contains("expands to more than"));
}

#[test]
fn counts_over_the_limits_are_refused_with_the_limit() {
    let tri = |i: usize| {
        let x = (i % 100) as f64 * 10.0;
        let y = (i / 100) as f64 * 10.0;
        vec![pt(x, y), pt(x + 5.0, y), pt(x, y + 5.0)]
    };
    let many = scene_with(1000.0, 1000.0, (0..=MAX_OBSTACLES).map(tri).collect());
    let m = bad_link_message(&encode_link(&many, &ViewSettings::default()));
    assert!(m.contains(&MAX_OBSTACLES.to_string()), "{m}");

    let ring = |n: usize, cx: f64| -> Vec<Point> {
        (0..n)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / n as f64;
                pt(cx + 100.0 * a.cos(), 500.0 + 100.0 * a.sin())
            })
            .collect()
    };
    let big = scene_with(
        1000.0,
        1000.0,
        vec![ring(MAX_VERTICES_PER_OBSTACLE + 1, 500.0)],
    );
    let m = bad_link_message(&encode_link(&big, &ViewSettings::default()));
    assert!(m.contains("per obstacle"), "{m}");

    let split = scene_with(
        1000.0,
        1000.0,
        vec![
            ring(MAX_VERTICES / 2, 250.0),
            ring(MAX_VERTICES / 2 + 1, 750.0),
        ],
    );
    let m = bad_link_message(&encode_link(&split, &ViewSettings::default()));
    assert!(
        m.contains(&MAX_VERTICES.to_string()) && m.contains("in all"),
        "{m}"
    );

    // Right at the limits is fine.
    let at = scene_with(1000.0, 1000.0, vec![ring(MAX_VERTICES, 500.0)]);
    assert!(decode_link(&encode_link(&at, &ViewSettings::default())).is_ok());
    assert!(turnpath::scene::link::check_limits(&split).is_err());
    assert!(turnpath::scene::link::check_limits(&at).is_ok());
    // The counts alone (what the page asks before writing a big map's JSON) say the same.
    use turnpath::scene::link::check_counts;
    let counts = |s: &turnpath::scene::Scene| -> Vec<usize> {
        s.obstacles.iter().map(|o| o.vertex_count()).collect()
    };
    for s in [&big, &split] {
        let m = check_counts(counts(s).into_iter()).unwrap_err().to_string();
        assert_eq!(
            m,
            turnpath::scene::link::check_limits(s)
                .unwrap_err()
                .to_string()
        );
    }
    assert!(check_counts(counts(&at).into_iter()).is_ok());
    assert!(check_counts(vec![3; MAX_OBSTACLES + 1].into_iter()).is_err());
}

#[test]
fn detection_options_past_the_shared_limits_are_refused_naming_the_field() {
    // The link decoder checks with DetectOptions::validate, as scene JSON and the CLI do,
    // so a link cannot carry a k that every later re-detection would refuse.
    let over = DetectOptions::K_MAX + 1;
    let view = ViewSettings {
        detect: DetectOptions {
            k: over,
            ..DetectOptions::default()
        },
        ..ViewSettings::default()
    };
    let m = bad_link_message(&encode_link(&table2_stars(), &view));
    assert!(
        m.starts_with("k is ") && m.contains(&over.to_string()),
        "{m}"
    );
    assert!(m.contains(&DetectOptions::K_MAX.to_string()), "{m}");
    let wide = ViewSettings {
        detect: DetectOptions {
            radius: DetectOptions::RADIUS_MAX + 1,
            ..DetectOptions::default()
        },
        ..ViewSettings::default()
    };
    let m = bad_link_message(&encode_link(&table2_stars(), &wide));
    assert!(m.starts_with("radius is "), "{m}");
    // At the limit the link opens.
    let at = ViewSettings {
        detect: DetectOptions {
            k: DetectOptions::K_MAX,
            ..DetectOptions::default()
        },
        ..ViewSettings::default()
    };
    let (_, back) = decode_link(&encode_link(&table2_stars(), &at)).expect("k at the limit");
    assert_eq!(back.detect.k, DetectOptions::K_MAX);
    // The view JSON names it the same way.
    let e = ViewSettings::from_json(&format!(r#"{{"detect":{{"k":{over}}}}}"#))
        .expect_err("k over the limit");
    assert!(e.to_string().contains("detect.k"), "{e}");
}

#[test]
fn decoded_maps_are_validated_like_scene_json() {
    // A two-vertex obstacle encodes, but the link is refused when opened.
    let bad = scene_with(320.0, 240.0, vec![vec![pt(1.0, 1.0), pt(5.0, 5.0)]]);
    let m = bad_link_message(&encode_link(&bad, &ViewSettings::default()));
    assert!(m.contains("not valid") && m.contains("obstacles[0]"), "{m}");
}

#[test]
fn scene_json_survives_a_link() {
    let json = r#"{"version":1,"width":1024,"height":768,"start":[10.5,20.25],"goal":[1000,700],
        "obstacles":[[[100,100],[200,100.5],[150,180]],[[400,400],[500,400],[500,500],[400,500]]],
        "convexify":false,"margin":3.5,"visibility":"paper","search":"modified"}"#;
    let scene = Scene::from_json(json).expect("planner reads it");
    let (back, _) = decode_link(&encode_link(&scene, &ViewSettings::default())).expect("decodes");
    assert_eq!(back, scene);
    assert_eq!(back.to_json(), scene.to_json());
    assert_eq!(Scene::from_json(&back.to_json()).expect("re-reads"), scene);
}

#[cfg(target_arch = "wasm32")]
#[test]
fn wasm_functions_round_trip_json() {
    let scene_json = r#"{"width":320,"height":240,"start":[10,10],"goal":[300,200],"obstacles":[[[100,100],[150,100],[125,160]]]}"#;
    let ui_json = r#"{"layers":{"labels":true},"detect":{"k":5},"fromImage":true}"#;
    let link = match turnpath::wasm::encode_link(scene_json, ui_json) {
        Ok(link) => link,
        Err(_) => panic!("encode_link refused a valid scene"),
    };
    let out = match turnpath::wasm::decode_link(&format!("#{link}")) {
        Ok(out) => out,
        Err(_) => panic!("decode_link refused its own link"),
    };
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["scene"]["goal"][0].as_f64(), Some(300.0));
    assert_eq!(v["scene"]["obstacles"][0][2][1].as_f64(), Some(160.0));
    assert_eq!(v["ui"]["layers"]["labels"], true);
    assert_eq!(v["ui"]["detect"]["k"], 5);
    assert_eq!(v["ui"]["fromImage"], true);
    assert!(turnpath::wasm::decode_link("#v4.AAAA").is_err());
    assert!(turnpath::wasm::encode_link("{}", "{}").is_err());
}

#[test]
fn the_error_message_reads_as_a_sentence() {
    let e = decode_link("#v4.AAAA").expect_err("refused");
    let text = e.to_string();
    assert!(
        text.starts_with("this share link cannot be opened: it was made by a newer turnpath"),
        "{text}"
    );
}

// ---- properties (native only) ---------------------------------------------------------------

#[cfg(not(target_arch = "wasm32"))]
#[path = "link/properties.rs"]
mod properties;

#[test]
fn y_up_and_units_ride_in_the_link() {
    let base = Scene::from_json(include_str!("data/figure9.json")).unwrap();
    let plain = encode_link(&base, &ViewSettings::default());
    for (units, y_up) in [
        (Some("paper"), true),
        (Some("m"), false),
        (None, true),
        (Some("ft²"), true),
    ] {
        let mut s = base.clone();
        s.units = units.map(String::from);
        s.y_up = y_up;
        let link = encode_link(&s, &ViewSettings::default());
        assert_ne!(link, plain);
        let (back, _) = decode_link(&format!("#{link}")).unwrap();
        assert_eq!(back, s, "{units:?} {y_up}");
    }
    // A map without them encodes as before and decodes without them.
    let (back, _) = decode_link(&format!("#{plain}")).unwrap();
    assert_eq!((back.units, back.y_up), (None, false));
}
