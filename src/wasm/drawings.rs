//! SVG drawings read as scenes (part of [`crate::wasm`]; converting only).

use wasm_bindgen::prelude::*;

use super::{js_error, Engine};

#[wasm_bindgen]
impl Engine {
    /// An SVG drawing as scene JSON ([`crate::scene::svg::import_svg`]); the engine's state
    /// is unchanged, so a refused drawing leaves the map as it was.
    pub fn import_svg(&self, svg: &str) -> Result<String, JsError> {
        crate::scene::svg::import_svg(svg)
            .map(|s| s.to_json())
            .map_err(js_error)
    }
}
