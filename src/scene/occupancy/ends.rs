//! The start and goal a map opens with ([`super::OccupancyMap::free_ends`]): in the
//! largest 4-connected free region, each end the farthest pixel (breadth-first) of a sweep
//! from the other, preferring pixels with 3 px of free floor all round.
//!
//! On a 1024-cell Moving AI map (2048 × 2048 px) these sweeps were most of the open, so
//! they are laid out for speed, not changed: one byte a pixel holds whether it is free,
//! wanted (clear floor) and swept by each sweep, with a blocked border one pixel wide (a
//! pixel's four neighbours need no bounds test; indices keep scan order); a sweep goes
//! layer by layer (breadth-first: every pixel of a layer is one step farther than the
//! layer before), so the farthest pixel is the first in scan order of its last layer and
//! no distance is stored, and only two layers are held at a time, not a queue of the
//! whole region (a 2048² map's distances and queue were 32 MB, which the wasm memory
//! keeps); the region search sweeps each region from its first pixel (so the largest
//! region's first sweep comes with it, not as a pass of its own), and the clear-floor
//! window runs row by row. A Moving AI map's cells fill the bytes directly (each cell
//! `n × n` px), with no pixel mask made first. The tests check the result against the rule
//! written plainly.
//!
//! The sweeps stay on the pixels, not the cells: a pixel's distance on an upscaled map is
//! not its cell's distance times `n` (a U-turn round a wall's end costs 1 px, not `n`, so
//! a winding corridor is shorter in pixels than its cells say), so sweeping the cells would
//! change which pixels are farthest. At 2 px a cell a cell's four pixels are already the
//! four ways into it (from the left or right, from above or below), so nothing smaller
//! than the pixels holds the distances. A caller that has the ends skips all this
//! ([`super::OccupancyMap::scene_scaled`]'s `ends`; the wasm open's `start_goal`).

/// The clear-floor window's reach (px): a pixel is preferred when every pixel within it
/// (a 7 × 7 window inside the map) is free.
const CLEAR_PX: usize = 3;

/// A padded pixel's bits: free floor, clear floor (wanted as an end), swept by the region
/// search, swept by the second sweep.
const FREE: u8 = 1;
const WANTED: u8 = 2;
const SEEN_REGIONS: u8 = 4;
const SEEN_SECOND: u8 = 8;

/// The ends (pixel indices, row-major, the start first in scan order) for a blocked mask
/// (`blocked[i] != 0`, `w × h` cells) with each cell drawn `n × n` px (pixel indices of
/// that `w·n × h·n` mask, which is never made: the sweeps' bytes are filled from the cells);
/// `None` when nothing is free.
pub(super) fn free_ends(blocked: &[u8], w: usize, h: usize, n: usize) -> Option<(usize, usize)> {
    let (cw, w, h) = (w, w * n, h * n);
    let stride = w + 2;
    let pad = |x: usize, y: usize| (y + 1) * stride + x + 1;
    let mut flags = vec![0u8; stride * (h + 2)];
    for (cy, cells) in blocked.chunks_exact(cw.max(1)).enumerate() {
        // The row of pixels once, then its copies below.
        let first = pad(0, cy * n);
        for (px, &b) in flags[first..first + w].chunks_exact_mut(n).zip(cells) {
            px.fill(u8::from(b == 0) * FREE);
        }
        for k in 1..n {
            flags.copy_within(first..first + w, pad(0, cy * n + k));
        }
    }
    mark_clear(&mut flags, stride, w, h, CLEAR_PX);
    let mut sweep = Sweep {
        flags,
        stride,
        layer: Vec::new(),
        next: Vec::new(),
    };
    // The largest region (the first met in scan order among equals): its size, whether
    // any of its pixels is clear, and the farthest pixel of the sweep from its first.
    let mut best: Option<(usize, bool, usize)> = None;
    for y in 0..h {
        for x in 0..w {
            let s = pad(x, y);
            if sweep.flags[s] & (FREE | SEEN_REGIONS) != FREE {
                continue;
            }
            let r = sweep.from(s, SEEN_REGIONS, false);
            if best.is_none_or(|b| r.size > b.0) {
                best = Some((r.size, r.best.is_some(), r.far()));
            }
        }
    }
    let (_, any_clear, a) = best?;
    // No pixel of the region is clear: any pixel will do.
    let b = sweep.from(a, SEEN_SECOND, !any_clear).far();
    let unpad = |i: usize| (i / stride - 1) * w + i % stride - 1;
    let (a, b) = (unpad(a), unpad(b));
    Some((a.min(b), a.max(b)))
}

/// Breadth-first sweeps over the padded floor, a layer at a time.
struct Sweep {
    flags: Vec<u8>,
    stride: usize,
    /// The layer being swept and the next one (padded indices, in the order met).
    layer: Vec<u32>,
    next: Vec<u32>,
}

/// What one sweep found: its region's size, the farthest wanted pixel and the farthest of
/// all (the first in scan order among equals).
struct Swept {
    size: usize,
    best: Option<usize>,
    best_any: usize,
}

impl Swept {
    /// The farthest wanted pixel, else the farthest of all.
    fn far(&self) -> usize {
        self.best.unwrap_or(self.best_any)
    }
}

impl Sweep {
    /// Sweep the region of `from` (not yet marked `seen`), breadth-first, marking it
    /// `seen`; every pixel is wanted when `all_wanted`.
    fn from(&mut self, from: usize, seen: u8, all_wanted: bool) -> Swept {
        let (flags, stride) = (&mut self.flags, self.stride);
        self.layer.clear();
        self.layer.push(from as u32);
        flags[from] |= seen;
        let mut out = Swept {
            size: 0,
            best: None,
            best_any: from,
        };
        let wanted = if all_wanted { FREE } else { WANTED };
        while !self.layer.is_empty() {
            // Each layer is farther than every one before: its first pixels in scan order
            // (wanted, and of all) are the farthest so far.
            let (mut first, mut first_wanted) = (u32::MAX, u32::MAX);
            for &i in &self.layer {
                first = first.min(i);
                let i = i as usize;
                if flags[i] & wanted != 0 {
                    first_wanted = first_wanted.min(i as u32);
                }
                // The border is blocked: every pixel swept has its four neighbours in the grid.
                for j in [i - 1, i + 1, i - stride, i + stride] {
                    if flags[j] & (FREE | seen) == FREE {
                        flags[j] |= seen;
                        self.next.push(j as u32);
                    }
                }
            }
            out.size += self.layer.len();
            out.best_any = first as usize;
            if first_wanted != u32::MAX {
                out.best = Some(first_wanted as usize);
            }
            std::mem::swap(&mut self.layer, &mut self.next);
            self.next.clear();
        }
        out
    }
}

/// Marks [`WANTED`] each free pixel of the padded `flags` (`w × h` inside a border one
/// pixel wide, `stride` a row) that has every pixel within `r` (a `(2r+1)²` window, inside
/// the map) free: two running counts of free pixels, along each row (a row's windows found
/// as the row comes) then down the columns (every column's count kept while the rows go
/// by), so each pixel costs O(1).
fn mark_clear(flags: &mut [u8], stride: usize, w: usize, h: usize, r: usize) {
    let side = 2 * r + 1;
    let pad = |x: usize, y: usize| (y + 1) * stride + x + 1;
    // Whether the row window about each pixel of the current row is free.
    let mut row_clear = vec![false; w];
    let mut runs = vec![0usize; w];
    for y in 0..h {
        row_clear.fill(false);
        let mut run = 0;
        for (x, &f) in flags[pad(0, y)..pad(0, y) + w].iter().enumerate() {
            run = if f & FREE != 0 { run + 1 } else { 0 };
            if run >= side {
                row_clear[x - r] = true;
            }
        }
        for (x, run) in runs.iter_mut().enumerate() {
            *run = if row_clear[x] { *run + 1 } else { 0 };
            if *run >= side {
                flags[pad(x, y - r)] |= WANTED;
            }
        }
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod properties {
    use super::super::{Cell, OccupancyMap};
    use crate::geom::Point;
    use proptest::prelude::*;

    /// The 4-neighbours of cell `i` inside a `w × h` grid.
    fn neighbours4(i: usize, w: usize, h: usize) -> impl Iterator<Item = usize> {
        let (x, y) = (i % w, i / w);
        [
            (x > 0).then(|| i - 1),
            (x + 1 < w).then(|| i + 1),
            (y > 0).then(|| i - w),
            (y + 1 < h).then(|| i + w),
        ]
        .into_iter()
        .flatten()
    }

    /// The free cell farthest (breadth-first, 4-connected) from `from` among those `wanted`
    /// (the farthest of all when none is wanted); the first in scan order among equals.
    fn farthest(blocked: &[u8], w: usize, h: usize, from: usize, wanted: &[bool]) -> usize {
        let mut dist = vec![u32::MAX; blocked.len()];
        let mut queue = std::collections::VecDeque::from([from]);
        dist[from] = 0;
        let (mut best, mut best_any) = (None::<usize>, from);
        while let Some(i) = queue.pop_front() {
            let better = |b: usize| dist[i] > dist[b] || (dist[i] == dist[b] && i < b);
            if wanted[i] && best.is_none_or(better) {
                best = Some(i);
            }
            if better(best_any) {
                best_any = i;
            }
            for j in neighbours4(i, w, h) {
                if blocked[j] == 0 && dist[j] == u32::MAX {
                    dist[j] = dist[i] + 1;
                    queue.push_back(j);
                }
            }
        }
        best.unwrap_or(best_any)
    }

    /// The ends as first written: the largest region's cells listed and sorted, the 7 × 7
    /// window looked at cell by cell, each sweep a plain breadth-first search (the oracle
    /// of the linear-time version).
    fn naive_free_ends(blocked: &[u8], w: usize, h: usize) -> Option<(usize, usize)> {
        let mut seen = vec![false; blocked.len()];
        let mut best: Option<Vec<usize>> = None;
        for s in 0..blocked.len() {
            if blocked[s] != 0 || seen[s] {
                continue;
            }
            let (mut region, mut stack) = (Vec::new(), vec![s]);
            seen[s] = true;
            while let Some(i) = stack.pop() {
                region.push(i);
                for j in neighbours4(i, w, h) {
                    if blocked[j] == 0 && !seen[j] {
                        seen[j] = true;
                        stack.push(j);
                    }
                }
            }
            if best.as_ref().is_none_or(|b| region.len() > b.len()) {
                best = Some(region);
            }
        }
        let mut region = best?;
        region.sort_unstable();
        const R: usize = 3;
        let clear = |i: usize| {
            let (x, y) = (i % w, i / w);
            x >= R
                && y >= R
                && x + R < w
                && y + R < h
                && (y - R..=y + R).all(|yy| {
                    blocked[yy * w + x - R..=yy * w + x + R]
                        .iter()
                        .all(|&b| b == 0)
                })
        };
        let any_clear = region.iter().any(|&i| clear(i));
        let wanted: Vec<bool> = (0..blocked.len()).map(|i| !any_clear || clear(i)).collect();
        let a = farthest(blocked, w, h, region[0], &wanted);
        let b = farthest(blocked, w, h, a, &wanted);
        Some((a.min(b), a.max(b)))
    }

    /// The map's ends against the oracle's, as points (the image's corners when nothing is free).
    fn check(blocked: &[u8], w: usize, h: usize) -> Result<(), TestCaseError> {
        let cells = blocked
            .iter()
            .map(|&b| if b != 0 { Cell::Occupied } else { Cell::Free })
            .collect();
        let map = OccupancyMap::new(w, h, cells).unwrap();
        let centre = |i: usize| Point::new((i % w) as f64 + 0.5, (i / w) as f64 + 0.5);
        let want = naive_free_ends(blocked, w, h).map_or(
            (Point::new(0.0, 0.0), Point::new(w as f64, h as f64)),
            |(s, g)| (centre(s), centre(g)),
        );
        prop_assert_eq!(map.free_ends(false), want);
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]
        /// Random maps (sparse and dense, rooms big enough for a clear 7 × 7 and not): the
        /// same ends as the oracle.
        #[test]
        fn free_ends_match_the_cell_by_cell_rule(
            (w, h, bits, density) in (1usize..40, 1usize..40, 0u8..4).prop_flat_map(|(w, h, d)| {
                (Just(w), Just(h), proptest::collection::vec(0u8..16, w * h), Just(d))
            })
        ) {
            let blocked: Vec<u8> = bits.iter().map(|&b| u8::from(b < density * 2)).collect();
            check(&blocked, w, h)?;
        }

        /// Grids as the Moving AI importer makes them (each cell n × n px, n from 1 to 3):
        /// ties between equally far pixels are the rule there, and still the oracle's ends.
        #[test]
        fn free_ends_of_upscaled_grids_match_the_rule(
            (w, h, n, bits, density) in (1usize..30, 1usize..30, 1usize..4, 0u8..4).prop_flat_map(|(w, h, n, d)| {
                (Just(w), Just(h), Just(n), proptest::collection::vec(0u8..16, w * h), Just(d))
            })
        ) {
            let (pw, ph) = (w * n, h * n);
            let blocked: Vec<u8> = (0..pw * ph)
                .map(|i| u8::from(bits[(i / pw / n) * w + (i % pw) / n] < density * 2))
                .collect();
            check(&blocked, pw, ph)?;
        }
    }
}
