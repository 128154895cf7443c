//! Share-link properties over random scenes and bytes (native only: proptest), a module of
//! tests/link.rs.

use super::*;
use proptest::prelude::*;

fn point() -> impl Strategy<Value = Point> {
    (-50_000i64..150_000, -50_000i64..150_000)
        .prop_map(|(x, y)| pt(x as f64 / 100.0 + 0.003, y as f64 / 100.0))
}

fn vehicle() -> impl Strategy<Value = Vehicle> {
    // Valid vehicles only (decode validates): tread below r·cot(φmax), and 0 or at
    // least the 1 mm the numeric contract allows.
    (
        0.1f64..5.0,
        0.0f64..0.9,
        1.0f64..60.0,
        0.5f64..6.0,
        0.3f64..3.0,
        1.0f64..180.0,
    )
        .prop_map(
            |(wheelbase_m, tread_share, max_steer_deg, length_m, width_m, turn_angle_deg)| {
                Vehicle {
                    wheelbase_m,
                    tread_m: if tread_share < 0.01 {
                        0.0
                    } else {
                        (tread_share * wheelbase_m / max_steer_deg.to_radians().tan()).max(0.001)
                    },
                    max_steer_deg,
                    length_m,
                    width_m,
                    turn_angle_deg,
                }
            },
        )
}

prop_compose! {
    fn scene()(
        size in (1.0f64..4000.0, 1.0f64..4000.0),
        start in point(), goal in point(),
        obstacles in prop::collection::vec(prop::collection::vec(point(), 3..30), 0..12),
        flags in any::<[bool; 6]>(),
        margin in prop::option::of(0.0f64..100.0),
        vehicle in prop::option::of(vehicle()),
        scale in prop::option::of(1e-4f64..1.0),
    ) -> Scene {
        Scene {
            width: size.0, height: size.1, start, goal,
            obstacles: obstacles.into_iter().map(Polygon::from).collect(), bounded: flags[5], convexify: flags[0], smooth: flags[1],
            visibility: if flags[2] { VisibilityMethod::Paper } else { VisibilityMethod::Exact },
            search: if flags[3] { SearchMethod::Modified } else { SearchMethod::Dijkstra },
            margin: if flags[4] { margin.map(|m| (m * 4.0).round() / 4.0) } else { margin },
            vehicle, scale_m_per_px: scale, map: false, px_per_unit: None, known: None, units: None, y_up: false,
            frame: None,
        }
    }
}

prop_compose! {
    fn view()(
        layers in 0u16..(1 << 11), k in 1usize..20, c in 0.01f64..4.0, radius in 0usize..30,
        tb in prop::option::of(0usize..100_000), manual in prop::option::of(any::<u8>()),
        light in any::<bool>(), raw in any::<bool>(), from_image in any::<bool>(),
    ) -> ViewSettings {
        ViewSettings {
            layers: Layers(layers),
            detect: DetectOptions {
                k, c, radius, tb,
                threshold: manual.map_or(ThresholdMode::Otsu, ThresholdMode::Manual),
                polarity: if light { Polarity::Light } else { Polarity::Dark },
                raw,
                ..DetectOptions::default()
            },
            from_image,
        }
    }
}

fn quantised(mut s: Scene) -> Scene {
    let q = |v: f64| (v * 100.0).round() / 100.0;
    s.width = q(s.width);
    s.height = q(s.height);
    s.start = pt(q(s.start.x), q(s.start.y));
    s.goal = pt(q(s.goal.x), q(s.goal.y));
    for p in s.obstacles.iter_mut().flat_map(|o| &mut o.exterior) {
        *p = pt(q(p.x), q(p.y));
    }
    s
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_scenes_round_trip_after_quantisation(scene in scene(), view in view()) {
        let link = encode_link(&scene, &view);
        let (back, back_view) = decode_link(&link).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(&back, &quantised(scene));
        prop_assert_eq!(&back_view, &view);
        prop_assert_eq!(encode_link(&back, &back_view), link);
    }

    #[test]
    fn decode_never_panics_on_random_strings(text in ".{0,300}") {
        let _ = decode_link(&text);
        let _ = decode_link(&format!("#v1.{text}"));
    }

    #[test]
    fn decode_never_panics_on_random_base64(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let _ = decode_link(&format!("#v1.{}", base64url(&bytes)));
    }

    #[test]
    fn decode_never_panics_on_random_inflated_bodies(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        // Valid zlib around random bits: this reaches the body parser.
        let _ = decode_link(&zlib_link(&bytes));
    }

    #[test]
    fn decode_never_panics_on_mutated_links(
        scene in scene(), at in any::<prop::sample::Index>(), byte in any::<u8>(), cut in any::<bool>()
    ) {
        let link = encode_link(&scene, &ViewSettings::default());
        let packed_len = link.len();
        let i = at.index(packed_len);
        let mut bytes = link.into_bytes();
        if cut { bytes.truncate(i) } else { bytes[i] = byte }
        let text = String::from_utf8_lossy(&bytes);
        let _ = decode_link(&text);
    }
}
