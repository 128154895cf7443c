//! What an obstacle edit changed, for [`super::EditableMesh`]: which rings
//! ([`changed`]) and where in them ([`region`]), which bounds the cavity a patch redoes.

use super::{counted, key};
use crate::geom::{dist_point_segment, winding_number, Point, Ring};
use crate::stages::mesh::NONE;

/// Where an edit changed the rings: the corners it moved (old and new places), the
/// unmoved corners at the ends of the sides it changed, and the old corners there.
pub(super) struct Region {
    pub moved: Vec<Point>,
    pub ends: Vec<Point>,
    pub seeds: Vec<Point>,
}

/// The [`Region`] of an edit that took the rings `olds` out and put `news` in: where the
/// k-th of each have as many corners and most of them stay (a dragged corner), only the
/// corners that moved and their sides; otherwise the whole rings.
pub(super) fn region(olds: &[&Ring], news: &[&Ring]) -> Region {
    let mut r = Region {
        moved: Vec::new(),
        ends: Vec::new(),
        seeds: Vec::new(),
    };
    let paired = olds.len() == news.len();
    for k in 0..olds.len().max(news.len()) {
        let (old, new) = (
            olds.get(k).filter(|o| counted(o)),
            news.get(k).filter(|n| counted(n)),
        );
        if let (true, Some(old), Some(new)) = (paired, old, new) {
            let n = old.len();
            let diff: Vec<usize> = (0..n)
                .filter(|&v| new.len() == n && old[v] != new[v])
                .collect();
            if new.len() == n && 2 * diff.len() <= n {
                for &v in &diff {
                    r.moved.extend([old[v], new[v]]);
                    r.seeds.push(old[v]);
                    for nb in [(v + n - 1) % n, (v + 1) % n] {
                        if old[nb] == new[nb] {
                            r.ends.push(old[nb]);
                            r.seeds.push(old[nb]);
                        }
                    }
                }
                continue;
            }
        }
        for ring in old.iter().chain(&new) {
            r.moved.extend(ring.iter());
        }
        r.seeds.extend(old.iter().flat_map(|o| o.iter()));
    }
    r
}

/// The rings of `old` that are not in `new` and those of `new` not in `old`, as indices
/// (each ring matched once: a multiset difference).
pub(super) fn changed(old: &[Ring], new: &[Ring]) -> (Vec<usize>, Vec<usize>) {
    // Rings listed by their first corner (rings that differ there differ), in the
    // vertices' own map type: one copy of the hash table's code in the wasm.
    let tag = |r: &Ring| r.first().map_or((0, 0), |p| key(*p));
    let mut head = crate::stages::mesh::VertexIndex::default();
    head.reserve(old.len());
    let mut next = vec![NONE; old.len()];
    for (i, r) in old.iter().enumerate() {
        if let Some(h) = head.insert(tag(r), i as u32) {
            next[i] = h;
        }
    }
    let mut used = vec![false; old.len()];
    let mut added = Vec::new();
    for (j, r) in new.iter().enumerate() {
        let mut i = head.get(&tag(r)).copied().unwrap_or(NONE);
        while i != NONE && (used[i as usize] || old[i as usize] != *r) {
            i = next[i as usize];
        }
        if i == NONE {
            added.push(j);
        } else {
            used[i as usize] = true;
        }
    }
    let removed = (0..old.len()).filter(|&i| !used[i]).collect();
    (removed, added)
}

/// Whether an edit that took the rings `olds` out and put `news` in leaves every way
/// between the ends `[s, g]` no longer than `length` as it was (the free part it runs
/// through the same), so that a shortest path of that length before the edit is one
/// still. Such a way lies in the ellipse E of the points x with |x − s| + |x − g| ≤
/// `length`, which is convex and holds s. When no changed ring's side comes within E
/// (each side's least sum is past `length`, by a margin far above rounding), each ring
/// winds one number round all of E, so the edit changes the summed winding (the mesh's
/// rule of free and blocked) by one number all over E: its change at s, none when the
/// windings round s sum as before. An edit near the path (which may open a shortcut, or
/// close the way) is never kept: the rings' sides are then within E.
pub(super) fn leaves_ways([s, g]: [Point; 2], length: f64, olds: &[Ring], news: &[Ring]) -> bool {
    let reach = length * (1.0 + 1e-9);
    if !reach.is_finite() {
        return false;
    }
    let beyond = |r: &Ring| {
        let n = r.len();
        (0..n).all(|i| side_beyond([s, g], r[i], r[(i + 1) % n], reach))
    };
    let wound = |rings: &[Ring]| rings.iter().map(|r| winding_number(s, r)).sum::<i32>();
    olds.iter().chain(news).all(beyond) && wound(olds) == wound(news)
}

/// Whether every point x of the segment a b has |x − s| + |x − g| > `reach` (to within
/// rounding: the caller's margin is far above it).
fn side_beyond([s, g]: [Point; 2], a: Point, b: Point, reach: f64) -> bool {
    // The distances to the side bound the sum from below: most sides are decided so.
    if dist_point_segment(s, a, b) + dist_point_segment(g, a, b) > reach {
        return true;
    }
    // The sum is convex along the side: its least value by ternary search (each step
    // keeps the least, to within rounding; 100 steps leave (2/3)^100 of the side).
    let sum = |t: f64| {
        let x = a + (b - a) * t;
        (x - s).norm() + (x - g).norm()
    };
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..100 {
        let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        if sum(m1) <= sum(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    sum((lo + hi) / 2.0) > reach
}
