//! The lazy graph's edit path ([`LazyGraph::edit_obstacles`]): follow an edit of a few
//! obstacles by asking again only what it may change, in four steps — match the polygons
//! before and after, renumber the nodes, decide which nodes are fresh (new, or blocked or
//! freed), and carry each known corner's list over.

use super::patch::{patch_rings, Patch};
use super::relist::Relister;
use super::{Known, LazyGraph, Seen, LAZY_WORK_PER_N2_LOG_N};
use crate::geom::{Bbox, Ring};
use crate::stages::visibility::angles;
use crate::stages::visibility::cache::{match_polygons, Matching};
use crate::stages::visibility::concave::PassFrom;
use crate::stages::visibility::grid::{edges_from_node, NodeScratch, Targets, WorkBudget};
use crate::stages::visibility::index::ObstacleIndex;
use crate::stages::visibility::outward::{window_hidden, Reach};
use crate::stages::visibility::Holes;
use crate::stages::visibility::{
    corner_off_world, neighbours_of, network_nodes, outside_world, VisibilityGraph,
};
use std::sync::Arc;

/// The share of the nodes an obstacle edit may change for [`LazyGraph::edit_obstacles`]
/// to follow it (past that a new graph costs about as much).
const EDIT_MAX_SHARE: f64 = 0.125;

/// What an edit changed, as the corners' carry-over asks it: the changed polygons' boxes
/// (moved or added, then gone), whether a moved one left the old polygons' box, the
/// nodes' new numbers (old → new, `u32::MAX` for gone) and which new nodes are fresh.
struct Edit<'a> {
    inflated: &'a [Ring],
    convex: bool,
    boxes: Vec<Bbox>,
    grew: bool,
    new_of: Vec<u32>,
    fresh: Vec<bool>,
}

impl LazyGraph {
    /// Follow an edit of a few obstacles (one dragged) instead of starting over:
    /// `inflated` must be this graph's banded polygons, in the same order, with a few of
    /// them changed, added or gone. A corner's neighbours can change only towards a node
    /// that is new (or became blocked or free) and along a segment that meets the box of a
    /// changed polygon, before or after the edit; every other segment sees the same edges
    /// in the same exact test. New corners, and one-way passes from a node that is gone,
    /// are asked afresh; the ends' passes run again. A known corner:
    ///
    /// - on concave obstacles keeps the rest of its list and asks its pass's questions
    ///   (tangent, taut, free) again only for those;
    /// - on convex ones keeps its whole list when every changed box lies beyond its pass's
    ///   reach (each direction it looked in was blocked nearer, by polygons that stayed)
    ///   or its directions to them are blocked by nearer polygons it saw; else it looks
    ///   again in those directions only.
    ///
    /// A convex pass that counted the directions leaving the polygons' box as blocked is
    /// asked afresh when a polygon moves out of that box. A big concave ring changed in
    /// one short run (a wall corner dragged, `patch.rs`) keeps the nodes of its other
    /// vertices, and its box is the changed run's. Returns `false`, the graph
    /// unchanged, when it does not apply (more than an eighth of the nodes and 16 changed,
    /// a ring visiting a point twice appearing or going): then make a new graph. `holes`
    /// says which of the new rings are rooms ([`Holes`]).
    pub fn edit_obstacles(
        &mut self,
        inflated: &Arc<Vec<Ring>>,
        holes: &Holes,
        convex: bool,
        world: Option<Bbox>,
    ) -> bool {
        let old = Arc::clone(&self.inflated);
        if convex != self.index.convex || world != self.world {
            return false;
        }
        let mut m = match_polygons(&old, inflated);
        // A big concave ring changed near one place keeps its other nodes.
        let patches = if convex {
            Vec::new()
        } else {
            patch_rings(&old, inflated, &mut m)
        };
        let changed_nodes = m.moving_nodes(inflated)
            + m.vanished.iter().map(|&j| old[j].len()).sum::<usize>()
            + patches.iter().map(|p| p.changed).sum::<usize>();
        if changed_nodes as f64 > EDIT_MAX_SHARE * self.len() as f64 + 16.0 {
            return false;
        }
        let mut index = ObstacleIndex::with_holes(inflated, holes, convex);
        if index.bridged != self.index.bridged {
            return false;
        }
        let boxes: Vec<Bbox> = (m.moving.iter().map(|&i| Bbox::of(&inflated[i])))
            .chain(m.vanished.iter().map(|&j| Bbox::of(&old[j])))
            .chain(patches.iter().map(|p| p.bbox))
            .collect();
        // A convex pass may have taken the directions leaving the polygons' box as free
        // of polygons (`visit_outward`): a polygon moved out of it breaks that.
        let grew = !boxes[..m.moving.len()]
            .iter()
            .all(|b| inside_grid(&self.index, b));
        let mut scratch = NodeScratch::new(inflated);
        let (mut g, new_of, old_of) = self.renumber((&m, &patches), inflated, &scratch);
        let fresh = self.mark_fresh(&mut g, &mut index, &old_of, &boxes);
        let edit = Edit {
            inflated,
            convex,
            boxes,
            grew,
            new_of,
            fresh,
        };
        // The edit asks again what it may change in whole lists.
        self.finish_partials();
        let (corners, seen) = self.carry_corners(&edit, &mut g, &mut index, &mut scratch);
        // (No edges: a plan shows those of the nodes its query asks, from their lists.)
        (self.graph, self.corners, self.index, self.scratch) = (g, corners, index, scratch);
        self.seen = seen;
        self.inflated = Arc::clone(inflated);
        let k = self.len();
        self.sees_goal = vec![false; k];
        (self.asked, self.asked_mark) = (Vec::new(), vec![false; k]);
        self.budget = WorkBudget::new(k, LAZY_WORK_PER_N2_LOG_N);
        self.index.work = 0;
        self.passes = 0;
        self.in_parts = false;
        self.ends_passes([true, true]);
        true
    }

    /// The nodes after the edit (no edges, nothing blocked yet) and the numbering both
    /// ways (old → new and new → old, `MAX` for none): matched polygons keep their
    /// vertices in order.
    fn renumber(
        &self,
        (m, patches): (&Matching, &[Patch]),
        inflated: &[Ring],
        scratch: &NodeScratch,
    ) -> (VisibilityGraph, Vec<u32>, Vec<usize>) {
        let (k0, ends) = (
            self.len(),
            [self.graph.nodes[0], self.graph.nodes[self.len() - 1]],
        );
        let (nodes, owner) = network_nodes(ends[0], ends[1], inflated);
        let k = nodes.len();
        let mut new_of = vec![u32::MAX; k0];
        (new_of[0], new_of[k0 - 1]) = (0, k as u32 - 1);
        for (i, j) in m.matched.iter().enumerate() {
            if let Some(j) = *j {
                let (a, b) = (self.scratch.first_node[j], scratch.first_node[i]);
                for t in 0..inflated[i].len() {
                    new_of[a + t] = (b + t) as u32;
                }
            }
        }
        for p in patches {
            let (a, b) = (self.scratch.first_node[p.old], scratch.first_node[p.new]);
            for (t, &was) in p.map.iter().enumerate() {
                if was != u32::MAX {
                    new_of[a + was as usize] = (b + t) as u32;
                }
            }
        }
        let mut old_of = vec![usize::MAX; k];
        for (o, &n) in new_of.iter().enumerate() {
            if n != u32::MAX {
                old_of[n as usize] = o;
            }
        }
        let g = VisibilityGraph {
            nodes,
            node_polygon: owner,
            blocked: vec![false; k],
            ..Default::default()
        };
        (g, new_of, old_of)
    }

    /// Set the new nodes' blocked flags (the old one where nothing around the node
    /// changed) and say which nodes are fresh: new, or blocked or freed by the edit.
    fn mark_fresh(
        &self,
        g: &mut VisibilityGraph,
        index: &mut ObstacleIndex,
        old_of: &[usize],
        boxes: &[Bbox],
    ) -> Vec<bool> {
        let world = self.world;
        let k = g.nodes.len();
        let mut fresh = vec![false; k];
        for v in 0..k {
            let p = g.nodes[v];
            let was = old_of[v];
            g.blocked[v] = if was != usize::MAX && !boxes.iter().any(|b| b.contains(p)) {
                self.graph.blocked[was]
            } else {
                index.containing(p).is_some()
                    || if g.node_polygon[v].is_some() {
                        corner_off_world(&world, p)
                    } else {
                        outside_world(&world, p)
                    }
            };
            fresh[v] = was == usize::MAX || g.blocked[v] != self.graph.blocked[was];
        }
        fresh
    }

    /// Each known corner's list and what its pass saw, carried over to the new numbering
    /// (see [`Self::edit_obstacles`]): kept, asked again where the edit may change it, or
    /// left unknown (asked afresh) when it is fresh or its one-way pass's node is.
    fn carry_corners(
        &mut self,
        e: &Edit,
        g: &mut VisibilityGraph,
        index: &mut ObstacleIndex,
        scratch: &mut NodeScratch,
    ) -> (Vec<Option<Known>>, Vec<Seen>) {
        let (k0, k) = (self.len(), g.nodes.len());
        let (new_of, fresh) = (&e.new_of, &e.fresh);
        let mut old_corners = std::mem::take(&mut self.corners);
        let mut old_seen = std::mem::take(&mut self.seen);
        let mut corners: Vec<Option<Known>> = vec![None; k];
        let mut seen = vec![Seen::unknown(); k];
        // Only the concave passes are relisted (the convex ones look again by angle).
        let mut relister = (!e.convex).then(|| Relister::new(&g.nodes, fresh));
        for o in 0..k0 {
            let (Some(known), u) = (old_corners[o].take(), new_of[o]) else {
                continue;
            };
            if u == u32::MAX {
                continue;
            }
            let u = u as usize;
            let (from, mut list) = match known {
                Known::All(l) => (None, l),
                Known::From(f, l) => match new_of[f as usize] {
                    u32::MAX => continue,
                    f => (Some(f as usize), l),
                },
                Known::Stale | Known::Partial(_) => {
                    corners[u] = Some(Known::Stale);
                    continue;
                }
            };
            if fresh[u] || from.is_some_and(|f| fresh[f]) {
                continue;
            }
            keep(&mut list, |w| {
                *w = new_of[*w as usize];
                *w != u32::MAX
            });
            if e.convex {
                if e.grew && old_seen[o].reach.exits {
                    continue;
                }
                let view = Window {
                    boxes: &e.boxes,
                    from,
                    list,
                    seen: std::mem::replace(&mut old_seen[o], Seen::unknown()),
                };
                if let Some((list, s)) = reask_convex(g, index, e.inflated, scratch, u, view) {
                    seen[u] = s;
                    corners[u] = Some(match from {
                        Some(f) => Known::From(f as u32, list),
                        None => Known::All(list),
                    });
                }
                continue;
            }
            let Some(pass) = PassFrom::new(g, index, u, 0, from.map(|f| g.nodes[f])) else {
                continue;
            };
            let Some(relister) = relister.as_mut() else {
                continue;
            };
            let next = relister.relist(g, index, (&pass, u), &list, &e.boxes);
            corners[u] = Some(match from {
                Some(f) => Known::From(f as u32, next),
                None => Known::All(next),
            });
        }
        (corners, seen)
    }
}

/// What [`reask_convex`] asks again: a known convex corner's list and what its pass saw,
/// the node it was reached from (a one-way pass) and the changed polygons' boxes.
struct Window<'a> {
    boxes: &'a [Bbox],
    from: Option<usize>,
    list: Vec<u32>,
    seen: Seen,
}

/// A known convex corner's list after an edit (see [`LazyGraph::edit_obstacles`]), or
/// `None` when it lies in a changed box (its whole pass runs again). It stands as it was
/// when every changed box lies beyond the pass's reach, or when its directions are settled
/// by polygons nearer than every changed box (its own wedges, the taut rule, the shadows
/// it saw: [`window_hidden`]); a segment meeting no changed box sees the same exact test.
/// Else those directions are looked in again, by a pass that skips every other direction,
/// and the rest of the list is kept. That pass runs 1e-6 wider than the boxes' directions
/// (1e-9 wider decides which answer a direction takes), far over the angle sets' guard,
/// so where its answer is taken it gives a whole pass's. The reach becomes the larger:
/// outside the window the old pass's blocking polygons all stayed. Shadows that may be a
/// changed polygon's (not surely nearer than every changed box) are dropped.
fn reask_convex(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Ring],
    s: &mut NodeScratch,
    u: usize,
    w: Window,
) -> Option<(Vec<u32>, Seen)> {
    let pu = g.nodes[u];
    let near = (w.boxes.iter()).fold(f64::INFINITY, |d, b| d.min(b.distance_to(pu)));
    // Guards for the float distance and the float reach.
    let nearer = near / (1.0 + 1e-9) - 1e-9;
    let mut seen = w.seen;
    keep(&mut seen.shadows, |s| s.0 < nearer);
    if near > seen.reach.far * (1.0 + 1e-9) + 1e-9 {
        return Some((w.list, seen));
    }
    let (mut asked, mut looked) = (Vec::new(), Vec::new());
    for b in w.boxes {
        let (lo, hi) = angles::box_span(pu, b)?;
        let wider = |m: f64| (angles::wrap(lo - m), angles::wrap(hi + m));
        let ((a, b), (c, d)) = (wider(1e-9), wider(1e-6));
        angles::push(&mut asked, a, b);
        angles::push(&mut looked, c, d);
    }
    let nb = g.node_polygon[u].map(|pv| neighbours_of(inflated, pv));
    let from = w.from.map(|f| g.nodes[f]);
    if window_hidden((pu, nb, from), &seen.shadows, nearer, &asked, &mut s.probe) {
        return Some((w.list, seen));
    }
    angles::merge(&mut looked);
    let mut skip = Vec::new();
    angles::complement(&looked, &mut skip);
    let direction = |v: u32| angles::pseudo(g.nodes[v as usize] - pu);
    let mut list: Vec<u32> = w.list;
    keep(&mut list, |v| !angles::within(&asked, direction(*v)));
    let targets = from.map_or(Targets::All, Targets::From);
    let before = g.edges.len();
    let reach = edges_from_node(g, index, inflated, u, targets, s, &skip);
    let k = g.nodes.len() as u32;
    for i in before..g.edges.len() {
        let [a, b] = g.edges[i];
        let v = if a as usize == u { b } else { a };
        if v != 0 && v != k - 1 && angles::within(&asked, angles::pseudo(g.nodes[v as usize] - pu))
        {
            list.push(v);
        }
    }
    g.edges.truncate(before);
    seen.reach = Reach {
        far: seen.reach.far.max(reach.far),
        exits: seen.reach.exits || reach.exits,
    };
    Some((list, seen))
}

/// Keep the entries of `v` that `keep` (which may change them) says, in order: a plain
/// loop, where each `retain` closure is a bigger copy in the wasm.
fn keep<T: Copy>(v: &mut Vec<T>, mut keep: impl FnMut(&mut T) -> bool) {
    let mut n = 0;
    for i in 0..v.len() {
        let mut x = v[i];
        if keep(&mut x) {
            v[n] = x;
            n += 1;
        }
    }
    v.truncate(n);
}

/// Whether box `b` lies within the grid of `index` (closed).
fn inside_grid(index: &ObstacleIndex, b: &Bbox) -> bool {
    let (o, w, h) = (
        index.origin,
        index.nx as f64 * index.cell,
        index.ny as f64 * index.cell,
    );
    b.min_x >= o.x && b.min_y >= o.y && b.max_x <= o.x + w && b.max_y <= o.y + h
}
