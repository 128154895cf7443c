//! The planner's mesh query ([`GraphMode::Mesh`](super::GraphMode::Mesh)): the banded
//! obstacles' navigation mesh ([`crate::stages::mesh`]), kept while they stay the same
//! (a moved start or goal reuses it; an obstacle edit patches it, [`EditableMesh::edit`],
//! in the wasm too), searched by intervals, its path handed over as a plan's graph of the
//! path's own nodes and segments. The search's tree is kept with it while one end stays
//! put ([`SearchTree`]: a dragged end's frame is answered from it), and the last path
//! while its ends stay and every edit since left it shortest (an edit far from it:
//! [`EditableMesh::last_edit_keeps`]; that frame then searches nothing).

use super::{GraphMode, QueryBuild};
use crate::geom::{Bbox, Point, Ring};
use crate::stages::mesh::{EditableMesh, MeshPath, NavMesh, SearchTree, Searched};
use crate::stages::path::{dijkstra, Label, LabelMode, SearchResult};
use crate::stages::visibility::VisibilityGraph;
use std::sync::Arc;

type Queried = Option<(VisibilityGraph, SearchResult)>;

impl super::Planner {
    /// The mesh's answer when the plan asks for it ([`GraphMode::Mesh`], or
    /// [`GraphMode::Auto`] on a map) and it applies, else the on-demand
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
        let wanted = match options.graph {
            GraphMode::Mesh => true,
            GraphMode::Auto => scene.is_map(),
            GraphMode::Query | GraphMode::Full => false,
        };
        let meshed = (!full && wanted && !rules.any())
            .then(|| {
                let pieces = &mut self.pieces;
                let rings = || {
                    let rings = obs.mesh_rings(pieces, |made| {
                        mesh_rings(scene, made.map(|m| (&m.inflated[..], &*m.holes)))
                    });
                    Arc::clone(rings)
                };
                let mut answer = self.mesh.query(ends, (obs.id(), world, max_work), rings);
                if let Some((g, r)) = answer
                    .as_mut()
                    .filter(|(g, r)| g.truncated || !r.reachable())
                {
                    // The reasons count and name the banded obstacles' corners (those of
                    // the scene's own rings differ where obstacles touch): made now, as
                    // a plan without a path reads them anyway.
                    let made = obs.made(&mut self.pieces);
                    self.mesh.banded_answer((g, r), ends, &made.inflated);
                }
                answer
            })
            .flatten();
        if meshed.is_some() {
            self.last_query = if self.mesh.patched {
                QueryBuild::MeshPatched
            } else if self.mesh.reused {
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

/// The obstacle stage ([`super::Stage::id`]) and world a mesh was built for, and the
/// mesh (`None`: it does not apply there).
type Kept = (u64, Option<Bbox>, Option<EditableMesh>);

/// A mesh and what it was built from (`mesh` is `None` where the mesh does not apply).
#[derive(Debug, Default)]
pub(super) struct MeshCache {
    kept: Option<Kept>,
    /// The last query's search tree, from the end that stayed (dropped with the mesh).
    tree: SearchTree,
    /// The last path found on the kept mesh and its ends: a shortest path between them
    /// on the mesh as it is (dropped with the mesh, and by an edit that may change it).
    found: Option<([Point; 2], MeshPath)>,
    /// Search nodes the last query expanded.
    pub(super) expanded: usize,
    /// Whether the last query reused the kept mesh.
    pub(super) reused: bool,
    /// Whether the last query patched the kept mesh after an obstacle edit.
    pub(super) patched: bool,
    /// When the last query found no path: the free areas of the start's and the goal's
    /// regions, when both are on free floor (for [`super::reason::unreachable_reason`]).
    pub(super) areas: Option<[f64; 2]>,
}

impl MeshCache {
    /// Whether the kept mesh is of the stage `stage` and holds `p` strictly inside a free
    /// triangle ([`NavMesh::strictly_free`]); false when unsure. The mesh's blocked region
    /// covers the scene's obstacles (their own rings, or their bands), so such a `p` is on
    /// no obstacle's edge and in none.
    pub(super) fn free_at(&self, stage: u64, p: Point) -> bool {
        matches!(&self.kept, Some((s, _, Some(m))) if *s == stage && m.mesh().strictly_free(p))
    }

    /// Bring the kept mesh to the stage `obs` when `obs` is an edit of the stage the mesh
    /// is of ([`super::Stage::edited`]) and the mesh avoids the scene's own rings: only
    /// the changed obstacles' rings are read ([`EditableMesh::edit_at`]), so the edit
    /// costs what it touches. Where the patch does not apply the kept mesh goes (the
    /// next query builds one). Sets `patched` either way.
    pub(super) fn advance(
        &mut self,
        scene: &crate::scene::Scene,
        obs: &super::Stage,
        world: Option<Bbox>,
    ) {
        self.patched = false;
        let (Some((parent, changed)), true) = (obs.parent(), obs.own_rings()) else {
            return;
        };
        let Some((at, w, Some(mesh))) = self.kept.as_mut() else {
            return;
        };
        if *at != parent || w.is_none() || *w != world {
            return;
        }
        let rings = own_rings_at(scene, changed);
        self.tree.clear();
        if mesh.edit_at(rings) {
            *at = obs.id();
            self.patched = true;
            self.found = self.found.take().filter(|f| kept_by(mesh, f));
        } else {
            self.kept = None;
            self.found = None;
        }
    }

    /// The shortest path between `ends` in `world` (`None`: an open world), as a graph and
    /// a search result; no path (see [`no_path`]) and past `max_work` expanded search nodes
    /// (a truncated graph) are answers too. `stage` is the obstacle stage's number (the
    /// kept mesh's key); `rings` gives the mesh's rings ([`mesh_rings`]) when it is not
    /// the kept mesh's, or an answer reads them. `None` when the mesh does not apply
    /// (rings that cross): the caller plans another way.
    pub(super) fn query(
        &mut self,
        ends: [Point; 2],
        (stage, world, max_work): (u64, Option<Bbox>, f64),
        rings: impl FnOnce() -> Arc<Vec<Ring>>,
    ) -> Queried {
        let fits = |m: &Option<EditableMesh>| {
            m.as_ref()
                .is_none_or(|m| world.is_some() || ends.iter().all(|&e| m.world().contains(e)))
        };
        self.reused =
            matches!(&self.kept, Some((s, w, m)) if *s == stage && *w == world && fits(m));
        self.areas = None;
        let mut rings = Some(rings);
        let mut made: Option<Arc<Vec<Ring>>> = None;
        let mut read = || match made.as_ref() {
            Some(r) => Arc::clone(r),
            None => {
                let r = (rings.take().expect("made once"))();
                made = Some(Arc::clone(&r));
                r
            }
        };
        if !self.reused {
            self.patched = false;
            self.tree.clear();
            let owned = |r: Arc<Vec<Ring>>| Arc::try_unwrap(r).unwrap_or_else(|r| r.to_vec());
            // An edit of a map's obstacles: the kept mesh patched where that applies.
            let rings = match self.kept.as_mut() {
                Some((kept, w, Some(mesh))) if w.is_some() && *w == world => {
                    match mesh.edit(read().to_vec()) {
                        Ok(()) => {
                            *kept = stage;
                            self.patched = true;
                            self.found = self.found.take().filter(|f| kept_by(mesh, f));
                            None
                        }
                        Err(back) => Some(back),
                    }
                }
                _ => Some(owned(read())),
            };
            if let Some(rings) = rings {
                let bounds = world.unwrap_or_else(|| open_box(&rings, ends));
                let mesh = EditableMesh::new(rings, bounds);
                self.kept = Some((stage, world, mesh));
                self.found = None;
            }
        }
        let mesh = self.kept.as_ref()?.2.as_ref()?.mesh();
        // (`as` saturates: a cap past usize is no cap.)
        let cap = max_work as usize;
        // The same ends as the last path, which every edit since left shortest: it again
        // (found within the cap: a fresh search would be too).
        if let Some((_, path)) =
            (self.found.as_ref()).filter(|(e, p)| *e == ends && p.expanded <= cap)
        {
            self.expanded = 0;
            return Some(result(path));
        }
        Some(match self.tree.search(mesh, ends[0], ends[1], cap) {
            Searched::Found(path) => {
                self.expanded = path.expanded;
                let answer = result(&path);
                self.found = Some((ends, path));
                answer
            }
            Searched::NoPath(n) => {
                self.expanded = n;
                self.found = None;
                let (answer, areas) = no_path(mesh, ends, &read());
                self.areas = areas;
                answer
            }
            Searched::Capped(n) => {
                self.expanded = n;
                self.found = None;
                capped(ends, &read())
            }
        })
    }
}

impl MeshCache {
    /// A capped or pathless answer `g`, `r` of the last query again, from the stage's
    /// banded rings `inflated` instead of the rings the mesh was given.
    fn banded_answer(
        &self,
        (g, r): (&mut VisibilityGraph, &mut SearchResult),
        ends: [Point; 2],
        inflated: &[Ring],
    ) {
        let Some((_, _, Some(mesh))) = &self.kept else {
            return;
        };
        (*g, *r) = if g.truncated {
            capped(ends, inflated)
        } else {
            no_path(mesh.mesh(), ends, inflated).0
        };
    }
}

/// Whether the last edit of `mesh` left the path `found` (between its ends) shortest.
fn kept_by(mesh: &EditableMesh, (ends, path): &([Point; 2], MeshPath)) -> bool {
    mesh.last_edit_keeps(ends[0], ends[1], path.length)
}

/// A plan's graph past the work cap: the ends and every corner of `inflated`, no edge (the
/// reason counts the corners), truncated.
fn capped([s, g]: [Point; 2], inflated: &[Ring]) -> (VisibilityGraph, SearchResult) {
    let mut nodes = vec![s];
    nodes.extend(inflated.iter().flatten());
    nodes.push(g);
    let k = nodes.len();
    let graph = VisibilityGraph {
        nodes,
        node_polygon: vec![None; k],
        blocked: vec![false; k],
        truncated: true,
        ..Default::default()
    };
    (graph, dijkstra(k, &[], &[], false))
}

/// A plan's graph when the mesh finds no path, for the reasons
/// ([`super::reason::unreachable_reason`], [`crate::why`]): the ends, blocked where no free
/// triangle holds them; when neither is, between them the outermost corner (the leftmost
/// of the banded rings' vertices, which no enclosure holds: the node the reason asks the
/// start to reach), joined to the start when the start's free triangles reach it; and,
/// when neither is blocked, the free areas of the start's and the goal's regions (what
/// names the walled-in end of a bounded scene, [`free_areas`]).
fn no_path(
    mesh: &NavMesh,
    [s, g]: [Point; 2],
    inflated: &[Ring],
) -> ((VisibilityGraph, SearchResult), Option<[f64; 2]>) {
    let (starts, goals) = (mesh.locate_end(s), mesh.locate_end(g));
    let mut nodes = vec![s];
    let (mut edges, mut lengths) = (Vec::new(), Vec::new());
    let mut areas = None;
    if !starts.is_empty() && !goals.is_empty() {
        let seen = mesh.component(&starts);
        areas = Some([mesh.area_of(&seen), mesh.area_of(&mesh.component(&goals))]);
        let by_x = |a: &Point, b: &Point| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y));
        let all = inflated.iter().flatten().copied().chain([s, g]);
        if let Some(w) = all.min_by(by_x).filter(|&w| w != s && w != g) {
            if mesh.locate(w).iter().any(|&t| seen[t as usize]) {
                edges.push([0, 1]);
                lengths.push((w - s).norm());
            }
            nodes.push(w);
        }
    }
    nodes.push(g);
    let k = nodes.len();
    let mut blocked = vec![false; k];
    (blocked[0], blocked[k - 1]) = (starts.is_empty(), goals.is_empty());
    let result = dijkstra(k, &edges, &lengths, false);
    let graph = VisibilityGraph {
        nodes,
        node_polygon: vec![None; k],
        blocked,
        edges,
        lengths,
        ..Default::default()
    };
    ((graph, result), areas)
}

/// The free areas of the regions holding `ends` in a bounded scene's free box `world`
/// around the banded obstacles `inflated` (rooms: `holes`), from a mesh made for the
/// question (a plan without a path on another graph): `None` when the mesh does not apply
/// or an end is on no free triangle.
pub(super) fn free_areas(
    inflated: &[Ring],
    holes: &crate::geom::Holes,
    world: Bbox,
    ends: [Point; 2],
) -> Option<[f64; 2]> {
    let mesh = NavMesh::build(&oriented_rings(inflated, holes), world)?;
    let [s, g] = ends.map(|e| mesh.locate_end(e));
    if s.is_empty() || g.is_empty() {
        return None;
    }
    Some([s, g].map(|from| mesh.area_of(&mesh.component(&from))))
}

/// The rings the mesh avoids, each exterior counter-clockwise and each hole (a free room)
/// clockwise, so that the mesh's summed winding is the planner's one rule
/// ([`crate::geom::Polygon::contains`]: inside an exterior and in none of its holes):
/// polygons of a union (or a scene's that nest without crossing) wind 1 in their solid
/// part and 0 in their holes, a room's furniture 1 again. Without a band or `convexify`,
/// the scene's own rings (exact, where the union's are rounded at pinches; `banded` is
/// then `None`: the stage's union is not needed); otherwise the banded obstacles' rings,
/// their holes saying which are rooms.
pub(super) fn mesh_rings(
    scene: &crate::scene::Scene,
    banded: Option<(&[Ring], &crate::geom::Holes)>,
) -> Vec<Ring> {
    let Some((inflated, holes)) = banded else {
        let mut rings: Vec<Ring> = (scene.obstacles.iter())
            .map(|o| oriented(&o.exterior, true))
            .collect();
        for o in &scene.obstacles {
            rings.extend(o.interiors.iter().map(|r| oriented(r, false)));
        }
        return rings;
    };
    oriented_rings(inflated, holes)
}

/// The banded obstacles' rings `inflated` turned as [`mesh_rings`] turns them: exteriors
/// counter-clockwise, the rooms (`holes`) clockwise.
fn oriented_rings(inflated: &[Ring], holes: &crate::geom::Holes) -> Vec<Ring> {
    let exteriors = inflated.len() - holes.of.len();
    (inflated.iter().enumerate())
        .map(|(i, r)| oriented(r, i < exteriors))
        .collect()
}

/// `r` wound counter-clockwise (`ccw`) or clockwise, as [`mesh_rings`] has it.
fn oriented(r: &Ring, ccw: bool) -> Ring {
    let mut r = r.clone();
    if (crate::geom::signed_area2(&r) > 0.0) != ccw {
        r.reverse();
    }
    r
}

/// The rings [`mesh_rings`] makes of the scene's own rings, of the obstacles at `changed`
/// only, each with its index in that list (every exterior, then every obstacle's rooms).
fn own_rings_at(scene: &crate::scene::Scene, changed: &[usize]) -> Vec<(usize, Ring)> {
    let obstacles = &scene.obstacles;
    let mut out = Vec::new();
    // (The rooms' rings follow the exteriors, obstacle by obstacle.)
    let (mut before, mut upto) = (0, 0);
    for &i in changed {
        out.push((i, oriented(&obstacles[i].exterior, true)));
        before += (obstacles[upto..i].iter())
            .map(|o| o.interiors.len())
            .sum::<usize>();
        upto = i;
        let first = obstacles.len() + before;
        let rooms = obstacles[i].interiors.iter().enumerate();
        out.extend(rooms.map(|(j, r)| (first + j, oriented(r, false))));
    }
    out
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
