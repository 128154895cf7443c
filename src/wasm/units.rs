//! The page's lengths and places in the scene's own unit (part of [`crate::wasm`];
//! converting only): the same [`crate::scene::units::Units`] the why-messages, the plan's
//! reasons and the CLI use, so the header, the Selected list, the cursor read-out and
//! Learn say cells on a Moving AI map and metres on a framed ROS map, and the page never
//! derives a unit itself.

use wasm_bindgen::prelude::*;

use super::js_error;
use crate::scene::units::Units;

/// A scene's unit for the page, made from its `units`, `px_per_unit` and `frame` fields.
#[wasm_bindgen]
pub struct Measure(Units);

#[wasm_bindgen]
impl Measure {
    /// From `{"units":…,"px_per_unit":…,"frame":…}` (the scene's three fields, each
    /// optional or null); throws naming a bad `frame`.
    #[wasm_bindgen(constructor)]
    pub fn new(fields_json: &str) -> Result<Measure, JsError> {
        let v: serde_json::Value = serde_json::from_str(fields_json)
            .map_err(|e| JsError::new(&format!("units: not valid JSON ({e})")))?;
        let frame = match v.get("frame").filter(|f| !f.is_null()) {
            Some(f) => Some(crate::scene::occupancy::MapFrame::from_json(f).map_err(js_error)?),
            None => None,
        };
        let units = v.get("units").and_then(|u| u.as_str());
        let k = v.get("px_per_unit").and_then(|k| k.as_f64());
        Ok(Measure(Units::new(units, k, frame)))
    }

    /// A length of `px` pixels at the messages' precision ("3.5 cells", "0.35 m").
    pub fn length(&self, px: f64) -> String {
        self.0.length(px)
    }

    /// A length at `digits` decimals in the unit alone ("119.64 cells", "37.43").
    pub fn length_at(&self, px: f64, digits: u32) -> String {
        self.0.length_at(px, digits as usize)
    }

    /// A length at `digits` decimals with the pixels beside it when the unit is not px.
    pub fn length_and_px(&self, px: f64, digits: u32) -> String {
        self.0.length_and_px(px, digits as usize)
    }

    /// A length as a bare number in the unit at `digits` decimals ("119.64"; "∞"), for a
    /// table whose head names the unit.
    pub fn number(&self, px: f64, digits: u32) -> String {
        self.0.number(px, digits as usize)
    }

    /// `px` pixels in the unit (a panel field shown in the unit).
    pub fn in_unit(&self, px: f64) -> f64 {
        self.0.in_unit(px)
    }

    /// A value typed in the unit, in pixels (what the engine takes).
    pub fn to_px(&self, value: f64) -> f64 {
        self.0.to_px(value)
    }

    /// A place in the unit ("(12.5, 4.5) cells", "(1.23, -4.50) m" in a map frame).
    pub fn point(&self, x: f64, y: f64) -> String {
        self.0.point(crate::geom::pt(x, y))
    }

    /// A size of `w` × `h` pixels in the unit, pixels beside.
    pub fn size(&self, w: f64, h: f64) -> String {
        self.0.size(w, h)
    }

    /// The unit's word ("px", "cells", "m", a label; "" for the paper's units).
    pub fn word(&self) -> String {
        self.0.word().to_string()
    }

    /// Whether lengths are plain pixels.
    pub fn is_px(&self) -> bool {
        self.0.is_px()
    }
}

/// The name of scene obstacle `index` (0-based) for people: "obstacle 1" for index 0,
/// as every message names it.
#[wasm_bindgen]
pub fn obstacle_name(index: u32) -> String {
    crate::scene::units::obstacle_name(index as usize)
}
