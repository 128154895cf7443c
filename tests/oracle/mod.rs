//! An independent shortest-path oracle on the exact free region of a pixel map, written
//! from the definition and sharing no code with the engine.
//!
//! Definition (issue #11): the free region is the union of the closed free pixel squares
//! (pixel-area frame, y down: pixel (x, y) covers [x, x+1] × [y, y+1]); outside the image
//! is blocked (the map's edge is a wall). A path may touch pixel corners and run along
//! pixel edges, but never enter a blocked pixel's open interior, nor run along an edge
//! with blocked pixels on both sides.
//!
//! Diagonal pinch: two blocked pixels touching only at a corner leave the two free pixels
//! of that 2×2 block meeting in one point. Taken literally, the union of closed squares
//! holds that point, so a path may pass through it: [`Pinch::Open`]. The engine closes
//! pinches ([`Pinch::Closed`], as most grid planners forbid this "corner cutting": no
//! squeezing between two diagonally-touching blocked cells; its union of touching
//! obstacles has no zero-width gap), so tests compare it with the closed oracle; the open
//! one is kept to show where the two rules differ.
//!
//! Shortest paths in a polygonal domain bend only at reflex corners of the free region,
//! which here are lattice points with exactly one blocked pixel of the four around them,
//! and (open pinches) the pinch points. The oracle joins every pair of such corners, and
//! the start and goal, whose segment is free (tested exactly, in integers: every
//! coordinate is doubled so that pixel centres are integers too), and runs Dijkstra.
//! O(n²) segment tests of O(length) each: for small maps.

#![allow(dead_code)]

use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Whether a path may pass through the corner point between two diagonally-touching
/// blocked pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pinch {
    Open,
    Closed,
}

/// A blocked mask (`w × h`, non-zero = blocked) and the oracle's corner graph.
pub struct Oracle {
    w: i64,
    h: i64,
    blocked: Vec<u8>,
    pinch: Pinch,
    /// Reflex corners of the free region, doubled coordinates.
    corners: Vec<[i64; 2]>,
    /// Corner graph: for each corner, (neighbour, length in px).
    adj: Vec<Vec<(u32, f64)>>,
}

/// Doubled coordinates of a point on the half-pixel lattice (panics otherwise: the oracle
/// is exact only for such points).
pub fn doubled(p: [f64; 2]) -> [i64; 2] {
    let d = |v: f64| {
        let r = (2.0 * v).round();
        assert!(
            (2.0 * v - r).abs() < 1e-9,
            "{v} is not on the half-pixel lattice"
        );
        r as i64
    };
    [d(p[0]), d(p[1])]
}

fn dist(a: [i64; 2], b: [i64; 2]) -> f64 {
    let (dx, dy) = ((b[0] - a[0]) as f64, (b[1] - a[1]) as f64);
    (dx * dx + dy * dy).sqrt() / 2.0
}

#[derive(PartialEq)]
struct Item(f64, u32);
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

impl Oracle {
    pub fn new(blocked: &[u8], w: usize, h: usize, pinch: Pinch) -> Oracle {
        assert_eq!(blocked.len(), w * h);
        let mut o = Oracle {
            w: w as i64,
            h: h as i64,
            blocked: blocked.to_vec(),
            pinch,
            corners: Vec::new(),
            adj: Vec::new(),
        };
        for y in 0..=o.h {
            for x in 0..=o.w {
                // The four pixels around lattice point (x, y): NW, NE, SW, SE.
                let q = [
                    o.at(x - 1, y - 1),
                    o.at(x, y - 1),
                    o.at(x - 1, y),
                    o.at(x, y),
                ];
                let n = q.iter().filter(|&&b| b).count();
                let pinch_point = n == 2 && q[0] == q[3];
                if n == 1 || (pinch_point && pinch == Pinch::Open) {
                    o.corners.push([2 * x, 2 * y]);
                }
            }
        }
        let n = o.corners.len();
        o.adj = vec![Vec::new(); n];
        for i in 0..n {
            for j in i + 1..n {
                let (a, b) = (o.corners[i], o.corners[j]);
                if o.segment_free(a, b) {
                    let d = dist(a, b);
                    o.adj[i].push((j as u32, d));
                    o.adj[j].push((i as u32, d));
                }
            }
        }
        o
    }

    /// Number of corner nodes.
    pub fn corner_count(&self) -> usize {
        self.corners.len()
    }

    /// Is pixel (x, y) blocked? Outside the image is.
    pub fn at(&self, x: i64, y: i64) -> bool {
        x < 0 || y < 0 || x >= self.w || y >= self.h || self.blocked[(y * self.w + x) as usize] != 0
    }

    /// Is the point (doubled coordinates) in the free region?
    pub fn point_free(&self, p: [i64; 2]) -> bool {
        // The pixels whose closed square holds p: one, two (on an edge) or four (a corner).
        let xs: Vec<i64> = if p[0] % 2 == 0 {
            vec![p[0] / 2 - 1, p[0] / 2]
        } else {
            vec![p[0].div_euclid(2)]
        };
        let ys: Vec<i64> = if p[1] % 2 == 0 {
            vec![p[1] / 2 - 1, p[1] / 2]
        } else {
            vec![p[1].div_euclid(2)]
        };
        if p[0] < 0 || p[1] < 0 || p[0] > 2 * self.w || p[1] > 2 * self.h {
            return false;
        }
        ys.iter().any(|&y| xs.iter().any(|&x| !self.at(x, y)))
    }

    /// Does the open square of pixel (x, y) meet segment a–b (doubled coordinates)?
    /// Separating axes: the square's two axes and the segment's normal, all weak (touching
    /// is not meeting).
    fn crosses(a: [i64; 2], b: [i64; 2], x: i64, y: i64) -> bool {
        let (x0, y0, x1, y1) = (2 * x, 2 * y, 2 * x + 2, 2 * y + 2);
        if a[0].max(b[0]) <= x0
            || a[0].min(b[0]) >= x1
            || a[1].max(b[1]) <= y0
            || a[1].min(b[1]) >= y1
        {
            return false;
        }
        let side = |px: i64, py: i64| (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
        let s = [side(x0, y0), side(x1, y0), side(x0, y1), side(x1, y1)];
        s.iter().any(|&v| v < 0) && s.iter().any(|&v| v > 0)
    }

    /// Is segment a–b (doubled coordinates) inside the free region?
    pub fn segment_free(&self, a: [i64; 2], b: [i64; 2]) -> bool {
        if !self.point_free(a) || !self.point_free(b) {
            return false;
        }
        let (lo_x, hi_x) = (a[0].min(b[0]), a[0].max(b[0]));
        // Walk the pixel columns the segment spans; in each, only the rows between the
        // segment's y at the column's sides can meet it.
        let y_at = |x2: i64| -> (i64, i64) {
            // y (doubled) at doubled x, as floor and ceil of a rational.
            if a[0] == b[0] {
                return (a[1].min(b[1]), a[1].max(b[1]));
            }
            let num = a[1] * (b[0] - a[0]) + (b[1] - a[1]) * (x2 - a[0]);
            let den = b[0] - a[0];
            let (num, den) = if den < 0 { (-num, -den) } else { (num, den) };
            (num.div_euclid(den), (num + den - 1).div_euclid(den))
        };
        let (c0, c1) = (
            lo_x.div_euclid(2),
            (hi_x - 1).div_euclid(2).max(lo_x.div_euclid(2)),
        );
        for cx in c0..=c1 {
            let (xa, xb) = ((2 * cx).max(lo_x), (2 * cx + 2).min(hi_x));
            let (f1, e1) = y_at(xa);
            let (f2, e2) = y_at(xb);
            let (ylo, yhi) = (f1.min(f2), e1.max(e2));
            for ry in ylo.div_euclid(2) - 1..=yhi.div_euclid(2) + 1 {
                if self.at(cx, ry) && Self::crosses(a, b, cx, ry) {
                    return false;
                }
            }
        }
        // A segment on a lattice line enters no open square; it must not run between two
        // blocked pixels.
        if a[0] == b[0] && a[0] % 2 == 0 {
            let x = a[0] / 2;
            let (y0, y1) = (a[1].min(b[1]), a[1].max(b[1]));
            for ry in y0.div_euclid(2)..(y1 + 1).div_euclid(2) {
                if 2 * ry + 2 > y0 && 2 * ry < y1 && self.at(x - 1, ry) && self.at(x, ry) {
                    return false;
                }
            }
        }
        if a[1] == b[1] && a[1] % 2 == 0 {
            let y = a[1] / 2;
            let (x0, x1) = (a[0].min(b[0]), a[0].max(b[0]));
            for rx in x0.div_euclid(2)..(x1 + 1).div_euclid(2) {
                if 2 * rx + 2 > x0 && 2 * rx < x1 && self.at(rx, y - 1) && self.at(rx, y) {
                    return false;
                }
            }
        }
        if self.pinch == Pinch::Closed {
            // Passing through a pinch point (not ending there) crosses no blocked interior
            // but squeezes between the two blocked pixels: any such line runs from one free
            // pixel's side to the other's (towards a blocked one it would enter it).
            if self
                .lattice_points_on(a, b)
                .into_iter()
                .any(|c| c != a && c != b && self.is_pinch(c))
            {
                return false;
            }
        }
        true
    }

    /// Lattice points (doubled coordinates) on segment a–b, ends included.
    fn lattice_points_on(&self, a: [i64; 2], b: [i64; 2]) -> Vec<[i64; 2]> {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let g = gcd(dx.abs(), dy.abs());
        if g == 0 {
            return vec![a];
        }
        (0..=g)
            .map(|k| [a[0] + dx / g * k, a[1] + dy / g * k])
            .filter(|p| p[0] % 2 == 0 && p[1] % 2 == 0)
            .collect()
    }

    fn is_pinch(&self, c: [i64; 2]) -> bool {
        let (x, y) = (c[0] / 2, c[1] / 2);
        let q = [
            self.at(x - 1, y - 1),
            self.at(x, y - 1),
            self.at(x - 1, y),
            self.at(x, y),
        ];
        q.iter().filter(|&&b| b).count() == 2 && q[0] == q[3]
    }

    /// Shortest free path length from `s` to `g` (pixel-area coordinates on the half-pixel
    /// lattice), or None when no path exists.
    pub fn shortest(&self, s: [f64; 2], g: [f64; 2]) -> Option<f64> {
        let (s, g) = (doubled(s), doubled(g));
        if !self.point_free(s) || !self.point_free(g) {
            return None;
        }
        if self.segment_free(s, g) {
            return Some(dist(s, g));
        }
        let n = self.corners.len();
        // Node n is the start; the goal is reached from any corner that sees it.
        let to_goal: Vec<Option<f64>> = self
            .corners
            .iter()
            .map(|&c| self.segment_free(c, g).then(|| dist(c, g)))
            .collect();
        let mut best = vec![f64::INFINITY; n];
        let mut heap = BinaryHeap::new();
        for (i, &c) in self.corners.iter().enumerate() {
            if self.segment_free(s, c) {
                best[i] = dist(s, c);
                heap.push(Item(best[i], i as u32));
            }
        }
        let mut answer = f64::INFINITY;
        while let Some(Item(d, i)) = heap.pop() {
            if d > best[i as usize] || d >= answer {
                continue;
            }
            if let Some(t) = to_goal[i as usize] {
                answer = answer.min(d + t);
            }
            for &(j, l) in &self.adj[i as usize] {
                let nd = d + l;
                if nd < best[j as usize] {
                    best[j as usize] = nd;
                    heap.push(Item(nd, j));
                }
            }
        }
        answer.is_finite().then_some(answer)
    }

    /// Does the polyline (pixel-area coordinates) stay in the free region? Vertices must be
    /// on the half-pixel lattice (a map's turning points are pixel corners).
    pub fn path_free(&self, path: &[[f64; 2]]) -> bool {
        path.windows(2)
            .all(|w| self.segment_free(doubled(w[0]), doubled(w[1])))
    }
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// Free pixels whose neighbours within 2 px are free too: the simplification (≤ 2 px,
/// beside walls only) never gives them up, so a start there is free with either setting.
pub fn open_pixels(b: &[u8], w: usize, h: usize) -> Vec<usize> {
    (0..b.len())
        .filter(|&i| {
            let (x, y) = ((i % w) as i64, (i / w) as i64);
            (-2..=2).all(|dy| {
                (-2..=2).all(|dx| {
                    let (xx, yy) = (x + dx, y + dy);
                    xx >= 0
                        && yy >= 0
                        && xx < w as i64
                        && yy < h as i64
                        && b[(yy * w as i64 + xx) as usize] == 0
                })
            })
        })
        .collect()
}
