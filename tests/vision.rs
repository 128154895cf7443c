//! Accuracy of the vision pipeline on the paper's Tables 1 and 2, rendered, and on the
//! variants of issue 3 item 3: noise + specks, JPEG q30 (native), rotation, colour,
//! light-on-dark and twice the size. Every true vertex within 3 px, no extra corners,
//! mean error ≤ 1 px (≤ 0.5 px on clean renders); on clean renders every corner within
//! 0.5 px antialiased and 1 px hard-edged (why: `hard_edged_corners_are_ambiguous`).

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use turnpath::detect::{DetectOptions, Detection, Detector, Polarity};
use turnpath::geom::{pt, Point};
use turnpath::raster::{self, Rgba, DARK, WHITE};

const TABLE1: &str = include_str!("data/table1.json");
const TABLE2: &str = include_str!("data/table2.json");

fn load(text: &str) -> (u32, u32, Vec<Vec<Point>>) {
    let v: serde_json::Value = serde_json::from_str(text).unwrap();
    let size = v["size"].as_array().unwrap();
    let objects = v["objects"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| {
            o.as_array()
                .unwrap()
                .iter()
                .map(|p| pt(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                .collect()
        })
        .collect();
    (
        size[0].as_u64().unwrap() as u32,
        size[1].as_u64().unwrap() as u32,
        objects,
    )
}

fn centroid(p: &[Point]) -> Point {
    let n = p.len() as f64;
    pt(
        p.iter().map(|q| q.x).sum::<f64>() / n,
        p.iter().map(|q| q.y).sum::<f64>() / n,
    )
}

/// Errors (px) of every true vertex to its nearest detected vertex, after checking that
/// each true polygon has exactly one detected object with exactly as many vertices.
fn vertex_errors(truth: &[Vec<Point>], found: &Detection) -> Result<Vec<f64>, String> {
    if found.objects.len() != truth.len() {
        return Err(format!(
            "{} objects found, {} expected",
            found.objects.len(),
            truth.len()
        ));
    }
    let mut errors = Vec::new();
    for (i, t) in truth.iter().enumerate() {
        let c = centroid(t);
        let o = found
            .objects
            .iter()
            .filter(|o| !o.polygon.exterior.is_empty())
            .min_by(|a, b| {
                let da = (centroid(&a.polygon.exterior) - c).norm();
                let db = (centroid(&b.polygon.exterior) - c).norm();
                da.total_cmp(&db)
            })
            .ok_or("no object with turning points")?;
        if o.polygon.exterior.len() != t.len() {
            return Err(format!(
                "object {i}: {} turning points, {} expected: {:?}",
                o.polygon.exterior.len(),
                t.len(),
                o.polygon
                    .exterior
                    .iter()
                    .map(|p| (p.x, p.y))
                    .collect::<Vec<_>>()
            ));
        }
        for v in t {
            let e = o
                .polygon
                .exterior
                .iter()
                .map(|p| (p - v).norm())
                .fold(f64::INFINITY, f64::min);
            errors.push(e);
        }
    }
    Ok(errors)
}

fn check(
    name: &str,
    truth: &[Vec<Point>],
    rgba: &[u8],
    w: u32,
    h: u32,
    opts: &DetectOptions,
    mean_limit: f64,
) -> (f64, f64) {
    let found = Detector::new().detect(rgba, w, h, opts).unwrap();
    // The paper's pictures are photos by the rule itself (no test forces the reading).
    assert!(!found.map, "{name}: read as a map ({})", found.reason);
    let errors = vertex_errors(truth, &found).unwrap_or_else(|e| panic!("{name}: {e}"));
    let mean = errors.iter().sum::<f64>() / errors.len() as f64;
    let max = errors.iter().cloned().fold(0.0, f64::max);
    println!(
        "{name}: mean {mean:.3} px, max {max:.3} px over {} vertices",
        errors.len()
    );
    assert!(max <= 3.0, "{name}: max error {max:.3} px > 3");
    assert!(
        mean <= mean_limit,
        "{name}: mean error {mean:.3} px > {mean_limit}"
    );
    (mean, max)
}

fn render(polys: &[Vec<Point>], w: u32, h: u32, fill: Rgba, ground: Rgba, aa: bool) -> Vec<u8> {
    raster::render_polygons(polys, w, h, fill, ground, aa)
}

fn scaled(polys: &[Vec<Point>], s: f64) -> Vec<Vec<Point>> {
    polys
        .iter()
        .map(|p| p.iter().map(|q| pt(q.x * s, q.y * s)).collect())
        .collect()
}

fn rotated(polys: &[Vec<Point>], angle_deg: f64) -> Vec<Vec<Point>> {
    polys
        .iter()
        .map(|p| {
            let c = centroid(p);
            raster::rotate(p, c.x, c.y, angle_deg.to_radians())
        })
        .collect()
}

/// Noise σ = 25 on every channel plus specks: small dark dots on the ground (noise
/// objects) and small light dots inside obstacles (holes), away from the outlines.
fn noisy(polys: &[Vec<Point>], w: u32, h: u32, seed: u64) -> Vec<u8> {
    let mut rgba = render(polys, w, h, DARK, WHITE, true);
    let mut rng = raster::Rng::new(seed);
    let near_outline = |x: f64, y: f64| {
        polys.iter().any(|p| {
            (0..p.len()).any(|i| {
                turnpath::geom::dist_point_segment(pt(x, y), p[i], p[(i + 1) % p.len()]) < 8.0
            })
        })
    };
    let mut placed = 0;
    while placed < 40 {
        let (x, y) = (rng.uniform() * w as f64, rng.uniform() * h as f64);
        if near_outline(x, y) {
            continue;
        }
        let inside = polys
            .iter()
            .any(|p| turnpath::geom::point_strictly_inside(pt(x, y), p));
        // Up to ~3 px across at 320×240 and ~8 px at 1024×768: below the default Tb.
        let r = 0.7 + rng.uniform() * (w as f64 / 320.0);
        raster::draw_disc(&mut rgba, w, h, x, y, r, if inside { WHITE } else { DARK });
        placed += 1;
    }
    raster::add_gaussian_noise(&mut rgba, 25.0, seed);
    rgba
}

fn light() -> DetectOptions {
    DetectOptions {
        polarity: Polarity::Light,
        ..DetectOptions::default()
    }
}

const COLOUR_FILL: Rgba = [30, 90, 200, 255];
const COLOUR_GROUND: Rgba = [240, 200, 120, 255];

macro_rules! table_cases {
    ($table:ident, $data:expr) => {
        mod $table {
            #[cfg(target_arch = "wasm32")]
            use wasm_bindgen_test::wasm_bindgen_test as test;

            use super::*;

            fn data() -> (u32, u32, Vec<Vec<Point>>) {
                load($data)
            }

            #[test]
            fn clean_antialiased() {
                let (w, h, t) = data();
                let rgba = render(&t, w, h, DARK, WHITE, true);
                let (_, max) = check(
                    "clean antialiased",
                    &t,
                    &rgba,
                    w,
                    h,
                    &DetectOptions::default(),
                    0.5,
                );
                assert!(max <= 0.5, "clean antialiased: a corner {max:.3} px off");
            }

            #[test]
            fn clean_hard() {
                let (w, h, t) = data();
                let rgba = render(&t, w, h, DARK, WHITE, false);
                // Two grey levels, separate compact shapes: read as a photo by the rule
                // (not forced), so the paper's pipeline finds the corners.
                let (_, max) = check(
                    "clean hard",
                    &t,
                    &rgba,
                    w,
                    h,
                    &DetectOptions::default(),
                    0.5,
                );
                // Not 0.5 px: a hard-edged picture leaves some corners of the paper's
                // shapes free by about a pixel (see `hard_edged_corners_are_ambiguous`).
                assert!(max <= 1.0, "clean hard: a corner {max:.3} px off");
            }

            #[test]
            fn raw_pixel_corners_within_3px() {
                let (w, h, t) = data();
                let rgba = render(&t, w, h, DARK, WHITE, true);
                let opts = DetectOptions {
                    raw: true,
                    ..DetectOptions::default()
                };
                check("raw (paper)", &t, &rgba, w, h, &opts, 3.0);
            }

            #[test]
            fn noise_and_specks() {
                let (w, h, t) = data();
                let rgba = noisy(&t, w, h, 11);
                check(
                    "noise σ=25 + specks",
                    &t,
                    &rgba,
                    w,
                    h,
                    &DetectOptions::default(),
                    1.0,
                );
            }

            #[test]
            fn rotated_shapes() {
                // Each shape alone (rotated neighbours could overlap), when it stays inside.
                let (w, h, t) = data();
                let mut tested = 0;
                for angle in [7.0, 23.5, 41.0, 67.3, 113.0, 151.7] {
                    for (i, shape) in rotated(&t, angle).into_iter().enumerate() {
                        let inside = shape.iter().all(|p| {
                            p.x > 2.0 && p.y > 2.0 && p.x < w as f64 - 2.0 && p.y < h as f64 - 2.0
                        });
                        if !inside {
                            continue;
                        }
                        let one = vec![shape];
                        let rgba = render(&one, w, h, DARK, WHITE, true);
                        let name = format!("rotated {angle}° object {i}");
                        check(&name, &one, &rgba, w, h, &DetectOptions::default(), 1.0);
                        tested += 1;
                    }
                }
                assert!(tested >= 15, "only {tested} rotated shapes fit");
            }

            #[test]
            fn coloured() {
                let (w, h, t) = data();
                let rgba = render(&t, w, h, COLOUR_FILL, COLOUR_GROUND, true);
                check("coloured", &t, &rgba, w, h, &DetectOptions::default(), 1.0);
            }

            #[test]
            fn light_on_dark() {
                let (w, h, t) = data();
                let rgba = render(&t, w, h, WHITE, DARK, true);
                check("light on dark", &t, &rgba, w, h, &light(), 1.0);
            }

            #[test]
            fn twice_the_size() {
                let (w, h, t) = data();
                let t2 = scaled(&t, 2.0);
                let rgba = render(&t2, 2 * w, 2 * h, DARK, WHITE, true);
                check(
                    "2× size",
                    &t2,
                    &rgba,
                    2 * w,
                    2 * h,
                    &DetectOptions::default(),
                    1.0,
                );
            }

            #[cfg(not(target_arch = "wasm32"))]
            #[test]
            fn jpeg_quality_30() {
                let (w, h, t) = data();
                let rgba = render(&t, w, h, DARK, WHITE, true);
                let jpeg = raster::jpeg_roundtrip(&rgba, w, h, 30).unwrap();
                check("JPEG q30", &t, &jpeg, w, h, &DetectOptions::default(), 1.0);
            }
        }
    };
}

table_cases!(table1, TABLE1);
table_cases!(table2, TABLE2);

/// Why the hard-edged renders are held to 1 px at a corner and the antialiased ones to
/// 0.5: the paper's vertices are whole pixels, so pixel centres lie exactly on its sides,
/// and a corner can slide along a side by almost a pixel without one pixel of the
/// hard-edged picture changing, the true corner at one end of that range. No reading of
/// the picture tells those polygons apart; the middle of them is ~0.5 px from the truth
/// with the other corners exact, more where two such sides meet (Table 2's 16-gon: 0.92).
#[test]
fn hard_edged_corners_are_ambiguous() {
    let (w, h, t) = load(TABLE2);
    let (w, h) = (w as usize, h as usize);
    let shape = &t[4];
    let picture = raster::coverage(std::slice::from_ref(shape), w, h, 1);
    let moved = |i: usize, dx: f64, dy: f64| {
        let mut p = shape.clone();
        p[i] = pt(p[i].x + dx, p[i].y + dy);
        raster::coverage(&[p], w, h, 1) == picture
    };
    // Vertex 9, (809, 686): anywhere from x = 808.05 to 809 on y = 686, not beyond.
    assert_eq!(shape[9], pt(809.0, 686.0));
    for dx in [-0.95, -0.6, -0.3, -0.05] {
        assert!(moved(9, dx, 0.0), "(809{dx:+}, 686) changes the picture");
    }
    assert!(!moved(9, -1.0, 0.0) && !moved(9, 0.05, 0.0) && !moved(9, 0.0, 0.05));
    // Vertex 13, (885, 508): anywhere from y = 508 to 509 on x = 885.
    assert_eq!(shape[13], pt(885.0, 508.0));
    for dy in [0.05, 0.5, 0.95] {
        assert!(moved(13, 0.0, dy), "(885, 508{dy:+}) changes the picture");
    }
    assert!(!moved(13, 0.0, -0.05) && !moved(13, 0.05, 0.0));
    // Antialiased, the same moves change the picture: the grey levels place the corner.
    let grey = raster::coverage(std::slice::from_ref(shape), w, h, 4);
    let mut p = shape.clone();
    p[9] = pt(808.5, 686.0);
    assert_ne!(raster::coverage(&[p], w, h, 4), grey);
}

#[test]
fn detector_reuse_gives_identical_results() {
    let (w, h, t) = load(TABLE1);
    let rgba = render(&t, w, h, DARK, WHITE, true);
    let mut d = Detector::new();
    let a = d.detect(&rgba, w, h, &DetectOptions::default()).unwrap();
    let (w2, h2, t2) = load(TABLE2);
    let other = render(&t2, w2, h2, DARK, WHITE, true);
    d.detect(&other, w2, h2, &DetectOptions::default()).unwrap();
    let b = d.detect(&rgba, w, h, &DetectOptions::default()).unwrap();
    assert_eq!(a, b);
    assert_eq!(d.gray().len(), (w * h) as usize);
}

#[test]
fn traced_points_are_obstacle_pixels_and_close() {
    let (w, h, t) = load(TABLE2);
    let rgba = noisy(&t, w, h, 5);
    let mut d = Detector::new();
    let found = d.detect(&rgba, w, h, &DetectOptions::default()).unwrap();
    for o in &found.objects {
        assert_eq!(o.g.len(), o.boundary.len());
        for (i, p) in o.boundary.iter().enumerate() {
            assert!(p[0] < w && p[1] < h);
            assert_eq!(d.binary()[(p[1] * w + p[0]) as usize], 1);
            let q = o.boundary[(i + 1) % o.boundary.len()];
            assert!(p[0].abs_diff(q[0]) <= 1 && p[1].abs_diff(q[1]) <= 1);
        }
        assert!(o.corners.iter().all(|&c| (c as usize) < o.boundary.len()));
        assert!(o.corners.windows(2).all(|c| c[0] < c[1]));
    }
}

// The vision stages' other test files, modules of this one binary (one link per topic).
#[path = "vision/vision_cli.rs"]
mod vision_cli;
#[path = "vision/vision_props.rs"]
mod vision_props;
