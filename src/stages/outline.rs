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

// The first tracer, the oracle of the native proptest below (proptest is not in the wasm tests).
#[cfg(all(test, not(target_arch = "wasm32")))]
mod reference;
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
///
/// Laid out for speed (a map's open traces every cell): the mask is copied once with a free
/// border one pixel wide, so the crack follower looks at a vertex's four pixels by fixed
/// index offsets with no bounds test, and keeps whether a pixel's top edge was traced in
/// the same byte; a hole's region is found through the rows' blocked runs joined into
/// regions (union-find over runs, not a flood over every pixel). The tests compare it
/// with the tracer as first written (`reference.rs`).
pub fn trace_outlines(blocked: &[u8], width: usize, height: usize) -> Vec<Outline> {
    assert_eq!(blocked.len(), width * height, "blocked map size");
    if width == 0 || height == 0 {
        return Vec::new();
    }
    let stride = width + 2;
    let mut m = vec![0u8; stride * (height + 2)];
    // Each row's blocked runs [x0, x1) (row y's are runs[row_start[y]..row_start[y + 1]]).
    let mut runs: Vec<[u32; 2]> = Vec::new();
    let mut row_start = Vec::with_capacity(height + 1);
    for (y, row) in blocked.chunks_exact(width).enumerate() {
        row_start.push(runs.len());
        let dst = &mut m[(y + 1) * stride + 1..(y + 1) * stride + 1 + width];
        let mut x = 0;
        while x < width {
            if row[x] == 0 {
                x += 1;
                continue;
            }
            let x0 = x;
            while x < width && row[x] != 0 {
                x += 1;
            }
            dst[x0..x].fill(BLOCKED);
            runs.push([x0 as u32, x as u32]);
        }
    }
    row_start.push(runs.len());
    let mut regions = Regions::of_runs(&runs, &row_start);
    // The outline of each region (by its root run), once its exterior is traced.
    let mut outline_of = vec![u32::MAX; runs.len()];
    let mut out: Vec<Outline> = Vec::new();
    for y in 0..height {
        let first = row_start[y];
        for (r, &[x0, x1]) in runs[first..row_start[y + 1]].iter().enumerate() {
            let r = first + r;
            for x in x0 as usize..x1 as usize {
                let i = (y + 1) * stride + x + 1;
                if m[i - stride] & BLOCKED != 0 || m[i] & TOP_DONE != 0 {
                    continue;
                }
                let ring = follow(&mut m, stride, [x as i32 + 1, y as i32]);
                let root = regions.root(r);
                if area2(&ring) < 0 {
                    outline_of[root] = out.len() as u32;
                    out.push(Outline {
                        exterior: ring,
                        interiors: Vec::new(),
                    });
                } else {
                    // A hole's rim: its region was met earlier in the scan (it lies above).
                    out[outline_of[root] as usize].interiors.push(ring);
                }
            }
        }
    }
    out
}

/// A padded pixel's bits: blocked, and its top edge traced (every ring has a westward top
/// edge, and the scan starts a ring at the first one it meets).
const BLOCKED: u8 = 1;
const TOP_DONE: u8 = 2;

/// The 4-connected blocked regions as sets of runs: a run joins each run of the row above
/// that it overlaps (by at least one column).
struct Regions {
    parent: Vec<u32>,
}

impl Regions {
    fn of_runs(runs: &[[u32; 2]], row_start: &[usize]) -> Regions {
        let mut g = Regions {
            parent: (0..runs.len() as u32).collect(),
        };
        for y in 1..row_start.len().saturating_sub(1) {
            let (mut a, a_end) = (row_start[y - 1], row_start[y]);
            let (mut b, b_end) = (row_start[y], row_start[y + 1]);
            // Both rows' runs in order: each pair that overlaps is met once.
            while a < a_end && b < b_end {
                let ([a0, a1], [b0, b1]) = (runs[a], runs[b]);
                if a0 < b1 && b0 < a1 {
                    g.join(a, b);
                }
                if a1 <= b1 {
                    a += 1;
                } else {
                    b += 1;
                }
            }
        }
        g
    }

    fn root(&mut self, mut r: usize) -> usize {
        while self.parent[r] as usize != r {
            let up = self.parent[self.parent[r] as usize];
            self.parent[r] = up;
            r = up as usize;
        }
        r
    }

    fn join(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.root(a), self.root(b));
        // The smaller index stays the root (either would do: only the sets matter).
        let (lo, hi) = (ra.min(rb), ra.max(rb));
        self.parent[hi] = lo as u32;
    }
}

/// Directions in turning order (each the right turn of the one before), on screen (y down):
/// west, north, east, south; a lattice step of each.
const STEP: [Lattice; 4] = [[-1, 0], [0, -1], [1, 0], [0, 1]];

/// Follow the crack ring through the westward top edge that starts at `start` (lattice,
/// unpadded), marking the top edges it runs along westward as traced.
fn follow(m: &mut [u8], stride: usize, start: Lattice) -> Vec<Lattice> {
    let s = stride as isize;
    // A lattice point's index: that of the pixel below and right of it (padded), so the
    // four pixels round it are at 0, -1, -s and -s - 1.
    let at = |v: Lattice| (v[1] as isize + 1) * s + v[0] as isize + 1;
    let step = [-1, -s, 1, s];
    // The pixels ahead on the left and on the right of each direction, from the point
    // reached: west has the south-west and north-west pixels, north the north-west and
    // north-east, east the north-east and south-east, south the south-east and south-west.
    let left = [-1, -s - 1, -s, 0];
    let right = [-s - 1, -s, 0, -1];
    let (mut v, mut k) = (start, 0usize);
    let (mut b, b0) = (at(start), at(start));
    let mut ring = Vec::new();
    loop {
        if k == 0 {
            // The pixel whose top edge runs west from v.
            m[(b - 1) as usize] |= TOP_DONE;
        }
        v = [v[0] + STEP[k][0], v[1] + STEP[k][1]];
        b += step[k];
        // Blocked on the left: turn left when the pixel ahead-left is free (at a saddle
        // too, which keeps diagonal blocked pixels apart), straight on when only the
        // pixel ahead-right is free, else right.
        let nk = if m[(b + left[k]) as usize] & BLOCKED == 0 {
            (k + 3) & 3
        } else if m[(b + right[k]) as usize] & BLOCKED == 0 {
            k
        } else {
            (k + 1) & 3
        };
        if nk != k {
            ring.push(v);
        }
        k = nk;
        if b == b0 && k == 0 {
            return ring;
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

#[cfg(all(test, not(target_arch = "wasm32")))]
mod properties {
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]
        /// Random masks, sparse to dense (rooms, islands in rooms, saddles, one-pixel
        /// rows and columns): the same outlines, ring by ring and vertex by vertex, as the
        /// tracer as first written.
        #[test]
        fn outlines_match_the_first_tracer(
            (w, h, bits, density) in (1usize..48, 1usize..48, 0u8..16).prop_flat_map(|(w, h, d)| {
                (Just(w), Just(h), proptest::collection::vec(0u8..16, w * h), Just(d))
            })
        ) {
            let b: Vec<u8> = bits.iter().map(|&v| u8::from(v < density)).collect();
            prop_assert_eq!(
                super::trace_outlines(&b, w, h),
                super::reference::trace_outlines(&b, w, h)
            );
        }
    }
}
