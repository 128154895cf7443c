//! Corner simplification of exact outlines (see the docs of [`super`]): a run of corners
//! becomes one chord when the chord keeps every skipped corner on its blocked side within
//! `tolerance` px and gives up only parts of the free pixels it crosses.
//!
//! A straight wall drawn as a pixel staircase (a digital straight segment) becomes the
//! hull of its steps on the free side: the chord through its outer step corners (its
//! leaning points, in the terms of Reveillès' arithmetic lines) covers the whole wall,
//! with a few more corners only where the wall's ends break the period. Its inner step
//! corners lie less than √2 px from that chord, within the default tolerance. The chord
//! from a corner runs as far as the ring allows: the directions every skipped corner
//! allows (an arc that only shrinks as the run grows) end the search when none is left,
//! so a wall of any length costs its length, not a fixed number of steps.

use super::{area2, Lattice, Outline};
use crate::geom::{from_total_order_key, total_order_key};
use std::f64::consts::{PI, TAU};

/// Most slivers tried from one corner (farthest chord first), as a chord used to replace
/// at most this many corners.
const MAX_SLIVERS: usize = 64;
/// Most corners the exact tests may visit from one corner on chords that fail them: bounds
/// the work where many chords pass the direction test but not the exact one (a spike that
/// folds back along the chord), without giving up the nearer chords that pass.
const MAX_VISITS: usize = 1 << 16;

/// Simplify every ring in place (see the module docs); `tolerance` ≤ 0 keeps every corner.
pub fn simplify_outlines(
    outlines: &mut [Outline],
    blocked: &[u8],
    width: usize,
    height: usize,
    tolerance: f64,
) {
    if tolerance <= 0.0 || !tolerance.is_finite() {
        return;
    }
    let mut s = Simplifier {
        blocked,
        width,
        height,
        tolerance,
        claimed: vec![false; width * height],
        crossed: Vec::new(),
        rows: Vec::new(),
        passing: Vec::new(),
    };
    for o in outlines.iter_mut() {
        o.exterior = s.ring(&o.exterior);
        for hole in &mut o.interiors {
            *hole = s.ring(hole);
        }
    }
}

struct Simplifier<'a> {
    blocked: &'a [u8],
    width: usize,
    height: usize,
    tolerance: f64,
    /// Free pixels some chord has given up (in part).
    claimed: Vec<bool>,
    /// Scratch: the pixels a chord crosses (sorted, see [`Pixel`]), the sliver's row
    /// crossings ((row, x), each as its [`total_order_key`]: in that order, the pairs
    /// share the one (u64, u64) sort of the wasm), the chords that pass the direction test.
    crossed: Vec<Pixel>,
    rows: Vec<(u64, u64)>,
    passing: Vec<usize>,
}

/// Cross product (b − a) × (p − a): negative when p is left of a→b on screen (y down).
fn cross(a: Lattice, b: Lattice, p: Lattice) -> i64 {
    (b[0] - a[0]) as i64 * (p[1] - a[1]) as i64 - (b[1] - a[1]) as i64 * (p[0] - a[0]) as i64
}

fn dist_to_segment(p: Lattice, a: Lattice, b: Lattice) -> f64 {
    let (dx, dy) = ((b[0] - a[0]) as f64, (b[1] - a[1]) as f64);
    let (px, py) = ((p[0] - a[0]) as f64, (p[1] - a[1]) as f64);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        ((px * dx + py * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((px - t * dx).powi(2) + (py - t * dy).powi(2)).sqrt()
}

/// The angle x − 2πk in [−π, π).
fn wrap(x: f64) -> f64 {
    x - TAU * ((x + PI) / TAU).floor()
}

/// Slack on the arc's ends: the arc only prunes, the exact tests decide, so it errs wide.
const ARC_EPS: f64 = 1e-9;

/// The chord directions from one corner that every corner skipped so far allows: the arc
/// [lo, lo + len] of angles (all of them while `len` ≥ 2π).
///
/// A corner p at distance r from the chord's start a, skipped by the chord a→b, must lie on
/// the chord's blocked side (cross ≤ 0: the direction of b within π after p's) and within
/// `tolerance` of the segment (for r > tolerance: within asin(tolerance / r) of p's
/// direction, and ahead). Both are needed by every longer chord too, so the arc only
/// shrinks; each constraint spans at most π, so two arcs meet in one arc.
struct Directions {
    lo: f64,
    len: f64,
}

impl Directions {
    fn all() -> Directions {
        Directions { lo: 0.0, len: TAU }
    }

    /// Keep the directions that skipping `p` allows; false when none is left.
    fn skip(&mut self, a: Lattice, p: Lattice, tolerance: f64) -> bool {
        let (dx, dy) = ((p[0] - a[0]) as f64, (p[1] - a[1]) as f64);
        let r = dx.hypot(dy);
        if r == 0.0 {
            return true; // the ring passes its start again: no constraint
        }
        let width = if r > tolerance {
            (tolerance / r).asin()
        } else {
            PI
        };
        let (s, w) = (dy.atan2(dx) - ARC_EPS, width + 2.0 * ARC_EPS);
        if self.len >= TAU {
            (self.lo, self.len) = (s, w);
            return true;
        }
        let off = wrap(s - self.lo);
        let (lo, hi) = (off.max(0.0), (off + w).min(self.len));
        if hi < lo {
            return false;
        }
        (self.lo, self.len) = (self.lo + lo, hi - lo);
        true
    }

    /// Whether the chord a→b points in an allowed direction.
    fn allows(&self, a: Lattice, b: Lattice) -> bool {
        let (dx, dy) = ((b[0] - a[0]) as f64, (b[1] - a[1]) as f64);
        if self.len >= TAU {
            return true;
        }
        if dx == 0.0 && dy == 0.0 {
            return false;
        }
        let off = wrap(dy.atan2(dx) - self.lo);
        (-ARC_EPS..=self.len + ARC_EPS).contains(&off)
    }
}

impl Simplifier<'_> {
    fn ring(&mut self, ring: &[Lattice]) -> Vec<Lattice> {
        let n = ring.len();
        if n <= 3 {
            return ring.to_vec();
        }
        let at = |k: usize| ring[k % n];
        let mut out = Vec::with_capacity(n);
        let mut passing = std::mem::take(&mut self.passing);
        let mut i = 0;
        while i < n {
            out.push(ring[i]);
            // Chords in an allowed direction (not a monotone property: on a staircase only
            // every other corner passes), until the skipped corners allow none.
            passing.clear();
            let mut dirs = Directions::all();
            for j in i + 2..=n {
                if !dirs.skip(ring[i], ring[j - 1], self.tolerance) {
                    break;
                }
                if dirs.allows(ring[i], at(j)) {
                    passing.push(j);
                }
            }
            // The farthest that passes the exact tests and whose sliver is free of blocked
            // and already given-up pixels.
            let (mut next, mut slivers, mut visits) = (i + 1, 0, 0);
            for &j in passing.iter().rev() {
                if !self.chord_fits(&ring[i..j], at(j)) {
                    visits += j - i;
                    if visits > MAX_VISITS {
                        break;
                    }
                    continue;
                }
                if self.take_sliver(&ring[i..j], at(j)) {
                    next = j;
                    break;
                }
                slivers += 1;
                if slivers == MAX_SLIVERS {
                    break;
                }
            }
            i = next;
        }
        self.passing = passing;
        if out.len() < 3 || area2(&out).signum() != area2(ring).signum() {
            return ring.to_vec();
        }
        out
    }

    /// Every corner the chord from `chain[0]` to `end` skips lies on its blocked side (or on
    /// it) within the tolerance.
    fn chord_fits(&self, chain: &[Lattice], end: Lattice) -> bool {
        let a = chain[0];
        chain[1..]
            .iter()
            .all(|&p| cross(a, end, p) <= 0 && dist_to_segment(p, a, end) <= self.tolerance)
    }

    /// The sliver between `chain` (from its first corner) and the chord back from `end`:
    /// claims the pixels the chord crosses and says true when they are free and unclaimed
    /// and the sliver holds no pixel whole.
    fn take_sliver(&mut self, chain: &[Lattice], end: Lattice) -> bool {
        let mut crossed = std::mem::take(&mut self.crossed);
        crossed.clear();
        chord_pixels(chain[0], end, &mut crossed);
        crate::geom::sort_u32_pairs(&mut crossed);
        let (w, h) = (self.width as u32, self.height as u32);
        let ok = crossed.iter().all(|&[x, y]| {
            let p = (y * w + x) as usize;
            // Off the map the sliver would leave the map (left or above: past w or h).
            x < w && y < h && self.blocked[p] == 0 && !self.claimed[p]
        }) && !self.holds_a_whole_pixel(chain, end, &crossed);
        if ok {
            for &[x, y] in &crossed {
                self.claimed[(y * w + x) as usize] = true;
            }
        }
        self.crossed = crossed;
        ok
    }

    /// Whether the polygon `chain` + `end` holds a pixel the chord does not cross (`crossed`,
    /// sorted). Such a pixel lies wholly inside or outside (the chain runs on pixel edges),
    /// so its centre decides: a free pixel wholly given up would close a door or a notch,
    /// and an end on it would end up inside the wall. An even-odd scan of the pixel centres'
    /// rows: the cost is the chain's length and the sliver's area, not its bounding box.
    fn holds_a_whole_pixel(&mut self, chain: &[Lattice], end: Lattice, crossed: &[Pixel]) -> bool {
        self.rows.clear();
        let n = chain.len() + 1;
        let at = |k: usize| if k < chain.len() { chain[k] } else { end };
        for k in 0..n {
            let (p, q) = (at(k), at((k + 1) % n));
            if p[1] == q[1] {
                continue;
            }
            // Rows whose centre line y + ½ the edge crosses, and the crossing's x there.
            let (lo, hi) = (p[1].min(q[1]), p[1].max(q[1]));
            let slope = (q[0] - p[0]) as f64 / (q[1] - p[1]) as f64;
            for r in lo..hi {
                let x = p[0] as f64 + (r as f64 + 0.5 - p[1] as f64) * slope;
                self.rows
                    .push((total_order_key(f64::from(r)), total_order_key(x)));
            }
        }
        self.rows.sort_unstable();
        self.rows.chunks_exact(2).any(|pair| {
            let r = from_total_order_key(pair[0].0) as i32;
            let (x0, x1) = (
                from_total_order_key(pair[0].1),
                from_total_order_key(pair[1].1),
            );
            // Pixels c with x0 < c + ½ < x1 (a centre never lies on a chain edge; one on the
            // chord belongs to a crossed pixel).
            let first = (x0 - 0.5).floor() as i32 + 1;
            (first..)
                .take_while(|&c| (c as f64) + 0.5 < x1)
                .any(|c| crossed.binary_search(&pixel(c, r)).is_err())
        })
    }
}

/// A pixel (x, y) as the crossed list holds it: x and y as `u32` (a pixel left of or above
/// the map wraps past its width or height), sorted by [`crate::geom::sort_u32_pairs`]
/// (each element type is a whole copy of the sort in the wasm); its binary search needs
/// only that same order.
type Pixel = [u32; 2];

fn pixel(x: i32, y: i32) -> Pixel {
    [x as u32, y as u32]
}

/// Pixels (x, y) whose open square the segment a→b crosses (exact, integer arithmetic).
fn chord_pixels(a: Lattice, b: Lattice, out: &mut Vec<Pixel>) {
    let (a, b) = if a[0] <= b[0] { (a, b) } else { (b, a) };
    let dx = (b[0] - a[0]) as i64;
    let dy = (b[1] - a[1]) as i64;
    if dx == 0 || dy == 0 {
        return; // along a lattice line: no open square is crossed
    }
    for cx in a[0]..b[0] {
        // y·dx at the column's two sides, relative to a.
        let ya = a[1] as i64 * dx + (cx - a[0]) as i64 * dy;
        let yb = ya + dy;
        let (lo, hi) = (ya.min(yb), ya.max(yb));
        // Rows r with r·dx < hi and (r + 1)·dx > lo.
        let first = lo.div_euclid(dx);
        let mut r = first;
        while r * dx < hi {
            if (r + 1) * dx > lo {
                out.push(pixel(cx, r as i32));
            }
            r += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;
    use crate::stages::outline::tests::grid;
    use crate::stages::outline::trace_outlines;

    #[test]
    fn staircase_becomes_one_chord_without_losing_a_pixel() {
        let n = 40;
        let mut b = vec![0u8; n * n];
        for y in 0..n {
            for x in 0..=y {
                b[y * n + x] = 1;
            }
        }
        let mut o = trace_outlines(&b, n, n);
        assert!(o[0].exterior.len() >= 2 * n);
        simplify_outlines(&mut o, &b, n, n, 1.0);
        // Its hull: the map's corners, (40, 39), the chord back to (1, 0), and (0, 0).
        assert_eq!(
            o[0].exterior,
            vec![[0, 0], [0, 40], [40, 40], [40, 39], [1, 0]]
        );
    }

    #[test]
    fn a_long_wall_of_any_slope_is_one_chord() {
        // The floor above a wall of slope p/q through the middle of a 360 × 160 map, drawn
        // by pixel centres: hundreds of steps (far more than one chord used to replace).
        for (p, q) in [(1, 3), (2, 5), (7, 19), (1, 1), (3, 4), (5, 2), (1, 7)] {
            let (w, h) = (360usize, 160usize);
            let (x0, y0) = (w as f64 / 2.0, h as f64 / 2.0);
            let below = |x: usize, y: usize| {
                let (fx, fy) = (x as f64 + 0.5 - x0, y as f64 + 0.5 - y0);
                fy * q as f64 > fx * p as f64 + 0.3
            };
            let b: Vec<u8> = (0..w * h).map(|i| below(i % w, i / w) as u8).collect();
            let mut o = trace_outlines(&b, w, h);
            let steps = o[0].exterior.len();
            assert!(steps > 100, "{steps}");
            simplify_outlines(&mut o, &b, w, h, 1.5);
            let ring = &o[0].exterior;
            // The map's three edges, and the wall's hull: its leaning line and a few
            // corners where the wall meets the map's edge.
            assert!(
                ring.len() <= 8,
                "{p}/{q}: {} corners of {steps}: {ring:?}",
                ring.len()
            );
            let longest = (0..ring.len())
                .map(|i| {
                    let (a, c) = (ring[i], ring[(i + 1) % ring.len()]);
                    (a[0] != c[0] && a[1] != c[1]) as i32
                        * (a[0] - c[0]).abs().max((a[1] - c[1]).abs())
                })
                .max();
            // Most of the wall is one chord: its extent across the map, in the longer axis.
            let dx = x0.min(y0 * q as f64 / p as f64);
            let extent = 2.0 * dx * (p as f64 / q as f64).max(1.0);
            assert!(longest >= Some((0.8 * extent) as i32), "{p}/{q}: {ring:?}");
        }
    }

    #[test]
    fn a_one_pixel_notch_stays_open() {
        // A wall with a one-pixel notch (a door into nothing, a laser ray): a chord
        // across its mouth would give the notch's pixel up whole. The pixel stays free.
        let (b, w, h) = grid(&["......", "......", "##.###", "######"]);
        let mut o = trace_outlines(&b, w, h);
        simplify_outlines(&mut o, &b, w, h, 1.5);
        let ring = &o[0].exterior;
        // Area 12 would be the wall without the notch; a chord may cut off half of it.
        assert!(area2(ring).abs() < 24, "{ring:?} swallowed the notch");
        // Without the notch the top is one straight edge and stays so.
        let (b2, _, _) = grid(&["......", "......", "######", "######"]);
        let mut o2 = trace_outlines(&b2, w, h);
        simplify_outlines(&mut o2, &b2, w, h, 1.5);
        assert_eq!(o2[0].exterior.len(), 4);
    }

    #[test]
    fn chord_pixels_are_the_crossed_squares() {
        let mut v = Vec::new();
        chord_pixels([0, 0], [2, 2], &mut v);
        assert_eq!(v, vec![[0, 0], [1, 1]]);
        v.clear();
        chord_pixels([0, 0], [2, 1], &mut v);
        assert_eq!(v, vec![[0, 0], [1, 0]]);
        v.clear();
        chord_pixels([0, 2], [3, 0], &mut v);
        assert_eq!(v, vec![[0, 1], [1, 0], [1, 1], [2, 0]]);
        // Left of the map: past any width.
        v.clear();
        chord_pixels([-1, 0], [0, 1], &mut v);
        assert_eq!(v, vec![pixel(-1, 0)]);
        assert!(v[0][0] > 1 << 30);
    }
}
