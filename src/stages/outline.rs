//! Exact outlines of a map (beside stages 4–5, for maps instead of photos): the pixel-square
//! outlines of the blocked pixels, found by crack following, with their holes, then a corner
//! simplification that may only grow the blocked region.
//!
//! Coordinates are lattice points of the pixel-area frame: pixel (x, y) covers
//! [x, x+1] × [y, y+1], y down. Blocked pixels are 4-connected (two blocked pixels that
//! touch only at a corner are separate objects whose rings share that corner). The planner
//! merges obstacles that touch, so a diagonal pinch (two blocked pixels touching only at a
//! corner) is closed: no path squeezes between them (no corner cutting, as in grid
//! planners; tests/realmap_oracle.rs checks it against an oracle). A path may touch pixel
//! corners, never cross a blocked pixel.
//! Every ring has the blocked region on its left as seen on screen: outer rings have a
//! negative shoelace area (y down), hole rings a positive one, as in [`super::boundaries`].
//!
//! Simplification ([`simplify_outlines`]) replaces a run of corners by a chord when every
//! skipped corner lies on the blocked side of the chord (or on it) within `tolerance` px,
//! and the sliver between the chord and the pixel outline (the free area given up) holds
//! no blocked pixel, no pixel another chord gave up and no free pixel whole (only parts of
//! the free pixels the chord crosses). So every blocked pixel stays covered, walls never
//! open, simplified rings neither cross nor overlap, and no door or notch one pixel wide
//! closes. A chord runs as far as these allow, so a straight wall drawn as a pixel
//! staircase becomes the hull of its steps (a few corners, not one a step), and a convex
//! obstacle its digital convex hull.
//!
//! ```
//! use turnpath::stages::outline::trace_outlines;
//! // A 3×3 wall ring around one free pixel, and a one-pixel speck beside it.
//! let blocked = [1, 1, 1, 0, 0,
//!                1, 0, 1, 0, 1,
//!                1, 1, 1, 0, 0];
//! let o = trace_outlines(&blocked, 5, 3);
//! assert_eq!(o.len(), 2);
//! assert_eq!(o[0].exterior.len(), 4);
//! assert_eq!(o[0].interiors, vec![vec![[1, 2], [1, 1], [2, 1], [2, 2]]]);
//! assert_eq!(o[1].exterior, vec![[4, 1], [4, 2], [5, 2], [5, 1]]);
//! ```

/// A lattice point (pixel corner) `[x, y]`.
pub type Lattice = [i32; 2];

/// One 4-connected blocked region, the one polygon-with-holes shape on the lattice: its
/// exterior's corners, blocked on the left (negative shoelace area, y down), and each free
/// room's ring inside it, blocked on the left (positive shoelace area).
pub type Outline = crate::geom::Polygon<Lattice>;

mod simplify;
pub use simplify::simplify_outlines;

/// Twice the signed shoelace area of a lattice ring (y down: negative for outer rings).
pub fn area2(ring: &[Lattice]) -> i64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (p, q) = (ring[i], ring[(i + 1) % n]);
            p[0] as i64 * q[1] as i64 - q[0] as i64 * p[1] as i64
        })
        .sum()
}

/// Every blocked region of `blocked` (`width × height`, non-zero = blocked), in scan order
/// of its first pixel, with its holes in scan order of their lowest rows.
pub fn trace_outlines(blocked: &[u8], width: usize, height: usize) -> Vec<Outline> {
    assert_eq!(blocked.len(), width * height, "blocked map size");
    let (w, h) = (width as i32, height as i32);
    let at =
        |x: i32, y: i32| x >= 0 && y >= 0 && x < w && y < h && blocked[(y * w + x) as usize] != 0;
    // The top edge of pixel i was traced (every ring has a westward top edge).
    let mut top_done = vec![false; width * height];
    let mut label = vec![u32::MAX; width * height];
    let mut out: Vec<Outline> = Vec::new();
    let mut stack = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) as usize;
            if !at(x, y) || at(x, y - 1) || top_done[i] {
                continue;
            }
            let ring = follow(&at, width, [x + 1, y], &mut top_done);
            if area2(&ring) < 0 {
                flood(&at, width, x, y, out.len() as u32, &mut label, &mut stack);
                out.push(Outline {
                    exterior: ring,
                    interiors: Vec::new(),
                });
            } else {
                // A hole's rim: its region was met earlier in the scan (it lies above).
                out[label[i] as usize].interiors.push(ring);
            }
        }
    }
    out
}

/// Follow the crack ring through the westward top edge that starts at `start`.
fn follow(
    at: &impl Fn(i32, i32) -> bool,
    width: usize,
    start: Lattice,
    top_done: &mut [bool],
) -> Vec<Lattice> {
    let d0 = [-1, 0];
    let (mut v, mut d) = (start, d0);
    let mut ring = Vec::new();
    loop {
        if d == d0 {
            top_done[v[1] as usize * width + v[0] as usize - 1] = true;
        }
        v = [v[0] + d[0], v[1] + d[1]];
        // Left and right of d as seen on screen (y down).
        let (l, r) = ([d[1], -d[0]], [-d[1], d[0]]);
        // The pixel ahead on the given side of v: centre v + (d + side)/2.
        let ahead = |s: Lattice| {
            let px = v[0] + if d[0] + s[0] > 0 { 0 } else { -1 };
            let py = v[1] + if d[1] + s[1] > 0 { 0 } else { -1 };
            at(px, py)
        };
        // Blocked on the left: turn left when the pixel ahead-left is free (at a saddle
        // too, which keeps diagonal blocked pixels apart), straight on when only the
        // pixel ahead-right is free, else right.
        let nd = if !ahead(l) {
            l
        } else if !ahead(r) {
            d
        } else {
            r
        };
        if nd != d {
            ring.push(v);
        }
        d = nd;
        if v == start && d == d0 {
            return ring;
        }
    }
}

/// Label the 4-connected blocked region of (x, y).
fn flood(
    at: &impl Fn(i32, i32) -> bool,
    width: usize,
    x: i32,
    y: i32,
    id: u32,
    label: &mut [u32],
    stack: &mut Vec<(i32, i32)>,
) {
    stack.clear();
    stack.push((x, y));
    label[y as usize * width + x as usize] = id;
    while let Some((x, y)) = stack.pop() {
        for (nx, ny) in [(x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1)] {
            if at(nx, ny) && label[ny as usize * width + nx as usize] == u32::MAX {
                label[ny as usize * width + nx as usize] = id;
                stack.push((nx, ny));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;

    /// A blocked mask from rows of `#` (blocked) and `.` (free).
    pub(crate) fn grid(rows: &[&str]) -> (Vec<u8>, usize, usize) {
        let w = rows[0].len();
        let b = rows
            .iter()
            .flat_map(|r| r.bytes().map(|c| (c == b'#') as u8))
            .collect();
        (b, w, rows.len())
    }

    #[test]
    fn diagonal_pixels_are_separate_and_touch_at_a_corner() {
        let (b, w, h) = grid(&["#.", ".#"]);
        let o = trace_outlines(&b, w, h);
        assert_eq!(o.len(), 2);
        assert!(o
            .iter()
            .all(|o| o.exterior.len() == 4 && o.interiors.is_empty()));
        assert!(o[0].exterior.contains(&[1, 1]) && o[1].exterior.contains(&[1, 1]));
    }

    #[test]
    fn rings_islands_and_saddles() {
        let (b, w, h) = grid(&[
            "#######", //
            "#.....#", "#.###.#", "#.#.#.#", "#.###.#", "#.....#", "#######",
        ]);
        let o = trace_outlines(&b, w, h);
        assert_eq!(o.len(), 2, "{o:?}");
        assert_eq!(o[0].interiors.len(), 1);
        assert_eq!(o[1].interiors.len(), 1, "the island has its own room");
        assert!(area2(&o[0].exterior) < 0 && area2(&o[0].interiors[0]) > 0);
        assert_eq!(area2(&o[1].interiors[0]), 2);
        // A room joined to the outside through a diagonal step only is still a hole of
        // nothing: free space is 8-connected, so the wall's outer ring runs through it.
        let (b, w, h) = grid(&["###", "#.#", "##."]);
        let o = trace_outlines(&b, w, h);
        assert_eq!(o.len(), 1);
        assert!(o[0].interiors.is_empty(), "{o:?}");
    }
}
