//! Rasterising polygons into RGBA images (antialiased or not): the test images of the
//! paper's Tables 1 and 2, the app's image examples and the benchmarks' inputs. Also
//! small deterministic degradations for tests (Gaussian noise, specks).
//!
//! Pixel (x, y) covers [x, x+1) × [y, y+1). Hard rendering fills a pixel when its centre
//! is inside (even-odd rule per polygon, union over polygons); antialiased rendering
//! blends by the covered fraction of a 4×4 grid of samples.
//!
//! ```
//! use turnpath::geom::pt;
//! use turnpath::raster::{render_polygons, DARK, WHITE};
//! let square = vec![pt(1.0, 1.0), pt(1.0, 3.0), pt(3.0, 3.0), pt(3.0, 1.0)];
//! let rgba = render_polygons(&[square], 4, 4, DARK, WHITE, false);
//! assert_eq!(&rgba[0..4], &WHITE);
//! assert_eq!(&rgba[(1 * 4 + 1) * 4..(1 * 4 + 1) * 4 + 4], &DARK);
//! ```

use crate::geom::Point;

/// An RGBA colour.
pub type Rgba = [u8; 4];
/// The app's obstacle colour, #202020.
pub const DARK: Rgba = [0x20, 0x20, 0x20, 255];
/// The background colour, white.
pub const WHITE: Rgba = [255, 255, 255, 255];

/// Samples per pixel side when antialiasing.
const AA: usize = 4;

/// Render `polygons` in `fill` on `ground` into a new `width × height` RGBA buffer.
pub fn render_polygons(
    polygons: &[Vec<Point>],
    width: u32,
    height: u32,
    fill: Rgba,
    ground: Rgba,
    antialias: bool,
) -> Vec<u8> {
    let (w, h) = (width as usize, height as usize);
    let coverage = coverage(polygons, w, h, if antialias { AA } else { 1 });
    let mut out = vec![0u8; w * h * 4];
    for (px, &c) in out.chunks_exact_mut(4).zip(&coverage) {
        for ch in 0..4 {
            let (f, g) = (fill[ch] as f32, ground[ch] as f32);
            px[ch] = (g + (f - g) * c).round().clamp(0.0, 255.0) as u8;
        }
    }
    out
}

/// Covered fraction of each pixel, with `s × s` samples per pixel.
pub fn coverage(polygons: &[Vec<Point>], w: usize, h: usize, s: usize) -> Vec<f32> {
    let mut cov = vec![0f32; w * h];
    let mut mask = vec![0u8; w * s];
    let mut xs: Vec<f64> = Vec::new();
    let weight = 1.0 / (s * s) as f32;
    for sy in 0..h * s {
        let y = (sy as f64 + 0.5) / s as f64;
        mask.fill(0);
        for poly in polygons {
            xs.clear();
            let n = poly.len();
            for i in 0..n {
                let (a, b) = (poly[i], poly[(i + 1) % n]);
                if (a.y > y) != (b.y > y) {
                    xs.push(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
                }
            }
            crate::geom::sort_by_f64_key(&mut xs, |&x| x);
            for pair in xs.chunks_exact(2) {
                // Samples j with (j + ½)/s in [x0, x1).
                let j0 = (pair[0] * s as f64 - 0.5).ceil().max(0.0) as usize;
                let j1 = ((pair[1] * s as f64 - 0.5).ceil().max(0.0) as usize).min(w * s);
                for m in mask.iter_mut().take(j1).skip(j0) {
                    *m = 1;
                }
            }
        }
        let row = &mut cov[(sy / s) * w..(sy / s + 1) * w];
        for (x, c) in row.iter_mut().enumerate() {
            let hits: u32 = mask[x * s..(x + 1) * s].iter().map(|&m| m as u32).sum();
            *c += hits as f32 * weight;
        }
    }
    cov
}

/// Regular polygon: `n` vertices on a circle, the first at angle `phase` (radians).
pub fn regular_polygon(cx: f64, cy: f64, radius: f64, n: usize, phase: f64) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let a = phase + i as f64 * std::f64::consts::TAU / n as f64;
            crate::geom::pt(cx + radius * a.cos(), cy + radius * a.sin())
        })
        .collect()
}

/// Rotate points by `angle` (radians) about `(cx, cy)`.
pub fn rotate(points: &[Point], cx: f64, cy: f64, angle: f64) -> Vec<Point> {
    let (s, c) = angle.sin_cos();
    points
        .iter()
        .map(|p| {
            let (dx, dy) = (p.x - cx, p.y - cy);
            crate::geom::pt(cx + c * dx - s * dy, cy + s * dx + c * dy)
        })
        .collect()
}

/// A small deterministic generator (xorshift64*), so test images are reproducible.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// A generator from `seed` (any value, 0 included).
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// The next pseudo-random 64 bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(1e-300);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// Add Gaussian noise of `sigma` grey levels to R, G and B, independently per channel.
pub fn add_gaussian_noise(rgba: &mut [u8], sigma: f64, seed: u64) {
    let mut rng = Rng::new(seed);
    for px in rgba.chunks_exact_mut(4) {
        for c in px.iter_mut().take(3) {
            *c = (*c as f64 + sigma * rng.normal()).round().clamp(0.0, 255.0) as u8;
        }
    }
}

/// Paint a filled disc (hard edge) of `colour`.
pub fn draw_disc(rgba: &mut [u8], width: u32, height: u32, cx: f64, cy: f64, r: f64, colour: Rgba) {
    let (w, h) = (width as i64, height as i64);
    let (x0, x1) = (
        ((cx - r).floor() as i64).max(0),
        ((cx + r).ceil() as i64).min(w - 1),
    );
    let (y0, y1) = (
        ((cy - r).floor() as i64).max(0),
        ((cy + r).ceil() as i64).min(h - 1),
    );
    for y in y0..=y1 {
        for x in x0..=x1 {
            let (dx, dy) = (x as f64 + 0.5 - cx, y as f64 + 0.5 - cy);
            if dx * dx + dy * dy <= r * r {
                let i = ((y * w + x) * 4) as usize;
                rgba[i..i + 4].copy_from_slice(&colour);
            }
        }
    }
}

/// Encode as JPEG at `quality` and decode again (with the `cli` feature, natively: the
/// decoders are the CLI's).
#[cfg(all(feature = "cli", not(target_arch = "wasm32")))]
pub fn jpeg_roundtrip(rgba: &[u8], width: u32, height: u32, quality: u8) -> Option<Vec<u8>> {
    use image::codecs::jpeg::JpegEncoder;
    let rgb: Vec<u8> = rgba
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    let mut bytes = Vec::new();
    JpegEncoder::new_with_quality(&mut bytes, quality)
        .encode(&rgb, width, height, image::ExtendedColorType::Rgb8)
        .ok()?;
    let img = image::load_from_memory_with_format(&bytes, image::ImageFormat::Jpeg).ok()?;
    Some(img.to_rgba8().into_raw())
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;
    use crate::geom::pt;

    #[test]
    fn coverage_of_half_pixels() {
        // A rectangle from x = 0.5 to 2.5 covers half of pixels 0 and 2 and all of pixel 1.
        let r = vec![pt(0.5, 0.0), pt(0.5, 1.0), pt(2.5, 1.0), pt(2.5, 0.0)];
        let c = coverage(&[r], 3, 1, 4);
        assert_eq!(c, vec![0.5, 1.0, 0.5]);
    }

    #[test]
    fn area_is_preserved() {
        let tri = vec![pt(2.0, 3.0), pt(17.3, 5.1), pt(8.2, 18.7)];
        let area = crate::geom::signed_area2(&tri).abs() / 2.0;
        let c: f32 = coverage(&[tri], 20, 20, 4).iter().sum();
        assert!((c as f64 - area).abs() < 0.02 * area, "{c} vs {area}");
    }

    #[test]
    fn union_of_overlapping_polygons() {
        let a = vec![pt(0.0, 0.0), pt(0.0, 2.0), pt(2.0, 2.0), pt(2.0, 0.0)];
        let b = vec![pt(1.0, 0.0), pt(1.0, 2.0), pt(3.0, 2.0), pt(3.0, 0.0)];
        let c = coverage(&[a, b], 4, 2, 1);
        assert_eq!(c, vec![1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0, 0.0]);
    }

    #[test]
    fn noise_is_deterministic() {
        let mut a = vec![128u8; 400];
        let mut b = a.clone();
        add_gaussian_noise(&mut a, 25.0, 7);
        add_gaussian_noise(&mut b, 25.0, 7);
        assert_eq!(a, b);
        let mean: f64 = a.chunks(4).map(|p| p[0] as f64).sum::<f64>() / 100.0;
        assert!((mean - 128.0).abs() < 10.0);
    }
}
