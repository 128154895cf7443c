//! Stage 8, reference builds: the paper's detection-point test (formula 15) and the naive
//! O(n³) exact build that the tests compare against.

use super::index::ObstacleIndex;
use super::{network_nodes, push_edge, VisibilityGraph};
use crate::geom::{Point, Polygon, Ring};

/// The paper's build: every pair, by its detection points; each pair counts one work
/// unit and one per detection point, and past `cap` in all the graph is `truncated`.
pub(super) fn build_paper(g: &mut VisibilityGraph, index: &mut ObstacleIndex, cap: u64) {
    let k = g.nodes.len();
    for u in 0..k {
        if g.blocked[u] {
            continue;
        }
        if index.work > cap {
            g.truncated = true;
            return;
        }
        for v in u + 1..k {
            if g.blocked[v] {
                continue;
            }
            // (The points are x steps between the ends: about |Δx| of them.)
            index.work += 1 + (g.nodes[v].x - g.nodes[u].x).abs() as u64;
            g.candidates += 1;
            if index.paper_detection(g.nodes[u], g.nodes[v]).is_none() {
                push_edge(g, u, v);
            } else {
                g.forbidden += 1;
            }
        }
    }
}

/// The naive exact build for comparison: every pair against every edge of every
/// obstacle, O(n³). Benchmarks only; same edges as the full (unpruned) visibility graph.
/// Reached through [`build_visibility`] with [`ExactBuild::Naive`].
pub(super) fn build_visibility_naive(
    start: Point,
    goal: Point,
    inflated: &[Ring],
    holes: &super::Holes,
) -> VisibilityGraph {
    // The polygons again (each exterior with its holes), tested whole.
    let first_hole = inflated.len() - holes.of.len();
    let mut polygons: Vec<Polygon> = (inflated[..first_hole].iter())
        .map(|r| Polygon::from(r.clone()))
        .collect();
    for (h, &pi) in inflated[first_hole..].iter().zip(&holes.of) {
        polygons[pi as usize].interiors.push(h.clone());
    }
    let (nodes, owner) = network_nodes(start, goal, inflated);
    let k = nodes.len();
    let mut g = VisibilityGraph {
        nodes,
        node_polygon: owner,
        blocked: vec![false; k],
        ..Default::default()
    };
    for u in 0..k {
        for v in u + 1..k {
            g.candidates += 1;
            let (a, b) = (g.nodes[u], g.nodes[v]);
            if polygons.iter().any(|p| p.segment_enters(a, b)) {
                g.forbidden += 1;
            } else {
                push_edge(&mut g, u, v);
            }
        }
    }
    g
}
