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
    debug_assert_eq!(binary.len(), width * height);
    out.fill(0);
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
    fn boxes_give_the_same_map() {
        let (w, h) = (9, 7);
        let binary: Vec<u8> = (0..w * h)
            .map(|i| ((i * 5 + i / 4) % 7 < 4) as u8)
            .collect();
        let full = sobel_edges(&binary, w, h);
        let mut boxed = vec![7u8; w * h];
        sobel_edges_in_boxes_into(
            &binary,
            w,
            h,
            &[[0, 0, 4, 6], [3, 2, 8, 6], [0, 0, 8, 1]],
            &mut boxed,
        );
        assert_eq!(boxed, full);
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
