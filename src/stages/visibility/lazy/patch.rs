//! Rings an obstacle edit changed in a short run of vertices (a wall corner dragged: the
//! wall's whole outline comes out of the union again, equal but near the corner), for
//! [`LazyGraph::edit_obstacles`]: the ring's other vertices keep their nodes, and the
//! edit's box is that of the changed run, not of the whole wall (which, on a map whose
//! walls are one outline, is the map: every corner was asked again).
//!
//! [`LazyGraph::edit_obstacles`]: super::LazyGraph::edit_obstacles

use crate::geom::{signed_area2, Bbox, Point, Ring};
use crate::stages::visibility::cache::Matching;

/// Rings shorter than this are taken as wholly changed (a patch saves little there).
const PATCH_MIN: usize = 32;
/// Vertices a patch may change on either side (before or after), at most.
const PATCH_MAX: usize = 16;

/// A new ring paired with an old one it equals but for a run of vertices.
pub(super) struct Patch {
    /// The ring's index after the edit and before it.
    pub(super) new: usize,
    pub(super) old: usize,
    /// For each vertex of the new ring, the old ring's vertex it keeps (`u32::MAX`: none).
    pub(super) map: Vec<u32>,
    /// Vertices of the new ring without an old one.
    pub(super) changed: usize,
    /// The box of every edge in one ring and not the other (the changed runs, each with
    /// its two kept ends): outside it both rings have the same edges and windings.
    pub(super) bbox: Bbox,
}

/// Pair the big rings of `m.moving` with those of `m.vanished` that differ from them in
/// one short run (same orientation), taking the pairs out of `m`.
pub(super) fn patch_rings(old: &[Ring], new: &[Ring], m: &mut Matching) -> Vec<Patch> {
    let mut patches = Vec::new();
    for &i in &m.moving {
        if new[i].len() < PATCH_MIN {
            continue;
        }
        let taken = |j: &usize| patches.iter().any(|p: &Patch| p.old == *j);
        let found = (m.vanished.iter())
            .filter(|j| !taken(j) && old[**j].len().abs_diff(new[i].len()) <= PATCH_MAX)
            .find_map(|&j| {
                patch(&old[j], &new[i]).map(|(map, changed, bbox)| (j, map, changed, bbox))
            });
        if let Some((j, map, changed, bbox)) = found {
            patches.push(Patch {
                new: i,
                old: j,
                map,
                changed,
                bbox,
            });
        }
    }
    m.moving.retain(|i| !patches.iter().any(|p| p.new == *i));
    m.vanished.retain(|j| !patches.iter().any(|p| p.old == *j));
    patches
}

/// Ring `b` as ring `a` with one run of vertices replaced (a few, on either side), both
/// the same way round: the vertex map, how many vertices of `b` are new, and the changed
/// edges' box. The run's two kept ends count as changed (their neighbours moved, and the
/// visibility passes read a corner's neighbours).
fn patch(a: &[Point], b: &[Point]) -> Option<(Vec<u32>, usize, Bbox)> {
    let (na, nb) = (a.len(), b.len());
    if (signed_area2(a) > 0.0) != (signed_area2(b) > 0.0) {
        return None;
    }
    // A vertex of `a` outside the changed run, found in `b`; the runs equal from there on
    // either way round are what is kept.
    for p in [0, na / 3, 2 * na / 3] {
        let Some(q) = b.iter().position(|&v| v == a[p]) else {
            continue;
        };
        let same = |s: usize, back: bool| {
            let (i, j) = if back {
                ((p + na - s % na) % na, (q + nb - s % nb) % nb)
            } else {
                ((p + s) % na, (q + s) % nb)
            };
            a[i] == b[j]
        };
        let most = na.min(nb);
        let ahead = (0..most).take_while(|&s| same(s, false)).count();
        let behind = (1..most - ahead + 1).take_while(|&s| same(s, true)).count();
        let common = ahead + behind;
        // The kept ends are changed too: two fewer kept.
        if common < 2 || common > most || na - common + 2 > PATCH_MAX || nb - common + 2 > PATCH_MAX
        {
            continue;
        }
        // The kept run starts `behind` before (p, q); its two ends are left out.
        let (a0, b0) = ((p + na - behind) % na, (q + nb - behind) % nb);
        let mut map = vec![u32::MAX; nb];
        for s in 1..common - 1 {
            map[(b0 + s) % nb] = ((a0 + s) % na) as u32;
        }
        // The changed runs with their ends: from the kept run's last vertex round to its
        // first.
        let run = |r: &[Point], at: usize, len: usize| {
            let n = r.len();
            let pts: Vec<Point> = (0..len).map(|s| r[(at + s) % n]).collect();
            Bbox::of(&pts)
        };
        let (ra, rb) = (
            run(a, a0 + common - 1, na - common + 2),
            run(b, b0 + common - 1, nb - common + 2),
        );
        let bbox = Bbox {
            min_x: ra.min_x.min(rb.min_x),
            min_y: ra.min_y.min(rb.min_y),
            max_x: ra.max_x.max(rb.max_x),
            max_y: ra.max_y.max(rb.max_y),
        };
        let changed = map.iter().filter(|&&t| t == u32::MAX).count();
        return Some((map, changed, bbox));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;
    use crate::stages::visibility::LazyGraph;
    use std::sync::Arc;

    /// A comb (counter-clockwise, maths axes): a bar 0 ≤ y ≤ 4 and `teeth` teeth 2 wide
    /// up to y = 14, 2 apart; 4 × teeth vertices.
    fn comb(teeth: usize) -> Ring {
        let w = 4.0 * teeth as f64 - 2.0;
        let mut r = vec![pt(0.0, 0.0), pt(w, 0.0)];
        for t in (0..teeth).rev() {
            let x = 4.0 * t as f64;
            r.extend([pt(x + 2.0, 14.0), pt(x, 14.0)]);
            if t > 0 {
                r.extend([pt(x, 4.0), pt(x - 2.0, 4.0)]);
            }
        }
        r
    }

    #[test]
    fn a_ring_with_one_vertex_moved_keeps_the_others_but_that_ones_neighbours() {
        let a = comb(10);
        let mut b = a.clone();
        b[7] = pt(b[7].x + 0.5, b[7].y + 0.25);
        // The same ring from another first vertex.
        b.rotate_left(11);
        let (map, changed, bbox) = patch(&a, &b).expect("a patch");
        assert_eq!(changed, 3);
        for (t, &was) in map.iter().enumerate() {
            if was == u32::MAX {
                assert!([6, 7, 8].contains(&((t + 11) % 40)), "vertex {t} of b");
            } else {
                assert_eq!(a[was as usize], b[t]);
            }
        }
        // b[36] is a[7] moved (36 + 11 = 7 + 40).
        assert_eq!(Bbox::of(&[a[6], a[7], a[8], b[36]]), bbox);
        // Turned the other way round, it is no patch.
        let back: Ring = b.iter().rev().copied().collect();
        assert!(patch(&a, &back).is_none());
    }

    #[test]
    fn a_dragged_corner_of_a_big_ring_is_followed_as_a_fresh_graph_sees_it() {
        let mut next = {
            let mut s = 12345u64;
            move |n: u64| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (s >> 33) % n
            }
        };
        let ends = [
            (pt(-5.0, 20.0), pt(45.0, 20.0)),
            (pt(3.0, 10.0), pt(35.0, 8.0)),
        ];
        for trial in 0..24 {
            let (start, goal) = ends[trial % 2];
            let before = comb(10);
            let mut after = before.clone();
            // A tooth's top corner dragged within its gap.
            let v = 2 + 4 * next(9) as usize + next(2) as usize;
            let (dx, dy) = (next(9) as f64 / 8.0 - 0.5, next(9) as f64 / 4.0 - 1.0);
            after[v] = pt(after[v].x + dx, after[v].y + dy);
            let (before, after) = (Arc::new(vec![before]), Arc::new(vec![after]));
            let mut g = LazyGraph::shared(start, goal, before, false, None);
            let k = g.len();
            let mut out = Vec::new();
            let asks: Vec<(usize, Option<usize>)> = (1..k - 1)
                .map(|u| (u, (next(3) == 0).then(|| next(k as u64) as usize)))
                .collect();
            for &(u, from) in &asks {
                g.neighbours(u, from, &mut out);
            }
            // 40 vertices of 42 nodes changed as a whole ring: only the patch follows it.
            assert!(
                g.edit_obstacles(&after, &Default::default(), false, None),
                "trial {trial}"
            );
            let mut fresh = LazyGraph::shared(start, goal, after, false, None);
            let mut want = Vec::new();
            for &(u, from) in asks.iter().chain(&[(0, None), (k - 1, None)]) {
                g.neighbours(u, from, &mut out);
                fresh.neighbours(u, from, &mut want);
                out.sort_unstable();
                want.sort_unstable();
                assert_eq!(out, want, "trial {trial}: node {u} from {from:?}");
            }
        }
    }
}
