//! Deterministic benchmark scenes, shared by the Rust benches (`#[path]` module). The
//! same generators are in benches/scene_gen.py and benches/scene_gen.mjs: MINSTD numbers,
//! coordinates rounded to 1e-3, so every language writes the same scene. Coordinates are
//! in the pixel-area frame (y down).

use turnpath::geom::{pt, Ring};
use turnpath::scene::Scene;

/// MINSTD generator, as in benches/scene_gen.py.
pub struct Minstd(pub u64);
impl Minstd {
    pub fn next(&mut self) -> f64 {
        self.0 = (self.0 * 48271) % 2147483647;
        self.0 as f64 / 2147483647.0
    }
}

fn round3(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

fn boxed(obstacles: Vec<Ring>, w: f64, h: f64) -> Scene {
    let mut s = Scene::new(pt(0.0, 0.0), pt(w, h), obstacles);
    s.width = w;
    s.height = h;
    s
}

/// n/10 disjoint convex 10-gons on a jittered 100 px grid, start and goal at opposite corners.
pub fn disjoint_scene(n_vertices: usize) -> Scene {
    let mut r = Minstd(12345);
    let polys = n_vertices / 10;
    let cols = (polys as f64).sqrt().ceil() as usize;
    let rows = polys.div_ceil(cols);
    let mut obstacles: Vec<Ring> = Vec::with_capacity(polys);
    for i in 0..polys {
        let cx = 100.0 * ((i % cols) as f64 + 0.5) + (r.next() - 0.5) * 20.0;
        let cy = 100.0 * ((i / cols) as f64 + 0.5) + (r.next() - 0.5) * 20.0;
        let rad = 25.0 + r.next() * 15.0;
        let rot = r.next() * 2.0 * std::f64::consts::PI;
        obstacles.push(
            (0..10)
                .map(|j| {
                    let a = rot + 2.0 * std::f64::consts::PI * j as f64 / 10.0;
                    pt(round3(cx + rad * a.cos()), round3(cy + rad * a.sin()))
                })
                .collect(),
        );
    }
    boxed(obstacles, cols as f64 * 100.0, rows as f64 * 100.0)
}

/// Exactly `n_vertices` vertices in random convex polygons (3 to 10 corners on a tilted
/// ellipse of random size, aspect and position), kept disjoint by rejection: a polygon
/// whose bounding circle comes within 2 px of another's is drawn again. Both planners
/// then see the same free space with nothing to merge. Start and goal at opposite corners
/// of a square box, every polygon at least 2 px inside it.
pub fn random_scene(n_vertices: usize) -> Scene {
    let mut r = Minstd(54321);
    let side = (n_vertices as f64 / 6.5).sqrt().ceil() * 90.0;
    let (mut obstacles, mut circles): (Vec<Ring>, Vec<[f64; 3]>) = (Vec::new(), Vec::new());
    let mut total = 0;
    while total < n_vertices {
        let rest = n_vertices - total;
        let mut k = 3 + (r.next() * 8.0).floor() as usize;
        if rest < k + 3 {
            k = rest;
        }
        let (cx, cy, rad) = loop {
            let rad = 10.0 + r.next() * 38.0;
            let cx = rad + 2.0 + r.next() * (side - 2.0 * rad - 4.0);
            let cy = rad + 2.0 + r.next() * (side - 2.0 * rad - 4.0);
            let clear = circles.iter().all(|&[x, y, q]| {
                let (dx, dy, d) = (cx - x, cy - y, rad + q + 2.0);
                dx * dx + dy * dy >= d * d
            });
            if clear {
                break (cx, cy, rad);
            }
        };
        circles.push([cx, cy, rad]);
        let aspect = 0.5 + 0.5 * r.next();
        let tilt = r.next() * 2.0 * std::f64::consts::PI;
        let rot = r.next() * 2.0 * std::f64::consts::PI;
        let (ct, st) = (tilt.cos(), tilt.sin());
        obstacles.push(
            (0..k)
                .map(|j| {
                    let slot = j as f64 + 0.6 * (r.next() - 0.5);
                    let a = rot + 2.0 * std::f64::consts::PI * slot / k as f64;
                    let (u, v) = (rad * a.cos(), rad * aspect * a.sin());
                    pt(round3(cx + u * ct - v * st), round3(cy + u * st + v * ct))
                })
                .collect(),
        );
        total += k;
    }
    boxed(obstacles, side, side)
}
