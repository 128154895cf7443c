//! A scene's lengths and places in its own unit, for every message people read: the
//! why-messages and their suggestions, the plan's reasons, the CLI and (through
//! `src/wasm/`) the page's header, Selected list, cursor read-out and Learn. The unit is
//! the scene's (`units` and `px_per_unit`, with a ROS map's `frame` for places in metres);
//! nothing else derives it, so a Moving AI map says cells and a framed ROS map metres
//! everywhere. Also the one name of an obstacle for people ([`obstacle_name`]).
//!
//! ```
//! use turnpath::scene::{units::Units, Scene};
//! let s = Scene::from_json(r#"{"version":3,"start":[1,1],"goal":[9,9],"obstacles":[],
//!     "map":true,"units":"cell","px_per_unit":2}"#).unwrap();
//! let u = Units::of(&s);
//! assert_eq!(u.length(7.0), "3.5 cells");
//! assert_eq!(u.length_and_px(239.28, 2), "119.64 cells (239.28 px)");
//! assert_eq!(turnpath::scene::units::obstacle_name(0), "obstacle 1");
//! ```

use super::occupancy::MapFrame;
use super::Scene;
use crate::geom::Point;

/// The name of scene obstacle `index` (0-based, the input's order) in every message:
/// 1-based, as the page's Selected list and Learn count them. The JSON keeps its 0-based
/// indices (`why.obstacles`, `obstacle_sources`).
pub fn obstacle_name(index: usize) -> String {
    format!("obstacle {}", index + 1)
}

/// How one scene's pixels read in its own unit.
#[derive(Debug, Clone, PartialEq)]
pub struct Units {
    /// The unit's word after a number ("px", "cells", "m", a label; "" for the paper's
    /// unnamed units).
    word: String,
    /// Pixels per unit (1 when lengths are the coordinates themselves).
    px_per_unit: f64,
    /// Places in metres through a ROS map's frame (origin, yaw, y up), when it has one.
    frame: Option<MapFrame>,
}

impl Units {
    /// The scene's unit: `units` with `px_per_unit` (a Moving AI map in cells, a ROS map in
    /// metres with its frame), `units` alone (the coordinates are in it), else px.
    pub fn of(scene: &Scene) -> Units {
        Units::new(scene.units.as_deref(), scene.px_per_unit, scene.frame)
    }

    /// The same from the scene's three fields (the page hands them over alone).
    pub fn new(units: Option<&str>, px_per_unit: Option<f64>, frame: Option<MapFrame>) -> Units {
        let word = match units {
            None | Some("px") => "px",
            Some("paper") => "",
            Some("cell") => "cells",
            Some(other) => other,
        };
        let k = px_per_unit.filter(|k| k.is_finite() && *k > 0.0);
        Units {
            word: word.to_string(),
            px_per_unit: k.unwrap_or(1.0),
            // Metres through the frame only when the unit is metres per the frame's pixel.
            frame: frame.filter(|_| k.is_some() && word == "m"),
        }
    }

    /// Whether lengths are shown in pixels (no conversion, no "(… px)" beside them).
    pub fn is_px(&self) -> bool {
        self.word == "px"
    }

    /// The unit's word ("px", "cells", "m", a label, "" for the paper's units).
    pub fn word(&self) -> &str {
        &self.word
    }

    /// Decimals a message gives: centimetres in metres, tenths otherwise.
    fn digits(&self) -> usize {
        if self.word == "m" {
            2
        } else {
            1
        }
    }

    /// `value` (in the unit) and the unit's word: "3.5 cells", "0.35 m", "37.43".
    fn with_word(&self, value: f64, digits: usize) -> String {
        if self.word.is_empty() {
            format!("{value:.digits$}")
        } else {
            format!("{value:.digits$} {}", self.word)
        }
    }

    /// A length of `px` pixels in the unit, at the messages' precision: "7.0 px",
    /// "3.5 cells", "0.35 m".
    pub fn length(&self, px: f64) -> String {
        self.length_at(px, self.digits())
    }

    /// A limit that advice says to stay below ("lower the band to below …"), rounded down
    /// at the messages' precision so the advice stays true: 1.75 cells reads "1.7 cells"
    /// (every band below 1.7 is below 1.75; "below 1.8" would not be). A limit that
    /// rounds down to 0 takes more decimals ("0.04 px", not the impossible "below 0.0").
    pub fn below(&self, px: f64) -> String {
        self.limit(px, f64::floor)
    }

    /// A limit that advice says to reach ("move the goal at least …"), rounded up at the
    /// messages' precision so the advice stays true: 1.72 cells reads "1.8 cells".
    pub fn at_least(&self, px: f64) -> String {
        self.limit(px, f64::ceil)
    }

    /// `px` in the unit, rounded by `toward` (floor or ceil) at the messages' precision
    /// (more decimals while that leaves a positive limit at 0).
    fn limit(&self, px: f64, toward: fn(f64) -> f64) -> String {
        let v = px / self.px_per_unit;
        let base = self.digits();
        let mut digits = base;
        loop {
            let f = 10f64.powi(digits as i32);
            let scaled = v * f;
            // A value already at the precision (3.0 from 2.9999999999999996) is kept: the
            // rounding is for the digits a message leaves out, not for float noise.
            let near = scaled.round();
            let r = if (scaled - near).abs() <= 1e-9 * near.abs().max(1.0) {
                near
            } else {
                toward(scaled)
            };
            if r != 0.0 || v <= 0.0 || !v.is_finite() || digits >= base + 3 {
                return self.with_word(r / f, digits);
            }
            digits += 1;
        }
    }

    /// A length of `px` pixels in the unit at `digits` decimals: "119.64 cells", "37.43".
    pub fn length_at(&self, px: f64, digits: usize) -> String {
        self.with_word(px / self.px_per_unit, digits)
    }

    /// A length of `px` pixels as a bare number in the unit at `digits` decimals, for a
    /// table whose head names the unit: "119.64" (cells), "∞" when not finite.
    pub fn number(&self, px: f64, digits: usize) -> String {
        if px.is_finite() {
            format!("{:.digits$}", px / self.px_per_unit)
        } else {
            "∞".to_string()
        }
    }

    /// `px` pixels in the unit (a field that shows the unit: the band in cells).
    pub fn in_unit(&self, px: f64) -> f64 {
        px / self.px_per_unit
    }

    /// A value given in the unit, in pixels (what the engine takes back from such a field).
    pub fn to_px(&self, value: f64) -> f64 {
        value * self.px_per_unit
    }

    /// A length at `digits` decimals, with the pixels beside it when the unit is not px:
    /// "119.64 cells (239.28 px)", "239.28 px".
    pub fn length_and_px(&self, px: f64, digits: usize) -> String {
        let own = self.with_word(px / self.px_per_unit, digits);
        if self.is_px() || self.px_per_unit == 1.0 {
            own
        } else {
            format!("{own} ({px:.digits$} px)")
        }
    }

    /// A place (pixel-area frame) in the unit: "(12.5, 4.5) cells" from the map's top-left
    /// corner, "(1.23, -4.50) m" in a ROS map's frame (y up), "(12.5, 4.5) px".
    pub fn point(&self, p: Point) -> String {
        let (x, y) = match &self.frame {
            Some(f) => {
                let m = f.to_map(p);
                (m.x, m.y)
            }
            None => (p.x / self.px_per_unit, p.y / self.px_per_unit),
        };
        let d = self.digits();
        let xy = format!("({x:.d$}, {y:.d$})");
        if self.word.is_empty() {
            xy
        } else {
            format!("{xy} {}", self.word)
        }
    }

    /// A map's size, `w` × `h` px, in the unit, pixels beside: "65×81 cells (130×162 px)".
    pub fn size(&self, w: f64, h: f64) -> String {
        let (uw, uh) = (w / self.px_per_unit, h / self.px_per_unit);
        let n = |v: f64| {
            if v.fract() == 0.0 {
                format!("{v}")
            } else {
                format!("{v:.2}")
            }
        };
        if self.is_px() || self.px_per_unit == 1.0 {
            format!("{}×{} {}", n(uw), n(uh), self.word)
                .trim_end()
                .to_string()
        } else {
            format!("{}×{} {} ({}×{} px)", n(uw), n(uh), self.word, n(w), n(h))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn each_kind_of_scene_reads_in_its_own_unit() {
        let px = Units::new(None, None, None);
        assert_eq!(px.length(7.0), "7.0 px");
        assert_eq!(px.length_and_px(239.284, 2), "239.28 px");
        assert_eq!(px.size(130.0, 162.0), "130×162 px");
        let cells = Units::new(Some("cell"), Some(2.0), None);
        assert_eq!(cells.length(7.0), "3.5 cells");
        assert_eq!(cells.point(pt(25.0, 9.0)), "(12.5, 4.5) cells");
        assert_eq!(cells.size(130.0, 162.0), "65×81 cells (130×162 px)");
        let paper = Units::new(Some("paper"), None, None);
        assert_eq!(paper.length_and_px(37.434, 2), "37.43");
        // A ROS map: 5 cm a pixel, origin (-1, -2), 100 px high (y up in metres).
        let f = MapFrame {
            origin: [-1.0, -2.0, 0.0],
            resolution: 0.05,
            height_px: 100.0,
        };
        let m = Units::new(Some("m"), Some(20.0), Some(f));
        assert_eq!(m.length(7.0), "0.35 m");
        assert_eq!(m.length_and_px(100.0, 2), "5.00 m (100.00 px)");
        assert_eq!(m.point(pt(20.0, 100.0)), "(0.00, -2.00) m");
        assert_eq!(cells.number(239.284, 2), "119.64");
        assert_eq!(cells.number(f64::INFINITY, 2), "∞");
        assert_eq!(cells.to_px(cells.in_unit(7.0)), 7.0);
        // Advice limits round the way that keeps the advice true.
        assert_eq!(cells.below(3.5), "1.7 cells");
        assert_eq!(cells.length(3.5), "1.8 cells");
        assert_eq!(cells.at_least(3.44), "1.8 cells");
        assert_eq!(cells.below(6.0), "3.0 cells");
        assert_eq!(px.below(3.0 - 1e-15), "3.0 px");
        assert_eq!(px.below(0.04), "0.04 px");
        assert_eq!(m.below(5.0 * 0.99), "0.24 m");
        assert_eq!(m.at_least(4.1), "0.21 m");
        // Without px_per_unit the frame is not used (the coordinates are the unit).
        assert_eq!(
            Units::new(Some("m"), None, Some(f)).point(pt(1.0, 2.0)),
            "(1.00, 2.00) m"
        );
    }
}
