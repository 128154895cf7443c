//! Properties over random convex polygons at random angles (native only: proptest).
//! Every true vertex is found within 3 px and nothing else is reported; every traced
//! point is an obstacle pixel inside the image; every boundary closes.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use turnpath::detect::{DetectOptions, Detector};
use turnpath::geom::{pt, Point};
use turnpath::raster::{render_polygons, DARK, WHITE};

const W: u32 = 220;
const H: u32 = 180;

/// A convex polygon: `n` points on a circle with jittered angular gaps. The turn at a
/// vertex is the mean of its two gaps; turns under 40° (corners flatter than 140°) are
/// treated as too flat to call (k = 4 blunts them on the pixel grid), so they are
/// not generated.
fn convex_polygon() -> impl Strategy<Value = Vec<Point>> {
    (3usize..=8, 35.0f64..70.0, 0.0f64..std::f64::consts::TAU)
        .prop_flat_map(|(n, r, phase)| {
            (
                Just(n),
                Just(r),
                Just(phase),
                proptest::collection::vec(0.6f64..1.4, n),
            )
        })
        .prop_flat_map(|(n, r, phase, gaps)| {
            let (lo_x, hi_x) = (r + 4.0, W as f64 - r - 4.0);
            let (lo_y, hi_y) = (r + 4.0, H as f64 - r - 4.0);
            (
                Just(n),
                Just(r),
                Just(phase),
                Just(gaps),
                lo_x..hi_x,
                lo_y..hi_y,
            )
        })
        .prop_map(|(_n, r, phase, gaps, cx, cy)| {
            let total: f64 = gaps.iter().sum();
            let mut a = phase;
            gaps.iter()
                .map(|g| {
                    let p = pt(cx + r * a.cos(), cy + r * a.sin());
                    a += g / total * std::f64::consts::TAU;
                    p
                })
                .collect()
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn every_vertex_within_3px_and_no_extras(poly in convex_polygon(), antialias in any::<bool>()) {
        let n = poly.len();
        let min_turn = (0..n)
            .map(|i| {
                let (a, b, c) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
                let (u, v) = ((b - a).normalize(), (c - b).normalize());
                u.dot(&v).clamp(-1.0, 1.0).acos().to_degrees()
            })
            .fold(180.0, f64::min);
        prop_assume!(min_turn >= 40.0);
        let rgba = render_polygons(std::slice::from_ref(&poly), W, H, DARK, WHITE, antialias);
        let mut d = Detector::new();
        // The paper's photo pipeline (a picture without anti-aliasing has two grey levels and
        // would open as a map, whose corners are the exact pixel staircase).
        let photo = DetectOptions { kind: turnpath::detect::ImageKind::Photo, ..DetectOptions::default() };
        let found = d.detect(&rgba, W, H, &photo).unwrap();
        prop_assert_eq!(found.objects.len(), 1);
        let o = &found.objects[0];
        for v in &poly {
            let e = o.polygon.exterior.iter().map(|p| (p - v).norm()).fold(f64::INFINITY, f64::min);
            prop_assert!(e <= 3.0, "true vertex {:?} missed by {:.2} px; found {:?}", v, e, o.polygon.exterior);
        }
        for p in &o.polygon.exterior {
            let e = poly.iter().map(|v| (p - v).norm()).fold(f64::INFINITY, f64::min);
            prop_assert!(e <= 3.0, "extra corner {:?} ({:.2} px from any vertex)", p, e);
        }
        // Traced points: obstacle pixels, in bounds, a closed chain of 8-neighbours.
        for (i, p) in o.boundary.iter().enumerate() {
            prop_assert!(p[0] < W && p[1] < H);
            prop_assert_eq!(d.binary()[(p[1] * W + p[0]) as usize], 1);
            let q = o.boundary[(i + 1) % o.boundary.len()];
            let (dx, dy) = (p[0].abs_diff(q[0]), p[1].abs_diff(q[1]));
            prop_assert!(dx <= 1 && dy <= 1 && dx + dy > 0);
        }
    }
}
