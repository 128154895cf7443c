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
        // A whole number below 2⁵³ (every corner of a map's crack rings) as an integer:
        // the same digits json_num writes (no exponent below 10²¹, -0 as 0), without the
        // text a RawValue parses again to check (most of a map scene's JSON in wasm).
        if self.0.fract() == 0.0 && self.0.abs() < 9_007_199_254_740_992.0 {
            return s.serialize_i64(self.0 as i64);
        }
        serde_json::value::RawValue::from_string(json_num(self.0))
            .map_err(serde::ser::Error::custom)?
            .serialize(s)
    }
}

/// A decimal number's text read correctly rounded, in Rust's `f64` syntax less `inf` and
/// `nan` (an optional sign, digits with an optional point and a digit on one side of it at
/// least, an optional exponent): rewritten as JSON and read by serde_json's parser, which
/// the wasm carries anyway, where core's `str::parse::<f64>` added a second parser and its
/// 10 KB table of powers of five. `None` for other text and past f64's range.
pub fn parse_f64(s: &str) -> Option<f64> {
    let signed = |s: &str| match s.as_bytes().first() {
        Some(b'-') => ("-", s[1..].to_string()),
        Some(b'+') => ("", s[1..].to_string()),
        _ => ("", s.to_string()),
    };
    let digits = |t: &str| t.bytes().all(|b| b.is_ascii_digit());
    // JSON's own form: no leading zeros, no '+', a digit on each side of a point.
    let no_leading_zeros = |t: &str| match t.trim_start_matches('0') {
        "" => "0".to_string(),
        t => t.to_string(),
    };
    let (sign, s) = signed(s);
    let (mantissa, exp) = match s.split_once(['e', 'E']) {
        Some((m, e)) => (m, Some(e)),
        None => (&s[..], None),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    if int.len() + frac.len() == 0 || !digits(int) || !digits(frac) {
        return None;
    }
    let mut json = format!("{sign}{}", no_leading_zeros(int));
    if !frac.is_empty() {
        json = format!("{json}.{frac}");
    }
    if let Some(e) = exp {
        let (sign, d) = signed(e);
        if d.is_empty() || !digits(&d) {
            return None;
        }
        json = format!("{json}e{sign}{}", no_leading_zeros(&d));
    }
    // (Through `Value`, the monomorphisation the scene reader already has.)
    serde_json::from_str::<serde_json::Value>(&json)
        .ok()?
        .as_f64()
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn decimal_text_reads_as_rusts_parse_reads_it() {
        let texts = [
            "0",
            "-0",
            "+1",
            "1.",
            ".5",
            "-.5",
            "+.5e1",
            "007.50",
            "1e5",
            "1E+05",
            "2.5e-3",
            "0.1",
            "123456789012345678901234567890",
            "4.9e-324",
            "1e-400",
            "1.7976931348623157e308",
            "0.050000",
            "-10.0",
            "1e0000000000000000000005",
        ];
        for t in texts {
            let want: f64 = t.parse().unwrap();
            let got = parse_f64(t).unwrap_or_else(|| panic!("{t} not read"));
            assert_eq!(got.to_bits(), want.to_bits(), "{t}");
        }
        // Rust's parse refuses these (or reads them as not finite, which no caller wants).
        for t in [
            "", "-", "+", ".", "e5", "1e", "1e+", "1.2.3", "1,5", " 1", "0x10", "inf", "nan",
            "1e400", "--1", "1e-", "1_000", "١",
        ] {
            let rust = t.parse::<f64>().ok().filter(|x| x.is_finite());
            assert_eq!(rust, None, "{t}");
            assert_eq!(parse_f64(t), None, "{t}");
        }
    }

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

    #[test]
    fn whole_numbers_serialise_as_json_num_writes_them() {
        // Either side of the integer path's bound (2⁵³), zeros, and exponents json_num
        // writes in full below 10²¹ and as `1e21` from there.
        let big = 9_007_199_254_740_992.0_f64;
        for x in [
            0.0,
            -0.0,
            1.0,
            -7.0,
            2048.0,
            1e6,
            -1e15,
            big - 1.0,
            big,
            -big,
            big * 2.0,
            1e20,
            1e21,
            -3e22,
            0.5,
            -1e-7,
        ] {
            let text = serde_json::to_string(&Num(x)).unwrap();
            assert_eq!(text, json_num(x), "{x:e}");
            assert_eq!(text.parse::<f64>().unwrap(), if x == 0.0 { 0.0 } else { x });
        }
    }
}
