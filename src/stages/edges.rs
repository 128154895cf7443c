//! Stage 3, Sobel edge detection on the binary image (paper, "Edge detection"): an
//! obstacle pixel is an edge pixel (1) when the Sobel gradient there is not zero;
//! everything else is 0. Pixels outside the image count as ground, so obstacles
//! touching the border have edges there.
//!
//! The tracer (stage 4) follows the binary image itself, which holds the same outer
//! boundary; this map is what the paper draws and what the app shows.
//!
//! ```
//! use turnpath::stages::edges::sobel_edges;
//! let binary = [0, 0, 0, 0, 0,
//!               0, 1, 1, 1, 0,
//!               0, 1, 1, 1, 0,
//!               0, 1, 1, 1, 0,
//!               0, 0, 0, 0, 0];
//! let edges = sobel_edges(&binary, 5, 5);
//! assert_eq!(edges[12], 0); // the centre is inside
//! assert_eq!(edges.iter().map(|&e| e as u32).sum::<u32>(), 8);
//! ```

/// An edge map: one byte per pixel, 1 = edge.
pub type EdgeMap = Vec<u8>;

/// Sobel edges of `binary` (`width × height`, values 0/1) into `out`.
pub fn sobel_edges_into(binary: &[u8], width: usize, height: usize, out: &mut [u8]) {
    debug_assert_eq!(binary.len(), width * height);
    debug_assert_eq!(out.len(), width * height);
    if width == 0 || height == 0 {
        return;
    }
    sobel_window(binary, width, height, [0, 0, width - 1, height - 1], out);
}

/// Sobel edges computed only inside `boxes` (`[x0, y0, x1, y1]`, inclusive); `out` is
/// cleared first. Exact when every obstacle pixel lies in some box (the tracer's
/// bounding boxes of all objects, noise included), since edge pixels are obstacle pixels.
pub fn sobel_edges_in_boxes_into(
    binary: &[u8],
    width: usize,
    height: usize,
    boxes: &[[u32; 4]],
    out: &mut [u8],
) {
    out.fill(0);
    sobel_edges_in_boxes_only(binary, width, height, boxes, out);
}

/// [`sobel_edges_in_boxes_into`] without clearing `out` first: only the pixels inside
/// `boxes` are written. Gives the whole edge map when `out` is 0 outside the boxes (a
/// caller reusing its map clears just the last image's boxes).
///
/// ```
/// use turnpath::stages::edges::{sobel_edges, sobel_edges_in_boxes_only};
/// let binary = [0, 0, 0, 0,
///               0, 1, 1, 0,
///               0, 1, 1, 0];
/// let mut out = vec![0; 12];
/// sobel_edges_in_boxes_only(&binary, 4, 3, &[[1, 1, 2, 2]], &mut out);
/// assert_eq!(out, sobel_edges(&binary, 4, 3));
/// ```
pub fn sobel_edges_in_boxes_only(
    binary: &[u8],
    width: usize,
    height: usize,
    boxes: &[[u32; 4]],
    out: &mut [u8],
) {
    debug_assert_eq!(binary.len(), width * height);
    debug_assert_eq!(out.len(), width * height);
    for b in boxes {
        let (x0, y0) = (b[0] as usize, b[1] as usize);
        let (x1, y1) = (
            (b[2] as usize).min(width - 1),
            (b[3] as usize).min(height - 1),
        );
        if x0 <= x1 && y0 <= y1 {
            sobel_window(binary, width, height, [x0, y0, x1, y1], out);
        }
    }
}

/// Sobel over the inclusive window; pixels outside the image read as ground.
fn sobel_window(binary: &[u8], width: usize, height: usize, win: [usize; 4], out: &mut [u8]) {
    let [x0, y0, x1, y1] = win;
    let ww = x1 - x0 + 1;
    // Rows of the window padded by one pixel each side (from the image or zero).
    let load = |dst: &mut [u8], y: Option<usize>| {
        dst.fill(0);
        if let Some(y) = y.filter(|&y| y < height) {
            let row = &binary[y * width..(y + 1) * width];
            let from = x0.saturating_sub(1);
            let to = (x1 + 1).min(width - 1);
            let at = from + 1 - x0; // 0 when the window starts at column 0
            dst[at..at + (to - from + 1)].copy_from_slice(&row[from..=to]);
        }
    };
    let mut rows = [vec![0u8; ww + 2], vec![0u8; ww + 2], vec![0u8; ww + 2]];
    load(&mut rows[0], y0.checked_sub(1));
    load(&mut rows[1], Some(y0));
    load(&mut rows[2], Some(y0 + 1));
    for y in y0..=y1 {
        {
            let o = &mut out[y * width + x0..y * width + x0 + ww];
            sobel_row(&rows[0], &rows[1], &rows[2], o);
        }
        rows.rotate_left(1);
        load(&mut rows[2], Some(y + 2));
    }
}

/// One output row from three padded input rows (above, centre, below).
#[inline]
fn sobel_row(a: &[u8], c: &[u8], b: &[u8], out: &mut [u8]) {
    let w = out.len();
    let word = |s: &[u8], i: usize| {
        let mut bytes = [0u8; 8];
        bytes.copy_from_slice(&s[i..i + 8]);
        u64::from_le_bytes(bytes)
    };
    const ONES: u64 = 0x0101_0101_0101_0101;
    #[cfg(target_arch = "x86_64")]
    let mut i = sobel_row_sse2(a, c, b, out);
    #[cfg(not(target_arch = "x86_64"))]
    let mut i = 0;
    // Eight pixels at a time, most of them settled without arithmetic: ground in the
    // centre row gives 0, a 3×3 block of obstacle on all eight gives 0 (zero gradient).
    while i + 8 <= w {
        let centre = word(c, i + 1);
        if centre == 0
            || (word(a, i) & word(a, i + 1) & word(a, i + 2))
                & (word(c, i) & centre & word(c, i + 2))
                & (word(b, i) & word(b, i + 1) & word(b, i + 2))
                == ONES
        {
            out[i..i + 8].fill(0);
        } else {
            sobel_pixels(a, c, b, &mut out[i..i + 8], i);
        }
        i += 8;
    }
    sobel_pixels(a, c, b, &mut out[i..w], i);
}

/// [`sobel_pixels`] sixteen pixels a step in SSE2 byte lanes (the sums of 0/1 values
/// stay within −4..4), for the whole sixteens of `out`; returns how many it wrote.
#[cfg(target_arch = "x86_64")]
#[inline]
fn sobel_row_sse2(a: &[u8], c: &[u8], b: &[u8], out: &mut [u8]) -> usize {
    use core::arch::x86_64::*;
    let w = out.len();
    assert!(a.len() >= w + 2 && c.len() >= w + 2 && b.len() >= w + 2);
    let mut i = 0;
    // SAFETY: SSE2 is part of the x86-64 baseline. For i + 16 ≤ w every load reads
    // bytes i..i + 18 of rows holding at least w + 2 (asserted), and the store writes
    // bytes i..i + 16 of `out`; unaligned loads and stores.
    unsafe {
        let zero = _mm_setzero_si128();
        let ld = |s: &[u8], k: usize| _mm_loadu_si128(s.as_ptr().add(k) as *const __m128i);
        while i + 16 <= w {
            let c1 = ld(c, i + 1);
            let e = if _mm_movemask_epi8(_mm_cmpeq_epi8(c1, zero)) == 0xffff {
                zero
            } else {
                let (a0, a1, a2) = (ld(a, i), ld(a, i + 1), ld(a, i + 2));
                let (c0, c2) = (ld(c, i), ld(c, i + 2));
                let (b0, b1, b2) = (ld(b, i), ld(b, i + 1), ld(b, i + 2));
                let right = _mm_add_epi8(_mm_add_epi8(a2, b2), _mm_add_epi8(c2, c2));
                let left = _mm_add_epi8(_mm_add_epi8(a0, b0), _mm_add_epi8(c0, c0));
                let below = _mm_add_epi8(_mm_add_epi8(b0, b2), _mm_add_epi8(b1, b1));
                let above = _mm_add_epi8(_mm_add_epi8(a0, a2), _mm_add_epi8(a1, a1));
                let g = _mm_or_si128(_mm_sub_epi8(right, left), _mm_sub_epi8(below, above));
                // The centre where the gradient is not zero.
                _mm_andnot_si128(_mm_cmpeq_epi8(g, zero), c1)
            };
            _mm_storeu_si128(out.as_mut_ptr().add(i) as *mut __m128i, e);
            i += 16;
        }
    }
    i
}

/// Sobel on `out.len()` pixels starting at column `start` of the padded rows.
#[inline]
fn sobel_pixels(a: &[u8], c: &[u8], b: &[u8], out: &mut [u8], start: usize) {
    for (k, o) in out.iter_mut().enumerate() {
        let i = start + k;
        let gx = (a[i + 2] as i16 + 2 * c[i + 2] as i16 + b[i + 2] as i16)
            - (a[i] as i16 + 2 * c[i] as i16 + b[i] as i16);
        let gy = (b[i] as i16 + 2 * b[i + 1] as i16 + b[i + 2] as i16)
            - (a[i] as i16 + 2 * a[i + 1] as i16 + a[i + 2] as i16);
        *o = c[i + 1] & ((gx | gy) != 0) as u8;
    }
}

/// Sobel edges as a new buffer.
pub fn sobel_edges(binary: &[u8], width: usize, height: usize) -> EdgeMap {
    let mut out = vec![0; width * height];
    sobel_edges_into(binary, width, height, &mut out);
    out
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;

    #[test]
    fn empty_and_full_images() {
        assert_eq!(sobel_edges(&[0; 12], 4, 3), vec![0; 12]);
        // A full image touches the border everywhere: its ring is edge, its inside is not.
        let e = sobel_edges(&[1; 16], 4, 4);
        assert_eq!(e, vec![1, 1, 1, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 1, 1, 1]);
    }

    #[test]
    fn boxes_give_the_same_map() {
        let (w, h) = (29, 7);
        let binary: Vec<u8> = (0..w * h)
            .map(|i| ((i * 5 + i / 4) % 7 < 4) as u8)
            .collect();
        let full = sobel_edges(&binary, w, h);
        let mut boxed = vec![7u8; w * h];
        sobel_edges_in_boxes_into(
            &binary,
            w,
            h,
            &[[0, 0, 14, 6], [10, 2, 28, 6], [0, 0, 28, 1]],
            &mut boxed,
        );
        assert_eq!(boxed, full);
    }

    /// Formula-by-formula Sobel, for checking the eight-at-a-time shortcuts.
    pub(super) fn naive(binary: &[u8], w: usize, h: usize) -> Vec<u8> {
        let at = |x: i64, y: i64| -> i32 {
            if x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
                0
            } else {
                binary[y as usize * w + x as usize] as i32
            }
        };
        let mut out = vec![0; w * h];
        for y in 0..h as i64 {
            for x in 0..w as i64 {
                let gx = at(x + 1, y - 1) + 2 * at(x + 1, y) + at(x + 1, y + 1)
                    - at(x - 1, y - 1)
                    - 2 * at(x - 1, y)
                    - at(x - 1, y + 1);
                let gy = at(x - 1, y + 1) + 2 * at(x, y + 1) + at(x + 1, y + 1)
                    - at(x - 1, y - 1)
                    - 2 * at(x, y - 1)
                    - at(x + 1, y - 1);
                out[y as usize * w + x as usize] = (at(x, y) == 1 && (gx != 0 || gy != 0)) as u8;
            }
        }
        out
    }

    #[test]
    fn matches_the_formula_on_blocks_and_noise() {
        let (w, h) = (53, 21);
        // Solid blocks (the shortcut cases) with noisy borders.
        let binary: Vec<u8> = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, i / w);
                let block = (5..40).contains(&x) && (3..17).contains(&y);
                let noise = ((i as u64).wrapping_mul(2654435761) >> 7).is_multiple_of(9);
                (block ^ noise) as u8
            })
            .collect();
        assert_eq!(sobel_edges(&binary, w, h), naive(&binary, w, h));
    }

    #[test]
    fn single_pixel_and_one_row() {
        // Sobel's symmetric kernels cancel on an isolated pixel and a line's middle.
        assert_eq!(sobel_edges(&[1], 1, 1), vec![0]);
        assert_eq!(sobel_edges(&[0, 1, 1, 1, 0], 5, 1), vec![0, 1, 0, 1, 0]);
    }

    #[test]
    fn edges_lie_on_obstacle_pixels_next_to_ground() {
        let (w, h) = (7, 6);
        let binary: Vec<u8> = (0..w * h)
            .map(|i| ((i * 7 + i / 3) % 5 < 3) as u8)
            .collect();
        let e = sobel_edges(&binary, w, h);
        for y in 0..h {
            for x in 0..w {
                let i = y * w + x;
                if e[i] == 1 {
                    assert_eq!(binary[i], 1);
                }
                // A pixel whose 8 neighbours are all obstacle has zero gradient.
                let all = (-1i32..=1).all(|dy| {
                    (-1i32..=1).all(|dx| {
                        let (nx, ny) = (x as i32 + dx, y as i32 + dy);
                        nx >= 0
                            && ny >= 0
                            && nx < w as i32
                            && ny < h as i32
                            && binary[ny as usize * w + nx as usize] == 1
                    })
                });
                if all {
                    assert_eq!(e[i], 0);
                }
            }
        }
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod properties {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]
        /// Whole image and boxes against the formula, rows long enough for the sixteen-
        /// and eight-pixel steps and their tails.
        #[test]
        fn sobel_matches_the_formula(
            (w, h, bits, blocky) in (1usize..80, 1usize..8).prop_flat_map(|(w, h)| {
                (Just(w), Just(h), proptest::collection::vec(0u8..2, w * h), any::<bool>())
            })
        ) {
            // Blocky images (runs of eight equal pixels) reach the shortcuts too.
            let binary: Vec<u8> = if blocky {
                (0..w * h).map(|i| bits[i / 8 * 8 % bits.len()]).collect()
            } else {
                bits
            };
            let want = tests::naive(&binary, w, h);
            prop_assert_eq!(&sobel_edges(&binary, w, h), &want);
            let mut boxed = vec![0u8; w * h];
            let (x1, y1) = ((w - 1) as u32, (h - 1) as u32);
            sobel_edges_in_boxes_only(&binary, w, h, &[[0, 0, x1 / 2, y1], [x1 / 3, 0, x1, y1]], &mut boxed);
            prop_assert_eq!(&boxed, &want);
        }
    }
}
