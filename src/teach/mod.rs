//! What the app's "Learn" panel shows, computed here so that the page only draws and
//! narrates: why a segment is forbidden (the obstacle, where the segment enters and
//! leaves its interior, the half-planes of formula 15 it crosses), the paper's detection
//! points on it, each node's polygon, the label table and the search trace as JSON.
//!
//! Coordinates are in the scene's frame (the pixel-area frame, y down, unless the scene
//! says y up); node indices are 0-based (D1 = 0) except in [`Teaching::labels_json`], which
//! numbers nodes like the paper.
//!
//! These are the [`Teaching`] methods of a [`Plan`]: the planner (`crate::plan`) plans and
//! keeps each stage's result; what the teaching layers and the Learn panel ask of a plan
//! is here, behind `use turnpath::teach::Teaching`.

pub mod compare;
mod corners;
pub mod lesson;

use serde::Serialize;

use crate::geom::{Point, Ring};
use crate::plan::Plan;
use crate::scene::VisibilityMethod;
use crate::stages::visibility::{
    chord, detection_points, explain_exact, half_plane, neighbours, network_nodes, ExactReason,
    ObstacleIndex,
};

/// Most detection points [`Teaching::explain_segment`] lists for drawing (the test itself
/// samples up to [`MAX_DETECTION_POINTS`](crate::stages::visibility::MAX_DETECTION_POINTS)).
pub const MAX_LISTED_DETECTION_POINTS: usize = 2000;

/// The largest map whose plans on the wasm `Engine` record the search trace, in
/// nodes (its obstacles' corners plus the start and goal; the npm package's step-through).
/// The app's Learn panel asks its planning worker for a [`lesson::Lesson`] instead, up to
/// [`lesson::LESSON_MAX_NODES`].
pub const TEACH_MAX_NODES: usize = 500;

/// Where a forbidden segment crosses an obstacle's boundary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Crossing {
    /// The crossing point.
    pub point: [f64; 2],
    /// The edge crossed (edge j runs from vertex j to vertex j + 1 of the banded
    /// obstacle); `None` when the crossing is at the segment's own end node, a corner of
    /// the obstacle.
    pub edge: Option<usize>,
    /// The edge's end nodes (0-based node indices).
    pub edge_nodes: Option<[u32; 2]>,
    /// The edge's half-plane aᵀD ≤ b (formula 15): `normal` a is the unit outward normal,
    /// `offset` b. Only for convex obstacles, where the obstacle is the intersection of
    /// its edges' half-planes.
    pub normal: Option<[f64; 2]>,
    /// The half-plane's offset b.
    pub offset: Option<f64>,
}

/// Why the exact test forbids a segment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExactWhy {
    /// The banded obstacle the segment runs through first (index into `inflated`).
    pub obstacle: usize,
    /// Its name in the scene's numbering, e.g. "obstacle 2 (merged with 3)".
    pub name: String,
    /// Whether several scene obstacles were merged into it.
    pub merged: bool,
    /// Whether it is convex (the scene's `convexify`).
    pub convex: bool,
    /// Its vertex count (the number of half-planes when convex).
    pub vertices: usize,
    /// Where the segment enters the interior, and where it leaves it again.
    pub entry: Crossing,
    /// Where it leaves the interior again.
    pub exit: Crossing,
    /// A point of the segment strictly inside the obstacle (between entry and exit).
    pub inside: [f64; 2],
}

/// The paper's detection-point test on a segment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PaperWhy {
    /// Whether a detection point falls strictly inside an obstacle.
    pub forbidden: bool,
    /// The first such point, and its obstacle.
    pub detection_point: Option<[f64; 2]>,
    /// Its obstacle (index into `inflated`).
    pub obstacle: Option<usize>,
    /// The detection points the test looks at (x stepped by 1 from the end with the
    /// smaller x), up to and including the one inside; at most
    /// [`MAX_LISTED_DETECTION_POINTS`].
    pub samples: Vec<[f64; 2]>,
    /// The segment spans less than one x step: the paper never samples it.
    pub unsampled: bool,
}

/// Why segment a–b is or is not forbidden, by both tests.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SegmentExplanation {
    /// First end node (0-based).
    pub a: usize,
    /// Second end node (0-based).
    pub b: usize,
    /// The segment's length (pixels).
    pub length: f64,
    /// The answer of the scene's own test (an end inside an obstacle forbids it too).
    pub visible: bool,
    /// Whether the segment is an edge of the graph the search used.
    pub in_graph: bool,
    /// An end node strictly inside a banded obstacle (connects to nothing).
    pub blocked_end: Option<usize>,
    /// The exact test's reason, when it forbids the segment.
    pub exact: Option<ExactWhy>,
    /// The paper's test on the segment.
    pub paper: PaperWhy,
}

fn xy(p: Point) -> [f64; 2] {
    [p.x, p.y]
}

/// What the teaching layers and the Learn panel ask of a [`Plan`] (node indices are
/// 0-based unless a method says otherwise).
pub trait Teaching {
    /// Why the exact test forbids segment a–b (node indices), or `None` if it does not:
    /// the obstacle and the edge where the segment first enters it.
    fn explain_exact(&self, a: usize, b: usize) -> Option<ExactReason>;
    /// The paper's test on segment a–b: the first detection point inside an obstacle and
    /// that obstacle, or `None` when the paper connects them.
    fn explain_paper(&self, a: usize, b: usize) -> Option<(Point, usize)>;
    /// Node pairs (a < b) on which the paper's test and the exact one disagree, for
    /// scenes of at most `max_nodes` nodes (empty above: it is O(n²) tests).
    fn disagreements(&self, max_nodes: usize) -> Vec<[u32; 2]>;
    /// Every node pair (a < b) the scene's test forbids, for scenes of at most
    /// `max_nodes` nodes (for drawing; O(n²) tests).
    fn forbidden_pairs(&self, max_nodes: usize) -> Vec<[u32; 2]>;
    /// Nodes visible from `node` in the graph the search used.
    fn visible_from(&self, node: u32) -> Vec<u32>;
    /// For each node D1 … Dk, its banded obstacle and vertex index (`None` for the start
    /// and the goal): the numbering the visibility stage gives the nodes.
    fn node_owners(&self) -> Vec<Option<(u32, u32)>>;
    /// Why the exact test forbids segment a–b (node indices), or `None` if it does not:
    /// the obstacle it runs through first, its entry and exit, and a point inside.
    fn explain_exact_why(&self, a: usize, b: usize) -> Option<ExactWhy>;
    /// The paper's test on segment a–b with the detection points it looks at.
    fn explain_paper_why(&self, a: usize, b: usize) -> PaperWhy;
    /// Both tests on segment a–b (0-based node indices), or `None` for a bad index.
    fn explain_segment(&self, a: usize, b: usize) -> Option<SegmentExplanation>;
    /// [`Teaching::explain_segment`] as JSON (`null` for a bad node index).
    fn explain_segment_json(&self, a: usize, b: usize) -> String;
    /// The label table as JSON, 1-based like the paper's D1 … Dk:
    /// `[{"node":1,"source":null|i,"cost":c|null,"mode":"start"|"forward"|"reverse"|"dijkstra"|"none"},…]`
    /// (`"none"` and a `null` cost for a node never reached).
    fn labels_json(&self) -> String;
    /// The search's step trace as JSON: the [`TraceEvent`](crate::stages::path::TraceEvent)s,
    /// 0-based, each with its kind in `"event"`. Empty when planned without a trace.
    fn search_trace_json(&self) -> String;
}

/// The node index of vertex `j` of banded obstacle `pi`.
fn node_of(p: &Plan, pi: usize, j: usize) -> u32 {
    (1 + p.inflated[..pi].iter().map(Vec::len).sum::<usize>() + j) as u32
}

fn crossing(p: &Plan, pi: usize, poly: &Ring, point: Point, edge: Option<usize>) -> Crossing {
    let n = poly.len();
    let hp = edge.filter(|_| p.convex).and_then(|j| half_plane(poly, j));
    Crossing {
        point: xy(point),
        edge,
        edge_nodes: edge.map(|j| [node_of(p, pi, j), node_of(p, pi, (j + 1) % n)]),
        normal: hp.map(|h| h.0),
        offset: hp.map(|h| h.1),
    }
}

/// All node pairs (a < b) of `p` for which `keep` holds, or none above `max_nodes` nodes.
fn pairs_where(
    p: &Plan,
    max_nodes: usize,
    mut keep: impl FnMut(&mut ObstacleIndex, usize, usize) -> bool,
) -> Vec<[u32; 2]> {
    let k = p.nodes.len();
    if k > max_nodes {
        return Vec::new();
    }
    let mut index = ObstacleIndex::with_holes(&p.inflated, &p.inflated_holes, p.convex);
    let mut out = Vec::new();
    for a in 0..k {
        for b in a + 1..k {
            if keep(&mut index, a, b) {
                out.push([a as u32, b as u32]);
            }
        }
    }
    out
}

impl Teaching for Plan {
    fn explain_exact(&self, a: usize, b: usize) -> Option<ExactReason> {
        let (pa, pb) = (*self.nodes.get(a)?, *self.nodes.get(b)?);
        explain_exact(pa, pb, &self.inflated, &self.inflated_holes, self.convex)
    }

    fn explain_paper(&self, a: usize, b: usize) -> Option<(Point, usize)> {
        let (pa, pb) = (*self.nodes.get(a)?, *self.nodes.get(b)?);
        ObstacleIndex::with_holes(&self.inflated, &self.inflated_holes, self.convex)
            .paper_detection(pa, pb)
    }

    fn disagreements(&self, max_nodes: usize) -> Vec<[u32; 2]> {
        pairs_where(self, max_nodes, |index, a, b| {
            let (pa, pb) = (self.nodes[a], self.nodes[b]);
            index.segment_blocked(pa, pb, [u32::MAX; 2]) != index.paper_detection(pa, pb).is_some()
        })
    }

    fn forbidden_pairs(&self, max_nodes: usize) -> Vec<[u32; 2]> {
        pairs_where(self, max_nodes, |index, a, b| {
            let (pa, pb) = (self.nodes[a], self.nodes[b]);
            self.blocked[a]
                || self.blocked[b]
                || match self.visibility {
                    VisibilityMethod::Exact => index.segment_blocked(pa, pb, [u32::MAX; 2]),
                    VisibilityMethod::Paper => index.paper_detection(pa, pb).is_some(),
                }
        })
    }

    fn visible_from(&self, node: u32) -> Vec<u32> {
        neighbours(&self.visible, node)
    }

    fn node_owners(&self) -> Vec<Option<(u32, u32)>> {
        match (self.nodes.first(), self.nodes.last()) {
            (Some(&s), Some(&g)) => network_nodes(s, g, &self.inflated).1,
            _ => Vec::new(),
        }
    }

    fn explain_exact_why(&self, a: usize, b: usize) -> Option<ExactWhy> {
        let r = self.explain_exact(a, b)?;
        let (u, v) = (self.nodes[a], self.nodes[b]);
        let poly = &self.inflated[r.obstacle];
        let (entry, exit, inside) = match chord(u, v, poly) {
            Some((t_in, t_out, e_in, e_out)) => {
                let at = |t: f64| u + (v - u) * t;
                (
                    crossing(self, r.obstacle, poly, at(t_in), e_in),
                    crossing(self, r.obstacle, poly, at(t_out), e_out),
                    at((t_in + t_out) / 2.0),
                )
            }
            // Too thin a sliver for floating point to find: the exact test's entry point.
            None => {
                let c = crossing(self, r.obstacle, poly, r.point, r.edge);
                (c.clone(), c, r.point)
            }
        };
        Some(ExactWhy {
            obstacle: r.obstacle,
            name: self.obstacle_name(r.obstacle),
            merged: self.obstacle_sources.get(r.obstacle).map_or(0, Vec::len) > 1,
            convex: self.convex,
            vertices: poly.len(),
            entry,
            exit,
            inside: xy(inside),
        })
    }

    fn explain_paper_why(&self, a: usize, b: usize) -> PaperWhy {
        let (u, v) = (self.nodes[a], self.nodes[b]);
        let hit = self.explain_paper(a, b);
        let mut samples = Vec::new();
        for d in detection_points(u, v, MAX_LISTED_DETECTION_POINTS) {
            samples.push(xy(d));
            if hit.is_some_and(|(h, _)| h == d) {
                break;
            }
        }
        PaperWhy {
            forbidden: hit.is_some(),
            detection_point: hit.map(|h| xy(h.0)),
            obstacle: hit.map(|h| h.1),
            samples,
            unsampled: (u.x - v.x).abs() <= 1.0,
        }
    }

    fn explain_segment(&self, a: usize, b: usize) -> Option<SegmentExplanation> {
        let (pa, pb) = (*self.nodes.get(a)?, *self.nodes.get(b)?);
        let exact = self.explain_exact_why(a, b);
        let paper = self.explain_paper_why(a, b);
        let blocked_end = [a, b]
            .into_iter()
            .find(|&n| self.blocked.get(n) == Some(&true));
        let visible = blocked_end.is_none()
            && match self.visibility {
                VisibilityMethod::Exact => exact.is_none(),
                VisibilityMethod::Paper => !paper.forbidden,
            };
        let key = [a.min(b) as u32, a.max(b) as u32];
        Some(SegmentExplanation {
            a,
            b,
            length: (pb - pa).norm(),
            visible,
            in_graph: self.visible.contains(&key),
            blocked_end,
            exact,
            paper,
        })
    }

    fn explain_segment_json(&self, a: usize, b: usize) -> String {
        serde_json::to_string(&self.explain_segment(a, b)).unwrap_or_else(|_| "null".into())
    }

    fn labels_json(&self) -> String {
        #[derive(Serialize)]
        struct Row {
            node: usize,
            source: Option<u32>,
            cost: f64,
            mode: &'static str,
        }
        let rows: Vec<Row> = self
            .labels
            .iter()
            .enumerate()
            .map(|(i, l)| Row {
                node: i + 1,
                source: l.source.map(|s| s + 1),
                cost: l.cost,
                mode: if l.cost.is_finite() {
                    l.mode.name()
                } else {
                    "none"
                },
            })
            .collect();
        serde_json::to_string(&rows).unwrap_or_else(|_| "[]".into())
    }

    fn search_trace_json(&self) -> String {
        serde_json::to_string(&self.trace).unwrap_or_else(|_| "[]".into())
    }
}

#[cfg(test)]
mod tests {
    use super::Teaching;
    use crate::geom::{point_strictly_inside_nonzero, pt};
    use crate::scene::Scene;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    const FIGURE9: &str = r#"{"start":[0,0],"goal":[25,25],"obstacles":[[[5,5],[3,9],[5,13],[10,13],[12,9],[10,5]],[[14,15],[13,16],[17,23],[19,23],[23,16],[22,15]]],"search":"modified"}"#;

    #[test]
    fn d1_d5_enters_and_leaves_o1() {
        let p = crate::plan::plan(&Scene::from_json(FIGURE9).unwrap());
        let e = p.explain_segment(0, 4).unwrap();
        assert!(!e.visible && !e.in_graph);
        let x = e.exact.unwrap();
        assert_eq!(x.obstacle, 0);
        assert_eq!(x.vertices, 6);
        // D1 (0,0) → D5 (10,13) enters across edge D2–D3 and ends at D5, O1's corner.
        assert_eq!(x.entry.edge, Some(0));
        assert_eq!(x.entry.edge_nodes, Some([1, 2]));
        assert!((x.entry.point[0] - 4.5454545).abs() < 1e-6, "{:?}", x.entry);
        assert_eq!(x.exit.edge, None);
        assert_eq!(x.exit.point, [10.0, 13.0]);
        // The entry half-plane: D2 (5,5), D3 (3,9) → outward normal points away from O1.
        let [ax, ay] = x.entry.normal.unwrap();
        let b = x.entry.offset.unwrap();
        assert!(ax * 7.5 + ay * 9.0 < b, "O1's centre is inside");
        assert!(ax * x.inside[0] + ay * x.inside[1] < b);
        assert!(point_strictly_inside_nonzero(
            pt(x.inside[0], x.inside[1]),
            &p.inflated[0]
        ));
        // The paper's detection points hit O1 at x = 5.
        assert!(e.paper.forbidden);
        assert_eq!(e.paper.detection_point, Some([5.0, 6.5]));
        assert_eq!(e.paper.samples.last(), Some(&[5.0, 6.5]));
        assert_eq!(e.paper.samples.len(), 5);
    }

    #[test]
    fn concave_obstacle_exit_is_where_the_segment_leaves() {
        // A U open to the right; the segment crosses its left wall only.
        let s = Scene::from_json(r#"{"start":[-5,5],"goal":[5,5],"convexify":false,"obstacles":[[[0,0],[10,0],[10,2],[2,2],[2,8],[10,8],[10,10],[0,10]]]}"#).unwrap();
        let p = crate::plan::plan(&s);
        let x = p.explain_exact_why(0, p.nodes.len() - 1).unwrap();
        assert_eq!(x.entry.point, [0.0, 5.0]);
        assert_eq!(x.exit.point, [2.0, 5.0]);
        assert!(
            x.entry.normal.is_none(),
            "no half-planes for a concave obstacle"
        );
        assert_eq!(x.inside, [1.0, 5.0]);
    }

    #[test]
    fn node_owners_follow_the_node_numbering() {
        let p = crate::plan::plan(&Scene::from_json(FIGURE9).unwrap());
        let o = p.node_owners();
        assert_eq!(o.len(), 14);
        assert_eq!((o[0], o[13]), (None, None));
        assert_eq!(o[1], Some((0, 0)));
        assert_eq!(o[12], Some((1, 5)));
    }
}
