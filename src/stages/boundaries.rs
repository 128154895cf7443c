//! Stage 4, boundary sequence tracing (paper formula 3, Figures 1–2): scan left→right,
//! top→bottom; the first unvisited obstacle pixel with ground on its left starts a
//! trace, which follows the boundary by 8-neighbour search in counter-clockwise order
//! (as seen on screen: W, SW, S, SE, E, NE, N, NW), marking visited pixels, until it is
//! back at the start about to repeat its first step. Objects with fewer than `Tb`
//! edge points are noise and dropped.
//!
//! Beyond the paper: *outer* boundaries make objects, and a trace that starts on the rim
//! of a hole (it runs the other way round: positive shoelace area) becomes a hole of the
//! innermost object around it ([`Tracer::holes`]), so a free room inside an object stays
//! free; objects inside holes (islands, at any depth) are objects too. Holes with fewer
//! than `Tb` points are noise. A hole whose rim pixels were all traced already (a wall one
//! pixel thick) is not found here: maps take the exact path ([`super::outline`]).
//! Traced points are pixel indices (x, y); the pixel's centre is at (x + ½, y + ½).
//!
//! ```
//! use turnpath::stages::boundaries::trace_boundaries;
//! let binary = [0, 0, 0, 0,
//!               0, 1, 1, 0,
//!               0, 1, 1, 0,
//!               0, 0, 0, 0];
//! let objects = trace_boundaries(&binary, 4, 4, 1);
//! assert_eq!(objects, vec![vec![[1, 1], [1, 2], [2, 2], [2, 1]]]);
//! ```

/// One object's ordered outer boundary: pixel indices (x, y), closed implicitly
/// (the last point is a neighbour of the first).
pub type Boundary = Vec<[u32; 2]>;

/// The eight neighbour steps in the paper's counter-clockwise search order (on screen).
pub const DIRECTIONS: [(i32, i32); 8] = [
    (-1, 0),
    (-1, 1),
    (0, 1),
    (1, 1),
    (1, 0),
    (1, -1),
    (0, -1),
    (-1, -1),
];

/// Reusable tracing state (the visited marks), owned by the caller across frames.
///
/// Between calls every visited mark is clear again: a trace clears the marks it set
/// (listed in `marked`) instead of clearing the whole image next time.
#[derive(Debug, Default, Clone)]
pub struct Tracer {
    visited: Vec<u8>,
    /// Hole rims of each object of the last trace (parallel to its output).
    holes: Vec<Vec<Boundary>>,
    marked: Vec<usize>,
    boxes: Vec<[u32; 4]>,
    scratch: Vec<[u32; 2]>,
}

/// Which pixels are obstacle: `(px[i] <= t) != above`. A binary image is `t = 0`,
/// `above = true` (obstacle where not 0); grey levels are `gray ≤ t` for dark obstacles
/// and `gray > t` for light ones.
#[derive(Debug, Clone, Copy)]
struct Obstacles<'a> {
    px: &'a [u8],
    t: u8,
    above: bool,
}

impl Obstacles<'_> {
    #[inline(always)]
    fn at(&self, i: usize) -> bool {
        (self.px[i] <= self.t) != self.above
    }

    /// Bit k set when pixel `i + k` is obstacle, for the 64 pixels from `i`.
    #[inline(always)]
    fn mask64(&self, i: usize) -> u64 {
        let m = le_mask64(&self.px[i..i + 64], self.t);
        if self.above {
            !m
        } else {
            m
        }
    }
}

/// Bit k set when `c[k] ≤ t`, for the 64 bytes of `c` (SSE2 on x86-64, SIMD128 on wasm
/// when enabled, else byte by byte).
#[inline(always)]
fn le_mask64(c: &[u8], t: u8) -> u64 {
    assert!(c.len() >= 64);
    #[cfg(target_arch = "x86_64")]
    {
        use core::arch::x86_64::*;
        // SAFETY: SSE2 is part of the x86-64 baseline; the four 16-byte loads lie
        // inside `c`, which holds at least 64 bytes (asserted), and need no alignment.
        unsafe {
            let tv = _mm_set1_epi8(t as i8);
            let mut m = 0u64;
            for k in 0..4 {
                let v = _mm_loadu_si128(c.as_ptr().add(16 * k) as *const __m128i);
                let le = _mm_cmpeq_epi8(_mm_min_epu8(v, tv), v);
                m |= (_mm_movemask_epi8(le) as u32 as u64 & 0xffff) << (16 * k);
            }
            m
        }
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        use core::arch::wasm32::*;
        let tv = u8x16_splat(t);
        let mut m = 0u64;
        for k in 0..4 {
            // SAFETY: the 16-byte load lies inside `c` (at least 64 bytes, asserted);
            // wasm loads need no alignment.
            let v = unsafe { v128_load(c.as_ptr().add(16 * k) as *const v128) };
            m |= (u8x16_bitmask(u8x16_le(v, tv)) as u64) << (16 * k);
        }
        m
    }
    #[cfg(not(any(
        target_arch = "x86_64",
        all(target_arch = "wasm32", target_feature = "simd128")
    )))]
    {
        c[..64]
            .iter()
            .enumerate()
            .fold(0u64, |m, (k, &b)| m | ((b <= t) as u64) << k)
    }
}

impl Tracer {
    /// A tracer with empty buffers.
    pub fn new() -> Self {
        Tracer::default()
    }

    /// Bounding boxes `[x0, y0, x1, y1]` of every outer object of the last trace, noise
    /// included: together they hold every obstacle pixel (holes' islands lie inside).
    pub fn boxes(&self) -> &[[u32; 4]] {
        &self.boxes
    }

    /// The hole rims of each object of the last trace (`holes()[i]` belongs to the i-th
    /// boundary written to `out`), each with at least `min_points` points.
    pub fn holes(&self) -> &[Vec<Boundary>] {
        &self.holes
    }

    /// Trace every outer boundary of `binary` (`width × height`, 1 = obstacle), keeping
    /// objects with at least `min_points` boundary points. `out` is cleared first.
    pub fn trace_into(
        &mut self,
        binary: &[u8],
        width: usize,
        height: usize,
        min_points: usize,
        out: &mut Vec<Boundary>,
    ) {
        let px = Obstacles {
            px: binary,
            t: 0,
            above: true,
        };
        self.trace(px, width, height, min_points, out)
    }

    /// [`Tracer::trace_into`] on the binary image that [`binarize`] would make from
    /// `gray` with threshold `t` and `polarity`, without making it: the same boundaries
    /// and boxes, read straight from the grey levels.
    ///
    /// [`binarize`]: crate::stages::threshold::binarize
    ///
    /// ```
    /// use turnpath::stages::threshold::Polarity;
    /// use turnpath::stages::boundaries::{trace_boundaries, Tracer};
    /// use turnpath::stages::threshold::binarize;
    /// let gray = [250, 250, 250, 250,
    ///             250,  30,  40, 250,
    ///             250,  35, 200, 250];
    /// let mut out = Vec::new();
    /// Tracer::new().trace_gray_into(&gray, 4, 3, 100, Polarity::Dark, 1, &mut out);
    /// assert_eq!(out, vec![vec![[1, 1], [1, 2], [2, 1]]]);
    /// assert_eq!(out, trace_boundaries(&binarize(&gray, 100, Polarity::Dark), 4, 3, 1));
    /// ```
    #[allow(clippy::too_many_arguments)]
    pub fn trace_gray_into(
        &mut self,
        gray: &[u8],
        width: usize,
        height: usize,
        t: u8,
        polarity: crate::stages::threshold::Polarity,
        min_points: usize,
        out: &mut Vec<Boundary>,
    ) {
        let px = Obstacles {
            px: gray,
            t,
            above: polarity == crate::stages::threshold::Polarity::Light,
        };
        self.trace(px, width, height, min_points, out)
    }

    fn trace(
        &mut self,
        px: Obstacles,
        width: usize,
        height: usize,
        min_points: usize,
        out: &mut Vec<Boundary>,
    ) {
        out.clear();
        self.boxes.clear();
        debug_assert_eq!(px.px.len(), width * height);
        if width == 0 || height == 0 || px.px.len() != width * height {
            return;
        }
        // Every mark is clear between calls, so resizing keeps them clear.
        self.visited.resize(width * height, 0);
        // Outer objects and their hole rims.
        let mut kept_outer: Vec<Traced> = Vec::new();
        for y in 0..height {
            let row = y * width;
            // 64 pixels at a time: a start is an obstacle pixel whose left pixel is
            // ground, i.e. a set bit in `m & !(m << 1 | the previous chunk's last bit)`.
            let mut carry = 0u64;
            let mut x = 0;
            while x + 64 <= width {
                let m = px.mask64(row + x);
                let mut starts = m & !((m << 1) | carry);
                carry = m >> 63;
                while starts != 0 {
                    let sx = x + starts.trailing_zeros() as usize;
                    starts &= starts - 1;
                    self.start_at(px, width, height, sx, y, &mut kept_outer);
                }
                x += 64;
            }
            let mut left = carry != 0;
            for sx in x..width {
                let here = px.at(row + sx);
                if here && !left {
                    self.start_at(px, width, height, sx, y, &mut kept_outer);
                }
                left = here;
            }
        }
        for &i in &self.marked {
            self.visited[i] = 0;
        }
        self.marked.clear();
        self.boxes.extend(kept_outer.iter().map(|t| t.bbox));
        self.holes.clear();
        for t in kept_outer {
            if t.boundary.len() >= min_points {
                out.push(t.boundary);
                self.holes.push(
                    t.holes
                        .into_iter()
                        .filter(|h| h.len() >= min_points)
                        .collect(),
                );
            }
        }
    }
}

/// One outer object while tracing.
#[derive(Debug)]
struct Traced {
    boundary: Boundary,
    bbox: [u32; 4],
    holes: Vec<Boundary>,
}

impl Tracer {
    /// Trace from a ground→obstacle step at (x, y) unless already traced: an outer
    /// boundary is a new object, a hole's rim goes to the innermost object around it.
    fn start_at(
        &mut self,
        px: Obstacles,
        width: usize,
        height: usize,
        x: usize,
        y: usize,
        kept_outer: &mut Vec<Traced>,
    ) {
        if self.visited[y * width + x] != 0 {
            return;
        }
        trace_one(
            px,
            width,
            height,
            x,
            y,
            &mut self.visited,
            &mut self.scratch,
        );
        self.marked.extend(
            self.scratch
                .iter()
                .map(|p| p[1] as usize * width + p[0] as usize),
        );
        if shoelace2(&self.scratch) > 0 {
            // The rim of a hole: its pixels belong to the innermost object around it (the
            // one with the smallest box holding the start).
            let start = [x as u32, y as u32];
            let owner = kept_outer
                .iter_mut()
                .filter(|t| {
                    in_bbox(start, &t.bbox)
                        && (t.boundary.contains(&start) || point_in_boundary(start, &t.boundary))
                })
                .min_by_key(|t| (t.bbox[2] - t.bbox[0]) as u64 * (t.bbox[3] - t.bbox[1]) as u64);
            if let Some(t) = owner {
                t.holes.push(self.scratch.clone());
            }
            return;
        }
        let b = self.scratch.clone();
        let bbox = bounding_box(&b);
        kept_outer.push(Traced {
            boundary: b,
            bbox,
            holes: Vec::new(),
        });
    }
}

/// Trace every outer boundary (convenience wrapper allocating its own state).
pub fn trace_boundaries(
    binary: &[u8],
    width: usize,
    height: usize,
    min_points: usize,
) -> Vec<Boundary> {
    let mut out = Vec::new();
    Tracer::new().trace_into(binary, width, height, min_points, &mut out);
    out
}

/// Moore-neighbour trace from `(sx, sy)`, whose left neighbour is ground, into `points`.
fn trace_one(
    px: Obstacles,
    width: usize,
    height: usize,
    sx: usize,
    sy: usize,
    visited: &mut [u8],
    points: &mut Vec<[u32; 2]>,
) {
    points.clear();
    let fg = |x: i32, y: i32| -> bool {
        x >= 0
            && y >= 0
            && (x as usize) < width
            && (y as usize) < height
            && px.at(y as usize * width + x as usize)
    };
    // From p, search counter-clockwise starting after direction `from` (a ground pixel).
    let find = |px: i32, py: i32, from: usize| -> Option<(usize, i32, i32)> {
        (1..=8).map(|i| (from + i) % 8).find_map(|d| {
            let (dx, dy) = DIRECTIONS[d];
            fg(px + dx, py + dy).then_some((d, px + dx, py + dy))
        })
    };
    // After stepping in direction d, the pixel checked just before it (ground) seen
    // from the new pixel: two steps back for straight moves, three for diagonal ones.
    let back = |d: usize| {
        if d.is_multiple_of(2) {
            (d + 6) % 8
        } else {
            (d + 5) % 8
        }
    };
    let (s, start) = ((sx as i32, sy as i32), [sx as u32, sy as u32]);
    points.push(start);
    visited[sy * width + sx] = 1;
    let Some((d0, x0, y0)) = find(s.0, s.1, 0) else {
        return; // a single isolated pixel
    };
    let first = (x0, y0);
    let (mut p, mut d) = (first, d0);
    // Each pixel is entered at most from 4 sides; the bound only guards invariants.
    let limit = 4 * width * height + 8;
    for _ in 0..limit {
        let Some((dn, xn, yn)) = find(p.0, p.1, back(d)) else {
            debug_assert!(false, "a traced pixel lost its neighbours");
            return;
        };
        if p == s && (xn, yn) == first {
            return;
        }
        points.push([p.0 as u32, p.1 as u32]);
        visited[p.1 as usize * width + p.0 as usize] = 1;
        p = (xn, yn);
        d = dn;
    }
    debug_assert!(false, "boundary trace did not close");
}

/// Twice the signed shoelace area of a pixel chain (y down): negative for the outer
/// boundaries this tracer produces, positive for hole rims.
pub fn shoelace2(points: &[[u32; 2]]) -> i64 {
    let n = points.len();
    let mut s = 0i64;
    for i in 0..n {
        let (p, q) = (points[i], points[(i + 1) % n]);
        s += p[0] as i64 * q[1] as i64 - q[0] as i64 * p[1] as i64;
    }
    s
}

fn bounding_box(points: &[[u32; 2]]) -> [u32; 4] {
    let mut bb = [u32::MAX, u32::MAX, 0, 0];
    for p in points {
        bb[0] = bb[0].min(p[0]);
        bb[1] = bb[1].min(p[1]);
        bb[2] = bb[2].max(p[0]);
        bb[3] = bb[3].max(p[1]);
    }
    bb
}

fn in_bbox(p: [u32; 2], bb: &[u32; 4]) -> bool {
    p[0] >= bb[0] && p[0] <= bb[2] && p[1] >= bb[1] && p[1] <= bb[3]
}

/// Even-odd test of a pixel centre against the polygon through the boundary's pixel
/// centres. A pixel not on the chain is never on that polygon, so there is no tie.
fn point_in_boundary(p: [u32; 2], boundary: &[[u32; 2]]) -> bool {
    let (px, py) = (p[0] as f64, p[1] as f64 + 0.25);
    let n = boundary.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (boundary[i], boundary[(i + 1) % n]);
        let (ax, ay, bx, by) = (a[0] as f64, a[1] as f64, b[0] as f64, b[1] as f64);
        if (ay > py) != (by > py) {
            let x = ax + (py - ay) * (bx - ax) / (by - ay);
            if x > px {
                inside = !inside;
            }
        }
    }
    inside
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;

    fn grid(rows: &[&str]) -> (Vec<u8>, usize, usize) {
        let w = rows[0].len();
        let b = rows
            .iter()
            .flat_map(|r| r.bytes().map(|c| (c == b'#') as u8))
            .collect();
        (b, w, rows.len())
    }

    fn is_neighbour(a: [u32; 2], b: [u32; 2]) -> bool {
        let dx = (a[0] as i64 - b[0] as i64).abs();
        let dy = (a[1] as i64 - b[1] as i64).abs();
        dx <= 1 && dy <= 1 && (dx, dy) != (0, 0)
    }

    #[test]
    fn single_pixel_and_empty() {
        let (b, w, h) = grid(&["...", ".#.", "..."]);
        assert_eq!(trace_boundaries(&b, w, h, 1), vec![vec![[1, 1]]]);
        assert!(trace_boundaries(&[0; 9], 3, 3, 1).is_empty());
        assert!(trace_boundaries(&[], 0, 0, 1).is_empty());
    }

    #[test]
    fn goes_down_the_left_side_first_and_closes() {
        let (b, w, h) = grid(&[".....", ".###.", ".###.", ".###.", "....."]);
        let t = trace_boundaries(&b, w, h, 1);
        assert_eq!(t.len(), 1);
        let o = &t[0];
        assert_eq!(o.len(), 8);
        assert_eq!(&o[..3], &[[1, 1], [1, 2], [1, 3]]);
        assert!(is_neighbour(o[7], o[0]));
        assert!(shoelace2(o) < 0);
    }

    #[test]
    fn thin_line_is_walked_both_ways() {
        let (b, w, h) = grid(&[".....", ".###.", "....."]);
        let t = trace_boundaries(&b, w, h, 1);
        assert_eq!(t, vec![vec![[1, 1], [2, 1], [3, 1], [2, 1]]]);
    }

    #[test]
    fn holes_are_kept_and_islands_in_holes_are_objects() {
        let (b, w, h) = grid(&[
            "###########", //
            "###########",
            "##.......##",
            "##.##....##",
            "##.##..#.##",
            "##.......##",
            "###########",
            "###########",
        ]);
        let mut tracer = Tracer::new();
        let mut t = Vec::new();
        tracer.trace_into(&b, w, h, 1, &mut t);
        assert_eq!(t.len(), 3, "the frame and two islands: {t:?}");
        assert_eq!(t[0].len(), 2 * 11 + 2 * 6);
        assert!(t[0]
            .iter()
            .all(|p| p[0] == 0 || p[0] == 10 || p[1] == 0 || p[1] == 7));
        // The frame's room is its hole (traced on the frame's pixels, the other way round).
        assert_eq!(tracer.holes().len(), 3);
        assert_eq!(tracer.holes()[0].len(), 1);
        assert!(shoelace2(&tracer.holes()[0][0]) > 0);
        assert!(tracer.holes()[1].is_empty() && tracer.holes()[2].is_empty());
    }

    #[test]
    fn separate_objects_and_noise() {
        let (b, w, h) = grid(&["##....#", "##.....", ".....##", ".....##"]);
        let t = trace_boundaries(&b, w, h, 1);
        assert_eq!(t.len(), 3);
        let t = trace_boundaries(&b, w, h, 2);
        assert_eq!(t.len(), 2, "the one-pixel speck is noise");
        assert_eq!(t[0][0], [0, 0]);
        assert_eq!(t[1][0], [5, 2]);
    }

    #[test]
    fn diagonal_pixels_are_one_object() {
        let (b, w, h) = grid(&["#...", ".#..", "..#.", "...#"]);
        let t = trace_boundaries(&b, w, h, 1);
        assert_eq!(t.len(), 1);
        assert_eq!(t[0].len(), 6);
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod properties {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]
        /// Tracing the grey levels equals tracing their binary image, also with a tracer
        /// reused across images of other sizes; rows are long enough for whole 64-pixel
        /// chunks and a ragged end.
        #[test]
        fn tracing_grey_levels_equals_tracing_their_binary_image(
            images in proptest::collection::vec(
                (1usize..150, 1usize..9, any::<u64>(), 1u8..255, any::<bool>()),
                1..4,
            )
        ) {
            use crate::stages::threshold::Polarity;
            use crate::stages::threshold::binarize;
            let mut tracer = Tracer::new();
            let mut from_gray = Vec::new();
            for (w, h, seed, t, light) in images {
                // Blobs of a few levels around t, so objects, holes and thin lines occur.
                let mut s = seed | 1;
                let gray: Vec<u8> = (0..w * h)
                    .map(|_| {
                        s ^= s << 13;
                        s ^= s >> 7;
                        s ^= s << 17;
                        [0, t - 1, t, t.saturating_add(1), 255][(s % 5) as usize]
                    })
                    .collect();
                let polarity = if light { Polarity::Light } else { Polarity::Dark };
                let binary = binarize(&gray, t, polarity);
                let mut fresh = Tracer::new();
                let mut from_binary = Vec::new();
                fresh.trace_into(&binary, w, h, 2, &mut from_binary);
                tracer.trace_gray_into(&gray, w, h, t, polarity, 2, &mut from_gray);
                prop_assert_eq!(&from_gray, &from_binary);
                prop_assert_eq!(tracer.boxes(), fresh.boxes());
                prop_assert!(tracer.visited.iter().all(|&v| v == 0));
            }
        }

        #[test]
        fn traces_are_closed_foreground_chains(
            (w, h, bits) in (1usize..12, 1usize..12).prop_flat_map(|(w, h)| {
                (Just(w), Just(h), proptest::collection::vec(0u8..2, w * h))
            })
        ) {
            let objects = trace_boundaries(&bits, w, h, 1);
            for o in &objects {
                for (i, p) in o.iter().enumerate() {
                    prop_assert!((p[0] as usize) < w && (p[1] as usize) < h);
                    prop_assert_eq!(bits[p[1] as usize * w + p[0] as usize], 1);
                    if o.len() > 1 {
                        let q = o[(i + 1) % o.len()];
                        let (dx, dy) = (p[0].abs_diff(q[0]), p[1].abs_diff(q[1]));
                        prop_assert!(dx <= 1 && dy <= 1 && dx + dy > 0, "step {:?} -> {:?}", p, q);
                    }
                }
            }
            // Objects start at their raster-first pixel, so the starts come in scan order.
            let starts: Vec<(u32, u32)> = objects.iter().map(|o| (o[0][1], o[0][0])).collect();
            let mut sorted = starts.clone();
            sorted.sort();
            prop_assert_eq!(starts, sorted);
            // The first obstacle pixel in scan order always starts an object.
            if let Some(i) = bits.iter().position(|&b| b == 1) {
                prop_assert_eq!(objects[0][0], [(i % w) as u32, (i / w) as u32]);
            }
        }
    }
}
