//! Stage 8, teaching: why the exact test forbids a segment (paper formula 15's half-plane).

use super::*;

/// Why the exact test forbids a segment: the obstacle, the edge whose half-plane
/// (formula 15) the segment enters through, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactReason {
    pub obstacle: usize,
    /// Edge j runs from vertex j to vertex j + 1 of the banded obstacle.
    pub edge: Option<usize>,
    pub edge_from: Option<Point>,
    pub edge_to: Option<Point>,
    /// Where the segment enters the obstacle's interior (rounded).
    pub point: Point,
}

/// Explain the exact test on segment `u v`: `None` when it is not forbidden; otherwise the
/// obstacle it enters first along u → v.
pub fn explain_exact(
    u: Point,
    v: Point,
    inflated: &[Polygon],
    convex: bool,
) -> Option<ExactReason> {
    let mut best: Option<(f64, ExactReason)> = None;
    for (pi, given) in inflated.iter().enumerate() {
        // Work on a counter-clockwise copy; report edges in the given numbering.
        let rev = crate::geom::signed_area2(given) < 0.0;
        let ccw: Polygon = if rev {
            given.iter().rev().copied().collect()
        } else {
            given.clone()
        };
        let poly = &ccw;
        let n_given = given.len();
        let given_edge = |j: usize| {
            if rev {
                (2 * n_given - 2 - j) % n_given
            } else {
                j
            }
        };
        let enters = if convex {
            segment_enters_convex(u, v, poly)
        } else {
            segment_enters_polygon(u, v, poly)
        };
        if !enters {
            continue;
        }
        let n = poly.len();
        let mut entry: (f64, Option<usize>) = (0.0, None);
        if convex {
            // Cyrus–Beck: the last half-plane the segment enters is the edge it crosses.
            let mut t_in = f64::NEG_INFINITY;
            for j in 0..n {
                let (a, b) = (poly[j], poly[(j + 1) % n]);
                let f0 = orient_value(a, b, u);
                let f1 = orient_value(a, b, v);
                if f0 <= 0.0 && f1 > f0 {
                    let t = -f0 / (f1 - f0);
                    if t > t_in {
                        t_in = t;
                        entry = (t.max(0.0), Some(j));
                    }
                }
            }
        } else {
            let mut t_min = f64::INFINITY;
            for j in 0..n {
                let (a, b) = (poly[j], poly[(j + 1) % n]);
                if segments_cross_properly(u, v, a, b) {
                    let f0 = orient_value(a, b, u);
                    let f1 = orient_value(a, b, v);
                    let t = f0 / (f0 - f1);
                    if t < t_min {
                        t_min = t;
                        entry = (t, Some(j));
                    }
                }
            }
            if entry.1.is_none() {
                // Enters through a vertex contact: report the first contact at or after u.
                let d = v - u;
                let mut contact: Option<(f64, usize)> = None;
                for (j, &q) in poly.iter().enumerate() {
                    if crate::geom::on_segment(q, u, v) {
                        let t = (q - u).dot(&d) / d.norm_squared();
                        if contact.is_none_or(|(bt, _)| t < bt) {
                            contact = Some((t, j));
                        }
                    }
                }
                // A vertex, not an edge: name the given edge that starts at it.
                let given_vertex = |j: usize| if rev { n_given - 1 - j } else { j };
                entry = contact.map_or((0.0, None), |(t, j)| {
                    (t, Some(given_edge_inverse(given_vertex(j), rev, n_given)))
                });
            }
        }
        let (t, edge) = entry;
        let edge = if convex || entry.1.is_some() {
            edge.map(given_edge)
        } else {
            None
        };
        let r = ExactReason {
            obstacle: pi,
            edge,
            edge_from: edge.map(|j| given[j]),
            edge_to: edge.map(|j| given[(j + 1) % n]),
            point: u + (v - u) * t,
        };
        if best.as_ref().is_none_or(|(bt, _)| t < *bt) {
            best = Some((t, r));
        }
    }
    best.map(|(_, r)| r)
}
