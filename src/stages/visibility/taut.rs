//! Stage 8 on demand, the taut rule (beside the paper: a property of shortest paths
//! among polygons, used to skip edges the search never takes): a shortest path bends at a
//! corner only towards the corner's obstacle, so from a corner reached along a line the
//! half-plane on the other side of that line holds no successor.
//! The rule needs the predecessor to be final when a node is expanded, as in A* with a
//! consistent heuristic; tests compare such searches with Dijkstra over the full graph.

use super::angles::{self, merge as merge_intervals};
use super::grid::Targets;
use crate::geom::{orient, Orientation, Point};

/// The taut rule's side at corner `u` reached from `from`: a shortest path bends at a
/// corner only towards its obstacle, so it leaves `u` on the side of the line
/// `from → u` where u's polygon neighbours `prev`, `next` lie (the line supports the
/// polygon there, so they do not lie on both sides). `None` when both lie on the line.
/// A search that expands a node once, with its final predecessor (A*), may then skip
/// every successor on the other side: each shortest path is taut at every corner.
pub(super) fn taut_side(from: Point, u: Point, prev: Point, next: Point) -> Option<Orientation> {
    match orient(from, u, prev) {
        Orientation::Collinear => match orient(from, u, next) {
            Orientation::Collinear => None,
            o => Some(o),
        },
        o => Some(o),
    }
}

/// Whether `from → u → w` bends on `side` at `u`, or goes straight on (exact).
pub(super) fn taut(from: Point, u: Point, w: Point, side: Orientation) -> bool {
    match orient(from, u, w) {
        Orientation::Collinear => (u - from).dot(&(w - u)) > 0.0,
        o => o == side,
    }
}

/// A pass's taut rule: for a corner (own polygon neighbours `nb`) that a search reached
/// from `from` ([`Targets::From`]), that point and the side successors lie on.
pub(super) fn pass_rule(
    targets: Targets,
    pu: Point,
    nb: Option<(Point, Point)>,
) -> Option<(Point, Orientation)> {
    match (targets, nb) {
        (Targets::From(from), Some((prev, next))) if from != pu => {
            taut_side(from, pu, prev, next).map(|side| (from, side))
        }
        _ => None,
    }
}

/// Add to the directions from `pu` covered in `dirs` (merged) the open half-turn on the
/// other side of the line `from → pu`: no successor lies there.
pub(super) fn cover_other_side(
    dirs: &mut Vec<(f64, f64)>,
    pu: Point,
    (from, side): (Point, Orientation),
) {
    let (e, back) = (angles::pseudo(pu - from), angles::pseudo(from - pu));
    match side {
        Orientation::CounterClockwise => angles::push(dirs, back, e),
        _ => angles::push(dirs, e, back),
    }
    merge_intervals(dirs);
}
