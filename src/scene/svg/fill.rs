//! What an element's fill paints, by its `fill-rule`: its closed outlines nest (a donut's
//! inner subpath inside its outer one), and a region is painted when the winding number
//! there is not 0 (`nonzero`) or is odd (`evenodd`). Painted regions become obstacles,
//! unpainted ones inside them their holes, painted ones inside those separate obstacles.

use super::*;
use crate::geom::{point_strictly_inside, segments_intersect, signed_area2, Bbox};

/// Most edge pairs compared to find how an element's outlines nest; past it (or when
/// outlines touch or cross) each outline is its own obstacle, filled whole.
const MAX_NESTING_WORK: usize = 4_000_000;

/// The regions the fill of `rings` paints (each ring closed, with an area).
pub(super) fn fill_regions(rings: Vec<Ring>, evenodd: bool) -> Vec<Polygon> {
    if rings.len() < 2 {
        return rings.into_iter().map(Polygon::from).collect();
    }
    let Some(parent) = nesting(&rings) else {
        return rings.into_iter().map(Polygon::from).collect();
    };
    let n = rings.len();
    // Winding number and depth just inside each ring (outside the rings it holds).
    let (mut winding, mut depth) = (vec![0i64; n], vec![0usize; n]);
    for i in 0..n {
        let mut k = Some(i);
        while let Some(j) = k {
            winding[i] += if signed_area2(&rings[j]) > 0.0 { 1 } else { -1 };
            depth[i] += 1;
            k = parent[j];
        }
    }
    let painted: Vec<bool> = (0..n)
        .map(|i| {
            if evenodd {
                depth[i] % 2 == 1
            } else {
                winding[i] != 0
            }
        })
        .collect();
    // The ring that bounds the painted region holding ring i's outside.
    let top = |mut i: usize| {
        while let Some(p) = parent[i].filter(|&p| painted[p]) {
            i = p;
        }
        i
    };
    let mut region_of = vec![usize::MAX; n];
    let mut out: Vec<Polygon> = Vec::new();
    for i in 0..n {
        if painted[i] && parent[i].is_none_or(|p| !painted[p]) {
            region_of[i] = out.len();
            out.push(Polygon::from(rings[i].clone()));
        }
    }
    for i in 0..n {
        if let Some(p) = parent[i].filter(|&p| painted[p] && !painted[i]) {
            out[region_of[top(p)]].interiors.push(rings[i].clone());
        }
    }
    out
}

/// For each ring the smallest ring holding it, when no two rings touch or cross (`None`
/// when some do, or when finding out would take too long).
fn nesting(rings: &[Ring]) -> Option<Vec<Option<usize>>> {
    let boxes: Vec<Bbox> = rings.iter().map(|r| Bbox::of(r)).collect();
    let area: Vec<f64> = rings.iter().map(|r| signed_area2(r).abs()).collect();
    let mut parent: Vec<Option<usize>> = vec![None; rings.len()];
    let (mut work, mut ok) = (0usize, true);
    crate::geom::overlapping_pairs(&boxes, &mut |i, j| {
        work += rings[i].len() * rings[j].len();
        if work > MAX_NESTING_WORK || rings_meet(&rings[i], &rings[j]) {
            ok = false;
            return false;
        }
        for (inner, outer) in [(i, j), (j, i)] {
            if point_strictly_inside(rings[inner][0], &rings[outer])
                && parent[inner].is_none_or(|p| area[outer] < area[p])
            {
                parent[inner] = Some(outer);
            }
        }
        true
    });
    ok.then_some(parent)
}

/// Whether two rings touch or cross anywhere.
fn rings_meet(a: &[Point], b: &[Point]) -> bool {
    let edges = |r: &[Point]| -> Vec<(Point, Point)> {
        (0..r.len()).map(|k| (r[k], r[(k + 1) % r.len()])).collect()
    };
    let eb = edges(b);
    edges(a)
        .iter()
        .any(|&(p, q)| eb.iter().any(|&(r, s)| segments_intersect(p, q, r, s)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, x1: f64, ccw: bool) -> Ring {
        let r = vec![pt(x0, x0), pt(x1, x0), pt(x1, x1), pt(x0, x1)];
        if ccw {
            r
        } else {
            r.into_iter().rev().collect()
        }
    }

    #[test]
    fn fill_rules_nest_rings_into_holes_and_islands() {
        // Opposite directions: the inner ring is a hole under both rules.
        let donut = vec![square(0.0, 10.0, true), square(2.0, 8.0, false)];
        for evenodd in [false, true] {
            let r = fill_regions(donut.clone(), evenodd);
            assert_eq!((r.len(), r[0].interiors.len()), (1, 1), "{evenodd}");
        }
        // The same direction: nonzero fills the inside (winding 2), evenodd does not.
        let same = vec![square(0.0, 10.0, true), square(2.0, 8.0, true)];
        assert_eq!(fill_regions(same.clone(), false)[0].interiors.len(), 0);
        assert_eq!(fill_regions(same.clone(), false).len(), 1);
        assert_eq!(fill_regions(same, true)[0].interiors.len(), 1);
        // Three deep, alternating: a wall, its room, an island in the room.
        let three = vec![
            square(0.0, 10.0, true),
            square(2.0, 8.0, false),
            square(4.0, 6.0, true),
        ];
        let r = fill_regions(three, false);
        assert_eq!(r.len(), 2);
        assert_eq!((r[0].interiors.len(), r[1].interiors.len()), (1, 0));
        // Touching rings: each filled whole, as before.
        let touching = vec![square(0.0, 10.0, true), square(0.0, 5.0, false)];
        assert!(fill_regions(touching, false)
            .iter()
            .all(|r| r.interiors.is_empty()));
    }
}
