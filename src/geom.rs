//! Geometry kernel: points, polygons and the predicates every stage shares.
//!
//! All orientation decisions go through [`orient`], which is exact (Shewchuk's adaptive
//! predicates via the `robust` crate), so the forbidden-path test cannot be fooled by
//! rounding. Coordinates are pixels, origin top-left, x right, y down; in that frame a
//! positive [`orient`] means `c` lies to the *right* of `a → b` as seen on screen
//! (counter-clockwise in maths axes).
//!
//! ```
//! use turnpath::geom::{orient, pt, Orientation};
//! assert_eq!(orient(pt(0.0, 0.0), pt(1.0, 0.0), pt(0.0, 1.0)), Orientation::CounterClockwise);
//! assert_eq!(orient(pt(0.0, 0.0), pt(1.0, 1.0), pt(2.0, 2.0)), Orientation::Collinear);
//! ```

use nalgebra::{Point2, Vector2};

/// A point in the plane (pixels, y down).
pub type Point = Point2<f64>;
/// A displacement in the plane.
pub type Vector = Vector2<f64>;

/// A polygon as its vertices in order (either orientation), not closed (last ≠ first).
pub type Polygon = Vec<Point>;

/// Shorthand constructor.
#[inline]
pub fn pt(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

/// The sign of the turn a → b → c, computed exactly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Orientation {
    /// Positive signed area in maths axes (x right, y up).
    CounterClockwise,
    Clockwise,
    Collinear,
}

/// Exact orientation of the triple (a, b, c).
#[inline]
pub fn orient(a: Point, b: Point, c: Point) -> Orientation {
    let d = orient_value(a, b, c);
    if d > 0.0 {
        Orientation::CounterClockwise
    } else if d < 0.0 {
        Orientation::Clockwise
    } else {
        Orientation::Collinear
    }
}

/// Exact sign (and approximate magnitude) of the cross product (b − a) × (c − a).
#[inline]
pub fn orient_value(a: Point, b: Point, c: Point) -> f64 {
    robust::orient2d(
        robust::Coord { x: a.x, y: a.y },
        robust::Coord { x: b.x, y: b.y },
        robust::Coord { x: c.x, y: c.y },
    )
}

/// Twice the signed area of a polygon (shoelace); positive for counter-clockwise in maths axes.
pub fn signed_area2(poly: &[Point]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (p, q) = (poly[i], poly[(i + 1) % n]);
            p.x * q.y - q.x * p.y
        })
        .sum()
}

/// Euclidean distance.
#[inline]
pub fn dist(a: Point, b: Point) -> f64 {
    (b - a).norm()
}

/// Distance from `p` to the closed segment `a b`.
pub fn dist_point_segment(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        return dist(p, a);
    }
    let t = ((p - a).dot(&ab) / len2).clamp(0.0, 1.0);
    dist(p, a + ab * t)
}

/// Whether `p` lies on the closed segment `a b` (exact).
pub fn on_segment(p: Point, a: Point, b: Point) -> bool {
    orient(a, b, p) == Orientation::Collinear
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
}

/// Whether the open segments `a b` and `c d` cross at a single point interior to both
/// (a proper crossing; touching at an endpoint or overlapping collinearly is not one).
pub fn segments_cross_properly(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o1 = orient(a, b, c);
    let o2 = orient(a, b, d);
    let o3 = orient(c, d, a);
    let o4 = orient(c, d, b);
    o1 != Orientation::Collinear
        && o2 != Orientation::Collinear
        && o3 != Orientation::Collinear
        && o4 != Orientation::Collinear
        && o1 != o2
        && o3 != o4
}

/// Whether `p` is strictly inside the simple polygon `poly` (boundary excluded), exactly.
pub fn point_strictly_inside(p: Point, poly: &[Point]) -> bool {
    let n = poly.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if on_segment(p, a, b) {
            return false;
        }
        // Half-open rule on y so each crossing counts once.
        if (a.y > p.y) != (b.y > p.y) {
            let o = orient(a, b, p);
            let upward = b.y > a.y;
            if (upward && o == Orientation::CounterClockwise)
                || (!upward && o == Orientation::Clockwise)
            {
                inside = !inside;
            }
        }
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;
    // The same tests run natively and, through wasm-bindgen-test, in the wasm build.
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn orientation_is_exact_near_degeneracy() {
        // Points on the line y = x with coordinates that do not round-trip in binary.
        let a = pt(0.1, 0.1);
        let b = pt(0.3, 0.3);
        let c = pt(0.7, 0.7);
        // The naive determinant can be ±tiny; the exact one says collinear or a definite
        // side, and must agree with itself under argument rotation.
        assert_eq!(orient(a, b, c), orient(b, c, a));
        assert_eq!(orient(a, b, c), orient(c, a, b));
    }

    #[test]
    fn crossing_excludes_touching() {
        let (a, b) = (pt(0.0, 0.0), pt(2.0, 0.0));
        assert!(segments_cross_properly(a, b, pt(1.0, -1.0), pt(1.0, 1.0)));
        assert!(!segments_cross_properly(a, b, pt(1.0, 0.0), pt(1.0, 1.0)));
        assert!(!segments_cross_properly(a, b, pt(1.0, 0.0), pt(3.0, 0.0)));
    }

    #[test]
    fn inside_excludes_boundary() {
        let sq = vec![pt(0.0, 0.0), pt(2.0, 0.0), pt(2.0, 2.0), pt(0.0, 2.0)];
        assert!(point_strictly_inside(pt(1.0, 1.0), &sq));
        assert!(!point_strictly_inside(pt(2.0, 1.0), &sq));
        assert!(!point_strictly_inside(pt(0.0, 0.0), &sq));
        assert!(!point_strictly_inside(pt(3.0, 1.0), &sq));
        let mut rev = sq.clone();
        rev.reverse();
        assert!(point_strictly_inside(pt(1.0, 1.0), &rev));
        assert!(signed_area2(&sq) > 0.0 && signed_area2(&rev) < 0.0);
    }

    #[test]
    fn distance_to_segment() {
        assert_eq!(
            dist_point_segment(pt(1.0, 1.0), pt(0.0, 0.0), pt(2.0, 0.0)),
            1.0
        );
        assert_eq!(
            dist_point_segment(pt(3.0, 0.0), pt(0.0, 0.0), pt(2.0, 0.0)),
            1.0
        );
    }
}
