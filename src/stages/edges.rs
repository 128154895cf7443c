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
    // Rows padded by one zero on each side, so one loop covers the border columns too.
    let zero = vec![0u8; width + 2];
    let mut rows = [zero.clone(), zero.clone(), zero.clone()];
    let padded = |dst: &mut Vec<u8>, y: usize| {
        dst[1..width + 1].copy_from_slice(&binary[y * width..(y + 1) * width]);
    };
    padded(&mut rows[1], 0);
    if height > 1 {
        padded(&mut rows[2], 1);
    }
    for y in 0..height {
        {
            let (a, c, b) = (&rows[0], &rows[1], &rows[2]);
            let o = &mut out[y * width..(y + 1) * width];
            sobel_row(&a[..width + 2], &c[..width + 2], &b[..width + 2], o);
        }
        rows.rotate_left(1);
        if y + 2 < height {
            padded(&mut rows[2], y + 2);
        } else {
            rows[2].copy_from_slice(&zero);
        }
    }
}

/// One output row from three padded input rows (above, centre, below).
#[inline]
fn sobel_row(a: &[u8], c: &[u8], b: &[u8], out: &mut [u8]) {
    let w = out.len();
    let (a0, a1, a2) = (&a[0..w], &a[1..w + 1], &a[2..w + 2]);
    let (c0, c1, c2) = (&c[0..w], &c[1..w + 1], &c[2..w + 2]);
    let (b0, b2) = (&b[0..w], &b[2..w + 2]);
    let b1 = &b[1..w + 1];
    for i in 0..w {
        let gx = (a2[i] as i16 + 2 * c2[i] as i16 + b2[i] as i16)
            - (a0[i] as i16 + 2 * c0[i] as i16 + b0[i] as i16);
        let gy = (b0[i] as i16 + 2 * b1[i] as i16 + b2[i] as i16)
            - (a0[i] as i16 + 2 * a1[i] as i16 + a2[i] as i16);
        out[i] = c1[i] & ((gx | gy) != 0) as u8;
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
