//! The browser boundary: the only file with `#[wasm_bindgen]`. [`Engine`] owns the stage
//! results between calls and only converts; hot data crosses as flat typed arrays
//! (`Vec<f64>` → `Float64Array`, `Vec<u32>` → `Uint32Array`), never JSON.
//! `detect_json` / `plan_json` return exactly the JSON the CLI prints, and their errors
//! reach JS as thrown `Error`s carrying the CLI's message.
//!
//! Flat layouts: points are `[x0, y0, x1, y1, …]`; a list of polygons is that plus an
//! offsets array `[0, n0, n0+n1, …]` counted in points (length = polygons + 1).

use wasm_bindgen::prelude::*;

use crate::detect::{Detection, Detector};
use crate::plan::Plan;
use crate::scene::Scene;

/// Milliseconds from the host's monotonic clock (`performance.now()` in a page, a worker
/// or Node); `std::time::Instant` is not available on wasm32-unknown-unknown.
pub(crate) fn now_ms() -> f64 {
    let global = js_sys::global();
    js_sys::Reflect::get(&global, &JsValue::from_str("performance"))
        .ok()
        .and_then(|perf| {
            let now = js_sys::Reflect::get(&perf, &JsValue::from_str("now")).ok()?;
            let now: js_sys::Function = now.dyn_into().ok()?;
            now.call0(&perf).ok()?.as_f64()
        })
        .unwrap_or_else(js_sys::Date::now)
}

fn js_error(e: crate::Error) -> JsError {
    JsError::new(&e.to_string())
}

/// The engine handle the front end keeps: it owns the detector's buffers (reused across
/// frames), the last detection, the current scene and the last plan.
#[wasm_bindgen]
pub struct Engine {
    detector: Detector,
    detection: Option<Detection>,
    scene: Option<Scene>,
    plan: Option<Plan>,
}

#[wasm_bindgen]
impl Engine {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Engine {
        Engine {
            detector: Detector::new(),
            detection: None,
            scene: None,
            plan: None,
        }
    }
}

impl Default for Engine {
    fn default() -> Self {
        Engine::new()
    }
}

// ---- vision: detection entry points and stage arrays ---------------------------------

// ---- planner: scene, plan and teaching accessors -------------------------------------

// ---- share links ------------------------------------------------------------------------
