//! The numeric contract: the one place that says which numbers the planner accepts.
//!
//! Every predicate in [`crate::geom`] is exact on any finite `f64`, but the planner also
//! *computes* points (band offsets, union crossings, lengths) and squares differences of
//! coordinates. Far out (|x| ≳ 1e154) those squares overflow; very near zero (|x| ≲ 1e-154)
//! they underflow to 0, and an obstacle then looks empty or everything looks walled in.
//! Within the ranges below every computed point stays below ~10⁷ in magnitude and every
//! nonzero difference of coordinates above ~10⁻²², so their squares (10⁻⁴⁴ … 10¹⁴) never
//! overflow or underflow: every test stays exact, or the input is refused, naming the field.
//!
//! Coordinates are in the pixel-area frame (pixel i covers [i, i+1], y down unless a map
//! says y up). The scene reader ([`crate::scene::Scene::from_json`] and
//! [`crate::scene::Scene::validate`]), the share-link decoder (which calls `validate`) and
//! the vehicle check ([`crate::stages::margin::Vehicle::validate`]) all use these; a front
//! end that wants to refuse early calls [`check_coordinate`], [`check_margin`] and
//! [`check_scale`] (each returns the message for the field it is given).

use crate::Error;

/// Largest coordinate magnitude (pixels): start, goal, obstacle vertices, width, height.
pub const MAX_COORDINATE_PX: f64 = 1_000_000.0;
/// Smallest nonzero coordinate magnitude (pixels): the coordinate quantum. Nonzero
/// coordinates nearer zero than this are refused (differences of coordinates then stay
/// far above the underflow range of their squares).
pub const MIN_COORDINATE_PX: f64 = 1e-6;
/// Largest safety band (pixels), given or derived from the vehicle and scale.
pub const MAX_MARGIN_PX: f64 = 1_000_000.0;
/// Smallest nonzero safety band (pixels): a thinner one would round to the obstacle
/// itself while its corner steps still count as vertices.
pub const MIN_MARGIN_PX: f64 = 1e-6;
/// Vehicle lengths (wheelbase, length, width; the tread may also be 0), metres.
pub const MIN_VEHICLE_M: f64 = 1e-3;
/// Largest vehicle length, metres.
pub const MAX_VEHICLE_M: f64 = 1_000.0;
/// Maximum steering angle φmax, degrees (closed range).
pub const MIN_STEER_DEG: f64 = 0.1;
/// Largest maximum steering angle, degrees.
pub const MAX_STEER_DEG: f64 = 89.0;
/// The corner turning angle 2θ the band is sized for, degrees (closed range).
pub const MIN_TURN_ANGLE_DEG: f64 = 0.1;
/// Largest corner turning angle, degrees.
pub const MAX_TURN_ANGLE_DEG: f64 = 180.0;
/// Scale, metres per pixel (closed range).
pub const MIN_SCALE_M_PER_PX: f64 = 1e-6;
/// Largest scale, metres per pixel.
pub const MAX_SCALE_M_PER_PX: f64 = 1_000.0;

/// Numbers in messages as in JSON: `1e300`, not 301 digits.
fn num(x: f64) -> String {
    crate::num::json_num(x)
}

fn bad(field: &str, message: String) -> Error {
    Error::BadScene {
        field: field.into(),
        message,
    }
}

/// Whether [`check_coordinate`] accepts `x`, without naming a field (a scene checks every
/// vertex; the field's name is formatted only for one that fails).
pub fn coordinate_in_range(x: f64) -> bool {
    x.is_finite() && x.abs() <= MAX_COORDINATE_PX && (x == 0.0 || x.abs() >= MIN_COORDINATE_PX)
}

/// A coordinate: finite, |x| ≤ [`MAX_COORDINATE_PX`], 0 or |x| ≥ [`MIN_COORDINATE_PX`].
pub fn check_coordinate(x: f64, field: &str) -> Result<(), Error> {
    if !x.is_finite() {
        return Err(bad(field, "must be finite numbers".into()));
    }
    if x.abs() > MAX_COORDINATE_PX {
        return Err(bad(
            field,
            format!(
                "{} is beyond ±{MAX_COORDINATE_PX} px, the largest coordinate turnpath plans on",
                num(x)
            ),
        ));
    }
    if x != 0.0 && x.abs() < MIN_COORDINATE_PX {
        return Err(bad(
            field,
            format!(
                "{} is nearer zero than {MIN_COORDINATE_PX} px (the coordinate quantum): use 0 or scale the map up",
                num(x)
            ),
        ));
    }
    Ok(())
}

/// A safety band in pixels: 0 or within [[`MIN_MARGIN_PX`], [`MAX_MARGIN_PX`]].
pub fn check_margin(m: f64, field: &str) -> Result<(), Error> {
    if !m.is_finite() || m < 0.0 {
        return Err(bad(field, "must be a finite number ≥ 0".into()));
    }
    if m > MAX_MARGIN_PX {
        return Err(bad(
            field,
            format!(
                "{} px is wider than the largest safety band, {MAX_MARGIN_PX} px",
                num(m)
            ),
        ));
    }
    if m != 0.0 && m < MIN_MARGIN_PX {
        return Err(bad(
            field,
            format!(
                "{} px is thinner than {MIN_MARGIN_PX} px: use 0 for no band",
                num(m)
            ),
        ));
    }
    Ok(())
}

/// A scale in metres per pixel, within [[`MIN_SCALE_M_PER_PX`], [`MAX_SCALE_M_PER_PX`]].
pub fn check_scale(s: f64, field: &str) -> Result<(), Error> {
    if !s.is_finite() || s <= 0.0 {
        return Err(bad(field, "must be positive (metres per pixel)".into()));
    }
    in_range(s, MIN_SCALE_M_PER_PX, MAX_SCALE_M_PER_PX, "m/px", field)
}

/// `x` within the closed range [lo, hi] (in `unit`), else an error naming `field`.
pub fn in_range(x: f64, lo: f64, hi: f64, unit: &str, field: &str) -> Result<(), Error> {
    if !x.is_finite() {
        return Err(bad(field, "must be a finite number".into()));
    }
    if x < lo || x > hi {
        return Err(bad(
            field,
            format!(
                "{} {unit} is outside the range turnpath plans with, {lo} to {hi} {unit}",
                num(x)
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn the_quick_coordinate_test_is_the_checked_one() {
        let edge = [MAX_COORDINATE_PX, MIN_COORDINATE_PX];
        let mut xs = vec![0.0, -0.0, f64::NAN, f64::INFINITY, 1.5, 1e-300, 1e300];
        for e in edge {
            xs.extend([
                e,
                -e,
                e * (1.0 + f64::EPSILON),
                e * (1.0 - f64::EPSILON / 2.0),
            ]);
        }
        for x in xs {
            assert_eq!(
                coordinate_in_range(x),
                check_coordinate(x, "x").is_ok(),
                "{x}"
            );
        }
    }

    #[test]
    fn ranges_name_the_field() {
        assert!(check_coordinate(0.0, "x").is_ok());
        assert!(check_coordinate(-1e6, "x").is_ok());
        assert!(check_coordinate(1e-6, "x").is_ok());
        let e = check_coordinate(1e154, "start[0]").unwrap_err().to_string();
        assert!(e.starts_with("scene: start[0]: 1e154 is beyond"), "{e}");
        assert!(check_coordinate(1e-163, "x").is_err());
        assert!(check_coordinate(f64::NAN, "x").is_err());
        assert!(check_margin(0.0, "margin").is_ok());
        assert!(check_margin(5e154, "margin").is_err());
        assert!(check_margin(1e-300, "margin").is_err());
        assert!(check_scale(1e-300, "scale_m_per_px").is_err());
        assert!(check_scale(0.05, "scale_m_per_px").is_ok());
        assert!(in_range(1e-300, MIN_STEER_DEG, MAX_STEER_DEG, "°", "s").is_err());
    }
}
