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

use crate::stages::threshold::{count_levels, sum_counts};

/// Weights of formula 1 in units of 1/65536: 0.299, 0.587, 0.114.
const WR: u32 = 19595;
const WG: u32 = 38470;
const WB: u32 = 7471;

/// Grayscale of RGBA pixels (alpha ignored) into `out`, which must hold one byte per pixel.
pub fn gray_into(rgba: &[u8], out: &mut [u8]) {
    debug_assert_eq!(rgba.len(), out.len() * 4);
    gray_kernel_body(rgba, out)
}

/// [`gray_into`] and the grey-level histogram (cleared first) in one pass over memory.
///
/// Works in blocks that stay in L1: each block is converted by the vectorised
/// [`gray_into`] kernel, then counted while it is still in cache. (Counting inside the
/// conversion loop would stop it vectorising: the counts scatter.)
pub fn gray_histogram_into(rgba: &[u8], out: &mut [u8], hist: &mut [u32; 256]) {
    debug_assert_eq!(rgba.len(), out.len() * 4);
    const BLOCK: usize = 4096; // pixels: 16 KiB in, 4 KiB out
    let kernel = gray_kernel();
    let mut h = [[0u32; 256]; 4];
    for (src, dst) in rgba.chunks(BLOCK * 4).zip(out.chunks_mut(BLOCK)) {
        kernel(src, dst);
        count_levels(dst, &mut h);
    }
    sum_counts(&h, hist);
}

/// The fastest conversion kernel this processor runs: the same code compiled for AVX2
/// when the CPU has it (32-bit multiplies in vectors; baseline x86-64 has none).
fn gray_kernel() -> fn(&[u8], &mut [u8]) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            return |rgba, out| {
                // SAFETY: only reached when the CPU reports AVX2.
                unsafe { gray_into_avx2(rgba, out) }
            };
        }
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        return gray_into_simd128;
    }
    #[allow(unreachable_code)]
    gray_into
}

/// The kernel in wasm SIMD: 16 pixels a step, 32-bit lanes, narrowed to bytes.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
fn gray_into_simd128(rgba: &[u8], out: &mut [u8]) {
    use core::arch::wasm32::*;
    let n = out.len().min(rgba.len() / 4);
    let whole = n / 16 * 16;
    let mask = u32x4_splat(0xff);
    let (wr, wg, wb, half) = (
        u32x4_splat(WR),
        u32x4_splat(WG),
        u32x4_splat(WB),
        u32x4_splat(32768),
    );
    let luma = |p: v128| {
        let r = v128_and(p, mask);
        let g = v128_and(u32x4_shr(p, 8), mask);
        let b = v128_and(u32x4_shr(p, 16), mask);
        let sum = u32x4_add(
            u32x4_add(u32x4_mul(r, wr), u32x4_mul(g, wg)),
            u32x4_add(u32x4_mul(b, wb), half),
        );
        u32x4_shr(sum, 16)
    };
    for (src, dst) in rgba[..whole * 4]
        .chunks_exact(64)
        .zip(out[..whole].chunks_exact_mut(16))
    {
        // SAFETY: each chunk holds exactly 64 (or 16) bytes; wasm loads need no alignment.
        let l = unsafe {
            let at = |k: usize| core::ptr::read_unaligned(src.as_ptr().add(16 * k) as *const v128);
            [luma(at(0)), luma(at(1)), luma(at(2)), luma(at(3))]
        };
        let bytes = u8x16_narrow_i16x8(
            u16x8_narrow_i32x4(l[0], l[1]),
            u16x8_narrow_i32x4(l[2], l[3]),
        );
        // SAFETY: `dst` is exactly 16 bytes.
        unsafe { core::ptr::write_unaligned(dst.as_mut_ptr() as *mut v128, bytes) };
    }
    gray_kernel_body(&rgba[whole * 4..n * 4], &mut out[whole..n]);
}

/// The kernel in AVX2, 32 pixels a step. Each pixel's word splits into 16-bit lanes
/// (r, b) and (g, a); `vpmaddwd` gives WR·r + WB·b and (WG/2)·g (WG itself does not fit a
/// signed 16-bit lane, but it is even), so no 32-bit multiply is needed. Same results
/// as [`gray_into`] to the bit.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn gray_into_avx2(rgba: &[u8], out: &mut [u8]) {
    use core::arch::x86_64::*;
    let n = out.len().min(rgba.len() / 4);
    let whole = n / 32 * 32;
    let low = _mm256_set1_epi16(0xff);
    let w_rb = _mm256_set1_epi32(((WB as i32) << 16) | WR as i32);
    let w_g = _mm256_set1_epi32((WG / 2) as i32);
    let half = _mm256_set1_epi32(32768);
    let order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
    let luma = |p: __m256i| {
        let rb = _mm256_and_si256(p, low);
        let ga = _mm256_srli_epi16(p, 8);
        let sum = _mm256_add_epi32(
            _mm256_madd_epi16(rb, w_rb),
            _mm256_add_epi32(_mm256_slli_epi32(_mm256_madd_epi16(ga, w_g), 1), half),
        );
        _mm256_srli_epi32(sum, 16)
    };
    let (src, dst) = (rgba.as_ptr(), out.as_mut_ptr());
    let mut i = 0;
    while i < whole {
        // SAFETY: pixels i..i+32 exist (i + 32 ≤ whole ≤ n): 128 bytes of `rgba` from
        // 4i and 32 bytes of `out` from i; unaligned loads and stores.
        // Ask for the pixels 1 KiB ahead (a hint: it never faults, even past the end).
        _mm_prefetch::<_MM_HINT_T0>(src.wrapping_add(4 * i + 1024) as *const i8);
        _mm_prefetch::<_MM_HINT_T0>(src.wrapping_add(4 * i + 1088) as *const i8);
        let at = |k: usize| luma(_mm256_loadu_si256(src.add(4 * i + 32 * k) as *const __m256i));
        let (y0, y1, y2, y3) = (at(0), at(1), at(2), at(3));
        // Packing works within 128-bit halves: groups of four pixels come out in the
        // order 0 2 4 6 1 3 5 7, which the permute puts right.
        let bytes = _mm256_packus_epi16(_mm256_packs_epi32(y0, y1), _mm256_packs_epi32(y2, y3));
        let bytes = _mm256_permutevar8x32_epi32(bytes, order);
        _mm256_storeu_si256(dst.add(i) as *mut __m256i, bytes);
        i += 32;
    }
    gray_kernel_body(&rgba[whole * 4..n * 4], &mut out[whole..n])
}

#[inline(always)]
fn gray_kernel_body(rgba: &[u8], out: &mut [u8]) {
    // Whole pixels as little-endian words vectorise better than byte gathers.
    for (px, y) in rgba.chunks_exact(4).zip(out.iter_mut()) {
        let v = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
        let (r, g, b) = (v & 0xff, (v >> 8) & 0xff, (v >> 16) & 0xff);
        *y = ((WR * r + WG * g + WB * b + 32768) >> 16) as u8;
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
    fn blocked_fast_kernel_matches_portable_over_many_blocks() {
        // Three whole blocks and a ragged tail, through whichever kernel this CPU runs.
        let n = 3 * 4096 + 123;
        let rgba: Vec<u8> = (0..4 * n).map(|i| ((i * 7919) % 256) as u8).collect();
        let mut y = vec![0; n];
        let mut h = [0u32; 256];
        gray_histogram_into(&rgba, &mut y, &mut h);
        assert_eq!(y, gray_from_rgba(&rgba));
        assert_eq!(h, crate::stages::threshold::histogram(&y));
        assert_eq!(h.iter().sum::<u32>() as usize, n);
    }

    #[test]
    fn fast_kernel_matches_portable_on_every_channel_value() {
        // Each channel through all 256 values against the others at 0, 127, 128 and 255
        // (the fixed point's carries and the 16-bit lanes' signs), alpha varying too.
        let mut rgba = Vec::new();
        for v in 0..=255u8 {
            for o in [0u8, 127, 128, 255] {
                for (r, g, b) in [(v, o, o), (o, v, o), (o, o, v), (v, v, v), (v, 255 - v, o)] {
                    rgba.extend([r, g, b, v ^ o]);
                }
            }
        }
        let n = rgba.len() / 4;
        let mut y = vec![0; n];
        let mut h = [0u32; 256];
        gray_histogram_into(&rgba, &mut y, &mut h);
        assert_eq!(y, gray_from_rgba(&rgba));
        for (i, px) in rgba.chunks_exact(4).enumerate() {
            let exact = 0.299 * px[0] as f64 + 0.587 * px[1] as f64 + 0.114 * px[2] as f64;
            assert!((y[i] as f64 - exact).abs() <= 0.5 + 1e-9, "pixel {i}");
        }
    }

    #[test]
    fn alpha_is_ignored() {
        assert_eq!(
            gray_from_rgba(&[50, 50, 50, 0]),
            gray_from_rgba(&[50, 50, 50, 255])
        );
    }
}
