//! Forcing walls into the triangulation: the edges a wall crosses are flipped until none
//! crosses it (Sloan, "A fast algorithm for generating constrained Delaunay
//! triangulations", 1993), then the new edges are flipped back towards Delaunay, the
//! walls kept.

use super::{Mesh, NONE};
use crate::geom::{orient, Orientation};
use std::collections::VecDeque;

/// How a wall leaves its first vertex: along edge `i` of triangle `t` (between the vertex
/// and `v`, a point on the wall), or through edge `i` of `t`, the edge opposite the
/// vertex, crossed strictly inside.
enum Leave {
    Along(u32, usize, u32),
    Through(u32, usize),
}

impl Mesh<'_> {
    /// Make the wall a–b edges of the triangulation (one per stretch between the points
    /// on it). `None` when it crosses a wall already in.
    pub(super) fn insert_wall(&mut self, mut a: u32, b: u32) -> Option<()> {
        while a != b {
            a = match self.leave(a, b)? {
                Leave::Along(t, i, v) => {
                    self.set_wall(t, i);
                    v
                }
                Leave::Through(t, i) => self.force(a, b, t, i)?,
            };
        }
        Some(())
    }

    /// Which triangle round `a` the wall a–b leaves `a` by.
    fn leave(&self, a: u32, b: u32) -> Option<Leave> {
        let at = |k: u32| self.pts[k as usize];
        let (pa, pb) = (at(a), at(b));
        // Whether vertex v is on the ray from a through b (exact: v is on its line).
        let ahead = |v: u32| {
            let pv = at(v);
            orient(pa, pv, pb) == Orientation::Collinear
                && if pa.x != pb.x {
                    (pv.x > pa.x) == (pb.x > pa.x)
                } else {
                    (pv.y > pa.y) == (pb.y > pa.y)
                }
        };
        let mut out = None;
        self.around(a, |t, k| {
            let tri = self.tris[t as usize];
            let (v1, v2) = (tri[(k + 1) % 3], tri[(k + 2) % 3]);
            out = if ahead(v1) {
                Some(Leave::Along(t, k, v1))
            } else if ahead(v2) {
                Some(Leave::Along(t, (k + 2) % 3, v2))
            } else if orient(pa, at(v1), pb) == Orientation::CounterClockwise
                && orient(pa, at(v2), pb) == Orientation::Clockwise
            {
                Some(Leave::Through(t, (k + 1) % 3))
            } else {
                None
            };
            out.is_some()
        });
        out
    }

    /// Force the wall from `a` towards `b` in, where it leaves `a` through edge `i` of
    /// `t`: up to `b` or to the first vertex on it, which is returned.
    fn force(&mut self, a: u32, b: u32, t: u32, i: usize) -> Option<u32> {
        let (crossed, end) = self.crossings(a, b, t, i)?;
        let pts = self.pts;
        let at = |k: u32| pts[k as usize];
        let (pa, pe) = (at(a), at(end));
        let mut queue: VecDeque<(u32, u32)> = crossed.into();
        let mut fresh = Vec::new();
        // Sloan's loop ends (some crossed edge's quad is always convex); the bound only
        // turns a bug into "plan another way" rather than a hang.
        let mut budget = 64 + 16 * queue.len() * queue.len();
        while let Some((p, q)) = queue.pop_front() {
            budget = budget.checked_sub(1)?;
            let (t, i) = self.find_edge(p, q)?;
            if !self.convex(t, i) {
                queue.push_back((p, q));
                continue;
            }
            let r = self.tris[t as usize][(i + 2) % 3];
            let s = self.far(t, i);
            self.flip(t, i);
            let (or, os) = (orient(pa, pe, at(r)), orient(pa, pe, at(s)));
            let ends = [r, s].iter().any(|&v| v == a || v == end);
            if !ends && or != os && or != Orientation::Collinear && os != Orientation::Collinear {
                queue.push_back((r, s));
            } else {
                fresh.push((r, s));
            }
        }
        let (t, i) = self.find_edge(a, end)?;
        self.set_wall(t, i);
        self.legalize_edges(fresh);
        Some(end)
    }

    /// The edges the wall from `a` towards `b` crosses, in order from `t`'s edge `i`, up
    /// to `b` or the first vertex on the wall (returned with them). `None` when one of
    /// them is a wall.
    fn crossings(
        &self,
        a: u32,
        b: u32,
        mut t: u32,
        mut i: usize,
    ) -> Option<(Vec<(u32, u32)>, u32)> {
        let at = |k: u32| self.pts[k as usize];
        let (pa, pb) = (at(a), at(b));
        let mut crossed = Vec::new();
        loop {
            // The wall runs from the left of edge p → q (p on its right) to its right.
            if self.fixed[t as usize][i] {
                return None;
            }
            let tri = self.tris[t as usize];
            crossed.push((tri[i], tri[(i + 1) % 3]));
            let x = self.adj[t as usize][i];
            if x == NONE {
                return None;
            }
            let (u, j) = (x / 3, x as usize % 3);
            let w = self.tris[u as usize][(j + 2) % 3];
            if w == b {
                return Some((crossed, b));
            }
            (t, i) = match orient(pa, pb, at(w)) {
                Orientation::Collinear => return Some((crossed, w)),
                Orientation::CounterClockwise => (u, (j + 1) % 3),
                Orientation::Clockwise => (u, (j + 2) % 3),
            };
        }
    }

    /// Lawson's flips from the edges `stack` (vertex pairs: a flip moves edges between
    /// triangles): each edge whose quad is not Delaunay is flipped and the quad's four
    /// sides are checked again. Walls are never flipped.
    fn legalize_edges(&mut self, mut stack: Vec<(u32, u32)>) {
        while let Some((p, q)) = stack.pop() {
            let Some((t, i)) = self.find_edge(p, q) else {
                continue;
            };
            if !self.should_flip(t, i) {
                continue;
            }
            let tri = self.tris[t as usize];
            let (p, q, r) = (tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]);
            let s = self.far(t, i);
            self.flip(t, i);
            stack.extend([(r, p), (p, s), (s, q), (q, r)]);
        }
    }

    /// Mark edge `i` of `t` a wall, on both sides.
    fn set_wall(&mut self, t: u32, i: usize) {
        self.fixed[t as usize][i] = true;
        let x = self.adj[t as usize][i];
        if x != NONE {
            self.fixed[x as usize / 3][x as usize % 3] = true;
        }
    }

    /// The edge p–q as edge `i` of a triangle `t` (either direction), if it is one.
    fn find_edge(&self, p: u32, q: u32) -> Option<(u32, usize)> {
        let mut out = None;
        self.around(p, |t, k| {
            let tri = self.tris[t as usize];
            if tri[(k + 1) % 3] == q {
                out = Some((t, k));
            } else if tri[(k + 2) % 3] == q {
                out = Some((t, (k + 2) % 3));
            }
            out.is_some()
        });
        out
    }

    /// Visit the triangles round vertex `a` (`f(t, k)` with `tris[t][k] == a`),
    /// counter-clockwise from one, then clockwise if the fan meets the hull, until `f`
    /// says stop.
    fn around(&self, a: u32, mut f: impl FnMut(u32, usize) -> bool) {
        let start = self.vtri[a as usize];
        let pos = |t: u32| self.tris[t as usize].iter().position(|&v| v == a);
        // Counter-clockwise: across the edge into `a` (k + 2); clockwise: the edge out (k).
        for turn in [2, 0] {
            let mut t = start;
            loop {
                let Some(k) = pos(t) else { return };
                if (turn == 2 || t != start) && f(t, k) {
                    return;
                }
                let x = self.adj[t as usize][(k + turn) % 3];
                if x == NONE {
                    break;
                }
                t = x / 3;
                if t == start {
                    return;
                }
            }
        }
    }
}
