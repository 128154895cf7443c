//! A known concave corner's list after an obstacle edit ([`LazyGraph::edit_obstacles`]),
//! asking again only about the nodes the edit touches: the fresh ones, and those whose
//! segment from the corner meets a changed polygon's box. Those are found through a grid
//! of the nodes, walking only the cells of each box's shadow seen from the corner (the
//! box and what lies behind it), not every node: testing every node's segment against
//! the boxes, for every known corner, was most of an edit frame on a 512-cell map.
//!
//! [`LazyGraph::edit_obstacles`]: super::LazyGraph::edit_obstacles

use crate::geom::grid::{Buckets, Grid};
use crate::geom::{segments_cross_properly, Bbox, Point, Vector};
use crate::stages::visibility::concave::{general_visible, PassFrom};
use crate::stages::visibility::index::ObstacleIndex;
use crate::stages::visibility::VisibilityGraph;

/// The nodes bucketed by grid cell (about two a cell).
struct NodeGrid {
    cells: Buckets,
    /// The nodes' box.
    bounds: Bbox,
}

/// Cells along a side at most (a few thousand: the grid stays small on any map).
const MAX_CELLS_PER_SIDE: usize = 2048;

impl NodeGrid {
    fn new(nodes: &[Point]) -> NodeGrid {
        let bounds = Bbox::of(nodes);
        let grid = Grid::over(&bounds, nodes.len() as f64 / 2.0, MAX_CELLS_PER_SIDE);
        NodeGrid {
            cells: Buckets::of_points(grid, nodes),
            bounds,
        }
    }

    /// Call `f` for every node in a cell that may hold a node v whose segment from `pu`
    /// meets `b` (a superset: the caller tests each exactly); `false`, calling nothing,
    /// when `pu` is within a cell of the box (its shadow is most of the map: look at every
    /// node instead).
    ///
    /// Such a v is u + t (q − u) for a point q of the box and t ≥ 1, and t ≤ s = (the
    /// farthest node from u) / (u's distance to the box) + 2; so it lies in the convex
    /// region swept by the box under the homotheties of ratio 1 to s about u. That
    /// region's boundary lies on the box's edges, their images at ratio s and the
    /// corners' segments between, so its extent in a row of cells is theirs: each row is
    /// walked over the cells of that extent (widened by a millionth of a cell, far over
    /// the floats' error).
    fn shadow(&self, pu: Point, b: &Bbox, mut f: impl FnMut(u32)) -> bool {
        let g = self.cells.grid();
        let d = b.distance_to(pu);
        if d.is_nan() || d <= g.cell {
            return false;
        }
        let far = Bbox::of(&[
            pu,
            Point::new(self.bounds.min_x, self.bounds.min_y),
            Point::new(self.bounds.max_x, self.bounds.max_y),
        ]);
        let s = (far.max_x - far.min_x).hypot(far.max_y - far.min_y) / d + 2.0;
        let near = [
            Point::new(b.min_x, b.min_y),
            Point::new(b.max_x, b.min_y),
            Point::new(b.max_x, b.max_y),
            Point::new(b.min_x, b.max_y),
        ];
        let far = near.map(|c| pu + (c - pu) * s);
        let mut sides = [(near[0], near[0]); 12];
        for i in 0..4 {
            let j = (i + 1) % 4;
            sides[3 * i] = (near[i], near[j]);
            sides[3 * i + 1] = (far[i], far[j]);
            sides[3 * i + 2] = (near[i], far[i]);
        }
        let eps = g.cell * 1e-6;
        let all = Bbox::of(&[near, far].concat());
        for r in g.row(all.min_y - eps)..=g.row(all.max_y + eps) {
            // The first and last rows hold the nodes clamped into them.
            let y0 = if r == 0 {
                f64::NEG_INFINITY
            } else {
                g.origin.y + r as f64 * g.cell - eps
            };
            let y1 = if r + 1 == g.ny {
                f64::INFINITY
            } else {
                g.origin.y + (r + 1) as f64 * g.cell + eps
            };
            let Some((x0, x1)) = extent_in_slab(&sides, y0, y1) else {
                continue;
            };
            let (c0, c1) = (g.column(x0 - eps), g.column(x1 + eps));
            let row = r * g.nx;
            self.cells
                .run(row + c0, row + c1)
                .iter()
                .for_each(|&v| f(v));
        }
        true
    }
}

/// The x extent of `sides` (segments) within the slab y0 ≤ y ≤ y1 (float), `None` when
/// none meets it.
fn extent_in_slab(sides: &[(Point, Point)], y0: f64, y1: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &(a, b) in sides {
        if a.y.max(b.y) < y0 || a.y.min(b.y) > y1 {
            continue;
        }
        let (ta, tb) = if a.y == b.y {
            (0.0, 1.0)
        } else {
            let t = |y: f64| ((y - a.y) / (b.y - a.y)).clamp(0.0, 1.0);
            (t(y0), t(y1))
        };
        for t in [ta, tb] {
            let x = a.x + (b.x - a.x) * t;
            lo = lo.min(x);
            hi = hi.max(x);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// Whether one edge outside every changed box (so there before the edit and after it)
/// crosses properly each segment from `pu` to a corner of box `b`. Then it crosses every
/// segment from `pu` that meets the box (the points behind an edge seen from `pu` are a
/// convex set), and a segment crossing an edge properly passes into an obstacle
/// ([`ObstacleIndex::segment_blocked`]'s first step): each such segment is blocked before
/// and after, and the box changes nothing of u's list. The edge is looked for along the
/// segment to the box's centre, which it must cross.
fn hidden_behind_an_edge(index: &ObstacleIndex, pu: Point, b: &Bbox, boxes: &[Bbox]) -> bool {
    let corners = b.corners();
    let centre = Point::new((b.min_x + b.max_x) / 2.0, (b.min_y + b.max_y) / 2.0);
    let polygons = &index.polygons;
    index
        .edge_grid
        .any_edge_along(polygons, (pu, centre), |p, q| {
            let e = Bbox::of(&[p, q]);
            !boxes.iter().any(|x| x.overlaps(&e))
                && (corners.iter()).all(|&c| segments_cross_properly(pu, c, p, q))
        })
}

/// The nodes by one coordinate's bits (−0 as +0: `axis` 0 their y, 1 their x), sorted,
/// so those on one line are a run in node order: a sort, where a hash map per edit hashed
/// every node (SipHash, slow in the wasm) for the few rays an edit looks along. (The node
/// as u64: the pairs share the one (u64, u64) sort of the wasm.)
fn by_bits(nodes: &[Point], axis: usize) -> Vec<(u64, u64)> {
    let mut out: Vec<(u64, u64)> = (nodes.iter().enumerate())
        .map(|(v, p)| {
            (
                (if axis == 0 { p.y } else { p.x } + 0.0).to_bits(),
                v as u64,
            )
        })
        .collect();
    out.sort_unstable();
    out
}

/// The nodes of `line` ([`by_bits`]) whose coordinate has bits `key`, in node order.
fn on_line(line: &[(u64, u64)], key: u64) -> impl Iterator<Item = u32> + '_ {
    let from = line.partition_point(|e| e.0 < key);
    line[from..]
        .iter()
        .take_while(move |e| e.0 == key)
        .map(|e| e.1 as u32)
}

/// What [`Relister::relist`] keeps between the known corners of one edit: the node grid,
/// the fresh nodes, and marks.
pub(super) struct Relister {
    grid: NodeGrid,
    fresh: Vec<u32>,
    /// `mark[v] == stamp`: v is touched for the corner being relisted.
    mark: Vec<u32>,
    stamp: u32,
    touched: Vec<u32>,
    /// The nodes by their y (rows) and by their x (columns) ([`by_bits`]), made when a
    /// relist first looks along a ray.
    lines: [Option<Vec<(u64, u64)>>; 2],
}

/// The ray from a node along which `d` (to another node) lies, as the on-demand pass's
/// nearest-along-axes filter numbers them: 0 = +x, 1 = −x, 2 = +y, 3 = −y; `None` off
/// the axes (or at the node itself).
fn axis_ray(d: Vector) -> Option<usize> {
    match (d.x, d.y) {
        (x, y) if y == 0.0 && x > 0.0 => Some(0),
        (x, y) if y == 0.0 && x < 0.0 => Some(1),
        (x, y) if x == 0.0 && y > 0.0 => Some(2),
        (x, y) if x == 0.0 && y < 0.0 => Some(3),
        _ => None,
    }
}

impl Relister {
    /// For an edit whose new nodes are `nodes`, `fresh` saying which are fresh.
    pub(super) fn new(nodes: &[Point], fresh: &[bool]) -> Relister {
        Relister {
            grid: NodeGrid::new(nodes),
            fresh: (0..fresh.len() as u32)
                .filter(|&v| fresh[v as usize])
                .collect(),
            mark: vec![0; nodes.len()],
            stamp: 0,
            touched: Vec::new(),
            lines: [None, None],
        }
    }

    /// A known corner's list after the edit: `list` (its neighbours before, renumbered)
    /// where nothing changed, its pass's questions asked again towards fresh nodes and
    /// along segments that meet one of `boxes`, and along each axis ray from the corner
    /// with such a node on it. The list comes out in increasing order, as a pass over
    /// every node gives it.
    pub(super) fn relist(
        &mut self,
        g: &VisibilityGraph,
        index: &mut ObstacleIndex,
        (pass, u): (&PassFrom, usize),
        list: &[u32],
        boxes: &[Bbox],
    ) -> Vec<u32> {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.mark.iter_mut().for_each(|m| *m = u32::MAX);
            self.stamp = 1;
        }
        let (stamp, pu) = (self.stamp, g.nodes[u]);
        self.touched.clear();
        let (mark, touched) = (&mut self.mark, &mut self.touched);
        let mut touch = |v: u32| {
            if mark[v as usize] != stamp {
                mark[v as usize] = stamp;
                touched.push(v);
            }
        };
        self.fresh.iter().for_each(|&v| touch(v));
        for b in boxes {
            // A box every segment through which u's pass would not ask about.
            if pass.rules_out_box(b) || hidden_behind_an_edge(index, pu, b, boxes) {
                continue;
            }
            let walked = self.grid.shadow(pu, b, |v| {
                if b.meets_segment(pu, g.nodes[v as usize]) {
                    touch(v);
                }
            });
            if !walked {
                // By the box: every node's segment is tested.
                (0..g.nodes.len() as u32)
                    .filter(|&v| b.meets_segment(pu, g.nodes[v as usize]))
                    .for_each(&mut touch);
            }
        }
        // Without bridges an on-demand pass tests, of its targets straight along each axis
        // from u, only the nearest (`nearest_along_axes`): a ray with a touched node on it
        // is looked along again whole.
        let mut rays = [false; 4];
        if !index.bridged {
            for &v in &self.touched {
                if let Some(r) = axis_ray(g.nodes[v as usize] - pu) {
                    rays[r] = true;
                }
            }
        }
        let on_touched_ray = |v: u32| axis_ray(g.nodes[v as usize] - pu).is_some_and(|r| rays[r]);
        let mut next: Vec<u32> = (list.iter().copied())
            .filter(|&v| self.mark[v as usize] != stamp && !on_touched_ray(v))
            .collect();
        self.touched.sort_unstable();
        for &v in &self.touched {
            if on_touched_ray(v) {
                continue;
            }
            let v = v as usize;
            if pass.candidate(g, index, v) && general_visible(g, index, u, v) {
                next.push(v as u32);
            }
        }
        for (r, _) in rays.iter().enumerate().filter(|(_, &t)| t) {
            let axis = usize::from(r >= 2);
            let line = self.lines[axis].get_or_insert_with(|| by_bits(&g.nodes, axis));
            let key = (if r < 2 { pu.y } else { pu.x } + 0.0).to_bits();
            let (mut best, mut nearest) = (f64::INFINITY, Vec::new());
            for w in on_line(line, key) {
                let d = g.nodes[w as usize] - pu;
                if axis_ray(d) != Some(r) || !pass.candidate(g, index, w as usize) {
                    continue;
                }
                let dist = d.x.abs() + d.y.abs();
                if dist < best {
                    (best, nearest) = (dist, vec![w]);
                } else if dist == best {
                    nearest.push(w);
                }
            }
            for w in nearest {
                if general_visible(g, index, u, w as usize) {
                    next.push(w);
                }
            }
        }
        next.sort_unstable();
        next
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;
    use crate::stages::visibility::edgeless_graph;

    fn square(x: f64, y: f64, w: f64, h: f64) -> Vec<Point> {
        vec![pt(x, y), pt(x + w, y), pt(x + w, y + h), pt(x, y + h)]
    }

    fn bbox(x0: f64, y0: f64, x1: f64, y1: f64) -> Bbox {
        Bbox::of(&[pt(x0, y0), pt(x1, y1)])
    }

    #[test]
    fn a_box_wholly_behind_one_edge_is_hidden_and_one_peeking_past_it_is_not() {
        // A wall 2 wide from y = −20 to 20 between u and the boxes.
        let index = ObstacleIndex::new(&[square(10.0, -20.0, 2.0, 40.0)], false);
        let u = pt(0.0, 0.0);
        let behind = bbox(20.0, -1.0, 22.0, 1.0);
        assert!(hidden_behind_an_edge(&index, u, &behind, &[behind]));
        // Past the wall's end the box is seen (from u, the wall covers |y| < 2 x / 1).
        let peeking = bbox(20.0, 30.0, 22.0, 50.0);
        assert!(!hidden_behind_an_edge(&index, u, &peeking, &[peeking]));
        // The wall's edge inside a changed box is not there both before and after.
        let wall_moved = bbox(9.0, -21.0, 13.0, 21.0);
        assert!(!hidden_behind_an_edge(
            &index,
            u,
            &behind,
            &[behind, wall_moved]
        ));
        // A box touching the segment from u: nothing between.
        let open = bbox(2.0, -1.0, 4.0, 1.0);
        assert!(!hidden_behind_an_edge(&index, u, &open, &[open]));
    }

    #[test]
    fn a_box_off_a_corners_tangents_or_its_taut_side_is_ruled_out() {
        // The square's corner (0, 0) (node 1): neighbours (0, 10) and (10, 0); a small
        // square's corner (10, −22) straight behind the box b below.
        let rings = vec![square(0.0, 0.0, 10.0, 10.0), square(8.0, -24.0, 2.0, 2.0)];
        let index = ObstacleIndex::new(&rings, false);
        let g = edgeless_graph(pt(-20.0, 30.0), pt(40.0, 30.0), &rings, &index);
        assert_eq!(g.nodes[1], pt(0.0, 0.0));
        let v = (g.nodes.iter())
            .position(|&p| p == pt(10.0, -22.0))
            .unwrap();
        let all = PassFrom::new(&g, &index, 1, 0, None).expect("a corner a path turns at");
        // Into the square, and straight away from it: no tangent line through them.
        assert!(all.rules_out_box(&bbox(4.0, 4.0, 6.0, 6.0)));
        assert!(all.rules_out_box(&bbox(-6.0, -6.0, -4.0, -4.0)));
        // Up and to the left: tangent directions; and a box across a tangent line.
        assert!(!all.rules_out_box(&bbox(-6.0, 4.0, -4.0, 6.0)));
        assert!(!all.rules_out_box(&bbox(-1.0, -6.0, 1.0, -4.0)));
        let b = bbox(4.0, -12.0, 6.0, -10.0);
        assert!(b.meets_segment(g.nodes[1], g.nodes[v]));
        assert!(!all.rules_out_box(&b) && all.candidate(&g, &index, v));
        // Reached from up and to the left, a path bends left round the corner: b is on
        // the side the taut rule leaves out, and so is v.
        let from = PassFrom::new(&g, &index, 1, 0, Some(pt(-10.0, 10.0))).expect("a pass");
        assert!(from.rules_out_box(&b) && !from.candidate(&g, &index, v));
        // A box with a corner on the line it came along is not.
        assert!(!from.rules_out_box(&bbox(4.0, -4.0, 6.0, -2.0)));
    }
}
