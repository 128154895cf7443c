//! The mesh's constrained triangulation: the one seam between the navigation mesh and the
//! code that triangulates. Everything the mesh needs from it is [`Triangulation`].
//!
//! Our own constrained Delaunay triangulation (the `spade` crate did this before; it cost
//! ~30 KB gzipped of wasm): points are inserted one by one in Hilbert order into the
//! box of the first four, each found by a walk from the last one and joined by Lawson
//! flips; then each wall is forced in by flipping the edges it crosses (Sloan 1993) and
//! Delaunay is restored off the walls (`walls.rs`). Every topological decision (where a
//! point is, whether a quad is convex, whether a wall crosses an edge) is
//! [`crate::geom::orient`]'s, exact; the circle test only decides which of two valid
//! diagonals is kept.
//!
//! ```
//! use turnpath::geom::pt;
//! use turnpath::stages::mesh::cdt::{triangulate, NONE};
//! // A square cut by its diagonal 0–2: two triangles sharing that edge.
//! let square = [pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
//! let t = triangulate(&square, &[[0, 2]]).unwrap();
//! assert_eq!(t.tris.len(), 2);
//! assert_eq!(t.across.iter().flatten().filter(|&&x| x == NONE).count(), 4); // the hull
//! ```

use crate::geom::{orient, Orientation, Point};

mod walls;
#[cfg(test)]
mod tests;

pub use super::NONE;

/// A triangulation of the convex hull of a point set.
#[derive(Debug, Clone, Default)]
pub struct Triangulation {
    /// Triangles as indices into the input points, counter-clockwise in maths axes
    /// ([`crate::geom::orient`] says `CounterClockwise`). Edge `i` of triangle `t` runs
    /// from `tris[t][i]` to `tris[t][(i + 1) % 3]`.
    pub tris: Vec<[u32; 3]>,
    /// Across edge `i` of triangle `t`: `3 t' + i'` (triangle `t'`, its edge `i'`), or
    /// [`NONE`] on the hull.
    pub across: Vec<[u32; 3]>,
}

/// The constrained Delaunay triangulation of `points` (distinct; each one a vertex, its
/// index kept) in which every wall `[a, b]` (indices into `points`) is a triangle edge
/// (a wall through another point is cut there, each piece an edge).
///
/// Precondition: `points[0..4]` are the four corners of an axis-aligned box (any order)
/// holding every other point, inside or on its edge; the box is the hull.
///
/// `None` when walls cross each other (the caller plans another way), when a coordinate
/// is not finite, a point repeats, a wall names no point, or the precondition fails.
pub fn triangulate(points: &[Point], walls: &[[usize; 2]]) -> Option<Triangulation> {
    let mut m = Mesh::new(points)?;
    m.insert_points()?;
    for &[a, b] in walls {
        if a >= points.len() || b >= points.len() {
            return None;
        }
        m.insert_wall(a as u32, b as u32)?;
    }
    Some(Triangulation {
        tris: m.tris,
        across: m.adj,
    })
}

/// A triangulation being built: triangles, their neighbours (`3 t + i` as in
/// [`Triangulation::across`]), which edges are walls, and a triangle at each vertex.
struct Mesh<'a> {
    pts: &'a [Point],
    tris: Vec<[u32; 3]>,
    adj: Vec<[u32; 3]>,
    fixed: Vec<[bool; 3]>,
    /// A triangle having the vertex (`NONE` until it is inserted).
    vtri: Vec<u32>,
    /// The walk's random first edge (xorshift): a walk that always tried edges in one
    /// order could cycle in a triangulation that is not Delaunay.
    rng: u32,
}

/// Where a walk ended: inside a triangle, on its edge `i`, or on one of its vertices.
enum Found {
    Inside(u32),
    OnEdge(u32, usize),
    Vertex,
}

impl<'a> Mesh<'a> {
    /// The box's two triangles, after checking the precondition.
    fn new(pts: &'a [Point]) -> Option<Mesh<'a>> {
        if pts.len() < 4 || pts.iter().any(|p| !p.x.is_finite() || !p.y.is_finite()) {
            return None;
        }
        let b = &pts[..4];
        let (x0, x1) = (
            b.iter().map(|p| p.x).fold(f64::MAX, f64::min),
            b.iter().map(|p| p.x).fold(f64::MIN, f64::max),
        );
        let (y0, y1) = (
            b.iter().map(|p| p.y).fold(f64::MAX, f64::min),
            b.iter().map(|p| p.y).fold(f64::MIN, f64::max),
        );
        let at = |x: f64, y: f64| b.iter().position(|p| p.x == x && p.y == y);
        let [Some(c0), Some(c1), Some(c2), Some(c3)] =
            [at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y1)]
        else {
            return None;
        };
        let inside = |p: &Point| p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1;
        if x0 >= x1 || y0 >= y1 || !pts.iter().all(inside) {
            return None;
        }
        let n = pts.len();
        let mut m = Mesh {
            pts,
            tris: Vec::with_capacity(2 * n),
            adj: Vec::with_capacity(2 * n),
            fixed: Vec::with_capacity(2 * n),
            vtri: vec![NONE; n],
            rng: 0x9e37_79b9,
        };
        let [c0, c1, c2, c3] = [c0, c1, c2, c3].map(|c| c as u32);
        m.add(2);
        m.put(0, [c0, c1, c2], [NONE, NONE, 3], [false; 3]);
        m.put(1, [c0, c2, c3], [2, NONE, NONE], [false; 3]);
        Some(m)
    }

    /// Every point past the first four, in Hilbert order (each walk starts near its
    /// point).
    fn insert_points(&mut self) -> Option<()> {
        let (lo, hi) = (
            self.pts[self.tris[0][0] as usize],
            self.pts[self.tris[0][2] as usize],
        );
        let scale =
            |v: f64, a: f64, b: f64| (((v - a) / (b - a)) * 65535.0).clamp(0.0, 65535.0) as u32;
        let mut order: Vec<(f64, u32)> = (4..self.pts.len() as u32)
            .map(|i| {
                let p = self.pts[i as usize];
                (
                    hilbert(scale(p.x, lo.x, hi.x), scale(p.y, lo.y, hi.y)) as f64,
                    i,
                )
            })
            .collect();
        crate::geom::sort_by_f64_key(&mut order, |o| o.0);
        let (mut near, mut edges) = (0, Vec::new());
        for (_, v) in order {
            let p = self.pts[v as usize];
            match self.locate(near, p)? {
                Found::Inside(t) => self.split_inside(t, v, &mut edges),
                Found::OnEdge(t, i) => self.split_edge(t, i, v, &mut edges),
                Found::Vertex => return None,
            }
            self.legalize_round(v, &mut edges);
            near = self.vtri[v as usize];
        }
        Some(())
    }

    /// Walk from triangle `t` to the one holding `p`: step across an edge that has `p`
    /// strictly on its far side until none has. `None` only if the walk leaves the hull
    /// (it cannot: the box holds every point).
    fn locate(&mut self, mut t: u32, p: Point) -> Option<Found> {
        'walk: loop {
            self.rng ^= self.rng << 13;
            self.rng ^= self.rng >> 17;
            self.rng ^= self.rng << 5;
            let first = (self.rng % 3) as usize;
            let c = self.corners(t);
            let mut on = [false; 3];
            for k in 0..3 {
                let i = (first + k) % 3;
                match orient(c[i], c[(i + 1) % 3], p) {
                    Orientation::Clockwise => {
                        let x = self.adj[t as usize][i];
                        if x == NONE {
                            return None;
                        }
                        t = x / 3;
                        continue 'walk;
                    }
                    Orientation::Collinear => on[i] = true,
                    Orientation::CounterClockwise => {}
                }
            }
            return Some(match on.iter().filter(|&&o| o).count() {
                0 => Found::Inside(t),
                1 => Found::OnEdge(t, on.iter().position(|&o| o)?),
                _ => Found::Vertex,
            });
        }
    }

    /// Split triangle `t` at `v` (strictly inside) into three; their edges opposite `v`
    /// go on `edges`.
    fn split_inside(&mut self, t: u32, v: u32, edges: &mut Vec<u32>) {
        let [a, b, c] = self.tris[t as usize];
        let [na, nb, nc] = self.adj[t as usize];
        let f = self.fixed[t as usize];
        let (t1, t2) = (self.tris.len() as u32, self.tris.len() as u32 + 1);
        self.add(2);
        self.put(
            t,
            [a, b, v],
            [na, 3 * t1 + 2, 3 * t2 + 1],
            [f[0], false, false],
        );
        self.put(
            t1,
            [b, c, v],
            [nb, 3 * t2 + 2, 3 * t + 1],
            [f[1], false, false],
        );
        self.put(
            t2,
            [c, a, v],
            [nc, 3 * t + 2, 3 * t1 + 1],
            [f[2], false, false],
        );
        edges.extend([3 * t, 3 * t1, 3 * t2]);
    }

    /// Split edge `i` of triangle `t` at `v` (strictly inside the edge), and the
    /// triangle across it if any; the new triangles' edges opposite `v` go on `edges`.
    fn split_edge(&mut self, t: u32, i: usize, v: u32, edges: &mut Vec<u32>) {
        let tri = self.tris[t as usize];
        let (p, q, r) = (tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]);
        let (na, f) = (self.adj[t as usize], self.fixed[t as usize]);
        let x = na[i];
        let t1 = self.tris.len() as u32;
        if x == NONE {
            self.add(1);
            self.put(
                t,
                [r, p, v],
                [na[(i + 2) % 3], NONE, 3 * t1 + 1],
                [f[(i + 2) % 3], f[i], false],
            );
            self.put(
                t1,
                [q, r, v],
                [na[(i + 1) % 3], 3 * t + 2, NONE],
                [f[(i + 1) % 3], false, f[i]],
            );
            edges.extend([3 * t, 3 * t1]);
            return;
        }
        let (u, j) = (x / 3, x as usize % 3);
        let s = self.tris[u as usize][(j + 2) % 3];
        let (nu, g) = (self.adj[u as usize], self.fixed[u as usize]);
        let u1 = t1 + 1;
        let w = f[i];
        self.add(2);
        self.put(
            t,
            [r, p, v],
            [na[(i + 2) % 3], 3 * u + 2, 3 * t1 + 1],
            [f[(i + 2) % 3], w, false],
        );
        self.put(
            t1,
            [q, r, v],
            [na[(i + 1) % 3], 3 * t + 2, 3 * u1 + 1],
            [f[(i + 1) % 3], false, w],
        );
        self.put(
            u,
            [p, s, v],
            [nu[(j + 1) % 3], 3 * u1 + 2, 3 * t + 1],
            [g[(j + 1) % 3], false, w],
        );
        self.put(
            u1,
            [s, q, v],
            [nu[(j + 2) % 3], 3 * t1 + 2, 3 * u + 1],
            [g[(j + 2) % 3], w, false],
        );
        edges.extend([3 * t, 3 * t1, 3 * u, 3 * u1]);
    }

    /// Lawson's flips round a new vertex `v`: `edges` are edges opposite `v`; each one
    /// whose far vertex is inside its triangle's circle is flipped, and the two edges
    /// that then face `v` are checked in turn.
    fn legalize_round(&mut self, v: u32, edges: &mut Vec<u32>) {
        while let Some(h) = edges.pop() {
            let (t, i) = (h / 3, h as usize % 3);
            if self.tris[t as usize][(i + 2) % 3] != v || !self.should_flip(t, i) {
                continue;
            }
            let u = self.adj[t as usize][i] / 3;
            self.flip(t, i);
            // After the flip t = [v, p, s] and u = [s, q, v]: their edges opposite v.
            edges.push(3 * t + 1);
            edges.push(3 * u);
        }
    }

    /// Whether edge `i` of `t` is a free edge whose far vertex is inside `t`'s circle
    /// (then the quad is convex and the flip is valid; it is checked all the same).
    fn should_flip(&self, t: u32, i: usize) -> bool {
        let x = self.adj[t as usize][i];
        if x == NONE || self.fixed[t as usize][i] {
            return false;
        }
        let s = self.far(t, i);
        let [a, b, c] = self.corners(t);
        incircle(a, b, c, self.pts[s as usize]) && self.convex(t, i)
    }

    /// Whether the two triangles across edge `i` of `t` make a strictly convex quad (so
    /// the other diagonal gives two counter-clockwise triangles).
    fn convex(&self, t: u32, i: usize) -> bool {
        let tri = self.tris[t as usize];
        let (p, q, r) = (tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]);
        let s = self.far(t, i);
        let at = |k: u32| self.pts[k as usize];
        orient(at(r), at(p), at(s)) == Orientation::CounterClockwise
            && orient(at(s), at(q), at(r)) == Orientation::CounterClockwise
    }

    /// Replace edge `i` of `t` (p → q, far vertices r in `t` and s across) by r–s:
    /// `t` becomes [r, p, s] and the triangle across becomes [s, q, r], the new edge
    /// being edge 2 of both.
    fn flip(&mut self, t: u32, i: usize) {
        let x = self.adj[t as usize][i];
        let (u, j) = (x / 3, x as usize % 3);
        let tri = self.tris[t as usize];
        let (p, q, r) = (tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]);
        let s = self.tris[u as usize][(j + 2) % 3];
        let (nt, ft) = (self.adj[t as usize], self.fixed[t as usize]);
        let (nu, fu) = (self.adj[u as usize], self.fixed[u as usize]);
        let (ti, tj) = ((i + 2) % 3, (i + 1) % 3);
        let (ui, uj) = ((j + 1) % 3, (j + 2) % 3);
        self.put(
            t,
            [r, p, s],
            [nt[ti], nu[ui], 3 * u + 2],
            [ft[ti], fu[ui], false],
        );
        self.put(
            u,
            [s, q, r],
            [nu[uj], nt[tj], 3 * t + 2],
            [fu[uj], ft[tj], false],
        );
    }

    /// Room for `k` more triangles.
    fn add(&mut self, k: usize) {
        for _ in 0..k {
            self.tris.push([NONE; 3]);
            self.adj.push([NONE; 3]);
            self.fixed.push([false; 3]);
        }
    }

    /// Write triangle `t` with its neighbours and wall flags, and point each neighbour
    /// and vertex back at it.
    fn put(&mut self, t: u32, verts: [u32; 3], nbrs: [u32; 3], walls: [bool; 3]) {
        let ti = t as usize;
        self.tris[ti] = verts;
        self.adj[ti] = nbrs;
        self.fixed[ti] = walls;
        for k in 0..3 {
            self.vtri[verts[k] as usize] = t;
            let x = nbrs[k];
            if x != NONE {
                self.adj[x as usize / 3][x as usize % 3] = 3 * t + k as u32;
                self.fixed[x as usize / 3][x as usize % 3] = walls[k];
            }
        }
    }

    /// The vertex across edge `i` of `t` (which is not on the hull).
    fn far(&self, t: u32, i: usize) -> u32 {
        let x = self.adj[t as usize][i] as usize;
        self.tris[x / 3][(x % 3 + 2) % 3]
    }

    fn corners(&self, t: u32) -> [Point; 3] {
        self.tris[t as usize].map(|v| self.pts[v as usize])
    }
}

/// Whether `d` is inside the circle through `a`, `b`, `c` (counter-clockwise), by f64 with
/// Shewchuk's error bound for this sum: "not inside" when the bound cannot decide (exactly
/// cocircular points, as a grid map's are, land there). A flip is made only when the true
/// answer is "inside", and each such flip strictly lowers the triangulation lifted to the
/// paraboloid, so no triangulation comes back and the flips end.
fn incircle(a: Point, b: Point, c: Point, d: Point) -> bool {
    let (adx, ady, bdx, bdy, cdx, cdy) = (
        a.x - d.x,
        a.y - d.y,
        b.x - d.x,
        b.y - d.y,
        c.x - d.x,
        c.y - d.y,
    );
    let (bc, cb, ca, ac, ab, ba) = (
        bdx * cdy,
        cdx * bdy,
        cdx * ady,
        adx * cdy,
        adx * bdy,
        bdx * ady,
    );
    let (la, lb, lc) = (
        adx * adx + ady * ady,
        bdx * bdx + bdy * bdy,
        cdx * cdx + cdy * cdy,
    );
    let det = la * (bc - cb) + lb * (ca - ac) + lc * (ab - ba);
    let permanent =
        (bc.abs() + cb.abs()) * la + (ca.abs() + ac.abs()) * lb + (ab.abs() + ba.abs()) * lc;
    const EPS: f64 = f64::EPSILON / 2.0;
    det > (10.0 + 96.0 * EPS) * EPS * permanent
}

/// The point's distance along a Hilbert curve over a 2^16 × 2^16 grid.
fn hilbert(mut x: u32, mut y: u32) -> u64 {
    let mut d = 0u64;
    let mut s = 1u32 << 15;
    while s > 0 {
        let (rx, ry) = (u32::from(x & s > 0), u32::from(y & s > 0));
        d += u64::from(s) * u64::from(s) * u64::from((3 * rx) ^ ry);
        if ry == 0 {
            if rx == 1 {
                x = 0xffff - x;
                y = 0xffff - y;
            }
            std::mem::swap(&mut x, &mut y);
        }
        s >>= 1;
    }
    d
}
