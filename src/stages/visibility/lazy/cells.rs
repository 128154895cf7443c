//! The corners on a uniform grid, for the concave passes in parts (`partial.rs`): a pass
//! visits the cells in the order of the least |uv| + |v goal| a node in them can have (the
//! search's ellipse round u and the goal, growing), so a part looks only at the corners a
//! path through u could still take within the search's bound, not at every node of the map.
//!
//! The order is a best-first flood over the cells (8 neighbours) from u's own: the cells a
//! convex sublevel set of p ↦ |up| + |p goal| meets are connected and hold u's, so every
//! cell whose bound is within a limit is reached before the flood takes one beyond it. That
//! holds from any connected set of visited cells holding u's, so when the goal moves the
//! frontier is keyed again and the flood goes on ([`CellScan::rekey`]).

use crate::geom::grid::{Buckets, Grid};
use crate::geom::{Bbox, Point, Ring};
use std::sync::Arc;

/// About this many corners a cell (fewer cells to flood; more corners looked at per cell:
/// 4 spent about half of a NewYork query in the flood).
const CORNERS_PER_CELL: f64 = 12.0;

/// The corners (nodes 1 … k − 2) by cell: a [`Buckets`] of points, its [`Grid`] read
/// through (`Deref`: the scan's flood walks the grid's cells).
#[derive(Debug, Clone)]
pub(super) struct NodeGrid {
    cells: Buckets,
    /// The polygons whose corners these are (an obstacle edit renumbers the nodes: a grid
    /// of other polygons is made again).
    of: Arc<Vec<Ring>>,
}

impl std::ops::Deref for NodeGrid {
    type Target = Grid;
    fn deref(&self) -> &Grid {
        self.cells.grid()
    }
}

impl NodeGrid {
    /// The grid of `nodes[1..k - 1]` (the corners of `of`).
    pub(super) fn new(nodes: &[Point], of: &Arc<Vec<Ring>>) -> NodeGrid {
        // (Start and goal are always there: k ≥ 2.)
        let corners = &nodes[1..nodes.len().max(2) - 1];
        let target = (corners.len() as f64 / CORNERS_PER_CELL).clamp(1.0, (1 << 20) as f64);
        let grid = Grid::over(&Bbox::of(corners), target, 2048);
        NodeGrid {
            // Node numbers: the corners are nodes 1 … k − 2.
            cells: Buckets::of_points(grid, corners).numbered_from(1),
            of: Arc::clone(of),
        }
    }

    /// Whether this grid holds the corners of `of`.
    pub(super) fn is_of(&self, of: &Arc<Vec<Ring>>) -> bool {
        Arc::ptr_eq(&self.of, of)
    }

    /// The corners in cell `c`.
    pub(super) fn corners(&self, c: usize) -> &[u32] {
        self.cells.cell(c)
    }

    /// A lower bound of |up| + |p goal| over the points p of cell `c` (the two distances to
    /// its closed box, each at most the true one; edge cells reach to infinity, as their
    /// points off the grid are put in them).
    fn bound(&self, c: usize, pu: Point, goal: Point) -> f64 {
        let (i, j) = (c % self.nx, c / self.nx);
        let x0 = if i == 0 {
            f64::NEG_INFINITY
        } else {
            self.origin.x + i as f64 * self.cell
        };
        let y0 = if j == 0 {
            f64::NEG_INFINITY
        } else {
            self.origin.y + j as f64 * self.cell
        };
        let x1 = if i + 1 == self.nx {
            f64::INFINITY
        } else {
            self.origin.x + (i + 1) as f64 * self.cell
        };
        let y1 = if j + 1 == self.ny {
            f64::INFINITY
        } else {
            self.origin.y + (j + 1) as f64 * self.cell
        };
        let d = |p: Point| {
            let dx = (x0 - p.x).max(p.x - x1).max(0.0);
            let dy = (y0 - p.y).max(p.y - y1).max(0.0);
            // (Not `hypot`: this is most of a pass's flood, and the bound is shrunk below.)
            (dx * dx + dy * dy).sqrt()
        };
        // Shrunk a little: the float box edges and sums round (the keys are compared
        // with guards too).
        (d(pu) + d(goal)) * (1.0 - 1e-12)
    }
}

/// The `f32` at most `x` nearest it: a key or bound held in half the bytes stays a lower
/// bound (a big map's passes in parts hold millions of them; one a little low is only
/// taken a little early).
pub(super) fn f32_below(x: f64) -> f32 {
    let f = x as f32;
    if f64::from(f) > x {
        f.next_down()
    } else {
        f
    }
}

/// Which cells a pass in parts has looked at: a flood from u's cell, its frontier keyed by
/// [`NodeGrid::bound`] for the goal the pass was last asked for.
#[derive(Debug, Clone)]
pub(super) struct CellScan {
    /// Cells reached (scanned, or on the frontier), one bit each.
    reached: Vec<u64>,
    /// The frontier: (bound, rounded down, [`f32_below`]; cell), a binary min-heap.
    frontier: Vec<(f32, u32)>,
}

impl CellScan {
    /// A scan from `pu`'s cell, nothing looked at yet.
    pub(super) fn new(grid: &NodeGrid, pu: Point, goal: Point) -> CellScan {
        let mut s = CellScan {
            reached: vec![0; grid.len().div_ceil(64)],
            frontier: Vec::new(),
        };
        let c = grid.cell_of(pu);
        s.reach(grid, c, pu, goal);
        s
    }

    /// The least bound of the cells not scanned (∞: every cell is).
    pub(super) fn least(&self) -> f64 {
        self.frontier
            .first()
            .map_or(f64::INFINITY, |e| f64::from(e.0))
    }

    /// Key the frontier for a new goal.
    pub(super) fn rekey(&mut self, grid: &NodeGrid, pu: Point, goal: Point) {
        for e in self.frontier.iter_mut() {
            e.0 = f32_below(grid.bound(e.1 as usize, pu, goal));
        }
        // (Sorted is a heap; the one f64-key sort: a closure here was a copy of a sort.)
        crate::geom::sort_by_f64_key(&mut self.frontier, |e| f64::from(e.0));
    }

    /// The next cell to scan if its bound is at most `limit` (its neighbours join the
    /// frontier); `None` when every cell left is beyond.
    pub(super) fn next_within(
        &mut self,
        grid: &NodeGrid,
        pu: Point,
        goal: Point,
        limit: f64,
    ) -> Option<usize> {
        if self.frontier.is_empty() || self.least() > limit {
            return None;
        }
        let c = self.pop() as usize;
        let (i, j) = ((c % grid.nx) as isize, (c / grid.nx) as isize);
        for dj in -1..=1 {
            for di in -1..=1 {
                let (x, y) = (i + di, j + dj);
                if (di, dj) != (0, 0)
                    && x >= 0
                    && y >= 0
                    && (x as usize) < grid.nx
                    && (y as usize) < grid.ny
                {
                    self.reach(grid, y as usize * grid.nx + x as usize, pu, goal);
                }
            }
        }
        Some(c)
    }

    /// Every cell not taken yet (the frontier's, then those never reached), all taken now:
    /// a pass finished whole needs no order.
    pub(super) fn take_rest(&mut self, grid: &NodeGrid) -> Vec<usize> {
        let mut rest: Vec<usize> = self.frontier.drain(..).map(|e| e.1 as usize).collect();
        for c in 0..grid.len() {
            let (w, b) = (c / 64, 1u64 << (c % 64));
            if self.reached[w] & b == 0 {
                self.reached[w] |= b;
                rest.push(c);
            }
        }
        rest
    }

    /// Put cell `c` on the frontier unless it was reached before.
    fn reach(&mut self, grid: &NodeGrid, c: usize, pu: Point, goal: Point) {
        let (w, b) = (c / 64, 1u64 << (c % 64));
        if self.reached[w] & b != 0 {
            return;
        }
        self.reached[w] |= b;
        self.frontier
            .push((f32_below(grid.bound(c, pu, goal)), c as u32));
        let h = &mut self.frontier;
        let mut i = h.len() - 1;
        while i > 0 {
            let up = (i - 1) / 2;
            if h[up].0 <= h[i].0 {
                break;
            }
            h.swap(up, i);
            i = up;
        }
    }

    /// Take the frontier's least cell.
    fn pop(&mut self) -> u32 {
        let h = &mut self.frontier;
        let top = h.swap_remove(0).1;
        let n = h.len();
        let mut i = 0;
        loop {
            let (l, r) = (2 * i + 1, 2 * i + 2);
            let mut m = i;
            if l < n && h[l].0 < h[m].0 {
                m = l;
            }
            if r < n && h[r].0 < h[m].0 {
                m = r;
            }
            if m == i {
                break;
            }
            h.swap(m, i);
            i = m;
        }
        top
    }
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::{CellScan, NodeGrid};
    use crate::geom::{lcg, pt, Point};
    use std::sync::Arc;

    /// Random corners (some clustered, some on one line), a pass's corner u and goals that
    /// move: for limits growing from |u goal|, every corner whose |uv| + |v goal| is within
    /// the limit lies in a cell the scan has taken (against every corner, by brute force),
    /// the cells are taken once each, and the scan's least bound left is at most the key
    /// of every corner in a cell not taken. After the goal moves the frontier is keyed
    /// again and the same holds for the new goal.
    #[test]
    fn the_scan_takes_every_cell_the_ellipse_reaches_and_no_cell_twice() {
        let mut r = lcg(2512);
        for case in 0..300 {
            let n = 1 + r(400) as usize;
            let f = |r: &mut dyn FnMut(u64) -> u64, m: u64| r(m) as f64 / 8.0;
            let mut nodes: Vec<Point> = vec![pt(0.0, 0.0)];
            for i in 0..n {
                nodes.push(match (case + i) % 3 {
                    0 => pt(f(&mut r, 800), f(&mut r, 800)),
                    1 => pt(f(&mut r, 80), f(&mut r, 800)),
                    _ => pt(50.0, f(&mut r, 800)),
                });
            }
            nodes.push(pt(0.0, 0.0));
            let grid = NodeGrid::new(&nodes, &Arc::new(Vec::new()));
            let u = 1 + r(n as u64) as usize;
            let pu = nodes[u];
            let mut taken = vec![false; grid.len()];
            let mut goal = pt(f(&mut r, 1000) - 10.0, f(&mut r, 1000) - 10.0);
            let mut scan = CellScan::new(&grid, pu, goal);
            let cell_of: Vec<usize> = nodes.iter().map(|&p| grid.cell_of(p)).collect();
            for moved in 0..3 {
                if moved > 0 {
                    goal = pt(f(&mut r, 1000) - 10.0, f(&mut r, 1000) - 10.0);
                    scan.rekey(&grid, pu, goal);
                }
                let key = |v: usize| (nodes[v] - pu).norm() + (goal - nodes[v]).norm();
                let mut limit = (goal - pu).norm();
                for _ in 0..6 {
                    while let Some(c) = scan.next_within(&grid, pu, goal, limit) {
                        assert!(!taken[c], "case {case}: cell {c} taken twice");
                        taken[c] = true;
                    }
                    for (v, &c) in cell_of.iter().enumerate().take(n + 1).skip(1) {
                        assert!(grid.corners(c).contains(&(v as u32)), "case {case}");
                        if key(v) <= limit {
                            assert!(taken[c], "case {case}: corner {v} within {limit} not taken");
                        } else if !taken[c] {
                            assert!(scan.least() <= key(v), "case {case}: least past a corner");
                        }
                    }
                    limit += 1.0 + f(&mut r, 400);
                }
            }
        }
    }
}
