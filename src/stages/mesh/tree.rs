//! A search tree kept from one end of a drag ([`SearchTree`]): while one end stays put and
//! the other moves (a dragged goal, or a dragged start), each frame's path over the
//! [`NavMesh`] is answered from the interval search ([`super::search_within`]) already grown from
//! the end that stayed, grown further only when the new end needs more.
//!
//! The search from a root end makes nodes whose g and root-level pruning do not depend on
//! the goal; only the order of its open list does. So a new goal is answered by (1) the
//! nodes made so far that enter the goal's face: each gives a path (Polyanya's goal
//! successor: straight from its root when the goal is in its wedge, else round the
//! interval's end at a corner), the shortest of them a bound; (2) the open list in the new
//! goal's f order (A*'s, so optimal), expanded until its least f reaches that bound or a
//! shorter way is found. Every node is indexed by its face, those intermediate pruning
//! expands at once too, and those into dead-end faces (which the plain search drops) are
//! kept, unexpanded (a goal may be in one), so no goal is missed.
//!
//! The open list is re-keyed lazily (D* Lite's k_m): h is 1-Lipschitz in the goal (the
//! length of a shortest way through an interval to a point), so when the goal has moved
//! by d a key less d is a lower bound still. The tree sums the goal's moves (the lift);
//! a key made with lift l₀ (its f plus l₀), less the lift now, is a lower bound of the
//! node's f now, one offset for the whole heap, so its order needs no rebuild. Only the
//! entry on top is re-keyed, and sifted down when its key rose (or, when many are under
//! the bound, all of those at once and one heapify): a frame costs its face's nodes and
//! the entries whose bound is below its answer, not the open list.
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

use super::search::{ends, Found, Scratch, Search, Searched, Stop, Way};
use super::{MeshPath, NavMesh, NONE};
use crate::geom::Point;

/// The most nodes a tree keeps (about 100 bytes each, with their index, roots and open
/// list): past it the tree is dropped after the frame.
pub const MAX_NODES: usize = 1 << 21;

/// The interval search from one end, kept between queries that move only the other end
/// (the module `stages::mesh::tree` says how).
pub struct SearchTree {
    scratch: Scratch,
    /// The end the tree grows from, and its faces (`None`: no tree yet).
    root: Option<(Point, Vec<u32>)>,
    /// The other end at the last query, and the sum of its moves since the tree was
    /// seeded: the open list's keys are lifted by that sum as it was when each was made
    /// (see the module's text).
    keyed: Point,
    lift: f64,
    /// The last query's ends.
    last: Option<[Point; 2]>,
    /// What the last query did.
    frame: TreeFrame,
    max_nodes: usize,
    /// The search's [`super::search::SWEEP`] (the tests take others, to cover both ways).
    sweep: usize,
}

/// What a [`SearchTree`]'s last query did: where a drag frame's time goes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct TreeFrame {
    /// Whether it seeded a new tree (else it grew or read the kept one).
    pub fresh: bool,
    /// The nodes entering the goal's faces tested as ways to the goal.
    pub scanned: usize,
    /// The nodes it expanded.
    pub expanded: usize,
    /// The open list's entries it re-keyed for the new goal (put back with a higher key).
    pub rekeyed: usize,
    /// The nodes the tree holds after it.
    pub nodes: usize,
    /// The entries of the tree's open list after it.
    pub open: usize,
    /// Whether the tree was dropped after it (capped, or past [`MAX_NODES`]).
    pub dropped: bool,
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

impl SearchTree {
    /// A tree kept while it holds at most `max_nodes` nodes.
    pub fn with_cap(max_nodes: usize) -> SearchTree {
        SearchTree {
            scratch: Scratch::default(),
            root: None,
            keyed: Point::new(0.0, 0.0),
            lift: 0.0,
            last: None,
            frame: TreeFrame::default(),
            max_nodes,
            sweep: super::search::SWEEP,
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

    /// What the last query did.
    pub fn last_frame(&self) -> TreeFrame {
        self.frame
    }

    /// [`super::search_within`]`(mesh, start, goal, max_expanded)`, from the tree when one
    /// end is the one it grows from (`expanded`: this query's expansions). A new tree
    /// grows from the goal when only the start moved since the last query, else from the
    /// start: a query sharing no end with the last seeds a tree too, so that the first
    /// frame of a goal's drag after it is answered from a tree. (A tree's search expands
    /// what the plain one does; it indexes its nodes by face and keeps those into dead
    /// ends unexpanded.) `mesh` must be the mesh the tree was grown on (else
    /// [`Self::clear`] first).
    pub fn search(
        &mut self,
        mesh: &NavMesh,
        start: Point,
        goal: Point,
        max_expanded: usize,
    ) -> Searched {
        self.frame = TreeFrame::default();
        let (starts, goals) = match ends(mesh, start, goal) {
            Ok(faces) => faces,
            Err(answer) => return answer,
        };
        let last = self.last.replace([start, goal]);
        let from_start = match (&self.root, last) {
            (Some((r, _)), _) if *r == start => true,
            (Some((r, _)), _) if *r == goal => false,
            // The start moved and the goal stayed: a tree from the goal.
            (_, Some([s, g])) if s != start && g == goal => false,
            // Else from the start: a goal dragged next is answered from it.
            _ => true,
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
        (self.frame.fresh, self.frame.dropped) = (fresh, drop);
        (self.frame.nodes, self.frame.open) = (self.scratch.nodes.len(), self.scratch.heap.len());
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
        s.sweep = self.sweep;
        if fresh {
            let (root, faces) = self.root.as_ref().expect("a root");
            s.scratch.begin(mesh.sector.len());
            s.scratch.by_face.clear();
            s.scratch.by_face.resize(mesh.faces.start.len() - 1, NONE);
            (self.keyed, self.lift) = (to, 0.0);
            s.seed(*root, faces);
        } else {
            // The keys made for earlier goals stay lower bounds less the goal's moves.
            self.lift += (to - self.keyed).norm();
            self.keyed = to;
            s.lift = self.lift;
        }
        let scanned;
        (s.found, scanned) = best_made(&s);
        let found = match (s.resume(max_expanded), s.found) {
            (Stop::Capped, _) => Searched::Capped(s.expanded),
            (Stop::Done, Some(b)) => Searched::Found(path_of(&mut s, b)),
            (Stop::Done, None) => Searched::NoPath(s.expanded),
        };
        (self.frame.scanned, self.frame.expanded, self.frame.rekeyed) =
            (scanned, s.expanded, s.rekeyed);
        self.scratch = s.scratch;
        found
    }
}

/// The shortest way to the goal through the nodes `s` has made into the goal's faces, and
/// how many nodes those are.
fn best_made(s: &Search) -> (Option<Found>, usize) {
    let mut best: Option<Found> = None;
    let mut scanned = 0;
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
                best = Some(Found {
                    f,
                    root: n.root,
                    via,
                });
            }
            scanned += 1;
            k = s.scratch.link[k as usize];
        }
    }
    (best, scanned)
}

/// The path of way `b`: round its corner through a root made for the path alone.
fn path_of(s: &mut Search, b: Found) -> MeshPath {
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
                moves in prop::collection::vec((0u8..5, any::<prop::sample::Index>(), -1.5..1.5f64, -1.5..1.5f64), 1..24),
                sweep in 0usize..3,
            ) {
                // Random grid maps, one end fixed and the other moved in small steps (off
                // the cells' centres, into walls), by jumps, and in runs of steps one way
                // then a jump back (the lift grows past the keys' slack); now and then the
                // other end moved: every answer is the plain search's.
                let blocked: Vec<bool> = fill.iter().map(|&c| c < density).collect();
                let (rings, free) = cells(&blocked, w);
                prop_assume!(free.len() >= 2);
                let Some(mesh) = NavMesh::build(&rings, world(w as f64, w as f64)) else {
                    return Ok(());
                };
                // The open list re-keyed off the top alone, or all under the bound early
                // (past a sixteenth of the open list), or as the search has it.
                let mut tree = SearchTree::default();
                tree.sweep = [usize::MAX, 0, tree.sweep][sweep];
                let (mut s, mut g) = (free[start.index(free.len())], free[0]);
                for (kind, at, dx, dy) in &moves {
                    let step = |g: Point| pt((g.x + dx).clamp(0.0, w as f64), (g.y + dy).clamp(0.0, w as f64));
                    match kind {
                        0 => g = free[at.index(free.len())],
                        1 => s = free[at.index(free.len())],
                        2 => {
                            let back = g;
                            for _ in 0..8 {
                                g = step(g);
                                if let Err(e) = same(&mut tree, &mesh, s, g) {
                                    return Err(TestCaseError::fail(e));
                                }
                            }
                            g = back;
                        }
                        _ => g = step(g),
                    }
                    if let Err(e) = same(&mut tree, &mesh, s, g) {
                        return Err(TestCaseError::fail(e));
                    }
                }
            }
        }
    }
}
