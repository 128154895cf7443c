//! A search tree kept from one end of a drag ([`SearchTree`]): while one end stays put and
//! the other moves (a dragged goal, or a dragged start), each frame's path over the
//! [`NavMesh`] is answered from the interval search ([`super::search_within`]) already grown from
//! the end that stayed, grown further only when the new end needs more.
//!
//! The search from a root end makes nodes whose g and root-level pruning do not depend on
//! the goal; only the order of its open list does. So a new goal is answered by (1) the
//! nodes made so far that enter the goal's face: each gives a path (Polyanya's goal
//! successor: straight from its root when the goal is in its wedge, else round the
//! interval's end at a corner), the shortest of them a bound; (2) the open list, re-keyed
//! by the new goal's f (A*'s order, so optimal), expanded until its least f reaches that
//! bound or it reaches the goal. Every node is indexed by its face, those intermediate
//! pruning expands at once too, and dead-end faces are entered (a goal may be in one),
//! so no goal is missed. When the goal has moved by d since the keys were made, a key
//! less d is a lower bound still (h is 1-Lipschitz in the goal: the length of a shortest
//! way through an interval to a point), so a bound within the open list's least key less
//! d needs no re-keying at all: a frame near an earlier goal costs its face's nodes.
//!
//! Exact as the search is: the same nodes, the same kernel tests. The tree is the caller's
//! to drop when the mesh changes ([`SearchTree::clear`]); past [`MAX_NODES`] nodes it is
//! dropped (the next frame grows a new one).
//!
//! ```
//! use turnpath::geom::{pt, Bbox};
//! use turnpath::stages::mesh::{search, NavMesh, SearchTree, Searched};
//! let square = vec![pt(4.0, 4.0), pt(6.0, 4.0), pt(6.0, 6.0), pt(4.0, 6.0)];
//! let world = Bbox { min_x: 0.0, min_y: 0.0, max_x: 10.0, max_y: 10.0 };
//! let mesh = NavMesh::build(&[square], world).unwrap();
//! let mut tree = SearchTree::default();
//! // The goal dragged behind the square, the start fixed: the tree answers as a search.
//! for y in [4.5, 5.0, 5.5] {
//!     let (s, g) = (pt(1.0, 5.0), pt(9.0, y));
//!     let Searched::Found(p) = tree.search(&mesh, s, g, usize::MAX) else { panic!() };
//!     assert!((p.length - search(&mesh, s, g).unwrap().length).abs() < 1e-12);
//! }
//! ```

use super::search::{ends, Scratch, Search, Searched, Stop, Way};
use super::{MeshPath, NavMesh, NONE};
use crate::geom::Point;
use std::collections::BinaryHeap;

/// The most nodes a tree keeps (about 100 bytes each, with their index, roots and open
/// list): past it the tree is dropped after the frame.
pub const MAX_NODES: usize = 1 << 21;

/// The interval search from one end, kept between queries that move only the other end
/// (the module `stages::mesh::tree` says how).
pub struct SearchTree {
    scratch: Scratch,
    /// The end the tree grows from, and its faces (`None`: no tree yet).
    root: Option<(Point, Vec<u32>)>,
    /// The goal the open list's f are for.
    keyed: Point,
    /// The last query's ends.
    last: Option<[Point; 2]>,
    max_nodes: usize,
}

impl Default for SearchTree {
    fn default() -> Self {
        SearchTree::with_cap(MAX_NODES)
    }
}

impl std::fmt::Debug for SearchTree {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SearchTree")
            .field("root", &self.root.as_ref().map(|r| r.0))
            .field("nodes", &self.scratch.nodes.len())
            .finish()
    }
}

/// The shortest way to the goal among a tree's nodes: its length, the root, and the slot
/// of the corner it turns round after the root (`None`: straight).
#[derive(Clone, Copy)]
struct Best {
    f: f64,
    root: u32,
    via: Option<usize>,
}

impl SearchTree {
    /// A tree kept while it holds at most `max_nodes` nodes.
    pub fn with_cap(max_nodes: usize) -> SearchTree {
        SearchTree {
            scratch: Scratch::default(),
            root: None,
            keyed: Point::new(0.0, 0.0),
            last: None,
            max_nodes,
        }
    }

    /// Forget the tree (its mesh changed).
    pub fn clear(&mut self) {
        self.root = None;
        self.last = None;
    }

    /// The nodes the tree holds.
    pub fn nodes(&self) -> usize {
        self.root.as_ref().map_or(0, |_| self.scratch.nodes.len())
    }

    /// [`super::search_within`]`(mesh, start, goal, max_expanded)`, from the tree when one
    /// end is the one it grows from (`expanded`: this query's expansions). A new tree
    /// grows from the end the last query had too (it stayed while the other moved); a
    /// query sharing no end with the last is a plain search (a tree's search enters dead
    /// ends and indexes its nodes, which only a drag's next frame pays back). `mesh` must
    /// be the mesh the tree was grown on (else [`Self::clear`] first).
    pub fn search(
        &mut self,
        mesh: &NavMesh,
        start: Point,
        goal: Point,
        max_expanded: usize,
    ) -> Searched {
        let (starts, goals) = match ends(mesh, start, goal) {
            Ok(faces) => faces,
            Err(answer) => return answer,
        };
        let last = self.last.replace([start, goal]);
        let from_start = match (&self.root, last) {
            (Some((r, _)), _) if *r == start => true,
            (Some((r, _)), _) if *r == goal => false,
            (_, Some([_, g])) if g == goal => false,
            (_, Some([s, _])) if s == start => true,
            _ => {
                self.root = None;
                return super::search_within(mesh, start, goal, max_expanded);
            }
        };
        let (root, faces, to, tos) = if from_start {
            (start, starts, goal, goals)
        } else {
            (goal, goals, start, starts)
        };
        let fresh = self.root.as_ref().is_none_or(|r| r.0 != root);
        if fresh {
            self.root = Some((root, faces));
        }
        let found = self.answer(mesh, fresh, (to, tos), max_expanded);
        let drop =
            matches!(found, Searched::Capped(_)) || self.scratch.nodes.len() > self.max_nodes;
        if drop {
            // (Capped: the last expansion was not finished.)
            self.root = None;
            self.scratch = Scratch::default();
        }
        match found {
            Searched::Found(p) if !from_start => Searched::Found(reversed(p)),
            other => other,
        }
    }

    /// The path from the tree's root to `to` (in faces `tos`), growing the tree as needed
    /// (`fresh`: a new tree, seeded first).
    fn answer(
        &mut self,
        mesh: &NavMesh,
        fresh: bool,
        (to, tos): (Point, Vec<u32>),
        max_expanded: usize,
    ) -> Searched {
        let scratch = std::mem::take(&mut self.scratch);
        let mut s = Search::new(mesh, to, tos, scratch, true);
        if fresh {
            let (root, faces) = self.root.as_ref().expect("a root");
            s.scratch.begin(mesh.sector.len());
            s.scratch.by_face.clear();
            s.scratch.by_face.resize(mesh.faces.start.len() - 1, NONE);
            s.seed(*root, faces);
            self.keyed = to;
        }
        let best = best_made(&s);
        // A lower bound of every open node's f for `to` (see the module's text).
        let moved = (self.keyed - to).norm();
        let open = s.scratch.heap.peek().map_or(f64::INFINITY, |e| e.f - moved);
        let stop = match best {
            Some(b) if b.f <= open => Stop::Bound,
            _ => {
                if self.keyed != to {
                    rekey(&mut s);
                    self.keyed = to;
                }
                s.resume(max_expanded, best.map_or(f64::INFINITY, |b| b.f))
            }
        };
        let found = match (stop, best) {
            (Stop::Goal(r), _) => Searched::Found(s.path(r)),
            (Stop::Capped, _) => Searched::Capped(s.expanded),
            (_, Some(b)) => Searched::Found(path_of(&mut s, b)),
            (_, None) => Searched::NoPath(s.expanded),
        };
        self.scratch = s.scratch;
        found
    }
}

/// The shortest way to the goal through the nodes `s` has made into the goal's faces.
fn best_made(s: &Search) -> Option<Best> {
    let mut best: Option<Best> = None;
    for &f in &s.goals {
        let mut k = s.scratch.by_face[f as usize];
        while k != NONE {
            let n = &s.scratch.nodes[k as usize];
            let root = &s.scratch.roots[n.root as usize];
            // As the expansion's goal successor reckons it (`goal_via`, `new_root`).
            let way = match s.goal_way(n) {
                Way::Straight => Some((s.to_goal(root), None)),
                Way::Round(slot) if s.faces.open[slot] => {
                    Some((s.to_goal(&s.corner(n.root, slot)), Some(slot)))
                }
                _ => None,
            };
            if let Some((f, via)) = way.filter(|w| best.is_none_or(|b| w.0 < b.f)) {
                best = Some(Best {
                    f,
                    root: n.root,
                    via,
                });
            }
            k = s.scratch.link[k as usize];
        }
    }
    best
}

/// The open list keyed by `s`'s goal (an earlier goal's entries dropped).
fn rekey(s: &mut Search) {
    let mut open = std::mem::take(&mut s.scratch.heap).into_vec();
    open.retain(|e| e.node != NONE);
    for e in &mut open {
        e.f = s.f(&s.scratch.nodes[e.node as usize]);
    }
    s.scratch.heap = BinaryHeap::from(open);
}

/// The path of way `b`: round its corner through a root made for the path alone.
fn path_of(s: &mut Search, b: Best) -> MeshPath {
    let Some(slot) = b.via else {
        return s.path(b.root);
    };
    let corner = s.corner(b.root, slot);
    s.scratch.roots.push(corner);
    let path = s.path(s.scratch.roots.len() as u32 - 1);
    s.scratch.roots.pop();
    path
}

/// `p` from its goal back to its start.
fn reversed(mut p: MeshPath) -> MeshPath {
    p.points.reverse();
    p.vertices.reverse();
    p.length = p.points.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
    p
}

#[cfg(test)]
mod tests {
    use super::super::tests::{square, world};
    use super::super::{search_within, NavMesh, Searched};
    use super::*;
    use crate::geom::pt;

    /// The length of an answer (`None`: no path), to compare.
    fn length(a: &Searched) -> Option<f64> {
        match a {
            Searched::Found(p) => Some(p.length),
            Searched::NoPath(_) => None,
            Searched::Capped(_) => panic!("capped"),
        }
    }

    /// The tree's answer is the plain search's: the same length (1e-9 relative), a path
    /// from `s` to `g` of that length, or no path for both.
    fn same(tree: &mut SearchTree, mesh: &NavMesh, s: Point, g: Point) -> Result<(), String> {
        let kept = tree.search(mesh, s, g, usize::MAX);
        let fresh = search_within(mesh, s, g, usize::MAX);
        if let Searched::Found(p) = &kept {
            let sum: f64 = p.points.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
            if p.points.first() != Some(&s) || p.points.last() != Some(&g) || sum != p.length {
                return Err(format!("{s:?} → {g:?}: path {:?}", p.points));
            }
        }
        match (length(&kept), length(&fresh)) {
            (Some(a), Some(b)) if (a - b).abs() <= 1e-9 * b.max(1.0) => Ok(()),
            (None, None) => Ok(()),
            (a, b) => Err(format!("{s:?} → {g:?}: tree {a:?}, search {b:?}")),
        }
    }

    /// A 5 × 3 box, walls at cells (1, 0) and (3, 0): the cell between them is a nook.
    fn nook() -> NavMesh {
        let walls = [square(1.0, 0.0, 1.0), square(3.0, 0.0, 1.0)];
        NavMesh::build(&walls, world(5.0, 3.0)).unwrap()
    }

    #[test]
    fn a_goal_in_a_dead_end_face_made_for_an_earlier_goal() {
        let mesh = nook();
        let (s, far, inside) = (pt(0.5, 0.5), pt(4.5, 0.5), pt(2.5, 0.3));
        // The nook is a face of its own with one way out: a plain search for another goal
        // never enters it.
        let faces = mesh.locate_faces(inside);
        assert!(faces.iter().all(|&f| mesh.faces.ways[f as usize] < 2));
        let mut tree = SearchTree::default();
        // (The first query is a plain search; the second grows the tree.)
        for g in [far, pt(4.5, 0.7), inside, far, pt(2.2, 0.9), inside] {
            same(&mut tree, &mesh, s, g).unwrap();
        }
        // Into it from the goal's end too (the start dragged in).
        for a in [inside, pt(2.7, 0.1), pt(0.5, 2.5)] {
            same(&mut tree, &mesh, a, far).unwrap();
        }
    }

    #[test]
    fn either_end_dragged_keeps_the_tree_from_the_other() {
        let mesh = nook();
        let mut tree = SearchTree::default();
        let (s, g) = (pt(0.5, 0.5), pt(4.5, 0.5));
        same(&mut tree, &mesh, s, g).unwrap();
        let made = tree.nodes();
        // The goal moved: the tree from the start grows or stays.
        same(&mut tree, &mesh, s, pt(4.5, 0.9)).unwrap();
        assert!(tree.nodes() >= made && tree.root.as_ref().unwrap().0 == s);
        // Then the start moved (the goal stayed): a tree from the goal.
        same(&mut tree, &mesh, pt(0.2, 0.4), pt(4.5, 0.9)).unwrap();
        assert_eq!(tree.root.as_ref().unwrap().0, pt(4.5, 0.9));
        same(&mut tree, &mesh, pt(0.3, 0.9), pt(4.5, 0.9)).unwrap();
        assert_eq!(tree.root.as_ref().unwrap().0, pt(4.5, 0.9));
        // An end in a wall: no path, the tree kept.
        assert_eq!(
            tree.search(&mesh, pt(1.5, 0.5), pt(4.5, 0.9), usize::MAX),
            Searched::NoPath(0)
        );
        assert_eq!(tree.root.as_ref().unwrap().0, pt(4.5, 0.9));
    }

    #[test]
    fn past_its_cap_the_tree_is_dropped_and_the_answers_stay() {
        let mesh = nook();
        let mut tree = SearchTree::with_cap(0);
        let s = pt(0.5, 0.5);
        for g in [pt(4.5, 0.5), pt(2.5, 0.3), pt(4.5, 2.5)] {
            same(&mut tree, &mesh, s, g).unwrap();
            assert_eq!(tree.nodes(), 0);
        }
        // Capped by the expansions allowed: the tree goes too.
        let mut tree = SearchTree::default();
        let capped = tree.search(&mesh, s, pt(4.5, 0.5), 0);
        assert!(matches!(capped, Searched::Capped(_)), "{capped:?}");
        assert_eq!(tree.nodes(), 0);
        same(&mut tree, &mesh, s, pt(4.5, 0.5)).unwrap();
    }

    // Native only: proptest is a native dev-dependency.
    #[cfg(not(target_arch = "wasm32"))]
    mod props {
        use super::super::super::tests::cells;
        use super::*;
        use proptest::prelude::*;

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(64))]

            #[test]
            fn a_kept_tree_answers_as_the_search(
                (w, fill) in (4usize..22).prop_flat_map(|w| (Just(w), prop::collection::vec(0u8..100, w * w))),
                density in 5u8..50,
                start in any::<prop::sample::Index>(),
                moves in prop::collection::vec((0u8..4, any::<prop::sample::Index>(), -1.5..1.5f64, -1.5..1.5f64), 1..24),
            ) {
                // Random grid maps, one end fixed and the other moved in small steps (off
                // the cells' centres, into walls) and by jumps, now and then the other end
                // moved: every answer is the plain search's.
                let blocked: Vec<bool> = fill.iter().map(|&c| c < density).collect();
                let (rings, free) = cells(&blocked, w);
                prop_assume!(free.len() >= 2);
                let Some(mesh) = NavMesh::build(&rings, world(w as f64, w as f64)) else {
                    return Ok(());
                };
                let mut tree = SearchTree::default();
                let (mut s, mut g) = (free[start.index(free.len())], free[0]);
                for (kind, at, dx, dy) in &moves {
                    match kind {
                        0 => g = free[at.index(free.len())],
                        1 => s = free[at.index(free.len())],
                        _ => g = pt((g.x + dx).clamp(0.0, w as f64), (g.y + dy).clamp(0.0, w as f64)),
                    }
                    if let Err(e) = same(&mut tree, &mesh, s, g) {
                        return Err(TestCaseError::fail(e));
                    }
                }
            }
        }
    }
}
