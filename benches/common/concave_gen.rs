//! Deterministic concave benchmark scenes (`convexify: false`, margin 0), the issue #16
//! "Done when" cases: a comb of one polygon whose teeth line up along both axes, and
//! small random triangles that overlap (their union is concave, with pockets closed
//! off). Coordinates in the pixel-area frame (y down).

use turnpath::geom::{pt, Ring};
use turnpath::scene::Scene;

use super::scene_gen::Minstd;

/// One comb polygon of 4·teeth + 1 vertices: (0,110), per tooth t (4t,10), (4t+2,10),
/// (4t+2,100), (4t+4,100) (the last tooth's final point left out), then (4·teeth−2,110);
/// start (1,5) in the first gap, goal (4·teeth−1,120) below the comb's back.
pub fn comb_scene(teeth: usize) -> Scene {
    let mut poly: Ring = vec![pt(0.0, 110.0)];
    for t in 0..teeth {
        let x = 4.0 * t as f64;
        poly.extend([pt(x, 10.0), pt(x + 2.0, 10.0), pt(x + 2.0, 100.0)]);
        if t + 1 != teeth {
            poly.push(pt(x + 4.0, 100.0));
        }
    }
    poly.push(pt(4.0 * teeth as f64 - 2.0, 110.0));
    let w = 4.0 * teeth as f64;
    let mut s = Scene::new(pt(1.0, 5.0), pt(w - 1.0, 120.0), vec![poly]);
    (s.width, s.height) = (w, 121.0);
    (s.convexify, s.margin) = (false, Some(0.0));
    s
}

/// `n` random triangles (corners 4 to 10 px from a centre uniform in [12, 988]², at
/// jittered thirds of a turn, rounded to 1e-3) in a 1,000 px square, overlapping as
/// they fall; start and goal at opposite corners. `convexify` as given.
pub fn triangles_scene(n: usize, convexify: bool) -> Scene {
    let mut r = Minstd(2024);
    let side = 1000.0;
    let round3 = |x: f64| (x * 1000.0).round() / 1000.0;
    let obstacles: Vec<Ring> = (0..n)
        .map(|_| {
            let cx = 12.0 + r.next() * (side - 24.0);
            let cy = 12.0 + r.next() * (side - 24.0);
            let rot = r.next() * std::f64::consts::TAU;
            (0..3)
                .map(|j| {
                    let a = rot + std::f64::consts::TAU * (j as f64 + 0.6 * (r.next() - 0.5)) / 3.0;
                    let rad = 4.0 + 6.0 * r.next();
                    pt(round3(cx + rad * a.cos()), round3(cy + rad * a.sin()))
                })
                .collect()
        })
        .collect();
    let mut s = Scene::new(pt(0.0, 0.0), pt(side, side), obstacles);
    (s.width, s.height) = (side, side);
    (s.convexify, s.margin) = (convexify, Some(0.0));
    s
}
