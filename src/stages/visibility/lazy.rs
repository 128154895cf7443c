//! Stage 8 on demand: the visibility graph one node at a time, for a search that
//! expands only the nodes it needs (A*, [`crate::stages::path::astar`]).
//!
//! A node's edges come from the same per-node pass as the full exact build (the convex
//! grid pass, or the concave one), with every other node as a target, so the edges the
//! search sees at a node are exactly the full graph's edges there (a shortest path over
//! them has the full graph's length). Corner-to-corner edges do not depend on the start
//! or the goal, so a [`LazyGraph`] keeps them while only the ends move
//! ([`LazyGraph::set_ends`]): a new query on a static map costs a pass from each end
//! that moved (one, while the start or the goal is dragged) plus the search over what is
//! already known.
//!
//! On convex obstacles a node's pass is local: it visits the polygons outward, ring by
//! ring of grid cells, and stops once every direction is shadowed by polygons wholly
//! nearer than what is left (`outward.rs`, directions as pseudo-angles in `angles.rs`), so
//! in a dense scene it costs the node's neighbourhood, not the whole map. The concave
//! pass still looks at every node.
//!
//! An edit of a few obstacles (one dragged) keeps the graph too
//! ([`LazyGraph::edit_obstacles`]): a corner's neighbours can change only towards a
//! node that moved and along a segment that meets an edited polygon's box, so only those
//! questions are asked again. On convex obstacles a corner whose pass stopped short of
//! the edited boxes, or whose view of them is blocked by nearer polygons it saw, is not
//! asked at all; the others look again only in the boxes' directions.
//!
//! The search says which node it reached a corner from, and the first pass from a corner
//! looks only where a shortest path through it can go on: a path bends at a corner
//! towards its obstacle (the taut rule, [`taut_side`]), so the half-plane on the other
//! side of the line it came along holds no successor. That skips about half the
//! directions and lets the outward visit stop sooner. A corner asked again from another
//! node (a moved start changes some predecessors) gets a pass in every direction, kept.
//!
//! Work is counted as in the full build; past an O(n² log n) budget
//! ([`LAZY_WORK_PER_N2_LOG_N`], [`LazyGraph::over_budget`]) the caller falls back to the
//! full build, whose rotational sweep bounds the worst case.

use super::concave::{general_edges_from_node, general_visible, PassFrom};
use super::grid::{edges_from_node, NodeScratch, Targets, WorkBudget, GRID_WORK_PER_N2_LOG_N};
use super::index::ObstacleIndex;
use super::outward::Reach;
use super::taut::{taut, taut_side};
use super::{edgeless_graph, neighbours_of, push_edge, Holes, VisibilityGraph};
use crate::geom::{Bbox, Orientation, Point, Ring};
use std::sync::Arc;

mod cells;
mod edit;
mod partial;
mod patch;
mod relist;

/// Work the on-demand passes may spend per n² ⌈log₂ n⌉ before the caller falls back to
/// the full build: a pass looks at every node, not only later ones, so expanding every
/// node costs about twice the full grid build; four times its budget leaves room for that.
pub const LAZY_WORK_PER_N2_LOG_N: f64 = 4.0 * GRID_WORK_PER_N2_LOG_N;

/// The visibility graph, built as the search asks.
#[derive(Debug, Clone)]
pub struct LazyGraph {
    /// Nodes, their polygons and which are blocked; `edges` holds the edges the passes
    /// found since the ends last moved (the corners' lists keep the rest).
    graph: VisibilityGraph,
    index: ObstacleIndex,
    inflated: Arc<Vec<Ring>>,
    /// Each corner's neighbours among the corners (start and goal left out), once asked,
    /// and what its convex pass saw.
    corners: Vec<Option<Known>>,
    seen: Vec<Seen>,
    /// The start's neighbours (the goal included; on concave obstacles its pass is kept
    /// in `corners[0]` as a corner's) and whether each node sees the goal:
    /// on convex obstacles every node's, from the goal's pass; on concave ones those of
    /// the nodes asked since the goal last moved (`goal_asked[v] == goal_epoch`, see
    /// [`Self::goal_in_sight`]).
    from_start: Vec<u32>,
    sees_goal: Vec<bool>,
    goal_asked: Vec<u32>,
    goal_epoch: u32,
    budget: WorkBudget,
    passes: usize,
    /// The convex pass's buffers, made once per graph (not once per expanded node).
    scratch: NodeScratch,
    /// The world box of a bounded scene: nodes outside it are blocked (see [`Self::new`]).
    world: Option<Bbox>,
    /// The nodes whose neighbours were asked since the ends last moved, each once
    /// (`asked_mark`): a plan's edges are theirs (see [`Self::graph`]).
    asked: Vec<u32>,
    asked_mark: Vec<bool>,
    /// Whether concave passes run in parts (`partial.rs`): every query (an obstacle edit
    /// turns it off and runs whole passes; the next query's [`Self::set_ends`] turns it on).
    in_parts: bool,
    /// The corners on a grid, for the passes in parts (made when first needed).
    cells: Option<Arc<cells::NodeGrid>>,
}

/// What a corner's convex pass saw, for [`LazyGraph::edit_obstacles`]: its reach (see
/// [`Reach`]: no polygon farther bears on its list) and the shadows of the polygons it
/// visited ([`window_hidden`]). Unknown (unbounded) for the concave pass.
#[derive(Debug, Clone)]
struct Seen {
    reach: Reach,
    shadows: Vec<(f64, f64, f64)>,
}

impl Seen {
    fn unknown() -> Seen {
        Seen {
            reach: Reach::UNBOUNDED,
            shadows: Vec::new(),
        }
    }
}

/// A corner's neighbours as found so far.
#[derive(Debug, Clone)]
enum Known {
    /// Every neighbour (the pass looked in all directions).
    All(Vec<u32>),
    /// Those a shortest path reaching the corner from this node can go on to (the taut
    /// rule): enough while the search reaches it from there again.
    From(u32, Vec<u32>),
    /// A one-way pass from a start that has moved: the next ask looks everywhere.
    Stale,
    /// A pass tested in parts, as the search's bound reaches its targets (`partial.rs`).
    Partial(Box<partial::Partial>),
}

/// Whether `p` lies outside the closed box `w` (exact comparisons).
pub fn outside_world(w: &Option<Bbox>, p: Point) -> bool {
    w.is_some_and(|w| !w.contains(p))
}

/// Whether an obstacle's corner at `p` is blocked by the world box `w`: outside it or on
/// its edge. The box is a wall, so a corner on its edge touches it (a pinch, or an edge
/// shared with the wall): no path passes there, and no shortest path bends at a point of
/// the box's edge anyway (every free direction there lies in one half-plane).
pub fn corner_off_world(w: &Option<Bbox>, p: Point) -> bool {
    w.is_some_and(|w| !(p.x > w.min_x && p.x < w.max_x && p.y > w.min_y && p.y < w.max_y))
}

impl LazyGraph {
    /// A graph over `inflated` (convex, counter-clockwise and disjoint when `convex`, as
    /// for [`super::build_visibility`]) with no edges yet but the start's and the goal's.
    ///
    /// With a `world` box (a bounded scene, shrunk by the band) every node outside it is
    /// blocked, and every obstacle corner on its edge ([`corner_off_world`]): the box is
    /// convex, so a segment between nodes inside it stays inside, and where an obstacle
    /// crosses or touches the box's edge the free space has a convex corner, at which no
    /// shortest path bends.
    pub fn new(
        start: Point,
        goal: Point,
        inflated: &[Ring],
        convex: bool,
        world: Option<Bbox>,
    ) -> LazyGraph {
        Self::shared(start, goal, Arc::new(inflated.to_vec()), convex, world)
    }

    /// [`Self::new`] over polygons the caller shares (no copy; a planner's obstacle stage).
    pub fn shared(
        start: Point,
        goal: Point,
        inflated: Arc<Vec<Ring>>,
        convex: bool,
        world: Option<Bbox>,
    ) -> LazyGraph {
        Self::shared_with_holes(start, goal, inflated, &Holes::default(), convex, world)
    }

    /// [`Self::shared`] over rings some of which are `holes` ([`Self::edit_obstacles`]
    /// is then not asked: the caller builds afresh).
    pub fn shared_with_holes(
        start: Point,
        goal: Point,
        inflated: Arc<Vec<Ring>>,
        holes: &Holes,
        convex: bool,
        world: Option<Bbox>,
    ) -> LazyGraph {
        let index = ObstacleIndex::with_holes(&inflated, holes, convex);
        let mut graph = edgeless_graph(start, goal, &inflated, &index);
        block_outside(&mut graph, &world);
        let k = graph.nodes.len();
        let mut lazy = LazyGraph {
            graph,
            index,
            scratch: NodeScratch::new(&inflated),
            inflated,
            corners: vec![None; k],
            seen: vec![Seen::unknown(); k],
            from_start: Vec::new(),
            sees_goal: vec![false; k],
            goal_asked: Vec::new(),
            goal_epoch: 0,
            budget: WorkBudget::new(k, LAZY_WORK_PER_N2_LOG_N),
            passes: 0,
            world,
            asked: Vec::new(),
            asked_mark: vec![false; k],
            in_parts: true,
            cells: None,
        };
        lazy.ends_passes([true, true]);
        lazy
    }

    /// Whether this graph was made over these banded obstacles (then [`Self::set_ends`]
    /// may reuse it).
    /// (Shared polygons compare by address first: the planner's kept obstacle stage.)
    pub fn same_obstacles(
        &self,
        inflated: &Arc<Vec<Ring>>,
        convex: bool,
        world: Option<Bbox>,
    ) -> bool {
        self.index.convex == convex
            && self.world == world
            && (Arc::ptr_eq(&self.inflated, inflated) || self.inflated == *inflated)
    }

    /// Which of its rings are holes.
    pub fn holes(&self) -> &Holes {
        &self.index.holes
    }

    /// Move the start and the goal, keeping every corner-to-corner edge found so far.
    pub fn set_ends(&mut self, start: Point, goal: Point) {
        let g = &mut self.graph;
        let k = g.nodes.len();
        // Only a moved end needs its pass again (a drag moves one of them).
        let moved = [g.nodes[0] != start, g.nodes[k - 1] != goal];
        g.nodes[0] = start;
        g.nodes[k - 1] = goal;
        for i in [0, k - 1] {
            g.blocked[i] = self.index.containing(g.nodes[i]).is_some()
                || outside_world(&self.world, g.nodes[i]);
        }
        // A new query: the edges it shows are found again from what it asks (the lists
        // kept), not copied from every query before (a drag's frame would cost the map).
        g.edges.clear();
        g.lengths.clear();
        for &u in &self.asked {
            self.asked_mark[u as usize] = false;
        }
        self.asked.clear();
        if moved[0] {
            // A corner's one-way pass from the start looked away from where the start
            // was; it is no longer one from the start (the next ask looks everywhere, kept
            // for good).
            for known in self.corners.iter_mut() {
                let from_start = match known {
                    Some(Known::From(0, _)) => true,
                    Some(Known::Partial(p)) => p.from == Some(0),
                    _ => false,
                };
                if from_start {
                    *known = Some(Known::Stale);
                }
            }
        }
        self.index.work = 0;
        self.passes = 0;
        self.in_parts = true;
        self.ends_passes(moved);
    }

    /// The passes from the start and from the goal, those of `moved` ends (edges to them
    /// from corners are found here, not in the corners' own passes, so corners need no
    /// update when the ends move).
    fn ends_passes(&mut self, [start, goal]: [bool; 2]) {
        let k = self.graph.nodes.len();
        if start && self.index.convex {
            self.from_start = self.pass(0, None).0;
            self.from_start.retain(|&v| v != 0);
        } else if start {
            // On concave obstacles the start's pass runs in parts as a corner's does, when
            // the search expands it (`partial.rs`); whether it sees the goal is asked again
            // (0 is no goal's epoch).
            self.corners[0] = None;
            if let Some(asked) = self.goal_asked.first_mut() {
                *asked = 0;
            }
        }
        if goal && self.index.convex {
            self.sees_goal.iter_mut().for_each(|s| *s = false);
            for v in self.pass(k - 1, None).0 {
                self.sees_goal[v as usize] = true;
            }
        } else if goal {
            // On concave obstacles a node is asked when the search meets it: a goal's
            // whole pass tests a segment to every corner tangent towards it, over the
            // whole map, where the search meets a few hundred (a drag moves the goal each
            // frame).
            if self.goal_asked.len() != k || self.goal_epoch == u32::MAX {
                (self.goal_asked, self.goal_epoch) = (vec![0; k], 0);
            }
            self.sees_goal.resize(k, false);
            self.goal_epoch += 1;
        }
        if goal && !start && self.index.convex {
            // The kept start pass saw the goal where it was: ask again.
            self.from_start.retain(|&v| v as usize != k - 1);
            if self.goal_in_sight(0) {
                self.from_start.push(k as u32 - 1);
            }
        }
    }

    /// Whether node `v` sees the goal: the goal's pass said (convex obstacles), or the
    /// question that pass asks of v, asked once per goal (concave): v a target of the
    /// goal's pass (not blocked, tangent at v, a corner a path turns at) and the segment
    /// free, then an edge of the graph. (The goal's whole pass keeps only the nearest
    /// target straight along each axis; a farther one asked here is an edge of the full
    /// graph too.)
    fn goal_in_sight(&mut self, v: usize) -> bool {
        let k = self.len();
        if self.index.convex || self.goal_asked[v] == self.goal_epoch {
            return self.sees_goal[v];
        }
        self.goal_asked[v] = self.goal_epoch;
        let g = &mut self.graph;
        let seen = PassFrom::new(g, &self.index, k - 1, 0, None)
            .is_some_and(|pass| pass.candidate(g, &self.index, v))
            && {
                g.candidates += 1;
                let free = general_visible(g, &mut self.index, v, k - 1);
                if free {
                    push_edge(g, v, k - 1);
                } else {
                    g.forbidden += 1;
                }
                free
            };
        self.sees_goal[v] = seen;
        seen
    }

    /// The nodes joined to `u` by an edge, found by u's own pass: all of them, or with
    /// `from` only those the taut rule lets a path from there go on to; and what the pass
    /// saw.
    fn pass(&mut self, u: usize, from: Option<Point>) -> (Vec<u32>, Seen) {
        let before = self.graph.edges.len();
        let mut seen = Seen::unknown();
        if self.index.convex {
            let targets = from.map_or(Targets::All, Targets::From);
            seen.reach = edges_from_node(
                &mut self.graph,
                &mut self.index,
                &self.inflated,
                u,
                targets,
                &mut self.scratch,
                &[],
            );
            seen.shadows.clone_from(&self.scratch.seen);
        } else {
            general_edges_from_node(&mut self.graph, &mut self.index, u, 0, from);
        }
        self.passes += 1;
        let u = u as u32;
        let found = self.graph.edges[before..]
            .iter()
            .map(|&[a, b]| if a == u { b } else { a })
            .collect();
        (found, seen)
    }

    /// Number of nodes: D1 = start, the corners, Dk = goal.
    pub fn len(&self) -> usize {
        self.graph.nodes.len()
    }

    /// Whether there are no nodes (never: start and goal are always there).
    pub fn is_empty(&self) -> bool {
        self.graph.nodes.is_empty()
    }

    /// The nodes D1 … Dk (pixel-area frame).
    pub fn nodes(&self) -> &[Point] {
        &self.graph.nodes
    }

    /// Each node's (polygon, vertex), `None` for the start and the goal.
    pub fn owners(&self) -> &[Option<(u32, u32)>] {
        &self.graph.node_polygon
    }

    /// The neighbours of node `u`, into `out` (cleared first); a corner's are found by
    /// its pass the first time it is asked. With `from` (the node a search reached `u`
    /// from, for good: A* expands each node once) only those a shortest path through `u`
    /// can go on to (the taut rule); a corner asked again from elsewhere gets a pass in
    /// every direction, kept from then on (a dragged start changes a few predecessors).
    pub fn neighbours(&mut self, u: usize, from: Option<usize>, out: &mut Vec<u32>) {
        out.clear();
        self.mark_asked(u);
        self.finish_partial(u);
        let k = self.len();
        if u == 0 && self.index.convex {
            out.extend_from_slice(&self.from_start);
            return;
        }
        if u == k - 1 {
            // (The search stops at the goal: those known to see it.)
            let known = |v: usize| self.index.convex || self.goal_asked[v] == self.goal_epoch;
            out.extend((0..k as u32).filter(|&v| known(v as usize) && self.sees_goal[v as usize]));
            return;
        }
        let from_here = |known: &Option<Known>| match (known, from) {
            (Some(Known::All(_)), _) => true,
            (Some(Known::From(f, _)), Some(p)) => *f as usize == p,
            _ => false,
        };
        if !from_here(&self.corners[u]) {
            // A first pass from a predecessor looks one way; a second looks everywhere.
            let via = from.filter(|_| self.corners[u].is_none());
            let (mut found, seen) = self.pass(u, via.map(|p| self.graph.nodes[p]));
            found.retain(|&v| v != 0 && v as usize != k - 1);
            self.seen[u] = seen;
            self.corners[u] = Some(match via {
                Some(p) => Known::From(p as u32, found),
                None => Known::All(found),
            });
        }
        match &self.corners[u] {
            Some(Known::From(_, found)) => out.extend_from_slice(found),
            Some(Known::All(found)) => match self.taut_from(u, from) {
                Some((f, side)) => {
                    let (nodes, pu) = (&self.graph.nodes, self.graph.nodes[u]);
                    out.extend(
                        found
                            .iter()
                            .filter(|&&v| taut(f, pu, nodes[v as usize], side)),
                    );
                }
                None => out.extend_from_slice(found),
            },
            Some(Known::Stale | Known::Partial(_)) | None => {}
        }
        if self.goal_in_sight(u) {
            out.push(k as u32 - 1);
        }
    }

    /// The taut rule at corner `u` reached from node `from` (see [`taut_side`]).
    fn taut_from(&self, u: usize, from: Option<usize>) -> Option<(Point, Orientation)> {
        let (f, (pi, vi)) = (self.graph.nodes[from?], self.graph.node_polygon[u]?);
        // The neighbours the passes use: the polygon's, or the concave corner table's.
        let (prev, next) = if self.index.convex {
            neighbours_of(&self.inflated, (pi, vi))
        } else {
            let c = self.index.edge_grid.corner(u - 1);
            (c.prev, c.next)
        };
        let pu = self.graph.nodes[u];
        (f != pu)
            .then(|| taut_side(f, pu, prev, next))
            .flatten()
            .map(|s| (f, s))
    }

    /// Whether the passes so far spent more than the full build's O(n² log n) budget.
    pub fn over_budget(&self) -> bool {
        self.index.work > self.budget.limit
    }

    /// Work units (see [`super::MAX_WORK`]) the passes spent since the graph was made, its
    /// ends last moved or its obstacles were last edited: what a plan's work cap limits.
    pub fn work(&self) -> u64 {
        self.index.work
    }

    /// Per-node passes run since the graph was made or its ends last moved.
    pub fn passes(&self) -> usize {
        self.passes
    }

    /// Note that the search asked for `u`'s neighbours (see [`Self::graph`]).
    fn mark_asked(&mut self, u: usize) {
        if !self.asked_mark[u] {
            self.asked_mark[u] = true;
            self.asked.push(u as u32);
        }
    }

    /// The graph of this query: every node, and the edges of the nodes whose neighbours
    /// were asked since the ends last moved (or the graph was made) with the edges the
    /// passes found meanwhile (the ends' among them), sorted and each once as
    /// [`super::build_visibility`] gives them. Its cost follows what the query asked, not
    /// what the graph holds: a drag's frame on a kept graph shows the lists it read.
    /// (A new graph's first query shows every edge found, as the full build's of those
    /// nodes; a kept one does not show the lists of earlier queries.)
    pub fn graph(&self) -> VisibilityGraph {
        let g = &self.graph;
        let k = g.nodes.len();
        let mut edges = g.edges.clone();
        let add = |edges: &mut Vec<[u32; 2]>, u: u32, list: &[u32]| {
            edges.extend(list.iter().map(|&v| [u.min(v), u.max(v)]));
        };
        for &u in &self.asked {
            let i = u as usize;
            if i == 0 && self.index.convex {
                add(&mut edges, 0, &self.from_start);
            }
            match &self.corners[i] {
                Some(Known::All(l) | Known::From(_, l)) => add(&mut edges, u, l),
                Some(Known::Partial(p)) => add(&mut edges, u, &p.found),
                Some(Known::Stale) | None => {}
            }
            let known = self.index.convex || self.goal_asked[i] == self.goal_epoch;
            if i != k - 1 && known && self.sees_goal[i] {
                edges.push([u, k as u32 - 1]);
            }
        }
        crate::geom::sort_u32_pairs(&mut edges);
        edges.dedup();
        let nodes = &g.nodes;
        let lengths = (edges.iter())
            .map(|&[a, b]| (nodes[b as usize] - nodes[a as usize]).norm())
            .collect();
        VisibilityGraph {
            nodes: g.nodes.clone(),
            node_polygon: g.node_polygon.clone(),
            blocked: g.blocked.clone(),
            edges,
            lengths,
            candidates: g.candidates,
            forbidden: g.forbidden,
            swept: g.swept,
            grid_work: g.grid_work,
            truncated: g.truncated,
        }
    }
}

/// Block the nodes of `g` outside `world` (corners: also on its edge, see
/// [`corner_off_world`]) and drop their edges (a bounded scene's box).
pub fn block_outside(g: &mut VisibilityGraph, world: &Option<Bbox>) {
    if world.is_none() {
        return;
    }
    for ((b, &p), o) in g.blocked.iter_mut().zip(&g.nodes).zip(&g.node_polygon) {
        *b |= if o.is_some() {
            corner_off_world(world, p)
        } else {
            outside_world(world, p)
        };
    }
    let blocked = &g.blocked;
    let keep: Vec<bool> = g
        .edges
        .iter()
        .map(|&[a, b]| !blocked[a as usize] && !blocked[b as usize])
        .collect();
    let mut i = 0;
    g.edges.retain(|_| {
        i += 1;
        keep[i - 1]
    });
    let mut i = 0;
    g.lengths.retain(|_| {
        i += 1;
        keep[i - 1]
    });
}
