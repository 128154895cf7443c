//! The engine's planner (part of [`crate::wasm`]; converting only): the scene, the plan,
//! the teaching accessors and why there is no path.

use wasm_bindgen::prelude::*;

use super::now_ms;
use super::{js_error, Engine};
use crate::geom::{Holes, Polygon, Ring};
use crate::plan::{GraphMode, PlanOptions};
use crate::scene::Scene;
use crate::stages::visibility::CachedBuild;
use crate::teach::Teaching;
use crate::wasm_convert as flat;
use crate::wasm_convert::{flat_pairs, flat_points, flat_polygon_offsets};

/// Whose rings the last plan avoided (see [`Engine::inflated_points`]).
enum Avoided<'a> {
    /// The obstacle stage's bands.
    Stage(&'a crate::plan::Plan),
    /// The scene's own rings (the stage was not made).
    Own(&'a Scene),
    /// No plan yet.
    None,
}

impl Engine {
    /// The last plan when it made its obstacle stage (or nothing needed a scene's own rings).
    fn made_plan(&self) -> Option<&crate::plan::Plan> {
        self.plan
            .as_ref()
            .filter(|p| p.inflated.is_made() || self.scene.is_none())
    }

    fn avoided(&self) -> Avoided<'_> {
        match (&self.plan, &self.scene) {
            (Some(p), Some(s)) if !p.inflated.is_made() => Avoided::Own(s),
            (Some(p), _) => Avoided::Stage(p),
            _ => Avoided::None,
        }
    }
}

/// Plan a scene given as JSON and return exactly the CLI's JSON (without timings).
#[wasm_bindgen]
pub fn plan_json(scene_json: &str) -> Result<String, JsError> {
    let scene = Scene::from_json(scene_json).map_err(js_error)?;
    Ok(crate::why::plan_json(
        &scene,
        &crate::plan::plan(&scene),
        None,
    ))
}

/// `[r_min_m, l_min_m]` for a vehicle (formulas 7 and 10); an invalid vehicle gives NaNs.
#[wasm_bindgen]
pub fn vehicle_limits(
    wheelbase_m: f64,
    tread_m: f64,
    max_steer_deg: f64,
    length_m: f64,
    width_m: f64,
    turn_angle_deg: f64,
) -> Vec<f64> {
    let v = crate::stages::margin::Vehicle {
        wheelbase_m,
        tread_m,
        max_steer_deg,
        length_m,
        width_m,
        turn_angle_deg,
    };
    flat::vehicle_limits(&v).to_vec()
}

#[wasm_bindgen]
impl Engine {
    /// Parse, validate and store a scene (obstacles and all settings).
    pub fn set_scene(&mut self, scene_json: &str) -> Result<(), JsError> {
        self.scene = Some(Scene::from_json(scene_json).map_err(js_error)?);
        self.only_ends = false;
        self.simple_rings = false;
        Ok(())
    }

    /// The stored scene as JSON ("" when none).
    pub fn scene_json(&self) -> String {
        self.scene.as_ref().map(Scene::to_json).unwrap_or_default()
    }

    /// Replace start, goal and obstacles of the stored scene (or of a default scene)
    /// without JSON: `start_goal` = [sx, sy, gx, gy], polygons as flat points + offsets.
    /// On error the stored scene is unchanged.
    pub fn set_geometry(
        &mut self,
        start_goal: &[f64],
        xy: &[f64],
        offsets: &[u32],
    ) -> Result<(), JsError> {
        let (start, goal, obstacles) = flat::geometry(start_goal, xy, offsets).map_err(|m| {
            js_error(crate::Error::BadScene {
                field: String::new(),
                message: m.into(),
            })
        })?;
        // A drag frame: the same obstacles, a few of them moved. Only those are swapped in
        // and checked ([`Scene::validate_changed`]), in place, and put back on an error:
        // no copy of the scene, no pass over the unchanged obstacles' corners.
        if let Some(scene) = (self.scene.as_mut()).filter(|s| s.obstacles.len() == obstacles.len())
        {
            let mut changed: Vec<(usize, Ring)> = Vec::new();
            for (i, (o, ring)) in scene.obstacles.iter_mut().zip(obstacles).enumerate() {
                if o.exterior != ring {
                    changed.push((i, std::mem::replace(&mut o.exterior, ring)));
                }
            }
            let ends = (scene.start, scene.goal);
            (scene.start, scene.goal) = (start, goal);
            let at: Vec<usize> = changed.iter().map(|c| c.0).collect();
            if let Err(e) = scene.validate_changed(&at) {
                for (i, old) in changed {
                    scene.obstacles[i].exterior = old;
                }
                (scene.start, scene.goal) = ends;
                return Err(js_error(e));
            }
            self.only_ends = false;
            self.simple_rings = false;
            return Ok(());
        }
        let mut scene = match &self.scene {
            Some(s) => s.clone(),
            None => Scene::new(start, goal, Vec::<Ring>::new()),
        };
        scene.start = start;
        scene.goal = goal;
        // Holes travel only in the scene JSON: an edit that changes the obstacle count
        // (added or deleted obstacle) drops them rather than pairing rooms with the wrong wall.
        if scene.obstacles.len() == obstacles.len() {
            for (o, ring) in scene.obstacles.iter_mut().zip(obstacles) {
                o.exterior = ring;
            }
        } else {
            scene.obstacles = obstacles.into_iter().map(Polygon::from).collect();
        }
        scene.validate().map_err(js_error)?;
        self.scene = Some(scene);
        self.only_ends = false;
        self.simple_rings = false;
        Ok(())
    }

    /// Move the stored scene's start and goal (`[sx, sy, gx, gy]`, pixel-area frame) and
    /// nothing else: no obstacle is copied or checked again, so a dragged end costs only
    /// its re-plan. On error the scene is unchanged.
    pub fn set_ends(&mut self, start_goal: &[f64]) -> Result<(), JsError> {
        let (start, goal) = flat::ends(start_goal).map_err(js_error)?;
        let scene = self.scene.as_mut();
        let scene = scene.ok_or_else(|| JsError::new("no scene: call set_scene first"))?;
        (scene.start, scene.goal) = (start, goal);
        Ok(())
    }

    /// Plan the stored scene and keep the result (timings from the host clock).
    pub fn plan(&mut self) -> Result<(), JsError> {
        let scene = self
            .scene
            .as_ref()
            .ok_or_else(|| JsError::new("no scene: call set_scene first"))?;
        let nodes = scene
            .obstacles
            .iter()
            .map(|o| o.vertex_count())
            .sum::<usize>()
            + 2;
        let clock = || now_ms();
        let options = PlanOptions {
            trace: self.full_graph && nodes <= crate::teach::TEACH_MAX_NODES,
            // Not the whole graph: the mesh on a map, else the query graph (GraphMode::Auto).
            graph: if self.full_graph {
                GraphMode::Full
            } else {
                GraphMode::Auto
            },
            clock: Some(&clock),
            max_work: None,
        };
        if self.only_ends {
            self.planner.same_obstacles_next();
        }
        if std::mem::take(&mut self.simple_rings) {
            self.planner.simple_rings_next();
        }
        let plan = self.planner.plan(scene, &options);
        self.why = crate::why::diagnose(scene, &plan);
        self.plan = Some(plan);
        self.only_ends = true;
        Ok(())
    }

    /// The work the last plan left for later ([`crate::plan::Planner::finish_passes`]),
    /// for the worker's idle time after a map's first path: the frames after it do not
    /// pay it. Plans are the same with or without it.
    pub fn finish_passes(&mut self) {
        self.planner.finish_passes();
    }

    /// Build the whole visibility graph in later plans (`true`, the default: the graph
    /// layers and the teaching panel show it) or only what the query needs (`false`: a
    /// map's navigation mesh, else A* over the graph expanded on demand; either is kept
    /// while only the start or goal moves).
    pub fn set_full_graph(&mut self, on: bool) {
        self.full_graph = on;
    }

    /// Which graph the last plan's `visible_edges` are: "full", "query" (the edges of
    /// the nodes the search expanded) or "mesh" (a map's plan over its navigation mesh:
    /// the path's own segments).
    pub fn graph_mode(&self) -> String {
        self.plan
            .as_ref()
            .map_or("full", |p| p.graph.name())
            .to_string()
    }

    /// How the last plan's query graph was made ([`crate::plan::QueryBuild::name`]): "none" (the plan
    /// built the full graph), "new", "reused" (same obstacles, new start or goal) or
    /// "edited" (a few obstacles edited in place).
    pub fn query_build(&self) -> String {
        self.planner.last_query.name().to_string()
    }

    /// How the last plan built its visibility graph: "full", "unchanged", "new base" or
    /// "reused" (the cached build while one thing is dragged).
    pub fn visibility_build(&self) -> String {
        match self.planner.visibility.last_build {
            CachedBuild::Full => "full",
            CachedBuild::Unchanged => "unchanged",
            CachedBuild::NewBase => "new base",
            CachedBuild::Reused => "reused",
        }
        .to_string()
    }

    /// Whether the last plan reached the goal (false before planning).
    pub fn reachable(&self) -> bool {
        self.plan.as_ref().is_some_and(|p| p.reachable)
    }

    /// Why the last plan has no path, in words.
    pub fn reason(&self) -> Option<String> {
        self.plan.as_ref().and_then(|p| p.reason.clone())
    }

    /// Path length (∞ when unreachable, NaN before planning).
    pub fn length(&self) -> f64 {
        self.plan.as_ref().map_or(f64::NAN, |p| p.length)
    }

    /// The safety band width used (pixels).
    pub fn margin(&self) -> f64 {
        self.plan.as_ref().map_or_else(
            || self.scene.as_ref().map_or(0.0, Scene::effective_margin),
            |p| p.margin,
        )
    }

    /// R_min in pixels (0 when the scene has no vehicle and scale).
    pub fn r_min_px(&self) -> f64 {
        self.plan.as_ref().map_or_else(
            || self.scene.as_ref().map_or(0.0, Scene::r_min_px),
            |p| p.r_min_px,
        )
    }

    /// Sweeps of the last plan's search (Dijkstra: 1).
    pub fn sweeps(&self) -> u32 {
        self.plan.as_ref().map_or(0, |p| p.sweeps)
    }

    /// The shortest path, flat `[x, y, …]` (pixel-area frame).
    pub fn path_points(&self) -> Vec<f64> {
        self.plan
            .as_ref()
            .map_or_else(Vec::new, |p| flat_points(&p.path))
    }

    /// Where the last plan started and ended its search when a map's simplified wall
    /// covered an end ([`crate::plan::Plan::nudged`]): `[sx, sy, gx, gy]`, NaN for an end
    /// planned from where it is. The path itself still begins and ends at the real ends.
    pub fn nudged_ends(&self) -> Vec<f64> {
        let ends = self.plan.as_ref().map_or([None, None], |p| p.nudged);
        ends.iter()
            .flat_map(|e| e.map_or([f64::NAN; 2], |q| [q.x, q.y]))
            .collect()
    }

    /// The shortest path as node indices D1 … Dk (0-based).
    pub fn path_nodes(&self) -> Vec<u32> {
        self.plan
            .as_ref()
            .map_or_else(Vec::new, |p| p.path_nodes.clone())
    }

    /// The smoothed path with arcs sampled (empty when smoothing is off).
    pub fn smoothed_path_points(&self) -> Vec<f64> {
        self.plan
            .as_ref()
            .and_then(|p| p.smoothed.as_ref())
            .map_or_else(Vec::new, |s| flat_points(&s.points))
    }

    /// D1 … Dk as flat points.
    pub fn nodes(&self) -> Vec<f64> {
        self.plan
            .as_ref()
            .map_or_else(Vec::new, |p| flat_points(&p.nodes))
    }

    /// Merged (and convexified) obstacles before the band; empty when the last plan did
    /// not make the obstacle stage (see [`Engine::inflated_points`]).
    pub fn obstacle_points(&self) -> Vec<f64> {
        self.made_plan().map_or_else(Vec::new, |p| {
            p.obstacles.iter().flat_map(|q| flat_points(q)).collect()
        })
    }

    /// Offsets into [`Engine::obstacle_points`] in points.
    pub fn obstacle_offsets(&self) -> Vec<u32> {
        self.made_plan()
            .map_or_else(|| vec![0], |p| flat_polygon_offsets(&p.obstacles))
    }

    /// 1 for each of [`Engine::obstacle_offsets`]' polygons the planner reshaped (merged,
    /// convexified, cleaned: [`crate::plan::Plan::reshaped`]), else 0.
    pub fn reshaped_obstacles(&self) -> Vec<u8> {
        match (self.made_plan(), &self.scene) {
            (Some(p), Some(s)) => p.reshaped(&s.obstacles).into_iter().map(u8::from).collect(),
            (Some(p), None) => vec![1; p.obstacles.len()],
            _ => Vec::new(),
        }
    }

    /// The rings the path avoids: the obstacles with the safety band. When the last plan
    /// did not make the obstacle stage (a map planned on its mesh at margin 0, which
    /// avoids the scene's own rings: [`crate::plan::Plan::obstacles`]), those rings, the
    /// stage not made only to be read here (on a 1024-cell map it was a third of the
    /// first plan in the page).
    pub fn inflated_points(&self) -> Vec<f64> {
        match self.avoided() {
            Avoided::Stage(p) => p.inflated.iter().flat_map(|q| flat_points(q)).collect(),
            Avoided::Own(s) => (Holes::flatten(&s.obstacles).0.iter())
                .flat_map(|r| flat_points(r))
                .collect(),
            Avoided::None => Vec::new(),
        }
    }

    /// Offsets into [`Engine::inflated_points`] in points.
    pub fn inflated_offsets(&self) -> Vec<u32> {
        match self.avoided() {
            Avoided::Stage(p) => flat_polygon_offsets(&p.inflated),
            Avoided::Own(s) => flat_polygon_offsets(&Holes::flatten(&s.obstacles).0),
            Avoided::None => vec![0],
        }
    }

    /// For each ring of [`Engine::inflated_offsets`] after every band's exterior (ring i
    /// is band i's), the band it is a room of: each band is its exterior and these rings.
    pub fn inflated_hole_of(&self) -> Vec<u32> {
        match self.avoided() {
            Avoided::Stage(p) => p.inflated_holes.of.clone(),
            Avoided::Own(s) => Holes::flatten(&s.obstacles).1.of,
            Avoided::None => Vec::new(),
        }
    }

    /// Visibility-graph edges as flat node-index pairs (0-based).
    pub fn visible_edges(&self) -> Vec<u32> {
        self.plan
            .as_ref()
            .map_or_else(Vec::new, |p| flat_pairs(&p.visible))
    }

    /// Every node pair the scene's test forbids, flat; empty above `max_nodes` nodes.
    pub fn forbidden_edges(&self, max_nodes: u32) -> Vec<u32> {
        self.plan.as_ref().map_or_else(Vec::new, |p| {
            flat_pairs(&p.forbidden_pairs(max_nodes as usize))
        })
    }

    /// The forbidden pairs between the nodes a picture's summary counts (the start, the
    /// goal and the node nearest each scene corner: `Plan::corner_nodes`), flat; empty
    /// above `max_nodes` nodes. The forbidden-paths layer draws these.
    pub fn forbidden_corner_edges(&self, max_nodes: u32) -> Vec<u32> {
        match (self.plan.as_ref(), self.scene.as_ref()) {
            (Some(p), Some(s)) => {
                flat_pairs(&p.forbidden_corner_pairs(&s.obstacles, max_nodes as usize))
            }
            _ => Vec::new(),
        }
    }

    /// [obstacles, visibility, search, total] in ms.
    pub fn plan_timings(&self) -> Vec<f64> {
        flat::plan_timings(&self.plan.as_ref().map(|p| p.timings).unwrap_or_default()).to_vec()
    }

    /// The label table, 1-based (see `Teaching::labels_json`).
    pub fn labels_json(&self) -> String {
        self.plan
            .as_ref()
            .map_or_else(|| "[]".into(), |p| p.labels_json())
    }

    /// The search's steps, 0-based, each with its kind in `"event"` (see
    /// `Teaching::search_trace_json`; empty above 500 nodes).
    pub fn search_trace_json(&self) -> String {
        self.plan
            .as_ref()
            .map_or_else(|| "[]".into(), |p| p.search_trace_json())
    }

    /// Why segment a–b (0-based nodes) is or is not forbidden: both tests, the exact one's
    /// entry and exit, the paper's detection points (see `teach::SegmentExplanation`).
    pub fn explain_segment_json(&self, a: u32, b: u32) -> String {
        self.plan.as_ref().map_or_else(
            || "null".into(),
            |p| p.explain_segment_json(a as usize, b as usize),
        )
    }

    /// Each node's banded obstacle and vertex, flat `[obstacle, vertex, …]` per node D1 … Dk
    /// (`-1, -1` for the start and the goal): what the teaching panel names edges by.
    pub fn node_obstacles(&self) -> Vec<i32> {
        self.plan.as_ref().map_or_else(Vec::new, |p| {
            p.node_owners()
                .iter()
                .flat_map(|o| o.map_or([-1, -1], |(pi, vi)| [pi as i32, vi as i32]))
                .collect()
        })
    }

    /// Pairs where the paper's test and the exact one disagree (empty above 300 nodes).
    pub fn disagreements(&self) -> Vec<u32> {
        self.plan
            .as_ref()
            .map_or_else(Vec::new, |p| flat_pairs(&p.disagreements(300)))
    }

    /// Nodes visible from `node` in the searched graph.
    pub fn visible_from(&self, node: u32) -> Vec<u32> {
        self.plan
            .as_ref()
            .map_or_else(Vec::new, |p| p.visible_from(node))
    }

    /// "Paper vs exact" on the stored scene: planned with both segment tests (the paper's
    /// up to [`crate::teach::compare::PAPER_MAX_NODES`] nodes), as
    /// [`crate::teach::compare::Comparison`]'s JSON; "null" without a scene. The Learn
    /// panel reads it from the planning worker, so no map is planned for it on the page.
    pub fn comparison_json(&self) -> String {
        use crate::teach::compare::{Comparison, PAPER_MAX_NODES};
        self.scene.as_ref().map_or_else(
            || "null".into(),
            |s| Comparison::of(s, PAPER_MAX_NODES).to_json(),
        )
    }

    /// The last plan's diagnosis when it found no path, as the plan JSON's `why`
    /// ([`crate::why::Why::to_json`]); "null" when it found one or before planning.
    pub fn why_json(&self) -> String {
        self.why
            .as_ref()
            .map_or_else(|| "null".into(), |w| w.to_json())
    }
}
