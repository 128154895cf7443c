//! Stage 8: network nodes, forbidden paths and the visibility graph (paper formulas 11–15).
//!
//! Nodes (formulas 11–12): D1 = start, then every vertex of every banded obstacle in
//! order, Dk = goal. A segment Da Db is a *forbidden path* (M(a, b) = ∞, formula 13) when it
//! passes through an obstacle's interior. Two tests:
//!
//! * [`VisibilityMethod::Exact`] (default): exact, on the kernel's robust predicates. A
//!   segment may run along an edge or through a vertex, never through an interior —
//!   right for vertical segments, slivers thinner than a pixel, collinear vertices and
//!   end points on a boundary.
//! * [`VisibilityMethod::Paper`]: the paper's detection points: x stepped from x_a + 1 to
//!   x_b − 1, the point on the line tested for *strict* inclusion in all half-planes
//!   a_jᵀD ≤ b_j of an obstacle (formula 15). Faithful, so it misses vertical segments
//!   and crossings thinner than a pixel step.
//!
//! The exact graph keeps only the segments a shortest path can use: a shortest path bends
//! only at obstacle vertices and leaves each bend along a line that supports the obstacle
//! there, so a candidate must be tangent at each end that is a vertex (between convex
//! obstacles: the bitangents and the obstacles' own edges). Candidates come from a linear
//! scan of each other polygon's edge signs, and each is tested only against the polygons
//! in the grid cells it crosses (a uniform grid over the banded obstacles, with
//! bounding-circle rejections), never against every edge: no O(n³) step. Polygons outside
//! a vertex's tangent cone are skipped, and far candidates whose ray lies strictly inside
//! the inscribed-disk angle of a polygon wholly nearer than them are forbidden without a
//! walk (an occlusion shortcut; rays near an interval's end get the exact test). The
//! paper's build tests every pair, as the paper does.
//!
//! Worst case: the grid build counts its work, and past [`GRID_WORK_PER_N2_LOG_N`] ·
//! n² ⌈log₂ n⌉ it hands over to a rotational sweep (Lee's algorithm, specialised to
//! disjoint convex polygons: around each node the polygons the ray crosses are kept in a
//! treap, nearest first), so the exact convex build is O(n² log n) on every input and
//! O(n + edges) in memory. [`ExactBuild::Sweep`] runs the sweep alone. The concave
//! build (`convexify: false`) does the same over the obstacles' edges (Lee's sweep with
//! the vertices on the ray taken nearest first), for simple polygons without holes; a
//! band holding an enclosed room stays on the grid build.
//!
//! Polygons with holes (a wall around free rooms) are read as rings ([`Holes`]): every
//! exterior, then every interior, each ring's vertices nodes. A segment enters such a
//! polygon when it enters its exterior and is not wholly within one closed hole; a hole's
//! corner is a turning point where the wall is convex towards the room. No ring is joined
//! to another, so a segment from the open floor into a room crosses a ring's edge.
//!
//! Files: the README's layout table names each file of this folder and what it holds.
//!
//! Live editing: [`VisibilityCache::build`] keeps the graph of everything but what is
//! being dragged and rebuilds only the moving items' nodes (see [`VisibilityCache`]).
//!
//! Counts: `candidates` is the number of segments the test examined (tangent pairs for the
//! exact build, all pairs for the paper's), `forbidden` how many of them it rejected;
//! visible pairs that cannot be on a shortest path are not counted at all.
//!
//! ```
//! use turnpath::geom::pt;
//! use turnpath::stages::visibility::{build_visibility, VisibilityOptions};
//! let sq = vec![pt(4.0, -1.0), pt(6.0, -1.0), pt(6.0, 1.0), pt(4.0, 1.0)];
//! let g = build_visibility(pt(0.0, 0.0), pt(10.0, 0.0), &[sq], &VisibilityOptions::default());
//! assert_eq!(g.nodes.len(), 6);
//! assert!(!g.edges.contains(&[0, 5])); // start–goal goes through the square
//! assert!(g.edges.contains(&[0, 1])); // start → (4,−1)
//! ```

pub use crate::geom::Holes;
use crate::geom::{orient, Orientation, Point, Ring};

/// Which forbidden-path test builds the visibility graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VisibilityMethod {
    /// Exact segment test on robust predicates (default).
    #[default]
    Exact,
    /// The paper's sampled detection points (formula 15), kept for teaching.
    Paper,
}

impl VisibilityMethod {
    /// The JSON name: `"exact"` or `"paper"`.
    pub fn name(self) -> &'static str {
        match self {
            VisibilityMethod::Exact => "exact",
            VisibilityMethod::Paper => "paper",
        }
    }

    /// Read `"exact"` or `"paper"`.
    pub fn parse(s: &str) -> Option<VisibilityMethod> {
        match s {
            "exact" => Some(VisibilityMethod::Exact),
            "paper" => Some(VisibilityMethod::Paper),
            _ => None,
        }
    }
}

mod angles;
mod cache;
mod concave;
mod edges;
mod explain;
mod grid;
mod index;
mod lazy;
mod outward;
mod reference;
mod sweep;
mod taut;
#[cfg(test)]
mod tests;

pub use cache::{CachedBuild, VisibilityCache};
use concave::build_exact_general;
pub use explain::{chord, detection_points, explain_exact, half_plane, ExactReason};
use grid::build_exact_convex;
pub use grid::GRID_WORK_PER_N2_LOG_N;
pub use index::{ObstacleIndex, MAX_DETECTION_POINTS};

pub use lazy::{block_outside, corner_off_world, outside_world, LazyGraph, LAZY_WORK_PER_N2_LOG_N};
use reference::{build_paper, build_visibility_naive};
use sweep::build_exact_sweep;

/// The network and its visible segments.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VisibilityGraph {
    /// D1 = start, the banded obstacles' vertices in order, Dk = goal.
    pub nodes: Vec<Point>,
    /// For each node the (polygon, vertex) it is, `None` for start and goal.
    pub node_polygon: Vec<Option<(u32, u32)>>,
    /// Nodes strictly inside some banded obstacle: they connect to nothing.
    pub blocked: Vec<bool>,
    /// Visible segments as node pairs `[a, b]` with a < b, and their lengths.
    pub edges: Vec<[u32; 2]>,
    /// Length of each edge.
    pub lengths: Vec<f64>,
    /// Segments examined by the forbidden-path test (see the module doc).
    pub candidates: usize,
    /// Examined segments the test rejected.
    pub forbidden: usize,
    /// Whether the exact convex build handed over to the rotational sweep (its grid
    /// build ran past the O(n² log n) budget).
    pub swept: bool,
    /// The grid build's work as a fraction of n² ⌈log₂ n⌉ (0 for the other builds).
    pub grid_work: f64,
    /// The build stopped at its work cap ([`VisibilityOptions::max_work`], or where the
    /// sweep cannot take over, [`MAX_GRID_WORK_PER_N2_LOG_N`]) before testing every pair:
    /// the graph is incomplete, and the planner says the map is too large instead of
    /// giving a path that may not be the shortest.
    pub truncated: bool,
}

/// The most work (per n² ⌈log₂ n⌉) the concave grid build may spend where the rotational
/// sweep cannot take over (walls around rooms: polygons with holes).
pub const MAX_GRID_WORK_PER_N2_LOG_N: f64 = 16.0 * GRID_WORK_PER_N2_LOG_N;

/// The default work cap of one plan's visibility tests, in work units: one unit is one
/// step of the exact tests — a grid cell visited, a polygon vertex or edge looked at, a
/// node scanned by a pass or a sweep (a few nanoseconds each, natively). Every build
/// counts them (the on-demand passes, the grid builds, the sweeps, the paper's test) and
/// stops past the cap with [`VisibilityGraph::truncated`], so no input plans for
/// minutes. Each of the ten shared 512- and 1024-cell maps plans a long query within a
/// fifth of it (see the README).
pub const MAX_WORK: f64 = 2e10;

/// A work cap given as a number of units (≥ 0; NaN and negatives cap at 0).
fn work_cap(max_work: f64) -> u64 {
    // `as` saturates: NaN → 0, ∞ → u64::MAX.
    max_work as u64
}

/// The nodes joined to `node` by `edges` (pairs of node indices), sorted, each once.
pub fn neighbours(edges: &[[u32; 2]], node: u32) -> Vec<u32> {
    let mut out: Vec<u32> = edges
        .iter()
        .filter_map(|&[a, b]| match (a == node, b == node) {
            (true, _) => Some(b),
            (_, true) => Some(a),
            _ => None,
        })
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// Node list D1 … Dk (formulas 11–12) and each node's polygon.
pub fn network_nodes(
    start: Point,
    goal: Point,
    inflated: &[Ring],
) -> (Vec<Point>, Vec<Option<(u32, u32)>>) {
    let k = inflated.iter().map(|p| p.len()).sum::<usize>() + 2;
    let mut nodes = Vec::with_capacity(k);
    let mut owner = Vec::with_capacity(k);
    nodes.push(start);
    owner.push(None);
    for (pi, poly) in inflated.iter().enumerate() {
        for (vi, &p) in poly.iter().enumerate() {
            nodes.push(p);
            owner.push(Some((pi as u32, vi as u32)));
        }
    }
    nodes.push(goal);
    owner.push(None);
    (nodes, owner)
}

/// How to build a visibility graph: the forbidden-path test, what the obstacles are, and
/// (for the exact test) which build. One struct instead of one function per variant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VisibilityOptions {
    /// The paper's detection-point test or the exact one.
    pub method: VisibilityMethod,
    /// The polygons are convex, counter-clockwise and pairwise disjoint (the obstacles
    /// stage guarantees it with `convexify`).
    pub convex: bool,
    /// Which exact build runs (ignored by the paper's test).
    pub build: ExactBuild,
    /// The most work (work units, [`MAX_WORK`] by default) the build may spend, then
    /// [`VisibilityGraph::truncated`].
    pub max_work: f64,
}

impl Default for VisibilityOptions {
    /// The exact test on convex obstacles, built as the planner builds it.
    fn default() -> Self {
        VisibilityOptions {
            method: VisibilityMethod::Exact,
            convex: true,
            build: ExactBuild::default(),
            max_work: MAX_WORK,
        }
    }
}

impl VisibilityOptions {
    /// `method` on obstacles that are `convex` or not, with the planner's build.
    pub fn new(method: VisibilityMethod, convex: bool) -> VisibilityOptions {
        VisibilityOptions {
            method,
            convex,
            ..VisibilityOptions::default()
        }
    }
}

/// Which exact build makes the graph. `Grid` and `Sweep` give the same edges; `Naive`
/// gives the unpruned graph.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ExactBuild {
    /// The grid build while its work stays within `budget` units of n² ⌈log₂ n⌉, then the
    /// rotational sweep ([`GRID_WORK_PER_N2_LOG_N`] by default; 0 sweeps at once).
    Grid {
        /// Work budget in units of n² ⌈log₂ n⌉.
        budget: f64,
    },
    /// The rotational sweep alone, O(n² log n) on every input (see the module doc); on
    /// concave obstacles, `Grid { budget: 0.0 }` (bands that are not simple polygons stay
    /// on the grid).
    Sweep,
    /// Every pair against every edge of every obstacle, O(n³), no tangency pruning: the
    /// benchmarks' reference (same edges as the full unpruned visibility graph).
    Naive,
}

impl Default for ExactBuild {
    fn default() -> Self {
        ExactBuild::Grid {
            budget: GRID_WORK_PER_N2_LOG_N,
        }
    }
}

/// Build the visibility graph over start, goal and the banded obstacles (pixel-area
/// frame) as `options` say.
pub fn build_visibility(
    start: Point,
    goal: Point,
    inflated: &[Ring],
    options: &VisibilityOptions,
) -> VisibilityGraph {
    build_visibility_with_holes(start, goal, inflated, &Holes::default(), options)
}

/// [`build_visibility`] over rings some of which are `holes` (not with `convex`).
pub fn build_visibility_with_holes(
    start: Point,
    goal: Point,
    inflated: &[Ring],
    holes: &Holes,
    options: &VisibilityOptions,
) -> VisibilityGraph {
    let exact = options.method == VisibilityMethod::Exact;
    if exact && options.build == ExactBuild::Naive {
        return build_visibility_naive(start, goal, inflated, holes);
    }
    let (convex, cap) = (options.convex, work_cap(options.max_work));
    let mut index = ObstacleIndex::with_holes(inflated, holes, convex);
    let mut g = edgeless_graph(start, goal, inflated, &index);
    match (options.method, options.build) {
        (VisibilityMethod::Paper, _) => build_paper(&mut g, &mut index, cap),
        (_, ExactBuild::Sweep) if convex => build_exact_sweep(&mut g, &mut index, inflated, cap),
        (_, ExactBuild::Sweep) => build_exact_general(&mut g, &mut index, inflated, 0.0, cap),
        (_, ExactBuild::Grid { budget }) if convex => {
            build_exact_convex(&mut g, &mut index, inflated, budget, cap)
        }
        (_, ExactBuild::Grid { budget }) => {
            build_exact_general(&mut g, &mut index, inflated, budget, cap)
        }
        (_, ExactBuild::Naive) => unreachable!("handled above"),
    }
    sort_edges(&mut g);
    g
}

/// The nodes D1 … Dk, each node's polygon and which nodes are blocked, no edges yet.
/// A node strictly inside an obstacle (start, goal, or a vertex of an overlapping
/// concave band) connects to nothing; disjoint convex bands hold none of their vertices.
fn edgeless_graph(
    start: Point,
    goal: Point,
    inflated: &[Ring],
    index: &ObstacleIndex,
) -> VisibilityGraph {
    let (nodes, owner) = network_nodes(start, goal, inflated);
    let blocked = nodes
        .iter()
        .zip(&owner)
        .map(|(&p, o)| (o.is_none() || !index.convex) && index.containing(p).is_some())
        .collect();
    VisibilityGraph {
        nodes,
        node_polygon: owner,
        blocked,
        ..Default::default()
    }
}

/// Edges in (a, b) order, each once, lengths to match: every build, full or cached,
/// hands the search the same list.
fn sort_edges(g: &mut VisibilityGraph) {
    crate::geom::sort_u32_pairs(&mut g.edges);
    g.edges.dedup();
    let nodes = &g.nodes;
    g.lengths = g
        .edges
        .iter()
        .map(|&[a, b]| (nodes[b as usize] - nodes[a as usize]).norm())
        .collect();
}

fn push_edge(g: &mut VisibilityGraph, a: usize, b: usize) {
    let (a, b) = if a < b { (a, b) } else { (b, a) };
    g.edges.push([a as u32, b as u32]);
    g.lengths.push((g.nodes[b] - g.nodes[a]).norm());
}

/// Whether the line u → w supports u's own polygon at u (both neighbours on one closed side).
#[inline]
fn tangent_at(u: Point, w: Point, prev: Point, next: Point) -> bool {
    let a = orient(u, w, prev);
    let b = orient(u, w, next);
    !matches!(
        (a, b),
        (Orientation::CounterClockwise, Orientation::Clockwise)
            | (Orientation::Clockwise, Orientation::CounterClockwise)
    )
}

fn neighbours_of(inflated: &[Ring], pv: (u32, u32)) -> (Point, Point) {
    let poly = &inflated[pv.0 as usize];
    let n = poly.len();
    let i = pv.1 as usize;
    (poly[(i + n - 1) % n], poly[(i + 1) % n])
}

/// The side of each edge q_j q_{j+1} that `p` is on: 1 left, −1 right, 0 on its line.
fn edge_signs(p: Point, q: &[Point], signs: &mut Vec<i8>) {
    let m = q.len();
    signs.clear();
    signs.extend((0..m).map(|j| match orient(p, q[j], q[(j + 1) % m]) {
        Orientation::CounterClockwise => 1,
        Orientation::Clockwise => -1,
        Orientation::Collinear => 0,
    }));
}
