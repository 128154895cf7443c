//! Stage 8, live editing: reuse the graph of everything but what is being dragged.

use super::grid::{edges_from_node, NodeScratch, Targets};
use super::index::ObstacleIndex;
use super::{
    build_visibility, edgeless_graph, sort_edges, ExactBuild, VisibilityGraph, VisibilityMethod,
    VisibilityOptions,
};
use crate::geom::{orient, segment_enters_convex, Bbox, Orientation, Point, Ring};

/// A graph over some of the polygons (the *kept* ones), to be completed by the rest.
#[derive(Debug, Clone)]
struct BaseGraph {
    start: Point,
    goal: Point,
    /// Whether `edges` hold the start's (the goal's) edges for `start` (`goal`).
    has_start: bool,
    has_goal: bool,
    kept: Vec<Ring>,
    /// Edges among start, the kept polygons' vertices and goal, numbered in that order.
    edges: Vec<[u32; 2]>,
    candidates: usize,
    forbidden: usize,
}

/// Reuse between visibility builds while something moves — the start, the goal or
/// obstacles, as when a user drags one. The first build after a change of what moves
/// builds the graph of everything else (the *base*); later builds keep the base's edges
/// that the moving obstacles do not cut and add the moving items' own edges, found by
/// the same per-node pass as a full build. An obstacle that merges into the moving one
/// (a drag pushed it into a neighbour) is covered by it, so the base still holds. The
/// result equals a full build's exactly (a property test checks it); `candidates` and
/// `forbidden` count the work this build did. Only the exact test on convex obstacles is
/// cached; anything else builds in full.
#[derive(Debug, Clone, Default)]
pub struct VisibilityCache {
    last: Option<(Point, Point, Vec<Ring>, VisibilityGraph)>,
    base: Option<BaseGraph>,
    /// How the last build was made (for tests and benchmarks).
    pub last_build: CachedBuild,
}

/// How [`VisibilityCache::build`] made its graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CachedBuild {
    #[default]
    /// A full build (first use, or inputs the cache does not reuse).
    Full,
    /// Same inputs as the last build.
    Unchanged,
    /// A new base without what just moved, then the moving items' edges.
    NewBase,
    /// The kept base plus the moving items' edges.
    Reused,
}

impl VisibilityCache {
    /// [`build_visibility`] with reuse across calls (see [`VisibilityCache`]): the same
    /// graph as `build_visibility(start, goal, inflated, options)`.
    pub fn build(
        &mut self,
        start: Point,
        goal: Point,
        inflated: &[Ring],
        options: &VisibilityOptions,
    ) -> VisibilityGraph {
        build_cached(start, goal, inflated, options, self)
    }
}

fn build_cached(
    start: Point,
    goal: Point,
    inflated: &[Ring],
    options: &VisibilityOptions,
    cache: &mut VisibilityCache,
) -> VisibilityGraph {
    // The cache's base builds use the same options, so any grid budget is cacheable.
    let cacheable = options.convex
        && options.method == VisibilityMethod::Exact
        && matches!(options.build, ExactBuild::Grid { .. });
    let last = match cache.last.take() {
        Some(l) if cacheable => l,
        _ => {
            let g = build_visibility(start, goal, inflated, options);
            cache.base = None;
            cache.last_build = CachedBuild::Full;
            // A graph cut short at the work cap is not a base to build on.
            cache.last =
                (cacheable && !g.truncated).then(|| (start, goal, inflated.to_vec(), g.clone()));
            return g;
        }
    };
    let (ls, lg, lp, lgraph) = &last;
    let start_moved = *ls != start;
    let goal_moved = *lg != goal;
    let since_last = match_polygons(lp, inflated);
    if !start_moved && !goal_moved && since_last.moving.is_empty() && since_last.vanished.is_empty()
    {
        cache.last_build = CachedBuild::Unchanged;
        let g = lgraph.clone();
        cache.last = Some(last);
        return g;
    }
    // What changed since the last build, in nodes. Reusing the base rebuilds what moved
    // since the base was made; a new base costs a full build. Rebuilding up to 1/16 of
    // the nodes more than just changed stays far cheaper (a merged neighbour coming back,
    // obstacles dragged one after another), so the base goes only past that.
    let changed_nodes =
        since_last.moving_nodes(inflated) + start_moved as usize + goal_moved as usize;
    let slack = lgraph.nodes.len() / 16;
    let reused = cache.base.as_ref().and_then(|base| {
        let g = compose(base, start, goal, inflated)?;
        (g.1 <= changed_nodes + slack).then_some(g.0)
    });
    let g = match reused {
        Some(g) => {
            cache.last_build = CachedBuild::Reused;
            g
        }
        None => {
            let base = if since_last.moving.is_empty() {
                // Only points moved (or obstacles vanished into nothing): the last graph less
                // the moved points' edges, which the points' own passes then rebuild.
                let k = lgraph.nodes.len() as u32;
                BaseGraph {
                    start: *ls,
                    goal: *lg,
                    has_start: !start_moved,
                    has_goal: !goal_moved,
                    kept: lp.clone(),
                    edges: lgraph
                        .edges
                        .iter()
                        .copied()
                        .filter(|e| {
                            e.iter()
                                .all(|&n| !(start_moved && n == 0 || goal_moved && n == k - 1))
                        })
                        .collect(),
                    candidates: 0,
                    forbidden: 0,
                }
            } else {
                let kept: Vec<Ring> = inflated
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| !since_last.moving.contains(i))
                    .map(|(_, p)| p.clone())
                    .collect();
                let b = build_visibility(start, goal, &kept, options);
                if b.truncated {
                    // Past the work cap: the whole graph is cut short too (no base kept).
                    cache.base = None;
                    cache.last_build = CachedBuild::Full;
                    return build_visibility(start, goal, inflated, options);
                }
                BaseGraph {
                    start,
                    goal,
                    has_start: true,
                    has_goal: true,
                    kept,
                    edges: b.edges,
                    candidates: b.candidates,
                    forbidden: b.forbidden,
                }
            };
            let g = compose(&base, start, goal, inflated);
            cache.base = Some(base);
            cache.last_build = CachedBuild::NewBase;
            match g {
                Some((g, _)) => g,
                None => {
                    // Cannot happen (the base is made for these inputs); stay correct anyway.
                    debug_assert!(false, "a fresh base must compose");
                    cache.base = None;
                    cache.last_build = CachedBuild::Full;
                    build_visibility(start, goal, inflated, options)
                }
            }
        }
    };
    cache.last = Some((start, goal, inflated.to_vec(), g.clone()));
    g
}

/// How the current polygons relate to a reference list: `matched[i]` is the reference
/// index current polygon i equals (in order), `moving` the current polygons that equal
/// none, `vanished` the reference polygons that no current one equals.
pub(super) struct Matching {
    pub(super) matched: Vec<Option<usize>>,
    pub(super) moving: Vec<usize>,
    pub(super) vanished: Vec<usize>,
}

impl Matching {
    pub(super) fn moving_nodes(&self, current: &[Ring]) -> usize {
        self.moving.iter().map(|&i| current[i].len()).sum()
    }
}

pub(super) fn match_polygons(reference: &[Ring], current: &[Ring]) -> Matching {
    let mut m = Matching {
        matched: vec![None; current.len()],
        moving: Vec::new(),
        vanished: Vec::new(),
    };
    let mut j = 0;
    for (i, p) in current.iter().enumerate() {
        // Order is kept between builds; a reference polygon may have vanished (merged).
        match reference[j.min(reference.len())..]
            .iter()
            .position(|q| q == p)
        {
            Some(off) => {
                m.vanished.extend(j..j + off);
                m.matched[i] = Some(j + off);
                j += off + 1;
            }
            None => m.moving.push(i),
        }
    }
    m.vanished.extend(j..reference.len());
    m
}

/// The base's edges that still hold, plus the moving items' own edges; `None` when the
/// base does not fit (a kept polygon vanished without a moving one covering it). Also
/// returns how many nodes had to be rebuilt.
fn compose(
    base: &BaseGraph,
    start: Point,
    goal: Point,
    inflated: &[Ring],
) -> Option<(VisibilityGraph, usize)> {
    let m = match_polygons(&base.kept, inflated);
    // A vanished kept polygon's blocking is only still right if a moving polygon covers it.
    for &j in &m.vanished {
        let covered_by = |i: &usize| {
            let q = &inflated[*i];
            base.kept[j].iter().all(|&p| {
                let n = q.len();
                let s = crate::geom::signed_area2(q);
                (0..n).all(|t| {
                    let o = orient(q[t], q[(t + 1) % n], p);
                    o == Orientation::Collinear || (o == Orientation::CounterClockwise) == (s > 0.0)
                })
            })
        };
        if !m.moving.iter().any(covered_by) {
            return None;
        }
    }
    let start_moving = !base.has_start || base.start != start;
    let goal_moving = !base.has_goal || base.goal != goal;
    let mut index = ObstacleIndex::new(inflated, true);
    let mut g = edgeless_graph(start, goal, inflated, &index);
    let k = g.nodes.len();
    g.candidates = base.candidates;
    g.forbidden = base.forbidden;
    // Base numbering → this layout.
    let mut map: Vec<u32> = vec![u32::MAX; 2 + base.kept.iter().map(Vec::len).sum::<usize>()];
    let base_goal = map.len() - 1;
    if !start_moving {
        map[0] = 0;
    }
    if !goal_moving {
        map[base_goal] = (k - 1) as u32;
    }
    let mut base_first = Vec::with_capacity(base.kept.len());
    let mut acc = 1usize;
    for p in &base.kept {
        base_first.push(acc);
        acc += p.len();
    }
    let mut cur = 1usize;
    for (i, p) in inflated.iter().enumerate() {
        if let Some(j) = m.matched[i] {
            for t in 0..p.len() {
                map[base_first[j] + t] = (cur + t) as u32;
            }
        }
        cur += p.len();
    }
    let cuts: Vec<(usize, Bbox)> = m
        .moving
        .iter()
        .map(|&x| (x, Bbox::of(&index.polygons[x])))
        .collect();
    g.edges.reserve(base.edges.len() + 64);
    for e in &base.edges {
        let [a, b] = e.map(|n| map[n as usize]);
        if a == u32::MAX || b == u32::MAX || g.blocked[a as usize] || g.blocked[b as usize] {
            continue;
        }
        let (pa, pb) = (g.nodes[a as usize], g.nodes[b as usize]);
        let sb = Bbox::of(&[pa, pb]);
        let cut = cuts.iter().any(|(x, bx)| {
            let (c, r) = index.circles[*x];
            sb.overlaps(bx)
                && crate::geom::dist_point_segment(c, pa, pb) <= r
                && segment_enters_convex(pa, pb, &index.polygons[*x])
        });
        if cut {
            g.forbidden += 1;
        } else {
            g.edges.push([a.min(b), a.max(b)]);
        }
    }
    let mut s = NodeScratch::new(inflated);
    let mut rebuilt = 0;
    for &x in &m.moving {
        let first = s.first_node[x];
        for u in first..first + inflated[x].len() {
            edges_from_node(&mut g, &mut index, inflated, u, Targets::All, &mut s, &[]);
            rebuilt += 1;
        }
    }
    for (moving, u) in [(start_moving, 0), (goal_moving, k - 1)] {
        if moving {
            edges_from_node(&mut g, &mut index, inflated, u, Targets::All, &mut s, &[]);
            rebuilt += 1;
        }
    }
    sort_edges(&mut g);
    Some((g, rebuilt))
}
