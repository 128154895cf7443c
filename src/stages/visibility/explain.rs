//! Stage 8, teaching: why the exact test forbids a segment (paper formula 15's half-plane),
//! where it leaves the obstacle again, and the paper's detection points (its sampling,
//! which [`ObstacleIndex::paper_detection`] tests).

use super::index::MAX_DETECTION_POINTS;
use crate::geom::{dist_point_segment, point_strictly_inside_nonzero, signed_area2};
use crate::geom::{
    orient_value, segment_enters_convex, segment_enters_polygon, segments_cross_properly, Point,
    Ring,
};

/// Why the exact test forbids a segment: the obstacle, the edge whose half-plane
/// (formula 15) the segment enters through, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactReason {
    /// The banded obstacle (index into `inflated`).
    pub obstacle: usize,
    /// Edge j runs from vertex j to vertex j + 1 of the banded obstacle.
    pub edge: Option<usize>,
    /// The edge's first vertex.
    pub edge_from: Option<Point>,
    /// The edge's second vertex.
    pub edge_to: Option<Point>,
    /// Where the segment enters the obstacle's interior (rounded).
    pub point: Point,
}

/// Explain the exact test on segment `u v`: `None` when it is not forbidden; otherwise the
/// obstacle it enters first along u → v (a polygon: some of the rings may be `holes`).
pub fn explain_exact(
    u: Point,
    v: Point,
    inflated: &[Ring],
    holes: &super::Holes,
    convex: bool,
) -> Option<ExactReason> {
    let mut best: Option<(f64, ExactReason)> = None;
    let first_hole = inflated.len() - holes.of.len();
    // Within a closed hole of polygon `pi`: not through its solid part.
    let in_a_room = |pi: usize| {
        (holes.of.iter().zip(&inflated[first_hole..]))
            .filter(|(&o, _)| o as usize == pi)
            .any(|(_, h)| {
                let cw: Ring = if signed_area2(h) < 0.0 {
                    h.clone()
                } else {
                    h.iter().rev().copied().collect()
                };
                !crate::geom::segment_leaves_hole(u, v, &cw)
            })
    };
    for (pi, given) in inflated[..first_hole].iter().enumerate() {
        // Work on a counter-clockwise copy; report edges in the given numbering.
        let rev = crate::geom::signed_area2(given) < 0.0;
        let ccw: Ring = if rev {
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
        if !enters || in_a_room(pi) {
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

/// The internal (counter-clockwise) edge index whose given-numbering index is `g`.
fn given_edge_inverse(g: usize, rev: bool, n: usize) -> usize {
    if rev {
        (2 * n - 2 - g) % n
    } else {
        g
    }
}

/// The part of segment u→v inside polygon `poly`: the first maximal run of the segment
/// in the interior, as parameters (t_in, t_out) with the edges crossed there. Floating
/// point, for explaining only: the exact predicates have already decided that the
/// segment enters the interior.
pub fn chord(
    u: Point,
    v: Point,
    poly: &[Point],
) -> Option<(f64, f64, Option<usize>, Option<usize>)> {
    let n = poly.len();
    let d = v - u;
    let len2 = d.norm_squared();
    if n < 3 || len2 == 0.0 {
        return None;
    }
    // Every parameter where the segment meets the boundary, plus its ends.
    let mut ts = vec![0.0, 1.0];
    for j in 0..n {
        let (p, q) = (poly[j], poly[(j + 1) % n]);
        let e = q - p;
        let den = d.x * e.y - d.y * e.x;
        if den.abs() > 1e-300 {
            let w = p - u;
            let t = (w.x * e.y - w.y * e.x) / den;
            let s = (w.x * d.y - w.y * d.x) / den;
            if (-1e-12..=1.0 + 1e-12).contains(&s) && (0.0..=1.0).contains(&t) {
                ts.push(t);
            }
        } else {
            // Parallel: the edge's ends, where they lie on the segment.
            for r in [p, q] {
                let t = (r - u).dot(&d) / len2;
                if (0.0..=1.0).contains(&t) {
                    ts.push(t);
                }
            }
        }
    }
    crate::geom::sort_by_f64_key(&mut ts, |&t| t);
    ts.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    let at = |t: f64| u + d * t;
    let mut run: Option<(f64, f64)> = None;
    for w in ts.windows(2) {
        let inside = point_strictly_inside_nonzero(at((w[0] + w[1]) / 2.0), poly);
        match (inside, run) {
            (true, None) => run = Some((w[0], w[1])),
            (true, Some((a, _))) => run = Some((a, w[1])),
            (false, Some(_)) => break,
            (false, None) => {}
        }
    }
    let (t_in, t_out) = run?;
    // The edge through a crossing point; none at the segment's own ends.
    let edge_at = |t: f64| -> Option<usize> {
        if t <= 1e-12 || t >= 1.0 - 1e-12 {
            return None;
        }
        let x = at(t);
        (0..n).min_by(|&i, &j| {
            let di = dist_point_segment(x, poly[i], poly[(i + 1) % n]);
            let dj = dist_point_segment(x, poly[j], poly[(j + 1) % n]);
            di.total_cmp(&dj)
        })
    };
    Some((t_in, t_out, edge_at(t_in), edge_at(t_out)))
}

/// Edge j's half-plane aᵀD ≤ b of a convex polygon, a the unit outward normal.
pub fn half_plane(poly: &[Point], j: usize) -> Option<([f64; 2], f64)> {
    let n = poly.len();
    let (p, q) = (poly[j], poly[(j + 1) % n]);
    let len = (q - p).norm();
    if len == 0.0 {
        return None;
    }
    // Outward is the side away from the interior: flip for clockwise polygons.
    let ccw = signed_area2(poly) > 0.0;
    let s = if ccw { 1.0 } else { -1.0 };
    let a = [s * (q.y - p.y) / len, s * (p.x - q.x) / len];
    Some((a, a[0] * p.x + a[1] * p.y))
}

/// The paper's detection points on a–b: x = x_p + 1, x_p + 2, … < x_q on the line through
/// them, from the end p with the smaller x (formula 15's sampling), at most `max`.
pub fn detection_points(a: Point, b: Point, max: usize) -> impl Iterator<Item = Point> {
    let (p, q) = if a.x <= b.x { (a, b) } else { (b, a) };
    let slope = if q.x > p.x {
        (q.y - p.y) / (q.x - p.x)
    } else {
        0.0
    };
    let steps = if q.x > p.x {
        (q.x - p.x - 1.0)
            .floor()
            .clamp(0.0, MAX_DETECTION_POINTS as f64) as usize
    } else {
        0
    };
    (1..=steps.min(max)).map(move |s| {
        let x = p.x + s as f64;
        Point::new(x, p.y + slope * (x - p.x))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn vertical_segment_is_never_sampled() {
        let pts: Vec<_> = detection_points(pt(3.0, 0.0), pt(3.0, 9.0), 10).collect();
        assert!(pts.is_empty());
        let pts: Vec<_> = detection_points(pt(4.0, 0.0), pt(0.0, 8.0), 10).collect();
        assert_eq!(pts, vec![pt(1.0, 6.0), pt(2.0, 4.0), pt(3.0, 2.0)]);
    }
}
