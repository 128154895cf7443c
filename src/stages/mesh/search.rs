//! The interval search over a [`NavMesh`] (Polyanya, Cui, Harabor & Grastien, IJCAI
//! 2017). A search node is a root (the start, or a mesh vertex the path bends at) and an
//! interval of one triangle edge seen from it, with the triangle beyond; its successors
//! are the parts of that triangle's other edges the interval's rays reach (observable:
//! same root) and, where an interval ends at a corner (a vertex with a wall in its fan),
//! the parts behind it (non-observable: that vertex the new root). g is the length to the
//! root, h the length from the root through the interval to the goal (the goal mirrored in
//! the interval's line when it is on the root's side). A vertex is a root once per fan
//! ([`NavMesh::fan`]): a node whose root reached that fan later than the best is dropped
//! (root-level pruning); a node with one successor is expanded at once (intermediate
//! pruning), and a triangle with no way on that holds no goal is never entered.
//!
//! Exact: every interval end lies on a ray from the root through a mesh vertex (the
//! start's triangle's edges end at vertices, and a cut end stays on the ray that cut it),
//! so each end keeps that ray as two input points and every side test is the kernel's
//! exact [`orient`] on them; the computed crossing is only used for h and the path.

use super::{NavMesh, NONE};
use crate::geom::{orient, Orientation, Point};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// A shortest path over the mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshPath {
    /// Start, the vertices it bends at, goal.
    pub points: Vec<Point>,
    /// For each bend (points without the ends), its mesh vertex.
    pub vertices: Vec<u32>,
    /// Its length (the sum of its segments' lengths).
    pub length: f64,
    /// Search nodes expanded.
    pub expanded: usize,
}

/// The roots a search made: each vertex (or the start, [`NONE`]), the root before it, its
/// g and its fan ([`NONE`] for the start).
struct Root {
    vertex: u32,
    at: Point,
    parent: u32,
    g: f64,
    fan: u32,
}

/// An interval's end: where it is, and the ray it lies on (from the point of root `from`
/// through vertex `through`, the end at or past it); `on_vertex` when it is that vertex.
#[derive(Clone, Copy)]
struct End {
    at: Point,
    from: u32,
    through: u32,
    on_vertex: bool,
}

/// A search node: root, the triangle entered and the interval on its entering edge
/// (`edge`: its index in the triangle, from P = corner `edge` to Q = the next corner;
/// `ip` is the interval's end nearer P, `iq` the one nearer Q).
#[derive(Clone, Copy)]
struct Node {
    root: u32,
    tri: u32,
    edge: u8,
    ip: End,
    iq: End,
}

/// A heap entry: f (then larger g first), the node or the goal (`node == NONE`: `root`
/// reaches the goal directly).
#[derive(Clone, Copy, PartialEq)]
struct Entry {
    f: f64,
    g: f64,
    node: u32,
    root: u32,
}

impl Eq for Entry {}
impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.total_cmp(&self.f).then(self.g.total_cmp(&o.g))
    }
}
impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// Root-level pruning's slack: a root no longer than the best by this (relative) is kept.
const SLACK: f64 = 1e-12;

/// The shortest path from `start` to `goal` over the free triangles of `mesh`, `None`
/// when none joins them (or either is not in a free triangle).
pub fn search(mesh: &NavMesh, start: Point, goal: Point) -> Option<MeshPath> {
    match search_within(mesh, start, goal, usize::MAX) {
        Searched::Found(p) => Some(p),
        _ => None,
    }
}

/// What [`search_within`] found.
#[derive(Debug, Clone, PartialEq)]
pub enum Searched {
    /// The shortest path.
    Found(MeshPath),
    /// No path joins the ends (or one is not in a free triangle), after this many nodes.
    NoPath(usize),
    /// The search expanded more nodes than it was allowed (this many): not known.
    Capped(usize),
}

/// [`search`], stopping once it has expanded more than `max_expanded` search nodes (the
/// planner's work cap on the mesh).
pub fn search_within(mesh: &NavMesh, start: Point, goal: Point, max_expanded: usize) -> Searched {
    let starts = mesh.locate(start);
    let goals = mesh.locate(goal);
    if starts.is_empty() || goals.is_empty() {
        return Searched::NoPath(0);
    }
    if starts.iter().any(|t| goals.contains(t)) {
        return Searched::Found(MeshPath {
            points: vec![start, goal],
            vertices: Vec::new(),
            length: (goal - start).norm(),
            expanded: 0,
        });
    }
    // The last search's buffers, cleared: no allocation or fill that follows the map.
    let mut scratch = SCRATCH.with(|s| s.take());
    scratch.begin(mesh.sector.len());
    let mut s = Search {
        mesh,
        goal,
        goals,
        scratch,
        expanded: 0,
    };
    let found = s.run(start, &starts, max_expanded);
    SCRATCH.with(|k| k.replace(s.scratch));
    found
}

thread_local! {
    /// One search's buffers, kept for the next (a query on a kept mesh allocates nothing
    /// in proportion to the map: `best` is reset by a generation stamp, not a fill).
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::default();
}

/// A search's working storage (see [`SCRATCH`]).
#[derive(Default)]
struct Scratch {
    roots: Vec<Root>,
    nodes: Vec<Node>,
    heap: BinaryHeap<Entry>,
    /// The successors of the node being expanded, not yet queued.
    next: Vec<Node>,
    /// The best g each fan's vertex was made a root with, where `stamp` is this search's.
    best: Vec<f64>,
    stamp: Vec<u32>,
    generation: u32,
}

impl Scratch {
    /// Ready for a search over a mesh of `fans` corners.
    fn begin(&mut self, fans: usize) {
        self.roots.clear();
        self.nodes.clear();
        self.heap.clear();
        self.next.clear();
        if self.best.len() < fans {
            self.best.resize(fans, f64::INFINITY);
            self.stamp.resize(fans, 0);
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.stamp.fill(0);
            self.generation = 1;
        }
    }

    /// The best g fan `f`'s vertex was a root with in this search (∞: not yet).
    fn best(&self, f: u32) -> f64 {
        if self.stamp[f as usize] == self.generation {
            self.best[f as usize]
        } else {
            f64::INFINITY
        }
    }

    fn set_best(&mut self, f: u32, g: f64) {
        self.stamp[f as usize] = self.generation;
        self.best[f as usize] = g;
    }
}

struct Search<'a> {
    mesh: &'a NavMesh,
    goal: Point,
    goals: Vec<u32>,
    scratch: Scratch,
    expanded: usize,
}

use Orientation::{Clockwise as Cw, Collinear as Co, CounterClockwise as Ccw};

impl Search<'_> {
    /// The search proper, from `start` in its triangles `starts`.
    fn run(&mut self, start: Point, starts: &[u32], max_expanded: usize) -> Searched {
        let mesh = self.mesh;
        self.scratch.roots.push(Root {
            vertex: NONE,
            at: start,
            parent: NONE,
            g: 0.0,
            fan: NONE,
        });
        for &t in starts {
            let tri = mesh.tris[t as usize];
            for i in 0..3 {
                let (p, q) = (tri[i], tri[(i + 1) % 3]);
                if orient(mesh.points[p as usize], mesh.points[q as usize], start)
                    == Orientation::Collinear
                {
                    continue; // The start is on this edge: the triangle beyond holds it too.
                }
                let (x, y) = (self.vertex(0, p), self.vertex(0, q));
                self.push_across(0, t, i, x, y);
            }
        }
        self.flush();
        while let Some(e) = self.scratch.heap.pop() {
            if e.node == NONE {
                return Searched::Found(self.path(e.root));
            }
            let mut n = self.scratch.nodes[e.node as usize];
            loop {
                let root = &self.scratch.roots[n.root as usize];
                if root.fan != NONE && root.g > self.scratch.best(root.fan) * (1.0 + SLACK) {
                    break; // A cheaper way to this fan's vertex was found since.
                }
                self.expanded += 1;
                if self.expanded > max_expanded {
                    return Searched::Capped(self.expanded);
                }
                self.expand(n);
                // Intermediate pruning: a lone successor is expanded now, not queued.
                match self.scratch.next.as_slice() {
                    [one] if !self.goals.contains(&one.tri) => {
                        n = *one;
                        self.scratch.next.clear();
                    }
                    _ => {
                        self.flush();
                        break;
                    }
                }
            }
        }
        Searched::NoPath(self.expanded)
    }

    fn path(&self, mut r: u32) -> MeshPath {
        let mut points = vec![self.goal];
        let mut vertices = Vec::new();
        while r != NONE {
            let root = &self.scratch.roots[r as usize];
            points.push(root.at);
            if root.vertex != NONE {
                vertices.push(root.vertex);
            }
            r = root.parent;
        }
        points.reverse();
        vertices.reverse();
        let length = points.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        MeshPath {
            points,
            vertices,
            length,
            expanded: self.expanded,
        }
    }

    /// Vertex `v` as an interval's end seen from root `r`.
    fn vertex(&self, r: u32, v: u32) -> End {
        End {
            at: self.mesh.points[v as usize],
            from: r,
            through: v,
            on_vertex: true,
        }
    }

    /// The side of `e`'s ray that `z` is on (exact).
    fn side(&self, e: &End, z: Point) -> Orientation {
        orient(
            self.scratch.roots[e.from as usize].at,
            self.mesh.points[e.through as usize],
            z,
        )
    }

    /// Where `e`'s ray meets the segment from vertex `x` to vertex `y` (which it crosses
    /// or touches): a vertex when the ray passes through it (exact), else the crossing.
    fn hit(&self, e: &End, x: u32, y: u32) -> End {
        let (px, py) = (self.mesh.points[x as usize], self.mesh.points[y as usize]);
        if self.side(e, px) == Co {
            return self.vertex(e.from, x);
        }
        if self.side(e, py) == Co {
            return self.vertex(e.from, y);
        }
        let a = self.scratch.roots[e.from as usize].at;
        let dir = self.mesh.points[e.through as usize] - a;
        let den = (py - px).perp(&dir);
        if den == 0.0 {
            return self.vertex(e.from, y); // Parallel: not called so (it crosses).
        }
        let s = ((a - px).perp(&dir) / den).clamp(0.0, 1.0);
        End {
            at: px + (py - px) * s,
            on_vertex: false,
            ..*e
        }
    }

    /// Queue the node seen from root `r` through the part [x, y] of edge `i` of triangle
    /// `t` (x nearer the edge's start), into the triangle beyond it: not when that is a
    /// wall, the part is one vertex, or the triangle beyond is a dead end (its other two
    /// sides walls) without the goal.
    fn push_across(&mut self, r: u32, t: u32, i: usize, x: End, y: End) {
        if x.on_vertex && y.on_vertex && x.through == y.through {
            return;
        }
        let a = self.mesh.adj[t as usize][i];
        if a == NONE {
            return;
        }
        let (u, j) = (a / 3, (a % 3) as usize);
        let row = self.mesh.adj[u as usize];
        if row[(j + 1) % 3] == NONE && row[(j + 2) % 3] == NONE && !self.goals.contains(&u) {
            return;
        }
        // Beyond, the edge runs the other way: P' is this edge's end, so ip' = y.
        self.scratch.next.push(Node {
            root: r,
            tri: u,
            edge: j as u8,
            ip: y,
            iq: x,
        });
    }

    /// Move the successors in `next` to the heap.
    fn flush(&mut self) {
        for k in 0..self.scratch.next.len() {
            let n = self.scratch.next[k];
            let root = &self.scratch.roots[n.root as usize];
            let f = root.g + self.h(root.at, n.ip.at, n.iq.at);
            self.scratch.nodes.push(n);
            self.scratch.heap.push(Entry {
                f,
                g: root.g,
                node: self.scratch.nodes.len() as u32 - 1,
                root: n.root,
            });
        }
        self.scratch.next.clear();
    }

    /// A new root at corner `c` of triangle `t` (reached from root `r`), or `None` when
    /// that vertex's fan has no wall (a path never bends there) or was reached more
    /// cheaply before.
    fn new_root(&mut self, r: u32, t: u32, c: usize) -> Option<u32> {
        let slot = 3 * t as usize + c;
        if !self.mesh.open[slot] {
            return None;
        }
        let v = self.mesh.tris[t as usize][c];
        let at = self.mesh.points[v as usize];
        let from = &self.scratch.roots[r as usize];
        let g = from.g + (at - from.at).norm();
        let fan = self.mesh.sector[slot];
        let best = self.scratch.best(fan);
        if g > best * (1.0 + SLACK) {
            return None;
        }
        self.scratch.set_best(fan, best.min(g));
        self.scratch.roots.push(Root {
            vertex: v,
            at,
            parent: r,
            g,
            fan,
        });
        Some(self.scratch.roots.len() as u32 - 1)
    }

    /// h: the length from `root` through the interval [a, b] to the goal.
    fn h(&self, root: Point, a: Point, b: Point) -> f64 {
        let g = self.goal;
        let ro = orient(a, b, root);
        if ro == Co {
            return (g - root).norm();
        }
        // The goal on the root's side of the line: its mirror image.
        let g = if orient(a, b, g) == ro {
            let d = b - a;
            let n = crate::geom::Vector::new(-d.y, d.x);
            g - n * (2.0 * (g - a).dot(&n) / n.dot(&n))
        } else {
            g
        };
        let (oa, ob) = (orient(root, a, g), orient(root, b, g));
        if oa != ob || oa == Co {
            (g - root).norm()
        } else {
            ((a - root).norm() + (g - a).norm()).min((b - root).norm() + (g - b).norm())
        }
    }

    fn expand(&mut self, n: Node) {
        let mesh = self.mesh;
        let (t, k) = (n.tri, n.edge as usize);
        let tri = mesh.tris[t as usize];
        let (kq, ko) = ((k + 1) % 3, (k + 2) % 3);
        let [vp, vq, vo] = [tri[k], tri[kq], tri[ko]];
        let [p, q, o] = [vp, vq, vo].map(|v| mesh.points[v as usize]);
        let root = n.root;
        let r = self.scratch.roots[root as usize].at;
        // Edge Q–O is the triangle's edge kq, O–P its edge ko.
        let (eqo, eop) = (kq, ko);
        if orient(p, q, r) == Co {
            // A root on the entering edge is a corner of this triangle: all of it is seen.
            if r == p || r == q {
                if self.goals.contains(&t) {
                    self.goal_via(root);
                }
                let [xq, xo, xp] = [vq, vo, vp].map(|v| self.vertex(root, v));
                self.push_across(root, t, eqo, xq, xo);
                self.push_across(root, t, eop, xo, xp);
            }
            return;
        }
        let (ip, iq) = (n.ip, n.iq);
        let (at_p, at_q) = (
            ip.on_vertex && ip.through == vp,
            iq.on_vertex && iq.through == vq,
        );
        if self.goals.contains(&t) {
            let (gp, gq) = (self.side(&ip, self.goal), self.side(&iq, self.goal));
            if gp != Ccw && gq != Cw {
                self.goal_via(root);
            } else if gp == Ccw && at_p {
                if let Some(nr) = self.new_root(root, t, k) {
                    self.goal_via(nr);
                }
            } else if gq == Cw && at_q {
                if let Some(nr) = self.new_root(root, t, kq) {
                    self.goal_via(nr);
                }
            }
        }
        let (op, oq) = (self.side(&ip, o), self.side(&iq, o));
        let xo = self.vertex(root, vo);
        // Where the rays through ip and iq leave the triangle: on Q–O, at O, or on O–P.
        let xp = match op {
            Cw => self.hit(&ip, vo, vp),
            Co => xo,
            Ccw => self.hit(&ip, vq, vo),
        };
        let xq = match oq {
            Ccw => self.hit(&iq, vq, vo),
            Co => xo,
            Cw => self.hit(&iq, vo, vp),
        };
        // Observable: the boundary from xq to xp (walking Q → O → P).
        match (oq, op) {
            (Ccw, Ccw) => self.push_across(root, t, eqo, xq, xp),
            (Cw, Cw) => self.push_across(root, t, eop, xq, xp),
            (Cw, Ccw) => {} // An empty cone.
            _ => {
                if oq == Ccw {
                    self.push_across(root, t, eqo, xq, xo);
                }
                if op == Cw {
                    self.push_across(root, t, eop, xo, xp);
                }
            }
        }
        // A cone's side through O needs no root there: past O on the cone's side is seen
        // through [xq, O] or [O, xp] (and behind O from their ends, if it is a corner); on
        // the far side the node beyond that side's ray (the same ray) does the same.
        // Non-observable: behind an interval's end at a corner, with that corner the root
        // (the ray through it cuts the triangle at xp or xq, or runs along O–P / Q–O).
        if at_p {
            if let Some(nr) = self.new_root(root, t, k) {
                let [xo, xp0] = [vo, vp].map(|v| self.vertex(nr, v));
                match op {
                    Ccw => {
                        self.push_across(nr, t, eqo, xp, xo);
                        self.push_across(nr, t, eop, xo, xp0);
                    }
                    Co => self.push_across(nr, t, eop, xo, xp0),
                    Cw => self.push_across(nr, t, eop, xp, xp0),
                }
            }
        }
        if at_q {
            if let Some(nr) = self.new_root(root, t, kq) {
                let [xq0, xo] = [vq, vo].map(|v| self.vertex(nr, v));
                match oq {
                    Cw => {
                        self.push_across(nr, t, eqo, xq0, xo);
                        self.push_across(nr, t, eop, xo, xq);
                    }
                    Co => self.push_across(nr, t, eqo, xq0, xo),
                    Ccw => self.push_across(nr, t, eqo, xq0, xq),
                }
            }
        }
    }

    /// The goal, seen from root `r`.
    fn goal_via(&mut self, r: u32) {
        let root = &self.scratch.roots[r as usize];
        let f = root.g + (self.goal - root.at).norm();
        self.scratch.heap.push(Entry {
            f,
            g: f,
            node: NONE,
            root: r,
        });
    }
}
