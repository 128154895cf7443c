//! Share links and the defaults the app builds its controls from (part of [`crate::wasm`];
//! converting only).

use wasm_bindgen::prelude::*;

use super::js_error;
use crate::scene::Scene;
use crate::wasm_convert as flat;

/// The share link (`v1.…`, no `#`) for a scene and the UI state, both as JSON (the scene's
/// form of [`Scene::from_json`], the UI's of
/// [`ViewSettings::from_json`](crate::scene::link::ViewSettings::from_json)). A scene over
/// the link limits is refused here, so that no one shares a link that will not open.
#[wasm_bindgen]
pub fn encode_link(scene_json: &str, ui_json: &str) -> Result<String, JsError> {
    use crate::scene::link;
    let scene = Scene::from_json(scene_json).map_err(js_error)?;
    let view = link::ViewSettings::from_json(ui_json).map_err(js_error)?;
    link::check_limits(&scene).map_err(js_error)?;
    Ok(link::encode_link(&scene, &view))
}

/// Whether a scene whose obstacles have these vertex counts (each obstacle's, holes
/// included) fits a share link's count limits
/// ([`check_counts`](crate::scene::link::check_counts)); throws [`encode_link`]'s message
/// when not, so the page need not write a big map's JSON to learn that it cannot be shared.
#[wasm_bindgen(js_name = checkLinkCounts)]
pub fn check_link_counts(vertex_counts: &[u32]) -> Result<(), JsError> {
    crate::scene::link::check_counts(vertex_counts.iter().map(|&n| n as usize)).map_err(js_error)
}

/// Read a share link (`location.hash` as is: `#` and percent-encoding allowed) into
/// `{"scene":<scene JSON>,"ui":<UI JSON>}`; a bad link throws an `Error` whose message says
/// what is wrong, for the page to show.
#[wasm_bindgen]
pub fn decode_link(hash: &str) -> Result<String, JsError> {
    let (scene, view) = crate::scene::link::decode_link(hash).map_err(js_error)?;
    Ok(flat::link_json(&scene, &view))
}

/// Detection defaults and ranges as JSON ([`DetectOptions::limits_json`](crate::detect::DetectOptions::limits_json)):
/// the app's detection fields take their min, max and starting value from here, so the app
/// and the CLI start from the same settings.
#[wasm_bindgen(js_name = detectLimits)]
pub fn detect_limits() -> String {
    crate::detect::DetectOptions::limits_json()
}

/// The largest map the Learn panel plans on the page, in nodes
/// ([`TEACH_MAX_NODES`](crate::teach::TEACH_MAX_NODES)).
#[wasm_bindgen(js_name = teachMaxNodes)]
pub fn teach_max_nodes() -> u32 {
    crate::teach::TEACH_MAX_NODES as u32
}

/// The layers a new map shows (`Layers::default`), as the share link's layer JSON
/// (`{"image":true,…,"labels":false}`).
#[wasm_bindgen(js_name = defaultLayers)]
pub fn default_layers() -> String {
    flat::default_layers_json()
}
