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
use crate::plan::{GraphMode, Plan, PlanOptions, Planner};
use crate::scene::Scene;
use crate::stages::visibility::CachedBuild;
use crate::wasm_convert as flat;
use crate::wasm_convert::{flat_pairs, flat_points, flat_polygon_offsets};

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
    /// The last plan's diagnosis when it found no path (`why::diagnose`).
    why: Option<crate::why::Why>,
    /// Work kept between plans: the full graph while one thing is dragged, the query
    /// graph while only the start or goal moves.
    planner: Planner,
    /// Whether plans build the whole visibility graph (for the layers and the teaching
    /// panel that show it) or only what the query needs.
    full_graph: bool,
    /// The last map opened (PGM with or without YAML, or Moving AI grid).
    map: Option<crate::scene::occupancy::OccupancyMap>,
    /// Only the ends moved since the last plan ([`Engine::set_ends`]): the next plan
    /// need not compare the obstacles with the kept ones.
    only_ends: bool,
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
        }
    }
}

impl Default for Engine {
    fn default() -> Self {
        Engine::new()
    }
}

// ---- vision: detection entry points and stage arrays ---------------------------------

/// Detect obstacles and turning points: exactly the CLI's `detect` JSON (without timing).
#[wasm_bindgen]
pub fn detect_json(
    rgba: &[u8],
    width: u32,
    height: u32,
    options_json: &str,
) -> Result<String, JsError> {
    let opts = crate::detect::DetectOptions::from_json(options_json).map_err(js_error)?;
    let found = Detector::new()
        .detect(rgba, width, height, &opts)
        .map_err(js_error)?;
    Ok(found.to_json())
}

/// Dark (#202020) polygons on white as RGBA; `xy` is `[x0, y0, …]`, `offsets`
/// `[0, n0, n0+n1, …]` in points. Out-of-range offsets are clamped, sizes capped at the
/// image limit.
#[wasm_bindgen]
pub fn render_polygons_rgba(
    xy: &[f64],
    offsets: &[u32],
    width: u32,
    height: u32,
    antialias: bool,
) -> Vec<u8> {
    let side = crate::error::MAX_IMAGE_SIDE;
    let (w, h) = (width.min(side), height.min(side));
    crate::raster::render_polygons(
        &flat::polygons_clamped(xy, offsets),
        w,
        h,
        crate::raster::DARK,
        crate::raster::WHITE,
        antialias,
    )
}

impl Engine {
    fn objects(&self) -> &[crate::detect::DetectedObject] {
        self.detection
            .as_ref()
            .map_or(&[], |d| d.objects.as_slice())
    }

    /// Concatenate one per-object list with its offsets (in items).
    fn offsets_of(&self, len: impl Fn(&crate::detect::DetectedObject) -> usize) -> Vec<u32> {
        flat::offsets(self.objects().iter().map(len))
    }
}

#[wasm_bindgen]
impl Engine {
    /// Run detection on RGBA pixels, keeping the result and reusing the buffers.
    pub fn detect(
        &mut self,
        rgba: &[u8],
        width: u32,
        height: u32,
        options_json: &str,
    ) -> Result<(), JsError> {
        let opts = crate::detect::DetectOptions::from_json(options_json).map_err(js_error)?;
        self.detection = None;
        let found = self
            .detector
            .detect_with_clock(rgba, width, height, &opts, &now_ms)
            .map_err(js_error)?;
        self.detection = Some(found);
        Ok(())
    }

    /// The last detected image's width in pixels (0 before detection).
    pub fn image_width(&self) -> u32 {
        self.detection.as_ref().map_or(0, |d| d.width)
    }

    /// The last detected image's height in pixels (0 before detection).
    pub fn image_height(&self) -> u32 {
        self.detection.as_ref().map_or(0, |d| d.height)
    }

    /// The binarization threshold used.
    pub fn threshold(&self) -> u8 {
        self.detection.as_ref().map_or(0, |d| d.threshold)
    }

    /// The curvature threshold Tc used (formula 5).
    pub fn tc(&self) -> f64 {
        self.detection.as_ref().map_or(0.0, |d| d.tc)
    }

    /// Grey-level histogram (256 counts).
    pub fn histogram(&self) -> Vec<u32> {
        self.detector.histogram().to_vec()
    }

    /// Grey levels, width × height.
    pub fn gray(&self) -> Vec<u8> {
        self.detector.gray().to_vec()
    }

    /// Binary image, width × height, 1 = obstacle.
    pub fn binary(&self) -> Vec<u8> {
        self.detector.binary().to_vec()
    }

    /// Sobel edge map, width × height, 1 = edge.
    pub fn edges(&self) -> Vec<u8> {
        self.detector.edges().to_vec()
    }

    /// How many objects the last detection kept.
    pub fn object_count(&self) -> u32 {
        self.objects().len() as u32
    }

    /// Every object's ordered boundary pixels, flat `[x, y, …]` (pixel indices).
    pub fn boundary_points(&self) -> Vec<u32> {
        self.objects()
            .iter()
            .flat_map(|o| o.boundary.iter().flat_map(|p| [p[0], p[1]]))
            .collect()
    }

    /// Offsets into [`Engine::boundary_points`] in points, one per object plus one.
    pub fn boundary_offsets(&self) -> Vec<u32> {
        self.offsets_of(|o| o.boundary.len())
    }

    /// k-cosine g of every boundary point, aligned with `boundary_points`.
    pub fn boundary_g(&self) -> Vec<f32> {
        self.objects()
            .iter()
            .flat_map(|o| o.g.iter().copied())
            .collect()
    }

    /// Candidates (g > Tc) as indices into each object's boundary.
    pub fn candidate_indices(&self) -> Vec<u32> {
        self.objects()
            .iter()
            .flat_map(|o| o.candidates.iter().copied())
            .collect()
    }

    /// Offsets into [`Engine::candidate_indices`], one per object plus one.
    pub fn candidate_offsets(&self) -> Vec<u32> {
        self.offsets_of(|o| o.candidates.len())
    }

    /// Kept turning points as indices into each object's boundary.
    pub fn corner_indices(&self) -> Vec<u32> {
        self.objects()
            .iter()
            .flat_map(|o| o.corners.iter().copied())
            .collect()
    }

    /// Offsets into [`Engine::corner_indices`], one per object plus one.
    pub fn corner_offsets(&self) -> Vec<u32> {
        self.offsets_of(|o| o.corners.len())
    }

    /// Turning points (refined, or raw with `raw`), flat `[x, y, …]`.
    pub fn turning_points(&self) -> Vec<f64> {
        self.objects()
            .iter()
            .flat_map(|o| o.turning_points.iter().flat_map(|p| [p.x, p.y]))
            .collect()
    }

    /// Offsets into [`Engine::turning_points`] in points, one per object plus one.
    pub fn turning_point_offsets(&self) -> Vec<u32> {
        self.offsets_of(|o| o.turning_points.len())
    }

    /// `[gray, threshold, edges, boundaries, corners, total]` in ms for the last detect.
    pub fn detect_timings(&self) -> Vec<f64> {
        flat::detect_timings(
            &self
                .detection
                .as_ref()
                .map(|d| d.timings)
                .unwrap_or_default(),
        )
        .to_vec()
    }
}

// ---- planner: scene, plan and teaching accessors -------------------------------------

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

/// Scenes up to this many nodes get a search trace (teaching); larger ones skip it.
const TRACE_MAX_NODES: usize = 500;

#[wasm_bindgen]
impl Engine {
    /// Parse, validate and store a scene (obstacles and all settings).
    pub fn set_scene(&mut self, scene_json: &str) -> Result<(), JsError> {
        self.scene = Some(Scene::from_json(scene_json).map_err(js_error)?);
        self.only_ends = false;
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
        let (start, goal, obstacles) = flat::geometry(start_goal, xy, offsets)
            .map_err(|m| JsError::new(&format!("scene: {m}")))?;
        let mut scene = match &self.scene {
            Some(s) => s.clone(),
            None => Scene::new(start, goal, Vec::new()),
        };
        scene.start = start;
        scene.goal = goal;
        // Holes travel only in the scene JSON: an edit that changes the obstacle count
        // (added or deleted obstacle) drops them rather than pairing rooms with the wrong wall.
        if scene.holes.len() != obstacles.len() {
            scene.holes.clear();
        }
        scene.obstacles = obstacles;
        scene.validate().map_err(js_error)?;
        self.scene = Some(scene);
        self.only_ends = false;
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
        let nodes = scene.obstacles.iter().map(Vec::len).sum::<usize>() + 2;
        let clock = || now_ms();
        let options = PlanOptions {
            trace: self.full_graph && nodes <= TRACE_MAX_NODES,
            graph: if self.full_graph {
                GraphMode::Full
            } else {
                GraphMode::Query
            },
            clock: Some(&clock),
            max_work: None,
        };
        if self.only_ends {
            self.planner.same_obstacles_next();
        }
        let plan = self.planner.plan(scene, &options);
        self.why = crate::why::diagnose(scene, &plan);
        self.plan = Some(plan);
        self.only_ends = true;
        Ok(())
    }

    /// Build the whole visibility graph in later plans (`true`, the default: the graph
    /// layers and the teaching panel show it) or only what the query needs (`false`:
    /// A* over the graph expanded on demand, kept while only the start or goal moves).
    pub fn set_full_graph(&mut self, on: bool) {
        self.full_graph = on;
    }

    /// Which graph the last plan's `visible_edges` are: "full", or "query" (the edges of
    /// the nodes the search expanded).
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

    /// Merged (and convexified) obstacles before the band.
    pub fn obstacle_points(&self) -> Vec<f64> {
        self.plan.as_ref().map_or_else(Vec::new, |p| {
            p.obstacles.iter().flat_map(|q| flat_points(q)).collect()
        })
    }

    /// Offsets into [`Engine::obstacle_points`] in points.
    pub fn obstacle_offsets(&self) -> Vec<u32> {
        self.plan
            .as_ref()
            .map_or_else(|| vec![0], |p| flat_polygon_offsets(&p.obstacles))
    }

    /// 1 for each of [`Engine::obstacle_offsets`]' polygons the planner reshaped (merged,
    /// convexified, cleaned: [`crate::plan::Plan::reshaped`]), else 0.
    pub fn reshaped_obstacles(&self) -> Vec<u8> {
        match (&self.plan, &self.scene) {
            (Some(p), Some(s)) => p.reshaped(&s.obstacles).into_iter().map(u8::from).collect(),
            (Some(p), None) => vec![1; p.obstacles.len()],
            _ => Vec::new(),
        }
    }

    /// Obstacles with the safety band.
    pub fn inflated_points(&self) -> Vec<f64> {
        self.plan.as_ref().map_or_else(Vec::new, |p| {
            p.inflated.iter().flat_map(|q| flat_points(q)).collect()
        })
    }

    /// Offsets into [`Engine::inflated_points`] in points.
    pub fn inflated_offsets(&self) -> Vec<u32> {
        self.plan
            .as_ref()
            .map_or_else(|| vec![0], |p| flat_polygon_offsets(&p.inflated))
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

    /// [obstacles, visibility, search, total] in ms.
    pub fn plan_timings(&self) -> Vec<f64> {
        flat::plan_timings(&self.plan.as_ref().map(|p| p.timings).unwrap_or_default()).to_vec()
    }

    /// The label table, 1-based (see `Plan::labels_json`).
    pub fn labels_json(&self) -> String {
        self.plan
            .as_ref()
            .map_or_else(|| "[]".into(), |p| p.labels_json())
    }

    /// The search's steps, 0-based, each with its kind in `"event"` (see
    /// `Plan::search_trace_json`; empty above 500 nodes).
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
}

// ---- share links ------------------------------------------------------------------------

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

/// Read a share link (`location.hash` as is: `#` and percent-encoding allowed) into
/// `{"scene":<scene JSON>,"ui":<UI JSON>}`; a bad link throws an `Error` whose message says
/// what is wrong, for the page to show.
#[wasm_bindgen]
pub fn decode_link(hash: &str) -> Result<String, JsError> {
    let (scene, view) = crate::scene::link::decode_link(hash).map_err(js_error)?;
    Ok(flat::link_json(&scene, &view))
}

// ---- maps: pictures read as maps, ROS map_server PGM (+ YAML), Moving AI grids, waypoints

mod maps;

// ---- defaults the app builds its controls from -----------------------------------------

/// Detection defaults and ranges as JSON ([`DetectOptions::limits_json`](crate::detect::DetectOptions::limits_json)):
/// the app's detection fields take their min, max and starting value from here, so the app
/// and the CLI start from the same settings.
#[wasm_bindgen(js_name = detectLimits)]
pub fn detect_limits() -> String {
    crate::detect::DetectOptions::limits_json()
}

/// The layers a new map shows (`Layers::default`), as the share link's layer JSON
/// (`{"image":true,…,"labels":false}`).
#[wasm_bindgen(js_name = defaultLayers)]
pub fn default_layers() -> String {
    flat::default_layers_json()
}

// ---- SVG drawings -----------------------------------------------------------------------

#[wasm_bindgen]
impl Engine {
    /// An SVG drawing as scene JSON ([`crate::scene::svg::import_svg`]); the engine's state
    /// is unchanged, so a refused drawing leaves the map as it was.
    pub fn import_svg(&self, svg: &str) -> Result<String, JsError> {
        crate::scene::svg::import_svg(svg)
            .map(|s| s.to_json())
            .map_err(js_error)
    }

    // ---- why there is no path -----------------------------------------------------------

    /// The last plan's diagnosis when it found no path, as the plan JSON's `why`
    /// ([`crate::why::Why::to_json`]); "null" when it found one or before planning.
    pub fn why_json(&self) -> String {
        self.why
            .as_ref()
            .map_or_else(|| "null".into(), |w| w.to_json())
    }
}
