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

    /// An SVG drawing as `{"scene": …, "note": "Read: …"}`: the scene JSON of
    /// [`Engine::import_svg`] and the sentence saying how the paint rule read its shapes
    /// ([`crate::scene::svg::Reading::note`]), the note the page shows beside the map.
    pub fn import_svg_noted(&self, svg: &str) -> Result<String, JsError> {
        let (scene, reading) = crate::scene::svg::read_svg(svg).map_err(js_error)?;
        let note =
            serde_json::to_string(&reading.note()).map_err(|e| JsError::new(&e.to_string()))?;
        Ok(format!("{{\"scene\":{},\"note\":{note}}}", scene.to_json()))
    }
}
