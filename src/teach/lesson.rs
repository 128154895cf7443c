//! The Learn panel's lesson on one map: the map planned for teaching (the whole visibility
//! graph and the search's step trace, up to [`LESSON_MAX_NODES`] nodes), made where the map
//! is planned (the app's planning worker) and then asked question by question: the
//! step-through's plan and trace ([`Lesson::view`]), why a segment is forbidden
//! ([`Lesson::explain`]), what a node sees ([`Lesson::sight`]). The page draws the answers
//! and plans nothing; a map too big for the whole graph is still explained, on the query
//! graph, without the trace.

use serde::Serialize;

use super::{SegmentExplanation, Teaching};
use crate::geom::Point;
use crate::plan::{plan_with, GraphMode, Plan, PlanOptions};
use crate::scene::Scene;
use crate::stages::path::{SearchMethod, TraceEvent};
use crate::stages::visibility::ObstacleIndex;

/// The largest map a lesson plans with the whole visibility graph and the search's trace,
/// in nodes. In the worker, not on the page: a 1,026-node map's full graph and trace took
/// a fraction of a second there (its paper plan, every pair sampled, 3.3 s).
pub const LESSON_MAX_NODES: usize = 1500;

/// The largest map whose forbidden segments are listed, in nodes (every pair is tested).
pub const FORBIDDEN_MAX_NODES: usize = 400;

/// On a map above [`LESSON_MAX_NODES`], the most nodes a [`Sight`] tests (the nearest).
pub const SIGHT_MAX_NODES: usize = 2000;

/// The lesson's plan as the page draws it: what the step-through, the forbidden segments'
/// picks and the stage views read.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LessonView {
    /// The search planned ("modified" or "dijkstra").
    pub search: &'static str,
    /// The nodes D1 … Dk (0-based here).
    pub nodes: Vec<[f64; 2]>,
    /// The banded obstacles' rings (the plan's `inflated`: exteriors, then rooms), which
    /// the explanations' `obstacle` indexes.
    pub obstacles: Vec<Vec<[f64; 2]>>,
    /// The whole graph's edges (`None` above [`LESSON_MAX_NODES`]).
    pub visible: Option<Vec<[u32; 2]>>,
    /// Every node pair the scene's test forbids (`None` above [`FORBIDDEN_MAX_NODES`]).
    pub forbidden: Option<Vec<[u32; 2]>>,
    /// The path as node indices.
    pub path: Vec<u32>,
    /// Its length in pixels (`None` without a path).
    pub length: Option<f64>,
    /// Why there is no path, in words.
    pub reason: Option<String>,
    /// The safety band's width (pixels).
    pub margin: f64,
    /// R_min in pixels (0 without a vehicle and scale).
    pub r_min_px: f64,
    /// The search's steps (`None` above [`LESSON_MAX_NODES`]).
    pub trace: Option<Vec<TraceEvent>>,
    /// Why the graph and the trace are left out, in words.
    pub note: Option<String>,
}

/// What a node sees: the nodes it is joined to and those with a clear line the graph
/// leaves out (no shortest path can use them).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sight {
    /// The node (0-based).
    pub node: u32,
    /// Joined to it in the whole graph; above [`LESSON_MAX_NODES`], every tested node with
    /// a clear line to it.
    pub sees: Vec<u32>,
    /// A clear line the graph leaves out (empty above [`LESSON_MAX_NODES`]).
    pub clear_only: Vec<u32>,
    /// Whether `sees` is the whole graph's (else the clear lines among the nearest nodes).
    pub in_graph: bool,
    /// How many other nodes were tested.
    pub tested: usize,
}

/// One map planned for teaching, kept for the questions that follow.
pub struct Lesson {
    plan: Plan,
    index: ObstacleIndex,
    /// The plan has the whole graph and the trace.
    full: bool,
}

impl Lesson {
    /// Plan `scene` with `search` (the scene's own when `None`): the whole graph and the
    /// trace up to `max_nodes` nodes (the app passes [`LESSON_MAX_NODES`]), else the query
    /// graph alone.
    pub fn of(scene: &Scene, search: Option<SearchMethod>, max_nodes: usize) -> Lesson {
        let mut s = scene.clone();
        if let Some(m) = search {
            s.search = m;
        }
        // Every ring's corners are nodes, a room's too (a wall's outline may be small, its rooms not).
        let nodes = 2 + s.obstacles.iter().map(|o| o.vertex_count()).sum::<usize>();
        let full = nodes <= max_nodes;
        let options = PlanOptions {
            trace: full,
            graph: if full {
                GraphMode::Full
            } else {
                GraphMode::Query
            },
            ..PlanOptions::default()
        };
        let plan = plan_with(&s, &options);
        let index = ObstacleIndex::with_holes(&plan.inflated, &plan.inflated_holes, plan.convex);
        Lesson { plan, index, full }
    }

    /// The plan as the page draws it.
    pub fn view(&self) -> LessonView {
        let p = &self.plan;
        let k = p.nodes.len();
        let xy = |q: &Point| [q.x, q.y];
        let note = (!self.full).then(|| {
            format!(
                "This map has {k} nodes: too many for the whole graph and the search's steps \
                 (up to {LESSON_MAX_NODES} nodes)."
            )
        });
        LessonView {
            search: p.search.name(),
            nodes: p.nodes.iter().map(xy).collect(),
            obstacles: p
                .inflated
                .iter()
                .map(|r| r.iter().map(xy).collect())
                .collect(),
            visible: self.full.then(|| p.visible.clone()),
            forbidden: (k <= FORBIDDEN_MAX_NODES).then(|| p.forbidden_pairs(FORBIDDEN_MAX_NODES)),
            path: p.path_nodes.clone(),
            length: (p.reachable && !p.path_nodes.is_empty()).then_some(p.length),
            reason: p.reason.clone(),
            margin: p.margin,
            r_min_px: p.r_min_px,
            trace: self.full.then(|| p.trace.clone()),
            note,
        }
    }

    /// Why segment a–b is or is not forbidden, by both tests (`None` for a bad node).
    pub fn explain(&self, a: usize, b: usize) -> Option<SegmentExplanation> {
        let mut e = self.plan.explain_segment(a, b)?;
        // The query graph holds only what the search expanded: "in the graph" needs the whole.
        e.in_graph &= self.full;
        Some(e)
    }

    /// What node `n` sees (`None` for a bad node): the whole graph's neighbours and the
    /// clear lines it leaves out, or above the limit the clear lines to the nearest nodes.
    pub fn sight(&mut self, n: usize) -> Option<Sight> {
        let p = &self.plan;
        let from = *p.nodes.get(n)?;
        let mut others: Vec<usize> = (0..p.nodes.len()).filter(|&j| j != n).collect();
        if !self.full && others.len() > SIGHT_MAX_NODES {
            // The nearest by the one f64-key sort (ties by index): a `select_nth_unstable_by`
            // here was a whole copy of the unstable sort in the wasm, for a cold path.
            let d: Vec<f64> = others.iter().map(|&j| (p.nodes[j] - from).norm()).collect();
            let order = crate::geom::order_by(&d);
            let mut near: Vec<usize> = (order[..SIGHT_MAX_NODES].iter())
                .map(|&i| others[i as usize])
                .collect();
            near.sort_unstable();
            others = near;
        }
        let index = &mut self.index;
        let blocked = &p.blocked;
        let mut clear = |j: usize| {
            !blocked[n] && !blocked[j] && !index.segment_blocked(from, p.nodes[j], [u32::MAX; 2])
        };
        let tested = others.len();
        let (sees, clear_only) = if self.full {
            let sees = p.visible_from(n as u32);
            let clear_only = others
                .into_iter()
                .filter(|&j| !sees.contains(&(j as u32)) && clear(j))
                .map(|j| j as u32)
                .collect();
            (sees, clear_only)
        } else {
            let sees = others.into_iter().filter(|&j| clear(j)).map(|j| j as u32);
            (sees.collect(), Vec::new())
        };
        Some(Sight {
            node: n as u32,
            sees,
            clear_only,
            in_graph: self.full,
            tested,
        })
    }

    /// The plan the lesson holds.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }
}

/// JSON of any lesson answer (the worker posts it to the page).
pub fn to_json<T: Serialize>(answer: &T) -> String {
    serde_json::to_string(answer).unwrap_or_else(|_| "null".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIGURE9: &str = include_str!("../../tests/data/figure9.json");

    #[test]
    fn the_lesson_is_the_full_plan_with_its_trace() {
        let scene = Scene::from_json(FIGURE9).expect("figure 9");
        let l = Lesson::of(&scene, Some(SearchMethod::Modified), LESSON_MAX_NODES);
        let v = l.view();
        let full = crate::plan::plan_with(
            &Scene {
                search: SearchMethod::Modified,
                ..scene.clone()
            },
            &PlanOptions {
                trace: true,
                graph: GraphMode::Full,
                ..PlanOptions::default()
            },
        );
        assert_eq!(v.search, "modified");
        assert_eq!(v.path, full.path_nodes);
        assert_eq!(v.length, Some(full.length));
        assert_eq!(v.visible.as_deref(), Some(&full.visible[..]));
        assert_eq!(v.trace.as_deref(), Some(&full.trace[..]));
        assert!(!full.trace.is_empty());
        assert_eq!(v.forbidden, Some(full.forbidden_pairs(FORBIDDEN_MAX_NODES)));
        assert!(v.note.is_none());
        let d = Lesson::of(&scene, Some(SearchMethod::Dijkstra), LESSON_MAX_NODES).view();
        assert_eq!(d.search, "dijkstra");
        assert_ne!(d.trace, v.trace, "each search its own steps");
    }

    #[test]
    fn sight_splits_clear_lines_into_the_graphs_and_the_left_out() {
        let scene = Scene::from_json(FIGURE9).expect("figure 9");
        let mut l = Lesson::of(&scene, None, LESSON_MAX_NODES);
        let k = l.plan().nodes.len();
        for n in 0..k {
            let s = l.sight(n).expect("a node");
            assert_eq!(s.sees, l.plan().visible_from(n as u32));
            assert_eq!(s.tested, k - 1);
            for j in 0..k {
                if j == n {
                    continue;
                }
                // An independent check: the explanation's own verdict on the segment.
                let free = l.explain(n, j).expect("nodes").visible;
                let listed = s.sees.contains(&(j as u32)) || s.clear_only.contains(&(j as u32));
                assert_eq!(free, listed, "D{} – D{}", n + 1, j + 1);
            }
        }
        assert!(l.sight(k).is_none());
    }

    #[test]
    fn above_the_limit_no_graph_or_trace_but_the_same_answers() {
        let scene = Scene::from_json(FIGURE9).expect("figure 9");
        let mut small = Lesson::of(&scene, None, 3);
        let full = Lesson::of(&scene, None, LESSON_MAX_NODES);
        let v = small.view();
        assert!(v.visible.is_none() && v.trace.is_none());
        assert!(v.note.as_deref().unwrap_or("").contains("up to 1500 nodes"));
        assert_eq!(v.length, full.view().length);
        assert_eq!(v.nodes, full.view().nodes);
        let (e, f) = (
            small.explain(0, 4).expect("D1–D5"),
            full.explain(0, 4).expect("D1–D5"),
        );
        assert_eq!((e.exact, e.paper, e.visible), (f.exact, f.paper, f.visible));
        assert!(!e.in_graph);
        let s = small.sight(0).expect("D1");
        assert!(!s.in_graph && s.clear_only.is_empty());
        for j in 1..v.nodes.len() {
            let free = full.explain(0, j).expect("nodes").visible;
            assert_eq!(s.sees.contains(&(j as u32)), free, "D1 – D{}", j + 1);
        }
    }
}
