//! The planner's mesh query ([`GraphMode::Mesh`](super::GraphMode::Mesh)): the banded
//! obstacles' navigation mesh ([`crate::stages::mesh`]), kept while they stay the same
//! (a moved start or goal reuses it; an obstacle edit builds it again), searched by
//! intervals, its path handed over as a plan's graph of the path's own nodes and segments.

use super::{GraphMode, QueryBuild};
use crate::geom::{Bbox, Point, Ring};
use crate::stages::mesh::{search, NavMesh};
use crate::stages::path::{Label, LabelMode, SearchResult};
use crate::stages::visibility::VisibilityGraph;
use std::sync::Arc;

type Queried = Option<(VisibilityGraph, SearchResult)>;

impl super::Planner {
    /// The mesh's answer when the plan asks for it and it applies, else the on-demand
    /// graph's (`full`: neither, the caller builds the whole graph); with the graph mode
    /// the plan used and the search's work (mesh nodes or graph passes).
    pub(super) fn mesh_or_query(
        &mut self,
        scene: &crate::scene::Scene,
        options: &super::PlanOptions,
        full: bool,
        obs: &super::Stage,
        (ends, world, max_work): ([Point; 2], Option<Bbox>, f64),
        rules: &super::BoxRules,
    ) -> (Queried, GraphMode, usize) {
        let margin = scene.effective_margin();
        // Native only: the wasm build leaves it out, which keeps spade's ~47 KB gzipped out
        // of the page's budget (it would be just over it).
        let offered = !cfg!(target_arch = "wasm32");
        let meshed = (offered && !full && options.graph == GraphMode::Mesh && !rules.any())
            .then(|| {
                let rings = || mesh_rings(scene, margin, &obs.inflated, obs.holes.of.len());
                self.mesh.query(ends, &obs.inflated, world, rings)
            })
            .flatten();
        if meshed.is_some() {
            self.last_query = if self.mesh.reused {
                QueryBuild::MeshReused
            } else {
                QueryBuild::Mesh
            };
            return (meshed, GraphMode::Mesh, self.mesh.expanded);
        }
        let queried = if full {
            None
        } else {
            self.query(ends, obs, (world, max_work), rules)
        };
        let mode = if queried.is_some() {
            GraphMode::Query
        } else {
            GraphMode::Full
        };
        (queried, mode, self.lazy.as_ref().map_or(0, |l| l.passes()))
    }
}

/// The banded obstacles and world a mesh was built for, and the mesh (`None`: it does
/// not apply there).
type Kept = (Arc<Vec<Ring>>, Option<Bbox>, Option<NavMesh>);

/// A mesh and what it was built from (`mesh` is `None` where the mesh does not apply).
#[derive(Debug, Default)]
pub(super) struct MeshCache {
    kept: Option<Kept>,
    /// Search nodes the last query expanded.
    pub(super) expanded: usize,
    /// Whether the last query reused the kept mesh.
    pub(super) reused: bool,
}

impl MeshCache {
    /// The shortest path between `ends` in `world` (`None`: an open world), as a graph and
    /// a search result. `inflated` is the stage's banded obstacles (its `Arc` says whether
    /// they changed); `rings` gives the mesh's rings when they did (see [`mesh_rings`]).
    /// `None` when the mesh does not apply (rings that cross, an edge leaving the box
    /// slanted, rooms bridged into a band) or finds no path: the caller plans another way
    /// and says why.
    pub(super) fn query(
        &mut self,
        ends: [Point; 2],
        inflated: &Arc<Vec<Ring>>,
        world: Option<Bbox>,
        rings: impl FnOnce() -> Option<Vec<Ring>>,
    ) -> Queried {
        let fits = |m: &Option<NavMesh>| {
            m.as_ref()
                .is_none_or(|m| world.is_some() || ends.iter().all(|&e| m.world.contains(e)))
        };
        self.reused = matches!(&self.kept, Some((i, w, m)) if Arc::ptr_eq(i, inflated) && *w == world && fits(m));
        if !self.reused {
            let mesh = rings().and_then(|rings| {
                let bounds = world.unwrap_or_else(|| open_box(&rings, ends));
                NavMesh::build(&rings, bounds)
            });
            self.kept = Some((Arc::clone(inflated), world, mesh));
        }
        let mesh = self.kept.as_ref()?.2.as_ref()?;
        let path = search(mesh, ends[0], ends[1])?;
        self.expanded = path.expanded;
        Some(result(&path))
    }
}

/// The rings the mesh avoids: without a band or `convexify`, the scene's own obstacles
/// (outer rings counter-clockwise) and their holes (clockwise), exact where the union's
/// rings are rounded at pinches and bridge their rooms with slits; otherwise the banded
/// obstacles, if no room is bridged into them (`None`: the mesh does not apply).
pub(super) fn mesh_rings(
    scene: &crate::scene::Scene,
    margin: f64,
    inflated: &[Ring],
    rooms: usize,
) -> Option<Vec<Ring>> {
    if margin == 0.0 && !scene.convexify {
        let oriented = |r: &Ring, ccw: bool| {
            let mut r = r.clone();
            if (crate::geom::signed_area2(&r) > 0.0) != ccw {
                r.reverse();
            }
            r
        };
        let mut rings: Vec<Ring> = (scene.obstacles.iter())
            .map(|o| oriented(&o.exterior, true))
            .collect();
        for o in &scene.obstacles {
            rings.extend(o.interiors.iter().map(|r| oriented(r, false)));
        }
        return Some(rings);
    }
    (rooms == 0).then(|| inflated.to_vec())
}

/// A box round everything an open world's path can reach (it stays in the convex hull of
/// the obstacles and the ends), with room for the ends to move before it is rebuilt.
fn open_box(inflated: &[Ring], ends: [Point; 2]) -> Bbox {
    let all: Vec<Point> = inflated.iter().flatten().copied().chain(ends).collect();
    let b = Bbox::of(&all);
    let pad = (b.max_x - b.min_x).max(b.max_y - b.min_y).max(1.0);
    Bbox {
        min_x: b.min_x - pad,
        min_y: b.min_y - pad,
        max_x: b.max_x + pad,
        max_y: b.max_y + pad,
    }
}

/// The plan's graph and search result for a mesh path: nodes D1 = start, the path's
/// bends, Dk = goal (only what the path needs); edges its segments.
fn result(path: &crate::stages::mesh::MeshPath) -> (VisibilityGraph, SearchResult) {
    let nodes = path.points.clone();
    let k = nodes.len();
    let mut labels = Vec::with_capacity(k);
    let (mut edges, mut lengths) = (Vec::new(), Vec::new());
    let mut cost = 0.0;
    for (i, w) in nodes.windows(2).enumerate() {
        let len = (w[1] - w[0]).norm();
        edges.push([i as u32, i as u32 + 1]);
        lengths.push(len);
    }
    labels.push(Label {
        source: None,
        cost: 0.0,
        mode: LabelMode::Start,
    });
    for (i, len) in lengths.iter().enumerate() {
        cost += len;
        labels.push(Label {
            source: Some(i as u32),
            cost,
            mode: LabelMode::Dijkstra,
        });
    }
    let graph = VisibilityGraph {
        nodes,
        node_polygon: vec![None; k],
        blocked: vec![false; k],
        edges,
        lengths,
        ..Default::default()
    };
    let result = SearchResult {
        labels,
        path_nodes: (0..k as u32).collect(),
        length: cost,
        sweeps: 1,
        trace: Vec::new(),
    };
    (graph, result)
}
