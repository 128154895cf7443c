//! Convex faces merged from the free triangles, which the interval search walks instead of
//! the triangles (Polyanya's mesh is merged so too: fewer faces, fewer search nodes; a
//! corridor of a maze is one face, not a strip of triangles).
//!
//! The merge removes an edge between two free faces when their union stays convex (a
//! straight angle allowed), greedily from the largest triangle's face outwards. Every
//! face corner is a triangle corner, so a corner's fan and whether it is open (a path may
//! bend there) are its triangle corner's ([`NavMesh::sector`], [`NavMesh::open`]).

use super::{NavMesh, NONE};
use crate::geom::{orient, signed_area2, Orientation, Point};

/// The faces, as corners in one array: face `f`'s are the slots `start[f]..start[f + 1]`,
/// counter-clockwise; slot `s`'s edge runs from `vertex[s]` to the next slot's vertex.
#[derive(Debug, Clone, Default)]
pub(super) struct Faces {
    pub start: Vec<u32>,
    pub vertex: Vec<u32>,
    /// Across slot `s`'s edge: the slot of the same edge in the face beyond ([`NONE`]: a
    /// wall or the box's edge).
    pub adj: Vec<u32>,
    /// Each slot's face.
    pub face: Vec<u32>,
    /// Each slot's corner's fan (a [`NavMesh::sector`] name) and whether it is open.
    pub sector: Vec<u32>,
    pub open: Vec<bool>,
    /// Each face's free neighbours, at most 2 (2: two or more): a face with one is a dead end.
    pub ways: Vec<u8>,
    /// Each free triangle's face.
    pub of_tri: Vec<u32>,
}

/// Whether the boundary a → b → c turns left or runs straight on (a convex corner at b).
fn convex(a: Point, b: Point, c: Point) -> bool {
    match orient(a, b, c) {
        Orientation::CounterClockwise => true,
        Orientation::Collinear => (b - a).dot(&(c - b)) > 0.0,
        Orientation::Clockwise => false,
    }
}

impl Faces {
    /// The convex faces of `mesh`'s free triangles (its `tris`, `adj`, `sector`, `open`).
    pub fn merge(mesh: &NavMesh) -> Faces {
        Faces::of(mesh, true)
    }

    /// The triangles themselves as faces (the merge's oracle in the native property test).
    #[cfg(all(test, not(target_arch = "wasm32")))]
    pub fn triangles(mesh: &NavMesh) -> Faces {
        Faces::of(mesh, false)
    }

    fn of(mesh: &NavMesh, merge: bool) -> Faces {
        let n = mesh.tris.len();
        let m = 3 * n;
        let pt = |s: usize| mesh.points[mesh.tris[s / 3][s % 3] as usize];
        // Each triangle edge as a half-edge of its face's boundary loop.
        let mut next: Vec<u32> = (0..m as u32).map(|s| s - s % 3 + (s + 1) % 3).collect();
        let mut prev: Vec<u32> = (0..m as u32).map(|s| s - s % 3 + (s + 2) % 3).collect();
        let mut alive = vec![true; m];
        // Each triangle's face, by union-find (the root's slot `3 root` need not stay alive:
        // `rep` keeps one live slot of each face).
        let mut parent: Vec<u32> = (0..n as u32).collect();
        let mut rep: Vec<u32> = (0..n as u32).map(|t| 3 * t).collect();
        fn find(parent: &mut [u32], mut t: u32) -> u32 {
            while parent[t as usize] != t {
                let up = parent[parent[t as usize] as usize];
                parent[t as usize] = up;
                t = up;
            }
            t
        }
        let area: Vec<f64> = (0..n)
            .map(|t| signed_area2(&mesh.corners(t as u32)))
            .collect();
        let mut order: Vec<u32> = (0..n as u32).collect();
        crate::geom::sort_by_f64_key(&mut order, |&t| -area[t as usize]);
        let mut edges: Vec<u32> = Vec::new();
        for &t in order.iter().filter(|_| merge) {
            let f = t;
            if find(&mut parent, t) != t {
                continue; // Merged into a face grown before.
            }
            loop {
                // The face's loop now; a merge swaps in the other face's edges, seen next round.
                edges.clear();
                let first = rep[f as usize];
                let mut s = first;
                loop {
                    edges.push(s);
                    s = next[s as usize];
                    if s == first {
                        break;
                    }
                }
                let mut merged = false;
                for &c in &edges {
                    let d = mesh.adj[c as usize / 3][c as usize % 3];
                    if !alive[c as usize] || d == NONE {
                        continue;
                    }
                    let g = find(&mut parent, d / 3);
                    if g == f {
                        continue;
                    }
                    let (c, d) = (c as usize, d as usize);
                    // At the edge's ends a (c's start) and b (d's start) the joined boundary
                    // runs prev(c) → next(d) and prev(d) → next(c).
                    let (a, b) = (pt(c), pt(d));
                    let at_a = convex(pt(prev[c] as usize), a, pt(next[next[d] as usize] as usize));
                    let at_b = convex(pt(prev[d] as usize), b, pt(next[next[c] as usize] as usize));
                    if !(at_a && at_b) {
                        continue;
                    }
                    let (pc, nc, pd, nd) = (prev[c], next[c], prev[d], next[d]);
                    next[pc as usize] = nd;
                    prev[nd as usize] = pc;
                    next[pd as usize] = nc;
                    prev[nc as usize] = pd;
                    (alive[c], alive[d]) = (false, false);
                    parent[g as usize] = f;
                    rep[f as usize] = nc;
                    merged = true;
                }
                if !merged {
                    break;
                }
            }
        }
        // The faces' loops into one array.
        let mut out = Faces {
            start: vec![0],
            of_tri: vec![NONE; n],
            ..Faces::default()
        };
        let mut slot_of = vec![NONE; m];
        let mut id = vec![NONE; n];
        for t in 0..n as u32 {
            let f = find(&mut parent, t);
            if id[f as usize] == NONE {
                id[f as usize] = out.start.len() as u32 - 1;
                let first = rep[f as usize];
                let mut s = first;
                loop {
                    slot_of[s as usize] = out.vertex.len() as u32;
                    out.vertex.push(mesh.tris[s as usize / 3][s as usize % 3]);
                    out.sector.push(mesh.sector[s as usize]);
                    out.open.push(mesh.open[s as usize]);
                    out.face.push(id[f as usize]);
                    s = next[s as usize];
                    if s == first {
                        break;
                    }
                }
                out.start.push(out.vertex.len() as u32);
            }
            out.of_tri[t as usize] = id[f as usize];
        }
        out.adj = vec![NONE; out.vertex.len()];
        for (s, &k) in slot_of.iter().enumerate() {
            if k != NONE {
                let d = mesh.adj[s / 3][s % 3];
                if d != NONE {
                    out.adj[k as usize] = slot_of[d as usize];
                }
            }
        }
        out.ways = (0..out.start.len() - 1)
            .map(|f| {
                let (lo, hi) = (out.start[f] as usize, out.start[f + 1] as usize);
                out.adj[lo..hi]
                    .iter()
                    .filter(|&&x| x != NONE)
                    .count()
                    .min(2) as u8
            })
            .collect();
        out
    }

    /// How many faces there are.
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.start.len() - 1
    }

    /// Face `f`'s slots.
    #[inline]
    pub fn slots(&self, f: u32) -> std::ops::Range<usize> {
        self.start[f as usize] as usize..self.start[f as usize + 1] as usize
    }
}
