//! A stroke as the region it paints: an outline offset to both sides by half the stroke
//! width, with the stroke's joins and caps, in the element's own coordinates (an affine
//! map takes the region to the drawn one exactly). Round joins and caps are covered by
//! the polygon circumscribing their arc (every painted point blocks, a little more may).

use super::paint::{Cap, Join, Style};
use super::*;
use crate::geom::signed_area2;

type V = (f64, f64);

fn v(p: Point) -> V {
    (p.x, p.y)
}
fn add(a: V, b: V) -> V {
    (a.0 + b.0, a.1 + b.1)
}
fn sub(a: V, b: V) -> V {
    (a.0 - b.0, a.1 - b.1)
}
fn mul(a: V, k: f64) -> V {
    (a.0 * k, a.1 * k)
}
fn dot(a: V, b: V) -> f64 {
    a.0 * b.0 + a.1 * b.1
}
fn cross(a: V, b: V) -> f64 {
    a.0 * b.1 - a.1 * b.0
}
fn unit(a: V) -> V {
    mul(a, 1.0 / dot(a, a).sqrt())
}
/// The left normal (a quarter turn from `d`).
fn left(d: V) -> V {
    (-d.1, d.0)
}
fn point(a: V) -> Point {
    pt(a.0, a.1)
}

/// The points without consecutive repeats (and without a closing repeat when `closed`).
fn distinct(pts: &[Point], closed: bool) -> Vec<V> {
    let mut out: Vec<V> = Vec::with_capacity(pts.len());
    for p in pts {
        if out.last() != Some(&v(*p)) {
            out.push(v(*p));
        }
    }
    if closed && out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

/// Points covering the arc of radius `h` about `c` from direction `n` turning by `sweep`
/// radians: the arc's ends and the corners of the polygon circumscribing it (steps of at
/// most 45°).
fn arc(c: V, n: V, sweep: f64, h: f64, out: &mut Vec<V>) {
    let steps = (sweep.abs() / std::f64::consts::FRAC_PI_4).ceil().max(1.0);
    let step = sweep / steps;
    let (s, co) = step.sin_cos();
    let (sh, ch) = (step / 2.0).sin_cos();
    let rot = |d: V, s: f64, c: f64| (d.0 * c - d.1 * s, d.0 * s + d.1 * c);
    out.push(add(c, mul(n, h)));
    let mut d = n;
    for _ in 0..steps as usize {
        out.push(add(c, mul(rot(d, sh, ch), h / ch)));
        d = rot(d, s, co);
    }
    out.push(add(c, mul(d, h)));
}

/// The corner at `p` of the side whose unit normals are `n1` (incoming segment, direction
/// `d1`) and `n2` (outgoing, `d2`), offset by `h`; returns how far back along each segment
/// an inner corner reaches (0 on the outer side), `None` when the segments fold back.
#[allow(clippy::too_many_arguments)]
fn corner(p: V, d1: V, d2: V, n1: V, n2: V, h: f64, s: &Style, out: &mut Vec<V>) -> Option<f64> {
    let miter = |out: &mut Vec<V>| out.push(add(p, mul(add(n1, n2), h / (1.0 + dot(n1, n2)))));
    if cross(d1, d2).abs() < 1e-12 && dot(d1, d2) > 0.0 {
        out.push(add(p, mul(n1, h)));
        return Some(0.0);
    }
    if 1.0 + dot(n1, n2) < 1e-9 {
        return None; // folds straight back
    }
    if dot(n1, d2) > 0.0 {
        // The inner side: where the two offset lines meet.
        miter(out);
        return Some(h * cross(n1, n2).abs() / (1.0 + dot(n1, n2)));
    }
    match s.join {
        Join::Miter if (2.0 / (1.0 + dot(d1, d2))).sqrt() <= s.miter_limit => miter(out),
        Join::Round => arc(p, n1, cross(n1, n2).atan2(dot(n1, n2)), h, out),
        _ => {
            out.push(add(p, mul(n1, h)));
            out.push(add(p, mul(n2, h)));
        }
    }
    Some(0.0)
}

/// Whether the inner corners leave every segment its direction: segment k (from vertex k
/// to k + 1, cyclic when `closed`) is longer than what the corners at its two ends take
/// back of it (`along`, by vertex).
fn segments_kept(along: &[f64], lens: &[f64], closed: bool) -> bool {
    let n = along.len();
    (0..lens.len()).all(|k| {
        let next = if closed { (k + 1) % n } else { k + 1 };
        along[k] + along.get(next).copied().unwrap_or(0.0) <= lens[k]
    })
}

fn lengths(pts: &[V], closed: bool) -> Vec<f64> {
    let n = pts.len();
    let segs = if closed { n } else { n - 1 };
    (0..segs)
        .map(|i| {
            let e = sub(pts[(i + 1) % n], pts[i]);
            dot(e, e).sqrt()
        })
        .collect()
}

/// A closed ring offset by `h` to the side of the normals `sign · left(d)`; `None` when
/// it would fold over itself (that side's corners eat a segment).
fn offset_ring(pts: &[V], sign: f64, h: f64, s: &Style) -> Option<Vec<V>> {
    let n = pts.len();
    let mut out = Vec::with_capacity(n * 2);
    let mut along = Vec::with_capacity(n);
    for i in 0..n {
        let (a, p, b) = (pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]);
        let (d1, d2) = (unit(sub(p, a)), unit(sub(b, p)));
        let (n1, n2) = (mul(left(d1), sign), mul(left(d2), sign));
        along.push(corner(p, d1, d2, n1, n2, h, s, &mut out)?);
    }
    segments_kept(&along, &lengths(pts, true), true).then_some(out)
}

/// An open polyline's stroke as one ring: along the left side, round the end cap, back
/// along the right side and round the start cap.
fn stroke_open(pts: &[V], h: f64, s: &Style) -> Option<Vec<V>> {
    let m = pts.len();
    let dirs: Vec<V> = pts.windows(2).map(|w| unit(sub(w[1], w[0]))).collect();
    let lens = lengths(pts, false);
    let mut out = Vec::with_capacity(m * 4);
    let (d0, dl) = (dirs[0], dirs[m - 2]);
    let ext = |d: V| {
        if s.cap == Cap::Square {
            mul(d, h)
        } else {
            (0.0, 0.0)
        }
    };
    let (start, end) = (sub(pts[0], ext(d0)), add(pts[m - 1], ext(dl)));
    for side in [1.0, -1.0] {
        let (first, last, d_first, d_last) = if side > 0.0 {
            (start, end, d0, dl)
        } else {
            (end, start, mul(dl, -1.0), mul(d0, -1.0))
        };
        out.push(add(first, mul(left(d_first), h)));
        let mut along = vec![0.0; m];
        for k in 1..m - 1 {
            let i = if side > 0.0 { k } else { m - 1 - k };
            let (d1, d2) = if side > 0.0 {
                (dirs[i - 1], dirs[i])
            } else {
                (mul(dirs[i], -1.0), mul(dirs[i - 1], -1.0))
            };
            along[i] = corner(pts[i], d1, d2, left(d1), left(d2), h, s, &mut out)?;
        }
        if !segments_kept(&along, &lens, false) {
            return None;
        }
        out.push(add(last, mul(left(d_last), h)));
        if s.cap == Cap::Round {
            // The arc's inner corners; its ends are this side's last point and the
            // next side's first.
            let mut a = Vec::new();
            arc(last, left(d_last), -std::f64::consts::PI, h, &mut a);
            out.extend(&a[1..a.len() - 1]);
        }
    }
    Some(out)
}

/// The stroke as separate convex pieces, for outlines whose stroke is not one simple
/// region: a rectangle per segment, the outer part of each join, the caps.
fn pieces(pts: &[V], closed: bool, h: f64, s: &Style) -> Vec<Vec<V>> {
    let m = pts.len();
    let segs = if closed { m } else { m - 1 };
    let mut out = Vec::new();
    let ext = |d: V, at_end: bool| {
        if s.cap == Cap::Square && !closed && at_end {
            mul(d, h)
        } else {
            (0.0, 0.0)
        }
    };
    for i in 0..segs {
        let (a, b) = (pts[i], pts[(i + 1) % m]);
        let d = unit(sub(b, a));
        let (a, b) = (sub(a, ext(d, i == 0)), add(b, ext(d, i + 1 == segs)));
        let n = mul(left(d), h);
        out.push(vec![add(a, n), add(b, n), sub(b, n), sub(a, n)]);
    }
    let joints: Vec<usize> = if closed {
        (0..m).collect()
    } else {
        (1..m - 1).collect()
    };
    for i in joints {
        let (a, p, b) = (pts[(i + m - 1) % m], pts[i], pts[(i + 1) % m]);
        let (d1, d2) = (unit(sub(p, a)), unit(sub(b, p)));
        // The outer side is the one the path turns away from.
        let sign = if cross(d1, d2) > 0.0 { -1.0 } else { 1.0 };
        let mut j = vec![p];
        let (n1, n2) = (mul(left(d1), sign), mul(left(d2), sign));
        if corner(p, d1, d2, n1, n2, h, s, &mut j).is_some() && j.len() > 2 {
            out.push(j);
        }
    }
    if s.cap == Cap::Round && !closed {
        for (p, d) in [
            (pts[0], unit(sub(pts[1], pts[0]))),
            (pts[m - 1], unit(sub(pts[m - 2], pts[m - 1]))),
        ] {
            let mut c = Vec::new();
            arc(p, left(d), -std::f64::consts::PI, h, &mut c);
            out.push(c);
        }
    }
    out
}

fn simple(r: &Polygon) -> bool {
    // `is_simple` is moving from the obstacle stage to geom (issue 26's one way down):
    // the two globs find it wherever it is, before and after that lands.
    #[allow(unused_imports)]
    use crate::geom::*;
    #[allow(unused_imports)]
    use crate::stages::obstacles::*;
    r.rings().all(|r| is_simple(r))
}

/// What the stroke of one outline paints, as regions in the outline's coordinates. A
/// closed outline's stroke is a ring: the outline grown by half the width, with the
/// outline shrunk by as much as its hole (none when `filled`: the fill covers it, or when
/// the stroke eats a segment of it: then a little more blocks than SVG paints). Outlines
/// whose stroke would fold over itself come as pieces.
pub(super) fn stroke_regions(pts: &[Point], closed: bool, filled: bool, s: &Style) -> Vec<Polygon> {
    let h = s.stroke_width / 2.0;
    let p = distinct(pts, closed);
    let to_ring = |r: Vec<V>| -> Ring { r.into_iter().map(point).collect() };
    if p.len() < 2 || h <= 0.0 {
        return Vec::new();
    }
    let closed = closed && p.len() > 2;
    let one = if closed {
        let ring: Ring = p.iter().map(|&q| point(q)).collect();
        // The normal pointing out of the outline: to the right of a counter-clockwise ring.
        let out_sign = if signed_area2(&ring) > 0.0 { -1.0 } else { 1.0 };
        offset_ring(&p, out_sign, h, s).map(|outer| {
            let hole = (!filled)
                .then(|| offset_ring(&p, -out_sign, h, s))
                .flatten()
                .map(to_ring);
            Polygon::new(to_ring(outer), hole.into_iter().collect())
        })
    } else {
        stroke_open(&p, h, s).map(|r| Polygon::from(to_ring(r)))
    };
    match one {
        Some(r) if simple(&r) => vec![r],
        _ => pieces(&p, closed, h, s)
            .into_iter()
            .map(|r| Polygon::from(to_ring(r)))
            .collect(),
    }
}

/// A filled region with its stroke: the outer ring grown by half the stroke width, each
/// hole shrunk by as much (gone when the stroke eats a segment of it). `None` when the
/// grown outer ring would not be simple; the caller then keeps the fill and the stroke
/// apart.
pub(super) fn grown(region: &Polygon, s: &Style) -> Option<Polygon> {
    let h = s.stroke_width / 2.0;
    // Away from the painted side: out of the outer ring, into each hole.
    let away = |ring: &Ring, out: bool| -> Option<Ring> {
        let p = distinct(ring, true);
        let ccw = signed_area2(ring) > 0.0;
        let sign = if ccw == out { -1.0 } else { 1.0 };
        offset_ring(&p, sign, h, s).map(|r| r.into_iter().map(point).collect())
    };
    let r = Polygon::new(
        away(&region.exterior, true)?,
        (region.interiors.iter())
            .filter_map(|h| away(h, false))
            .collect(),
    );
    simple(&r).then_some(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(r: &Polygon) -> f64 {
        signed_area2(&r.exterior).abs() / 2.0
            - r.interiors
                .iter()
                .map(|h| signed_area2(h).abs() / 2.0)
                .sum::<f64>()
    }

    #[test]
    fn strokes_paint_their_width() {
        let s = Style {
            stroke_width: 2.0,
            ..Style::INITIAL
        };
        // A line 10 long, 2 wide: butt caps add nothing, square caps 1 at each end.
        let line = [pt(0.0, 0.0), pt(10.0, 0.0)];
        let r = stroke_regions(&line, false, false, &s);
        assert_eq!(r.len(), 1);
        assert!((area(&r[0]) - 20.0).abs() < 1e-9);
        let sq = Style {
            cap: Cap::Square,
            ..s
        };
        assert!((area(&stroke_regions(&line, false, false, &sq)[0]) - 24.0).abs() < 1e-9);
        let round = Style {
            cap: Cap::Round,
            ..s
        };
        let a = area(&stroke_regions(&line, false, false, &round)[0]);
        assert!((20.0 + std::f64::consts::PI..24.0).contains(&a), "{a}");
        // A 10×10 square outline 2 wide: 12×12 outside, an 8×8 hole.
        let sqr = [pt(0.0, 0.0), pt(10.0, 0.0), pt(10.0, 10.0), pt(0.0, 10.0)];
        let r = stroke_regions(&sqr, true, false, &s);
        assert_eq!((r.len(), r[0].interiors.len()), (1, 1));
        assert!(
            (area(&r[0]) - (144.0 - 64.0)).abs() < 1e-9,
            "{}",
            area(&r[0])
        );
        // Filled: no hole; stroked wider than the shape: no hole either.
        assert!(stroke_regions(&sqr, true, true, &s)[0].interiors.is_empty());
        let wide = Style {
            stroke_width: 12.0,
            ..s
        };
        assert!(stroke_regions(&sqr, true, false, &wide)[0]
            .interiors
            .is_empty());
        // An L: one ring, its outer corner mitred: [0, 12] × [-1, 1] and [10, 12] × [1, 10].
        let l = [pt(0.0, 0.0), pt(11.0, 0.0), pt(11.0, 10.0)];
        let r = stroke_regions(&l, false, false, &s);
        assert_eq!(r.len(), 1);
        assert!(
            (area(&r[0]) - (24.0 + 18.0)).abs() < 1e-9,
            "{}",
            area(&r[0])
        );
        let bevel = Style {
            join: Join::Bevel,
            ..s
        };
        let a = area(&stroke_regions(&l, false, false, &bevel)[0]);
        assert!((a - 41.5).abs() < 1e-9, "{a}");
        // Folding back on itself: pieces, each simple.
        let zig = [pt(0.0, 0.0), pt(10.0, 0.0), pt(0.0, 0.5)];
        let r = stroke_regions(&zig, false, false, &s);
        assert!(r.len() > 1);
    }
}
