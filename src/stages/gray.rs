//! Stage 1, grayscale: Y = 0.299 R + 0.587 G + 0.114 B (paper formula 1), 0 black, 255 white.
//!
//! Fixed point with 16 fractional bits (the weights sum to exactly 65536), so the result
//! is formula 1 rounded to the nearest level and the loop vectorises.
//!
//! ```
//! use turnpath::stages::gray::gray_from_rgba;
//! let rgba = [255, 255, 255, 255, 0, 0, 0, 255, 255, 0, 0, 255];
//! assert_eq!(gray_from_rgba(&rgba), vec![255, 0, 76]);
//! ```

/// Weights of formula 1 in units of 1/65536: 0.299, 0.587, 0.114.
const WR: u32 = 19595;
const WG: u32 = 38470;
const WB: u32 = 7471;

/// Grayscale of RGBA pixels (alpha ignored) into `out`, which must hold one byte per pixel.
pub fn gray_into(rgba: &[u8], out: &mut [u8]) {
    debug_assert_eq!(rgba.len(), out.len() * 4);
    // Whole pixels as little-endian words vectorise better than byte gathers.
    for (px, y) in rgba.chunks_exact(4).zip(out.iter_mut()) {
        let v = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
        let (r, g, b) = (v & 0xff, (v >> 8) & 0xff, (v >> 16) & 0xff);
        *y = ((WR * r + WG * g + WB * b + 32768) >> 16) as u8;
    }
}

/// [`gray_into`] and the grey-level histogram (cleared first) in one pass over memory.
pub fn gray_histogram_into(rgba: &[u8], out: &mut [u8], hist: &mut [u32; 256]) {
    debug_assert_eq!(rgba.len(), out.len() * 4);
    // Four sub-histograms keep runs of equal pixels from stalling on one counter.
    let mut h = [[0u32; 256]; 4];
    let mut src = rgba.chunks_exact(16);
    let mut dst = out.chunks_exact_mut(4);
    for (px, y) in (&mut src).zip(&mut dst) {
        for j in 0..4 {
            let v = u32::from_le_bytes([px[4 * j], px[4 * j + 1], px[4 * j + 2], px[4 * j + 3]]);
            let (r, g, b) = (v & 0xff, (v >> 8) & 0xff, (v >> 16) & 0xff);
            let l = ((WR * r + WG * g + WB * b + 32768) >> 16) as u8;
            y[j] = l;
            h[j][l as usize] += 1;
        }
    }
    let rest = dst.into_remainder();
    gray_into(src.remainder(), rest);
    for &l in rest.iter() {
        h[0][l as usize] += 1;
    }
    for (i, o) in hist.iter_mut().enumerate() {
        *o = h[0][i] + h[1][i] + h[2][i] + h[3][i];
    }
}

/// Grayscale of RGBA pixels as a new buffer (one byte per pixel).
pub fn gray_from_rgba(rgba: &[u8]) -> Vec<u8> {
    let mut out = vec![0; rgba.len() / 4];
    gray_into(rgba, &mut out);
    out
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;

    #[test]
    fn weights_sum_to_one() {
        assert_eq!(WR + WG + WB, 65536);
    }

    #[test]
    fn matches_formula_1() {
        let rgba = [
            10u8, 200, 30, 255, 0, 255, 0, 0, 0, 0, 255, 7, 128, 128, 128, 255,
        ];
        let y = gray_from_rgba(&rgba);
        for (i, px) in rgba.chunks_exact(4).enumerate() {
            let exact = 0.299 * px[0] as f64 + 0.587 * px[1] as f64 + 0.114 * px[2] as f64;
            assert!(
                (y[i] as f64 - exact).abs() <= 0.5 + 1e-9,
                "pixel {i}: {} vs {exact}",
                y[i]
            );
        }
        assert_eq!(y[3], 128);
    }

    #[test]
    fn fused_histogram_matches() {
        let rgba: Vec<u8> = (0..4 * 37).map(|i| (i * 37 % 251) as u8).collect();
        let mut y = vec![0; 37];
        let mut h = [9u32; 256];
        gray_histogram_into(&rgba, &mut y, &mut h);
        assert_eq!(y, gray_from_rgba(&rgba));
        assert_eq!(h, crate::stages::threshold::histogram(&y));
    }

    #[test]
    fn alpha_is_ignored() {
        assert_eq!(
            gray_from_rgba(&[50, 50, 50, 0]),
            gray_from_rgba(&[50, 50, 50, 255])
        );
    }
}
