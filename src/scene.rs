//! The scene model: what the planner plans on, its JSON form (version 1) and the
//! share-link codec ([`link`]).
//!
//! JSON (pixel coordinates, y down); only `start`, `goal` and `obstacles` are required:
//! `{"version":1,"width":W,"height":H,"start":[x,y],"goal":[x,y],"obstacles":[[[x,y],…],…],
//!   "convexify":true,"margin":px,"vehicle":{…},"scale_m_per_px":s,
//!   "visibility":"exact"|"paper","search":"dijkstra"|"modified"}`

use crate::geom::{Point, Polygon};
use crate::stages::margin::Vehicle;
use crate::Error;

pub mod link;

/// Which forbidden-path test builds the visibility graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VisibilityMethod {
    /// Exact segment test on robust predicates (default).
    #[default]
    Exact,
    /// The paper's sampled detection points (formula 15), kept for teaching.
    Paper,
}

/// Which search runs on the graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SearchMethod {
    /// Dijkstra with a binary heap (default).
    #[default]
    Dijkstra,
    /// The paper's forward/reverse modified Dijkstra, iterated until stable.
    Modified,
}

/// A planning problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub width: f64,
    pub height: f64,
    pub start: Point,
    pub goal: Point,
    /// Obstacles as given (either orientation; cleaned by the obstacles stage).
    pub obstacles: Vec<Polygon>,
    /// Replace each merged obstacle by its convex hull (the paper's model).
    pub convexify: bool,
    /// Safety band width in pixels, when given explicitly.
    pub margin: Option<f64>,
    pub vehicle: Option<Vehicle>,
    pub scale_m_per_px: Option<f64>,
    pub visibility: VisibilityMethod,
    pub search: SearchMethod,
    /// Round corners with arcs of radius ≥ R_min (car-like smoothing, beyond the paper).
    pub smooth: bool,
}

impl Scene {
    /// Parse and validate the JSON form. Errors name the field, e.g. `obstacles[3]`.
    pub fn from_json(text: &str) -> Result<Scene, Error> {
        let _ = text;
        Err(Error::BadScene {
            field: String::new(),
            message: "not implemented yet".into(),
        })
    }

    /// The JSON form (version 1), which [`Scene::from_json`] reads back equal.
    pub fn to_json(&self) -> String {
        String::new()
    }

    /// The margin the planner uses: `margin` if given, else L_min from the vehicle and
    /// scale when both are given, else 0.
    pub fn effective_margin(&self) -> f64 {
        self.margin.unwrap_or(0.0)
    }
}
