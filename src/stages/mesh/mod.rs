//! Beside stage 8: a navigation mesh of the free region and an exact interval search over
//! it, for big maps, where the visibility graph's cost follows the map and not the query.
//!
//! This is an addition to Wu et al. (whose stage 8 builds a visibility graph): the search
//! is Polyanya (Cui, Harabor & Grastien, "Compromise-free Pathfinding on a Navigation
//! Mesh", IJCAI 2017), written here from the paper. The mesh is a constrained Delaunay
//! triangulation ([`cdt`], exact predicates) of a box holding every blocked
//! ring, its triangles split into free and blocked by the rings' sides; every vertex is an
//! input vertex (no Steiner points), so every mesh vertex is a corner of the blocked
//! region or of the box, and a path bends only there.
//!
//! Touching is closed as elsewhere: where two blocked parts meet at one vertex (a pinch),
//! the free triangles round it form separate fans ([`NavMesh::sector`]), and the search
//! turns at a vertex only into the fan it arrived in, so no path passes through the pinch.
//! An end placed exactly at a pinch stands in one fan, by the planner's one rule
//! ([`NavMesh::locate_end`], [`crate::geom::pinch_sector`]).
//!
//! ```
//! use turnpath::geom::{pt, Bbox};
//! use turnpath::stages::mesh::{search, NavMesh};
//! // A 2 × 2 square in a 10 × 10 box: round one of its corners.
//! let square = vec![pt(4.0, 4.0), pt(6.0, 4.0), pt(6.0, 6.0), pt(4.0, 6.0)];
//! let world = Bbox { min_x: 0.0, min_y: 0.0, max_x: 10.0, max_y: 10.0 };
//! let mesh = NavMesh::build(&[square], world).unwrap();
//! let path = search(&mesh, pt(1.0, 5.0), pt(9.0, 5.0)).unwrap();
//! assert_eq!(path.points.len(), 4); // start, two corners of one side, goal
//! assert!((path.length - (2.0 * 10f64.sqrt() + 2.0)).abs() < 1e-12);
//! ```

use crate::geom::{orient, signed_area2, Bbox, Orientation, Point, Ring};
use std::collections::HashMap;

pub mod cdt;
mod faces;
mod patch;
mod search;
#[cfg(test)]
mod tests;
mod tree;

pub use patch::EditableMesh;
pub use search::{search, search_within, MeshPath, Searched};
pub use tree::{SearchTree, TreeFrame, MAX_NODES};

/// No neighbour (a wall, a blocked triangle or the box's edge).
pub const NONE: u32 = u32::MAX;

/// The free triangles of a constrained triangulation, with their adjacency.
#[derive(Debug, Clone)]
pub struct NavMesh {
    /// The mesh's vertices: the rings' vertices (each once) and the box's corners.
    pub points: Vec<Point>,
    /// Free triangles as vertex indices, counter-clockwise in maths axes. Edge `i` of
    /// triangle `t` runs from `tris[t][i]` to `tris[t][(i + 1) % 3]`.
    pub tris: Vec<[u32; 3]>,
    /// Across edge `i` of triangle `t`: `3 t' + i'` (triangle `t'`, its edge `i'`), or
    /// [`NONE`] where the other side is blocked or outside the box.
    pub adj: Vec<[u32; 3]>,
    /// For each corner `3 t + i`, the fan of free triangles round its vertex that it
    /// belongs to (a corner index standing for the fan): two corners of one vertex share
    /// a fan when free triangles join them without crossing a wall.
    pub sector: Vec<u32>,
    /// For each corner `3 t + i`, whether its fan has a wall (the vertex is a corner of
    /// the free region, where a path may bend); a fan closed round its vertex has none.
    pub open: Vec<bool>,
    /// The box the mesh covers (its edge is a wall).
    pub world: Bbox,
    /// For each vertex, the index of its first occurrence among all the rings' vertices
    /// taken in order ([`NONE`]: a box corner that no ring has).
    pub first: Vec<u32>,
    grid: Locator,
    /// The free triangles merged into convex faces, which the search walks.
    faces: faces::Faces,
}

impl NavMesh {
    /// The mesh of `world` minus the interiors of `rings` (nonzero winding: a ring that
    /// visits a point twice, a bridge to a room, or two rings sharing an edge read as the
    /// region they wind round). Rings may reach past `world`'s edge (a map's border walls
    /// do): the box's edge is a wall (where a ring's edge crosses it slanted, the crossing
    /// is rounded: see `crossings`). `None` when two rings' edges cross (not a union)
    /// or when a number is not finite: the caller plans another way.
    pub fn build(rings: &[Ring], world: Bbox) -> Option<NavMesh> {
        Self::build_kept(rings, world).map(|k| k.mesh)
    }

    /// [`NavMesh::build`], with what [`EditableMesh`] keeps to patch the mesh later.
    fn build_kept(rings: &[Ring], world: Bbox) -> Option<patch::Built> {
        let mut v = Vertices::default();
        let all: Vec<Point> = rings.iter().flatten().copied().collect();
        let reach = if all.is_empty() {
            world
        } else {
            Bbox::of(&all)
        };
        // An outer box past everything: its hull triangles wind 0.
        let outer = Bbox {
            min_x: world.min_x.min(reach.min_x) - 1.0,
            min_y: world.min_y.min(reach.min_y) - 1.0,
            max_x: world.max_x.max(reach.max_x) + 1.0,
            max_y: world.max_y.max(reach.max_y) + 1.0,
        };
        for b in [outer, world] {
            for c in corners(b) {
                v.id(c, NONE);
            }
        }
        // Each edge's winding step: the winding left of (low → high index) less right.
        let mut raw: Vec<([u32; 2], i32)> = Vec::new();
        let mut step = |a: u32, b: u32| {
            if a != b {
                raw.push(([a.min(b), a.max(b)], if a < b { 1 } else { -1 }));
            }
        };
        let mut offset = 0u32;
        for ring in rings {
            let at = offset;
            offset += ring.len() as u32;
            let area = signed_area2(ring);
            if ring.len() < 3 || area == 0.0 || !area.is_finite() {
                continue;
            }
            let n = ring.len();
            let ids: Vec<u32> = (0..n).map(|k| v.id(ring[k], at + k as u32)).collect();
            for k in 0..n {
                let (p, q) = (ring[k], ring[(k + 1) % n]);
                let mut from = ids[k];
                // (An edge with both ends in the box crosses none of its sides.)
                if !(world.contains(p) && world.contains(q)) {
                    for c in crossings(p, q, world) {
                        let id = v.id(c, NONE);
                        step(from, id);
                        from = id;
                    }
                }
                step(from, ids[(k + 1) % n]);
            }
        }
        let n = v.points.len();
        let delta = Steps::new(raw, n);
        // The walls in (a, b) order, each once: the steps' edges are so already, so only
        // the box's few sides are sorted, then merged in.
        let mut sides = box_sides(&v.points, world);
        sort_pairs(&mut sides, n);
        let mut walls: Vec<[usize; 2]> = Vec::with_capacity(delta.edges.len() + sides.len());
        let mut rest = sides.into_iter().peekable();
        for w in delta.edges.iter().map(|&[a, b]| [a as usize, b as usize]) {
            while let Some(s) = rest.next_if(|s| *s < w) {
                walls.push(s);
            }
            rest.next_if_eq(&w);
            walls.push(w);
        }
        walls.extend(rest);
        walls.dedup();
        let Vertices {
            points,
            first,
            index,
        } = v;
        let cdt = cdt::triangulate(&points, &walls)?;
        let (tris, adj) = free_triangles(&cdt, &delta, &points, world)?;
        let (sector, open) = fans(&adj);
        let grid = Locator::new(&points, &tris, world);
        let mut mesh = NavMesh {
            points,
            tris,
            adj,
            sector,
            open,
            world,
            first,
            grid,
            faces: faces::Faces::default(),
        };
        mesh.faces = faces::Faces::merge(&mesh);
        Some(patch::Built {
            mesh,
            index,
            delta,
            cdt,
        })
    }

    /// The free triangles whose closed area holds `p` (several when `p` is on an edge or
    /// a vertex; none when it is blocked or outside the box).
    pub fn locate(&self, p: Point) -> Vec<u32> {
        self.grid
            .candidates(p)
            .iter()
            .copied()
            .filter(|&t| (t as usize) < self.tris.len() && self.holds(t, p))
            .collect()
    }

    /// The free triangles an end placed at `p` stands in: [`NavMesh::locate`]'s, but at a
    /// pinch point strictly inside the box (a vertex whose free triangles form two or more
    /// fans, each a free sector between walls) only those of the fan that
    /// [`crate::geom::pinch_sector`] picks: the one rule the union stage keeps for the
    /// exact graph (README, "Touching is closed"), so an end there leaves through that
    /// sector alone on either. (On the box's edge every fan stays: the box is no obstacle
    /// there, as on the graphs, and an end between an obstacle and the box goes both ways.)
    pub fn locate_end(&self, p: Point) -> Vec<u32> {
        let mut found = self.locate(p);
        let w = self.world;
        if !(w.min_x < p.x && p.x < w.max_x && w.min_y < p.y && p.y < w.max_y) {
            return found;
        }
        // Each triangle's corner at p (none when p is not a vertex of it).
        let corner = |t: u32| (0..3).find(|&i| self.points[self.tris[t as usize][i] as usize] == p);
        // Per fan: its first wall's ray (a triangle's edge p → next with a wall across)
        // and its last (an edge prev → p with a wall across): the free sector runs
        // counter-clockwise from the one to the other, as a triangle's corner does.
        let mut fans: Vec<(u32, [Point; 2])> = Vec::new();
        for &t in &found {
            let Some(i) = corner(t) else { continue };
            let (fan, v, adj) = (self.fan(t, i), self.tris[t as usize], self.adj[t as usize]);
            let k = match fans.iter().position(|f| f.0 == fan) {
                Some(k) => k,
                None => {
                    fans.push((fan, [p, p]));
                    fans.len() - 1
                }
            };
            if adj[i] == NONE {
                fans[k].1[0] = self.points[v[(i + 1) % 3] as usize];
            }
            if adj[(i + 2) % 3] == NONE {
                fans[k].1[1] = self.points[v[(i + 2) % 3] as usize];
            }
        }
        // (A fan with a wall missing is closed round p: p is no pinch.)
        if fans.len() < 2 || fans.iter().any(|f| f.1.contains(&p)) {
            return found;
        }
        let sectors: Vec<[Point; 2]> = fans.iter().map(|f| f.1).collect();
        if let Some(k) = crate::geom::pinch_sector(p, &sectors) {
            found.retain(|&t| corner(t).is_none_or(|i| self.fan(t, i) == fans[k].0));
        }
        found
    }

    /// The convex faces ([`faces`]) an end at `p` stands in ([`NavMesh::locate_end`]), each
    /// once.
    fn locate_faces(&self, p: Point) -> Vec<u32> {
        let mut out: Vec<u32> = (self.locate_end(p).iter())
            .map(|&t| self.faces.of_tri[t as usize])
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }

    /// Whether `p` lies strictly inside a free triangle (exact): then it is on no ring's
    /// edge and inside no blocked region, which a caller may take as "free floor" without
    /// testing every ring (the planner's nudge of a map's ends does).
    pub fn strictly_free(&self, p: Point) -> bool {
        let ccw = |a, b| orient(a, b, p) == Orientation::CounterClockwise;
        (self.grid.candidates(p).iter()).any(|&t| {
            if t as usize >= self.tris.len() {
                return false;
            }
            let [a, b, c] = self.corners(t);
            ccw(a, b) && ccw(b, c) && ccw(c, a)
        })
    }

    /// For each free triangle, whether it is joined to one of `from` across free edges
    /// (a flood: a pinch is a vertex, never crossed).
    pub fn component(&self, from: &[u32]) -> Vec<bool> {
        let mut seen = vec![false; self.tris.len()];
        let mut stack: Vec<u32> = from.to_vec();
        for &t in from {
            seen[t as usize] = true;
        }
        while let Some(t) = stack.pop() {
            for &x in &self.adj[t as usize] {
                if x != NONE && !seen[x as usize / 3] {
                    seen[x as usize / 3] = true;
                    stack.push(x / 3);
                }
            }
        }
        seen
    }

    /// The area of the free triangles `part` marks (a [`NavMesh::component`]): how much
    /// free floor a region holds (the planner's reason names the end in the smaller one).
    pub fn area_of(&self, part: &[bool]) -> f64 {
        (0..self.tris.len() as u32)
            .filter(|&t| part[t as usize])
            .map(|t| signed_area2(&self.corners(t)).abs() / 2.0)
            .sum()
    }

    /// Whether triangle `t`'s closed area holds `p`.
    pub fn holds(&self, t: u32, p: Point) -> bool {
        let [a, b, c] = self.corners(t);
        orient(a, b, p) != Orientation::Clockwise
            && orient(b, c, p) != Orientation::Clockwise
            && orient(c, a, p) != Orientation::Clockwise
    }

    /// Triangle `t`'s three vertices.
    #[inline]
    pub fn corners(&self, t: u32) -> [Point; 3] {
        // (Not `map`: in the wasm, built for size, an array's `map` stays a call.)
        let [a, b, c] = self.tris[t as usize];
        let p = &self.points;
        [p[a as usize], p[b as usize], p[c as usize]]
    }

    /// The fan that corner `i` of triangle `t` belongs to (see [`NavMesh::sector`]).
    pub fn fan(&self, t: u32, i: usize) -> u32 {
        self.sector[3 * t as usize + i]
    }
}

/// Three vertex or neighbour indices of a triangle.
type Tri = [u32; 3];

/// The rings' edges whose winding step is not 0 (the walls), as (low, high) vertex ids in
/// order, each with its step: the winding left of low → high less right; and where each
/// low id's edges start (a vertex has a few).
#[derive(Debug, Clone)]
struct Steps {
    edges: Vec<[u32; 2]>,
    step: Vec<i32>,
    start: Vec<u32>,
}

impl Steps {
    /// The steps summed per edge from each ring edge's own (`raw`), over `vertices` ids.
    fn new(mut raw: Vec<([u32; 2], i32)>, vertices: usize) -> Steps {
        sort_pairs_by(&mut raw, vertices, |e| e.0);
        let (mut edges, mut step): (Vec<[u32; 2]>, Vec<i32>) = (Vec::new(), Vec::new());
        for (e, d) in raw {
            match (edges.last(), step.last_mut()) {
                (Some(&last), Some(sum)) if last == e => *sum += d,
                _ => {
                    edges.push(e);
                    step.push(d);
                }
            }
        }
        let mut keep = step.iter().map(|&d| d != 0);
        edges.retain(|_| keep.next().unwrap_or(false));
        step.retain(|&d| d != 0);
        let mut start = vec![0u32; vertices + 1];
        for e in &edges {
            start[e[0] as usize + 1] += 1;
        }
        for i in 1..start.len() {
            start[i] += start[i - 1];
        }
        Steps { edges, step, start }
    }

    /// The step of edge (a, b), a < b (`None`: not a wall).
    fn get(&self, a: u32, b: u32) -> Option<i32> {
        let (from, to) = (self.start[a as usize], self.start[a as usize + 1]);
        (from as usize..to as usize)
            .find(|&k| self.edges[k][1] == b)
            .map(|k| self.step[k])
    }
}

/// Sort vertex-id pairs `[a, b]` (ids below `n`) into (a, b) order, stably.
fn sort_pairs(v: &mut [[usize; 2]], n: usize) {
    sort_pairs_by(v, n, |w| [w[0] as u32, w[1] as u32]);
}

/// Sort `v` stably by its pairs `pair` of vertex ids below `n`, in (a, b) order, by the
/// one stable f64-key sort: one pass keyed `a n + b` where that is exact (n² ≤ 2^53, any
/// mesh that fits in memory), else two (by b, then by a).
fn sort_pairs_by<T>(v: &mut [T], n: usize, pair: impl Fn(&T) -> [u32; 2]) {
    let n = n as f64;
    if n * n <= 9_007_199_254_740_992.0 {
        crate::geom::sort_by_f64_key(v, |x| {
            let [a, b] = pair(x);
            f64::from(a) * n + f64::from(b)
        });
    } else {
        crate::geom::sort_by_f64_key(v, |x| f64::from(pair(x)[1]));
        crate::geom::sort_by_f64_key(v, |x| f64::from(pair(x)[0]));
    }
}

/// Each point's vertex, by its coordinates' bits.
type VertexIndex = HashMap<(u64, u64), u32, std::hash::BuildHasherDefault<BitsHasher>>;

/// Hashes a point's two coordinates' bits for [`Vertices`], cheaper than the std default
/// (SipHash, made to resist chosen keys, which a map's corners are not), mixed so that the
/// low bits, all zero in a map's whole and half coordinates, do not alone pick buckets.
#[derive(Default)]
struct BitsHasher(u64);

impl std::hash::Hasher for BitsHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }
    fn write_u64(&mut self, x: u64) {
        // MurmurHash3's 64-bit finaliser of the state and the word.
        let mut h = self.0 ^ x;
        h = (h ^ (h >> 33)).wrapping_mul(0xff51_afd7_ed55_8ccd);
        h = (h ^ (h >> 33)).wrapping_mul(0xc4ce_b9fe_1a85_ec53);
        self.0 = h ^ (h >> 33);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

/// The mesh's vertices, each point once, and where each first came from.
#[derive(Default)]
struct Vertices {
    index: VertexIndex,
    points: Vec<Point>,
    first: Vec<u32>,
}

impl Vertices {
    fn id(&mut self, p: Point, at: u32) -> u32 {
        let (points, first) = (&mut self.points, &mut self.first);
        let v = *self
            .index
            .entry((p.x.to_bits(), p.y.to_bits()))
            .or_insert_with(|| {
                points.push(p);
                first.push(at);
                points.len() as u32 - 1
            });
        if first[v as usize] == NONE {
            first[v as usize] = at;
        }
        v
    }
}

fn corners(b: Bbox) -> [Point; 4] {
    [
        Point::new(b.min_x, b.min_y),
        Point::new(b.max_x, b.min_y),
        Point::new(b.max_x, b.max_y),
        Point::new(b.min_x, b.max_y),
    ]
}

/// Where the open segment a–b crosses the edge of `world`, in order from a: exact where
/// the segment is square to the side it crosses, else rounded along that side (a band's
/// arc, or a side a rounding ulp off square). The rounding is harmless: where a ring's
/// edge crosses the box's wall the free region has a convex corner, which no shortest
/// path bends at or passes, so moving it along the wall by an ulp moves no path.
fn crossings(a: Point, b: Point, world: Bbox) -> Vec<Point> {
    let mut out: Vec<(f64, Point)> = Vec::new();
    let across = |u: f64, w: f64, c: f64| (u < c && w > c) || (u > c && w < c);
    // The coordinate along the side at parameter t, kept within the segment's span.
    let along = |u: f64, w: f64, t: f64| (u + t * (w - u)).clamp(u.min(w), u.max(w));
    for x in [world.min_x, world.max_x] {
        if across(a.x, b.x, x) {
            let t = (x - a.x) / (b.x - a.x);
            let y = along(a.y, b.y, t);
            if y >= world.min_y && y <= world.max_y {
                out.push((t, Point::new(x, y)));
            }
        }
    }
    for y in [world.min_y, world.max_y] {
        if across(a.y, b.y, y) {
            let t = (y - a.y) / (b.y - a.y);
            let x = along(a.x, b.x, t);
            if x >= world.min_x && x <= world.max_x {
                out.push((t, Point::new(x, y)));
            }
        }
    }
    crate::geom::sort_by_f64_key(&mut out, |c| c.0);
    out.into_iter().map(|(_, p)| p).collect()
}

/// The box's sides as walls, cut at every vertex on them.
fn box_sides(points: &[Point], w: Bbox) -> Vec<[usize; 2]> {
    let mut sides: [Vec<(f64, usize)>; 4] = Default::default();
    for (i, p) in points.iter().enumerate() {
        let (in_x, in_y) = (
            p.x >= w.min_x && p.x <= w.max_x,
            p.y >= w.min_y && p.y <= w.max_y,
        );
        if in_x && p.y == w.min_y {
            sides[0].push((p.x, i));
        }
        if in_x && p.y == w.max_y {
            sides[1].push((p.x, i));
        }
        if in_y && p.x == w.min_x {
            sides[2].push((p.y, i));
        }
        if in_y && p.x == w.max_x {
            sides[3].push((p.y, i));
        }
    }
    let mut out = Vec::new();
    for mut side in sides {
        crate::geom::sort_by_f64_key(&mut side, |p| p.0);
        for pair in side.windows(2) {
            let (a, b) = (pair[0].1, pair[1].1);
            out.push([a.min(b), a.max(b)]);
        }
    }
    out
}

/// The triangulation's free triangles and their adjacency: each triangle's winding number
/// by a flood from the outer box's hull (0) across every edge, adding the rings' steps;
/// free where it is 0 inside `world`. `None` when the windings disagree (rings not closed).
fn free_triangles(
    cdt: &cdt::Triangulation,
    delta: &Steps,
    points: &[Point],
    world: Bbox,
) -> Option<(Vec<Tri>, Vec<Tri>)> {
    let (tri, across) = (&cdt.tris, &cdt.across);
    let n = tri.len();
    // Each edge's winding step, and a hull triangle (next to the outer box: winding 0).
    let mut step = vec![[0i32; 3]; n];
    let mut seed = None;
    for t in 0..n {
        for i in 0..3 {
            let (a, b) = (tri[t][i], tri[t][(i + 1) % 3]);
            if let Some(d) = delta.get(a.min(b), a.max(b)) {
                // The triangle is left of a → b: the right side winds less by this.
                step[t][i] = if a < b { d } else { -d };
            }
            if across[t][i] == NONE {
                seed = Some(t);
            }
        }
    }
    let mut wind = vec![i32::MIN; n];
    let seed = seed?;
    wind[seed] = 0;
    let mut stack = vec![seed];
    while let Some(t) = stack.pop() {
        for i in 0..3 {
            let x = across[t][i];
            if x == NONE {
                continue;
            }
            let (u, w) = (x as usize / 3, wind[t] - step[t][i]);
            if wind[u] == i32::MIN {
                wind[u] = w;
                stack.push(u);
            } else if wind[u] != w {
                return None;
            }
        }
    }
    let mut new_id = vec![NONE; n];
    let mut tris = Vec::new();
    for t in 0..n {
        let c = tri[t].map(|v| points[v as usize]);
        let centre = Point::new(
            (c[0].x + c[1].x + c[2].x) / 3.0,
            (c[0].y + c[1].y + c[2].y) / 3.0,
        );
        if wind[t] == 0 && world.contains(centre) {
            new_id[t] = tris.len() as u32;
            tris.push(tri[t]);
        }
    }
    let mut adj = vec![[NONE; 3]; tris.len()];
    for t in 0..n {
        if new_id[t] == NONE {
            continue;
        }
        for i in 0..3 {
            let x = across[t][i];
            if x != NONE && new_id[x as usize / 3] != NONE {
                adj[new_id[t] as usize][i] = 3 * new_id[x as usize / 3] + x % 3;
            }
        }
    }
    Some((tris, adj))
}

/// Each corner's fan and whether the fan is open (see [`NavMesh::sector`] and
/// [`NavMesh::open`]): corners of one vertex joined across free edges, found by a walk
/// round the vertex from a corner not yet seen, one way until a wall or back to the corner
/// (a closed fan), then, from a wall, the other way to the next wall. A fan is named by
/// its least corner.
fn fans(adj: &[Tri]) -> (Vec<u32>, Vec<bool>) {
    let m = 3 * adj.len();
    let (mut sector, mut open) = (vec![NONE; m], vec![false; m]);
    let mut fan: Vec<u32> = Vec::new();
    for c in 0..m as u32 {
        if sector[c as usize] == NONE {
            fan_of(adj, c, &mut fan, &mut sector, &mut open);
        }
    }
    (sector, open)
}

/// The fan of corner `c` (see [`fans`]) into `sector` and `open`, its corners left in
/// `fan` (an edit redoes the fans round the triangles it changed with this).
fn fan_of(adj: &[Tri], c: u32, fan: &mut Vec<u32>, sector: &mut [u32], open: &mut [bool]) {
    fan.clear();
    fan.push(c);
    // Across edge i of t (v_i → v_{i+1}) into u's edge j (v_{i+1} → v_i): the corner
    // at v_i is u's (j + 1) % 3. Round a vertex the corners form a cycle or a path.
    let mut at = c;
    let wall = loop {
        let x = adj[at as usize / 3][at as usize % 3];
        if x == NONE {
            break true;
        }
        at = 3 * (x / 3) + (x % 3 + 1) % 3;
        if at == c {
            break false;
        }
        fan.push(at);
    };
    if wall {
        // The other way: across edge i + 2 (v_{i+2} → v_i) into u's edge j
        // (v_i → v_{i+2}): the corner at v_i is u's j.
        let mut at = c;
        loop {
            let x = adj[at as usize / 3][(at as usize % 3 + 2) % 3];
            if x == NONE {
                break;
            }
            at = x;
            fan.push(at);
        }
    }
    let name = fan.iter().copied().min().unwrap_or(c);
    for &f in fan.iter() {
        (sector[f as usize], open[f as usize]) = (name, wall);
    }
}

/// A bucket grid over the box: each cell lists the triangles whose bounding box meets it.
#[derive(Debug, Clone, Default)]
struct Locator {
    origin: Point,
    cell: f64,
    cols: usize,
    rows: usize,
    start: Vec<u32>,
    items: Vec<u32>,
    /// The triangles an edit made or renumbered since the grid was made that meet a
    /// cell ([`Locator::add`]): `extra[extra_at[cell]]` ([`NONE`]: none; `extra_at` is
    /// empty before the first edit). (The cells' first lists may then name triangles gone
    /// or renumbered, and ids past the mesh's: every caller tests a candidate exactly.)
    extra_at: Vec<u32>,
    extra: Vec<Vec<u32>>,
}

impl Locator {
    fn new(points: &[Point], tris: &[[u32; 3]], world: Bbox) -> Locator {
        let (w, h) = (world.max_x - world.min_x, world.max_y - world.min_y);
        let cells = (tris.len() / 2).clamp(1, 1 << 20) as f64;
        let cell = ((w * h / cells).sqrt())
            .max(w.max(h) / 1024.0)
            .max(f64::MIN_POSITIVE);
        let cols = ((w / cell).ceil() as usize).max(1);
        let rows = ((h / cell).ceil() as usize).max(1);
        let mut g = Locator {
            origin: Point::new(world.min_x, world.min_y),
            cell,
            cols,
            rows,
            start: vec![0; cols * rows + 1],
            items: Vec::new(),
            extra_at: Vec::new(),
            extra: Vec::new(),
        };
        // Two passes: count, then fill (one flat array); each span found once.
        let spans: Vec<_> = tris.iter().map(|t| g.span(points, t)).collect();
        for &(c0, r0, c1, r1) in &spans {
            for r in r0..=r1 {
                for c in c0..=c1 {
                    g.start[r * cols + c + 1] += 1;
                }
            }
        }
        for k in 1..g.start.len() {
            g.start[k] += g.start[k - 1];
        }
        let mut fill = g.start.clone();
        g.items = vec![0; *g.start.last().unwrap_or(&0) as usize];
        for (ti, &(c0, r0, c1, r1)) in spans.iter().enumerate() {
            for r in r0..=r1 {
                for c in c0..=c1 {
                    let k = r * cols + c;
                    g.items[fill[k] as usize] = ti as u32;
                    fill[k] += 1;
                }
            }
        }
        g
    }

    /// The cells (columns c0..=c1, rows r0..=r1) triangle `t`'s bounding box meets.
    fn span(&self, points: &[Point], t: &Tri) -> (usize, usize, usize, usize) {
        let b = Bbox::of(&t.map(|v| points[v as usize]));
        let (c0, r0) = self.cell_of(Point::new(b.min_x, b.min_y));
        let (c1, r1) = self.cell_of(Point::new(b.max_x, b.max_y));
        (c0, r0, c1, r1)
    }

    /// List free triangle `t` (of `tris`, made or renumbered by an edit) in the cells its
    /// box meets; a cell's extra entries that no longer meet it (or are past `tris`) go.
    fn add(&mut self, points: &[Point], tris: &[Tri], t: u32) {
        if self.extra_at.is_empty() {
            self.extra_at = vec![NONE; self.cols * self.rows];
        }
        let (c0, r0, c1, r1) = self.span(points, &tris[t as usize]);
        for r in r0..=r1 {
            for c in c0..=c1 {
                let k = r * self.cols + c;
                if self.extra_at[k] == NONE {
                    self.extra_at[k] = self.extra.len() as u32;
                    self.extra.push(Vec::new());
                }
                let mut kept = std::mem::take(&mut self.extra[self.extra_at[k] as usize]);
                kept.retain(|&u| {
                    (u as usize) < tris.len() && u != t && {
                        let (a0, b0, a1, b1) = self.span(points, &tris[u as usize]);
                        (a0..=a1).contains(&c) && (b0..=b1).contains(&r)
                    }
                });
                kept.push(t);
                self.extra[self.extra_at[k] as usize] = kept;
            }
        }
    }

    fn cell_of(&self, p: Point) -> (usize, usize) {
        let c = ((p.x - self.origin.x) / self.cell).floor().max(0.0) as usize;
        let r = ((p.y - self.origin.y) / self.cell).floor().max(0.0) as usize;
        (c.min(self.cols - 1), r.min(self.rows - 1))
    }

    /// The triangles listed in `p`'s cell: every free triangle whose closed area holds `p`
    /// is among them, in increasing order. (A triangle is listed in the cells from its
    /// box's low corner's to its high corner's, and [`Locator::cell_of`] is monotone in
    /// each coordinate, rounding included, so a point of the box falls in one of them:
    /// no neighbouring cell is needed, even on a cell's edge.)
    fn candidates(&self, p: Point) -> Vec<u32> {
        if (self.items.is_empty() && self.extra.is_empty()) || !p.x.is_finite() || !p.y.is_finite()
        {
            return Vec::new();
        }
        let (c, r) = self.cell_of(p);
        let k = r * self.cols + c;
        let mut out = self.items[self.start[k] as usize..self.start[k + 1] as usize].to_vec();
        if let Some(&e) = self.extra_at.get(k).filter(|&&e| e != NONE) {
            out.extend_from_slice(&self.extra[e as usize]);
            out.sort_unstable();
            out.dedup();
        }
        out
    }
}
