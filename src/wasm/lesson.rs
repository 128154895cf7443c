//! The Learn panel's lesson (part of [`crate::wasm`]; converting only): the planning
//! worker makes one from the map its engine holds ([`Engine::lesson`]) and asks it the
//! step-through's plan, why a segment is forbidden and what a node sees, as JSON
//! ([`crate::teach::lesson`]), so the page plans nothing for them.

use wasm_bindgen::prelude::*;

use super::Engine;
use crate::stages::path::SearchMethod;
use crate::teach::lesson::{self, LESSON_MAX_NODES};

/// One map planned for teaching ([`lesson::Lesson`]); stale once the map changes (the
/// worker makes a new one).
#[wasm_bindgen]
pub struct Lesson(lesson::Lesson);

#[wasm_bindgen]
impl Engine {
    /// A lesson on the stored scene with `search` ("modified", "dijkstra", or "" for the
    /// scene's own): the whole graph and the search's steps up to
    /// [`LESSON_MAX_NODES`] nodes.
    pub fn lesson(&self, search: &str) -> Result<Lesson, JsError> {
        let scene = self
            .scene
            .as_ref()
            .ok_or_else(|| JsError::new("no scene: call set_scene first"))?;
        let method = match search {
            "" => None,
            s => Some(SearchMethod::parse(s).ok_or_else(|| {
                JsError::new(&format!(
                    "search must be \"modified\" or \"dijkstra\", not {s:?}"
                ))
            })?),
        };
        Ok(Lesson(lesson::Lesson::of(scene, method, LESSON_MAX_NODES)))
    }
}

#[wasm_bindgen]
impl Lesson {
    /// The lesson's plan as the page draws it ([`lesson::LessonView`]'s JSON).
    pub fn view_json(&self) -> String {
        lesson::to_json(&self.0.view())
    }

    /// Why segment a–b (0-based nodes) is or is not forbidden
    /// ([`crate::teach::SegmentExplanation`]'s JSON; "null" for a bad node).
    pub fn explain_json(&self, a: u32, b: u32) -> String {
        lesson::to_json(&self.0.explain(a as usize, b as usize))
    }

    /// What node `node` sees ([`lesson::Sight`]'s JSON; "null" for a bad node).
    pub fn sight_json(&mut self, node: u32) -> String {
        lesson::to_json(&self.0.sight(node as usize))
    }
}
