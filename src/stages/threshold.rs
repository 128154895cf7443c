//! Stage 2, binarization: Otsu's threshold (paper formula 2) or a manual one, and which
//! side is obstacle (dark obstacles on a light ground by default).
//!
//! Output is a flat `Vec<u8>` with 1 = obstacle, 0 = ground. A uniform image (one grey
//! level) has no obstacles: Otsu returns `None` and the caller clears the binary image.
//!
//! ```
//! use turnpath::stages::threshold::{binarize, Polarity, histogram, otsu_threshold};
//! let gray = [10, 12, 200, 210, 11, 205];
//! let t = otsu_threshold(&histogram(&gray)).unwrap();
//! assert!((12..200).contains(&t));
//! assert_eq!(binarize(&gray, t, Polarity::Dark), vec![1, 1, 0, 0, 1, 0]);
//! ```

/// Which side of the threshold is obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Polarity {
    /// Dark obstacles on a light ground (the paper's figures; default).
    #[default]
    Dark,
    /// Light obstacles on a dark ground.
    Light,
}

/// A binary image: one byte per pixel, 1 = obstacle.
pub type Binary = Vec<u8>;

/// Grey-level histogram into `hist` (cleared first). Four interleaved sub-histograms
/// keep consecutive equal pixels from stalling on one counter.
pub fn histogram_into(gray: &[u8], hist: &mut [u32; 256]) {
    let mut h = [[0u32; 256]; 4];
    count_levels(gray, &mut h);
    sum_counts(&h, hist);
}

/// Add each level of `gray` to four interleaved sub-histograms, so runs of equal pixels do
/// not stall on one counter; [`sum_counts`] folds them into one.
///
/// Blocks of 32 equal pixels (the uniform ground and insides of most scenes) are found
/// with four word compares and counted in a register, not pixel by pixel.
pub fn count_levels(gray: &[u8], h: &mut [[u32; 256]; 4]) {
    const ONES: u64 = 0x0101_0101_0101_0101;
    let word = |b: &[u8], i: usize| {
        let mut bytes = [0u8; 8];
        bytes.copy_from_slice(&b[i..i + 8]);
        u64::from_le_bytes(bytes)
    };
    // The current run of uniform blocks: its level and pixel count, not yet in `h`.
    let (mut run_level, mut run_count) = (0usize, 0u32);
    let mut blocks = gray.chunks_exact(32);
    for b in &mut blocks {
        let splat = b[0] as u64 * ONES;
        let differ = (word(b, 0) ^ splat)
            | (word(b, 8) ^ splat)
            | (word(b, 16) ^ splat)
            | (word(b, 24) ^ splat);
        if differ == 0 {
            if b[0] as usize == run_level {
                run_count += 32;
            } else {
                h[0][run_level] += run_count;
                (run_level, run_count) = (b[0] as usize, 32);
            }
        } else {
            count_quads(b, h);
        }
    }
    h[0][run_level] += run_count;
    count_quads(blocks.remainder(), h);
}

/// Pixel-by-pixel counting, four pixels a step into the four sub-histograms.
fn count_quads(gray: &[u8], h: &mut [[u32; 256]; 4]) {
    let mut quads = gray.chunks_exact(4);
    for q in &mut quads {
        h[0][q[0] as usize] += 1;
        h[1][q[1] as usize] += 1;
        h[2][q[2] as usize] += 1;
        h[3][q[3] as usize] += 1;
    }
    for &v in quads.remainder() {
        h[0][v as usize] += 1;
    }
}

/// The histogram that [`count_levels`]' sub-histograms add up to.
pub fn sum_counts(h: &[[u32; 256]; 4], hist: &mut [u32; 256]) {
    for (i, out) in hist.iter_mut().enumerate() {
        *out = h[0][i] + h[1][i] + h[2][i] + h[3][i];
    }
}

/// The histogram as a new array.
pub fn histogram(gray: &[u8]) -> [u32; 256] {
    let mut hist = [0; 256];
    histogram_into(gray, &mut hist);
    hist
}

/// Otsu's threshold t (classes `≤ t` and `> t`) maximising the between-class variance,
/// or `None` when the image has fewer than two grey levels. Of equal maxima the middle
/// of the plateau is taken, so a two-level image splits half-way between its levels.
pub fn otsu_threshold(hist: &[u32; 256]) -> Option<u8> {
    let total: f64 = hist.iter().map(|&n| n as f64).sum();
    if hist.iter().filter(|&&n| n > 0).count() < 2 {
        return None;
    }
    let sum_all: f64 = hist
        .iter()
        .enumerate()
        .map(|(i, &n)| i as f64 * n as f64)
        .sum();
    let (mut w0, mut sum0) = (0.0f64, 0.0f64);
    let mut best = -1.0f64;
    let (mut best_lo, mut best_hi) = (0usize, 0usize);
    for (t, &n) in hist.iter().enumerate().take(255) {
        w0 += n as f64;
        sum0 += t as f64 * n as f64;
        let w1 = total - w0;
        if w0 == 0.0 || w1 == 0.0 {
            continue;
        }
        let mu0 = sum0 / w0;
        let mu1 = (sum_all - sum0) / w1;
        let between = w0 * w1 * (mu0 - mu1) * (mu0 - mu1);
        // Relative tolerance: the plateau between two levels has exactly equal variance.
        if between > best * (1.0 + 1e-12) {
            best = between;
            best_lo = t;
            best_hi = t;
        } else if (between - best).abs() <= best * 1e-12 {
            best_hi = t;
        }
    }
    Some(((best_lo + best_hi) / 2) as u8)
}

/// Binarize into `out` (one byte per pixel): 1 where the pixel is obstacle.
/// Dark: `gray ≤ t`; light: `gray > t`.
pub fn binarize_into(gray: &[u8], t: u8, polarity: Polarity, out: &mut [u8]) {
    debug_assert_eq!(gray.len(), out.len());
    match polarity {
        Polarity::Dark => {
            for (o, &g) in out.iter_mut().zip(gray) {
                *o = (g <= t) as u8;
            }
        }
        Polarity::Light => {
            for (o, &g) in out.iter_mut().zip(gray) {
                *o = (g > t) as u8;
            }
        }
    }
}

/// [`binarize_into`] only inside `boxes` (`[x0, y0, x1, y1]`, inclusive, clipped to the
/// image) of a `width`-wide image; `out` is left as it is elsewhere. Gives the whole
/// binary image when `out` is 0 outside the boxes and they hold every obstacle pixel
/// (the tracer's boxes: [`Tracer::boxes`]).
///
/// [`Tracer::boxes`]: crate::stages::boundaries::Tracer::boxes
///
/// ```
/// use turnpath::stages::threshold::Polarity;
/// use turnpath::stages::threshold::binarize_boxes_into;
/// let gray = [9, 9, 200,
///             9, 9, 200];
/// let mut out = [7; 6];
/// binarize_boxes_into(&gray, 3, 100, Polarity::Dark, &[[1, 0, 2, 1]], &mut out);
/// assert_eq!(out, [7, 1, 0, 7, 1, 0]);
/// ```
pub fn binarize_boxes_into(
    gray: &[u8],
    width: usize,
    t: u8,
    polarity: Polarity,
    boxes: &[[u32; 4]],
    out: &mut [u8],
) {
    debug_assert_eq!(gray.len(), out.len());
    if width == 0 {
        return;
    }
    let height = gray.len() / width;
    for b in boxes {
        let (x0, y0) = (b[0] as usize, b[1] as usize);
        let (x1, y1) = (
            (b[2] as usize).min(width - 1),
            (b[3] as usize).min(height.saturating_sub(1)),
        );
        if x0 > x1 || y0 > y1 || height == 0 {
            continue;
        }
        for y in y0..=y1 {
            let r = y * width + x0..y * width + x1 + 1;
            binarize_into(&gray[r.clone()], t, polarity, &mut out[r]);
        }
    }
}

/// Binarize as a new buffer.
pub fn binarize(gray: &[u8], t: u8, polarity: Polarity) -> Binary {
    let mut out = vec![0; gray.len()];
    binarize_into(gray, t, polarity, &mut out);
    out
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;

    #[test]
    fn histogram_counts_every_pixel() {
        let gray = [0u8, 0, 255, 7, 7, 7, 7];
        let h = histogram(&gray);
        assert_eq!((h[0], h[7], h[255]), (2, 4, 1));
        assert_eq!(h.iter().sum::<u32>(), 7);
    }

    #[test]
    fn uniform_blocks_count_like_single_pixels() {
        // Runs of uniform 32-pixel blocks (one level, then another, then the first again),
        // blocks differing only in their last pixel, and a ragged tail.
        let mut gray = vec![255u8; 32 * 5];
        gray.extend(vec![0u8; 64]);
        gray.extend(vec![255u8; 32]);
        let mut mixed = vec![9u8; 32];
        mixed[31] = 10;
        gray.extend(&mixed);
        gray.extend((0..77).map(|i| (i * 31 % 256) as u8));
        let mut naive = [0u32; 256];
        for &v in &gray {
            naive[v as usize] += 1;
        }
        assert_eq!(histogram(&gray), naive);
        assert_eq!(histogram(&gray[3..]), {
            let mut n = naive;
            n[255] -= 3;
            n
        });
    }

    #[test]
    fn uniform_image_has_no_threshold() {
        assert_eq!(otsu_threshold(&histogram(&[0; 9])), None);
        assert_eq!(otsu_threshold(&histogram(&[255; 9])), None);
        assert_eq!(otsu_threshold(&histogram(&[])), None);
    }

    #[test]
    fn two_levels_split_half_way() {
        let mut gray = vec![32u8; 50];
        gray.extend(vec![255u8; 150]);
        assert_eq!(otsu_threshold(&histogram(&gray)), Some(143));
    }

    #[test]
    fn otsu_matches_brute_force() {
        // Three clusters: the best split is found by exhaustive search.
        let mut gray = Vec::new();
        for (level, n) in [(20u8, 30), (25, 10), (120, 25), (130, 5), (240, 40)] {
            gray.extend(std::iter::repeat_n(level, n));
        }
        let h = histogram(&gray);
        let t = otsu_threshold(&h).unwrap() as usize;
        let var = |t: usize| {
            let (mut w0, mut s0, mut w1, mut s1) = (0.0, 0.0, 0.0, 0.0);
            for (i, &n) in h.iter().enumerate() {
                if i <= t {
                    w0 += n as f64;
                    s0 += (i as f64) * n as f64;
                } else {
                    w1 += n as f64;
                    s1 += (i as f64) * n as f64;
                }
            }
            if w0 == 0.0 || w1 == 0.0 {
                return 0.0;
            }
            w0 * w1 * (s0 / w0 - s1 / w1).powi(2)
        };
        let best = (0..255).map(var).fold(0.0, f64::max);
        assert!((var(t) - best).abs() <= best * 1e-9);
    }

    #[test]
    fn polarity_picks_the_side() {
        let gray = [0u8, 100, 101, 255];
        assert_eq!(binarize(&gray, 100, Polarity::Dark), vec![1, 1, 0, 0]);
        assert_eq!(binarize(&gray, 100, Polarity::Light), vec![0, 0, 1, 1]);
    }
}
