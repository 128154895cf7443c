//! The planning pipeline (stages 6–9): a [`Scene`] → obstacles → safety band →
//! visibility graph → shortest path, as one [`Plan`] that keeps every stage's result
//! for drawing and teaching.
//!
//! ```
//! use turnpath::scene::Scene;
//! let scene = Scene::from_json(r#"{"start":[0,0],"goal":[10,0],
//!     "obstacles":[[[4,-1],[6,-1],[6,1],[4,1]]]}"#).unwrap();
//! let p = turnpath::plan::plan(&scene);
//! assert!(p.reachable);
//! assert!((p.length - 2.0 * (17f64).sqrt() - 2.0).abs() < 1e-12);
//! ```

use crate::geom::{orient, Bbox, Orientation, Point, Polygon, Ring};
use crate::scene::units::obstacle_name;
use crate::scene::{Scene, SearchMethod, VisibilityMethod};
use crate::stages::obstacles::KeptPieces;
use crate::stages::path::{
    astar_partial, dijkstra, modified_dijkstra, Label, SearchResult, TraceEvent,
};
use crate::stages::smooth::{smooth_path, SmoothPath};
use crate::stages::visibility::{
    block_outside, build_visibility_with_holes, Holes, LazyGraph, VisibilityCache, VisibilityGraph,
    VisibilityOptions, MAX_WORK,
};
use std::sync::Arc;

mod box_edge;
mod json;
mod mesh;
pub use json::PlanJsonExtras;
mod nudge;
mod reason;
mod stage;
use box_edge::BoxRules;
use reason::{corner_reason, unreachable_reason};
use stage::Stage;
pub use stage::Staged;

/// Planner stage timings in milliseconds (filled when a clock is given).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlanTimings {
    /// Stage 6–7: obstacles and their safety band.
    pub obstacles: f64,
    /// Stage 8: the visibility graph.
    pub visibility: f64,
    /// Stage 9: the search.
    pub search: f64,
    /// The whole plan.
    pub total: f64,
}

/// Which graph the planner builds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GraphMode {
    /// The default: [`Self::Mesh`] on a map's scene ([`Scene::is_map`]: big real maps,
    /// where the query graph's cost follows the map), [`Self::Query`] on a drawing. A
    /// plan's [`Plan::graph`] names the one it used, never this.
    #[default]
    Auto,
    /// Only what the query needs: A* over the visibility graph expanded on demand
    /// ([`LazyGraph`]); the plan's `visible` edges are those of the nodes this query
    /// expanded (not those earlier queries on a kept graph found: [`LazyGraph::graph`]).
    /// Used when the scene asks for the exact test and Dijkstra and nothing needs the
    /// whole graph; otherwise the planner builds the full graph.
    Query,
    /// The whole visibility graph (what the graph layers, the teaching panel and
    /// `--svg` show), searched by the scene's method.
    Full,
    /// A navigation mesh of the free region and an interval search over it (Polyanya,
    /// [`crate::stages::mesh`]): the cost follows the path, not the map. The plan's
    /// `visible` edges are the path's, its `nodes` the path's own and `expanded` the
    /// search nodes expanded (the unit of the work cap here). Rooms in bands are the
    /// holes of its rings. Where the mesh does not apply, as [`Self::Query`]: two rings
    /// that cross (scene obstacles overlapping without a band), an end in the box's wall,
    /// the paper's test, the modified search or a trace (they need the whole graph).
    /// Natively and in the page alike (its triangulation is turnpath's own,
    /// [`crate::stages::mesh::cdt`]); exact (the proptests `mesh_*_at_the_full_graphs_length` check it against the full graph).
    Mesh,
}

impl GraphMode {
    /// `"query"`, `"full"` or `"mesh"` (the plan JSON's `graph`; `"auto"` is never a
    /// plan's).
    pub fn name(self) -> &'static str {
        match self {
            GraphMode::Auto => "auto",
            GraphMode::Query => "query",
            GraphMode::Full => "full",
            GraphMode::Mesh => "mesh",
        }
    }
}

/// Options that change what is built and recorded, not the path's length.
#[derive(Clone, Copy, Default)]
pub struct PlanOptions<'a> {
    /// Record the search's step trace (for teaching; implies the full graph).
    pub trace: bool,
    /// Build the whole graph or only what the query needs.
    pub graph: GraphMode,
    /// Clock for the stage timings, in milliseconds (timings are 0 without one).
    pub clock: Option<&'a dyn Fn() -> f64>,
    /// The work cap of the visibility tests, in work units
    /// ([`crate::stages::visibility::MAX_WORK`] when `None`): the query graph's passes
    /// and each full build stop past it, and the plan has no path and says the map is
    /// too large.
    pub max_work: Option<f64>,
}

/// Everything the planner worked out.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Plan {
    /// Cleaned obstacles before the band: with `convexify` merged and convex, without it
    /// one per scene obstacle, or per region of one whose outline crosses itself (their
    /// bands merge instead: see `obstacle_band`).
    /// Rings: every polygon's exterior (ring i is obstacle i), then its rooms
    /// ([`Self::obstacle_holes`]).
    /// This and the other obstacle-stage fields are [`Staged`]: a plan that did not need
    /// them (a map on its mesh at margin 0) makes them when first read.
    pub obstacles: Staged<Vec<Ring>>,
    /// Which of `obstacles`' rings are rooms (holes).
    pub obstacle_holes: Staged<Holes>,
    /// For each banded obstacle, the scene's obstacle indices merged into it.
    pub obstacle_sources: Staged<Vec<Vec<usize>>>,
    /// For each obstacle, the index of the banded obstacle that holds it (without
    /// `convexify`, obstacles whose bands touch or overlap share one).
    pub obstacle_band: Staged<Vec<usize>>,
    /// The same obstacles offset by the margin: what the path must avoid. Rings: every
    /// band's exterior (ring i is banded obstacle i), then the free rooms inside the bands
    /// ([`Self::inflated_holes`]); no ring is bridged to another.
    pub inflated: Staged<Vec<Ring>>,
    /// Which of `inflated`'s rings are rooms (holes), and of which band.
    pub inflated_holes: Staged<Holes>,
    /// Whether the obstacles are convex (the scene's `convexify`).
    pub convex: bool,
    /// Network nodes: D1 = start, the inflated obstacles' vertices in order, Dk = goal.
    pub nodes: Vec<Point>,
    /// Visibility-graph edges as node-index pairs (a < b), pruned to the segments a
    /// shortest path can use (exact test) or all connected pairs (paper's test).
    pub visible: Vec<[u32; 2]>,
    /// Length of each visible edge.
    pub lengths: Vec<f64>,
    /// Segments the forbidden-path test examined, and how many it rejected
    /// (see [`crate::stages::visibility`]).
    pub candidates: usize,
    /// Examined segments the test rejected.
    pub forbidden: usize,
    /// Nodes strictly inside a banded obstacle (connect to nothing).
    pub blocked: Vec<bool>,
    /// The forbidden-path test used (the scene's).
    pub visibility: VisibilityMethod,
    /// The search used (the scene's).
    pub search: SearchMethod,
    /// Whether the goal can be reached.
    pub reachable: bool,
    /// Why there is no path, in words (None when reachable).
    pub reason: Option<String>,
    /// The visibility build stopped at its work cap, so no path is given (`reason` says
    /// the map is too large to plan exactly): unknown, not unreachable.
    pub truncated: bool,
    /// Node indices of the shortest path, D1 … Dk.
    pub path_nodes: Vec<u32>,
    /// The shortest path as points, start to goal (pixel-area frame).
    pub path: Vec<Point>,
    /// Path length (∞ when unreachable).
    pub length: f64,
    /// The safety band width used (pixels).
    pub margin: f64,
    /// R_min in pixels (0 without a vehicle and scale).
    pub r_min_px: f64,
    /// Node labels L(i) after the search (0-based here).
    pub labels: Vec<Label>,
    /// The search's steps (only with [`PlanOptions::trace`]).
    pub trace: Vec<TraceEvent>,
    /// Sweeps of the modified search (Dijkstra: 1).
    pub sweeps: u32,
    /// Which graph `visible` is: the whole graph, the edges of the nodes the query
    /// expanded, or the mesh's path (never [`GraphMode::Auto`]).
    pub graph: GraphMode,
    /// Per-node passes the query ran, or the search nodes the mesh's search expanded (0
    /// for a full build).
    pub expanded: usize,
    /// A bounded scene's free box (the world box shrunk by the band); nodes outside it
    /// are blocked.
    pub world: Option<Bbox>,
    /// The car-like smoothed path (scene `smooth` with a vehicle).
    pub smoothed: Option<SmoothPath>,
    /// Why each of the smoothed path's sharp corners (`smoothed.infeasible`, in order)
    /// stays sharp, in words: the scene's unit, obstacles 1-based.
    pub smooth_reasons: Vec<String>,
    /// Where the start and the goal were planned from when a map's corner simplification
    /// covered them but not their free pixel: the nearest point of the wall's edge in
    /// that pixel (`None`: planned from where they are). See `nudge.rs`.
    pub nudged: [Option<Point>; 2],
    /// Stage timings in milliseconds (zero without a clock).
    pub timings: PlanTimings,
}

/// A planner that keeps work between plans: the full graph's [`VisibilityCache`] (while
/// one thing is dragged) and the on-demand graph (while only the start or goal moves).
/// Every plan equals a fresh one.
#[derive(Debug, Default)]
pub struct Planner {
    /// The full build's cache (its `last_build` says how the last full graph was made).
    pub visibility: VisibilityCache,
    lazy: Option<LazyGraph>,
    /// The last plan's obstacle stage and what it was made from (see [`Planner::obstacles`]).
    obstacles: Option<(ObstacleKey, Stage)>,
    /// Each obstacle's convex polygon and band from the last build (a drag bands one).
    pieces: KeptPieces,
    /// How the last plan's query graph was made.
    pub last_query: QueryBuild,
    /// Set by [`Planner::same_obstacles_next`].
    trust_obstacles: bool,
    /// Set by [`Planner::simple_rings_next`].
    simple_rings: bool,
    /// The mesh of the last [`GraphMode::Mesh`] plan's obstacles.
    mesh: mesh::MeshCache,
}

/// What the obstacle stage reads from a scene: equal keys give equal stages.
#[derive(Debug, Clone, PartialEq)]
struct ObstacleKey {
    obstacles: Arc<Vec<Polygon>>,
    convexify: bool,
    margin: f64,
}

/// How a plan's on-demand graph was made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum QueryBuild {
    /// No query graph: the plan built the full graph.
    #[default]
    None,
    /// A new graph over new obstacles.
    New,
    /// The last plan's graph, the same obstacles with new start and goal.
    Reused,
    /// The last plan's graph following an edit of a few of its obstacles
    /// ([`LazyGraph::edit_obstacles`]).
    Edited,
    /// A navigation mesh built for these obstacles ([`GraphMode::Mesh`]).
    Mesh,
    /// The last plan's navigation mesh, the same obstacles with new start and goal.
    MeshReused,
    /// The last plan's navigation mesh patched round an obstacle edit
    /// ([`crate::stages::mesh::EditableMesh::edit`]).
    MeshPatched,
}

impl QueryBuild {
    /// Its name in the wasm API and the benchmarks.
    pub fn name(self) -> &'static str {
        match self {
            QueryBuild::None => "none",
            QueryBuild::New => "new",
            QueryBuild::Reused => "reused",
            QueryBuild::Edited => "edited",
            QueryBuild::Mesh => "mesh",
            QueryBuild::MeshReused => "mesh reused",
            QueryBuild::MeshPatched => "mesh patched",
        }
    }
}

/// Plan a scene with the default options (the query graph, no trace, no clock).
pub fn plan(scene: &Scene) -> Plan {
    Planner::default().plan(scene, &PlanOptions::default())
}

/// Plan a scene with `options`.
pub fn plan_with(scene: &Scene, options: &PlanOptions) -> Plan {
    Planner::default().plan(scene, options)
}

impl Planner {
    /// Plan `scene`, reusing what this planner kept from its last plan where it still
    /// holds.
    pub fn plan(&mut self, scene: &Scene, options: &PlanOptions) -> Plan {
        let now = || options.clock.map_or(0.0, |c| c());
        let t0 = now();
        let margin = scene.effective_margin();
        let obs = self.obstacles(scene, margin);
        let t1 = now();
        let world = world_box(scene, margin);
        // A kept mesh of the scene's own rings (no band, no hulls) spares the nudge its test
        // of every ring where it holds an end strictly inside a free triangle.
        // (A map's only: a drawn scene plans on the query graph.)
        // An edit patches the kept mesh first (where it applies), so that it answers here.
        self.mesh.advance(scene, &obs, world);
        let own = margin == 0.0 && !scene.convexify && scene.is_map();
        let free = |p| own && self.mesh.free_at(obs.id(), p);
        let (ends, nudged) = nudge::ends_unless(scene, free);
        // Without a band the box's rules read the scene's own rings (the union's are rounded).
        let walls: Vec<&[Point]> = if margin == 0.0 {
            scene.obstacles.iter().map(|o| &o.exterior[..]).collect()
        } else {
            let made = obs.made(&mut self.pieces);
            made.inflated.iter().map(|r| &r[..]).collect()
        };
        let rules = BoxRules::new(world, ends, &walls);
        if let Some(i) = obs.tangled {
            return tangled_plan(scene, obs, i, (margin, world), [t0, t1], now);
        }
        let full = options.graph == GraphMode::Full
            || options.trace
            || scene.visibility == VisibilityMethod::Paper
            || scene.search == SearchMethod::Modified;
        let max_work = options.max_work.unwrap_or(MAX_WORK);
        let (queried, mode, expanded) =
            self.mesh_or_query(scene, options, full, &obs, (ends, world, max_work), &rules);
        let (graph, result, t2) = match queried {
            Some((g, r)) => (g, r, now()),
            None => {
                self.last_query = QueryBuild::None;
                let mut vis = VisibilityOptions::new(scene.visibility, obs.convex);
                vis.max_work = max_work;
                let made = obs.made(&mut self.pieces);
                // (Rooms only without `convexify`, which the cache does not keep.)
                let mut graph = if made.holes.any() {
                    build_visibility_with_holes(ends[0], ends[1], &made.inflated, &made.holes, &vis)
                } else {
                    self.visibility
                        .build(ends[0], ends[1], &made.inflated, &vis)
                };
                block_outside(&mut graph, &world);
                rules.apply(&mut graph);
                let t2 = now();
                let k = graph.nodes.len();
                let result = match scene.search {
                    SearchMethod::Dijkstra => {
                        dijkstra(k, &graph.edges, &graph.lengths, options.trace)
                    }
                    SearchMethod::Modified => {
                        modified_dijkstra(k, &graph.edges, &graph.lengths, options.trace)
                    }
                };
                (graph, result, t2)
            }
        };
        // (The mesh's free areas, when its search found no path: for the reason.)
        let areas = self.mesh.areas.filter(|_| mode == GraphMode::Mesh);
        let mut p = finish_plan(
            scene,
            obs,
            (graph, result, areas),
            (margin, world),
            [t0, t1, t2],
            now,
        );
        p.graph = mode;
        p.nudged = nudged;
        if p.reachable {
            // The step from the real end to the point planned from is part of the path.
            if let Some(q) = nudged[0] {
                p.path.insert(0, scene.start);
                p.length += (q - scene.start).norm();
            }
            if let Some(q) = nudged[1] {
                p.path.push(scene.goal);
                p.length += (scene.goal - q).norm();
            }
        }
        p.expanded = if mode != GraphMode::Full { expanded } else { 0 };
        p
    }

    /// The obstacle stage of `scene`, the last plan's when the scene's obstacles, holes,
    /// convexify and margin are the same (a moved start or goal, a changed search or
    /// layer): copying it costs a fraction of building it again. When a few obstacles
    /// changed, the last stage's edit ([`stage::Lineage::edited`]): what follows reads
    /// only those (the tangle check, a kept mesh's patch).
    fn obstacles(&mut self, scene: &Scene, margin: f64) -> Stage {
        let trusted = std::mem::take(&mut self.trust_obstacles);
        let check_tangles = !std::mem::take(&mut self.simple_rings);
        if let (true, Some((_, obs))) = (trusted, &self.obstacles) {
            return obs.clone();
        }
        // One pass over the obstacles: the same ones (the last stage), or an edit of a
        // few of them (as many, the same convexify and margin, the changed ones keeping
        // their rooms' count), which is that stage's edit (see `stage.rs`).
        let edit = self.obstacles.take().and_then(|(k, obs)| {
            let (old, new) = (&k.obstacles, &scene.obstacles);
            let alike = k.convexify == scene.convexify
                && k.margin.to_bits() == margin.to_bits()
                && old.len() == new.len();
            if !alike {
                return None;
            }
            let changed: Vec<usize> = (0..new.len()).filter(|&i| old[i] != new[i]).collect();
            let rooms = |&i: &usize| old[i].interiors.len() == new[i].interiors.len();
            changed.iter().all(rooms).then_some((k, obs, changed))
        });
        let obs = match edit {
            Some((k, obs, changed)) if changed.is_empty() => {
                self.obstacles = Some((k, obs.clone()));
                return obs;
            }
            Some((k, last, changed)) => {
                // The stage's copy of the obstacles updated in place when no plan shares
                // it (the last stage holds it too: let that go first), so that an edit
                // copies what it changed, not the map.
                let parent = last.lineage();
                let mut input = k.obstacles;
                drop(last);
                match Arc::get_mut(&mut input) {
                    Some(mine) => {
                        for &i in &changed {
                            mine[i].clone_from(&scene.obstacles[i]);
                        }
                    }
                    None => input = Arc::new(scene.obstacles.clone()),
                }
                parent.edited(input, changed, check_tangles)
            }
            // Built when first needed (see `stage.rs`).
            None => Stage::new(
                Arc::new(scene.obstacles.clone()),
                scene.convexify,
                margin,
                check_tangles,
            ),
        };
        let key = ObstacleKey {
            obstacles: Arc::clone(obs.input()),
            convexify: scene.convexify,
            margin,
        };
        self.obstacles = Some((key, obs.clone()));
        obs
    }

    /// The caller's word that the next plan's obstacles, holes, convexify and margin are
    /// the last plan's (only the start or goal moved): that plan skips comparing them,
    /// O(n) per re-plan. A word given wrongly plans the old obstacles.
    pub fn same_obstacles_next(&mut self) {
        self.trust_obstacles = true;
    }

    /// The caller's word that no ring of the next plan's obstacles crosses itself or runs
    /// along itself (an importer's exact crack rings, which may only touch themselves at a
    /// corner: `wasm::Engine`'s open), so none can be too tangled to read: that plan reads
    /// none for tangles (a tenth of a 512-cell map's first plan in wasm); edits after it
    /// are read as ever. A word given wrongly plans a tangled outline as if it were not.
    pub fn simple_rings_next(&mut self) {
        self.simple_rings = true;
    }

    /// The work a first plan left for later, for idle time after a first path; plans are
    /// the same with or without it. The kept query graph's passes in parts (see
    /// [`LazyGraph::finish_partials`]): the rest of the visibility tests, so that the next
    /// queries on the same obstacles (the ends moved) find every expanded corner's list
    /// whole. And a map's banded obstacles when its mesh answered without them: a frame
    /// whose end is dragged into a wall names that wall from them, and would make them
    /// then (tens of ms on a 1024-cell city, once per map).
    pub fn finish_passes(&mut self) {
        if let Some(l) = self.lazy.as_mut() {
            l.finish_partials();
        }
        if let Some((_, obs)) = &self.obstacles {
            obs.made(&mut self.pieces);
        }
    }

    /// A* over the on-demand graph (kept when only the ends moved); `None` when its work
    /// ran past the full build's budget (the full build then bounds the worst case). Past
    /// `max_work` work units the search stops: the graph found so far, `truncated`, and
    /// no path.
    fn query(
        &mut self,
        [start, goal]: [Point; 2],
        obs: &Stage,
        (world, max_work): (Option<Bbox>, f64),
        rules: &BoxRules,
    ) -> Option<(VisibilityGraph, SearchResult)> {
        let made = obs.made(&mut self.pieces);
        let (inflated, convex) = (&made.inflated, obs.convex);
        let holes = &*made.holes;
        let kept = match self.lazy.as_mut() {
            Some(l) if l.holes() == holes && l.same_obstacles(inflated, convex, world) => {
                Some(QueryBuild::Reused)
            }
            Some(l) => l
                .edit_obstacles(inflated, holes, convex, world)
                .then_some(QueryBuild::Edited),
            None => None,
        };
        let lazy = match (kept, self.lazy.as_mut()) {
            (Some(how), Some(l)) => {
                l.set_ends(start, goal);
                self.last_query = how;
                l
            }
            _ => {
                self.last_query = QueryBuild::New;
                self.lazy.insert(LazyGraph::shared_with_holes(
                    start,
                    goal,
                    Arc::clone(inflated),
                    holes,
                    convex,
                    world,
                ))
            }
        };
        let nodes = lazy.nodes().to_vec();
        let k = nodes.len();
        let result = astar_partial(&nodes, |u, ask, out| {
            let rest = lazy.successors(u, ask, out);
            rules.keep(out, u, k);
            (!lazy.over_budget() && lazy.work() as f64 <= max_work).then_some(rest)
        });
        if result.is_none() && lazy.work() as f64 > max_work {
            // Past the cap: no full build (it would cost more), no path.
            let mut g = lazy.graph();
            g.truncated = true;
            self.lazy = None;
            let none = dijkstra(g.nodes.len(), &[], &[], false);
            return Some((g, none));
        }
        match result {
            Some(r) => {
                let mut g = lazy.graph();
                rules.apply(&mut g);
                Some((g, r))
            }
            None => {
                self.lazy = None;
                None
            }
        }
    }
}

/// A `bounded` scene's free box: [0, width] × [0, height] shrunk by the band (the map's
/// edge is a wall and grows inward like any other); `None` for an open world.
fn world_box(scene: &Scene, margin: f64) -> Option<Bbox> {
    scene.bounded.then_some(Bbox {
        min_x: margin,
        min_y: margin,
        max_x: scene.width - margin,
        max_y: scene.height - margin,
    })
}

/// The path's nodes without those it passes straight through (exactly collinear, between
/// their neighbours): the same polyline. A search may tie between a straight edge and the
/// same line through a node on it, such as a room bridge's end on a wall (not a corner).
fn without_straight_bends(path: Vec<u32>, nodes: &[Point]) -> Vec<u32> {
    if path.len() < 3 {
        return path;
    }
    let mut out: Vec<u32> = Vec::with_capacity(path.len());
    for (k, &i) in path.iter().enumerate() {
        if let (Some(&u), Some(&w)) = (out.last(), path.get(k + 1)) {
            let (a, v, b) = (nodes[u as usize], nodes[i as usize], nodes[w as usize]);
            if orient(a, v, b) == Orientation::Collinear && (v - a).dot(&(b - v)) > 0.0 {
                continue;
            }
        }
        out.push(i);
    }
    out
}

/// The plan of a map with an outline too tangled to read (obstacle `i`): no path, as for
/// a map too large, with the reason.
fn tangled_plan(
    scene: &Scene,
    obs: Stage,
    i: usize,
    ends: (f64, Option<Bbox>),
    [t0, t1]: [f64; 2],
    now: impl Fn() -> f64,
) -> Plan {
    let graph = VisibilityGraph {
        nodes: vec![scene.start, scene.goal],
        node_polygon: vec![None, None],
        blocked: vec![false, false],
        truncated: true,
        ..Default::default()
    };
    let result = dijkstra(2, &[], &[], false);
    let mut p = finish_plan(scene, obs, (graph, result, None), ends, [t0, t1, t1], now);
    p.reason = Some(format!(
        "obstacles[{i}] crosses itself more than {} times: too tangled to plan exactly; \
         draw it as several simpler polygons",
        crate::stages::nonzero::MAX_SELF_CROSSINGS
    ));
    p
}

/// The plan from the obstacles, the graph and the search's result (and, when there is no
/// path, the free areas of the ends' regions if the search knows them: see
/// [`unreachable_reason`]).
fn finish_plan(
    scene: &Scene,
    obs: Stage,
    (graph, result, areas): (VisibilityGraph, SearchResult, Option<[f64; 2]>),
    (margin, world): (f64, Option<Bbox>),
    [t0, t1, t2]: [f64; 3],
    now: impl Fn() -> f64,
) -> Plan {
    // An incomplete graph may hide the shortest path: no path is given rather than a
    // possibly longer one.
    let result = if graph.truncated {
        SearchResult {
            path_nodes: Vec::new(),
            length: f64::INFINITY,
            ..result
        }
    } else {
        result
    };
    let reachable = result.reachable();
    let mut result = result;
    result.path_nodes = without_straight_bends(result.path_nodes, &graph.nodes);
    let path: Vec<Point> = result
        .path_nodes
        .iter()
        .map(|&i| graph.nodes[i as usize])
        .collect();
    let r_min_px = scene.r_min_px();
    let smoothed = (scene.smooth && reachable && r_min_px > 0.0).then(|| {
        smooth_path(
            &path,
            &result.path_nodes,
            r_min_px,
            &obs.products().polygons,
            &obs.products().polygon_holes,
            obs.convex,
        )
    });
    let t3 = now();
    let mut p = Plan {
        reason: None,
        truncated: graph.truncated,
        reachable,
        path_nodes: result.path_nodes,
        path,
        length: result.length,
        labels: result.labels,
        trace: result.trace,
        sweeps: result.sweeps,
        obstacles: obs.part(|o| &o.polygons),
        obstacle_holes: obs.part(|o| &o.polygon_holes),
        obstacle_sources: obs.part(|o| &o.sources),
        obstacle_band: obs.part(|o| &o.band_of),
        inflated: obs.part(|o| &o.inflated),
        inflated_holes: obs.part(|o| &o.holes),
        convex: obs.convex,
        candidates: graph.candidates,
        forbidden: graph.forbidden,
        visibility: scene.visibility,
        search: scene.search,
        margin,
        r_min_px,
        smoothed,
        smooth_reasons: Vec::new(),
        timings: PlanTimings {
            obstacles: t1 - t0,
            visibility: t2 - t1,
            search: t3 - t2,
            total: t3 - t0,
        },
        graph: GraphMode::Full,
        expanded: 0,
        nudged: [None, None],
        world,
        nodes: Vec::new(),
        visible: Vec::new(),
        lengths: Vec::new(),
        blocked: Vec::new(),
    };
    if let Some(s) = &p.smoothed {
        let units = crate::scene::units::Units::of(scene);
        p.smooth_reasons = (s.infeasible.iter())
            .map(|c| corner_reason(&p, &units, c))
            .collect();
    }
    let truncated = graph.truncated;
    if truncated {
        p.reason = Some(format!(
            "the map is too large to plan exactly: its {} corners need more work than the \
             planner allows (its work cap); simplify the map (a larger corner tolerance) \
             or plan a smaller part",
            graph.nodes.len().saturating_sub(2)
        ));
    } else if !reachable {
        p.reason = Some(unreachable_reason(&p, &graph, areas));
    }
    p.nodes = graph.nodes;
    p.visible = graph.edges;
    p.lengths = graph.lengths;
    p.blocked = graph.blocked;
    p
}

impl Plan {
    /// For each of [`Plan::obstacles`], whether the planner changed the scene's shape:
    /// merged with others, replaced by its hull, cleaned or cut at its crossings (the app
    /// outlines only these). `scene_obstacles` are the
    /// scene's rings it was planned from.
    /// A room's ring is the scene's own (false).
    pub fn reshaped(&self, scene_obstacles: &[Polygon]) -> Vec<bool> {
        let exteriors = self.obstacles.len() - self.obstacle_holes.of.len();
        let mut out: Vec<bool> = (self.obstacles[..exteriors].iter())
            .zip(self.obstacle_sources.iter())
            .map(|(p, s)| match s[..] {
                [j] => scene_obstacles.get(j).map(|o| &o.exterior) != Some(p),
                _ => true,
            })
            .collect();
        out.resize(self.obstacles.len(), false);
        out
    }

    /// Name planned obstacle `i` for people: the scene obstacle it came from, 1-based
    /// ([`obstacle_name`]), and what it was merged with.
    pub fn obstacle_name(&self, i: usize) -> String {
        match self.obstacle_sources.get(i).map(Vec::as_slice) {
            Some([one]) => obstacle_name(*one),
            Some([first, rest @ ..]) => {
                let rest: Vec<String> = rest.iter().map(|r| (r + 1).to_string()).collect();
                format!(
                    "{} (merged with {})",
                    obstacle_name(*first),
                    rest.join(", ")
                )
            }
            _ => obstacle_name(i),
        }
    }
}
