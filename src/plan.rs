//! The planning pipeline (stages 6–9): a [`Scene`] → obstacles → safety band →
//! visibility graph → shortest path, as one [`Plan`] that keeps every stage's result
//! for drawing and teaching.

use crate::geom::{Point, Polygon};
use crate::scene::Scene;

/// Planner stage timings in milliseconds (filled when a clock is given).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlanTimings {
    pub obstacles: f64,
    pub visibility: f64,
    pub search: f64,
    pub total: f64,
}

/// Everything the planner worked out.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Plan {
    /// Cleaned, merged (and, with `convexify`, convex) obstacles before the band.
    pub obstacles: Vec<Polygon>,
    /// The same obstacles offset by the margin: what the path must avoid.
    pub inflated: Vec<Polygon>,
    /// Network nodes: D1 = start, the inflated obstacles' vertices in order, Dk = goal.
    pub nodes: Vec<Point>,
    /// Visibility-graph edges as node-index pairs.
    pub visible: Vec<[u32; 2]>,
    pub reachable: bool,
    /// Why there is no path, in words (None when reachable).
    pub reason: Option<String>,
    /// Node indices of the shortest path, D1 … Dk.
    pub path_nodes: Vec<u32>,
    pub path: Vec<Point>,
    pub length: f64,
    pub margin: f64,
    pub timings: PlanTimings,
}

/// Plan a scene.
pub fn plan(scene: &Scene) -> Plan {
    let _ = scene;
    Plan::default()
}
