//! A known concave corner's list after an obstacle edit ([`LazyGraph::edit_obstacles`]),
//! asking again only about the nodes the edit touches: the fresh ones, and those whose
//! segment from the corner meets a changed polygon's box. Those are found through a grid
//! of the nodes, walking only the cells of each box's shadow seen from the corner (the
//! box and what lies behind it), not every node: testing every node's segment against
//! the boxes, for every known corner, was most of an edit frame on a 512-cell map.
//!
//! [`LazyGraph::edit_obstacles`]: super::LazyGraph::edit_obstacles

use crate::geom::{convex_hull, Bbox, Point};
use crate::stages::visibility::concave::{general_visible, PassFrom};
use crate::stages::visibility::index::ObstacleIndex;
use crate::stages::visibility::VisibilityGraph;

/// The nodes bucketed by grid cell (about two a cell).
struct NodeGrid {
    origin: Point,
    cell: f64,
    nx: usize,
    ny: usize,
    /// Cell c's nodes are `items[start[c]..start[c + 1]]`.
    start: Vec<u32>,
    items: Vec<u32>,
    /// The nodes' box.
    bounds: Bbox,
}

/// Cells along a side at most (a few thousand: the grid stays small on any map).
const MAX_CELLS_PER_SIDE: usize = 2048;

impl NodeGrid {
    fn new(nodes: &[Point]) -> NodeGrid {
        let bounds = Bbox::of(nodes);
        let (w, h) = (bounds.max_x - bounds.min_x, bounds.max_y - bounds.min_y);
        let side = w.max(h);
        let mut cell = (w * h * 2.0 / nodes.len().max(1) as f64).sqrt();
        let least = side / MAX_CELLS_PER_SIDE as f64;
        if !(cell >= least) {
            cell = least;
        }
        if !(cell > 0.0) {
            cell = 1.0;
        }
        let count = |len: f64| ((len / cell) as usize + 1).min(MAX_CELLS_PER_SIDE);
        let (nx, ny) = (count(w), count(h));
        let origin = Point::new(bounds.min_x, bounds.min_y);
        let mut grid = NodeGrid {
            origin,
            cell,
            nx,
            ny,
            start: vec![0; nx * ny + 1],
            items: vec![0; nodes.len()],
            bounds,
        };
        let at: Vec<usize> = nodes.iter().map(|&p| grid.cell_of(p)).collect();
        for &c in &at {
            grid.start[c + 1] += 1;
        }
        for c in 1..grid.start.len() {
            grid.start[c] += grid.start[c - 1];
        }
        let mut fill = grid.start.clone();
        for (v, &c) in at.iter().enumerate() {
            grid.items[fill[c] as usize] = v as u32;
            fill[c] += 1;
        }
        grid
    }

    fn column(&self, x: f64) -> isize {
        ((x - self.origin.x) / self.cell).floor() as isize
    }

    fn row(&self, y: f64) -> isize {
        ((y - self.origin.y) / self.cell).floor() as isize
    }

    fn cell_of(&self, p: Point) -> usize {
        let c = self.column(p.x).clamp(0, self.nx as isize - 1) as usize;
        let r = self.row(p.y).clamp(0, self.ny as isize - 1) as usize;
        r * self.nx + c
    }

    /// Call `f` for every node in a cell that may hold a node v whose segment from `pu`
    /// meets `b` (a superset: the caller tests each exactly); `false`, calling nothing,
    /// when `pu` is within a cell of the box (its shadow is most of the map: look at every
    /// node instead).
    ///
    /// Such a v is u + t (q − u) for a point q of the box and t ≥ 1, and t ≤ s = (the
    /// farthest node from u) / (u's distance to the box) + 1; so it lies in the hull of
    /// the box's corners and their images under the homothety of ratio s about u (a
    /// convex set holding every point between q and its image). The hull is walked row
    /// by row of cells, each row a cell wider on every side than the hull's float extent
    /// in it.
    fn shadow(&self, pu: Point, b: &Bbox, mut f: impl FnMut(u32)) -> bool {
        let d = b.distance_to(pu);
        if !(d > self.cell) {
            return false;
        }
        let far = Bbox::of(&[
            pu,
            Point::new(self.bounds.min_x, self.bounds.min_y),
            Point::new(self.bounds.max_x, self.bounds.max_y),
        ]);
        let s = (far.max_x - far.min_x).hypot(far.max_y - far.min_y) / d + 2.0;
        let corners = [
            Point::new(b.min_x, b.min_y),
            Point::new(b.max_x, b.min_y),
            Point::new(b.max_x, b.max_y),
            Point::new(b.min_x, b.max_y),
        ];
        let mut pts: Vec<Point> = corners.to_vec();
        pts.extend(corners.iter().map(|&c| pu + (c - pu) * s));
        let hull = convex_hull(&pts);
        let hb = Bbox::of(&hull);
        let (r0, r1) = (
            (self.row(hb.min_y) - 1).max(0),
            (self.row(hb.max_y) + 1).min(self.ny as isize - 1),
        );
        for r in r0..=r1 {
            let y0 = self.origin.y + (r - 1) as f64 * self.cell;
            let y1 = self.origin.y + (r + 2) as f64 * self.cell;
            let Some((x0, x1)) = extent_in_slab(&hull, y0, y1) else {
                continue;
            };
            let c0 = (self.column(x0) - 1).max(0);
            let c1 = (self.column(x1) + 1).min(self.nx as isize - 1);
            if c0 > c1 {
                continue;
            }
            let row = r as usize * self.nx;
            let (a, z) = (
                self.start[row + c0 as usize] as usize,
                self.start[row + c1 as usize + 1] as usize,
            );
            self.items[a..z].iter().for_each(|&v| f(v));
        }
        true
    }
}

/// The x extent of convex polygon `p` within the slab y0 ≤ y ≤ y1 (float), `None` when
/// they do not meet: a convex region's extremes in the slab lie on its boundary.
fn extent_in_slab(p: &[Point], y0: f64, y1: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let n = p.len();
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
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

/// What [`Relister::relist`] keeps between the known corners of one edit: the node grid,
/// the fresh nodes, and marks.
pub(super) struct Relister {
    grid: NodeGrid,
    fresh: Vec<u32>,
    /// `mark[v] == stamp`: v is touched for the corner being relisted.
    mark: Vec<u32>,
    stamp: u32,
    touched: Vec<u32>,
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
        }
    }

    /// A known corner's list after the edit: `list` (its neighbours before, renumbered)
    /// where nothing changed, its pass's questions asked again towards fresh nodes and
    /// along segments that meet one of `boxes`; `None` when its whole pass must run again.
    /// The list comes out in increasing order, as a pass over every node gives it.
    pub(super) fn relist(
        &mut self,
        g: &VisibilityGraph,
        index: &mut ObstacleIndex,
        (pass, u): (&PassFrom, usize),
        list: &[u32],
        boxes: &[Bbox],
    ) -> Option<Vec<u32>> {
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
        // The nearest-along-axes filter (no bridges) looks at other nodes: a touched
        // target on an axis through u gets u's whole pass again.
        let on_axis = |v: &u32| {
            let pv = g.nodes[*v as usize];
            pu.x == pv.x || pu.y == pv.y
        };
        if !index.bridged && self.touched.iter().any(on_axis) {
            return None;
        }
        let mut next: Vec<u32> = (list.iter().copied())
            .filter(|&v| self.mark[v as usize] != stamp)
            .collect();
        self.touched.sort_unstable();
        for &v in &self.touched {
            let v = v as usize;
            if pass.candidate(g, index, v) && general_visible(g, index, u, v) {
                next.push(v as u32);
            }
        }
        next.sort_unstable();
        Some(next)
    }
}
