//! Stage 6 (obstacles), outlines that cross themselves. The paper's objects are simple
//! polygons; a drawn or imported outline may not be. Without `convexify` such a polygon
//! is the region its outline winds around, by the nonzero rule (SVG's default
//! `fill-rule`, and what "start is inside obstacle i" already reads): a bow-tie is two
//! triangles touching at a point, a loop that curls back the other way leaves a hole.
//!
//! The outline is cut where it crosses or touches itself into loops that no longer cross
//! (Seifert's smoothing: each cut keeps both loops' directions, so the winding number of
//! every point is the sum of the loops' windings). Loops nest; a loop's inside winds as
//! much as its outside plus its own turn (±1). A loop where the winding changes between
//! zero and non-zero is an outer ring (zero outside) or a hole (zero inside) of the
//! region; the others (a loop inside a loop turning the same way) bound nothing. The
//! obstacle stage then plans around the regions as around any polygons with holes.
//!
//! ```
//! use turnpath::geom::pt;
//! use turnpath::stages::nonzero::{nonzero_regions, Reading};
//! // A bow-tie: two triangles meeting at (1, 1).
//! let bowtie = vec![pt(0.0, 0.0), pt(2.0, 2.0), pt(2.0, 0.0), pt(0.0, 2.0)];
//! let Reading::Regions(regions) = nonzero_regions(&bowtie) else { panic!() };
//! assert_eq!(regions.len(), 2);
//! assert!(regions.iter().all(|r| r.exterior.len() == 3 && r.interiors.is_empty()));
//! ```

use crate::geom::{
    line_intersection, on_boundary, on_segment, orient, segments_cross_properly, signed_area2,
    winding_number, Bbox, Orientation, Point, Polygon, Ring,
};
use std::collections::HashMap;

/// Most places one outline may cross or touch itself before it is refused as too tangled
/// (bounded work: the regions cost about the square of this).
pub const MAX_SELF_CROSSINGS: usize = 1000;

/// How an outline reads by the nonzero rule.
#[derive(Debug, Clone, PartialEq)]
pub enum Reading {
    /// It neither crosses nor touches itself: the polygon as it is.
    Simple,
    /// The regions it winds around (possibly none, when every loop cancels): each an
    /// exterior ring (counter-clockwise in maths axes) with its holes (clockwise).
    Regions(Vec<Polygon>),
    /// It crosses or touches itself more than [`MAX_SELF_CROSSINGS`] times.
    TooTangled,
}

/// The proper crossings' points (a map, not a set: the same map type as elsewhere in the
/// engine, so the wasm holds one copy of its code).
type Crossings = HashMap<(u64, u64), usize>;

fn key(p: Point) -> (u64, u64) {
    ((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits())
}

/// Read `poly` by the nonzero rule (module doc).
pub fn nonzero_regions(poly: &[Point]) -> Reading {
    let n = poly.len();
    if n < 3 {
        return Reading::Simple;
    }
    let Some((splits, crossings)) = split_points(poly) else {
        return Reading::TooTangled;
    };
    // The outline with every contact point inserted along its edges, in order.
    let mut seq: Vec<Point> = Vec::with_capacity(n);
    for (i, mut pts) in splits.into_iter().enumerate() {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let d = b - a;
        crate::geom::sort_by_f64_key(&mut pts, |p| (p - a).dot(&d));
        seq.push(a);
        seq.extend(pts.into_iter().filter(|&p| p != a && p != b));
    }
    seq.dedup();
    while seq.len() > 1 && seq.first() == seq.last() {
        seq.pop();
    }
    match cut_loops(&seq, &crossings) {
        Some(loops) => Reading::Regions(regions(loops)),
        None => Reading::Simple,
    }
}

/// Points where each edge meets another part of the outline: proper crossings (computed
/// once per pair, so both edges share the point; also returned as a set) and vertices
/// lying on an edge. `None` past [`MAX_SELF_CROSSINGS`]. A sweep over the edges' boxes
/// by x.
#[allow(clippy::type_complexity)]
fn split_points(poly: &[Point]) -> Option<(Vec<Vec<Point>>, Crossings)> {
    let n = poly.len();
    let edge = |i: usize| (poly[i], poly[(i + 1) % n]);
    let boxes: Vec<Bbox> = (0..n)
        .map(|i| {
            let (a, b) = edge(i);
            Bbox::of(&[a, b])
        })
        .collect();
    let mut splits: Vec<Vec<Point>> = vec![Vec::new(); n];
    let mut contacts = 0usize;
    let mut crossings = Crossings::new();
    crate::geom::overlapping_pairs(&boxes, &mut |i, j| {
        let ((a, b), (c, d)) = (edge(i), edge(j));
        if segments_cross_properly(a, b, c, d) {
            if let Some(x) = canonical_crossing((a, b), (c, d)) {
                splits[i].push(x);
                splits[j].push(x);
                crossings.insert(key(x), 0);
                contacts += 1;
            }
        } else {
            // A vertex inside the other edge (a touch, or an edge folding back along
            // its neighbour); shared end vertices are not contacts.
            for (p, e) in [(c, i), (d, i), (a, j), (b, j)] {
                let (u, v) = edge(e);
                if p != u && p != v && on_segment(p, u, v) {
                    splits[e].push(p);
                    contacts += 1;
                }
            }
        }
        contacts <= MAX_SELF_CROSSINGS
    });
    if contacts > MAX_SELF_CROSSINGS {
        return None;
    }
    Some((splits, crossings))
}

/// The crossing point of two edges' lines, the same bits whichever way each edge runs and
/// whichever comes first: an outline that runs back along one of its edges crosses a third
/// edge there twice, and the two passes must meet at one point, not at two a rounding
/// apart (which would cut the outline at a point it passes three times).
fn canonical_crossing(e: (Point, Point), f: (Point, Point)) -> Option<Point> {
    let sorted = |(p, q): (Point, Point)| {
        if (p.x, p.y) <= (q.x, q.y) {
            (p, q)
        } else {
            (q, p)
        }
    };
    let (e, f) = (sorted(e), sorted(f));
    let ((a, b), (c, d)) = if (e.0.x, e.0.y, e.1.x, e.1.y) <= (f.0.x, f.0.y, f.1.x, f.1.y) {
        (e, f)
    } else {
        (f, e)
    };
    line_intersection(a, b, c, d)
}

/// Cut a closed sequence of points where it crosses itself: at a point passed twice
/// where the two passes cross (a proper crossing, or a vertex whose passes interleave),
/// each pass's way in continues with the other's way out. The loops that result do not
/// cross and keep the outline's directions. `None` when nothing is cut. At a point passed
/// three times or more, the ways in and out are paired as [`pair_without_crossing`] says.
/// Loops without area are dropped.
fn cut_loops(seq: &[Point], crossings: &Crossings) -> Option<Vec<Ring>> {
    let l = seq.len();
    let mut passes: HashMap<(u64, u64), Vec<usize>> = HashMap::new();
    for (k, &p) in seq.iter().enumerate() {
        passes.entry(key(p)).or_default().push(k);
    }
    let mut next: Vec<usize> = (0..l).map(|k| (k + 1) % l).collect();
    let mut cut = false;
    for (kp, ks) in &passes {
        if let [k1, k2] = ks[..] {
            if crossings.contains_key(kp) || interleaved(seq, k1, k2) {
                (next[k1], next[k2]) = (next[k2], next[k1]);
                cut = true;
            }
        } else if ks.len() > 2 {
            cut |= pair_without_crossing(seq, ks, &mut next);
        }
    }
    if !cut {
        return None;
    }
    let mut seen = vec![false; l];
    let mut loops: Vec<Ring> = Vec::new();
    for k0 in 0..l {
        let mut k = k0;
        let mut lp: Ring = Vec::new();
        while !seen[k] {
            seen[k] = true;
            lp.push(seq[k]);
            k = next[k];
        }
        if lp.len() >= 3 && signed_area2(&lp) != 0.0 {
            loops.push(lp);
        }
    }
    Some(loops)
}

/// At a point `seq[k]` passed at each `k` of `ks` (three or more times), pair each way in
/// with a way out so that no two of the loops cross there: by angle around the point, a
/// way in is a `(` and a way out a `)`, matched as brackets are (counter-clockwise, from
/// where the count is lowest). Any pairing keeps every point's winding number (the edges
/// are the same); leaving the passes as they are, as at a point passed twice that only
/// touches, can leave loops that cross (three edges through one crossing point). Whether
/// the pairing changed.
fn pair_without_crossing(seq: &[Point], ks: &[usize], next: &mut [usize]) -> bool {
    let l = seq.len();
    let x = seq[ks[0]];
    let angle = |p: Point| (p.y - x.y).atan2(p.x - x.x);
    // (angle, +1 for a way in at pass k or −1 for a way out, k)
    let mut rays: Vec<(f64, i32, usize)> = ks
        .iter()
        .flat_map(|&k| {
            [
                (angle(seq[(k + l - 1) % l]), 1, k),
                (angle(seq[(k + 1) % l]), -1, k),
            ]
        })
        .collect();
    // By angle, ties by step (+1 first): two passes of the one stable f64-key sort.
    crate::geom::sort_by_f64_key(&mut rays, |r| -f64::from(r.1));
    crate::geom::sort_by_f64_key(&mut rays, |r| r.0);
    let mut depth = 0;
    let mut start = 0;
    let mut lowest = 0;
    for (i, r) in rays.iter().enumerate() {
        depth += r.1;
        if depth < lowest {
            (lowest, start) = (depth, i + 1);
        }
    }
    let was: Vec<usize> = ks.iter().map(|&k| next[k]).collect();
    let mut open: Vec<usize> = Vec::new();
    for t in 0..rays.len() {
        let (_, kind, k) = rays[(start + t) % rays.len()];
        if kind > 0 {
            open.push(k);
        } else if let Some(k_in) = open.pop() {
            next[k_in] = (k + 1) % l;
        }
    }
    ks.iter().zip(&was).any(|(&k, &w)| next[k] != w)
}

/// Whether the two passes through `seq[k1] == seq[k2]` cross there: the second pass's
/// neighbours lie strictly on opposite sides of the first pass's two rays.
fn interleaved(seq: &[Point], k1: usize, k2: usize) -> bool {
    let l = seq.len();
    let x = seq[k1];
    let (a, b) = (seq[(k1 + l - 1) % l], seq[(k1 + 1) % l]);
    let (c, d) = (seq[(k2 + l - 1) % l], seq[(k2 + 1) % l]);
    // Strictly inside the counter-clockwise sector from ray x→u to ray x→v.
    let in_sector = |u: Point, v: Point, r: Point| -> Option<bool> {
        let (ur, rv) = (orient(x, u, r), orient(x, r, v));
        if ur == Orientation::Collinear || rv == Orientation::Collinear {
            return None;
        }
        let ccw = Orientation::CounterClockwise;
        Some(if orient(x, u, v) == ccw {
            ur == ccw && rv == ccw
        } else {
            ur == ccw || rv == ccw
        })
    };
    match (in_sector(a, b, c), in_sector(a, b, d)) {
        (Some(p), Some(q)) => p != q,
        _ => false,
    }
}

/// The outer rings and holes among non-crossing loops (module doc).
fn regions(mut loops: Vec<Ring>) -> Vec<Polygon> {
    // Largest first, so a loop's container comes before it.
    crate::geom::sort_by_f64_key(&mut loops, |l| -signed_area2(l).abs());
    let boxes: Vec<Bbox> = loops.iter().map(|l| Bbox::of(l)).collect();
    let m = loops.len();
    let mut parent: Vec<Option<usize>> = vec![None; m];
    // Winding just inside each loop.
    let mut inside = vec![0i32; m];
    for i in 0..m {
        parent[i] = (0..i).rev().find(|&j| {
            boxes[j].min_x <= boxes[i].min_x
                && boxes[j].min_y <= boxes[i].min_y
                && boxes[j].max_x >= boxes[i].max_x
                && boxes[j].max_y >= boxes[i].max_y
                && contains(&loops[j], &loops[i])
        });
        let turn = if signed_area2(&loops[i]) > 0.0 { 1 } else { -1 };
        inside[i] = turn + parent[i].map_or(0, |j| inside[j]);
    }
    let outside = |i: usize| parent[i].map_or(0, |j| inside[j]);
    let mut region_of: Vec<Option<usize>> = vec![None; m];
    let mut out: Vec<Polygon> = Vec::new();
    for i in 0..m {
        if outside(i) == 0 && inside[i] != 0 {
            region_of[i] = Some(out.len());
            out.push(Polygon::from(oriented(&loops[i], true)));
        } else if outside(i) != 0 && inside[i] == 0 {
            // The region around a hole is bounded by its nearest outer ring.
            let mut j = parent[i];
            while let Some(k) = j {
                if let Some(r) = region_of[k] {
                    out[r].interiors.push(oriented(&loops[i], false));
                    break;
                }
                j = parent[k];
            }
        }
    }
    for r in &mut out {
        splice_touching_holes(r);
    }
    out
}

/// Holes that touch their region's outer ring (or each other) at a crossing point are
/// spliced into that ring there: one ring through the point twice (a pinch, which the
/// union closes), not a hole whose bridge would start at the point it touches.
fn splice_touching_holes(r: &mut Polygon) {
    let mut k = 0;
    while k < r.interiors.len() {
        if let Some(merged) = splice_at_shared_vertex(&r.exterior, &r.interiors[k]) {
            r.exterior = merged;
            r.interiors.swap_remove(k);
            k = 0;
            continue;
        }
        let other = (0..r.interiors.len()).filter(|&m| m != k).find_map(|m| {
            splice_at_shared_vertex(&r.interiors[m], &r.interiors[k]).map(|h| (m, h))
        });
        if let Some((m, h)) = other {
            r.interiors[m] = h;
            r.interiors.swap_remove(k);
            k = 0;
            continue;
        }
        k += 1;
    }
}

/// `ring` with `other` inserted where they share a vertex (`ring` … x, `other` from x
/// round to x, … `ring`): the same winding everywhere but at the point. `None` when they
/// share no vertex.
fn splice_at_shared_vertex(ring: &[Point], other: &[Point]) -> Option<Ring> {
    let (i, j) = ring.iter().enumerate().find_map(|(i, p)| {
        other
            .iter()
            .position(|q| key(*q) == key(*p))
            .map(|j| (i, j))
    })?;
    let mut out: Ring = Vec::with_capacity(ring.len() + other.len() + 1);
    out.extend_from_slice(&ring[..=i]);
    let m = other.len();
    out.extend((1..m).map(|t| other[(j + t) % m]));
    out.push(other[j]);
    out.extend_from_slice(&ring[i + 1..]);
    Some(out)
}

/// Whether loop `inner` lies inside loop `outer` (they do not cross): an edge midpoint of
/// `inner` off `outer`'s boundary decides.
fn contains(outer: &[Point], inner: &[Point]) -> bool {
    let k = inner.len();
    (0..k)
        .map(|i| inner[i] + (inner[(i + 1) % k] - inner[i]) * 0.5)
        .find(|&m| !on_boundary(m, outer))
        .is_some_and(|m| winding_number(m, outer) != 0)
}

fn oriented(l: &[Point], ccw: bool) -> Ring {
    if (signed_area2(l) > 0.0) == ccw {
        l.to_vec()
    } else {
        l.iter().rev().copied().collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn regions_of(p: &[Point]) -> Vec<Polygon> {
        match nonzero_regions(p) {
            Reading::Regions(r) => r,
            o => panic!("{o:?}"),
        }
    }

    /// Winding of `p` by the regions: 1 inside an outer ring and outside its holes.
    fn in_regions(p: Point, rs: &[Polygon]) -> bool {
        rs.iter().any(|r| {
            winding_number(p, &r.exterior) != 0
                && r.interiors.iter().all(|h| winding_number(p, h) == 0)
        })
    }

    #[test]
    fn a_simple_polygon_is_simple() {
        let sq = vec![pt(0.0, 0.0), pt(4.0, 0.0), pt(4.0, 4.0), pt(0.0, 4.0)];
        assert_eq!(nonzero_regions(&sq), Reading::Simple);
    }

    #[test]
    fn a_place_wound_around_once_each_way_is_free_and_a_keyhole_stays_simple() {
        // This outline winds around (2.1, 4.8) once each way: winding 0 there, walled in
        // by lobes that touch at crossings.
        let r: Ring = [(3, 5), (3, 3), (7, 4), (0, 6), (8, 1), (2, 4), (1, 5)]
            .iter()
            .map(|&(x, y)| pt(x as f64, y as f64))
            .collect();
        let rs = regions_of(&r);
        let p = pt(2.1, 4.8);
        assert_eq!(winding_number(p, &r), 0);
        assert!(!in_regions(p, &rs), "{rs:?}");
        assert!(in_regions(pt(2.5, 4.0), &rs) && in_regions(pt(1.5, 4.9), &rs));
        // A square with a slit to a square room (traced back along the slit) does not
        // cross itself: the union reads it as it is.
        let mut k = vec![
            pt(0.0, 0.0),
            pt(10.0, 0.0),
            pt(10.0, 10.0),
            pt(0.0, 10.0),
            pt(0.0, 5.0),
        ];
        k.extend([
            pt(4.0, 5.0),
            pt(4.0, 6.0),
            pt(6.0, 6.0),
            pt(6.0, 4.0),
            pt(4.0, 4.0),
        ]);
        k.extend([pt(4.0, 5.0), pt(0.0, 5.0)]);
        assert_eq!(nonzero_regions(&k), Reading::Simple);
    }

    /// The regions agree with the winding number of the outline itself at points off it
    /// (an independent reading of the nonzero rule).
    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn random_outlines_match_their_winding_numbers() {
        use proptest::prelude::*;
        use proptest::test_runner::{Config, TestRunner};
        let mut runner = TestRunner::new(Config {
            cases: 300,
            ..Config::default()
        });
        let ring = proptest::collection::vec((0i32..12, 0i32..12), 3..9);
        let probes = proptest::collection::vec((0i32..24, 0i32..24), 20);
        runner
            .run(&(ring, probes), |(ring, probes)| {
                let poly: Ring = ring.iter().map(|&(x, y)| pt(x as f64, y as f64)).collect();
                let rs = match nonzero_regions(&poly) {
                    Reading::Simple => vec![Polygon::from(poly.clone())],
                    Reading::Regions(r) => r,
                    Reading::TooTangled => return Ok(()),
                };
                for (x, y) in probes {
                    // Probes on a half-grid off every integer line an edge may follow.
                    let p = pt(x as f64 * 0.5 + 0.25, y as f64 * 0.5 + 0.125);
                    if on_boundary(p, &poly) {
                        continue;
                    }
                    let want = winding_number(p, &poly) != 0;
                    prop_assert_eq!(in_regions(p, &rs), want, "{:?} at {:?}: {:?}", poly, p, rs);
                }
                Ok(())
            })
            .unwrap();
    }

    /// The two outlines the random test above found (about 1 run in 17 at 300 cases): one
    /// runs back along its edge (5, 11)–(6, 0), so a third edge is crossed there twice and
    /// the two crossings must be one point; in the other, three edges cross at (5, 4).
    #[test]
    fn an_edge_run_twice_and_a_triple_crossing_keep_their_winding_numbers() {
        let outlines: [&[(i32, i32)]; 2] = [
            &[
                (6, 0),
                (5, 11),
                (9, 3),
                (5, 0),
                (7, 2),
                (5, 8),
                (0, 0),
                (5, 11),
            ],
            &[(8, 4), (8, 6), (2, 8), (8, 0), (11, 8), (2, 2), (2, 4)],
        ];
        for ring in outlines {
            let poly: Ring = ring.iter().map(|&(x, y)| pt(x as f64, y as f64)).collect();
            let rs = regions_of(&poly);
            for (x, y) in (0..24).flat_map(|x| (0..24).map(move |y| (x, y))) {
                let p = pt(x as f64 * 0.5 + 0.25, y as f64 * 0.5 + 0.125);
                let want = winding_number(p, &poly) != 0;
                assert_eq!(in_regions(p, &rs), want, "{poly:?} at {p:?}: {rs:?}");
            }
        }
    }

    #[test]
    fn a_hole_touching_its_outer_ring_is_spliced_into_it() {
        // Read as loops, this outline leaves a free triangle (5, 6), (5.13, 6.13), (0, 8)
        // whose corners touch the outer loop: it becomes part of the outer ring (through
        // the touching points twice), not a hole bridged from a point it touches.
        let r: Ring = [
            (0, 4),
            (0, 8),
            (10, 9),
            (11, 4),
            (0, 8),
            (5, 6),
            (7, 8),
            (10, 8),
        ]
        .iter()
        .map(|&(x, y)| pt(x as f64, y as f64))
        .collect();
        let rs = regions_of(&r);
        for g in &rs {
            assert!(
                g.interiors
                    .iter()
                    .all(|h| h.iter().all(|p| !g.exterior.contains(p))),
                "{rs:?}"
            );
        }
        let pocket = pt(3.4, 6.7);
        assert_eq!(winding_number(pocket, &r), 0);
        assert!(!in_regions(pocket, &rs));
        assert!(in_regions(pt(8.0, 7.0), &rs) && winding_number(pt(8.0, 7.0), &r) != 0);
    }

    #[test]
    fn too_many_crossings_are_refused() {
        // A zigzag crossing a long bar many times.
        let mut p = vec![pt(0.0, 0.0)];
        for i in 0..(MAX_SELF_CROSSINGS + 2) {
            let x = i as f64;
            p.push(pt(x + 0.5, if i % 2 == 0 { 2.0 } else { -2.0 }));
        }
        p.push(pt((MAX_SELF_CROSSINGS + 3) as f64, 0.0));
        p.push(pt((MAX_SELF_CROSSINGS + 3) as f64, 0.5));
        p.push(pt(0.0, 0.5));
        assert_eq!(nonzero_regions(&p), Reading::TooTangled);
    }
}
