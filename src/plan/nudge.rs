//! A start or goal that a map's corner simplification covered: planned from the nearest
//! point of the wall's edge within its own pixel.
//!
//! The simplification only grows a map's walls, by chords that may cut a corner off a
//! free pixel beside a wall but never give a free pixel up whole
//! ([`crate::stages::outline`]), while every blocked pixel stays wholly covered. So on a
//! map (pixel-area frame, y down) an end strictly inside a wall whose pixel square the
//! wall does not wholly cover stands on free floor: it is planned from the nearest point
//! of the wall's edge inside that pixel. The step between the two stays in the free
//! pixel, so no blocked pixel is crossed, and it is part of the plan's path and length (the
//! path starts and ends at the real ends). An end in a wholly covered pixel is in the wall
//! and is refused as before. Only scenes marked as maps ([`Scene::is_map`]) are nudged: a
//! drawn obstacle has no pixels, and an end inside it is inside.

use crate::geom::nearest_on_segment;
use crate::geom::{on_boundary, segment_enters_convex, Point, Vector};
use crate::scene::Scene;

/// Where the plan starts and ends: `scene.start`/`scene.goal`, or the point each was
/// moved to (see the module doc).
#[cfg(test)]
pub(super) fn ends(scene: &Scene) -> ([Point; 2], [Option<Point>; 2]) {
    ends_unless(scene, |_| false)
}

/// [`ends`], taking an end where `free` says it is on free floor (off every ring, in no
/// obstacle: a kept mesh answers that in O(1), where testing every ring follows the map)
/// as not moved.
pub(super) fn ends_unless(
    scene: &Scene,
    free: impl Fn(Point) -> bool,
) -> ([Point; 2], [Option<Point>; 2]) {
    let from = |p: Point| if free(p) { None } else { nudged(scene, p) };
    let moved = if scene.is_map() {
        [from(scene.start), from(scene.goal)]
    } else {
        [None, None]
    };
    (
        [
            moved[0].unwrap_or(scene.start),
            moved[1].unwrap_or(scene.goal),
        ],
        moved,
    )
}

/// The point `p` is planned from when a simplified wall covers it but not its pixel, or
/// when it lies on a chord of a wall (a 45° chord passes through free pixels' centres):
/// walls that touch are merged into one polygon, whose rounded cut points may leave such
/// an end a rounding error inside.
fn nudged(scene: &Scene, p: Point) -> Option<Point> {
    let i = scene.solid_at(p).or_else(|| on_edge(scene, p))?;
    // Every pixel whose closed square holds p: an end on a pixel's side or corner stands
    // in each pixel there (on a wall's face it stands on the free pixel beside it).
    let below = |v: f64| {
        let f = v.floor();
        if f == v {
            vec![f - 1.0, f]
        } else {
            vec![f]
        }
    };
    let mut best: Option<(f64, Point)> = None;
    for &y0 in &below(p.y) {
        for &x0 in &below(p.x) {
            if let Some(q) = nudged_in(scene, i, p, x0, y0) {
                let d2 = (q - p).norm_squared();
                if best.is_none_or(|(b2, _)| d2 < b2) {
                    best = Some((d2, q));
                }
            }
        }
    }
    best.map(|(_, q)| q)
}

/// [`nudged`] within pixel (x0, y0): the nearest point of wall `i`'s edges through it, a
/// hair to the free side; `None` when the wall covers the pixel whole or it is off the map.
fn nudged_in(scene: &Scene, i: usize, p: Point, x0: f64, y0: f64) -> Option<Point> {
    if !(x0 >= 0.0 && y0 >= 0.0 && x0 < scene.width && y0 < scene.height) {
        return None; // off the map (or NaN): no pixel to stand on
    }
    // The pixel, counter-clockwise in maths axes (as `segment_enters_convex` asks).
    let square = [
        Point::new(x0, y0),
        Point::new(x0 + 1.0, y0),
        Point::new(x0 + 1.0, y0 + 1.0),
        Point::new(x0, y0 + 1.0),
    ];
    let mut best: Option<(f64, Point, Point, Point)> = None;
    for ring in scene.obstacles[i].rings() {
        for k in 0..ring.len() {
            let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
            if !segment_enters_convex(a, b, &square) {
                continue;
            }
            let Some((c, d)) = clip(a, b, x0, y0) else {
                continue;
            };
            let q = nearest_on_segment(p, c, d);
            let d2 = (q - p).norm_squared();
            if best.is_none_or(|(b2, ..)| d2 < b2) {
                best = Some((d2, q, a, b));
            }
        }
    }
    // No edge through the pixel: the wall covers it whole (a blocked pixel).
    let (_, q, a, b) = best?;
    // Off the edge by a hair, to its free side (exact test), kept in the closed pixel (q
    // may lie on the pixel's side, where the normal step would leave it).
    let e = b - a;
    let n = Vector::new(-e.y, e.x) / e.norm();
    let into_pixel = |r: Point| Point::new(r.x.clamp(x0, x0 + 1.0), r.y.clamp(y0, y0 + 1.0));
    [1e-9, 1e-7, 1e-5]
        .iter()
        .flat_map(|&eps| [q + n * eps, q - n * eps])
        .map(into_pixel)
        .find(|&r| scene.solid_at(r).is_none())
}

/// The obstacle with `p` on one of its rings.
fn on_edge(scene: &Scene, p: Point) -> Option<usize> {
    (scene.obstacles.iter()).position(|o| o.rings().any(|r| on_boundary(p, r)))
}

/// The part of segment `a b` inside the pixel [x0, x0 + 1] × [y0, y0 + 1] (Liang–Barsky).
fn clip(a: Point, b: Point, x0: f64, y0: f64) -> Option<(Point, Point)> {
    let d = b - a;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-d.x, a.x - x0),
        (d.x, x0 + 1.0 - a.x),
        (-d.y, a.y - y0),
        (d.y, y0 + 1.0 - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then(|| (a + d * t0, a + d * t1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;
    use crate::scene::occupancy::mask_obstacles;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// A 14 × 10 room with 2-px walls and a staircase in its top-left corner (pixels with
    /// x + y ≤ 6 blocked): the default simplification takes the chord x + y = 8 over the
    /// stairs, which cuts corners off the free pixels beside them.
    fn stair_room(start: Point) -> Scene {
        let (w, h) = (14, 10);
        let mut blocked = vec![0u8; w * h];
        for y in 0..h {
            for x in 0..w {
                let wall = x < 2 || y < 2 || x >= w - 2 || y >= h - 2;
                blocked[y * w + x] = (wall || x + y <= 6) as u8;
            }
        }
        let tol = crate::detect::SIMPLIFY_PX_DEFAULT;
        let json = mask_obstacles(&blocked, w, h, tol)
            .scene(w, h, start, pt(8.5, 6.5), None, None)
            .to_json();
        Scene::from_json(&json).unwrap()
    }

    #[test]
    fn an_end_on_a_cut_corner_of_a_free_pixel_moves_to_the_edge_in_its_pixel() {
        // (4.1, 3.1) is in free pixel (4, 3), under the chord x + y = 8.
        let s = stair_room(pt(4.1, 3.1));
        assert!(s.solid_at(s.start).is_some(), "the chord covers the start");
        let ([a, b], moved) = ends(&s);
        let q = moved[0].expect("moved");
        assert_eq!(a, q);
        assert_eq!(b, s.goal);
        assert!(moved[1].is_none());
        assert!(s.solid_at(q).is_none());
        assert!(
            (4.0..=5.0).contains(&q.x) && (3.0..=4.0).contains(&q.y),
            "{q:?}"
        );
        // The nearest point of the chord: (4.5, 3.5), a hair to its free side.
        assert!((q - pt(4.5, 3.5)).norm() < 1e-6, "{q:?}");
        let p = crate::plan::plan(&s);
        assert!(p.reachable, "{:?}", p.reason);
        // The path starts at the real start and steps to the nudged point first.
        assert_eq!(p.path[..2], [s.start, q]);
        let measured: f64 = p.path.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        assert!(
            (measured - p.length).abs() < 1e-9,
            "{measured} vs {}",
            p.length
        );
        assert_eq!(p.nudged, [Some(q), None]);
        let json = p.to_json();
        assert!(json.contains(r#""nudged":{"start":[4.5"#), "{json}");
        assert!(!json.contains(r#""goal":["#), "{json}");
    }

    #[test]
    fn an_end_in_a_blocked_pixel_or_off_a_map_stays_refused() {
        // (3.5, 2.5): blocked pixel (3, 2) (3 + 2 ≤ 6), wholly covered.
        let s = stair_room(pt(3.5, 2.5));
        assert_eq!(ends(&s).1, [None, None]);
        assert!(!crate::plan::plan(&s).reachable);
        // A drawn scene (not a map) is never moved.
        let mut drawn = stair_room(pt(4.1, 3.1));
        drawn.map = false;
        assert_eq!(ends(&drawn).1, [None, None]);
    }

    #[test]
    fn a_kept_mesh_nudges_the_ends_as_a_fresh_plan_does() {
        // The stair room (no band, no hulls): its mesh is of the scene's own rings. Ends
        // on free floor, on a wall's face and on a cut corner, each planned fresh and on
        // a planner that kept the mesh from the plan before (the nudge's shortcut).
        let mut planner = crate::plan::Planner::default();
        let mesh = crate::plan::PlanOptions {
            graph: crate::plan::GraphMode::Mesh,
            ..Default::default()
        };
        for start in [
            pt(10.5, 7.5),
            pt(7.5, 2.0),
            pt(4.5, 3.0),
            pt(2.0, 6.5),
            pt(9.0, 5.0),
        ] {
            let s = stair_room(start);
            let fresh = crate::plan::plan_with(&s, &mesh);
            let kept = planner.plan(&s, &mesh);
            assert_eq!(kept.nudged, fresh.nudged, "start {start:?}");
            assert_eq!(kept.path, fresh.path, "start {start:?}");
            assert_eq!(kept.length, fresh.length, "start {start:?}");
        }
    }

    #[test]
    fn an_end_on_a_wall_pixels_face_plans_at_every_simplification() {
        // The repro start_on_wall_face.pgm: (7.5, 2) is on the top face of blocked pixel
        // (7, 2), the bottom side of free pixel (7, 1).
        let rows = [
            "..........",
            "#.....#..#",
            "##..#.####",
            ".#....#...",
            "..........",
            ".....#....",
            ".##....#..",
            "##..##....",
            "....##....",
            "....#..#.#",
            ".#.....##.",
            "...#.#.##.",
            "..##....#.",
            "..#.....##",
            "..#.....#.",
        ];
        let (w, h) = (10, 15);
        let blocked: Vec<u8> = rows
            .iter()
            .flat_map(|r| r.bytes().map(|b| (b == b'#') as u8))
            .collect();
        for tol in [0.0, crate::detect::SIMPLIFY_PX_DEFAULT] {
            let json = mask_obstacles(&blocked, w, h, tol)
                .scene(w, h, pt(7.5, 2.0), pt(3.5, 8.5), None, None)
                .to_json();
            let s = Scene::from_json(&json).unwrap();
            let p = crate::plan::plan(&s);
            assert!(p.reachable, "simplification {tol}: {:?}", p.reason);
            assert_eq!(p.path[0], s.start, "simplification {tol}");
            if let Some(q) = p.nudged[0] {
                // Moved within the free pixel (7, 1) it stands beside.
                assert!(
                    (7.0..=8.0).contains(&q.x) && (1.0..=2.0).contains(&q.y),
                    "{q:?}"
                );
            }
        }
    }
}
