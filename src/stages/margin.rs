//! Vehicle geometry and the safety band (paper formulas 6–10).

/// A car-like vehicle (Ackermann steering), metres and degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vehicle {
    pub wheelbase_m: f64,
    pub tread_m: f64,
    pub max_steer_deg: f64,
    pub length_m: f64,
    pub width_m: f64,
    /// The turning angle 2θ at a corner that the band is sized for (formula 10).
    pub turn_angle_deg: f64,
}
