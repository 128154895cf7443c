//! Corner simplification of exact outlines: see the docs of [`super`].

use super::{area2, Lattice, Outline};

/// Most corners one chord may replace: bounds the work per chord.
const MAX_SKIP: usize = 64;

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
        sliver: Vec::new(),
        passing: Vec::new(),
    };
    for o in outlines.iter_mut() {
        o.outer = s.ring(&o.outer);
        for hole in &mut o.holes {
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
    sliver: Vec<usize>,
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

/// Even-odd test of the point (x + ½, y + ½) against a lattice polygon (never on it).
fn centre_inside(x: i32, y: i32, poly: &[Lattice]) -> bool {
    let (px, py) = (2 * x as i64 + 1, 2 * y as i64 + 1);
    let n = poly.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let (ax, ay, bx, by) = (
            2 * a[0] as i64,
            2 * a[1] as i64,
            2 * b[0] as i64,
            2 * b[1] as i64,
        );
        if (ay > py) != (by > py) {
            // x of the edge at py, compared without division: px < ax + (py−ay)(bx−ax)/(by−ay).
            let lhs = (px - ax) * (by - ay);
            let rhs = (py - ay) * (bx - ax);
            if (by > ay && lhs < rhs) || (by < ay && lhs > rhs) {
                inside = !inside;
            }
        }
    }
    inside
}

impl Simplifier<'_> {
    fn ring(&mut self, ring: &[Lattice]) -> Vec<Lattice> {
        let n = ring.len();
        if n <= 3 {
            return ring.to_vec();
        }
        let at = |k: usize| ring[k % n];
        let mut out = Vec::with_capacity(n);
        let mut i = 0;
        while i < n {
            out.push(ring[i]);
            // Corners whose chord passes the cheap tests for every skipped corner (not a
            // monotone property: on a staircase only every other corner passes).
            self.passing.clear();
            for j in i + 2..=(i + MAX_SKIP).min(n) {
                let (a, b) = (ring[i], at(j));
                let ok = (i + 1..j).all(|k| {
                    cross(a, b, ring[k]) <= 0 && dist_to_segment(ring[k], a, b) <= self.tolerance
                });
                if ok {
                    self.passing.push(j);
                }
            }
            // The farthest whose sliver is free of blocked and already given-up pixels.
            let mut next = i + 1;
            while let Some(j) = self.passing.pop() {
                if self.take_sliver(&ring[i..j], at(j)) {
                    next = j;
                    break;
                }
            }
            i = next;
        }
        if out.len() < 3 || area2(&out).signum() != area2(ring).signum() {
            return ring.to_vec();
        }
        out
    }

    /// The pixels the sliver between `chain` (from its first corner) and the chord back from
    /// `end` touches; claims them and says true when all are free and unclaimed.
    fn take_sliver(&mut self, chain: &[Lattice], end: Lattice) -> bool {
        let a = chain[0];
        let mut poly: Vec<Lattice> = chain.to_vec();
        poly.push(end);
        self.sliver.clear();
        // Pixels whose interior the chord crosses: they lie partly in the sliver.
        let mut crossed = Vec::new();
        chord_pixels(a, end, &mut crossed);
        // Pixels the chord does not cross lie wholly inside or outside the sliver (the chain
        // runs on pixel edges): test the centres of those that could be inside.
        let (w, h) = (self.width as i32, self.height as i32);
        let mut candidates = Vec::new();
        if self.tolerance <= 1.0 {
            // A sliver at most 1 px wide holds only pixels touching the chain.
            for k in 0..chain.len() {
                let (p, q) = (
                    chain[k],
                    if k + 1 < chain.len() {
                        chain[k + 1]
                    } else {
                        end
                    },
                );
                let steps = (q[0] - p[0]).abs().max((q[1] - p[1]).abs());
                let d = [(q[0] - p[0]).signum(), (q[1] - p[1]).signum()];
                for s in 0..=steps {
                    let v = [p[0] + s * d[0], p[1] + s * d[1]];
                    for (dx, dy) in [(-1, -1), (0, -1), (-1, 0), (0, 0)] {
                        candidates.push((v[0] + dx, v[1] + dy));
                    }
                }
            }
        } else {
            let (x0, x1) = (
                poly.iter().map(|p| p[0]).min().unwrap(),
                poly.iter().map(|p| p[0]).max().unwrap(),
            );
            let (y0, y1) = (
                poly.iter().map(|p| p[1]).min().unwrap(),
                poly.iter().map(|p| p[1]).max().unwrap(),
            );
            // Wider slivers: every pixel of the box whose centre is near the chord's line.
            let (dx, dy) = ((end[0] - a[0]) as f64, (end[1] - a[1]) as f64);
            let len = (dx * dx + dy * dy).sqrt().max(1e-9);
            let reach = self.tolerance + 0.75;
            for y in y0..y1 {
                for x in x0..x1 {
                    let (px, py) = (x as f64 + 0.5 - a[0] as f64, y as f64 + 0.5 - a[1] as f64);
                    if (dx * py - dy * px).abs() / len <= reach {
                        candidates.push((x, y));
                    }
                }
            }
        }
        let inside = |x: i32, y: i32| x >= 0 && y >= 0 && x < w && y < h;
        for &(x, y) in &crossed {
            if !inside(x, y) {
                return false; // the sliver would leave the map
            }
            self.sliver.push((y * w + x) as usize);
        }
        for (x, y) in candidates {
            if inside(x, y) && centre_inside(x, y, &poly) && !crossed.contains(&(x, y)) {
                // A free pixel wholly given up: a door or a notch would close, and a
                // start or goal on that free pixel would end up inside the wall.
                return false;
            }
        }
        if self
            .sliver
            .iter()
            .any(|&p| self.blocked[p] != 0 || self.claimed[p])
        {
            return false;
        }
        for &p in &self.sliver {
            self.claimed[p] = true;
        }
        true
    }
}

/// Pixels (x, y) whose open square the segment a→b crosses (exact, integer arithmetic).
fn chord_pixels(a: Lattice, b: Lattice, out: &mut Vec<(i32, i32)>) {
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
                out.push((cx, r as i32));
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
        assert!(o[0].outer.len() >= 2 * n);
        simplify_outlines(&mut o, &b, n, n, 1.0);
        assert!(o[0].outer.len() <= 6, "{:?}", o[0].outer);
    }

    #[test]
    fn a_one_pixel_notch_stays_open() {
        // A wall with a one-pixel notch (a door into nothing, a laser ray): a chord
        // across its mouth would give the notch's pixel up whole. The pixel stays free.
        let (b, w, h) = grid(&["......", "......", "##.###", "######"]);
        let mut o = trace_outlines(&b, w, h);
        simplify_outlines(&mut o, &b, w, h, 1.5);
        let ring = &o[0].outer;
        // Area 12 would be the wall without the notch; a chord may cut off half of it.
        assert!(area2(ring).abs() < 24, "{ring:?} swallowed the notch");
        // Without the notch the top is one straight edge and stays so.
        let (b2, _, _) = grid(&["......", "......", "######", "######"]);
        let mut o2 = trace_outlines(&b2, w, h);
        simplify_outlines(&mut o2, &b2, w, h, 1.5);
        assert_eq!(o2[0].outer.len(), 4);
    }

    #[test]
    fn chord_pixels_are_the_crossed_squares() {
        let mut v = Vec::new();
        chord_pixels([0, 0], [2, 2], &mut v);
        assert_eq!(v, vec![(0, 0), (1, 1)]);
        v.clear();
        chord_pixels([0, 0], [2, 1], &mut v);
        assert_eq!(v, vec![(0, 0), (1, 0)]);
        v.clear();
        chord_pixels([0, 2], [3, 0], &mut v);
        assert_eq!(v, vec![(0, 1), (1, 0), (1, 1), (2, 0)]);
    }
}
