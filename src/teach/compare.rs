//! "Paper vs exact": one map planned with both segment tests, as the Learn panel's
//! comparison shows it. Computed where the map is planned (the app's planning worker), so
//! the page only draws it: both paths (node sequences and lengths), the segments where the
//! tests disagree, and the paper's first step that the exact test forbids, with the
//! obstacle it crosses.

use serde::Serialize;

use super::Teaching;
use crate::plan::{plan_with, GraphMode, Plan, PlanOptions};
use crate::scene::{Scene, VisibilityMethod};

/// The largest map whose paper plan the comparison makes, in nodes: the paper's test
/// builds the whole graph (every node pair sampled pixel by pixel, so its work grows as
/// the square of the nodes): both plans of a 512-cell map of 1,026 nodes took 3.3 s in the
/// wasm worker on a loaded 2-core machine, and the worker plans no edit meanwhile. Above
/// this the comparison gives the exact plan alone and says why.
pub const PAPER_MAX_NODES: usize = 1500;

/// The largest map whose disagreements are listed, in nodes (both tests on every pair).
pub const DISAGREEMENT_MAX_NODES: usize = 300;

/// One test's plan as the comparison shows it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TestPlan {
    /// Whether the goal was reached.
    pub reachable: bool,
    /// The path's length in pixels (`None` without a path).
    pub length: Option<f64>,
    /// The path as node indices D1 … Dk (0-based).
    pub path: Vec<u32>,
    /// Why there is no path, in words.
    pub reason: Option<String>,
}

/// A segment the two tests disagree on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Disagreement {
    /// First end node (0-based).
    pub a: u32,
    /// Second end node (0-based).
    pub b: u32,
    /// The paper's test lets it through although it crosses an obstacle (else the paper
    /// forbids a free segment).
    pub paper_allows: bool,
}

/// The paper path's first step that the exact test forbids.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cut {
    /// The step's first node (0-based).
    pub a: u32,
    /// Its second node.
    pub b: u32,
    /// The banded obstacle it runs through (index into the plan's `inflated`).
    pub obstacle: usize,
    /// A point of the step inside that obstacle (where the page tags it).
    pub inside: [f64; 2],
}

/// The comparison of the exact and the paper's segment tests on one map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// The nodes D1 … Dk both plans share (the tests differ in edges, not nodes).
    pub nodes: Vec<[f64; 2]>,
    /// The plan with the exact test.
    pub exact: TestPlan,
    /// The plan with the paper's test (`None` above [`PAPER_MAX_NODES`]).
    pub paper: Option<TestPlan>,
    /// Why the paper's plan was not made, in words.
    pub paper_note: Option<String>,
    /// The segments the tests disagree on (`None` above `max_nodes` nodes).
    pub disagreements: Option<Vec<Disagreement>>,
    /// The paper path's first step the exact test forbids, if any.
    pub cut: Option<Cut>,
}

fn test_plan(p: &Plan) -> TestPlan {
    TestPlan {
        reachable: p.reachable,
        length: (p.reachable && !p.path_nodes.is_empty()).then_some(p.length),
        path: p.path_nodes.clone(),
        reason: p.reason.clone(),
    }
}

fn planned(scene: &Scene, visibility: VisibilityMethod) -> Plan {
    let mut s = scene.clone();
    s.visibility = visibility;
    // The query graph is enough for the exact path (the paper's test builds the whole one).
    let options = PlanOptions {
        graph: GraphMode::Query,
        ..PlanOptions::default()
    };
    plan_with(&s, &options)
}

impl Comparison {
    /// Plan `scene` with both tests; the paper's only up to `paper_max_nodes` nodes (the
    /// app passes [`PAPER_MAX_NODES`]).
    pub fn of(scene: &Scene, paper_max_nodes: usize) -> Comparison {
        let exact = planned(scene, VisibilityMethod::Exact);
        let k = exact.nodes.len();
        let paper = (k <= paper_max_nodes).then(|| planned(scene, VisibilityMethod::Paper));
        let paper_note = paper.is_none().then(|| {
            format!(
                "This map has {k} nodes: too many for the paper's test here (it samples every \
                 pair of nodes; up to {paper_max_nodes} nodes)."
            )
        });
        let disagreements = (k <= DISAGREEMENT_MAX_NODES).then(|| {
            exact
                .disagreements(DISAGREEMENT_MAX_NODES)
                .into_iter()
                .map(|[a, b]| Disagreement {
                    a,
                    b,
                    paper_allows: exact.explain_exact(a as usize, b as usize).is_some(),
                })
                .collect()
        });
        let cut = paper
            .as_ref()
            .filter(|p| p.nodes == exact.nodes)
            .and_then(|p| first_cut(&exact, &p.path_nodes));
        Comparison {
            nodes: exact.nodes.iter().map(|q| [q.x, q.y]).collect(),
            exact: test_plan(&exact),
            paper: paper.as_ref().map(test_plan),
            paper_note,
            disagreements,
            cut,
        }
    }

    /// As JSON (the worker posts it to the page).
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a comparison serialises")
    }
}

/// The first step of `path` (node indices) that the exact plan's test forbids.
fn first_cut(exact: &Plan, path: &[u32]) -> Option<Cut> {
    path.windows(2).find_map(|w| {
        let why = exact.explain_exact_why(w[0] as usize, w[1] as usize)?;
        Some(Cut {
            a: w[0],
            b: w[1],
            obstacle: why.obstacle,
            inside: why.inside,
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's Figure 9 scene, where the paper's test lets its path through an obstacle.
    const FIGURE9: &str = include_str!("../../tests/data/figure9.json");

    #[test]
    fn both_tests_planned_and_their_disagreements_classified() {
        let scene = Scene::from_json(FIGURE9).expect("figure 9");
        let c = Comparison::of(&scene, PAPER_MAX_NODES);
        let exact = crate::plan::plan(&Scene {
            visibility: VisibilityMethod::Exact,
            ..scene.clone()
        });
        assert_eq!(c.exact.length, Some(exact.length));
        assert_eq!(c.exact.path, exact.path_nodes);
        let paper = c.paper.as_ref().expect("a paper plan");
        assert!(paper.reachable);
        let list = c.disagreements.as_ref().expect("a small map's list");
        assert_eq!(list.len(), exact.disagreements(300).len());
        for d in list {
            // paper_allows ⇔ the exact test forbids it (the two tests disagree on it).
            let forbids = exact.explain_exact(d.a as usize, d.b as usize).is_some();
            assert_eq!(d.paper_allows, forbids, "{d:?}");
        }
    }

    /// A vertical start–goal segment through a square: the paper's sampling never looks at
    /// it, so its path goes straight through, and the cut names that square.
    #[test]
    fn the_paper_path_through_an_obstacle_is_the_cut() {
        let scene = Scene::from_json(
            r#"{"width":200,"height":200,"start":[100,10],"goal":[100,190],"margin":0,
                "obstacles":[[[80,80],[120,80],[120,120],[80,120]]]}"#,
        )
        .expect("scene");
        let c = Comparison::of(&scene, PAPER_MAX_NODES);
        let paper = c.paper.as_ref().expect("a paper plan");
        assert_eq!(paper.length, Some(180.0));
        assert_eq!(paper.path, [0, 5]);
        let cut = c.cut.as_ref().expect("the paper's step cuts the square");
        assert_eq!((cut.a, cut.b, cut.obstacle), (0, 5, 0));
        assert!(cut.inside[1] > 80.0 && cut.inside[1] < 120.0, "{cut:?}");
        assert!(c.exact.length.expect("an exact path") > 180.0);
        let d = c.disagreements.as_ref().expect("a small map's list");
        assert!(
            d.iter().any(|d| (d.a, d.b, d.paper_allows) == (0, 5, true)),
            "{d:?}"
        );
    }

    #[test]
    fn above_the_limit_only_the_exact_plan() {
        let scene = Scene::from_json(FIGURE9).expect("figure 9");
        let c = Comparison::of(&scene, 3);
        assert!(c.paper.is_none() && c.cut.is_none());
        assert!(c
            .paper_note
            .as_deref()
            .unwrap_or("")
            .contains("up to 3 nodes"));
        assert!(c.exact.reachable);
    }
}
