//! Directions around a node and sets of them, for the convex pass's occlusion shortcuts
//! (`grid.rs`, `outward.rs`): which rays from the node are surely blocked before some distance.
//!
//! A direction is kept as a *pseudo-angle* in (−2, 2]: y / (|x| + |y|), moved onto the
//! left half-plane's branches, a map that increases with the angle (half a turn is 2)
//! and needs no trigonometry. A set of directions is a sorted list of merged intervals
//! that do not cross ±2 (one that does is split there). Float: the pseudo-angles of
//! nearby directions round by ~1e-16; every "inside" test keeps [`GUARD`] to spare, so
//! a direction is called covered only when it truly is.

use crate::geom::{Point, Vector};

/// A set of directions: sorted, merged intervals of pseudo-angles within (−2, 2].
pub(super) type Dirs = [(f64, f64)];

/// Half a turn in pseudo-angle units.
pub(super) const HALF_TURN: f64 = 2.0;

/// How far inside an interval (pseudo-angle units) a direction must lie to count as
/// covered: far above the rounding of the computation, far below any gap that matters.
const GUARD: f64 = 1e-9;

/// The pseudo-angle of a non-zero vector (NaN for the zero vector, which no interval
/// covers).
#[inline]
pub(super) fn pseudo(v: Vector) -> f64 {
    let p = v.y / (v.x.abs() + v.y.abs());
    if v.x >= 0.0 {
        p
    } else if v.y >= 0.0 {
        2.0 - p
    } else {
        -2.0 - p
    }
}

/// The directions from a point at offset −`dc` from a circle's centre (distance `d` > r)
/// that meet the open disk of radius `r`: (first, last) tangent, counter-clockwise.
pub(super) fn disk_span(dc: Vector, d: f64, r: f64) -> (f64, f64) {
    let s = r / d;
    let c2 = 1.0 - s * s;
    let c = if c2 > 0.0 { c2.sqrt() } else { 0.0 };
    let cw = Vector::new(dc.x * c + dc.y * s, dc.y * c - dc.x * s);
    let ccw = Vector::new(dc.x * c - dc.y * s, dc.y * c + dc.x * s);
    (pseudo(cw), pseudo(ccw))
}

/// The interval from `lo` counter-clockwise to `hi` as one or two pieces within
/// (−2, 2] (two when it crosses ±2, i.e. `lo` > `hi`).
pub(super) fn pieces(lo: f64, hi: f64) -> ([(f64, f64); 2], usize) {
    if lo <= hi {
        ([(lo, hi), (0.0, 0.0)], 1)
    } else {
        ([(lo, HALF_TURN), (-HALF_TURN, hi)], 2)
    }
}

/// Add the interval from `lo` counter-clockwise to `hi` (see [`pieces`]).
pub(super) fn push(out: &mut Vec<(f64, f64)>, lo: f64, hi: f64) {
    let (p, n) = pieces(lo, hi);
    out.extend_from_slice(&p[..n]);
}

/// Sort and merge intervals that overlap by more than the guard.
pub(super) fn merge(v: &mut Vec<(f64, f64)>) {
    // By start: a pass's sets are short, so an insertion sort; long ones (a full build's
    // rings) through the shared sort. Not another copy of the library's sort in the wasm.
    if v.len() <= 32 {
        for i in 1..v.len() {
            let mut j = i;
            while j > 0 && v[j].0.total_cmp(&v[j - 1].0).is_lt() {
                v.swap(j, j - 1);
                j -= 1;
            }
        }
    } else {
        crate::geom::sort_by_f64_key(v, |x| x.0);
    }
    let mut w = 0;
    for i in 0..v.len() {
        let (a, b) = v[i];
        if w > 0 && a < v[w - 1].1 - GUARD {
            if b > v[w - 1].1 {
                v[w - 1].1 = b;
            }
        } else {
            v[w] = (a, b);
            w += 1;
        }
    }
    v.truncate(w);
}

/// Whether the interval [lo, hi] (not crossing ±2: `lo` ≤ `hi`) lies strictly inside
/// one merged interval of `v`, with the guard to spare.
/// The hottest test of a pass: inlined, with the binary search written out (in the wasm,
/// built for size, `partition_point` stays a call per test).
#[inline]
pub(super) fn covered(v: &[(f64, f64)], lo: f64, hi: f64) -> bool {
    // NaN in either end, or lo > hi, fails this comparison.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(lo <= hi) {
        return false;
    }
    // i = the number of intervals starting at or before lo − GUARD.
    let key = lo - GUARD;
    let (mut i, mut end) = (0, v.len());
    while i < end {
        let mid = (i + end) / 2;
        if v[mid].0 <= key {
            i = mid + 1;
        } else {
            end = mid;
        }
    }
    (i >= 1 && hi + GUARD <= v[i - 1].1) || (i >= 2 && hi + GUARD <= v[i - 2].1)
}

/// Whether [lo, hi] lies strictly inside the one interval [a, b], with the guard to spare
/// ([`covered`] on a single interval).
#[inline]
pub(super) fn covered_by(a: f64, b: f64, lo: f64, hi: f64) -> bool {
    lo <= hi && a <= lo - GUARD && hi + GUARD <= b
}

/// The directions from `p` to the points of box `b` (closed), from the clockwise-most to
/// the counter-clockwise-most (unwrapped: either may lie past ±2); `None` when `p` lies in
/// the box (every direction). Outside it the box spans under half a turn, so the corners'
/// offsets from the centre's direction, wrapped, order them.
pub(super) fn box_span(p: Point, b: &crate::geom::Bbox) -> Option<(f64, f64)> {
    if b.contains(p) {
        return None;
    }
    let c = pseudo(Vector::new(
        (b.min_x + b.max_x) / 2.0 - p.x,
        (b.min_y + b.max_y) / 2.0 - p.y,
    ));
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for (x, y) in [
        (b.min_x, b.min_y),
        (b.max_x, b.min_y),
        (b.min_x, b.max_y),
        (b.max_x, b.max_y),
    ] {
        let d = wrap(pseudo(Vector::new(x - p.x, y - p.y)) - c);
        lo = lo.min(d);
        hi = hi.max(d);
    }
    Some((c + lo, c + hi))
}

/// A pseudo-angle moved into (−2, 2] by whole turns.
pub(super) fn wrap(x: f64) -> f64 {
    if x > HALF_TURN {
        x - 2.0 * HALF_TURN
    } else if x <= -HALF_TURN {
        x + 2.0 * HALF_TURN
    } else {
        x
    }
}

/// The directions outside merged intervals `v`, into `out` (cleared first).
pub(super) fn complement(v: &Dirs, out: &mut Vec<(f64, f64)>) {
    out.clear();
    let mut at = -HALF_TURN;
    for &(a, b) in v {
        if a > at {
            out.push((at, a));
        }
        at = at.max(b);
    }
    if at < HALF_TURN {
        out.push((at, HALF_TURN));
    }
}

/// Whether direction `th` lies in one of the intervals `v` (closed; any order).
pub(super) fn within(v: &Dirs, th: f64) -> bool {
    v.iter().any(|&(a, b)| a <= th && th <= b)
}

/// Whether merged intervals cover every direction (the first spans them all; a point
/// piece at 2, from an interval starting exactly at −x, may follow it).
pub(super) fn full_circle(v: &[(f64, f64)]) -> bool {
    v.first()
        .is_some_and(|f| f.0 <= -HALF_TURN && f.1 >= HALF_TURN)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pseudo_angles_increase_with_the_angle() {
        let mut last = f64::NEG_INFINITY;
        for k in 1..2000 {
            let a = -std::f64::consts::PI + std::f64::consts::TAU * k as f64 / 2000.0;
            let p = pseudo(Vector::new(a.cos(), a.sin()));
            assert!(p > last && p > -HALF_TURN && p <= HALF_TURN, "{a}: {p}");
            last = p;
        }
    }

    #[test]
    fn a_disk_span_holds_the_disk_and_no_more() {
        let (dc, r) = (Vector::new(3.0, 4.0), 1.5);
        let (lo, hi) = disk_span(dc, dc.norm(), r);
        for k in 0..720 {
            let a = std::f64::consts::TAU * k as f64 / 720.0;
            let dir = Vector::new(a.cos(), a.sin());
            // The ray's distance from the centre at its closest.
            let t = dir.dot(&dc);
            let miss = (dc - dir * t).norm();
            let inside = t > 0.0 && miss < r;
            let p = pseudo(dir);
            assert_eq!(inside, p > lo && p < hi, "{a}");
        }
    }

    #[test]
    fn intervals_merge_and_cover() {
        let mut v = Vec::new();
        push(&mut v, 1.5, -1.5); // across ±2
        push(&mut v, -1.6, 0.0);
        push(&mut v, 0.5, 1.0);
        merge(&mut v);
        assert_eq!(v, vec![(-2.0, 0.0), (0.5, 1.0), (1.5, 2.0)]);
        assert!(covered(&v, -1.0, -0.5) && !covered(&v, -0.5, 0.6));
        assert!(!covered(&v, 1.0, 1.0)); // on an end: not strictly inside
        assert!(!full_circle(&v));
        push(&mut v, -0.1, 1.6);
        merge(&mut v);
        assert!(full_circle(&v));
        // A point piece at 2 (an interval starting exactly at −x) after the whole turn.
        assert!(full_circle(&[(-2.0, 2.0), (2.0, 2.0)]));
        let mut rest = Vec::new();
        complement(&[(-1.0, 0.5), (1.0, 2.0)], &mut rest);
        assert_eq!(rest, vec![(-2.0, -1.0), (0.5, 1.0)]);
        assert!(within(&rest, -1.5) && !within(&rest, 0.0));
    }

    #[test]
    fn a_box_span_holds_the_directions_to_the_box() {
        let b = crate::geom::Bbox {
            min_x: 2.0,
            min_y: -1.0,
            max_x: 4.0,
            max_y: 3.0,
        };
        assert!(box_span(Point::new(3.0, 3.0), &b).is_none()); // on its edge
        for k in 0..72 {
            let a = std::f64::consts::TAU * k as f64 / 72.0;
            let p = Point::new(3.0 + 5.0 * a.cos(), 1.0 + 5.0 * a.sin());
            let (lo, hi) = box_span(p, &b).unwrap();
            assert!(hi >= lo && hi - lo < HALF_TURN, "{p:?}");
            let mut pieces = Vec::new();
            push(&mut pieces, wrap(lo - 1e-12), wrap(hi + 1e-12));
            for i in 0..=8 {
                for j in 0..=8 {
                    let q = Point::new(2.0 + i as f64 / 4.0, -1.0 + j as f64 / 2.0);
                    assert!(within(&pieces, pseudo(q - p)), "{p:?} {q:?}");
                }
            }
            // And no more: each end is a corner's direction.
            let corners = [(2.0, -1.0), (4.0, -1.0), (2.0, 3.0), (4.0, 3.0)];
            let at = |th: f64| {
                corners
                    .iter()
                    .any(|&(x, y)| (pseudo(Point::new(x, y) - p) - wrap(th)).abs() < 1e-12)
            };
            assert!(at(lo) && at(hi), "{p:?}");
        }
    }
}
