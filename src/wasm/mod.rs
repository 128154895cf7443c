//! The browser boundary: the only file with `#[wasm_bindgen]`. [`Engine`] owns the stage
//! results between calls and only converts; hot data crosses as flat typed arrays
//! (`Vec<f64>` → `Float64Array`, `Vec<u32>` → `Uint32Array`), never JSON.
//! `detect_json` / `plan_json` return exactly the JSON the CLI prints, and their errors
//! reach JS as thrown `Error`s carrying the CLI's message.
//!
//! Flat layouts: points are `[x0, y0, x1, y1, …]`; a list of polygons is that plus an
//! offsets array `[0, n0, n0+n1, …]` counted in points (length = polygons + 1).
//!
//! One file per topic: [`vision`] (detection and its stage arrays), [`planner`] (scene,
//! plan, teaching accessors, why), [`maps`] (pictures read as maps, ROS and Moving AI),
//! [`links`] (share links and the defaults the controls start from), [`drawings`] (SVG),
//! [`units`] (lengths and places in the scene's unit, for the page's words).

use wasm_bindgen::prelude::*;

use crate::detect::{Detection, Detector};
use crate::plan::{Plan, Planner};
use crate::scene::Scene;

// ---- panics: the message, not just "RuntimeError: unreachable" -------------------------

/// The last panic's message, for the page to show (a panic aborts the call that made it).
static LAST_PANIC: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// Runs when the module is instantiated: a panic writes its message and place to the
/// console (through web-sys) and keeps it for [`last_panic`].
#[wasm_bindgen(start)]
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let what = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a panic without a message".into());
        let at = info
            .location()
            .map(|l| format!(" (at {}:{})", l.file(), l.line()))
            .unwrap_or_default();
        let message = format!("{what}{at}");
        web_sys::console::error_1(&JsValue::from_str(&format!(
            "turnpath engine panicked: {message}"
        )));
        if let Ok(mut last) = LAST_PANIC.lock() {
            *last = Some(message);
        }
    }));
}

/// The message of the last panic, if there was one (the page shows it in its alert).
#[wasm_bindgen]
pub fn last_panic() -> Option<String> {
    LAST_PANIC.lock().ok().and_then(|l| l.clone())
}

/// Panic with `message`: exists so the tests can check, end to end, that a panic reaches
/// the console and the page's alert with its message.
#[wasm_bindgen]
pub fn debug_panic(message: &str) {
    panic!("{message}");
}

#[wasm_bindgen]
extern "C" {
    /// `performance.now()`, called directly: one host call (looking `performance` and
    /// `now` up by name each time was six, 6 % of a query on a 256-cell maze under Node).
    /// Throws where the host has no `performance`.
    #[wasm_bindgen(catch, js_namespace = performance, js_name = now)]
    fn performance_now() -> Result<f64, JsValue>;
}

/// Milliseconds from the host's monotonic clock (`performance.now()` in a page, a worker
/// or Node; `Date.now()` where there is none); `std::time::Instant` is not available on
/// wasm32-unknown-unknown.
pub(crate) fn now_ms() -> f64 {
    performance_now().unwrap_or_else(|_| js_sys::Date::now())
}

/// `e` as a thrown JS `Error`: `message` is the CLI's message, `field` what it names (or
/// null) and `reason` the message without that name (or null), so the page marks the field
/// without parsing text. The clone is a second handle on the same JS object.
fn js_error(e: crate::Error) -> JsError {
    let error = JsError::new(&e.to_string());
    let object = JsValue::from(error.clone());
    let text = |s: Option<&str>| s.map_or(JsValue::NULL, JsValue::from_str);
    // Setting a property on a fresh Error object cannot fail; the message is there either way.
    let _ = js_sys::Reflect::set(&object, &"field".into(), &text(e.field()));
    let _ = js_sys::Reflect::set(&object, &"reason".into(), &text(e.reason()));
    error
}

/// The engine handle the front end keeps: it owns the detector's buffers (reused across
/// frames), the last detection, the current scene and the last plan.
#[wasm_bindgen]
pub struct Engine {
    detector: Detector,
    detection: Option<Detection>,
    scene: Option<Scene>,
    plan: Option<Plan>,
    /// The last plan's diagnosis when it found no path (`why::diagnose`).
    why: Option<crate::why::Why>,
    /// Work kept between plans: the full graph while one thing is dragged, the query
    /// graph while only the start or goal moves.
    planner: Planner,
    /// Whether plans build the whole visibility graph (for the layers and the teaching
    /// panel that show it) or only what the query needs.
    full_graph: bool,
    /// The last map opened (PGM with or without YAML, or Moving AI grid) and the pixels of
    /// its scene a cell (a Moving AI grid's cells are kept, not their pixels).
    map: Option<(crate::scene::occupancy::OccupancyMap, usize)>,
    /// Only the ends moved since the last plan ([`Engine::set_ends`]): the next plan
    /// need not compare the obstacles with the kept ones.
    only_ends: bool,
    /// The stored scene is an importer's exact crack rings, not planned yet: rings that
    /// never cross themselves by construction (`Engine::opened`), so its first plan reads
    /// none for tangles.
    simple_rings: bool,
}

#[wasm_bindgen]
impl Engine {
    #[wasm_bindgen(constructor)]
    /// A new engine: no image, scene or plan yet; full graphs.
    pub fn new() -> Engine {
        Engine {
            detector: Detector::new(),
            detection: None,
            scene: None,
            plan: None,
            why: None,
            planner: Planner::default(),
            full_graph: true,
            map: None,
            only_ends: false,
            simple_rings: false,
        }
    }
}

impl Default for Engine {
    fn default() -> Self {
        Engine::new()
    }
}

mod drawings;
mod lesson;
mod links;
mod maps;
mod planner;
mod units;
mod vision;

// The free functions, where the Node-run tests (tests/wasm_api.rs, planner_wasm.rs) reach them.
pub use lesson::Lesson;
pub use links::{decode_link, default_layers, detect_limits, encode_link, teach_max_nodes};
pub use planner::{plan_json, vehicle_limits};
pub use units::{obstacle_name, Measure};
pub use vision::{detect_json, render_polygons_rgba};
