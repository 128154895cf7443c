use super::*;
use crate::geom::pt;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

#[test]
fn cleaning_drops_repeats_and_collinear() {
    let p = vec![
        pt(0.0, 0.0),
        pt(0.0, 2.0),
        pt(0.0, 2.0),
        pt(2.0, 2.0),
        pt(2.0, 1.0),
        pt(2.0, 0.0),
        pt(1.0, 0.0),
        pt(0.0, 0.0),
    ];
    let c = clean_polygon(&p);
    assert_eq!(
        c,
        vec![pt(0.0, 0.0), pt(0.0, 2.0), pt(2.0, 2.0), pt(2.0, 0.0)]
    );
    assert!(signed_area2(&c) < 0.0); // orientation kept
    assert_eq!(convexify_polygon(&p), c);
    assert!(clean_polygon(&[pt(0.0, 0.0), pt(1.0, 1.0), pt(2.0, 2.0)]).len() < 3);
}

#[test]
fn convex_inputs_take_the_hull_the_hull_routine_gives() {
    // Both orientations, every starting vertex, a star (all turns one way, not
    // convex), a concave dart and a polygon with two points on one vertical.
    let ccw = vec![
        pt(0.0, 0.0),
        pt(4.0, -1.0),
        pt(6.0, 2.0),
        pt(3.0, 5.0),
        pt(0.0, 3.0),
    ];
    let star: Vec<Point> = (0..5)
        .map(|k| {
            let a = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
            pt(10.0 * a.cos(), 10.0 * a.sin())
        })
        .collect();
    let dart = vec![pt(0.0, 0.0), pt(4.0, 2.0), pt(0.0, 4.0), pt(1.0, 2.0)];
    let upright = vec![pt(0.0, 0.0), pt(2.0, 0.0), pt(2.0, 2.0), pt(0.0, 2.0)];
    for base in [ccw, upright] {
        for rev in [false, true] {
            for r in 0..base.len() {
                let mut p = base.clone();
                if rev {
                    p.reverse();
                }
                p.rotate_left(r);
                assert_eq!(hull_of_strictly_convex(&p), Some(convex_hull(&p)), "{p:?}");
            }
        }
    }
    assert_eq!(hull_of_strictly_convex(&star), None);
    assert_eq!(convexify_polygon(&star), convex_hull(&star));
    assert_eq!(hull_of_strictly_convex(&dart), None);
    assert_eq!(convexify_polygon(&dart), convex_hull(&dart));
}

#[test]
fn bands_that_touch_merge_until_stable() {
    let sq = |x: f64| vec![pt(x, 0.0), pt(x + 1.0, 0.0), pt(x + 1.0, 1.0), pt(x, 1.0)];
    // Gaps of 2: margin 0.9 keeps them apart, margin 1 makes the bands touch.
    let input = vec![sq(0.0), sq(3.0), sq(6.0), sq(20.0)];
    assert_eq!(build_obstacles(&input, true, 0.9).polygons.len(), 4);
    let o = build_obstacles(&input, true, 1.0);
    assert_eq!(o.sources, vec![vec![0, 1, 2], vec![3]]);
    assert_eq!(o.polygons[0].exterior.len(), 4);
    // Concave mode keeps them apart (the union is avoided exactly).
    assert_eq!(build_obstacles(&input, false, 1.0).polygons.len(), 4);
}

#[test]
fn kept_pieces_build_what_a_fresh_build_does() {
    // A run of edits (an obstacle moved onto or off its neighbours, a vertex dragged
    // inward or out, a wall with no area, obstacles added and dropped, the margin
    // changed): each build that keeps pieces equals a fresh build of the same input.
    let mut next = crate::geom::lcg(3);
    let mut input: Vec<Ring> = (0..16)
        .map(|i| {
            let (x, y) = (10.0 * (i % 4) as f64, 10.0 * (i / 4) as f64);
            vec![
                pt(x, y),
                pt(x + 4.0, y),
                pt(x + 4.0, y + 3.0),
                pt(x + 1.0, y + 4.0),
            ]
        })
        .collect();
    let mut kept = KeptPieces::default();
    let mut margin = 1.0;
    for step in 0..300 {
        let i = next(input.len() as u64) as usize;
        let (dx, dy) = (next(9) as f64 - 4.0, next(9) as f64 - 4.0);
        match next(6) {
            0 => input[i]
                .iter_mut()
                .for_each(|p| *p = pt(p.x + dx, p.y + dy)),
            1 | 2 => input[i][0] = pt(input[i][0].x + dx, input[i][0].y + dy),
            3 => input[i] = vec![pt(dx, dy), pt(dx + 3.0, dy), pt(dx + 6.0, dy)],
            4 if input.len() > 4 => drop(input.remove(i)),
            4 => input.push(input[i].iter().map(|p| pt(p.x + 2.0, p.y)).collect()),
            _ => margin = [0.0, 1.0, 2.5][next(3) as usize],
        }
        let polygons: Vec<Polygon> = input.iter().cloned().map(Polygon::from).collect();
        let a = build_obstacles_kept(&polygons, true, margin, &mut kept);
        let b = build_obstacles(&input, true, margin);
        assert_eq!(
            (&a.polygons, &a.inflated, &a.sources, &a.band_of),
            (&b.polygons, &b.inflated, &b.sources, &b.band_of),
            "step {step}"
        );
        assert_eq!(a.convex, b.convex);
    }
    // Without convexify (or with holes) nothing is kept and the build is the plain one.
    let polygons: Vec<Polygon> = input.iter().cloned().map(Polygon::from).collect();
    let a = build_obstacles_kept(&polygons, false, margin, &mut kept);
    assert_eq!(a.inflated, build_obstacles(&input, false, margin).inflated);
    assert!(kept.input.is_empty());
}

#[test]
fn the_tangle_check_alone_finds_what_the_whole_build_finds() {
    use crate::stages::nonzero::MAX_SELF_CROSSINGS;
    // A zigzag across a thin bar crossing it past the limit, the same with a few teeth
    // (read), a bow tie, a room wall (its rooms: not read), a square.
    let zigzag = |k: usize| {
        let mut ring = vec![pt(0.0, 10.0)];
        for i in 0..k {
            let x = 2.0 * i as f64 + 1.0;
            ring.extend([pt(x, 5.0), pt(x + 1.0, 15.0)]);
        }
        let end = 2.0 * k as f64 + 1.0;
        ring.extend([pt(end, 10.0), pt(end, 11.0), pt(0.0, 11.0)]);
        ring
    };
    let tangled = Polygon::from(zigzag(MAX_SELF_CROSSINGS / 2 + 2));
    let few = Polygon::from(zigzag(5));
    let bowtie = Polygon::from(vec![pt(0.0, 0.0), pt(4.0, 4.0), pt(4.0, 0.0), pt(0.0, 4.0)]);
    let square = |x: f64| vec![pt(x, 0.0), pt(x + 2.0, 0.0), pt(x + 2.0, 2.0), pt(x, 2.0)];
    let room = Polygon::new(
        vec![pt(50.0, 0.0), pt(60.0, 0.0), pt(60.0, 10.0), pt(50.0, 10.0)],
        vec![vec![
            pt(52.0, 2.0),
            pt(58.0, 2.0),
            pt(58.0, 8.0),
            pt(52.0, 8.0),
        ]],
    );
    let cases: Vec<Vec<Polygon>> = vec![
        vec![Polygon::from(square(80.0)), few.clone(), bowtie.clone()],
        vec![room.clone(), few.clone(), tangled.clone(), bowtie.clone()],
        vec![tangled.clone(), tangled.clone()],
        vec![
            Polygon::from(square(90.0)),
            room,
            Polygon::from(vec![pt(0.0, 0.0), pt(1.0, 1.0)]),
        ],
    ];
    let found: Vec<Option<usize>> = cases.iter().map(|c| first_tangled(c)).collect();
    assert_eq!(found, [None, Some(2), Some(0), None]);
    for c in &cases {
        assert_eq!(
            first_tangled(c),
            build_obstacles_with_holes(c, false, 0.0).tangled
        );
    }
}
