//! Car-like smoothing (beyond the paper; formulas 9–10): each corner of the shortest path
//! is rounded by a circular arc of radius R_min tangent to both legs. An arc's radius of
//! curvature (formula 9) is its radius, the legs' is infinite, so the smoothed path never
//! turns tighter than R_min. The arc cuts the corner on the obstacle's side, into the
//! safety band that formula 10 sized for this turn; a corner is rounded only when both
//! legs leave room for the arc's tangent length and the arc stays out of every original
//! (un-banded) obstacle. Other corners stay sharp and are named.
//!
//! ```
//! use turnpath::geom::pt;
//! use turnpath::stages::smooth::smooth_path;
//! let path = [pt(0.0, 0.0), pt(10.0, 0.0), pt(10.0, 10.0)];
//! let s = smooth_path(&path, &[0, 1, 2], 2.0, &[], &Default::default(), true);
//! assert_eq!(s.arcs.len(), 1);
//! assert!((s.length - (16.0 + std::f64::consts::PI)).abs() < 1e-9);
//! ```

use crate::geom::{Point, Ring, Vector};
use crate::stages::visibility::{explain_exact, Holes, ObstacleIndex};

/// One rounded corner.
#[derive(Debug, Clone, PartialEq)]
pub struct CornerArc {
    /// Index of the corner in the path (1 … len − 2).
    pub corner: usize,
    /// Arc centre (pixel-area frame).
    pub center: Point,
    /// Arc radius (pixels).
    pub radius: f64,
    /// Tangent points on the incoming and outgoing legs.
    pub from: Point,
    /// Tangent point on the outgoing leg.
    pub to: Point,
    /// Turning angle (radians, 0 … π).
    pub turn: f64,
}

/// A corner left sharp, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct InfeasibleCorner {
    /// Index of the corner in the path.
    pub corner: usize,
    /// The network node at the corner (0-based; D(node + 1) in the paper's numbering).
    pub node: u32,
    /// Why, as data: the words (in the scene's unit, obstacles by the scene's numbering)
    /// are the plan's (`Plan::smooth_reasons`), since this stage knows neither.
    pub why: SharpCorner,
}

/// Why a corner stays sharp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SharpCorner {
    /// The arc's tangent length (`needed`, px) is more than the straight path free on
    /// either leg (`free`, px).
    ShortLegs {
        /// Straight path the arc needs on each side (px).
        needed: f64,
        /// Straight path free on the shorter side (px).
        free: f64,
    },
    /// The arc would cut into obstacle `obstacle` (an index into the obstacles given to
    /// [`smooth_path`]; `None` when the exact test did not name one).
    CutsInto {
        /// The obstacle's index in the given obstacles.
        obstacle: Option<usize>,
    },
}

/// The smoothed path.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SmoothPath {
    /// The corners rounded.
    pub arcs: Vec<CornerArc>,
    /// The corners left sharp.
    pub infeasible: Vec<InfeasibleCorner>,
    /// The path with arcs sampled (at most 2° or 1 px apart).
    pub points: Vec<Point>,
    /// Length with the arcs.
    pub length: f64,
}

/// Round the corners of `path` (node indices in `nodes`) with arcs of `radius`, keeping
/// clear of `obstacles` (the original polygons, convex and counter-clockwise if `convex`;
/// some of the rings may be `holes`, as the visibility stage reads them).
pub fn smooth_path(
    path: &[Point],
    nodes: &[u32],
    radius: f64,
    obstacles: &[Ring],
    holes: &Holes,
    convex: bool,
) -> SmoothPath {
    let n = path.len();
    let mut out = SmoothPath::default();
    if n == 0 {
        return out;
    }
    let mut index = ObstacleIndex::with_holes(obstacles, holes, convex);
    let seg_len: Vec<f64> = path.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
    out.length = seg_len.iter().sum();
    out.points.push(path[0]);
    for i in 1..n.saturating_sub(1) {
        let (a, p, b) = (path[i - 1], path[i], path[i + 1]);
        let (lin, lout) = (seg_len[i - 1], seg_len[i]);
        let node = nodes.get(i).copied().unwrap_or(0);
        if lin == 0.0 || lout == 0.0 {
            out.points.push(p);
            continue;
        }
        let din: Vector = (p - a) / lin;
        let dout: Vector = (b - p) / lout;
        let cross = din.x * dout.y - din.y * dout.x;
        let turn = cross.atan2(din.dot(&dout)).abs();
        if turn < 1e-9 {
            out.points.push(p);
            continue;
        }
        let t = radius * (turn / 2.0).tan();
        // Legs shared with another corner give each corner half; legs ending at the start
        // or goal can be used whole.
        let avail_in = if i == 1 { lin } else { lin / 2.0 };
        let avail_out = if i + 2 == n { lout } else { lout / 2.0 };
        if t > avail_in.min(avail_out) {
            out.infeasible.push(InfeasibleCorner {
                corner: i,
                node,
                why: SharpCorner::ShortLegs {
                    needed: t,
                    free: avail_in.min(avail_out),
                },
            });
            out.points.push(p);
            continue;
        }
        let from = p - din * t;
        let to = p + dout * t;
        let left = Vector::new(-din.y, din.x);
        let normal = if cross > 0.0 { left } else { -left };
        let center = from + normal * radius;
        // Sample the arc and check it against the original obstacles.
        let steps = ((turn / 2f64.to_radians()).ceil() as usize)
            .max(((radius * turn).ceil()) as usize)
            .clamp(2, 720);
        let a0 = (from - center).y.atan2((from - center).x);
        let sign = if cross > 0.0 { 1.0 } else { -1.0 };
        let samples: Vec<Point> = (0..=steps)
            .map(|s| {
                let ang = a0 + sign * turn * s as f64 / steps as f64;
                center + Vector::new(ang.cos(), ang.sin()) * radius
            })
            .collect();
        // Some(None): blocked, by an obstacle the exact test did not name.
        let hit = samples.windows(2).find_map(|w| {
            if let Some(o) = index.containing(w[0]) {
                Some(Some(o))
            } else if index.segment_blocked(w[0], w[1], [u32::MAX; 2]) {
                Some(explain_exact(w[0], w[1], obstacles, holes, convex).map(|r| r.obstacle))
            } else {
                None
            }
        });
        if let Some(obstacle) = hit {
            out.infeasible.push(InfeasibleCorner {
                corner: i,
                node,
                why: SharpCorner::CutsInto { obstacle },
            });
            out.points.push(p);
            continue;
        }
        out.length += radius * turn - 2.0 * t;
        out.points.extend(samples);
        out.arcs.push(CornerArc {
            corner: i,
            center,
            radius,
            from,
            to,
            turn,
        });
    }
    if n > 1 {
        out.points.push(path[n - 1]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn short_legs_are_named() {
        let path = [pt(0.0, 0.0), pt(10.0, 0.0), pt(10.0, 1.0), pt(20.0, 1.0)];
        let s = smooth_path(&path, &[0, 4, 5, 9], 3.0, &[], &Default::default(), true);
        assert!(s.arcs.is_empty());
        assert_eq!(s.infeasible.len(), 2);
        assert_eq!(s.infeasible[0].node, 4);
        assert!(matches!(
            s.infeasible[0].why,
            SharpCorner::ShortLegs { needed, free } if needed > free
        ));
    }

    #[test]
    fn arc_into_an_obstacle_is_refused() {
        let path = [pt(0.0, 0.0), pt(10.0, 0.0), pt(10.0, 10.0)];
        // The obstacle sits right inside the corner.
        let obs = vec![vec![pt(8.0, 0.5), pt(9.5, 0.5), pt(9.5, 2.0), pt(8.0, 2.0)]];
        let s = smooth_path(&path, &[0, 1, 2], 4.0, &obs, &Default::default(), true);
        assert!(s.arcs.is_empty());
        assert_eq!(
            s.infeasible[0].why,
            SharpCorner::CutsInto { obstacle: Some(0) },
            "{:?}",
            s.infeasible
        );
    }
}
