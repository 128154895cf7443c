//! The interval search over a [`NavMesh`] (Polyanya, Cui, Harabor & Grastien, IJCAI
//! 2017), over the mesh's free triangles merged into convex faces ([`Faces`]). A search
//! node is a root (the start, or a mesh vertex the path bends at) and an interval of one
//! face edge seen from it, with the face beyond; its successors are the parts of that
//! face's other edges the interval's rays reach (observable: same root) and, where an
//! interval ends at a corner (a vertex with a wall in its fan), the parts behind it
//! (non-observable: that vertex the new root). g is the length to the
//! root, h the length from the root through the interval to the goal (the goal mirrored in
//! the interval's line when it is on the root's side). A vertex is a root once per fan
//! ([`NavMesh::fan`]): a node whose root reached that fan later than the best is dropped
//! (root-level pruning); a node with one successor is expanded at once (intermediate
//! pruning), and a face with no way on that holds no goal is never entered.
//!
//! Exact: every interval end lies on a ray from the root through a mesh vertex (the
//! start's face's edges end at vertices, and a cut end stays on the ray that cut it),
//! so each end keeps that ray as two input points and every side test is the kernel's
//! exact [`orient`] on them; the computed crossing is only used for h and the path.

use super::{faces::Faces, NavMesh, NONE};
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
pub(super) struct Root {
    pub(super) vertex: u32,
    pub(super) at: Point,
    pub(super) parent: u32,
    pub(super) g: f64,
    pub(super) fan: u32,
}

/// An interval's end: where it is, and the ray it lies on (from the point of root `from`
/// through vertex `through`, the end at or past it); `on_vertex` when it is that vertex.
#[derive(Clone, Copy)]
pub(super) struct End {
    at: Point,
    from: u32,
    through: u32,
    on_vertex: bool,
}

/// A search node: root, the face entered and the interval on its entering edge (`slot`:
/// the edge's slot in [`Faces`], from P = its corner to Q = the next corner; `ip` is the
/// interval's end nearer P, `iq` the one nearer Q).
#[derive(Clone, Copy)]
pub(super) struct Node {
    pub(super) root: u32,
    pub(super) face: u32,
    pub(super) slot: u32,
    ip: End,
    iq: End,
}

/// A heap entry: node `node`'s key (its f plus the search's [`Search::lift`] when it was
/// keyed; then larger g first).
#[derive(Clone, Copy, PartialEq)]
pub(super) struct Entry {
    pub(super) f: f64,
    pub(super) g: f64,
    pub(super) node: u32,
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

/// Corners of a face expanded from arrays on the stack (a bigger face, rare, from a
/// vector).
const CHAIN: usize = 32;

/// Root-level pruning's slack: a root no longer than the best by this (relative) is kept.
const SLACK: f64 = 1e-12;

/// The fewest entries a tree's resume re-keys one by one off the top before it re-keys
/// all those under its bound at once ([`Search::rekey_below`]; also past a sixteenth of
/// the open list: a heapify costs a few steps an entry, a sift off the top a few a level).
pub(super) const SWEEP: usize = 64;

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
    let (starts, goals) = match ends(mesh, start, goal) {
        Ok(faces) => faces,
        Err(answer) => return answer,
    };
    // The last search's buffers, cleared: no allocation or fill that follows the map.
    let mut scratch = SCRATCH.with(|s| s.take());
    scratch.begin(mesh.sector.len());
    let mut s = Search::new(mesh, goal, goals, scratch, false);
    let found = s.run(start, &starts, max_expanded);
    SCRATCH.with(|k| k.replace(s.scratch));
    found
}

/// The faces holding `start` and `goal`, or the answer that needs no search: no path when
/// either is in none, the segment when one face holds both.
pub(super) fn ends(
    mesh: &NavMesh,
    start: Point,
    goal: Point,
) -> Result<(Vec<u32>, Vec<u32>), Searched> {
    let starts = mesh.locate_faces(start);
    let goals = mesh.locate_faces(goal);
    if starts.is_empty() || goals.is_empty() {
        return Err(Searched::NoPath(0));
    }
    // A face is convex: the ends in one see each other.
    if starts.iter().any(|f| goals.contains(f)) {
        return Err(Searched::Found(MeshPath {
            points: vec![start, goal],
            vertices: Vec::new(),
            length: (goal - start).norm(),
            expanded: 0,
        }));
    }
    Ok((starts, goals))
}

thread_local! {
    /// One search's buffers, kept for the next (a query on a kept mesh allocates nothing
    /// in proportion to the map: `best` is reset by a generation stamp, not a fill).
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::default();
}

/// A search's working storage (see [`SCRATCH`]; a [`super::SearchTree`] keeps its own).
#[derive(Default)]
pub(super) struct Scratch {
    pub(super) roots: Vec<Root>,
    pub(super) nodes: Vec<Node>,
    pub(super) heap: BinaryHeap<Entry>,
    /// The successors of the node being expanded, not yet queued.
    next: Vec<Node>,
    /// The best g each fan's vertex was made a root with, where `stamp` is this search's.
    best: Vec<f64>,
    stamp: Vec<u32>,
    generation: u32,
    /// A tree search's index of its nodes by the face they enter (see
    /// [`Search::record`]): the last node into face `f` is `by_face[f]`, the one before
    /// each node `link[node]` ([`NONE`]: no more).
    pub(super) by_face: Vec<u32>,
    pub(super) link: Vec<u32>,
}

impl Scratch {
    /// Ready for a search over a mesh of `fans` corners.
    pub(super) fn begin(&mut self, fans: usize) {
        self.roots.clear();
        self.nodes.clear();
        self.heap.clear();
        self.next.clear();
        self.link.clear();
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
    #[inline]
    fn best(&self, f: u32) -> f64 {
        if self.stamp[f as usize] == self.generation {
            self.best[f as usize]
        } else {
            f64::INFINITY
        }
    }

    #[inline]
    fn set_best(&mut self, f: u32, g: f64) {
        self.stamp[f as usize] = self.generation;
        self.best[f as usize] = g;
    }
}

/// The shortest way to the goal a search has found: its length, the root it leaves from,
/// and the slot of the corner it turns round after that root (`None`: straight from it; a
/// tree's answer from a node it made earlier, [`super::SearchTree`], has no root there).
#[derive(Clone, Copy)]
pub(super) struct Found {
    pub(super) f: f64,
    pub(super) root: u32,
    pub(super) via: Option<usize>,
}

pub(super) struct Search<'a> {
    mesh: &'a NavMesh,
    pub(super) faces: &'a Faces,
    pub(super) goal: Point,
    pub(super) goals: Vec<u32>,
    pub(super) scratch: Scratch,
    pub(super) expanded: usize,
    /// The shortest way to the goal found so far: the open list is expanded while its
    /// least f is less.
    pub(super) found: Option<Found>,
    /// What the heap's keys are lifted by: 0 in a plain search; in a tree's, the sum of
    /// the goal's moves since the tree was seeded (D* Lite's k_m). f is 1-Lipschitz in the
    /// goal, so a key made for an earlier goal, less the lift now, is a lower bound of
    /// the node's f now: the heap's order stays a lower bound's without re-keying it, and
    /// an entry is re-keyed only when it comes to the top ([`Search::resume`]).
    pub(super) lift: f64,
    /// Entries a tree's search put back with a new key (this query's).
    pub(super) rekeyed: usize,
    /// The entries re-keyed one by one before the rest under the bound are at once
    /// ([`SWEEP`]; the tests' trees take others).
    pub(super) sweep: usize,
    /// A tree's search ([`super::SearchTree`]): every node it makes is indexed by its
    /// face ([`Search::record`]) and dead-end faces are entered (a later goal may be in
    /// one), so that a later goal is answered from the nodes made for earlier ones.
    tree: bool,
}

/// Why [`Search::resume`] stopped.
pub(super) enum Stop {
    /// The open list's least f reached the shortest way found ([`Search::found`]) or
    /// the list is empty: what was found (if anything) is the shortest.
    Done,
    /// Past the expansions allowed.
    Capped,
}

/// How a node's root reaches the goal in the face the node enters ([`Search::goal_way`]).
pub(super) enum Way {
    /// Straight: the goal is in the interval's wedge.
    Straight,
    /// Round the corner of this slot (an end of the entering edge that is the interval's
    /// end), when that corner is one a path may bend at.
    Round(usize),
    /// Not from this node: another node's interval sees it.
    Unseen,
}

use Orientation::{Clockwise as Cw, Collinear as Co, CounterClockwise as Ccw};

impl<'a> Search<'a> {
    pub(super) fn new(
        mesh: &'a NavMesh,
        goal: Point,
        goals: Vec<u32>,
        scratch: Scratch,
        tree: bool,
    ) -> Search<'a> {
        Search {
            mesh,
            faces: &mesh.faces,
            goal,
            goals,
            scratch,
            expanded: 0,
            found: None,
            lift: 0.0,
            rekeyed: 0,
            sweep: SWEEP,
            tree,
        }
    }
}

// The inner loop's helpers are inline (`always` where the hint was not enough): the wasm is
// built for size, where each stayed a call (and f64::min, an array's `map`, a call too):
// under Node a query on gen-maze-256 took 0.23 ms of CPU before, 0.15 with the hints and
// the kernel's orient inline, 0.12 with these forced (as the wasm at opt-level 3).
impl Search<'_> {
    /// The search proper, from `start` in its faces `starts`.
    fn run(&mut self, start: Point, starts: &[u32], max_expanded: usize) -> Searched {
        self.seed(start, starts);
        match (self.resume(max_expanded), self.found) {
            (Stop::Capped, _) => Searched::Capped(self.expanded),
            (Stop::Done, Some(b)) => Searched::Found(self.path(b.root)),
            (Stop::Done, None) => Searched::NoPath(self.expanded),
        }
    }

    /// The first root, `start` in its faces `starts`, and its nodes queued.
    pub(super) fn seed(&mut self, start: Point, starts: &[u32]) {
        let mesh = self.mesh;
        self.scratch.roots.push(Root {
            vertex: NONE,
            at: start,
            parent: NONE,
            g: 0.0,
            fan: NONE,
        });
        for &f in starts {
            for k in self.faces.slots(f) {
                let (p, q) = (self.faces.vertex[k], self.faces.vertex[self.next(k)]);
                if start == mesh.points[p as usize] || start == mesh.points[q as usize] {
                    continue; // The start is this corner: the face beyond holds it too.
                }
                let (x, y) = (self.vertex(0, p), self.vertex(0, q));
                self.push_across(0, k, x, y);
            }
        }
        self.flush();
    }

    /// Expand the open list's nodes, least f first, until its least f is the shortest
    /// way found or more ([`Search::found`]), or it is empty, or more than `max_expanded`
    /// nodes were expanded in all. In a tree's search a key may be an earlier goal's (a
    /// lower bound, see [`Search::lift`]): the entry on top is re-keyed, and put back when
    /// its key rose.
    pub(super) fn resume(&mut self, max_expanded: usize) -> Stop {
        let (mut rekeyed, mut swept) = (0, false);
        while let Some(&e) = self.scratch.heap.peek() {
            let bound = self.found.map_or(f64::INFINITY, |b| b.f);
            if e.f - self.lift >= bound {
                return Stop::Done;
            }
            let mut n = self.scratch.nodes[e.node as usize];
            // (No lift: the goal has not moved since the keys were made. A pruned node is
            // dropped below, whatever its key.)
            if self.tree && self.lift > 0.0 && !self.pruned(&n) {
                let f = self.f(&n) + self.lift;
                if f > e.f {
                    // Its key now, sifted down in place.
                    if let Some(mut top) = self.scratch.heap.peek_mut() {
                        top.f = f;
                    }
                    (self.rekeyed, rekeyed) = (self.rekeyed + 1, rekeyed + 1);
                    // Many under the bound: all of them at once, then one heapify.
                    let many = self.sweep.max(self.scratch.heap.len() / 16);
                    if !swept && bound < f64::INFINITY && rekeyed > many {
                        self.rekey_below(bound);
                        swept = true;
                    }
                    continue;
                }
            }
            self.scratch.heap.pop();
            loop {
                if self.pruned(&n) {
                    break; // A cheaper way to its root's fan's vertex was found since.
                }
                self.expanded += 1;
                if self.expanded > max_expanded {
                    return Stop::Capped;
                }
                self.expand(n);
                // Intermediate pruning: a lone successor is expanded now, not queued (a
                // tree's search indexes it all the same).
                match self.scratch.next.as_slice() {
                    [one] if !self.goals.contains(&one.face) => {
                        n = *one;
                        self.scratch.next.clear();
                        if self.tree {
                            self.record(n);
                        }
                    }
                    _ => {
                        self.flush();
                        break;
                    }
                }
            }
        }
        Stop::Done
    }

    /// Whether node `n`'s root reached its vertex's fan later than the cheapest way there
    /// (root-level pruning): nothing it makes is needed.
    #[inline(always)]
    fn pruned(&self, n: &Node) -> bool {
        let root = &self.scratch.roots[n.root as usize];
        root.fan != NONE && root.g > self.scratch.best(root.fan) * (1.0 + SLACK)
    }

    /// A tree's open list with every entry whose lower bound (its key less the lift) is
    /// under `bound` keyed by its f now ([`Search::lift`]), and heapified once: what
    /// re-keying them one by one off the top costs more than, when they are many (a goal
    /// moved so that the answer grew past many open nodes' old f).
    fn rekey_below(&mut self, bound: f64) {
        let mut open = std::mem::take(&mut self.scratch.heap).into_vec();
        for e in &mut open {
            if e.f - self.lift < bound {
                let f = self.f(&self.scratch.nodes[e.node as usize]) + self.lift;
                if f > e.f {
                    e.f = f;
                    self.rekeyed += 1;
                }
            }
        }
        self.scratch.heap = BinaryHeap::from(open);
    }

    /// Node `n` kept (its index); a tree's search indexes it by its face too.
    #[inline]
    fn record(&mut self, n: Node) -> u32 {
        let k = self.scratch.nodes.len() as u32;
        self.scratch.nodes.push(n);
        if self.tree {
            let head = &mut self.scratch.by_face[n.face as usize];
            self.scratch.link.push(*head);
            *head = k;
        }
        k
    }

    /// The path to the goal from root `r`.
    pub(super) fn path(&self, mut r: u32) -> MeshPath {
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
    #[inline]
    fn vertex(&self, r: u32, v: u32) -> End {
        End {
            at: self.mesh.points[v as usize],
            from: r,
            through: v,
            on_vertex: true,
        }
    }

    /// The side of `e`'s ray that `z` is on (exact).
    #[inline]
    fn side(&self, e: &End, z: Point) -> Orientation {
        orient(
            self.scratch.roots[e.from as usize].at,
            self.mesh.points[e.through as usize],
            z,
        )
    }

    /// Where `e`'s ray meets the segment from vertex `x` to vertex `y` (which it crosses
    /// or touches): a vertex when the ray passes through it (exact), else the crossing.
    #[inline(always)]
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

    /// The slot after `k` round its face.
    #[inline]
    fn next(&self, k: usize) -> usize {
        let f = self.faces.face[k] as usize;
        if k + 1 == self.faces.start[f + 1] as usize {
            self.faces.start[f] as usize
        } else {
            k + 1
        }
    }

    /// Queue the node seen from root `r` through the part [x, y] of the edge of slot `k`
    /// (x nearer the edge's start), into the face beyond it: not when that is a wall, the
    /// part is one vertex, or the face beyond is a dead end (its other sides walls)
    /// without the goal (a tree's search keeps such a node, unqueued: see [`Search::push_node`]).
    #[inline(always)]
    fn push_across(&mut self, r: u32, k: usize, x: End, y: End) {
        if x.on_vertex && y.on_vertex && x.through == y.through {
            return;
        }
        let a = self.faces.adj[k];
        if a == NONE {
            return;
        }
        let u = self.faces.face[a as usize];
        let dead = self.faces.ways[u as usize] < 2 && !self.goals.contains(&u);
        if dead && !self.tree {
            return;
        }
        let kn = self.next(k);
        let (vx, vy) = (self.faces.vertex[k], self.faces.vertex[kn]);
        let (px, py) = (self.mesh.points[vx as usize], self.mesh.points[vy as usize]);
        let at = self.scratch.roots[r as usize].at;
        if at != px && at != py && orient(px, py, at) == Co {
            // The root is on the edge's line past an end (a straight run of a face's side,
            // which a merged face has): it sees the edge end-on, so the way into the face
            // beyond runs along the line to the nearer end and bends there. The run is on
            // the face's closed side or on the root's cone's side ray, so the root sees
            // that end. (A start inside the edge: the face beyond holds it too.)
            // (Comparisons, not f64::min/max: those are calls in the wasm.)
            let inside = |a: f64, b: f64, c: f64| (a <= c && c <= b) || (b <= c && c <= a);
            if inside(px.x, py.x, at.x) && inside(px.y, py.y, at.y) {
                return;
            }
            let near_x = (at - px).norm() <= (at - py).norm();
            if let Some(nr) = self.new_root(r, if near_x { k } else { kn }) {
                let (x, y) = (self.vertex(nr, vx), self.vertex(nr, vy));
                self.push_node(nr, (u, a, dead), x, y);
            }
            return;
        }
        self.push_node(r, (u, a, dead), x, y);
    }

    /// Queue the node of root `r` into face `u` across its slot `a`, seen through [x, y]
    /// (x nearer the start of the edge as the face behind has it). Into a `dead` end (a
    /// tree's search only): the node is indexed, not queued. Its expansion would make
    /// nothing (no way on; the goal is elsewhere), and a later goal in that face is
    /// answered from it as from any node made into the goal's face.
    #[inline]
    fn push_node(&mut self, r: u32, (u, a, dead): (u32, u32, bool), x: End, y: End) {
        // Beyond, the edge runs the other way: P' is this edge's end, so ip' = y.
        let n = Node {
            root: r,
            face: u,
            slot: a,
            ip: y,
            iq: x,
        };
        if dead {
            self.record(n);
        } else {
            self.scratch.next.push(n);
        }
    }

    /// Move the successors in `next` to the heap.
    #[inline(always)]
    fn flush(&mut self) {
        for k in 0..self.scratch.next.len() {
            let n = self.scratch.next[k];
            let (f, g) = (
                self.f(&n) + self.lift,
                self.scratch.roots[n.root as usize].g,
            );
            let node = self.record(n);
            self.scratch.heap.push(Entry { f, g, node });
        }
        self.scratch.next.clear();
    }

    /// A new root at the corner of slot `slot` (reached from root `r`), or `None` when
    /// that vertex's fan has no wall (a path never bends there) or was reached more
    /// cheaply before.
    #[inline(always)]
    fn new_root(&mut self, r: u32, slot: usize) -> Option<u32> {
        if !self.faces.open[slot] {
            return None;
        }
        let root = self.corner(r, slot);
        let best = self.scratch.best(root.fan);
        if root.g > best * (1.0 + SLACK) {
            return None;
        }
        // (g ≤ best here but for the slack; not f64::min, a call in the wasm.)
        self.scratch
            .set_best(root.fan, if root.g < best { root.g } else { best });
        self.scratch.roots.push(root);
        Some(self.scratch.roots.len() as u32 - 1)
    }

    /// The root at the corner of slot `slot`, reached from root `r`.
    #[inline(always)]
    pub(super) fn corner(&self, r: u32, slot: usize) -> Root {
        let v = self.faces.vertex[slot];
        let at = self.mesh.points[v as usize];
        let from = &self.scratch.roots[r as usize];
        Root {
            vertex: v,
            at,
            parent: r,
            g: from.g + (at - from.at).norm(),
            fan: self.faces.sector[slot],
        }
    }

    /// f of node `n` for this search's goal: g, and h from its root through its interval.
    #[inline(always)]
    pub(super) fn f(&self, n: &Node) -> f64 {
        let root = &self.scratch.roots[n.root as usize];
        root.g + self.h(root.at, n.ip.at, n.iq.at)
    }

    /// h: the length from `root` through the interval [a, b] to the goal.
    #[inline(always)]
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
            let (via_a, via_b) = (
                (a - root).norm() + (g - a).norm(),
                (b - root).norm() + (g - b).norm(),
            );
            // (Not f64::min: a call in the wasm.)
            if via_a <= via_b {
                via_a
            } else {
                via_b
            }
        }
    }

    /// The chain's first vertex (after Q = `chain[0]`) not right of `e`'s ray, and its
    /// side (collinear or left); the chain ends at P, which is never right of it.
    #[inline(always)]
    fn exit(&self, e: &End, chain: &[u32]) -> (usize, Orientation) {
        for (j, &w) in chain.iter().enumerate().skip(1) {
            let o = self.side(e, self.mesh.points[w as usize]);
            if o != Cw {
                return (j, o);
            }
        }
        (chain.len() - 1, Co)
    }

    fn expand(&mut self, n: Node) {
        let faces = self.faces;
        let (f, s) = (n.face, n.slot as usize);
        let range = faces.slots(f);
        // The face's corners from Q round to P (the chain beyond the entering edge P–Q),
        // and each one's slot: chain edge j runs from chain[j] to chain[j + 1].
        let (len, from) = (range.len(), s - range.start);
        let mut chain = [0u32; CHAIN];
        let mut slots = [0usize; CHAIN];
        if len > CHAIN {
            return self.expand_big(n);
        }
        for j in 0..len {
            let k = range.start + (from + 1 + j) % len;
            (chain[j], slots[j]) = (faces.vertex[k], k);
        }
        let (chain, slots) = (&chain[..len], &slots[..len]);
        self.expand_chain(n, s, chain, slots);
    }

    /// [`Search::expand`] for a face of more than [`CHAIN`] corners.
    fn expand_big(&mut self, n: Node) {
        let faces = self.faces;
        let range = faces.slots(n.face);
        let s = n.slot as usize;
        let (len, from) = (range.len(), s - range.start);
        let slots: Vec<usize> = (0..len)
            .map(|j| range.start + (from + 1 + j) % len)
            .collect();
        let chain: Vec<u32> = slots.iter().map(|&k| faces.vertex[k]).collect();
        self.expand_chain(n, s, &chain, &slots);
    }

    fn expand_chain(&mut self, n: Node, s: usize, chain: &[u32], slots: &[usize]) {
        let mesh = self.mesh;
        let last = chain.len() - 1;
        let (vq, vp) = (chain[0], chain[last]);
        // (Not an array's `map`: a call in the wasm.)
        let (p, q) = (mesh.points[vp as usize], mesh.points[vq as usize]);
        let root = n.root;
        let r = self.scratch.roots[root as usize].at;
        if self.goals.contains(&n.face) {
            match self.goal_way(&n) {
                Way::Straight => self.goal_via(root),
                Way::Round(k) => {
                    if let Some(nr) = self.new_root(root, k) {
                        self.goal_via(nr);
                    }
                }
                Way::Unseen => {}
            }
        }
        if orient(p, q, r) == Co {
            // A root on the entering edge is a corner of this face: all of it is seen.
            if r == p || r == q {
                for e in 0..last {
                    let (x, y) = (self.vertex(root, chain[e]), self.vertex(root, chain[e + 1]));
                    self.push_across(root, slots[e], x, y);
                }
            }
            return;
        }
        let (ip, iq) = (n.ip, n.iq);
        let (at_p, at_q) = (
            ip.on_vertex && ip.through == vp,
            iq.on_vertex && iq.through == vq,
        );
        // Where the rays through iq and ip leave the face: at chain vertex jq / jp
        // (collinear) or on the chain edge before it (left).
        let (jq, oq) = self.exit(&iq, chain);
        let (jp, op) = self.exit(&ip, chain);
        let xq = if oq == Co {
            self.vertex(root, chain[jq])
        } else {
            self.hit(&iq, chain[jq - 1], chain[jq])
        };
        let xp = if op == Co {
            self.vertex(root, chain[jp])
        } else {
            self.hit(&ip, chain[jp - 1], chain[jp])
        };
        // Observable: the chain from xq to xp, edge by edge.
        let eq = if oq == Co { jq } else { jq - 1 };
        for e in eq..jp {
            let x = if e == eq {
                xq
            } else {
                self.vertex(root, chain[e])
            };
            let y = if e + 1 == jp {
                xp
            } else {
                self.vertex(root, chain[e + 1])
            };
            self.push_across(root, slots[e], x, y);
        }
        // A cone's side through a corner needs no root there: past it on the cone's side
        // is seen through the chain edges beside it (and behind it from their ends, if it
        // is a corner); on the far side the node beyond that side's ray does the same.
        // Non-observable: behind an interval's end at a corner, with that corner the root:
        // the chain from where the ray through it leaves the face back to it.
        if at_p {
            if let Some(nr) = self.new_root(root, s) {
                let e0 = if op == Co { jp } else { jp - 1 };
                for e in e0..last {
                    let x = if e == e0 && op != Co {
                        xp
                    } else {
                        self.vertex(nr, chain[e])
                    };
                    let y = self.vertex(nr, chain[e + 1]);
                    self.push_across(nr, slots[e], x, y);
                }
            }
        }
        if at_q {
            if let Some(nr) = self.new_root(root, slots[0]) {
                for e in 0..jq {
                    let x = self.vertex(nr, chain[e]);
                    let y = if e + 1 == jq && oq != Co {
                        xq
                    } else {
                        self.vertex(nr, chain[e + 1])
                    };
                    self.push_across(nr, slots[e], x, y);
                }
            }
        }
    }

    /// How node `n`'s root reaches the goal, which is in the face `n` enters (Polyanya's
    /// goal successor): straight when the goal is in the interval's wedge, else round the
    /// interval's end on the goal's side when that end is a corner of the entering edge.
    /// (A root on the entering edge's line sees the face whole from a corner of it.)
    pub(super) fn goal_way(&self, n: &Node) -> Way {
        let s = n.slot as usize;
        let sq = self.next(s);
        let (vp, vq) = (self.faces.vertex[s], self.faces.vertex[sq]);
        // (Not an array's `map`: a call in the wasm.)
        let (p, q) = (self.mesh.points[vp as usize], self.mesh.points[vq as usize]);
        let r = self.scratch.roots[n.root as usize].at;
        if orient(p, q, r) == Co {
            return if r == p || r == q {
                Way::Straight
            } else {
                Way::Unseen
            };
        }
        let (ip, iq) = (n.ip, n.iq);
        let (gp, gq) = (self.side(&ip, self.goal), self.side(&iq, self.goal));
        if gp != Ccw && gq != Cw {
            Way::Straight
        } else if gp == Ccw && ip.on_vertex && ip.through == vp {
            Way::Round(s)
        } else if gq == Cw && iq.on_vertex && iq.through == vq {
            Way::Round(sq)
        } else {
            Way::Unseen
        }
    }

    /// The length to the goal straight from `root`.
    #[inline]
    pub(super) fn to_goal(&self, root: &Root) -> f64 {
        root.g + (self.goal - root.at).norm()
    }

    /// The goal, seen from root `r`: the shortest way found when it is shorter.
    #[inline(always)]
    fn goal_via(&mut self, r: u32) {
        let f = self.to_goal(&self.scratch.roots[r as usize]);
        if self.found.is_none_or(|b| f < b.f) {
            self.found = Some(Found {
                f,
                root: r,
                via: None,
            });
        }
    }
}
