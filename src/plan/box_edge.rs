//! A bounded scene's box is a wall: the one way along its edge that the visibility
//! stage does not close (corners on the edge are blocked there, see
//! [`crate::stages::visibility::corner_off_world`]) is the segment between the two ends
//! themselves, when both stand on one side of the box.

use crate::geom::{Bbox, Point};
use crate::stages::visibility::VisibilityGraph;

/// What the box's wall takes from a plan's graph: the start–goal step (`cut`) and the ends
/// that stand in the wall (`walled`: start, goal).
pub(super) struct BoxRules {
    cut: bool,
    walled: [bool; 2],
}

impl BoxRules {
    /// The rules for `ends` in the free box `world`, with obstacles `walls` (the scene's
    /// rings without a band, the banded polygons with one).
    pub(super) fn new(world: Option<Bbox>, ends: [Point; 2], walls: &[&[Point]]) -> BoxRules {
        BoxRules {
            cut: ends_pass_the_box(world, ends, walls),
            walled: ends.map(|e| on_box_wall(world, e, walls)),
        }
    }

    /// Whether the rules take anything (an end in the wall, or the step between the ends).
    pub(super) fn any(&self) -> bool {
        self.cut || self.walled.contains(&true)
    }

    /// Drop what the rules take from a built graph.
    pub(super) fn apply(&self, g: &mut VisibilityGraph) {
        if self.cut {
            drop_end_to_end(g);
        }
        block_walled_ends(g, self.walled);
    }

    /// The query's filter for the successors `out` of node `u` (of `k`).
    pub(super) fn keep(&self, out: &mut Vec<u32>, u: usize, k: usize) {
        let (cut, walled) = (self.cut, self.walled);
        if (cut && (u == 0 || u == k - 1)) || (walled[0] && u == 0) {
            out.retain(|&v| v as usize != k - 1 - u && !(walled[0] && u == 0));
        }
        if walled[1] {
            out.retain(|&v| v as usize != k - 1);
        }
    }
}

/// Whether the start and the goal lie on one side of the free box `world` with an
/// obstacle touching that side between them: the box is a wall, so the segment between
/// them (along the side) passes where two walls touch. (Every other way along the box's
/// edge runs through an obstacle corner on it, which `block_outside` blocks.)
fn ends_pass_the_box(world: Option<Bbox>, [s, g]: [Point; 2], walls: &[&[Point]]) -> bool {
    let Some(w) = world else {
        return false;
    };
    let on_one_side = (s.x == g.x && (s.x == w.min_x || s.x == w.max_x))
        || (s.y == g.y && (s.y == w.min_y || s.y == w.max_y));
    if !on_one_side || s == g {
        return false;
    }
    let inner = |p: Point| p != s && p != g && crate::geom::on_segment(p, s, g);
    walls.iter().any(|poly| {
        let n = poly.len();
        (0..n).any(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            crate::geom::segments_cross_properly(a, b, s, g)
                || inner(a)
                || inner(b)
                || (crate::geom::on_segment(s, a, b) && crate::geom::on_segment(g, a, b))
        })
    })
}

/// Drop the start–goal edge of `g` (see [`ends_pass_the_box`]).
fn drop_end_to_end(g: &mut VisibilityGraph) {
    let last = g.nodes.len().saturating_sub(1) as u32;
    let (edges, lengths): (Vec<[u32; 2]>, Vec<f64>) = g
        .edges
        .iter()
        .zip(&g.lengths)
        .filter(|(&e, _)| e != [0, last])
        .map(|(&e, &l)| (e, l))
        .unzip();
    (g.edges, g.lengths) = (edges, lengths);
}

/// Whether an end at `p`, on the edge of the free box `world`, has no free direction into
/// the box: obstacles cover every one (an obstacle's edge along the box's side, or its
/// corner filling the box's corner). There the obstacles and the box's wall meet all round,
/// which is inside the blocked region (as an edge two obstacles share is).
fn on_box_wall(world: Option<Bbox>, p: Point, walls: &[&[Point]]) -> bool {
    use std::f64::consts::{FRAC_PI_2, PI, TAU};
    let Some(w) = world else {
        return false;
    };
    let (left, right) = (p.x == w.min_x, p.x == w.max_x);
    let (top, bottom) = (p.y == w.min_y, p.y == w.max_y);
    if !(left || right || top || bottom) || !w.contains(p) {
        return false;
    }
    // The box's directions from p, as an angle range [from, from + span] (maths angles).
    let (from, span) = match (left, right, top, bottom) {
        (true, _, true, _) => (0.0, FRAC_PI_2),
        (_, true, true, _) => (FRAC_PI_2, FRAC_PI_2),
        (_, true, _, true) => (PI, FRAC_PI_2),
        (true, _, _, true) => (1.5 * PI, FRAC_PI_2),
        (true, ..) => (1.5 * PI, PI),
        (_, true, ..) => (FRAC_PI_2, PI),
        (_, _, true, _) => (0.0, PI),
        _ => (PI, PI),
    };
    // The obstacles' edges leaving p split that range into sectors: each is tested a hair
    // from p along its middle.
    let mut cuts = vec![0.0, span];
    for poly in walls {
        let n = poly.len();
        for i in 0..n {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            if crate::geom::on_segment(p, a, b) {
                for q in [a, b].into_iter().filter(|&q| q != p) {
                    let t = ((q.y - p.y).atan2(q.x - p.x) - from).rem_euclid(TAU);
                    if t < span {
                        cuts.push(t);
                    }
                }
            }
        }
    }
    if cuts.len() == 2 && !walls.iter().any(|poly| crate::geom::on_boundary(p, poly)) {
        return false;
    }
    crate::geom::sort_by_f64_key(&mut cuts, |&t| t);
    let h = 1e-9 * p.x.abs().max(p.y.abs()).max(1.0);
    cuts.windows(2).filter(|c| c[1] > c[0]).all(|c| {
        let t = from + (c[0] + c[1]) / 2.0;
        let q = Point::new(p.x + h * t.cos(), p.y + h * t.sin());
        walls
            .iter()
            .any(|poly| crate::geom::winding_number(q, poly) != 0)
    })
}

/// Block the ends of `g` that [`on_box_wall`] finds in the wall (`walled`: start, goal)
/// and drop their edges.
fn block_walled_ends(g: &mut VisibilityGraph, walled: [bool; 2]) {
    let k = g.nodes.len();
    if k == 0 || walled == [false, false] {
        return;
    }
    let gone = |v: u32| (v == 0 && walled[0]) || (v as usize == k - 1 && walled[1]);
    g.blocked[0] |= walled[0];
    g.blocked[k - 1] |= walled[1];
    let (edges, lengths): (Vec<[u32; 2]>, Vec<f64>) = g
        .edges
        .iter()
        .zip(&g.lengths)
        .filter(|(&[a, b], _)| !gone(a) && !gone(b))
        .map(|(&e, &l)| (e, l))
        .unzip();
    (g.edges, g.lengths) = (edges, lengths);
}
