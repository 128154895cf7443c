use super::*;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

#[test]
fn zigzag_round_trips_extremes() {
    for v in [0, 1, -1, 63, -64, i64::MAX, i64::MIN] {
        assert_eq!(unzigzag(zigzag(v)), v);
    }
    assert_eq!(zigzag(-1), 1);
    assert_eq!(zigzag(1), 2);
}

#[test]
fn exp_golomb_round_trips_and_has_the_predicted_length() {
    let values = [
        0u64,
        1,
        2,
        3,
        7,
        8,
        1000,
        u32::MAX as u64,
        u64::MAX - 1,
        u64::MAX,
    ];
    for k in [0u32, 1, 4, 10, 40, 63] {
        let mut w = BitWriter::default();
        let mut bits = 0;
        for &v in &values {
            w.exp_golomb(v, k);
            bits += exp_golomb_len(v, k);
        }
        assert_eq!(w.bytes.len() as u64, bits.div_ceil(8));
        let mut r = BitReader {
            bytes: &w.bytes,
            pos: 0,
        };
        for &v in &values {
            assert_eq!(r.exp_golomb(k).unwrap(), v, "k = {k}");
        }
        r.finish().unwrap();
    }
}

#[test]
fn decimals_are_exact() {
    for x in [
        0.0,
        1.5,
        0.75,
        2.47,
        25.0,
        -3.25,
        1e-9,
        std::f64::consts::PI,
        123456.789,
    ] {
        let mut w = BitWriter::default();
        w.decimal(x);
        let mut r = BitReader {
            bytes: &w.bytes,
            pos: 0,
        };
        assert_eq!(r.decimal().unwrap().to_bits(), x.to_bits(), "{x}");
    }
    assert_eq!(short_decimal(1.5), Some((1, 15)));
    assert_eq!(short_decimal(std::f64::consts::PI), None);
}

#[test]
fn base64url_round_trips_every_length() {
    let data: Vec<u8> = (0..=255u8).collect();
    for len in 0..20 {
        let text = base64url_encode(&data[..len]);
        assert!(!text.contains('='));
        assert_eq!(base64url_decode(&text).unwrap(), &data[..len]);
    }
    assert_eq!(base64url_encode(b"\xfb\xff"), "-_8");
}

#[test]
fn percent_decoding() {
    assert_eq!(percent_decode("v1.a%2Db").unwrap(), "v1.a-b");
    assert!(percent_decode("v1.%zz").is_err());
    assert!(percent_decode("v1.%2").is_err());
    assert!(percent_decode("v1.%+1").is_err());
    assert!(percent_decode("%ff%fe").is_err());
    assert_eq!(percent_decode("%C3%A9").unwrap(), "é");
}

/// The body of an empty 320×240 scene with default settings, up to the obstacle count.
fn header() -> BitWriter {
    let mut w = BitWriter::default();
    for _ in 0..8 {
        w.bit(false);
    }
    w.bits(Layers::default().0 as u128, LAYER_COUNT);
    w.exp_golomb(4, 2);
    w.decimal(1.0);
    w.exp_golomb(6, 2);
    for _ in 0..4 {
        w.bit(false);
    }
    w.exp_golomb(99, 0); // unit 1 px
    for v in [320, 240, 1, 1, 300, 200] {
        w.signed(v, 10);
    }
    w
}

fn read(w: &BitWriter) -> Result<(Scene, ViewSettings), Error> {
    read_body(&w.bytes, 1)
}

#[test]
fn declared_counts_are_checked_before_allocating() {
    let mut w = header();
    w.exp_golomb(0, 2);
    let (scene, _) = read(&w).unwrap();
    assert_eq!(
        (scene.width, scene.height, scene.goal),
        (320.0, 240.0, pt(300.0, 200.0))
    );

    let mut w = header();
    w.exp_golomb(1 << 60, 2);
    let e = read(&w).unwrap_err().to_string();
    assert!(e.contains("at most 2000"), "{e}");

    let mut w = header();
    w.exp_golomb(1, 2);
    w.exp_golomb(u64::MAX, 2);
    let e = read(&w).unwrap_err().to_string();
    assert!(e.contains("per obstacle"), "{e}");

    // Many obstacles each declaring many vertices: the running total is checked.
    let mut w = header();
    w.exp_golomb(3, 2);
    w.exp_golomb(6000, 2);
    let e = read(&w).unwrap_err().to_string();
    assert!(e.contains("damaged"), "{e}"); // runs out of bits long before the total
    let mut w = header();
    w.exp_golomb(2, 2);
    w.exp_golomb(6000, 2);
    w.bits(0, 12);
    for _ in 0..6000 {
        w.exp_golomb(0, 0);
        w.exp_golomb(0, 0);
    }
    w.exp_golomb(6000, 2);
    let e = read(&w).unwrap_err().to_string();
    assert!(e.contains("at most 10000 in all"), "{e}");
}

#[test]
fn coordinates_beyond_the_range_and_trailing_data_are_refused() {
    let mut w = header();
    w.exp_golomb(1, 2);
    w.exp_golomb(1, 2);
    w.bits(0, 12);
    w.exp_golomb(zigzag(i64::MAX), 0);
    w.exp_golomb(0, 0);
    assert!(read(&w).unwrap_err().to_string().contains("beyond"));

    let mut w = header();
    w.exp_golomb(0, 2);
    w.bits(0xff, 8);
    assert!(read(&w).unwrap_err().to_string().contains("extra data"));
}

#[test]
fn layer_json_keys_follow_the_bit_order() {
    for (i, (key, bit)) in LAYER_KEYS.iter().enumerate() {
        assert_eq!(*bit, 1 << i);
        let only = ViewSettings {
            layers: Layers(*bit),
            ..Default::default()
        };
        let json: serde_json::Value = serde_json::from_str(&only.to_json()).unwrap();
        let on: Vec<&str> = LAYER_KEYS
            .iter()
            .filter(|(k, _)| json["layers"][k] == serde_json::Value::Bool(true))
            .map(|(k, _)| *k)
            .collect();
        assert_eq!(on, [*key]);
    }
}

#[test]
fn the_map_marker_and_px_per_unit_survive_a_link_and_old_links_stay() {
    let text = r#"{"version":3,"start":[1,1],"goal":[9,9],"obstacles":[[[3,3],[6,3],[6,6]]],
      "map":true,"convexify":false,"units":"cell","px_per_unit":2}"#;
    let scene = Scene::from_json(text).unwrap();
    let link = encode_link(&scene, &ViewSettings::default());
    assert!(link.starts_with(LINK_PREFIX_V3), "{link}");
    let (back, _) = decode_link(&link).unwrap();
    assert_eq!(back, scene);
    assert!(back.is_map() && back.px_per_unit == Some(2.0));
    // px_per_unit alone, with a label unit.
    let mut t = scene.clone();
    t.map = false;
    t.px_per_unit = Some(20.0);
    t.units = Some("m".into());
    assert_eq!(
        decode_link(&encode_link(&t, &ViewSettings::default()))
            .unwrap()
            .0,
        t
    );
    // Without them the link is v2 (or v1) exactly as before, and reads as no map.
    t.px_per_unit = None;
    let old = encode_link(&t, &ViewSettings::default());
    assert!(old.starts_with(LINK_PREFIX_V2), "{old}");
    let (back, _) = decode_link(&old).unwrap();
    assert!(!back.map && back.px_per_unit.is_none());
}

#[test]
fn a_ros_maps_frame_and_known_box_survive_a_link_and_older_v3_links_decode() {
    let text = r#"{"version":3,"width":40,"height":30,"start":[1.5,1.5],"goal":[30.5,20.5],
      "obstacles":[[[10,10],[20,10],[20,20],[10,20]]],"map":true,"bounded":true,"convexify":false,
      "units":"m","px_per_unit":20,"known":[2,3,38,29],
      "frame":{"origin":[-10.05,-7.5,0.25],"resolution":0.05,"height_px":30}}"#;
    let scene = Scene::from_json(text).unwrap();
    let link = encode_link(&scene, &ViewSettings::default());
    assert!(link.starts_with(LINK_PREFIX_V3), "{link}");
    let (back, _) = decode_link(&link).unwrap();
    assert_eq!(back, scene);
    assert_eq!(back.frame.unwrap().origin, [-10.05, -7.5, 0.25]);
    // Without the presentation extension (no units) the map extension still reads.
    let mut bare = scene.clone();
    bare.units = None;
    let (back, _) = decode_link(&encode_link(&bare, &ViewSettings::default())).unwrap();
    assert_eq!(back, bare);
    // Frame alone, known alone.
    let mut only = scene.clone();
    only.known = None;
    assert_eq!(
        decode_link(&encode_link(&only, &ViewSettings::default()))
            .unwrap()
            .0,
        only
    );
    only.frame = None;
    only.known = scene.known;
    assert_eq!(
        decode_link(&encode_link(&only, &ViewSettings::default()))
            .unwrap()
            .0,
        only
    );
    // Links the build before the frame wrote (the same map with and without units): they
    // decode as before, with no frame; and without a frame or box a link is byte-for-byte
    // what that build wrote.
    let mut old = scene.clone();
    (old.frame, old.known) = (None, None);
    old.start = crate::geom::pt(1.5, 1.5);
    for (link, units) in [
        (
            "v3.eNpjiNPg02CcsqBfQIrZfcXSAAU-Ru8eRu_a5q4EAGDhB84",
            Some("m"),
        ),
        ("v3.eNpjiNPg02CcsqBfQIrZfcXSAAU-Ru8eRu_a5gYAWQkHZA", None),
    ] {
        old.units = units.map(String::from);
        let (back, _) = decode_link(link).unwrap();
        assert_eq!(back, old);
        assert_eq!(encode_link(&old, &ViewSettings::default()), link);
    }
    // A damaged frame (resolution 0) is refused.
    let mut bad = scene.clone();
    bad.frame.as_mut().unwrap().resolution = 0.0;
    assert!(decode_link(&encode_link(&bad, &ViewSettings::default())).is_err());
}
