//! Stage 7: vehicle geometry and the safety band (paper formulas 6–10, "Safety boundary").
//!
//! The minimum turning radius of an Ackermann vehicle is R_min = r·cot(φmax) − 2b
//! (formulas 6–8), the band width L_min = R_min(1 − sin θ) + l·sin θ with
//! l = √(ℓ² + w²)/2 and 2θ the corner's turning angle (formula 10). Each obstacle is offset
//! outward by the margin: edges move out by the margin, corners get a *circumscribed*
//! polygonal arc (a single miter up to [`MITER_STEP`], more vertices past it), so the
//! band never cuts inside the round offset (clearance ≥ margin everywhere) while a path
//! wrapping a corner is at most tan(β/2)/(β/2) − 1 ≈ 2.3 % longer than around the round
//! offset (β = 30°).
//!
//! ```
//! use turnpath::stages::margin::Vehicle;
//! let v = Vehicle { wheelbase_m: 1.5, tread_m: 0.75, max_steer_deg: 25.0,
//!                   length_m: 2.0, width_m: 1.0, turn_angle_deg: 90.0 };
//! assert!((v.r_min_m() - 2.4668).abs() < 1e-4); // the paper's "about 2.4 m"
//! ```

use crate::geom::{Point, Vector};
use crate::Error;

/// Largest corner angle covered by one circumscribed step (radians): a lone miter for
/// corners up to 30°, then one extra vertex per 30°.
pub const MITER_STEP: f64 = std::f64::consts::PI / 6.0;

/// A car-like vehicle (Ackermann steering), metres and degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vehicle {
    /// Wheelbase L, metres.
    pub wheelbase_m: f64,
    /// Tread (track width) W, metres.
    pub tread_m: f64,
    /// Maximum steering angle φmax, degrees.
    pub max_steer_deg: f64,
    /// Vehicle length, metres.
    pub length_m: f64,
    /// Vehicle width, metres.
    pub width_m: f64,
    /// The turning angle 2θ at a corner that the band is sized for (formula 10).
    pub turn_angle_deg: f64,
}

impl Vehicle {
    /// Minimum turning radius R_min = r·cot(φmax) − 2b (formula 7), metres.
    pub fn r_min_m(&self) -> f64 {
        self.wheelbase_m / self.max_steer_deg.to_radians().tan() - self.tread_m
    }

    /// Half the body diagonal l = √(ℓ² + w²)/2 (formula 10), metres.
    pub fn half_diagonal_m(&self) -> f64 {
        (self.length_m * self.length_m + self.width_m * self.width_m).sqrt() / 2.0
    }

    /// Safety band width L_min = R_min(1 − sin θ) + l·sin θ (formula 10), metres.
    pub fn l_min_m(&self) -> f64 {
        let s = (self.turn_angle_deg.to_radians() / 2.0).sin();
        self.r_min_m() * (1.0 - s) + self.half_diagonal_m() * s
    }

    /// Check the numbers make a vehicle; errors name the field.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |field: &str, message: &str| {
            Err(Error::BadScene {
                field: format!("vehicle.{field}"),
                message: message.into(),
            })
        };
        use crate::limits::*;
        for (name, v) in [
            ("wheelbase_m", self.wheelbase_m),
            ("tread_m", self.tread_m),
            ("max_steer_deg", self.max_steer_deg),
            ("length_m", self.length_m),
            ("width_m", self.width_m),
            ("turn_angle_deg", self.turn_angle_deg),
        ] {
            if !v.is_finite() {
                return bad(name, "must be a finite number");
            }
            if v < 0.0 || (v == 0.0 && name != "tread_m") {
                return bad(name, "must be positive");
            }
            let field = format!("vehicle.{name}");
            match name {
                "max_steer_deg" => in_range(v, MIN_STEER_DEG, MAX_STEER_DEG, "°", &field)?,
                "turn_angle_deg" => {
                    in_range(v, MIN_TURN_ANGLE_DEG, MAX_TURN_ANGLE_DEG, "°", &field)?
                }
                "tread_m" if v == 0.0 => {}
                _ => in_range(v, MIN_VEHICLE_M, MAX_VEHICLE_M, "m", &field)?,
            }
        }
        if self.r_min_m() <= 0.0 {
            return bad(
                "tread_m",
                "is so wide that the minimum turning radius r·cot(φmax) − 2b is not positive",
            );
        }
        Ok(())
    }
}

/// Outward offset of a convex polygon (either orientation) by `margin` with circumscribed
/// corners (see the module doc); `margin == 0` returns the polygon unchanged.
pub fn inflate_convex(poly: &[Point], margin: f64) -> Vec<Point> {
    inflate_convex_with_step(poly, margin, MITER_STEP)
}

/// [`inflate_convex`] with a chosen largest corner step (radians); small steps approach the
/// exact round offset (used to check the 3 % bound).
pub fn inflate_convex_with_step(poly: &[Point], margin: f64, step: f64) -> Vec<Point> {
    with_ccw(poly, |p| inflate_convex_ccw(p, margin, step))
}

/// Run an offset written for counter-clockwise polygons on either orientation, giving the
/// result in the input's orientation starting at the first vertex's corner.
fn with_ccw(poly: &[Point], f: impl Fn(&[Point]) -> Vec<Point>) -> Vec<Point> {
    if crate::geom::signed_area2(poly) < 0.0 {
        let rev: Vec<Point> = poly.iter().rev().copied().collect();
        let mut out = f(&rev);
        out.reverse();
        out
    } else {
        f(poly)
    }
}

fn inflate_convex_ccw(poly: &[Point], margin: f64, step: f64) -> Vec<Point> {
    let n = poly.len();
    // Two points (a wall without area) get a band too: a stadium with two half-turns.
    if margin <= 0.0 || n < 2 {
        return poly.to_vec();
    }
    let mut out = Vec::with_capacity(n * 2);
    for i in 0..n {
        let prev = poly[(i + n - 1) % n];
        let v = poly[i];
        let next = poly[(i + 1) % n];
        let n1 = outward_normal(prev, v);
        let n2 = outward_normal(v, next);
        let a1 = n1.y.atan2(n1.x);
        let mut alpha = n2.y.atan2(n2.x) - a1;
        while alpha < 0.0 {
            alpha += 2.0 * std::f64::consts::PI;
        }
        while alpha >= 2.0 * std::f64::consts::PI {
            alpha -= 2.0 * std::f64::consts::PI;
        }
        push_corner_steps(&mut out, v, a1, alpha, margin, step);
    }
    out
}

/// The band around a convex corner at `v` whose outward normal turns by `alpha` from the
/// direction `a1`: the fewest vertices, each step at most `step`, on tangents to the
/// round offset (so the band never cuts inside it).
fn push_corner_steps(out: &mut Vec<Point>, v: Point, a1: f64, alpha: f64, margin: f64, step: f64) {
    let k = ((alpha / step).ceil() as usize).max(1);
    let half = alpha / (2.0 * k as f64);
    // Slightly beyond m / cos(half) so rounding never brings an edge inside the disk.
    let r = margin / half.cos() * (1.0 + 4.0 * f64::EPSILON);
    for j in 0..k {
        let ang = a1 + half * (2 * j + 1) as f64;
        out.push(v + Vector::new(ang.cos(), ang.sin()) * r);
    }
}

/// Raw offset of a simple polygon (either orientation) of any shape: convex corners as in
/// [`inflate_convex`], reflex corners at the meeting point of the offset edge lines. May
/// self-overlap where features are narrower than the band; read it by nonzero winding.
pub fn inflate_simple(poly: &[Point], margin: f64) -> Vec<Point> {
    with_ccw(poly, |p| inflate_simple_ccw(p, margin))
}

fn inflate_simple_ccw(poly: &[Point], margin: f64) -> Vec<Point> {
    let n = poly.len();
    if margin <= 0.0 || n < 3 {
        return poly.to_vec();
    }
    let mut out = Vec::with_capacity(n * 2);
    for i in 0..n {
        let prev = poly[(i + n - 1) % n];
        let v = poly[i];
        let next = poly[(i + 1) % n];
        let n1 = outward_normal(prev, v);
        let n2 = outward_normal(v, next);
        let cross = n1.x * n2.y - n1.y * n2.x;
        if cross > 0.0 {
            let alpha = cross.atan2(n1.dot(&n2));
            push_corner_steps(&mut out, v, n1.y.atan2(n1.x), alpha, margin, MITER_STEP);
        } else {
            // Reflex (or straight) corner: the offset lines meet on the bisector.
            let bis = n1 + n2;
            let c = (1.0 + n1.dot(&n2)) / 2.0;
            if c <= 1e-12 || bis.norm() == 0.0 {
                out.push(v + n1 * margin);
            } else {
                out.push(v + bis.normalize() * (margin / c.sqrt()));
            }
        }
    }
    out
}

/// The band of a simple polygon of any shape as convex pieces whose union is it: the
/// polygon, each edge's outward strip of width `margin`, and at each convex corner the
/// same circumscribed steps as [`inflate_simple`]. A point within `margin` of the polygon
/// is in the polygon, or its nearest boundary point is inside an edge (in that edge's
/// strip) or a convex corner (in that corner's steps): the union is never inside the round
/// offset, and where the raw offset does not overlap itself it is exactly that offset.
/// Two points (a wall without area) give its stadium.
pub fn band_pieces(poly: &[Point], margin: f64) -> Vec<Vec<Point>> {
    if poly.len() < 3 {
        return if margin > 0.0 && poly.len() == 2 {
            vec![inflate_convex(poly, margin)]
        } else {
            Vec::new()
        };
    }
    let p: Vec<Point> = if crate::geom::signed_area2(poly) < 0.0 {
        poly.iter().rev().copied().collect()
    } else {
        poly.to_vec()
    };
    let mut out = vec![p.clone()];
    ring_band(&p, margin, &mut out);
    out
}

/// The band a wall grows into a free room from the room's hole ring (either orientation):
/// the same strips and corner steps as [`band_pieces`], on the room's side of the ring, so
/// the corners that stick into the room get the circumscribed steps. Not the room itself.
pub fn hole_band_pieces(hole: &[Point], margin: f64) -> Vec<Vec<Point>> {
    let mut out = Vec::new();
    if hole.len() < 3 {
        return out;
    }
    // Clockwise in maths axes: the wall is on the left of every edge, the room on the right.
    let h: Vec<Point> = if crate::geom::signed_area2(hole) > 0.0 {
        hole.iter().rev().copied().collect()
    } else {
        hole.to_vec()
    };
    ring_band(&h, margin, &mut out);
    out
}

/// Strips and corner steps on the right of a ring whose region is on its left.
fn ring_band(p: &[Point], margin: f64, out: &mut Vec<Vec<Point>>) {
    if margin <= 0.0 {
        return;
    }
    let n = p.len();
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
        let nb = outward_normal(a, b);
        if nb.norm() == 0.0 {
            continue;
        }
        // Strip, counter-clockwise: a, outward a, outward b, b.
        out.push(vec![a, a + nb * margin, b + nb * margin, b]);
        let prev = p[(i + n - 1) % n];
        let na = outward_normal(prev, a);
        let cross = na.x * nb.y - na.y * nb.x;
        if cross > 0.0 {
            let alpha = cross.atan2(na.dot(&nb));
            let mut fan = vec![a, a + na * margin];
            push_corner_steps(&mut fan, a, na.y.atan2(na.x), alpha, margin, MITER_STEP);
            fan.push(a + nb * margin);
            out.push(fan);
        }
    }
}

/// Unit outward normal of edge a → b of a counter-clockwise polygon (interior on the left).
fn outward_normal(a: Point, b: Point) -> Vector {
    let e = b - a;
    let len = e.norm();
    if len == 0.0 {
        return Vector::new(0.0, 0.0);
    }
    Vector::new(e.y / len, -e.x / len)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{dist_point_segment, pt};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn car() -> Vehicle {
        Vehicle {
            wheelbase_m: 1.5,
            tread_m: 0.75,
            max_steer_deg: 25.0,
            length_m: 2.0,
            width_m: 1.0,
            turn_angle_deg: 90.0,
        }
    }

    #[test]
    fn formula_7_example() {
        // 1.5·cot 25° − 0.75 = 2.4668…; the paper rounds to "about 2.4 m", the spec to 2.47.
        assert!((car().r_min_m() - 2.466_760).abs() < 1e-5);
    }

    #[test]
    fn formula_10_limits() {
        let mut v = car();
        v.turn_angle_deg = 180.0; // θ = 90°: the band is the half diagonal
        assert!((v.l_min_m() - v.half_diagonal_m()).abs() < 1e-12);
        v.turn_angle_deg = 60.0; // sin 30° = 1/2
        assert!((v.l_min_m() - (v.r_min_m() * 0.5 + v.half_diagonal_m() * 0.5)).abs() < 1e-12);
        assert!(v.validate().is_ok());
        v.tread_m = 10.0;
        assert!(v.validate().is_err());
    }

    #[test]
    fn band_clearance_is_at_least_margin() {
        let sq = vec![pt(0.0, 0.0), pt(10.0, 0.0), pt(10.0, 10.0), pt(0.0, 10.0)];
        let out = inflate_convex(&sq, 2.0);
        assert_eq!(out.len(), 4 * 3); // 90° corners: three 30° steps
        for i in 0..out.len() {
            let (a, b) = (out[i], out[(i + 1) % out.len()]);
            for &v in &sq {
                assert!(dist_point_segment(v, a, b) >= 2.0 - 1e-12);
            }
        }
        assert_eq!(inflate_convex(&sq, 0.0), sq);
    }
}
