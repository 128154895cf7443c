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

mod edge_index;
pub mod grid;
mod polygon;
mod sector;
mod segment;
mod sort;
#[cfg(test)]
mod testing;

pub use edge_index::{rings_touch, EdgeIndex, RingRef, EDGE_INDEX_MIN};
pub use polygon::{segment_leaves_hole, Holes, Polygon};
pub use sector::pinch_sector;
pub use segment::{
    into_interior, runs_into_interior, segment_enters_convex, segment_enters_polygon,
    segment_enters_polygon_among, shared_corner, EdgeSet,
};
pub use sort::{
    from_total_order_key, order_by, overlapping_pairs, sort_by_f64_key, sort_u32_pairs,
    total_order_key,
};
#[cfg(test)]
pub(crate) use testing::lcg;

/// A point in the plane (pixels, y down).
pub type Point = Point2<f64>;
/// A displacement in the plane.
pub type Vector = Vector2<f64>;

/// A closed ring: a polygon's boundary as its vertices in order (either orientation), not closed
/// (last ≠ first). A polygon with holes is a [`Polygon`]: an exterior ring and its interior rings.
pub type Ring = Vec<Point>;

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
    /// Negative signed area in maths axes.
    Clockwise,
    /// The three points are on one line.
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
///
/// `robust::orient2d`'s first stage is written out here, inline: the same products, the
/// same error bound, so where it decides it returns the same value `robust` returns; only
/// where it cannot decide is `robust` called (which computes the stage again, then
/// exactly). In the wasm, built for size, the call stayed a call per test: 14 % of a mesh
/// query's time on a 256-cell maze under Node.
#[inline]
pub fn orient_value(a: Point, b: Point, c: Point) -> f64 {
    let detleft = (a.x - c.x) * (b.y - c.y);
    let detright = (a.y - c.y) * (b.x - c.x);
    let det = detleft - detright;
    // robust 1.2's bound (Ozaki et al.'s θ for the one-branch test); its test
    // `det >= bound || -det >= bound` is `|det| >= bound` (the bound is not negative; NaN
    // fails both), in fewer instructions at each of the kernel's many inlined calls.
    let errbound = ORIENT_THETA * (detleft + detright).abs();
    if det.abs() >= errbound {
        return det;
    }
    robust::orient2d(
        robust::Coord { x: a.x, y: a.y },
        robust::Coord { x: b.x, y: b.y },
        robust::Coord { x: c.x, y: c.y },
    )
}

/// The relative error bound of [`orient_value`]'s first stage: `robust::orient2d`'s THETA
/// (a bound a value past it is exact in sign).
const ORIENT_THETA: f64 = 3.3306690621773722e-16;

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

/// The nearest point to `p` on the closed segment `a b` (its projection, clamped).
#[inline]
pub fn nearest_on_segment(p: Point, a: Point, b: Point) -> Point {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        return a;
    }
    a + ab * ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
}

/// Distance from `p` to the closed segment `a b`.
#[inline]
pub fn dist_point_segment(p: Point, a: Point, b: Point) -> f64 {
    dist(p, nearest_on_segment(p, a, b))
}

/// Whether `p` lies on the closed segment `a b` (exact).
#[inline]
pub fn on_segment(p: Point, a: Point, b: Point) -> bool {
    // The box first: it rejects most edges of a polygon without the exact predicate.
    // (p ≥ min(a, b) written as p ≥ a ∨ p ≥ b: in the wasm, f64::min is a call.)
    (p.x >= a.x || p.x >= b.x)
        && (p.x <= a.x || p.x <= b.x)
        && (p.y >= a.y || p.y >= b.y)
        && (p.y <= a.y || p.y <= b.y)
        && orient(a, b, p) == Orientation::Collinear
}

/// Whether the open segments `a b` and `c d` cross at a single point interior to both
/// (a proper crossing; touching at an endpoint or overlapping collinearly is not one).
pub fn segments_cross_properly(a: Point, b: Point, c: Point, d: Point) -> bool {
    // The second pair only when the first straddles (most pairs stop there).
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    if o1 == o2 || o1 == Orientation::Collinear || o2 == Orientation::Collinear {
        return false;
    }
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    o3 != o4 && o3 != Orientation::Collinear && o4 != Orientation::Collinear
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
        inside ^= flips_parity(p, a, b);
    }
    inside
}

/// Whether edge `a b` crosses the ray from `p` towards +x, by the half-open rule on y so
/// that each crossing counts once: one step of [`point_strictly_inside`]'s parity.
pub(crate) fn flips_parity(p: Point, a: Point, b: Point) -> bool {
    if (a.y > p.y) == (b.y > p.y) {
        return false;
    }
    let o = orient(a, b, p);
    let upward = b.y > a.y;
    (upward && o == Orientation::CounterClockwise) || (!upward && o == Orientation::Clockwise)
}

/// Axis-aligned bounding box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bbox {
    /// Smallest x (pixel-area frame).
    pub min_x: f64,
    /// Smallest y.
    pub min_y: f64,
    /// Largest x.
    pub max_x: f64,
    /// Largest y.
    pub max_y: f64,
}

impl Bbox {
    /// The box around some points (an empty slice gives an inverted, empty box).
    #[inline]
    pub fn of(points: &[Point]) -> Bbox {
        let mut b = Bbox {
            min_x: f64::INFINITY,
            min_y: f64::INFINITY,
            max_x: f64::NEG_INFINITY,
            max_y: f64::NEG_INFINITY,
        };
        // Comparisons rather than f64::min/max (calls in the wasm); NaN is skipped alike.
        for p in points {
            if p.x < b.min_x {
                b.min_x = p.x;
            }
            if p.y < b.min_y {
                b.min_y = p.y;
            }
            if p.x > b.max_x {
                b.max_x = p.x;
            }
            if p.y > b.max_y {
                b.max_y = p.y;
            }
        }
        b
    }

    /// Whether the closed box holds `p` (exact).
    #[inline]
    pub fn contains(&self, p: Point) -> bool {
        p.x >= self.min_x && p.x <= self.max_x && p.y >= self.min_y && p.y <= self.max_y
    }

    /// Its four corners, counter-clockwise in maths axes from (min_x, min_y).
    pub fn corners(&self) -> [Point; 4] {
        [
            Point::new(self.min_x, self.min_y),
            Point::new(self.max_x, self.min_y),
            Point::new(self.max_x, self.max_y),
            Point::new(self.min_x, self.max_y),
        ]
    }

    /// The distance from `p` to the closed box (0 inside it); float.
    pub fn distance_to(&self, p: Point) -> f64 {
        let dx = (self.min_x - p.x).max(p.x - self.max_x).max(0.0);
        let dy = (self.min_y - p.y).max(p.y - self.max_y).max(0.0);
        dx.hypot(dy)
    }

    /// Whether two closed boxes share a point.
    #[inline]
    pub fn overlaps(&self, o: &Bbox) -> bool {
        self.min_x <= o.max_x
            && o.min_x <= self.max_x
            && self.min_y <= o.max_y
            && o.min_y <= self.max_y
    }

    /// Whether the closed segment a–b shares a point with this closed box (exact: the
    /// boxes overlap and the box's corners are not all strictly on one side of the line).
    /// The overlap is tested inline (most callers' segments miss the box), the line after.
    #[inline]
    pub fn meets_segment(&self, a: Point, b: Point) -> bool {
        (a.x >= self.min_x || b.x >= self.min_x)
            && (a.x <= self.max_x || b.x <= self.max_x)
            && (a.y >= self.min_y || b.y >= self.min_y)
            && (a.y <= self.max_y || b.y <= self.max_y)
            && self.straddled_by_line(a, b)
    }

    /// Whether the line through a and b leaves the box's corners on both sides (or runs
    /// through one).
    #[inline(never)]
    fn straddled_by_line(&self, a: Point, b: Point) -> bool {
        let corners = [
            Point::new(self.min_x, self.min_y),
            Point::new(self.max_x, self.min_y),
            Point::new(self.max_x, self.max_y),
            Point::new(self.min_x, self.max_y),
        ];
        let side = |c: &Point| orient(a, b, *c);
        let first = side(&corners[0]);
        first == Orientation::Collinear || corners[1..].iter().any(|c| side(c) != first)
    }
}

/// Convex hull (Andrew's monotone chain) with exact turns, counter-clockwise in maths axes
/// (positive [`signed_area2`]), collinear and repeated points dropped. Fewer than 3
/// non-collinear points give the distinct extreme points only.
pub fn convex_hull(points: &[Point]) -> Ring {
    let mut pts: Vec<Point> = points.to_vec();
    // By x, then y: two stable passes of the one shared sort (see `order_by`).
    sort_by_f64_key(&mut pts, |p| p.y);
    sort_by_f64_key(&mut pts, |p| p.x);
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut hull: Vec<Point> = Vec::with_capacity(pts.len() + 1);
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &Point>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && orient(hull[hull.len() - 2], hull[hull.len() - 1], p)
                    != Orientation::CounterClockwise
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// Whether the closed segments `a b` and `c d` share at least one point (exact).
pub fn segments_intersect(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o1 = orient(a, b, c);
    let o2 = orient(a, b, d);
    let o3 = orient(c, d, a);
    let o4 = orient(c, d, b);
    // Different sides on both (a collinear one counts as different): they meet.
    if o1 != o2 && o3 != o4 {
        return true;
    }
    on_segment(c, a, b) || on_segment(d, a, b) || on_segment(a, c, d) || on_segment(b, c, d)
}

/// The point where the lines through `a b` and `c d` meet (rounded; `None` if parallel).
pub fn line_intersection(a: Point, b: Point, c: Point, d: Point) -> Option<Point> {
    let r = b - a;
    let s = d - c;
    let den = r.x * s.y - r.y * s.x;
    if den == 0.0 {
        return None;
    }
    let t = ((c - a).x * s.y - (c - a).y * s.x) / den;
    Some(a + r * t)
}

/// Winding number of the closed polygon around `p` (exact turns; 0 outside). Points on
/// the boundary get an arbitrary value: test [`on_boundary`] first.
pub fn winding_number(p: Point, poly: &[Point]) -> i32 {
    let n = poly.len();
    let mut w = 0;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if a.y <= p.y {
            if b.y > p.y && orient(a, b, p) == Orientation::CounterClockwise {
                w += 1;
            }
        } else if b.y <= p.y && orient(a, b, p) == Orientation::Clockwise {
            w -= 1;
        }
    }
    w
}

/// Whether `p` lies on the polygon's boundary (exact).
pub fn on_boundary(p: Point, poly: &[Point]) -> bool {
    let n = poly.len();
    (0..n).any(|i| on_segment(p, poly[i], poly[(i + 1) % n]))
}

/// Whether `p` is strictly inside the region a (possibly self-overlapping) closed
/// polygon covers under the nonzero-winding rule, boundary excluded.
pub fn point_strictly_inside_nonzero(p: Point, poly: &[Point]) -> bool {
    !on_boundary(p, poly) && winding_number(p, poly) != 0
}

/// Whether a polygon is simple: no two edges meet except neighbours at their shared
/// vertex (exact; sweep over x, so only nearby edge pairs are tested).
pub fn is_simple(poly: &[Point]) -> bool {
    let n = poly.len();
    if n < 3 {
        return false;
    }
    let boxes: Vec<Bbox> = (0..n)
        .map(|i| Bbox::of(&[poly[i], poly[(i + 1) % n]]))
        .collect();
    let mut simple = true;
    overlapping_pairs(&boxes, &mut |i, j| {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let (c, d) = (poly[j], poly[(j + 1) % n]);
        let adjacent = (i + 1) % n == j || (j + 1) % n == i;
        simple = if !adjacent {
            !segments_intersect(a, b, c, d)
        } else {
            // Neighbours share one vertex; they must not fold back along each other.
            let (shared, x, y) = if (i + 1) % n == j {
                (b, a, d)
            } else {
                (a, b, c)
            };
            orient(x, shared, y) != Orientation::Collinear || (x - shared).dot(&(y - shared)) <= 0.0
        };
        simple
    });
    simple
}

/// Whether two closed convex polygons share a point (exact).
pub fn convex_polygons_touch(a: &[Point], b: &[Point]) -> bool {
    let (na, nb) = (a.len(), b.len());
    for i in 0..na {
        for j in 0..nb {
            if segments_intersect(a[i], a[(i + 1) % na], b[j], b[(j + 1) % nb]) {
                return true;
            }
        }
    }
    // No boundary contact: touching only if one lies inside the other.
    (!a.is_empty() && point_strictly_inside(a[0], b))
        || (!b.is_empty() && point_strictly_inside(b[0], a))
}

/// Distance between two closed segments.
pub fn dist_segment_segment(a: Point, b: Point, c: Point, d: Point) -> f64 {
    if segments_intersect(a, b, c, d) {
        return 0.0;
    }
    dist_point_segment(a, c, d)
        .min(dist_point_segment(b, c, d))
        .min(dist_point_segment(c, a, b))
        .min(dist_point_segment(d, a, b))
}

#[cfg(test)]
mod tests {

    #[test]
    fn one_sort_is_stable_and_negated_keys_reverse_it() {
        let mut v = vec![(3.0, 'a'), (1.0, 'b'), (3.0, 'c'), (-0.0, 'd'), (0.0, 'e')];
        sort_by_f64_key(&mut v, |x| x.0);
        let names: String = v.iter().map(|x| x.1).collect();
        assert_eq!(names, "debac"); // -0 before 0, equal keys in their order
        sort_by_f64_key(&mut v, |x| -x.0);
        let names: String = v.iter().map(|x| x.1).collect();
        assert_eq!(names, "acbed");
        // Longer lists (every cycle shape of the in-place permutation), with owned
        // elements, against the standard library's stable sort.
        let mut key = small_ints(7, 9);
        for n in [0, 1, 2, 5, 40, 300] {
            let mut v: Vec<(f64, String)> = (0..n).map(|i| (key(), i.to_string())).collect();
            let mut want = v.clone();
            want.sort_by(|a, b| a.0.total_cmp(&b.0));
            sort_by_f64_key(&mut v, |x| x.0);
            assert_eq!(v, want, "{n} elements");
        }
    }

    #[test]
    fn total_order_keys_order_as_total_cmp() {
        // Every kind of f64 (both zeros and NaNs, subnormals, infinities) in both orders.
        let xs = [
            f64::NAN,
            -f64::NAN,
            f64::NEG_INFINITY,
            -1e300,
            -1.5,
            -f64::MIN_POSITIVE / 4.0,
            -0.0,
            0.0,
            f64::MIN_POSITIVE / 4.0,
            2.0,
            1e300,
            f64::INFINITY,
        ];
        for a in xs {
            for b in xs {
                let key = total_order_key(a).cmp(&total_order_key(b));
                assert_eq!(key, a.total_cmp(&b), "{a:?} against {b:?}");
            }
            // The inverse reads the same bits back (NaN payloads and −0 included).
            assert_eq!(
                from_total_order_key(total_order_key(a)).to_bits(),
                a.to_bits()
            );
        }
    }

    #[test]
    fn u32_pairs_sort_first_then_second() {
        let mut next = lcg(11);
        let mut v: Vec<[u32; 2]> = (0..200)
            .map(|_| [next(5) as u32, [0, 7, u32::MAX][next(3) as usize]])
            .collect();
        let mut want = v.clone();
        want.sort();
        sort_u32_pairs(&mut v);
        assert_eq!(v, want);
    }

    /// Pseudo-random integers in [0, n) as f64.
    fn small_ints(seed: u64, n: u64) -> impl FnMut() -> f64 {
        let mut next = lcg(seed);
        move || next(n) as f64
    }

    #[test]
    fn a_segment_meets_a_box_as_it_meets_its_sides_or_lies_inside() {
        // Small integer coordinates, so segments touch corners and run along sides;
        // the oracle: an end inside the closed box, or a crossing with one of its sides.
        let mut next = small_ints(11, 9);
        let bx = Bbox {
            min_x: 3.0,
            min_y: 2.0,
            max_x: 5.0,
            max_y: 6.0,
        };
        let c = [pt(3.0, 2.0), pt(5.0, 2.0), pt(5.0, 6.0), pt(3.0, 6.0)];
        let inside = |p: Point| p.x >= 3.0 && p.x <= 5.0 && p.y >= 2.0 && p.y <= 6.0;
        let mut met = 0;
        for _ in 0..4000 {
            let (a, b) = (pt(next(), next()), pt(next(), next()));
            let oracle = inside(a)
                || inside(b)
                || (0..4).any(|i| segments_intersect(a, b, c[i], c[(i + 1) % 4]));
            assert_eq!(bx.meets_segment(a, b), oracle, "{a:?} {b:?}");
            met += oracle as usize;
        }
        assert!(met > 500 && met < 3500, "{met}");
        // Through a corner, and a hair below it (the same diagonal shifted down): the
        // boxes overlap both times, only the first meets.
        assert!(bx.meets_segment(pt(4.0, 1.0), pt(6.0, 3.0)));
        assert!(!bx.meets_segment(pt(4.0, 1.0 - 1e-9), pt(6.0, 3.0 - 1e-9)));
    }

    #[test]
    fn overlapping_pairs_are_every_overlapping_pair_once() {
        // Boxes on a small grid, so many touch exactly; brute force is the oracle.
        let mut next = small_ints(7, 12);
        let boxes: Vec<Bbox> = (0..60)
            .map(|_| {
                let (x, y, w, h) = (next(), next(), next() / 3.0, next() / 3.0);
                Bbox {
                    min_x: x,
                    min_y: y,
                    max_x: x + w,
                    max_y: y + h,
                }
            })
            .collect();
        let mut got = Vec::new();
        overlapping_pairs(&boxes, &mut |i, j| {
            got.push((i.min(j), i.max(j)));
            true
        });
        got.sort_unstable();
        let want: Vec<(usize, usize)> = (0..boxes.len())
            .flat_map(|i| (i + 1..boxes.len()).map(move |j| (i, j)))
            .filter(|&(i, j)| boxes[i].overlaps(&boxes[j]))
            .collect();
        assert_eq!(got, want);
        // Returning false stops at the first pair.
        let mut n = 0;
        overlapping_pairs(&boxes, &mut |_, _| {
            n += 1;
            false
        });
        assert_eq!(n, 1);
    }

    #[test]
    fn concave_test_is_exact_next_to_an_edge() {
        // A start an ulp outside a star's edge (its rounded midpoint), to the edge's end:
        // the piece runs just outside; its own midpoint would round inside.
        let q = vec![
            pt(51.682854784790464, 96.98924826128996),
            pt(48.23773907764127, 94.13041648826632),
            pt(43.76099078633128, 94.15200533604862),
            pt(46.61982255935491, 90.70688962889942),
            pt(46.59823371157262, 86.23014133758943),
            pt(50.04334941872181, 89.08897311061307),
            pt(54.520097710031806, 89.06738426283077),
            pt(51.661265937008174, 92.51249996997996),
        ];
        let s = pt((q[0].x + q[1].x) / 2.0, (q[0].y + q[1].y) / 2.0);
        assert_eq!(orient(q[0], q[1], s), Orientation::Clockwise); // outside, barely
        assert!(!segment_enters_polygon(s, q[0], &q));
        assert!(!segment_enters_polygon(s, q[1], &q));
        // From the tip straight through the star's middle: inside.
        assert!(segment_enters_polygon(q[0], q[4], &q));
        // Either orientation gives the same answers.
        let r: Vec<Point> = q.iter().rev().copied().collect();
        assert!(!segment_enters_polygon(s, q[0], &r));
        assert!(segment_enters_polygon(q[0], q[4], &r));
    }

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

// Native only: proptest is not a wasm32 dev-dependency.
#[cfg(all(test, not(target_arch = "wasm32")))]
mod orient_props {
    use super::*;
    use proptest::prelude::*;

    /// `robust::orient2d` itself: the exact kernel [`orient_value`]'s inline first stage
    /// must agree with.
    fn exact(a: Point, b: Point, c: Point) -> f64 {
        let k = |p: Point| robust::Coord { x: p.x, y: p.y };
        robust::orient2d(k(a), k(b), k(c))
    }

    /// `p` moved by `n` ulps in x and `m` in y (towards +∞ for positive counts).
    fn ulps(p: Point, n: i64, m: i64) -> Point {
        let step = |v: f64, k: i64| {
            let mut v = v;
            for _ in 0..k.unsigned_abs() {
                v = if k > 0 { v.next_up() } else { v.next_down() };
            }
            v
        };
        pt(step(p.x, n), step(p.y, m))
    }

    fn coord() -> impl Strategy<Value = f64> {
        prop_oneof![
            -1e3f64..1e3,
            // A map's whole and half cells.
            (-2048i32..2048).prop_map(|v| v as f64 / 2.0),
            -1e-6f64..1e-6,
            -1e12f64..1e12,
        ]
    }

    fn point() -> impl Strategy<Value = Point> {
        (coord(), coord()).prop_map(|(x, y)| pt(x, y))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        /// Any three points: the same value, bit for bit.
        #[test]
        fn orient_value_is_robusts_on_any_points(a in point(), b in point(), c in point()) {
            prop_assert_eq!(orient_value(a, b, c).to_bits(), exact(a, b, c).to_bits());
        }

        /// Nearly collinear points, where the first stage cannot decide: c on the line a b
        /// (rounded), moved a few ulps, and a point of the line far past the segment.
        #[test]
        fn orient_value_is_robusts_near_a_line(
            a in point(),
            b in point(),
            t in -3.0f64..4.0,
            (n, m) in (-3i64..4, -3i64..4),
        ) {
            let c = ulps(a + (b - a) * t, n, m);
            prop_assert_eq!(orient_value(a, b, c).to_bits(), exact(a, b, c).to_bits());
            prop_assert_eq!(orient(a, b, c), orient(b, c, a));
            prop_assert_eq!(orient_value(c, a, b).to_bits(), exact(c, a, b).to_bits());
        }
    }
}
