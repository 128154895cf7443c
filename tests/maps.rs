//! Real-map features, made here (not copied from anywhere): rooms joined by doors, 1-px and
//! dotted walls, staircase diagonals, an unknown band, laser spikes, specks, free space at
//! the image edge, islands in rooms in walls. Every map's obstacles must be exact: each
//! blocked pixel covered by some obstacle minus its holes, no ring edge through a blocked
//! pixel, rings that never cross, and (unsimplified) the blocked area exactly.

// Native only: proptest does not run under the wasm test runner (the planner and map
// code these exercise is covered in wasm by the planner and link suites).
#![cfg(not(target_arch = "wasm32"))]

use turnpath::detect::{DetectOptions, Detector, ImageKind};
use turnpath::geom::Point;
use turnpath::scene::movingai::parse_movingai;
use turnpath::scene::occupancy::{mask_obstacles, MapObstacles};
use turnpath::scene::ros::{parse_pgm, parse_yaml, ros_map};

#[path = "common/maps.rs"]
mod common_maps;
use common_maps::{convex_polygon, grid, polygon_mask, room_map, OUTLINE_ROOMS};

fn area2(p: &[Point]) -> f64 {
    (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            a.x * b.y - b.x * a.y
        })
        .sum()
}

fn inside(p: Point, poly: &[Point]) -> bool {
    let mut c = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            c = !c;
        }
    }
    c
}

fn covered(p: Point, m: &MapObstacles) -> bool {
    m.obstacles
        .iter()
        .any(|o| inside(p, &o.exterior) && !o.interiors.iter().any(|h| inside(p, h)))
}

/// Does segment a–b pass through the open unit square of pixel (x, y)?
fn crosses_pixel(a: Point, b: Point, x: usize, y: usize) -> bool {
    let (x0, y0, x1, y1) = (x as f64, y as f64, x as f64 + 1.0, y as f64 + 1.0);
    if a.x.max(b.x) <= x0 || a.x.min(b.x) >= x1 || a.y.max(b.y) <= y0 || a.y.min(b.y) >= y1 {
        return false;
    }
    let side = |px: f64, py: f64| (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
    let s = [side(x0, y0), side(x1, y0), side(x0, y1), side(x1, y1)];
    let (lo, hi) = s
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
    lo < 0.0 && hi > 0.0
}

fn rings(m: &MapObstacles) -> Vec<&Vec<Point>> {
    m.obstacles.iter().flat_map(|o| o.rings()).collect()
}

fn proper_cross(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o = |p: Point, q: Point, r: Point| (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    let (d1, d2, d3, d4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

/// The exactness checks; returns how many free pixels the simplification gave up.
fn check_exact(blocked: &[u8], w: usize, h: usize, m: &MapObstacles, simplified: bool) -> usize {
    // Blocked edge pixels reach one pixel out of the image (the edge is a wall); nothing
    // else lies off the map.
    let pad = 1.0;
    let at = |x: usize, y: usize| blocked[y * w + x] != 0;
    let edge_blocked = (0..w).filter(|&x| at(x, 0)).count()
        + (0..w).filter(|&x| at(x, h - 1)).count()
        + (0..h).filter(|&y| at(0, y)).count()
        + (0..h).filter(|&y| at(w - 1, y)).count()
        + [(0, 0), (w - 1, 0), (0, h - 1), (w - 1, h - 1)]
            .iter()
            .filter(|&&(x, y)| at(x, y))
            .count();
    for r in rings(m) {
        assert!(r.len() >= 3);
        for p in r {
            assert!(
                p.x >= -pad && p.y >= -pad && p.x <= w as f64 + pad && p.y <= h as f64 + pad,
                "{p:?} off the map"
            );
        }
        for i in 0..r.len() {
            let (a, b) = (r[i], r[(i + 1) % r.len()]);
            let (xa, xb) = (
                a.x.min(b.x).floor() as usize,
                (a.x.max(b.x).ceil() as usize).min(w),
            );
            let (ya, yb) = (
                a.y.min(b.y).floor() as usize,
                (a.y.max(b.y).ceil() as usize).min(h),
            );
            for y in ya..yb {
                for x in xa..xb {
                    assert!(
                        blocked[y * w + x] == 0 || !crosses_pixel(a, b, x, y),
                        "edge {a:?}–{b:?} cuts blocked pixel ({x}, {y})"
                    );
                }
            }
        }
    }
    let mut given_up = 0;
    for y in 0..h {
        for x in 0..w {
            let c = Point::new(x as f64 + 0.5, y as f64 + 0.5);
            let cov = covered(c, m);
            if blocked[y * w + x] != 0 {
                assert!(cov, "blocked pixel ({x}, {y}) is not inside an obstacle");
            } else if cov {
                assert!(simplified, "free pixel ({x}, {y}) is inside an obstacle");
                // Only pixels beside the blocked region are given up.
                let near = (y.saturating_sub(1)..(y + 2).min(h)).any(|yy| {
                    (x.saturating_sub(1)..(x + 2).min(w)).any(|xx| blocked[yy * w + xx] != 0)
                });
                assert!(near, "free pixel ({x}, {y}) given up far from any wall");
                // In part only: some edge crosses it (else it lies wholly inside).
                let part = rings(m)
                    .iter()
                    .any(|r| (0..r.len()).any(|i| crosses_pixel(r[i], r[(i + 1) % r.len()], x, y)));
                assert!(part, "free pixel ({x}, {y}) given up whole");
                given_up += 1;
            }
        }
    }
    // Rings never cross (they may touch at pixel corners).
    let all = rings(m);
    let edges: Vec<(Point, Point)> = all
        .iter()
        .flat_map(|r| (0..r.len()).map(move |i| (r[i], r[(i + 1) % r.len()])))
        .collect();
    for i in 0..edges.len() {
        for j in i + 1..edges.len() {
            let ((a, b), (c, d)) = (edges[i], edges[j]);
            assert!(!proper_cross(a, b, c, d), "{a:?}–{b:?} crosses {c:?}–{d:?}");
        }
    }
    if !simplified {
        let area: f64 = m.obstacles.iter().map(|o| -area2(&o.exterior)).sum::<f64>()
            - (m.obstacles.iter().flat_map(|o| &o.interiors))
                .map(|h| area2(h))
                .sum::<f64>();
        let frame = edge_blocked as f64;
        assert_eq!(
            area / 2.0,
            blocked.iter().filter(|&&b| b != 0).count() as f64 + frame
        );
    }
    given_up
}

fn check_both(blocked: &[u8], w: usize, h: usize) -> (MapObstacles, MapObstacles) {
    let exact = mask_obstacles(blocked, w, h, 0.0);
    check_exact(blocked, w, h, &exact, false);
    let simple = mask_obstacles(blocked, w, h, turnpath::detect::SIMPLIFY_PX_DEFAULT);
    check_exact(blocked, w, h, &simple, true);
    assert!(simple.vertex_count() <= exact.vertex_count());
    (exact, simple)
}

#[test]
fn rooms_doors_islands_and_specks() {
    let (b, w, h) = grid(&[
        "##################",
        "#.......#........#",
        "#..##...#..#.....#",
        "#..##...#........#",
        "#.......#...####.#",
        "#..#....#...#..#.#",
        "#.......#...#.##.#",
        "#.......#...####.#",
        "###..#######...###",
        "#.....#.#.#......#",
        "#.#.#.#.........##",
        "##################",
    ]);
    let (exact, _) = check_both(&b, w, h);
    // The walls (one region with its rooms), the table, the speck (a 1-px pillar), the
    // cabinet with its own room, the 1-px dot and the dotted wall's pieces are all kept.
    let rooms = exact
        .obstacles
        .iter()
        .map(|o| o.interiors.len())
        .sum::<usize>();
    assert!(rooms >= 3, "{rooms} rooms");
    let specks = exact
        .obstacles
        .iter()
        .filter(|o| o.exterior.len() == 4 && area2(&o.exterior).abs() == 2.0)
        .count();
    assert!(specks >= 2, "{specks} one-pixel obstacles");
}

#[test]
fn one_pixel_and_dotted_walls_and_a_diagonal_slot() {
    let (b, w, h) = grid(&[
        "..........",
        ".#########",
        ".#........",
        ".#.#.#.#.#",
        ".#........",
        ".#..#.....",
        ".#...#....",
        ".#....#...",
    ]);
    let (exact, simple) = check_both(&b, w, h);
    // The dotted wall's 1-px gaps are free pixels: each dot is its own obstacle.
    assert!(exact.obstacles.len() >= 5 + 3);
    // The diagonal of pixels touching at corners stays a set of separate squares.
    assert_eq!(simple.obstacles.len(), exact.obstacles.len());
}

#[test]
fn staircases_become_a_few_turning_points() {
    for (n, slope) in [(200usize, 1usize), (150, 2), (120, 3)] {
        let (w, h) = (n, n);
        let mut b = vec![0u8; w * h];
        // A 2-px wall drawn as a staircase, and a filled wedge below another staircase.
        for y in 0..h {
            let x = y / slope;
            for dx in 0..2 {
                if x + dx < w {
                    b[y * w + x + dx] = 1;
                }
            }
        }
        let (exact, simple) = check_both(&b, w, h);
        assert!(exact.vertex_count() >= n, "{}", exact.vertex_count());
        assert!(
            simple.vertex_count() <= 24,
            "slope {slope}: {} turning points",
            simple.vertex_count()
        );
    }
}

#[test]
fn spikes_unknown_band_and_free_space_at_the_edge() {
    let (w, h) = (60, 40);
    let mut b = vec![0u8; w * h];
    // An unknown band (blocked by default) on the right with laser rays (free spikes) in
    // it, blocked spikes into the room, and free space running off the top and left edges.
    for y in 0..h {
        for x in 45..w {
            if !(y % 5 == 0 && x < 55) {
                b[y * w + x] = 1;
            }
        }
    }
    for y in (2..h).step_by(7) {
        for x in 30..45 {
            b[y * w + x] = 1;
        }
    }
    for (x, y) in [(3, 3), (10, 30), (11, 31), (20, 5)] {
        b[y * w + x] = 1;
    }
    let (_, simple) = check_both(&b, w, h);
    assert!(
        simple.obstacles.len() >= 5,
        "the walls, the band and three specks"
    );
}

#[test]
fn three_level_picture_is_a_map_and_unknown_is_blocked_unless_asked() {
    // Free 254, unknown 205, occupied 0, as map_server writes them.
    let (w, h) = (24usize, 16usize);
    let mut gray = vec![254u8; w * h];
    for y in 0..h {
        for x in 0..w {
            if x == 0 || y == 0 || x == 15 || y == h - 1 {
                gray[y * w + x] = 0;
            }
            if x > 15 {
                gray[y * w + x] = 205;
            }
        }
    }
    gray[5 * w + 5] = 0; // a speck: a table leg
    gray[8 * w + 15] = 254; // a door in the wall
    let rgba: Vec<u8> = gray.iter().flat_map(|&g| [g, g, g, 255]).collect();
    let mut d = Detector::new();
    let blocked = d
        .detect(&rgba, w as u32, h as u32, &DetectOptions::default())
        .unwrap();
    assert!(blocked.map);
    let json = blocked.to_json();
    assert!(
        json.contains(r#""kind":"map""#) && json.contains(r#""holes":[[["#),
        "{json}"
    );
    let m = blocked.obstacles_with_holes();
    assert_eq!(
        m.obstacles.len(),
        2,
        "the walls with the unknown band, and the speck"
    );
    assert_eq!(m.obstacles[0].interiors.len(), 1, "the room is free");
    let mask: Vec<u8> = gray.iter().map(|&g| (g <= 205) as u8).collect();
    check_exact(&mask, w, h, &m, true);
    let free = DetectOptions {
        unknown_free: true,
        ..DetectOptions::default()
    };
    let r = d.detect(&rgba, w as u32, h as u32, &free).unwrap();
    let m = r.obstacles_with_holes();
    let mask: Vec<u8> = gray.iter().map(|&g| (g == 0) as u8).collect();
    check_exact(&mask, w, h, &m, true);
    assert!(
        m.obstacles.iter().all(|o| o.interiors.is_empty()),
        "the room opens through the door into unknown space"
    );
    // The same picture as a photo drops the speck (the noise rule) and fills the room.
    let photo = DetectOptions {
        kind: ImageKind::Photo,
        ..DetectOptions::default()
    };
    let r = d.detect(&rgba, w as u32, h as u32, &photo).unwrap();
    assert!(!r.map && r.obstacles_with_holes().obstacles.len() < 2);
}

#[test]
fn ros_map_from_pgm_and_yaml_and_moving_ai_grid() {
    // A 16-bit P5 map: walls, a room, unknown outside.
    let (w, h) = (12usize, 8usize);
    let mut px = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let v: u16 = if x >= 10 {
                52_000 // p ≈ 0.21: unknown
            } else if x == 0 || y == 0 || x == 9 || y == 7 {
                0
            } else {
                65_535
            };
            px.extend_from_slice(&v.to_be_bytes());
        }
    }
    let mut bytes = format!("P5\n{w} {h}\n65535\n").into_bytes();
    bytes.extend_from_slice(&px);
    let yaml = parse_yaml("image: m.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n").unwrap();
    let map = ros_map(&parse_pgm(&bytes).unwrap(), Some(&yaml)).unwrap();
    assert_eq!(map.resolution, Some(0.1));
    let m = map.obstacles(false, 1.0);
    assert_eq!((m.obstacles.len(), m.obstacles[0].interiors.len()), (1, 1));
    check_exact(&map.blocked(false), w, h, &m, true);
    let frame = map.frame.unwrap();
    let corner = frame.to_map(Point::new(0.0, h as f64));
    assert_eq!((corner.x, corner.y), (1.0, 2.0));

    let text = "type octile\nheight 4\nwidth 5\nmap\n@@@@@\n@..T@\n@.@.@\n@@@@@\n";
    let g = parse_movingai(text, 2).unwrap();
    let m = g.obstacles(false, 1.0);
    check_exact(&g.blocked(false), g.width, g.height, &m, true);
    assert_eq!(m.obstacles.len(), 1);
    assert_eq!(m.obstacles[0].interiors.len(), 1, "one room of four cells");
}

/// Corners of the convex hull of the blocked pixels' squares, collinear ones left out
/// (Andrew's monotone chain): a ring holding every blocked pixel whose corners lie on it
/// has at least these.
fn hull_corners(blocked: &[u8], w: usize) -> usize {
    let mut p: Vec<(i64, i64)> = Vec::new();
    for (i, _) in blocked.iter().enumerate().filter(|(_, &b)| b != 0) {
        let (x, y) = ((i % w) as i64, (i / w) as i64);
        p.extend([(x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)]);
    }
    p.sort_unstable();
    p.dedup();
    let turn = |o: (i64, i64), a: (i64, i64), b: (i64, i64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(i64, i64)> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let chain = |q: (i64, i64), hull: &mut Vec<(i64, i64)>| {
            while hull.len() >= start + 2
                && turn(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0
            {
                hull.pop();
            }
            hull.push(q);
        };
        if pass == 0 {
            p.iter().for_each(|&q| chain(q, &mut hull));
        } else {
            p.iter().rev().for_each(|&q| chain(q, &mut hull));
        }
        hull.pop(); // the next chain's first point
    }
    hull.len()
}

mod properties {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(120))]
        #[test]
        fn random_room_maps_are_exact((w, h, seed) in (4usize..48, 4usize..40, any::<u64>())) {
            let b = room_map(w, h, seed, OUTLINE_ROOMS);
            check_both(&b, w, h);
        }

        /// A convex polygon drawn on pixels (its sides digital straight segments of any
        /// slope and length, a wall along any line), as an obstacle or as a room: exact and
        /// simplified only outward (every blocked pixel covered, no free pixel given up
        /// whole), and an obstacle's outline becomes its digital convex hull (the fewest
        /// corners on its pixel outline that hold it), not a corner per step or per run of
        /// steps. A room's outline keeps more near sharp corners, where its floor narrows to
        /// a pixel staircase that no chord may give up; still a few a side.
        #[test]
        fn straight_sides_drawn_on_pixels_become_their_hull(
            (w, h) in (40usize..220, 40usize..220),
            jitter in proptest::collection::vec(0.0..0.7f64, 3..8),
            (fx, fy, tilt) in (0.4..1.0f64, 0.4..1.0f64, 0.0..std::f64::consts::PI),
            rooms in any::<bool>(),
        ) {
            let k = jitter.len();
            let turns: Vec<f64> = jitter.iter().enumerate().map(|(i, j)| (i as f64 + j) / k as f64).collect();
            let r = w.min(h) as f64 / 2.0 - 3.0;
            let poly = convex_polygon((w as f64 / 2.0, h as f64 / 2.0), (fx * r, fy * r), tilt, &turns);
            let b = polygon_mask(&[poly], w, h, rooms);
            let (_, simple) = check_both(&b, w, h);
            let holes: Vec<&Vec<Point>> = simple.obstacles.iter().flat_map(|o| &o.interiors).collect();
            // One piece only: a thin tip may break off (pixels touching at a corner).
            if !rooms && simple.obstacles.len() == 1 && holes.is_empty() {
                prop_assert_eq!(simple.obstacles[0].exterior.len(), hull_corners(&b, w));
            } else if rooms && holes.len() == 1 {
                let free: Vec<u8> = b.iter().map(|&v| 1 - v).collect();
                prop_assert!(holes[0].len() <= hull_corners(&free, w) + 3 * k, "{:?}", holes[0]);
            }
        }

        /// A Moving AI grid's scene (rooms as holes, the ends, 2 px a cell) reads back from
        /// its JSON equal to the bit, at simplification 0 and the default: what the page's
        /// check and the planning worker read when the map opens.
        #[test]
        fn moving_ai_scenes_read_back_from_their_json((w, h, seed) in (4usize..40, 4usize..40, any::<u64>()), simplify in any::<bool>()) {
            let b = room_map(w, h, seed, OUTLINE_ROOMS);
            let rows: Vec<String> = b.chunks(w).map(|r| r.iter().map(|&c| if c != 0 { '@' } else { '.' }).collect()).collect();
            let text = format!("type octile\nheight {h}\nwidth {w}\nmap\n{}\n", rows.join("\n"));
            let map = parse_movingai(&text, 2).unwrap();
            let scene = map.scene(false, if simplify { 1.5 } else { 0.0 });
            let back = turnpath::scene::Scene::from_json(&scene.to_json()).unwrap();
            prop_assert_eq!(back, scene);
        }

        #[test]
        fn random_noise_maps_are_exact(
            (w, h, bits) in (1usize..20, 1usize..20).prop_flat_map(|(w, h)| {
                (Just(w), Just(h), proptest::collection::vec(0u8..2, w * h))
            })
        ) {
            check_both(&bits, w, h);
        }
    }
}

// The benchmark's generated maps (cities, mazes, random fill, rooms with doors).
#[path = "../benches/common/grid_maps.rs"]
#[allow(dead_code)]
mod grid_maps;

/// The app's open of a `.map` (the scene found on the cells, `open_movingai`) is the scene
/// of the map's pixels (`parse_movingai` → `scene`) to the bit, on the benchmark's kinds of
/// map, unsimplified and simplified, at 1 to 3 px a cell.
#[test]
fn moving_ai_opens_are_the_scenes_of_their_pixels() {
    use grid_maps::{city, maze, random, rooms, Rng};
    use turnpath::scene::movingai::open_movingai;
    let mut rng = Rng(20261225);
    let n = 96;
    let grids = [
        city(n, &mut rng),
        maze(n, 4, &mut rng),
        random(n, 10, &mut rng),
        random(n, 40, &mut rng),
        rooms(n, 13, &mut rng),
    ];
    for g in &grids {
        let text = g.map_text();
        for cell_px in 1..=3 {
            for tolerance in [0.0, 1.5] {
                let (cells, opened) = open_movingai(&text, cell_px, tolerance, None).unwrap();
                let pixels = parse_movingai(&text, cell_px).unwrap();
                assert_eq!(cells.upscaled(cell_px).unwrap(), pixels);
                assert_eq!(
                    opened,
                    pixels.scene(false, tolerance),
                    "{cell_px} px, {tolerance}"
                );
            }
        }
    }
}
