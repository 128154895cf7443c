//! The interval search over a [`NavMesh`] (Polyanya, Cui, Harabor & Grastien, IJCAI
//! 2017). A search node is a root (the start, or a mesh vertex the path bends at) and an
//! interval of one triangle edge seen from it, with the triangle beyond; its successors
//! are the parts of that triangle's other edges the interval's rays reach (observable:
//! same root) and, where an interval ends at a vertex, the parts behind it (non-observable:
//! that vertex the new root). g is the length to the root, h the length from the root
//! through the interval to the goal (the goal mirrored in the interval's line when it is on
//! the root's side). A vertex is a root once per fan ([`NavMesh::fan`]): a node that reaches
//! a fan's vertex later than the best so far is dropped (root-level pruning).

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

/// The roots a search made: each vertex (or the start, [`NONE`]) and the root before it.
struct Root {
    vertex: u32,
    at: Point,
    parent: u32,
}

/// A search node: root, g, the triangle entered and the interval on its entering edge
/// (`edge`: its index in the triangle, from P = corner `edge` to Q = the next corner;
/// `ip` is the interval's end nearer P, `iq` the one nearer Q).
#[derive(Clone, Copy)]
struct Node {
    root: u32,
    g: f64,
    tri: u32,
    edge: u8,
    ip: Point,
    iq: Point,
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

/// The shortest path from `start` to `goal` over the free triangles of `mesh`, `None`
/// when none joins them (or either is not in a free triangle).
pub fn search(mesh: &NavMesh, start: Point, goal: Point) -> Option<MeshPath> {
    let starts = mesh.locate(start);
    let goals = mesh.locate(goal);
    if starts.is_empty() || goals.is_empty() {
        return None;
    }
    if starts.iter().any(|t| goals.contains(t)) {
        return Some(MeshPath {
            points: vec![start, goal],
            vertices: Vec::new(),
            length: (goal - start).norm(),
            expanded: 0,
        });
    }
    let mut s = Search {
        mesh,
        goal,
        goals,
        roots: vec![Root {
            vertex: NONE,
            at: start,
            parent: NONE,
        }],
        nodes: Vec::new(),
        heap: BinaryHeap::new(),
        best: vec![f64::INFINITY; mesh.sector.len()],
    };
    for &t in &starts {
        let [a, b, c] = mesh.corners(t);
        for (i, (p, q)) in [(a, b), (b, c), (c, a)].into_iter().enumerate() {
            if orient(p, q, start) == Orientation::Collinear {
                continue; // The start is on this edge: the triangle beyond holds it too.
            }
            s.push_across(0, 0.0, t, i, p, q);
        }
    }
    let mut expanded = 0;
    while let Some(e) = s.heap.pop() {
        if e.node == NONE {
            return Some(s.path(e.root, expanded));
        }
        expanded += 1;
        s.expand(s.nodes[e.node as usize]);
    }
    None
}

struct Search<'a> {
    mesh: &'a NavMesh,
    goal: Point,
    goals: Vec<u32>,
    roots: Vec<Root>,
    nodes: Vec<Node>,
    heap: BinaryHeap<Entry>,
    /// The best g each fan's vertex was made a root with.
    best: Vec<f64>,
}

impl Search<'_> {
    fn path(&self, mut r: u32, expanded: usize) -> MeshPath {
        let mut points = vec![self.goal];
        let mut vertices = Vec::new();
        while r != NONE {
            let root = &self.roots[r as usize];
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
            expanded,
        }
    }

    /// Push the node seen from root `r` (g `g`) through the part [x, y] of edge `i` of
    /// triangle `t` (x nearer the edge's start), into the triangle beyond it.
    fn push_across(&mut self, r: u32, g: f64, t: u32, i: usize, x: Point, y: Point) {
        if x == y {
            return;
        }
        let a = self.mesh.adj[t as usize][i];
        if a == NONE {
            return;
        }
        // Beyond, the edge runs the other way: P' is this edge's end, so ip' = y.
        let node = Node {
            root: r,
            g,
            tri: a / 3,
            edge: (a % 3) as u8,
            ip: y,
            iq: x,
        };
        let f = g + self.h(self.roots[r as usize].at, y, x);
        self.nodes.push(node);
        self.heap.push(Entry {
            f,
            g,
            node: self.nodes.len() as u32 - 1,
            root: r,
        });
    }

    /// A new root at corner `c` of triangle `t` (reached from root `r` with g `g`), or
    /// `None` when its fan was reached more cheaply before.
    fn new_root(&mut self, r: u32, g: f64, t: u32, c: usize) -> Option<(u32, f64)> {
        let v = self.mesh.tris[t as usize][c];
        let at = self.mesh.points[v as usize];
        let g = g + (at - self.roots[r as usize].at).norm();
        let fan = self.mesh.fan(t, c) as usize;
        if g > self.best[fan] * (1.0 + 1e-12) {
            return None;
        }
        self.best[fan] = self.best[fan].min(g);
        self.roots.push(Root {
            vertex: v,
            at,
            parent: r,
        });
        Some((self.roots.len() as u32 - 1, g))
    }

    /// h: the length from `root` through the interval [a, b] to the goal.
    fn h(&self, root: Point, a: Point, b: Point) -> f64 {
        let g = self.goal;
        let ro = orient(a, b, root);
        if ro == Orientation::Collinear {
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
        if oa != ob || oa == Orientation::Collinear {
            (g - root).norm()
        } else {
            ((a - root).norm() + (g - a).norm()).min((b - root).norm() + (g - b).norm())
        }
    }

    fn expand(&mut self, n: Node) {
        let mesh = self.mesh;
        let (t, k) = (n.tri, n.edge as usize);
        let tri = mesh.tris[t as usize];
        let [p, q, o] = [k, (k + 1) % 3, (k + 2) % 3].map(|i| mesh.points[tri[i] as usize]);
        let r = self.roots[n.root as usize].at;
        use Orientation::{Clockwise as Cw, Collinear as Co, CounterClockwise as Ccw};
        if orient(p, q, r) == Co {
            // A root on the entering edge is a corner of this triangle: all of it is seen.
            if r == p || r == q {
                if self.goals.contains(&t) {
                    self.goal_via(n.root, n.g);
                }
                self.push_across(n.root, n.g, t, (k + 1) % 3, q, o);
                self.push_across(n.root, n.g, t, (k + 2) % 3, o, p);
            }
            return;
        }
        let (ip, iq) = (n.ip, n.iq);
        if self.goals.contains(&t) {
            let (gp, gq) = (orient(r, ip, self.goal), orient(r, iq, self.goal));
            if gp != Ccw && gq != Cw {
                self.goal_via(n.root, n.g);
            } else if gp == Ccw && ip == p {
                if let Some((nr, ng)) = self.new_root(n.root, n.g, t, k) {
                    self.goal_via(nr, ng);
                }
            } else if gq == Cw && iq == q {
                if let Some((nr, ng)) = self.new_root(n.root, n.g, t, (k + 1) % 3) {
                    self.goal_via(nr, ng);
                }
            }
        }
        let (op, oq) = (orient(r, ip, o), orient(r, iq, o));
        let (eqo, eop) = ((k + 1) % 3, (k + 2) % 3);
        // Where the rays through ip and iq leave the triangle: on Q–O, at O, or on O–P.
        let xp = match op {
            Cw => hit(r, ip, o, p),
            Co => o,
            Ccw => hit(r, ip, q, o),
        };
        let xq = match oq {
            Ccw => hit(r, iq, q, o),
            Co => o,
            Cw => hit(r, iq, o, p),
        };
        // Observable: the boundary from xq to xp (walking Q → O → P).
        match (oq, op) {
            (Ccw, Ccw) => self.push_across(n.root, n.g, t, eqo, xq, xp),
            (Cw, Cw) => self.push_across(n.root, n.g, t, eop, xq, xp),
            (Cw, Ccw) => {} // An empty cone (rounding).
            _ => {
                if oq == Ccw {
                    self.push_across(n.root, n.g, t, eqo, xq, o);
                }
                if op == Cw {
                    self.push_across(n.root, n.g, t, eop, o, xp);
                }
            }
        }
        // A ray through O: the fan beyond O, on either side of the ray, is seen from O
        // (a path on through O, or bending there): O a root, turning round it both ways.
        if op == Co || oq == Co {
            if let Some((nr, ng)) = self.new_root(n.root, n.g, t, (k + 2) % 3) {
                self.push_across(nr, ng, t, eop, o, p);
                self.push_across(nr, ng, t, eqo, q, o);
            }
        }
        // A ray along an edge from an interval's end at a vertex: past that edge is seen
        // from the vertex.
        if op == Co && ip == p {
            if let Some((nr, ng)) = self.new_root(n.root, n.g, t, k) {
                self.push_across(nr, ng, t, eop, o, p);
            }
        }
        if oq == Co && iq == q {
            if let Some((nr, ng)) = self.new_root(n.root, n.g, t, (k + 1) % 3) {
                self.push_across(nr, ng, t, eqo, q, o);
            }
        }
        // Non-observable: behind an interval's end at a vertex, with that vertex the root.
        if ip == p && op != Co {
            if let Some((nr, ng)) = self.new_root(n.root, n.g, t, k) {
                if op == Ccw {
                    self.push_across(nr, ng, t, eqo, xp, o);
                    self.push_across(nr, ng, t, eop, o, p);
                } else {
                    self.push_across(nr, ng, t, eop, xp, p);
                }
            }
        }
        if iq == q && oq != Co {
            if let Some((nr, ng)) = self.new_root(n.root, n.g, t, (k + 1) % 3) {
                if oq == Cw {
                    self.push_across(nr, ng, t, eqo, q, o);
                    self.push_across(nr, ng, t, eop, o, xq);
                } else {
                    self.push_across(nr, ng, t, eqo, q, xq);
                }
            }
        }
    }

    /// The goal, seen from root `r` (g `g`).
    fn goal_via(&mut self, r: u32, g: f64) {
        let f = g + (self.goal - self.roots[r as usize].at).norm();
        self.heap.push(Entry {
            f,
            g: f,
            node: NONE,
            root: r,
        });
    }
}

/// Where the ray from `r` through `d` meets segment x–y (clamped to it; its ends exactly).
fn hit(r: Point, d: Point, x: Point, y: Point) -> Point {
    let dir = d - r;
    let den = (y - x).perp(&dir);
    if den == 0.0 {
        return y;
    }
    let s = ((r - x).perp(&dir) / den).clamp(0.0, 1.0);
    if s == 0.0 {
        x
    } else if s == 1.0 {
        y
    } else {
        x + (y - x) * s
    }
}
