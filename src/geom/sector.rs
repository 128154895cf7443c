//! The one rule for an end placed exactly at a pinch point (README, "Touching is closed"):
//! which of the free sectors round the point it stands in. The union stage closes every
//! other sector there ([`crate::stages::union`]: the exact and query graphs, and a banded
//! mesh, read its rings) and the mesh of the scene's own rings keeps only that sector's
//! triangles for the end ([`crate::stages::mesh::NavMesh::locate_end`]), so the planners
//! answer alike (issue 25).
//!
//! The rule is the widest sector, ties broken by a fixed order of the sectors' first rays;
//! both are decided exactly and read only the rays' directions (not where along them the
//! given points lie, nor the order the sectors come in), so two callers that see the same
//! blocked region round the point pick the same sector.
//!
//! ```
//! use turnpath::geom::{pinch_sector, pt};
//! // Free 90° to the upper right and 180° on the left (maths axes): the left one.
//! let x = pt(0.0, 0.0);
//! let right = [pt(1.0, 0.0), pt(0.0, 1.0)];
//! let left = [pt(0.0, 2.0), pt(0.0, -3.0)];
//! assert_eq!(pinch_sector(x, &[right, left]), Some(1));
//! ```

use super::{orient, Orientation, Point};
use std::cmp::Ordering;

/// The sector of `sectors` an end placed at `x` stands in, when the free directions at `x`
/// form these sectors (a pinch point: two or more). Sector `[a, b]` is the open sector swept
/// counter-clockwise in maths axes (clockwise on a y-down screen) from the ray x → a to the
/// ray x → b; the sectors are disjoint. The widest; of equally wide ones the one whose first
/// ray (x → a) comes first counter-clockwise from the +x direction, a ray along +x first. (On
/// a grid map's diagonal pinch, two 90° sectors, that is the free cell below the point as
/// drawn, y down.) Exact (see the module doc); `None` when `sectors` is empty.
pub fn pinch_sector(x: Point, sectors: &[[Point; 2]]) -> Option<usize> {
    (0..sectors.len()).min_by(|&i, &j| {
        let (s, t) = (sectors[i], sectors[j]);
        // The wider first, then the first ray's angle.
        width_cmp(x, t, s).then_with(|| ray_cmp(x, s[0], t[0]))
    })
}

/// How sector `s` at `x` compares with sector `t` by width (exact).
fn width_cmp(x: Point, s: [Point; 2], t: [Point; 2]) -> Ordering {
    let (ks, kt) = (class(x, s), class(x, t));
    if ks != kt || ks % 2 == 1 {
        return ks.cmp(&kt);
    }
    // Both in (0, π) or both in (π, 2π): there the cotangent d / c (dot over cross of the
    // rays) falls as the width grows, so s is the wider when d_s / c_s < d_t / c_t, that is
    // (c_s c_t > 0) when d_t c_s − d_s c_t > 0.
    let ((ds, cs), (dt, ct)) = (dot_cross(x, s), dot_cross(x, t));
    let mut diff = Exact::default();
    for &a in &dt.0 {
        for &b in &cs.0 {
            diff.add_product(a, b);
        }
    }
    for &a in &ds.0 {
        for &b in &ct.0 {
            diff.add_product(-a, b);
        }
    }
    diff.sign()
}

/// The width class of sector `[a, b]` at `x`: 0 in (0, π), 1 exactly π, 2 in (π, 2π), 3 a
/// full turn (both rays one).
fn class(x: Point, [a, b]: [Point; 2]) -> u8 {
    match orient(x, a, b) {
        Orientation::CounterClockwise => 0,
        Orientation::Clockwise => 2,
        Orientation::Collinear => {
            // One ray when both coordinates' differences have the same signs.
            let same = |p: f64, q: f64, o: f64| p.partial_cmp(&o) == q.partial_cmp(&o);
            if same(a.x, b.x, x.x) && same(a.y, b.y, x.y) {
                3
            } else {
                1
            }
        }
    }
}

/// How the ray x → a compares with x → b by angle counter-clockwise from +x, in [0, 2π)
/// (exact: the half-plane, then the turn between them).
fn ray_cmp(x: Point, a: Point, b: Point) -> Ordering {
    // 0: angle in [0, π) (above the line through x, or along +x); 1: [π, 2π).
    let half = |p: Point| u8::from(!(p.y > x.y || (p.y == x.y && p.x > x.x)));
    half(a).cmp(&half(b)).then(match orient(x, a, b) {
        Orientation::CounterClockwise => Ordering::Less,
        Orientation::Clockwise => Ordering::Greater,
        Orientation::Collinear => Ordering::Equal,
    })
}

/// The dot and cross products of the rays x → a and x → b, exactly.
fn dot_cross(x: Point, [a, b]: [Point; 2]) -> (Exact, Exact) {
    // Each difference as its two terms, each product of them exact.
    let (u, v) = ([(a.x, a.y), (-x.x, -x.y)], [(b.x, b.y), (-x.x, -x.y)]);
    let (mut dot, mut cross) = (Exact::default(), Exact::default());
    for &(ux, uy) in &u {
        for &(vx, vy) in &v {
            dot.add_product(ux, vx);
            dot.add_product(uy, vy);
            cross.add_product(ux, vy);
            cross.add_product(-uy, vx);
        }
    }
    (dot, cross)
}

/// A sum of `f64` terms held exactly: a nonoverlapping expansion, smallest component first,
/// no zero components (Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast
/// Robust Geometric Predicates", 1997). Exact while no product underflows or overflows: the
/// numeric contract ([`crate::limits`]) keeps the coordinates' fourth powers far inside.
#[derive(Default)]
struct Exact(Vec<f64>);

impl Exact {
    /// Add `b` (Grow-Expansion with zero elimination).
    fn add(&mut self, mut b: f64) {
        let mut out = Vec::with_capacity(self.0.len() + 1);
        for &e in &self.0 {
            let (s, err) = two_sum(b, e);
            if err != 0.0 {
                out.push(err);
            }
            b = s;
        }
        if b != 0.0 {
            out.push(b);
        }
        self.0 = out;
    }

    /// Add the product `a b`.
    fn add_product(&mut self, a: f64, b: f64) {
        let (p, err) = two_product(a, b);
        self.add(err);
        self.add(p);
    }

    /// The sum's sign: its largest component's.
    fn sign(&self) -> Ordering {
        self.0.last().map_or(Ordering::Equal, |v| v.total_cmp(&0.0))
    }
}

/// `a + b` as the rounded sum and its error (Knuth's Two-Sum).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bv = s - a;
    (s, (a - (s - bv)) + (b - bv))
}

/// `a b` as the rounded product and its error (Dekker's split: no fused multiply-add,
/// which the wasm build would call in software).
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let err = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
    (p, err)
}

/// `a` as two halves of 26 bits each, `a = hi + lo`.
fn split(a: f64) -> (f64, f64) {
    const SPLITTER: f64 = 134_217_729.0; // 2^27 + 1
    let c = SPLITTER * a;
    let hi = c - (c - a);
    (hi, a - hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{lcg, pt};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn the_widest_sector_wins_in_any_order_and_at_any_point_along_its_rays() {
        // Blocked: a 45° wedge (0° to 45°) and one round 180° (from 166° to 194°); free:
        // 45° → 166° (121°) and 194° → 360° (166°).
        let x = pt(3.0, -2.0);
        let at = |dx: f64, dy: f64| pt(x.x + dx, x.y + dy);
        let upper = [at(4.0, 4.0), at(-4.0, 1.0)];
        let lower = [at(-4.0, -1.0), at(4.0, 0.0)];
        assert_eq!(pinch_sector(x, &[upper, lower]), Some(1));
        assert_eq!(pinch_sector(x, &[lower, upper]), Some(0));
        // Other points on the same rays: the same answer.
        let far = [at(-12.0, -3.0), at(8.0, 0.0)];
        assert_eq!(pinch_sector(x, &[upper, far]), Some(1));
        assert_eq!(pinch_sector(x, &[]), None);
        // A reflex sector beats any narrower one; a straight one a sharper one.
        let reflex = [at(0.0, 1.0), at(1.0, 0.5)];
        let straight = [at(1.0, 0.0), at(-5.0, 0.0)];
        assert_eq!(pinch_sector(x, &[straight, reflex]), Some(1));
        assert_eq!(pinch_sector(x, &[upper, straight]), Some(1));
    }

    #[test]
    fn equal_sectors_go_to_the_first_ray_counter_clockwise_from_plus_x() {
        // A grid's diagonal pinches at (2, 2), y down. Cells (0, 0) and (1, 1) blocked:
        // free are cell (1, 0) (from ray (0, −1) to (1, 0)) and cell (0, 1) (from ray (0, 1)
        // to (−1, 0)); the first rays' angles are 270° and 90°: cell (0, 1), below.
        let x = pt(2.0, 2.0);
        let cell_10 = [pt(2.0, 0.0), pt(4.0, 2.0)];
        let cell_01 = [pt(2.0, 4.0), pt(0.0, 2.0)];
        assert_eq!(pinch_sector(x, &[cell_10, cell_01]), Some(1));
        assert_eq!(pinch_sector(x, &[cell_01, cell_10]), Some(0));
        // Cells (1, 0) and (0, 1) blocked: free (0, 0) (first ray at 180°) and (1, 1)
        // (first ray along +x, 0°): cell (1, 1), below.
        let cell_00 = [pt(0.0, 2.0), pt(2.0, 0.0)];
        let cell_11 = [pt(4.0, 2.0), pt(2.0, 4.0)];
        assert_eq!(pinch_sector(x, &[cell_00, cell_11]), Some(1));
        assert_eq!(pinch_sector(x, &[cell_11, cell_00]), Some(0));
        // Equal slanted sectors (one the other turned by 90°, its points scaled): a tie,
        // which f64 angles would break by rounding.
        let s = [pt(1.0, 0.0), pt(3.0, 1.0)];
        let t = [pt(0.0, 3.0), pt(-3.0, 9.0)];
        let o = pt(0.0, 0.0);
        assert_eq!(width_cmp(o, s, t), Ordering::Equal);
        assert_eq!(pinch_sector(o, &[t, s]), Some(1));
    }

    #[test]
    fn widths_compare_exactly_where_their_products_need_more_than_53_bits() {
        // Integer points to ±2^28: the exact comparison against i128 arithmetic, with
        // near-ties made by nudging one point by 1.
        let mut next = lcg(25);
        let mut r = || next(1 << 29) as i64 - (1 << 28);
        let cot = |x: [i64; 2], a: [i64; 2], b: [i64; 2]| {
            let (u, v) = ([a[0] - x[0], a[1] - x[1]], [b[0] - x[0], b[1] - x[1]]);
            let d = u[0] as i128 * v[0] as i128 + u[1] as i128 * v[1] as i128;
            let c = u[0] as i128 * v[1] as i128 - u[1] as i128 * v[0] as i128;
            (d, c)
        };
        let p = |q: [i64; 2]| pt(q[0] as f64, q[1] as f64);
        let mut checked = 0;
        for k in 0..4000 {
            let x = [r(), r()];
            let (a, b, c) = ([r(), r()], [r(), r()], [r(), r()]);
            // Sector t shares s's first ray turned half way round (−(a − x)), and ends
            // near b's mirror image, so the two widths are close.
            let mirror = |q: [i64; 2]| [2 * x[0] - q[0], 2 * x[1] - q[1]];
            let d = if k % 2 == 0 { mirror(b) } else { c };
            let e = [d[0] + (k as i64 % 3) - 1, d[1]];
            let (s, t) = ([a, b], [mirror(a), e]);
            let ((ds, cs), (dt, ct)) = (cot(x, s[0], s[1]), cot(x, t[0], t[1]));
            if cs == 0 || ct == 0 || (cs > 0) != (ct > 0) {
                continue;
            }
            // Within one class: s wider when d_t c_s − d_s c_t > 0 (see `width_cmp`).
            let want = (dt * cs).cmp(&(ds * ct));
            let got = width_cmp(p(x), s.map(p), t.map(p));
            assert_eq!(got, want, "{x:?} {s:?} {t:?}");
            checked += 1;
        }
        assert!(checked > 1000, "{checked}");
    }
}
