//! Convex faces merged from the free triangles, which the interval search walks instead of
//! the triangles (Polyanya's mesh is merged so too: fewer faces, fewer search nodes; a
//! corridor of a maze is one face, not a strip of triangles).
//!
//! The merge removes an edge between two free faces when their union stays convex (a
//! straight angle allowed), greedily from the largest triangle's face outwards. Every
//! face corner is a triangle corner, so a corner's fan and whether it is open (a path may
//! bend there) are its triangle corner's ([`NavMesh::sector`], [`NavMesh::open`]).
//!
//! An obstacle edit ([`super::EditableMesh`]) does not merge the whole free part again:
//! it drops the faces holding a triangle the edit took out ([`Faces::drop_holding`]) and
//! merges their other triangles with the edit's new ones by the same greedy rule
//! ([`Faces::remerge`]), appending the new faces. The result need not be a fresh build's
//! faces, but it is again a set of convex unions of free triangles tiling the free part,
//! each corner a triangle corner: all the search asks of its faces (it is exact on any
//! such decomposition, the triangles themselves included). Dropped faces stay in the
//! arrays, unreachable (no slot's `adj` and no `of_tri` names them), until they are half
//! of the slots; then the arrays are compacted (an O(mesh) copy once per that many edits).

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
    /// Each free triangle's corner `3 t + i`: the slot whose edge is the triangle's edge
    /// `i` ([`NONE`]: an edge inside a face). An edit links new faces to kept ones by it.
    pub corner: Vec<u32>,
    /// Each face: dropped by an edit (unreachable, waiting for [`Faces::compact`]).
    pub dead: Vec<bool>,
    dead_slots: usize,
    /// Kept faces whose neighbours an edit changed (their `ways` counted again).
    touched: Vec<u32>,
    /// Per free triangle, its index among those an edit merges again ([`NONE`]: not
    /// one; all [`NONE`] between edits).
    place: Vec<u32>,
}

/// Whether the boundary a → b → c turns left or runs straight on (a convex corner at b).
fn convex(a: Point, b: Point, c: Point) -> bool {
    match orient(a, b, c) {
        Orientation::CounterClockwise => true,
        Orientation::Collinear => (b - a).dot(&(c - b)) > 0.0,
        Orientation::Clockwise => false,
    }
}

/// Faces grown from some free triangles: each face's loop of triangle corners (`3 t + i`,
/// the corner at the start of the loop's edge) in `loops[start[j]..start[j + 1]]`, and
/// each triangle's face (by its place in the triangles merged).
struct Grown {
    loops: Vec<u32>,
    start: Vec<u32>,
    of: Vec<u32>,
}

/// The greedy merge over the free triangles `tris` (`place(t)`: t's index in `tris`,
/// [`NONE`] when t is not among them, then never merged across); `merge` false leaves
/// each triangle its own face. Faces come in the order of their first triangle in `tris`.
fn grow(mesh: &NavMesh, tris: &[u32], place: impl Fn(u32) -> u32, merge: bool) -> Grown {
    let n = tris.len();
    let m = 3 * n;
    // Local corners `3 l + i` (triangle tris[l]); `glob` is the mesh's corner.
    let glob = |s: usize| 3 * tris[s / 3] + (s % 3) as u32;
    let pt = |s: usize| mesh.points[mesh.tris[tris[s / 3] as usize][s % 3] as usize];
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
    if merge {
        let area: Vec<f64> = (tris.iter())
            .map(|&t| signed_area2(&mesh.corners(t)))
            .collect();
        let mut order: Vec<u32> = (0..n as u32).collect();
        crate::geom::sort_by_f64_key(&mut order, |&t| -area[t as usize]);
        let mut edges: Vec<u32> = Vec::new();
        for &f in &order {
            if find(&mut parent, f) != f {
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
                    let x = glob(c as usize);
                    let d = mesh.adj[x as usize / 3][x as usize % 3];
                    if !alive[c as usize] || d == NONE {
                        continue;
                    }
                    let u = place(d / 3);
                    if u == NONE {
                        continue;
                    }
                    let g = find(&mut parent, u);
                    if g == f {
                        continue;
                    }
                    let (c, d) = (c as usize, (3 * u + d % 3) as usize);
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
    }
    let mut out = Grown {
        loops: Vec::with_capacity(m),
        start: vec![0],
        of: vec![NONE; n],
    };
    let mut id = vec![NONE; n];
    for l in 0..n as u32 {
        let f = find(&mut parent, l);
        if id[f as usize] == NONE {
            id[f as usize] = out.start.len() as u32 - 1;
            let first = rep[f as usize];
            let mut s = first;
            loop {
                out.loops.push(glob(s as usize));
                s = next[s as usize];
                if s == first {
                    break;
                }
            }
            out.start.push(out.loops.len() as u32);
        }
        out.of[l as usize] = id[f as usize];
    }
    out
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
        let mut out = Faces {
            start: vec![0],
            of_tri: vec![NONE; n],
            corner: vec![NONE; 3 * n],
            ..Faces::default()
        };
        let all: Vec<u32> = (0..n as u32).collect();
        let grown = grow(mesh, &all, |t| t, merge);
        out.append(mesh, &all, grown);
        out
    }

    /// Put the faces `grown` from the free triangles `tris` after the others, linked to
    /// the faces beside them (and those faces to them), their `ways` counted.
    fn append(&mut self, mesh: &NavMesh, tris: &[u32], grown: Grown) {
        let (base, first) = (self.start.len() as u32 - 1, self.vertex.len());
        let slots = grown.loops.len();
        for v in [&mut self.vertex, &mut self.sector, &mut self.face] {
            v.reserve(slots);
        }
        for j in 0..grown.start.len() - 1 {
            for &c in &grown.loops[grown.start[j] as usize..grown.start[j + 1] as usize] {
                let (t, i) = (c as usize / 3, c as usize % 3);
                self.corner[c as usize] = self.vertex.len() as u32;
                self.vertex.push(mesh.tris[t][i]);
                self.sector.push(mesh.sector[c as usize]);
                self.open.push(mesh.open[c as usize]);
                self.face.push(base + j as u32);
            }
            self.start.push(self.vertex.len() as u32);
            self.dead.push(false);
            self.ways.push(0);
        }
        for (&t, &f) in tris.iter().zip(&grown.of) {
            self.of_tri[t as usize] = base + f;
        }
        self.adj.resize(self.vertex.len(), NONE);
        for (k, &c) in (first..).zip(&grown.loops) {
            let d = mesh.adj[c as usize / 3][c as usize % 3];
            let x = if d == NONE {
                NONE
            } else {
                self.corner[d as usize]
            };
            self.adj[k] = x;
            if x != NONE {
                self.adj[x as usize] = k as u32;
                if (x as usize) < first {
                    self.touched.push(self.face[x as usize]);
                }
            }
        }
        let mut touched = std::mem::take(&mut self.touched);
        touched.extend(base..self.start.len() as u32 - 1);
        for &f in &touched {
            if !self.dead[f as usize] {
                let r = self.slots(f);
                let ways = self.adj[r].iter().filter(|&&x| x != NONE).count();
                self.ways[f as usize] = ways.min(2) as u8;
            }
        }
        touched.clear();
        self.touched = touched;
    }

    /// Before an edit renumbers the free triangles: drop the faces holding one of the
    /// free triangles `gone` (the cavity's), unlinking the faces beside them; every
    /// triangle of a dropped face (`gone` among them) is returned, its `of_tri` [`NONE`].
    pub fn drop_holding(&mut self, mesh: &NavMesh, gone: &[u32]) -> Vec<u32> {
        let mut held = Vec::new();
        for &g in gone {
            let f = self.of_tri[g as usize];
            if f == NONE {
                continue; // In a face dropped already.
            }
            self.dead[f as usize] = true;
            self.dead_slots += self.slots(f).len();
            for k in self.slots(f) {
                let x = self.adj[k];
                if x != NONE && !self.dead[self.face[x as usize] as usize] {
                    self.adj[x as usize] = NONE;
                    self.touched.push(self.face[x as usize]);
                }
            }
            // The face's triangles: those joined to g across edges inside it.
            let from = held.len();
            self.of_tri[g as usize] = NONE;
            held.push(g);
            let mut k = from;
            while k < held.len() {
                let t = held[k] as usize;
                k += 1;
                for x in mesh.adj[t] {
                    if x != NONE && self.of_tri[x as usize / 3] == f {
                        self.of_tri[x as usize / 3] = NONE;
                        held.push(x / 3);
                    }
                }
            }
        }
        held
    }

    /// A free triangle added at the end of the mesh's (in no face yet).
    pub fn push_tri(&mut self) {
        self.of_tri.push(NONE);
        self.corner.extend([NONE; 3]);
    }

    /// The free triangle `from` renumbered `to` (its face and slots go with it).
    pub fn move_tri(&mut self, from: u32, to: u32) {
        let (from, to) = (from as usize, to as usize);
        self.of_tri[to] = self.of_tri[from];
        self.corner.copy_within(3 * from..3 * from + 3, 3 * to);
    }

    /// The mesh's last free triangle dropped.
    pub fn pop_tri(&mut self) {
        self.of_tri.pop();
        self.corner.truncate(3 * self.of_tri.len());
    }

    /// After an edit ([`Faces::drop_holding`], the renumbering, the mesh's adjacency and
    /// fans redone): merge the free triangles `tris` (the dropped faces' still free, the
    /// edit's new ones) into faces again, appended, and give the kept faces' slots at
    /// the corners `refanned` (whose fans were redone) their fans' new names.
    pub fn remerge(&mut self, mesh: &NavMesh, tris: &[u32], refanned: &[u32]) {
        self.place.resize(self.of_tri.len(), NONE);
        for (l, &t) in tris.iter().enumerate() {
            self.place[t as usize] = l as u32;
            self.of_tri[t as usize] = NONE;
            self.corner[3 * t as usize..3 * t as usize + 3].fill(NONE);
        }
        for &c in refanned {
            let k = self.corner[c as usize];
            if k != NONE {
                (self.sector[k as usize], self.open[k as usize]) =
                    (mesh.sector[c as usize], mesh.open[c as usize]);
            }
        }
        let place = &self.place;
        let grown = grow(mesh, tris, |t| place[t as usize], true);
        for &t in tris {
            self.place[t as usize] = NONE;
        }
        self.append(mesh, tris, grown);
        // (Small in the tests, so that their edit sequences compact too.)
        let least = if cfg!(test) { 8 } else { 4096 };
        if self.dead_slots > least && 2 * self.dead_slots > self.vertex.len() {
            self.compact();
        }
    }

    /// The dropped faces' slots taken out of the arrays, the rest renumbered.
    fn compact(&mut self) {
        fn kept<T: Copy>(v: &[T], keep: &[bool]) -> Vec<T> {
            v.iter()
                .zip(keep)
                .filter(|(_, &k)| k)
                .map(|(&x, _)| x)
                .collect()
        }
        let faces = self.start.len() - 1;
        let mut face_id = vec![NONE; faces];
        let mut slot_id = vec![NONE; self.vertex.len()];
        let (mut start, mut slots) = (vec![0u32], 0u32);
        for f in (0..faces).filter(|&f| !self.dead[f]) {
            face_id[f] = start.len() as u32 - 1;
            for k in self.slots(f as u32) {
                slot_id[k] = slots;
                slots += 1;
            }
            start.push(slots);
        }
        let live: Vec<bool> = (self.face.iter())
            .map(|&f| !self.dead[f as usize])
            .collect();
        let alive: Vec<bool> = self.dead.iter().map(|&d| !d).collect();
        self.vertex = kept(&self.vertex, &live);
        self.sector = kept(&self.sector, &live);
        self.open = kept(&self.open, &live);
        self.adj = kept(&self.adj, &live);
        self.face = kept(&self.face, &live);
        self.ways = kept(&self.ways, &alive);
        let renumber = |v: &mut Vec<u32>, id: &[u32]| {
            for x in v.iter_mut().filter(|x| **x != NONE) {
                *x = id[*x as usize];
            }
        };
        renumber(&mut self.adj, &slot_id);
        renumber(&mut self.corner, &slot_id);
        renumber(&mut self.face, &face_id);
        renumber(&mut self.of_tri, &face_id);
        self.dead = vec![false; start.len() - 1];
        (self.start, self.dead_slots) = (start, 0);
    }

    /// How many faces there are (dropped ones too: see [`Faces::dead`]).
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
