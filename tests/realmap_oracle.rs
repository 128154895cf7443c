//! The planner on real-map features against the independent oracle of `oracle/mod.rs`
//! (exact free region = the union of the free pixel squares; pixel-area frame, y down):
//! same reachability, the optimum exactly without corner simplification and within 2% with
//! the default one, and no blocked pixel interior crossed. Maps are made here with the
//! features of real maps (rooms and doors, 1-px and dotted walls, staircases, an unknown
//! band, spikes, specks, free space at the image edge, islands in rooms in walls, diagonal
//! pinches); no real map is read.

// Native only: proptest does not run under the wasm test runner.
#![cfg(not(target_arch = "wasm32"))]

mod oracle;
#[path = "common/maps.rs"]
mod common_maps;

use common_maps::{convex_polygon, grid, polygon_mask, room_map, ORACLE_ROOMS};
use oracle::{open_pixels, Oracle, Pinch};
use turnpath::detect::SIMPLIFY_PX_DEFAULT;
use turnpath::geom::pt;
use turnpath::plan::{plan, Plan};
use turnpath::scene::occupancy::mask_obstacles;
use turnpath::scene::Scene;

/// The planner on the mask, the way `turnpath scene` builds a map's scene.
fn planner(b: &[u8], w: usize, h: usize, s: [f64; 2], g: [f64; 2], tolerance: f64) -> Plan {
    let m = mask_obstacles(b, w, h, tolerance);
    let json = m
        .scene(w, h, pt(s[0], s[1]), pt(g[0], g[1]), None, None)
        .to_json();
    plan(&Scene::from_json(&json).expect("a map's scene reads back"))
}

fn centre(i: usize, w: usize) -> [f64; 2] {
    [(i % w) as f64 + 0.5, (i / w) as f64 + 0.5]
}

/// What one comparison found.
#[derive(Debug, Default, Clone, Copy)]
struct Tally {
    pairs: usize,
    reachable: usize,
    /// Worst (planner − oracle) / oracle with the default simplification.
    max_excess: f64,
}

/// Check one start–goal pair: exact with simplification 0, within 2% with the default
/// (and never below the optimum: the simplified region is a subset of the free one).
fn check_pair(o: &Oracle, b: &[u8], w: usize, h: usize, s: [f64; 2], g: [f64; 2], t: &mut Tally) {
    check_pair_with(o, b, w, h, s, g, &[0.0, SIMPLIFY_PX_DEFAULT], t);
}

#[allow(clippy::too_many_arguments)]
fn check_pair_with(
    o: &Oracle,
    b: &[u8],
    w: usize,
    h: usize,
    s: [f64; 2],
    g: [f64; 2],
    tolerances: &[f64],
    t: &mut Tally,
) {
    check_plans(o, s, g, tolerances, &|tol| planner(b, w, h, s, g, tol), t);
}

/// [`check_pair_with`] on the plans `plan_at(tolerance)` gives (a mask's, or a picture's).
fn check_plans(
    o: &Oracle,
    s: [f64; 2],
    g: [f64; 2],
    tolerances: &[f64],
    plan_at: &dyn Fn(f64) -> Plan,
    t: &mut Tally,
) {
    let want = o.shortest(s, g);
    t.pairs += 1;
    for &tol in tolerances {
        let p = plan_at(tol);
        let path: Vec<[f64; 2]> = p.path.iter().map(|q| [q.x, q.y]).collect();
        match want {
            None => assert!(
                !p.reachable,
                "{s:?}→{g:?} (simplify {tol}): the oracle finds no path, the planner {:.6} via {path:?}",
                p.length
            ),
            Some(d) => {
                assert!(
                    p.reachable,
                    "{s:?}→{g:?} (simplify {tol}): the oracle finds {d:.6}, the planner says {:?}",
                    p.reason
                );
                assert!(
                    o.path_free(&path),
                    "{s:?}→{g:?} (simplify {tol}): the path {path:?} crosses a blocked pixel"
                );
                assert!(
                    p.length >= d - 1e-9,
                    "{s:?}→{g:?} (simplify {tol}): {:.9} is shorter than the optimum {d:.9}",
                    p.length
                );
                if tol == 0.0 {
                    assert!(
                        (p.length - d).abs() <= 1e-9 * d.max(1.0),
                        "{s:?}→{g:?}: exact outlines give {:.9}, the optimum is {d:.9} ({path:?})",
                        p.length
                    );
                } else {
                    let excess = (p.length - d) / d.max(1e-12);
                    assert!(
                        excess <= 0.02,
                        "{s:?}→{g:?}: simplified {:.6} is {:.2}% above the optimum {d:.6}",
                        p.length,
                        100.0 * excess
                    );
                    t.max_excess = t.max_excess.max(excess);
                }
            }
        }
    }
    t.reachable += want.is_some() as usize;
}

/// Every pair of a spread of open pixels (at most `k` of them).
fn check_map(b: &[u8], w: usize, h: usize, k: usize) -> Tally {
    let o = Oracle::new(b, w, h, Pinch::Closed);
    let open = open_pixels(b, w, h);
    assert!(!open.is_empty(), "no open pixel");
    let step = open.len().div_ceil(k).max(1);
    let picks: Vec<usize> = open.iter().step_by(step).copied().collect();
    let mut t = Tally::default();
    for (i, &a) in picks.iter().enumerate() {
        for &c in &picks[i + 1..] {
            check_pair(&o, b, w, h, centre(a, w), centre(c, w), &mut t);
        }
    }
    t
}

#[test]
fn a_diagonal_pinch_is_closed() {
    // Two rooms whose only contact is the corner point (3, 3): pixels (2, 2) and (3, 3)
    // are free, (3, 2) and (2, 3) blocked. The union of closed free squares holds that
    // point, but no path squeezes between two diagonally-touching blocked pixels (no
    // corner cutting, as grid planners have it, and a gap of width 0 for any robot): the
    // rooms are apart.
    let (b, w, h) = grid(&[
        "#######", //
        "#..####", "#..####", "###...#", "###...#", "###...#", "#######",
    ]);
    let open = Oracle::new(&b, w, h, Pinch::Open);
    let closed = Oracle::new(&b, w, h, Pinch::Closed);
    let (s, g) = ([1.5, 1.5], [5.5, 5.5]);
    let d = open
        .shortest(s, g)
        .expect("the literal union passes the pinch");
    assert!((d - 4.0 * 2f64.sqrt()).abs() < 1e-12);
    assert_eq!(closed.shortest(s, g), None);
    let mut t = Tally::default();
    check_pair_with(&closed, &b, w, h, s, g, &[0.0], &mut t);
    check_pair_with(&closed, &b, w, h, [1.5, 2.5], [5.5, 3.5], &[0.0], &mut t);
    // Touching the pinch point from one room is fine: a path may touch pixel corners.
    let (b2, w2, h2) = grid(&["#####", "#...#", "#.#.#", "##..#", "#####"]);
    let o2 = Oracle::new(&b2, w2, h2, Pinch::Closed);
    let d2 = o2.shortest([1.5, 2.5], [3.5, 3.5]).unwrap();
    assert!(
        d2 > 3.0,
        "{d2}: around the pillar, not through the pinch at (2, 3)"
    );
    check_pair_with(&o2, &b2, w2, h2, [1.5, 2.5], [3.5, 3.5], &[0.0], &mut t);
}

#[test]
fn rooms_doors_islands_in_rooms_in_walls_and_specks() {
    let (b, w, h) = grid(&[
        "##############################",
        "#.........#..................#",
        "#..##.....#.......#..........#",
        "#..##.....#...........#......#",
        "#..........................#.#",
        "#.........#......#######.....#",
        "#....#....#......#.....#.....#",
        "#.........#......#.###.#.....#",
        "#.........#......#.#.#.#.....#",
        "#.........#......#.###.#.....#",
        "#####..####......#.....#.....#",
        "#.........#......###.###.....#",
        "#.........#..................#",
        "#...#.....#....#.............#",
        "#.........#####.#####..#######",
        "#..#..#..............#.......#",
        "#...............#....#.......#",
        "#......#.............#...#...#",
        "#..........#.........#.......#",
        "##############################",
    ]);
    let t = check_map(&b, w, h, 14);
    assert!(
        t.reachable > 0 && t.reachable == t.pairs,
        "{t:?}: one connected floor"
    );
}

#[test]
fn a_closed_room_is_unreachable_with_either_setting() {
    let (b, w, h) = grid(&[
        "################",
        "#......#.......#",
        "#......#.......#",
        "#......#.......#",
        "#......#.......#",
        "#......#.......#",
        "################",
    ]);
    let o = Oracle::new(&b, w, h, Pinch::Closed);
    let mut t = Tally::default();
    check_pair(&o, &b, w, h, [3.5, 3.5], [11.5, 3.5], &mut t);
    assert_eq!(t.reachable, 0);
}

#[test]
fn one_pixel_dotted_and_staircase_walls() {
    let mut rows: Vec<String> = Vec::new();
    let (w, h) = (40usize, 30usize);
    for y in 0..h {
        let mut r = String::new();
        for x in 0..w {
            // A 1-px wall with a 1-px door; a dotted wall (1-px gaps a path may use with
            // margin 0); a 2-px staircase diagonal; a 1-px staircase whose steps meet at
            // corners (pinches).
            let wall = (x == 12 && y != 20)
                || (y == 8 && x > 12 && x % 2 == 0)
                || (x > 14 && y > 10 && (x == 14 + (y - 10) * 3 / 2 || x == 15 + (y - 10) * 3 / 2))
                || (x > 14 && y > 12 && x == 20 + (y - 12) / 2);
            let c = if wall { '#' } else { '.' };
            r.push(c);
        }
        rows.push(r);
    }
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let (b, w, h) = grid(&refs);
    let t = check_map(&b, w, h, 14);
    assert!(t.reachable > 0, "{t:?}");
}

#[test]
fn unknown_band_spikes_and_free_space_at_the_edge() {
    // Free space runs off the top and left edges (the edge is a wall); unknown (blocked)
    // fills the right with free laser rays into it; blocked spikes stick into the room.
    let (w, h) = (48usize, 32usize);
    let mut b = vec![0u8; w * h];
    for y in 0..h {
        for x in 34..w {
            if !((y % 6 == 1 && x < 44) || (y % 6 == 4 && x < 40 && x % 3 != 0)) {
                b[y * w + x] = 1;
            }
        }
    }
    for y in (3..h).step_by(8) {
        for x in 22..34 {
            b[y * w + x] = 1;
        }
        b[(y + 1) * w + 26] = 1;
    }
    for (x, y) in [(4, 4), (9, 20), (10, 21), (15, 9), (16, 9), (15, 10)] {
        b[y * w + x] = 1; // specks, one a diagonal pair
    }
    let t = check_map(&b, w, h, 16);
    assert!(t.reachable > 0, "{t:?}");
}

/// Whether no point of segment a→c, sampled every 0.005 px, lies inside a blocked pixel
/// (or off the map) by more than 1e-7.
fn sampled_free(b: &[u8], w: usize, h: usize, a: [f64; 2], c: [f64; 2]) -> bool {
    let n = ((c[0] - a[0]).hypot(c[1] - a[1]) / 0.005).ceil().max(1.0) as usize;
    (0..=n).all(|k| {
        let t = k as f64 / n as f64;
        let (x, y) = (a[0] + (c[0] - a[0]) * t, a[1] + (c[1] - a[1]) * t);
        let deep = |v: f64| v - v.floor() > 1e-7 && v.ceil() - v > 1e-7;
        if !(deep(x) && deep(y)) {
            return true; // on a pixel edge: touching is allowed
        }
        let (px, py) = (x.floor(), y.floor());
        px >= 0.0
            && py >= 0.0
            && (px as usize) < w
            && (py as usize) < h
            && b[py as usize * w + px as usize] == 0
    })
}

/// One pair anywhere on free floor (beside walls too) with the default simplification:
/// an end a simplified wall covers is planned from the wall's edge in its own pixel
/// (`Plan::nudged`), so the path from the end itself is the step to that point and then
/// the plan's path. That whole path crosses no blocked pixel, is never shorter than the
/// optimum, and is within 2% of it plus twice the steps to the moved ends.
fn check_free_floor_pair(o: &Oracle, b: &[u8], w: usize, h: usize, s: [f64; 2], g: [f64; 2]) {
    let want = o.shortest(s, g);
    let p = planner(b, w, h, s, g, SIMPLIFY_PX_DEFAULT);
    let Some(d) = want else {
        assert!(
            !p.reachable,
            "{s:?}→{g:?}: the oracle finds no path, the planner does"
        );
        return;
    };
    assert!(
        p.reachable,
        "{s:?}→{g:?}: the oracle finds {d:.6}, the planner says {:?}",
        p.reason
    );
    let mut whole: Vec<[f64; 2]> = Vec::new();
    if p.nudged[0].is_some() {
        whole.push(s);
    }
    whole.extend(p.path.iter().map(|q| [q.x, q.y]));
    if p.nudged[1].is_some() {
        whole.push(g);
    }
    // The oracle's exact test takes half-pixel lattice points (every corner of the path);
    // a moved end is not one, so the legs at a moved end are sampled instead.
    let moved = |q: [f64; 2]| (2.0 * q[0]).fract() != 0.0 || (2.0 * q[1]).fract() != 0.0;
    for e in whole.windows(2) {
        let free = if moved(e[0]) || moved(e[1]) {
            sampled_free(b, w, h, e[0], e[1])
        } else {
            o.path_free(e)
        };
        assert!(
            free,
            "{s:?}→{g:?}: {whole:?} crosses a blocked pixel at {e:?}"
        );
    }
    let len: f64 = whole
        .windows(2)
        .map(|e| (e[1][0] - e[0][0]).hypot(e[1][1] - e[0][1]))
        .sum();
    assert!(
        len >= d - 1e-9,
        "{s:?}→{g:?}: {len:.9} is shorter than the optimum {d:.9}"
    );
    // Within 2%, but for the step from a moved end to the wall's edge and back (on a short
    // path that step alone can pass 2%).
    let step: f64 = [(p.nudged[0], s), (p.nudged[1], g)]
        .iter()
        .filter_map(|&(q, e)| q.map(|q| (q.x - e[0]).hypot(q.y - e[1])))
        .sum();
    assert!(
        len <= 1.02 * d + 2.0 * step,
        "{s:?}→{g:?}: {len:.6} is over 2% above the optimum {d:.6} (moved ends: {step:.3} px)"
    );
}

// Map pictures read by scene::picture, against the same oracle.
#[path = "realmap_oracle/pictures.rs"]
mod pictures;

mod properties {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(40))]
        #[test]
        fn ends_anywhere_on_free_floor_plan_as_the_oracle(
            (w, h, seed) in (10usize..44, 10usize..36, any::<u64>()),
            ends in proptest::collection::vec((any::<prop::sample::Index>(), 0u8..3), 8)
        ) {
            let b = room_map(w, h, seed, ORACLE_ROOMS);
            let free: Vec<usize> = (0..b.len()).filter(|&i| b[i] == 0).collect();
            if free.len() >= 2 {
                let o = Oracle::new(&b, w, h, Pinch::Closed);
                // A free pixel's centre or the middle of its top or left side (the oracle
                // is exact on the half-pixel lattice); sides beside a wall are where the
                // simplification's chords pass. (Not its corners: at a diagonal pinch a
                // corner touches two rooms, and the planner's merged walls call it walled in.)
                let at = |(k, side): &(prop::sample::Index, u8)| {
                    let i = free[k.index(free.len())];
                    let (fx, fy) = [(0.5, 0.5), (0.5, 0.0), (0.0, 0.5)][*side as usize];
                    [(i % w) as f64 + fx, (i / w) as f64 + fy]
                };
                for pair in ends.chunks(2) {
                    check_free_floor_pair(&o, &b, w, h, at(&pair[0]), at(&pair[1]));
                }
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(32))]
        /// Walls along any line, drawn as pixel staircases: a convex room with a convex
        /// pillar in it, whose simplified outlines are the steps' hulls (one chord a wall).
        #[test]
        fn staircase_walls_of_any_slope_match_the_oracle(
            (w, h) in (24usize..60, 24usize..48),
            room in proptest::collection::vec(0.0..0.7f64, 3..7),
            pillar in proptest::collection::vec(0.0..0.7f64, 3..6),
            (tilt, fx, fy) in (0.0..std::f64::consts::PI, 0.7..1.0f64, 0.7..1.0f64),
        ) {
            let turns = |j: &[f64]| -> Vec<f64> {
                j.iter().enumerate().map(|(i, t)| (i as f64 + t) / j.len() as f64).collect()
            };
            let (c, r) = ((w as f64 / 2.0, h as f64 / 2.0), w.min(h) as f64 / 2.0 - 1.0);
            let room = convex_polygon(c, (fx * r, fy * r), tilt, &turns(&room));
            let pillar = convex_polygon(c, (0.3 * r, 0.15 * r), 2.0 * tilt, &turns(&pillar));
            let mut b = polygon_mask(&[room], w, h, true);
            for (v, p) in b.iter_mut().zip(polygon_mask(&[pillar], w, h, false)) {
                *v |= p;
            }
            if !open_pixels(&b, w, h).is_empty() {
                check_map(&b, w, h, 8);
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(40))]
        #[test]
        fn random_room_maps_match_the_oracle(
            (w, h, seed) in (10usize..44, 10usize..36, any::<u64>())
        ) {
            let b = room_map(w, h, seed, ORACLE_ROOMS);
            if !open_pixels(&b, w, h).is_empty() {
                check_map(&b, w, h, 6);
            }
        }
    }
}

/// Found by `random_room_maps_match_the_oracle` (27 × 28, seed 11439929085714762768) when
/// walls at the edge joined one blocked frame: the room x 18..24, y 2..8 is closed, but the
/// planner left it along the bridges that join holes to their outer rings (path vertices
/// at y 7.994, 4.997, 9.998, 15.994…) for 37.81 px to [3.5, 12.5].
#[test]
fn a_closed_room_inside_walls_stays_closed() {
    let (b, w, h) = grid(&[
        "...########################",
        "...########################",
        "##......####....##......##.",
        "##....###...#...##......##.",
        "##......##...##.##......##.",
        "##......##.....###......##.",
        "##......##......##......##.",
        "##......##......###.....##.",
        "########.##################",
        "..######.#######..#########",
        "........##......##...#####.",
        "........##...........#.###.",
        "........##......##.#.#####.",
        "........##......##......##.",
        "........##......##......##.",
        "##......##......##......##.",
        "###########################",
        "###########################",
        "##......##......##......##.",
        "##......##..............##.",
        "##......##..............##.",
        "##......##..............##.",
        "###.....##......##......##.",
        "###.....##......##......##.",
        "..#..######...#############",
        "###..######...#############",
        "##......##......##......##.",
        "........##......##......##.",
    ]);
    let o = Oracle::new(&b, w, h, Pinch::Closed);
    let mut t = Tally::default();
    check_pair(&o, &b, w, h, [20.5, 4.5], [3.5, 12.5], &mut t);
}

/// Found by `random_room_maps_match_the_oracle` (18 × 34, seed 11392636883471101096): the
/// room x 1..7, y 1..7 is closed, but with the default simplification the planner leaves
/// it along hole bridges ([3.5, 3.5] → [7.0, 6.994] → … → [15.738…, 15.738…] → [14.0,
/// 13.994] → [10.5, 11.5], 27.61 px). With simplification 0 it stayed closed. Fixed in the
/// planner: no edge joins nodes of different free regions (`Obstacles::faces`).
#[test]
fn a_closed_room_stays_closed_when_simplified() {
    let (b, w, h) = grid(&[
        "##################",
        "#......#...#..####",
        "#......#....###...",
        "#......#......####",
        "#......#......####",
        "#......#......####",
        "#......#......####",
        "###############...",
        "#......#......####",
        ".......#......####",
        ".......#......####",
        ".......#......####",
        ".......#......#...",
        "#......#......####",
        "##############.###",
        "#......#......####",
        "#......#......####",
        "#......#......#...",
        "#......#......####",
        "#......#......####",
        "#......#......####",
        "##################",
        "#..#...###....#...",
        "#......#.#....####",
        "#......###....####",
        "#......#......####",
        "#......#......####",
        "#......#......#...",
        "##################",
        "#......#......####",
        "#......#......####",
        "#......#......####",
        ".......#......#...",
        ".......#......####",
    ]);
    let o = Oracle::new(&b, w, h, Pinch::Closed);
    let mut t = Tally::default();
    check_pair(&o, &b, w, h, [3.5, 3.5], [10.5, 11.5], &mut t);
}

/// Found by `random_room_maps_match_the_oracle` (21 × 18, seed 17371167169311497566): the
/// path ran along the wall under the room x 12..14, y 2..10 and through its bridge's two
/// ends there ([12, 11] → [13.19891…, 11] → [14, 11]): the same line, but a turning point
/// that is no pixel corner. A path passes straight through no node.
#[test]
fn a_path_along_a_room_bridge_has_pixel_corner_turns() {
    let (b, w, h) = grid(&[
        "#..#####...##########",
        "#..#####...####.#####",
        "##......##..##.#..#..",
        "##........#.#.##..###",
        "##.........###.......",
        "##..........##.......",
        "##........#..#.......",
        "##........##.#.......",
        "##........####.......",
        "##..###...##.#.......",
        "....##......##.......",
        "....###..............",
        "##########.#..#####..",
        "..########.#..#####..",
        ".....................",
        ".....................",
        "##.....##............",
        "##.....##...##.......",
    ]);
    let o = Oracle::new(&b, w, h, Pinch::Closed);
    let mut t = Tally::default();
    check_pair(&o, &b, w, h, [6.5, 5.5], [18.5, 6.5], &mut t);
    assert_eq!(t.reachable, 1);
}

/// Found by `random_room_maps_match_the_oracle` (18 × 34, seed 18352257543401212416): the
/// default simplification gave up the one-pixel door at (2, 10) whole, so the path took
/// the far corridor, 2.15% above the optimum. A chord never gives up a free pixel whole.
#[test]
fn a_one_pixel_door_stays_open_when_simplified() {
    let (w, h, seed) = (18usize, 34usize, 18352257543401212416u64);
    let b = room_map(w, h, seed, ORACLE_ROOMS);
    assert_eq!(b[10 * w + 2], 0, "the door pixel");
    let o = Oracle::new(&b, w, h, Pinch::Closed);
    let mut t = Tally::default();
    check_pair(&o, &b, w, h, [4.5, 4.5], [7.5, 28.5], &mut t);
    assert_eq!(t.reachable, 1);
}

/// A kept query graph on a map with rooms: as the goal (then the start) moves from room to
/// room, each re-plan (the ends' regions found again, the corners' kept) equals a fresh
/// plan.
#[test]
fn re_plans_across_rooms_equal_fresh_plans() {
    use turnpath::plan::{PlanOptions, Planner, QueryBuild};
    let (w, h) = (40, 32);
    let mut reused = 0;
    for seed in [3u64, 17, 40] {
        let b = room_map(w, h, seed, ORACLE_ROOMS);
        let open = open_pixels(&b, w, h);
        if open.len() < 8 {
            continue;
        }
        let m = mask_obstacles(&b, w, h, SIMPLIFY_PX_DEFAULT);
        let at = |i: usize| centre(open[i * open.len() / 8], w);
        let mut s = Scene::from_json(
            &m.scene(
                w,
                h,
                pt(at(0)[0], at(0)[1]),
                pt(at(1)[0], at(1)[1]),
                None,
                None,
            )
            .to_json(),
        )
        .unwrap();
        let mut planner = Planner::default();
        for step in 0..14 {
            let p = at(step % 8);
            if step < 7 {
                s.goal = pt(p[0], p[1]);
            } else {
                s.start = pt(p[0], p[1]);
            }
            // (The query graph asked for: a map's default is the mesh.)
            let query = PlanOptions {
                graph: turnpath::plan::GraphMode::Query,
                ..Default::default()
            };
            let kept = planner.plan(&s, &query);
            reused += usize::from(planner.last_query == QueryBuild::Reused);
            let fresh = plan(&s);
            assert_eq!(kept.reachable, fresh.reachable, "seed {seed} step {step}");
            if fresh.reachable {
                assert!(
                    (kept.length - fresh.length).abs() <= 1e-9 * fresh.length,
                    "seed {seed} step {step}"
                );
            }
        }
    }
    assert!(reused >= 20, "{reused} re-plans kept the graph");
}
