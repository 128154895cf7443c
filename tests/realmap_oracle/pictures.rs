//! Map pictures (RGBA, as the CLI and the app decode them) read by
//! `turnpath::scene::picture`, planned against the closed-pinch oracle at simplification 0
//! (exact) and the default (within 2%): three grey levels, RGB with a grey unknown band,
//! antialiased 1-px walls, dashed walls, rooms in rooms, a YAML with `negate`.

use super::*;

/// `scene` planned from `s` to `g`.
fn plan_from(scene: &Scene, s: [f64; 2], g: [f64; 2]) -> Plan {
    let mut scene = scene.clone();
    scene.start = pt(s[0], s[1]);
    scene.goal = pt(g[0], g[1]);
    plan(&scene)
}

/// The oracle's mask of a picture, from map_server's rule written out here: occupancy
/// p = (765 − (r + g + b))/765 (the channel average's (255 − grey)/255), free only when
/// p < 0.196, i.e. r + g + b ≥ 616 (grey ≥ 206); unknown and occupied block.
fn picture_mask(rgba: &[u8]) -> Vec<u8> {
    rgba.chunks_exact(4)
        .map(|px| ((px[0] as u32 + px[1] as u32 + px[2] as u32) < 616) as u8)
        .collect()
}

/// Read `rgba` as `read_picture` does (it must choose a map by itself), and check spread
/// pairs of open pixels against the oracle at simplification 0 (exact) and the default.
fn check_picture(name: &str, rgba: &[u8], w: usize, h: usize, k: usize) -> Tally {
    use turnpath::detect::DetectOptions;
    use turnpath::scene::picture::read_picture;
    let b = picture_mask(rgba);
    let read = |tol: f64| {
        let opts = DetectOptions {
            simplify: tol,
            ..DetectOptions::default()
        };
        read_picture(rgba, w as u32, h as u32, &opts, None).unwrap()
    };
    let first = read(0.0);
    assert!(
        first.reading.map,
        "{name}: read as a photo ({})",
        first.reading.reason
    );
    assert!(first.scene.is_map() && !first.scene.convexify && first.scene.bounded);
    // The ends it chose are on free floor.
    for e in [first.scene.start, first.scene.goal] {
        assert_eq!(
            b[e.y as usize * w + e.x as usize],
            0,
            "{name}: end {e:?} blocked"
        );
    }
    let o = Oracle::new(&b, w, h, Pinch::Closed);
    let open = open_pixels(&b, w, h);
    assert!(!open.is_empty(), "{name}: no open pixel");
    let step = open.len().div_ceil(k).max(1);
    let picks: Vec<usize> = open.iter().step_by(step).copied().collect();
    let scenes = [
        (0.0, first.scene),
        (SIMPLIFY_PX_DEFAULT, read(SIMPLIFY_PX_DEFAULT).scene),
    ];
    let mut t = Tally::default();
    for (i, &a) in picks.iter().enumerate() {
        for &c in &picks[i + 1..] {
            let (s, g) = (centre(a, w), centre(c, w));
            let plan_at =
                |tol: f64| plan_from(&scenes.iter().find(|x| x.0 == tol).unwrap().1, s, g);
            check_plans(&o, s, g, &[0.0, SIMPLIFY_PX_DEFAULT], &plan_at, &mut t);
        }
    }
    t
}

/// A mask painted as RGBA: `paint(x, y, blocked)` gives each pixel's colour.
fn paint(b: &[u8], w: usize, paint: &dyn Fn(usize, usize, bool) -> [u8; 4]) -> Vec<u8> {
    (0..b.len())
        .flat_map(|i| paint(i % w, i / w, b[i] != 0))
        .collect()
}

#[test]
fn pictures_with_map_features_plan_as_the_oracle() {
    let (w, h) = (46usize, 34usize);
    for seed in [3u64, 8, 21] {
        let b = room_map(w, h, seed, ORACLE_ROOMS);
        // Three grey levels, as map_server writes them; the unknown band (if any) at 205.
        let three = paint(&b, w, &|x, _, bl| {
            let g = if !bl {
                254
            } else if x >= w - w / 6 {
                205
            } else {
                0
            };
            [g, g, g, 255]
        });
        let t = check_picture("3-level", &three, w, h, 8);
        assert!(t.pairs > 0, "{t:?}");
        // RGB: blue walls, off-white floor, a grey unknown band; alpha 255.
        let rgb = paint(&b, w, &|x, y, bl| match (bl, x >= w - w / 6) {
            (false, _) => [250, 252, 246 - (y % 3) as u8, 255],
            (true, true) => [200, 205, 210, 255],
            (true, false) => [30, 60, 160, 255],
        });
        check_picture("RGB + grey band", &rgb, w, h, 8);
    }
}

#[test]
fn antialiased_thin_and_dashed_walls_and_rooms_in_rooms_plan_as_the_oracle() {
    use turnpath::raster::{render_polygons, DARK, WHITE};
    let (w, h) = (48u32, 36u32);
    let rect =
        |x0: f64, y0: f64, x1: f64, y1: f64| vec![pt(x0, y0), pt(x1, y0), pt(x1, y1), pt(x0, y1)];
    // A frame, 1-px walls at fractional places (antialiased: grey fringes), a diagonal
    // 1-px wall, a dashed wall (1-px dashes, 1-px gaps), a room in a room with an island.
    let mut walls = vec![
        rect(0.0, 0.0, 48.0, 1.0),
        rect(0.0, 35.0, 48.0, 36.0),
        rect(0.0, 0.0, 1.0, 36.0),
        rect(47.0, 0.0, 48.0, 36.0),
        rect(15.4, 1.0, 16.2, 20.0),
        vec![
            pt(20.0, 30.0),
            pt(30.7, 22.0),
            pt(31.5, 22.6),
            pt(20.8, 30.6),
        ],
        // The outer room (walls 1 px) and its inner room with a pillar.
        rect(30.0, 3.0, 45.0, 4.0),
        rect(30.0, 18.0, 45.0, 19.0),
        rect(30.0, 3.0, 31.0, 19.0),
        rect(44.0, 3.0, 45.0, 10.0),
        rect(34.0, 7.0, 41.0, 7.6),
        rect(34.0, 14.3, 41.0, 15.0),
        rect(34.0, 7.0, 34.5, 15.0),
        rect(40.4, 7.0, 41.0, 15.0),
        rect(37.0, 10.0, 38.0, 11.0),
    ];
    for k in 0..8 {
        let x = 2.0 + 2.0 * k as f64;
        walls.push(rect(x, 25.0, x + 1.0, 26.0));
    }
    let rgba = render_polygons(&walls, w, h, DARK, WHITE, true);
    let levels: std::collections::BTreeSet<u8> = rgba.chunks_exact(4).map(|p| p[0]).collect();
    assert!(
        levels.len() > 3,
        "antialiased: {} grey levels",
        levels.len()
    );
    let t = check_picture(
        "antialiased, dashed, rooms in rooms",
        &rgba,
        w as usize,
        h as usize,
        12,
    );
    assert!(t.reachable > 0, "{t:?}");
    // The inner room is closed (its 0.5-px walls block whole pixels), the outer one open.
    let b = picture_mask(&rgba);
    let o = Oracle::new(&b, w as usize, h as usize, Pinch::Closed);
    let read = turnpath::scene::picture::read_picture(
        &rgba,
        w,
        h,
        &turnpath::detect::DetectOptions::default(),
        None,
    )
    .unwrap();
    let mut t = Tally::default();
    for (s, g) in [([35.5, 12.5], [5.5, 5.5]), ([32.5, 16.5], [5.5, 5.5])] {
        let plan_at = |_: f64| plan_from(&read.scene, s, g);
        check_plans(&o, s, g, &[SIMPLIFY_PX_DEFAULT], &plan_at, &mut t);
    }
    assert_eq!(t.reachable, 1, "{t:?}: only the outer room is reachable");
}

#[test]
fn a_yaml_with_a_picture_reads_negate_and_its_thresholds() {
    use turnpath::detect::DetectOptions;
    use turnpath::scene::picture::read_picture;
    use turnpath::scene::ros::parse_yaml;
    let (w, h) = (40usize, 30usize);
    let b = room_map(w, h, 5, ORACLE_ROOMS);
    // negate: white is occupied; grey 120 is p = 0.47, between the YAML's thresholds
    // (0.3, 0.8): unknown, blocked. So free is dark (p < 0.3: grey < 76.5).
    let rgba = paint(&b, w, &|x, _, bl| {
        let g = if !bl {
            20
        } else if x % 7 == 0 {
            120
        } else {
            250
        };
        [g, g, g, 255]
    });
    let yaml = parse_yaml(
        "image: m.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.8\nfree_thresh: 0.3\n",
    )
    .unwrap();
    let read = read_picture(
        &rgba,
        w as u32,
        h as u32,
        &DetectOptions::default(),
        Some(&yaml),
    )
    .unwrap();
    let s = &read.scene;
    assert!(read.reading.map && s.is_map());
    assert_eq!(
        (s.units.as_deref(), s.px_per_unit, s.scale_m_per_px),
        (Some("m"), Some(10.0), Some(0.1))
    );
    // The oracle's mask by the YAML's rule, written out: p = grey/255 < 0.3 is free.
    let mask: Vec<u8> = rgba
        .chunks_exact(4)
        .map(|px| (px[0] as f64 / 255.0 >= 0.3) as u8)
        .collect();
    assert_eq!(mask, b, "the painting keeps the mask");
    let o = Oracle::new(&mask, w, h, Pinch::Closed);
    let open = open_pixels(&mask, w, h);
    let mut t = Tally::default();
    for (i, &a) in open
        .iter()
        .step_by(open.len().div_ceil(6).max(1))
        .enumerate()
    {
        for &c in open
            .iter()
            .skip(i * 7 + 3)
            .step_by(open.len().div_ceil(4).max(1))
        {
            let (s0, g0) = (centre(a, w), centre(c, w));
            let plan_at = |_: f64| plan_from(&read.scene, s0, g0);
            check_plans(&o, s0, g0, &[SIMPLIFY_PX_DEFAULT], &plan_at, &mut t);
        }
    }
    assert!(t.pairs > 4, "{t:?}");
}
