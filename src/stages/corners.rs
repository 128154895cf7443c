//! Stage 5, turning points by the Rosenfeld–Johnston k-cosine (paper formulas 4–5) with
//! non-maximum suppression, then (beyond the paper) sub-pixel vertices.
//!
//! 1. For boundary point Pᵢ with a = Pᵢ₊ₖ − Pᵢ and b = Pᵢ₋ₖ − Pᵢ (indices cyclic),
//!    gᵢ = a·b / (|a||b|): −1 straight, 0 a right angle, 1 a spike (formula 4).
//! 2. Candidates: gᵢ > Tc with Tc = cos(2·atan C) (formula 5).
//! 3. Suppression with neighbour radius r: a candidate is kept when no other candidate
//!    within r steps along the boundary has a larger g (ties go to the lower index).
//! 4. Refinement: the boundary between two kept corners is one straight side. A line is
//!    fitted (total least squares) to the sub-pixel crossings of the threshold on the
//!    cracks between the side's boundary pixels and the ground next to them (grey levels
//!    interpolated). A corner whose two sides turn by less than [`MIN_TURN_DEG`] is not a
//!    corner (staircase or noise) and is dropped; the others become the intersection of
//!    their two side lines. `raw` keeps the paper's corner pixel instead.
//!
//! ```
//! use turnpath::stages::corners::{curvature_threshold, k_cosine};
//! // A 12×12 square's boundary: a corner has g = 0 (a right angle), a side's middle −1.
//! let mut square = Vec::new();
//! for y in 0..12 { square.push([0, y]); }
//! for x in 1..12 { square.push([x, 11]); }
//! for y in (0..11).rev() { square.push([11, y]); }
//! for x in (1..11).rev() { square.push([x, 0]); }
//! let g = k_cosine(&square, 4);
//! assert!(g[11].abs() < 1e-6);
//! assert!((g[5] + 1.0).abs() < 1e-6);
//! assert!((curvature_threshold(1.0) - 0.0).abs() < 1e-12);
//! ```

use crate::geom::{pt, Point};

/// Corners whose two fitted sides turn by less than this (degrees) are dropped.
pub const MIN_TURN_DEG: f64 = 12.0;

/// A polygon's vertices per object (the stage's result).
pub type TurningPoints = Vec<Point>;

/// Tc = cos(2·atan C) (formula 5).
pub fn curvature_threshold(c: f64) -> f64 {
    (2.0 * c.atan()).cos()
}

/// k-cosine of every boundary point into `g` (formula 4), indices cyclic.
pub fn k_cosine_into(points: &[[u32; 2]], k: usize, g: &mut Vec<f32>) {
    g.clear();
    let n = points.len();
    if n < 3 || k == 0 {
        g.resize(n, -1.0);
        return;
    }
    let k = k % n;
    for i in 0..n {
        let p = points[i];
        let f = points[(i + k) % n];
        let b = points[(i + n - k) % n];
        let (ax, ay) = (f[0] as f64 - p[0] as f64, f[1] as f64 - p[1] as f64);
        let (bx, by) = (b[0] as f64 - p[0] as f64, b[1] as f64 - p[1] as f64);
        let na = (ax * ax + ay * ay) * (bx * bx + by * by);
        g.push(if na > 0.0 {
            ((ax * bx + ay * by) / na.sqrt()) as f32
        } else {
            -1.0
        });
    }
}

/// k-cosine as a new vector.
pub fn k_cosine(points: &[[u32; 2]], k: usize) -> Vec<f32> {
    let mut g = Vec::new();
    k_cosine_into(points, k, &mut g);
    g
}

/// Indices with g > Tc, ascending.
pub fn candidates_into(g: &[f32], tc: f64, out: &mut Vec<u32>) {
    out.clear();
    out.extend(
        g.iter()
            .enumerate()
            .filter(|(_, &v)| v as f64 > tc)
            .map(|(i, _)| i as u32),
    );
}

/// Non-maximum suppression along a closed boundary of `n` points: keep each candidate
/// that beats every other candidate within `radius` steps (larger g; ties: lower index).
pub fn suppress_non_maxima(
    g: &[f32],
    candidates: &[u32],
    radius: usize,
    n: usize,
    out: &mut Vec<u32>,
) {
    out.clear();
    let m = candidates.len();
    let beats = |a: u32, b: u32| {
        let (ga, gb) = (g[a as usize], g[b as usize]);
        ga > gb || (ga == gb && a < b)
    };
    let cyclic = |a: u32, b: u32| {
        let d = a.abs_diff(b) as usize;
        d.min(n - d)
    };
    for (j, &c) in candidates.iter().enumerate() {
        let mut keep = true;
        // Walk forward and backward through the sorted candidates while within radius.
        for step in 1..m {
            let o = candidates[(j + step) % m];
            if cyclic(c, o) > radius {
                break;
            }
            if !beats(c, o) {
                keep = false;
                break;
            }
        }
        if keep {
            for step in 1..m {
                let o = candidates[(j + m - step) % m];
                if cyclic(c, o) > radius {
                    break;
                }
                if !beats(c, o) {
                    keep = false;
                    break;
                }
            }
        }
        if keep {
            out.push(c);
        }
    }
}

/// The image around the boundaries, for sub-pixel crossings.
#[derive(Debug, Clone, Copy)]
pub struct Subpixel<'a> {
    /// Grey levels, width × height.
    pub gray: &'a [u8],
    /// Binary image, width × height, 1 = obstacle.
    pub binary: &'a [u8],
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
    /// The grey level half-way between obstacle and ground at the threshold (t + ½).
    pub level: f64,
}

/// Least-squares line accumulator (coordinates relative to `origin` for precision).
#[derive(Debug, Clone, Copy, Default)]
struct LineFit {
    n: f64,
    sx: f64,
    sy: f64,
    sxx: f64,
    sxy: f64,
    syy: f64,
}

impl LineFit {
    fn add(&mut self, x: f64, y: f64) {
        self.n += 1.0;
        self.sx += x;
        self.sy += y;
        self.sxx += x * x;
        self.sxy += x * y;
        self.syy += y * y;
    }

    /// Centroid and unit direction of the total-least-squares line.
    fn line(&self) -> Option<(Point, [f64; 2])> {
        if self.n < 2.0 {
            return None;
        }
        let (mx, my) = (self.sx / self.n, self.sy / self.n);
        let cxx = self.sxx / self.n - mx * mx;
        let cyy = self.syy / self.n - my * my;
        let cxy = self.sxy / self.n - mx * my;
        if cxx + cyy <= 1e-12 {
            return None;
        }
        let theta = 0.5 * (2.0 * cxy).atan2(cxx - cyy);
        Some((pt(mx, my), [theta.cos(), theta.sin()]))
    }
}

fn centre(p: [u32; 2]) -> Point {
    pt(p[0] as f64 + 0.5, p[1] as f64 + 0.5)
}

/// Fit the side from boundary index `a` to `b` (cyclic, a before b), skipping `trim`
/// points at each end; `sign` is +1 when the boundary runs counter-clockwise on screen.
fn fit_side(
    points: &[[u32; 2]],
    a: usize,
    b: usize,
    trim: usize,
    sign: f64,
    img: &Subpixel,
) -> Option<(Point, [f64; 2])> {
    let n = points.len();
    let len = (b + n - a) % n;
    let (pa, pb) = (centre(points[a]), centre(points[b]));
    let chord = pb - pa;
    let chord_len = chord.norm();
    if chord_len < 1e-9 {
        return None;
    }
    let (ux, uy) = (chord.x / chord_len, chord.y / chord_len);
    // Outward normal of this side: ground lies on the right of travel for the tracer.
    let (nx, ny) = (-uy * sign, ux * sign);
    let mut fit = LineFit::default();
    let (ox, oy) = (pa.x, pa.y);
    let (w, h) = (img.width as i64, img.height as i64);
    let t0 = trim.min(len / 2);
    for step in t0..=len.saturating_sub(t0) {
        let p = points[(a + step) % n];
        let (x, y) = (p[0] as i64, p[1] as i64);
        let gp = img.gray[(y * w + x) as usize] as f64;
        for (dx, dy) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
            if (dx as f64) * nx + (dy as f64) * ny < 0.3 {
                continue; // a crack facing another side
            }
            let (qx, qy) = (x + dx, y + dy);
            if qx < 0 || qy < 0 || qx >= w || qy >= h {
                continue;
            }
            let qi = (qy * w + qx) as usize;
            if img.binary[qi] != 0 {
                continue;
            }
            let gq = img.gray[qi] as f64;
            let t = if gq != gp {
                ((img.level - gp) / (gq - gp)).clamp(0.0, 1.0)
            } else {
                0.5
            };
            let cx = x as f64 + 0.5 + t * dx as f64 - ox;
            let cy = y as f64 + 0.5 + t * dy as f64 - oy;
            fit.add(cx, cy);
        }
    }
    let (c, mut d) = fit.line()?;
    if d[0] * ux + d[1] * uy < 0.0 {
        d = [-d[0], -d[1]];
    }
    Some((pt(c.x + ox, c.y + oy), d))
}

fn intersect(l1: &(Point, [f64; 2]), l2: &(Point, [f64; 2])) -> Option<Point> {
    let (p, d) = l1;
    let (q, e) = l2;
    let den = d[0] * e[1] - d[1] * e[0];
    if den.abs() < 1e-9 {
        return None;
    }
    let (wx, wy) = (q.x - p.x, q.y - p.y);
    let s = (wx * e[1] - wy * e[0]) / den;
    Some(pt(p.x + s * d[0], p.y + s * d[1]))
}

/// Drop corners whose sides turn by less than [`MIN_TURN_DEG`] (the staircase of a
/// straight side, noise) and return the vertices: side-line intersections, or the
/// corner pixels' centres with `raw`. `corners` are ascending boundary indices.
pub fn refine_corners(
    points: &[[u32; 2]],
    corners: &mut Vec<u32>,
    k: usize,
    raw: bool,
    img: &Subpixel,
) -> Vec<Point> {
    let n = points.len();
    let sign = if crate::stages::boundaries::shoelace2(points) <= 0 {
        1.0
    } else {
        -1.0
    };
    let min_turn = MIN_TURN_DEG.to_radians().cos();
    // Side j runs from corner j to corner j + 1. Dropping corner j merges sides j − 1 and
    // j into one; every other side keeps its two corners, so only that one is refitted.
    let side = |corners: &[u32], j: usize| {
        let m = corners.len();
        let (a, b) = (corners[j] as usize, corners[(j + 1) % m] as usize);
        let len = (b + n - a) % n;
        let trim = k.max(2).min(len / 4);
        fit_side(points, a, b, trim, sign, img)
    };
    let mut sides: Vec<Option<(Point, [f64; 2])>> = Vec::new();
    if corners.len() >= 3 {
        sides.extend((0..corners.len()).map(|j| side(corners, j)));
    }
    while corners.len() > 3 {
        let m = corners.len();
        // The corner j sits between side j−1 and side j; the straightest one goes first.
        let mut straightest: Option<(usize, f64)> = None;
        for j in 0..m {
            let (Some(s0), Some(s1)) = (&sides[(j + m - 1) % m], &sides[j]) else {
                continue;
            };
            let cos_turn = s0.1[0] * s1.1[0] + s0.1[1] * s1.1[1];
            if cos_turn > min_turn && straightest.is_none_or(|(_, c)| cos_turn > c) {
                straightest = Some((j, cos_turn));
            }
        }
        let Some((j, _)) = straightest else {
            break;
        };
        corners.remove(j);
        sides.remove(j);
        let merged = (j + m - 2) % (m - 1);
        sides[merged] = side(corners, merged);
    }
    let m = corners.len();
    let far = (3 * k).max(6) as f64;
    (0..m)
        .map(|j| {
            let pixel = centre(points[corners[j] as usize]);
            if raw || m < 3 {
                return pixel;
            }
            match (&sides[(j + m - 1) % m], &sides[j]) {
                (Some(s0), Some(s1)) => match intersect(s0, s1) {
                    Some(v) if (v - pixel).norm() <= far => v,
                    _ => pixel,
                },
                _ => pixel,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;

    fn square_boundary(s: u32) -> Vec<[u32; 2]> {
        let mut b = Vec::new();
        for y in 0..s {
            b.push([0, y]);
        }
        for x in 1..s {
            b.push([x, s - 1]);
        }
        for y in (0..s - 1).rev() {
            b.push([s - 1, y]);
        }
        for x in (1..s - 1).rev() {
            b.push([x, 0]);
        }
        b
    }

    #[test]
    fn threshold_formula_5() {
        assert!((curvature_threshold(1.0)).abs() < 1e-12);
        assert!((curvature_threshold(2.0) - (-0.6)).abs() < 1e-12);
    }

    #[test]
    fn square_has_four_corners() {
        let b = square_boundary(12);
        let g = k_cosine(&b, 4);
        let mut cand = Vec::new();
        candidates_into(&g, -0.5, &mut cand);
        let mut kept = Vec::new();
        suppress_non_maxima(&g, &cand, 6, b.len(), &mut kept);
        assert_eq!(kept, vec![0, 11, 22, 33]);
    }

    #[test]
    fn suppression_keeps_one_of_a_plateau() {
        let g = [
            0.5f32, 0.5, 0.5, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, 0.9,
        ];
        let mut kept = Vec::new();
        suppress_non_maxima(&g, &[0, 1, 2, 11], 2, g.len(), &mut kept);
        assert_eq!(kept, vec![11], "11 wraps round next to 0 and 1");
        suppress_non_maxima(&g, &[0, 1, 2], 2, g.len(), &mut kept);
        assert_eq!(kept, vec![0]);
    }

    #[test]
    fn tiny_boundaries_are_straight() {
        assert_eq!(k_cosine(&[[0, 0], [1, 0]], 4), vec![-1.0, -1.0]);
        assert!(k_cosine(&[], 4).is_empty());
    }

    #[test]
    fn refinement_finds_the_square_outline() {
        // A hard 12×12 square at (2,2): its outline is x, y ∈ {2, 14}.
        let (w, h) = (16usize, 16usize);
        let mut binary = vec![0u8; w * h];
        for y in 2..14 {
            for x in 2..14 {
                binary[y * w + x] = 1;
            }
        }
        let gray: Vec<u8> = binary
            .iter()
            .map(|&b| if b == 1 { 0 } else { 255 })
            .collect();
        let b: Vec<[u32; 2]> = square_boundary(12)
            .iter()
            .map(|p| [p[0] + 2, p[1] + 2])
            .collect();
        let img = Subpixel {
            gray: &gray,
            binary: &binary,
            width: w,
            height: h,
            level: 127.5,
        };
        let mut corners = vec![0, 11, 22, 33];
        let v = refine_corners(&b, &mut corners, 4, false, &img);
        let want = [pt(2.0, 2.0), pt(2.0, 14.0), pt(14.0, 14.0), pt(14.0, 2.0)];
        for (got, want) in v.iter().zip(want) {
            assert!((got - want).norm() < 1e-9, "{got} vs {want}");
        }
        // A spurious corner in the middle of a side is dropped.
        let mut corners = vec![0, 5, 11, 22, 33];
        let v = refine_corners(&b, &mut corners, 4, false, &img);
        assert_eq!(corners, vec![0, 11, 22, 33]);
        assert_eq!(v.len(), 4);
        let raw = refine_corners(&b, &mut corners, 4, true, &img);
        assert_eq!(raw[0], pt(2.5, 2.5));
    }
}
