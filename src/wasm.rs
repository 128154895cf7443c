//! The browser boundary: the only file with `#[wasm_bindgen]`. [`Engine`] owns the stage
//! results between calls and only converts; hot data crosses as flat typed arrays.
//! `detect_json` / `plan_json` return exactly the JSON the CLI prints.

use wasm_bindgen::prelude::*;

/// The engine handle the front end keeps.
#[wasm_bindgen]
pub struct Engine {}

#[wasm_bindgen]
impl Engine {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Engine {
        Engine {}
    }
}

impl Default for Engine {
    fn default() -> Self {
        Engine::new()
    }
}
