//! Numbers as JSON text, for every writer and message: the shortest text that reads back
//! equal, JavaScript's exponent thresholds. A leaf: `limits` (messages), the scene JSON and
//! the plan JSON all print numbers this one way.
//!
//! ```
//! use turnpath::num::json_num;
//! assert_eq!(json_num(1e6), "1000000");
//! assert_eq!(json_num(1e300), "1e300");
//! ```

use serde::Serialize;

/// The shortest JSON text that reads back to the same `f64`: Rust's `Display` and
/// `LowerExp` both print the shortest round-trip digits, the first as plain decimals
/// (301 digits for 1e300), the second as `1e300`. Like JavaScript's `JSON.stringify`,
/// the exponent form is used from 10²¹ up and below 10⁻⁶, plain decimals in between.
pub fn json_num(x: f64) -> String {
    let x = if x == 0.0 { 0.0 } else { x };
    if x != 0.0 && (x.abs() >= 1e21 || x.abs() < 1e-6) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A number printed by [`json_num`] (shortest round trip, JavaScript's exponent
/// thresholds, `1000000` rather than serde_json's `1000000.0`); `null` when not finite.
pub struct Num(pub f64);

impl Serialize for Num {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if !self.0.is_finite() {
            return s.serialize_none();
        }
        serde_json::value::RawValue::from_string(json_num(self.0))
            .map_err(serde::ser::Error::custom)?
            .serialize(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_as_the_shortest_round_trip_with_javascripts_thresholds() {
        assert_eq!(json_num(1e300), "1e300");
        assert_eq!(json_num(-1.5e-300), "-1.5e-300");
        assert_eq!(json_num(123.45), "123.45");
        assert_eq!(json_num(1e6), "1000000");
        assert_eq!(json_num(-0.0), "0");
        for x in [0.1, 1.0 / 3.0, 1e21, 5e-324, f64::MAX, 1e-7, 123456789.125] {
            assert_eq!(json_num(x).parse::<f64>().unwrap(), x);
        }
        assert_eq!(serde_json::to_string(&Num(f64::NAN)).unwrap(), "null");
        assert_eq!(serde_json::to_string(&Num(2.5)).unwrap(), "2.5");
    }
}
