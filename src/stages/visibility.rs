//! Stage 8: network nodes, forbidden paths and the visibility graph (paper formulas 11–15).
//!
//! Nodes (formulas 11–12): D1 = start, then every vertex of every banded obstacle in
//! order, Dk = goal. A segment Da Db is a *forbidden path* (M(a, b) = ∞, formula 13) when it
//! passes through an obstacle's interior. Two tests:
//!
//! * [`VisibilityMethod::Exact`] (default): exact, on the kernel's robust predicates. A
//!   segment may run along an edge or through a vertex, never through an interior —
//!   right for vertical segments, slivers thinner than a pixel, collinear vertices and
//!   end points on a boundary.
//! * [`VisibilityMethod::Paper`]: the paper's detection points: x stepped from x_a + 1 to
//!   x_b − 1, the point on the line tested for *strict* inclusion in all half-planes
//!   a_jᵀD ≤ b_j of an obstacle (formula 15). Faithful, so it misses vertical segments
//!   and crossings thinner than a pixel step.
//!
//! The exact graph keeps only the segments a shortest path can use: a shortest path bends
//! only at obstacle vertices and leaves each bend along a line that supports the obstacle
//! there, so a candidate must be tangent at each end that is a vertex (between convex
//! obstacles: the bitangents and the obstacles' own edges). Candidates come from a linear
//! scan of each other polygon's edge signs, and each is tested only against the polygons
//! in the grid cells it crosses (a uniform grid over the banded obstacles, with
//! bounding-circle rejections), never against every edge: no O(n³) step. Polygons outside
//! a vertex's tangent cone are skipped, and far candidates whose ray lies strictly inside
//! the inscribed-disk angle of a polygon wholly nearer than them are forbidden without a
//! walk (an occlusion shortcut; rays near an interval's end get the exact test). The
//! paper's build tests every pair, as the paper does.
//!
//! Worst case: the grid build counts its work, and past [`GRID_WORK_PER_N2_LOG_N`] ·
//! n² ⌈log₂ n⌉ it hands over to a rotational sweep (Lee's algorithm, specialised to
//! disjoint convex polygons: around each node the polygons the ray crosses are kept in a
//! treap, nearest first), so the exact convex build is O(n² log n) on every input and
//! O(n + edges) in memory. [`build_visibility_sweep`] runs the sweep alone. The concave
//! build (`convexify: false`) does the same over the obstacles' edges (Lee's sweep with
//! the vertices on the ray taken nearest first), for simple polygons; a band holding an
//! enclosed room is joined to it by crossing bridge edges, and stays on the grid build.
//!
//! Live editing: [`build_visibility_cached`] keeps the graph of everything but what is
//! being dragged and rebuilds only the moving items' nodes (see [`VisibilityCache`]).
//!
//! Counts: `candidates` is the number of segments the test examined (tangent pairs for the
//! exact build, all pairs for the paper's), `forbidden` how many of them it rejected;
//! visible pairs that cannot be on a shortest path are not counted at all.
//!
//! ```
//! use turnpath::geom::pt;
//! use turnpath::scene::VisibilityMethod;
//! use turnpath::stages::visibility::build_visibility;
//! let sq = vec![pt(4.0, -1.0), pt(6.0, -1.0), pt(6.0, 1.0), pt(4.0, 1.0)];
//! let g = build_visibility(pt(0.0, 0.0), pt(10.0, 0.0), &[sq], true, VisibilityMethod::Exact);
//! assert_eq!(g.nodes.len(), 6);
//! assert!(!g.edges.contains(&[0, 5])); // start–goal goes through the square
//! assert!(g.edges.contains(&[0, 1])); // start → (4,−1)
//! ```

use crate::geom::{
    into_interior, orient, orient_value, point_strictly_inside_nonzero, segment_enters_convex,
    segment_enters_polygon, segments_cross_properly, Bbox, Orientation, Point, Polygon, Vector,
};
use crate::scene::VisibilityMethod;

/// The network and its visible segments.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VisibilityGraph {
    /// D1 = start, the banded obstacles' vertices in order, Dk = goal.
    pub nodes: Vec<Point>,
    /// For each node the (polygon, vertex) it is, `None` for start and goal.
    pub node_polygon: Vec<Option<(u32, u32)>>,
    /// Nodes strictly inside some banded obstacle: they connect to nothing.
    pub blocked: Vec<bool>,
    /// Visible segments as node pairs `[a, b]` with a < b, and their lengths.
    pub edges: Vec<[u32; 2]>,
    pub lengths: Vec<f64>,
    /// Segments examined by the forbidden-path test (see the module doc).
    pub candidates: usize,
    /// Examined segments the test rejected.
    pub forbidden: usize,
    /// Whether the exact convex build handed over to the rotational sweep (its grid
    /// build ran past the O(n² log n) budget).
    pub swept: bool,
    /// The grid build's work as a fraction of n² ⌈log₂ n⌉ (0 for the other builds).
    pub grid_work: f64,
}

/// The nodes joined to `node` by `edges` (pairs of node indices), sorted, each once.
pub fn neighbours(edges: &[[u32; 2]], node: u32) -> Vec<u32> {
    let mut out: Vec<u32> = edges
        .iter()
        .filter_map(|&[a, b]| match (a == node, b == node) {
            (true, _) => Some(b),
            (_, true) => Some(a),
            _ => None,
        })
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// The banded obstacles with a uniform grid for fast segment rejection.
#[derive(Debug, Clone)]
pub struct ObstacleIndex {
    /// The polygons, counter-clockwise (maths axes) copies of the input.
    pub polygons: Vec<Polygon>,
    /// Whether each copy reverses its input polygon (node numbers follow the input).
    pub reversed: Vec<bool>,
    /// Polygons are convex and counter-clockwise (enables the fast exact test).
    pub convex: bool,
    boxes: Vec<Bbox>,
    /// A bounding circle per polygon (centre, radius) for cheap float rejections.
    circles: Vec<(Point, f64)>,
    /// Radius of a disk around the circle's centre inside each convex polygon (0 if none).
    inner_radius: Vec<f64>,
    origin: Point,
    cell: f64,
    nx: usize,
    ny: usize,
    cell_start: Vec<u32>,
    cell_items: Vec<u32>,
    stamp: Vec<u32>,
    epoch: u32,
    /// Work done by the grid build so far (cells visited, polygons scanned, vertices), for
    /// its O(n² log n) budget.
    work: u64,
}

impl ObstacleIndex {
    /// Index banded polygons of either orientation (convex when `convex`).
    pub fn new(input: &[Polygon], convex: bool) -> ObstacleIndex {
        let reversed: Vec<bool> = input
            .iter()
            .map(|p| crate::geom::signed_area2(p) < 0.0)
            .collect();
        let polygons: Vec<Polygon> = input
            .iter()
            .zip(&reversed)
            .map(|(p, &r)| {
                if r {
                    p.iter().rev().copied().collect()
                } else {
                    p.clone()
                }
            })
            .collect();
        let boxes: Vec<Bbox> = polygons.iter().map(|p| Bbox::of(p)).collect();
        let mut all = Bbox {
            min_x: f64::INFINITY,
            min_y: f64::INFINITY,
            max_x: f64::NEG_INFINITY,
            max_y: f64::NEG_INFINITY,
        };
        for b in &boxes {
            all.min_x = all.min_x.min(b.min_x);
            all.min_y = all.min_y.min(b.min_y);
            all.max_x = all.max_x.max(b.max_x);
            all.max_y = all.max_y.max(b.max_y);
        }
        let (nx, ny, cell, origin);
        if input.is_empty() || !all.min_x.is_finite() {
            (nx, ny, cell, origin) = (0, 0, 1.0, Point::new(0.0, 0.0));
        } else {
            let w = (all.max_x - all.min_x).max(1e-9);
            let h = (all.max_y - all.min_y).max(1e-9);
            // About two cells per polygon: cells rarely hold more than one polygon.
            let target = (2 * input.len()).clamp(1, 1 << 16) as f64;
            cell = ((w * h) / target).sqrt().max(w.max(h) / 4096.0);
            nx = ((w / cell).ceil() as usize).max(1);
            ny = ((h / cell).ceil() as usize).max(1);
            origin = Point::new(all.min_x, all.min_y);
        }
        let count = polygons.len();
        let circles: Vec<(Point, f64)> = polygons
            .iter()
            .zip(&boxes)
            .map(|(p, b)| {
                let c = Point::new((b.min_x + b.max_x) / 2.0, (b.min_y + b.max_y) / 2.0);
                let r = p.iter().map(|q| (q - c).norm()).fold(0.0, f64::max);
                (c, r * (1.0 + 1e-9) + 1e-9)
            })
            .collect();
        let inner_radius: Vec<f64> = polygons
            .iter()
            .zip(&circles)
            .map(|(p, &(c, _))| {
                let n = p.len();
                if !convex || n < 3 {
                    return 0.0;
                }
                // Distance from the centre to every edge line (negative if outside one).
                let mut m = f64::INFINITY;
                for j in 0..n {
                    let (a, b) = (p[j], p[(j + 1) % n]);
                    let e = b - a;
                    let len = e.norm();
                    if len == 0.0 {
                        continue;
                    }
                    m = m.min((e.x * (c - a).y - e.y * (c - a).x) / len);
                }
                if m.is_finite() && m > 0.0 {
                    m * (1.0 - 1e-9)
                } else {
                    0.0
                }
            })
            .collect();
        let mut index = ObstacleIndex {
            polygons,
            reversed,
            convex,
            boxes,
            inner_radius,
            circles,
            origin,
            cell,
            nx,
            ny,
            cell_start: vec![0; nx * ny + 1],
            cell_items: Vec::new(),
            stamp: vec![0; count],
            epoch: 0,
            work: 0,
        };
        if nx > 0 {
            let mut counts = vec![0u32; nx * ny];
            for b in &index.boxes {
                let (x0, y0, x1, y1) = index.cell_range(b);
                for cy in y0..=y1 {
                    for cx in x0..=x1 {
                        counts[cy * nx + cx] += 1;
                    }
                }
            }
            let mut acc = 0u32;
            for (i, c) in counts.iter().enumerate() {
                index.cell_start[i] = acc;
                acc += c;
            }
            index.cell_start[nx * ny] = acc;
            index.cell_items = vec![0; acc as usize];
            let mut fill = index.cell_start.clone();
            for (pi, b) in index.boxes.iter().enumerate() {
                let (x0, y0, x1, y1) = index.cell_range(b);
                for cy in y0..=y1 {
                    for cx in x0..=x1 {
                        let c = cy * nx + cx;
                        index.cell_items[fill[c] as usize] = pi as u32;
                        fill[c] += 1;
                    }
                }
            }
        }
        index
    }

    fn cell_of(&self, x: f64, y: f64) -> (usize, usize) {
        let cx = ((x - self.origin.x) / self.cell).floor();
        let cy = ((y - self.origin.y) / self.cell).floor();
        (
            cx.clamp(0.0, (self.nx - 1) as f64) as usize,
            cy.clamp(0.0, (self.ny - 1) as f64) as usize,
        )
    }

    /// Cells a box covers, widened by a rounding guard.
    fn cell_range(&self, b: &Bbox) -> (usize, usize, usize, usize) {
        let eps = self.cell * 1e-6;
        let (x0, y0) = self.cell_of(b.min_x - eps, b.min_y - eps);
        let (x1, y1) = self.cell_of(b.max_x + eps, b.max_y + eps);
        (x0, y0, x1, y1)
    }

    fn next_epoch(&mut self) {
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.epoch = 1;
        }
    }

    /// Visit each polygon whose grid cells the segment crosses, once; stop when `f` says so.
    fn for_each_polygon_near(
        &mut self,
        a: Point,
        b: Point,
        mut f: impl FnMut(&Self, usize) -> bool,
    ) -> bool {
        if self.nx == 0 {
            return false;
        }
        self.next_epoch();
        // Grid coordinates.
        let ga = (
            (a.x - self.origin.x) / self.cell,
            (a.y - self.origin.y) / self.cell,
        );
        let gb = (
            (b.x - self.origin.x) / self.cell,
            (b.y - self.origin.y) / self.cell,
        );
        let (dx, dy) = (gb.0 - ga.0, gb.1 - ga.1);
        // Clip to the grid (Liang–Barsky) with a small guard band.
        let (nxf, nyf) = (self.nx as f64, self.ny as f64);
        let g = 1e-7;
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, ga.0 + g),
            (dx, nxf + g - ga.0),
            (-dy, ga.1 + g),
            (dy, nyf + g - ga.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        if t0 > t1 {
            return false;
        }
        let sx = ga.0 + dx * t0;
        let sy = ga.1 + dy * t0;
        let clampi = |v: f64, n: usize| (v.floor().max(0.0) as usize).min(n - 1);
        let (mut cx, mut cy) = (clampi(sx, self.nx), clampi(sy, self.ny));
        let (ex, ey) = (
            clampi(ga.0 + dx * t1, self.nx),
            clampi(ga.1 + dy * t1, self.ny),
        );
        let step_x: i64 = if dx > 0.0 { 1 } else { -1 };
        let step_y: i64 = if dy > 0.0 { 1 } else { -1 };
        let inv_x = if dx != 0.0 {
            1.0 / dx.abs()
        } else {
            f64::INFINITY
        };
        let inv_y = if dy != 0.0 {
            1.0 / dy.abs()
        } else {
            f64::INFINITY
        };
        let mut tmax_x = if dx > 0.0 {
            ((cx + 1) as f64 - ga.0) * inv_x
        } else if dx < 0.0 {
            (ga.0 - cx as f64) * inv_x
        } else {
            f64::INFINITY
        };
        let mut tmax_y = if dy > 0.0 {
            ((cy + 1) as f64 - ga.1) * inv_y
        } else if dy < 0.0 {
            (ga.1 - cy as f64) * inv_y
        } else {
            f64::INFINITY
        };
        let max_steps = self.nx + self.ny + 4;
        for _ in 0..max_steps {
            // Visit this cell and, near cell corners, tolerate rounding by the guard in boxes.
            let c = cy * self.nx + cx;
            let (s, e) = (self.cell_start[c] as usize, self.cell_start[c + 1] as usize);
            self.work += 1 + (e - s) as u64;
            for k in s..e {
                let pi = self.cell_items[k] as usize;
                if self.stamp[pi] != self.epoch {
                    self.stamp[pi] = self.epoch;
                    self.work += self.polygons[pi].len() as u64;
                    if f(self, pi) {
                        return true;
                    }
                }
            }
            if cx == ex && cy == ey {
                break;
            }
            if tmax_x < tmax_y {
                let nx = cx as i64 + step_x;
                if nx < 0 || nx >= self.nx as i64 {
                    break;
                }
                cx = nx as usize;
                tmax_x += inv_x;
            } else {
                let ny = cy as i64 + step_y;
                if ny < 0 || ny >= self.ny as i64 {
                    break;
                }
                cy = ny as usize;
                tmax_y += inv_y;
            }
        }
        false
    }

    /// Exact: does the open segment `u v` pass through the interior of some obstacle?
    /// Polygons in `skip` are not tested (the caller knows the segment supports them).
    pub fn segment_blocked(&mut self, u: Point, v: Point, skip: [u32; 2]) -> bool {
        let sb = Bbox::of(&[u, v]);
        let convex = self.convex;
        self.for_each_polygon_near(u, v, |me, pi| {
            if pi as u32 == skip[0] || pi as u32 == skip[1] || !me.boxes[pi].overlaps(&sb) {
                return false;
            }
            let (c, r) = me.circles[pi];
            if crate::geom::dist_point_segment(c, u, v) > r {
                return false;
            }
            let poly = &me.polygons[pi];
            if convex {
                segment_enters_convex(u, v, poly)
            } else {
                segment_enters_polygon(u, v, poly)
            }
        })
    }

    /// Whether polygon `qi`'s bounding circle lies wholly outside the double cone of
    /// lines through `p` that keep `a` and `b` on one side (`None`: no cone).
    fn outside_cone(&self, qi: usize, p: Point, cone: Option<(Vector, Vector)>) -> bool {
        let Some((a, b)) = cone else { return false };
        let (c, r) = self.circles[qi];
        let d = c - p;
        let (ca, cb) = (d.x * a.y - d.y * a.x, d.x * b.y - d.y * b.x);
        let guard = 1.0 + 1e-9;
        ca * cb < 0.0 && ca.abs() > r * a.norm() * guard && cb.abs() > r * b.norm() * guard
    }

    /// Polygons whose boxes meet the square of half-side `r` around `p` (each once).
    pub fn polygons_within(&mut self, p: Point, r: f64, out: &mut Vec<usize>) {
        if self.nx == 0 {
            return;
        }
        self.next_epoch();
        let b = Bbox {
            min_x: p.x - r,
            min_y: p.y - r,
            max_x: p.x + r,
            max_y: p.y + r,
        };
        let (x0, y0, x1, y1) = self.cell_range(&b);
        for cy in y0..=y1 {
            for cx in x0..=x1 {
                let c = cy * self.nx + cx;
                for k in self.cell_start[c] as usize..self.cell_start[c + 1] as usize {
                    let pi = self.cell_items[k] as usize;
                    if self.stamp[pi] != self.epoch {
                        self.stamp[pi] = self.epoch;
                        out.push(pi);
                    }
                }
            }
        }
    }

    /// Index of an obstacle whose interior strictly contains `p`, if any.
    pub fn containing(&self, p: Point) -> Option<usize> {
        if self.nx == 0 {
            return None;
        }
        let (cx, cy) = self.cell_of(p.x, p.y);
        let c = cy * self.nx + cx;
        (self.cell_start[c] as usize..self.cell_start[c + 1] as usize)
            .map(|k| self.cell_items[k] as usize)
            .find(|&pi| {
                let b = &self.boxes[pi];
                p.x > b.min_x
                    && p.x < b.max_x
                    && p.y > b.min_y
                    && p.y < b.max_y
                    && self.strictly_inside(p, pi)
            })
    }

    fn strictly_inside(&self, p: Point, pi: usize) -> bool {
        let poly = &self.polygons[pi];
        if self.convex {
            let n = poly.len();
            n >= 3
                && (0..n)
                    .all(|j| orient(poly[j], poly[(j + 1) % n], p) == Orientation::CounterClockwise)
        } else {
            point_strictly_inside_nonzero(p, poly)
        }
    }

    /// The paper's test (formula 15 with detection points): the first detection point
    /// strictly inside an obstacle, and that obstacle. `None`: the pair is connected.
    pub fn paper_detection(&self, a: Point, b: Point) -> Option<(Point, usize)> {
        let (p, q) = if a.x <= b.x { (a, b) } else { (b, a) };
        if q.x == p.x {
            return None; // no x steps: the paper never looks (its blind spot)
        }
        let slope = (q.y - p.y) / (q.x - p.x);
        // At most MAX_DETECTION_POINTS steps (and never a step that rounds to nothing),
        // so absurd coordinates cannot hang the test.
        let steps = (q.x - p.x - 1.0)
            .floor()
            .clamp(0.0, MAX_DETECTION_POINTS as f64) as usize;
        for s in 1..=steps {
            let x = p.x + s as f64;
            let d = Point::new(x, p.y + slope * (x - p.x));
            if let Some(pi) = self.containing(d) {
                return Some((d, pi));
            }
        }
        None
    }
}

/// Most detection points the paper's test samples on one segment (a 10⁶-pixel-wide scene).
pub const MAX_DETECTION_POINTS: usize = 1_000_000;

/// The internal (counter-clockwise) edge index whose given-numbering index is `g`.
fn given_edge_inverse(g: usize, rev: bool, n: usize) -> usize {
    if rev {
        (2 * n - 2 - g) % n
    } else {
        g
    }
}

/// Angle guard (radians) for the float occlusion shortcut.
const ANGLE_GUARD: f64 = 1e-9;

/// Add the angular interval [a, b] (b − a < π), split at ±π.
fn push_interval(out: &mut Vec<(f64, f64)>, a: f64, b: f64) {
    use std::f64::consts::PI;
    if a < -PI {
        out.push((a + 2.0 * PI, PI));
        out.push((-PI, b));
    } else if b > PI {
        out.push((a, PI));
        out.push((-PI, b - 2.0 * PI));
    } else {
        out.push((a, b));
    }
}

/// Sort and merge intervals that overlap by more than the guard.
fn merge_intervals(v: &mut Vec<(f64, f64)>) {
    v.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(v.len());
    for &(a, b) in v.iter() {
        match out.last_mut() {
            Some(last) if a < last.1 - ANGLE_GUARD => last.1 = last.1.max(b),
            _ => out.push((a, b)),
        }
    }
    *v = out;
}

/// Whether [a, b] lies strictly inside one merged interval, with the guard to spare.
fn covered(v: &[(f64, f64)], a: f64, b: f64) -> bool {
    let i = v.partition_point(|iv| iv.0 <= a - ANGLE_GUARD);
    (i >= 1 && b + ANGLE_GUARD <= v[i - 1].1) || (i >= 2 && b + ANGLE_GUARD <= v[i - 2].1)
}

/// Node list D1 … Dk (formulas 11–12) and each node's polygon.
pub fn network_nodes(
    start: Point,
    goal: Point,
    inflated: &[Polygon],
) -> (Vec<Point>, Vec<Option<(u32, u32)>>) {
    let k = inflated.iter().map(|p| p.len()).sum::<usize>() + 2;
    let mut nodes = Vec::with_capacity(k);
    let mut owner = Vec::with_capacity(k);
    nodes.push(start);
    owner.push(None);
    for (pi, poly) in inflated.iter().enumerate() {
        for (vi, &p) in poly.iter().enumerate() {
            nodes.push(p);
            owner.push(Some((pi as u32, vi as u32)));
        }
    }
    nodes.push(goal);
    owner.push(None);
    (nodes, owner)
}

/// Build the visibility graph over start, goal and the banded obstacles. `convex` says
/// the polygons are convex, counter-clockwise and pairwise disjoint (the obstacles stage
/// guarantees it with `convexify`).
pub fn build_visibility(
    start: Point,
    goal: Point,
    inflated: &[Polygon],
    convex: bool,
    method: VisibilityMethod,
) -> VisibilityGraph {
    build_visibility_with_budget(
        start,
        goal,
        inflated,
        convex,
        method,
        GRID_WORK_PER_N2_LOG_N,
    )
}

/// [`build_visibility`] with the grid build's work budget in units of n² ⌈log₂ n⌉
/// ([`GRID_WORK_PER_N2_LOG_N`] by default; 0 sends the exact convex build straight to
/// the rotational sweep). The graph is the same whatever the budget.
pub fn build_visibility_with_budget(
    start: Point,
    goal: Point,
    inflated: &[Polygon],
    convex: bool,
    method: VisibilityMethod,
    budget_factor: f64,
) -> VisibilityGraph {
    let mut index = ObstacleIndex::new(inflated, convex);
    let mut g = edgeless_graph(start, goal, inflated, &index);
    match method {
        VisibilityMethod::Paper => build_paper(&mut g, &index),
        VisibilityMethod::Exact if convex => {
            build_exact_convex(&mut g, &mut index, inflated, budget_factor)
        }
        VisibilityMethod::Exact => build_exact_general(&mut g, &mut index, inflated, budget_factor),
    }
    sort_edges(&mut g);
    g
}

/// The exact graph over convex, counter-clockwise, pairwise disjoint banded obstacles by
/// the rotational sweep alone (O(n² log n) on every input; see the module doc).
pub fn build_visibility_sweep(start: Point, goal: Point, inflated: &[Polygon]) -> VisibilityGraph {
    let index = ObstacleIndex::new(inflated, true);
    let mut g = edgeless_graph(start, goal, inflated, &index);
    build_exact_sweep(&mut g, &index, inflated);
    sort_edges(&mut g);
    g
}

/// The nodes D1 … Dk, each node's polygon and which nodes are blocked, no edges yet.
/// A node strictly inside an obstacle (start, goal, or a vertex of an overlapping
/// concave band) connects to nothing; disjoint convex bands hold none of their vertices.
fn edgeless_graph(
    start: Point,
    goal: Point,
    inflated: &[Polygon],
    index: &ObstacleIndex,
) -> VisibilityGraph {
    let (nodes, owner) = network_nodes(start, goal, inflated);
    let blocked = nodes
        .iter()
        .zip(&owner)
        .map(|(&p, o)| (o.is_none() || !index.convex) && index.containing(p).is_some())
        .collect();
    VisibilityGraph {
        nodes,
        node_polygon: owner,
        blocked,
        ..Default::default()
    }
}

/// Edges in (a, b) order, each once, lengths to match: every build, full or cached,
/// hands the search the same list.
fn sort_edges(g: &mut VisibilityGraph) {
    g.edges.sort_unstable();
    g.edges.dedup();
    let nodes = &g.nodes;
    g.lengths = g
        .edges
        .iter()
        .map(|&[a, b]| (nodes[b as usize] - nodes[a as usize]).norm())
        .collect();
}

/// A graph over some of the polygons (the *kept* ones), to be completed by the rest.
#[derive(Debug, Clone)]
struct BaseGraph {
    start: Point,
    goal: Point,
    /// Whether `edges` hold the start's (the goal's) edges for `start` (`goal`).
    has_start: bool,
    has_goal: bool,
    kept: Vec<Polygon>,
    /// Edges among start, the kept polygons' vertices and goal, numbered in that order.
    edges: Vec<[u32; 2]>,
    candidates: usize,
    forbidden: usize,
}

/// Reuse between visibility builds while something moves — the start, the goal or
/// obstacles, as when a user drags one. The first build after a change of what moves
/// builds the graph of everything else (the *base*); later builds keep the base's edges
/// that the moving obstacles do not cut and add the moving items' own edges, found by
/// the same per-node pass as a full build. An obstacle that merges into the moving one
/// (a drag pushed it into a neighbour) is covered by it, so the base still holds. The
/// result equals a full build's exactly (a property test checks it); `candidates` and
/// `forbidden` count the work this build did. Only the exact test on convex obstacles is
/// cached; anything else builds in full.
#[derive(Debug, Clone, Default)]
pub struct VisibilityCache {
    last: Option<(Point, Point, Vec<Polygon>, VisibilityGraph)>,
    base: Option<BaseGraph>,
    /// How the last build was made (for tests and benchmarks).
    pub last_build: CachedBuild,
}

/// How [`build_visibility_cached`] made its graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CachedBuild {
    #[default]
    Full,
    /// Same inputs as the last build.
    Unchanged,
    /// A new base without what just moved, then the moving items' edges.
    NewBase,
    /// The kept base plus the moving items' edges.
    Reused,
}

/// [`build_visibility`] with reuse across calls (see [`VisibilityCache`]).
pub fn build_visibility_cached(
    start: Point,
    goal: Point,
    inflated: &[Polygon],
    convex: bool,
    method: VisibilityMethod,
    cache: &mut VisibilityCache,
) -> VisibilityGraph {
    let cacheable = convex && method == VisibilityMethod::Exact;
    let last = match cache.last.take() {
        Some(l) if cacheable => l,
        _ => {
            let g = build_visibility(start, goal, inflated, convex, method);
            cache.base = None;
            cache.last_build = CachedBuild::Full;
            cache.last = cacheable.then(|| (start, goal, inflated.to_vec(), g.clone()));
            return g;
        }
    };
    let (ls, lg, lp, lgraph) = &last;
    let start_moved = *ls != start;
    let goal_moved = *lg != goal;
    let since_last = match_polygons(lp, inflated);
    if !start_moved && !goal_moved && since_last.moving.is_empty() && since_last.vanished.is_empty()
    {
        cache.last_build = CachedBuild::Unchanged;
        let g = lgraph.clone();
        cache.last = Some(last);
        return g;
    }
    // What changed since the last build, in nodes. Reusing the base rebuilds what moved
    // since the base was made; a new base costs a full build. Rebuilding up to 1/16 of
    // the nodes more than just changed stays far cheaper (a merged neighbour coming back,
    // obstacles dragged one after another), so the base goes only past that.
    let changed_nodes =
        since_last.moving_nodes(inflated) + start_moved as usize + goal_moved as usize;
    let slack = lgraph.nodes.len() / 16;
    let reused = cache.base.as_ref().and_then(|base| {
        let g = compose(base, start, goal, inflated)?;
        (g.1 <= changed_nodes + slack).then_some(g.0)
    });
    let g = match reused {
        Some(g) => {
            cache.last_build = CachedBuild::Reused;
            g
        }
        None => {
            let base = if since_last.moving.is_empty() {
                // Only points moved (or obstacles vanished into nothing): the last graph less
                // the moved points' edges, which the points' own passes then rebuild.
                let k = lgraph.nodes.len() as u32;
                BaseGraph {
                    start: *ls,
                    goal: *lg,
                    has_start: !start_moved,
                    has_goal: !goal_moved,
                    kept: lp.clone(),
                    edges: lgraph
                        .edges
                        .iter()
                        .copied()
                        .filter(|e| {
                            e.iter()
                                .all(|&n| !(start_moved && n == 0 || goal_moved && n == k - 1))
                        })
                        .collect(),
                    candidates: 0,
                    forbidden: 0,
                }
            } else {
                let kept: Vec<Polygon> = inflated
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| !since_last.moving.contains(i))
                    .map(|(_, p)| p.clone())
                    .collect();
                let b = build_visibility(start, goal, &kept, true, VisibilityMethod::Exact);
                BaseGraph {
                    start,
                    goal,
                    has_start: true,
                    has_goal: true,
                    kept,
                    edges: b.edges,
                    candidates: b.candidates,
                    forbidden: b.forbidden,
                }
            };
            let g = compose(&base, start, goal, inflated);
            cache.base = Some(base);
            cache.last_build = CachedBuild::NewBase;
            match g {
                Some((g, _)) => g,
                None => {
                    // Cannot happen (the base is made for these inputs); stay correct anyway.
                    debug_assert!(false, "a fresh base must compose");
                    cache.base = None;
                    cache.last_build = CachedBuild::Full;
                    build_visibility(start, goal, inflated, true, VisibilityMethod::Exact)
                }
            }
        }
    };
    cache.last = Some((start, goal, inflated.to_vec(), g.clone()));
    g
}

/// How the current polygons relate to a reference list: `matched[i]` is the reference
/// index current polygon i equals (in order), `moving` the current polygons that equal
/// none, `vanished` the reference polygons that no current one equals.
struct Matching {
    matched: Vec<Option<usize>>,
    moving: Vec<usize>,
    vanished: Vec<usize>,
}

impl Matching {
    fn moving_nodes(&self, current: &[Polygon]) -> usize {
        self.moving.iter().map(|&i| current[i].len()).sum()
    }
}

fn match_polygons(reference: &[Polygon], current: &[Polygon]) -> Matching {
    let mut m = Matching {
        matched: vec![None; current.len()],
        moving: Vec::new(),
        vanished: Vec::new(),
    };
    let mut j = 0;
    for (i, p) in current.iter().enumerate() {
        // Order is kept between builds; a reference polygon may have vanished (merged).
        match reference[j.min(reference.len())..]
            .iter()
            .position(|q| q == p)
        {
            Some(off) => {
                m.vanished.extend(j..j + off);
                m.matched[i] = Some(j + off);
                j += off + 1;
            }
            None => m.moving.push(i),
        }
    }
    m.vanished.extend(j..reference.len());
    m
}

/// The base's edges that still hold, plus the moving items' own edges; `None` when the
/// base does not fit (a kept polygon vanished without a moving one covering it). Also
/// returns how many nodes had to be rebuilt.
fn compose(
    base: &BaseGraph,
    start: Point,
    goal: Point,
    inflated: &[Polygon],
) -> Option<(VisibilityGraph, usize)> {
    let m = match_polygons(&base.kept, inflated);
    // A vanished kept polygon's blocking is only still right if a moving polygon covers it.
    for &j in &m.vanished {
        let covered_by = |i: &usize| {
            let q = &inflated[*i];
            base.kept[j].iter().all(|&p| {
                let n = q.len();
                let s = crate::geom::signed_area2(q);
                (0..n).all(|t| {
                    let o = orient(q[t], q[(t + 1) % n], p);
                    o == Orientation::Collinear || (o == Orientation::CounterClockwise) == (s > 0.0)
                })
            })
        };
        if !m.moving.iter().any(covered_by) {
            return None;
        }
    }
    let start_moving = !base.has_start || base.start != start;
    let goal_moving = !base.has_goal || base.goal != goal;
    let mut index = ObstacleIndex::new(inflated, true);
    let mut g = edgeless_graph(start, goal, inflated, &index);
    let k = g.nodes.len();
    g.candidates = base.candidates;
    g.forbidden = base.forbidden;
    // Base numbering → this layout.
    let mut map: Vec<u32> = vec![u32::MAX; 2 + base.kept.iter().map(Vec::len).sum::<usize>()];
    let base_goal = map.len() - 1;
    if !start_moving {
        map[0] = 0;
    }
    if !goal_moving {
        map[base_goal] = (k - 1) as u32;
    }
    let mut base_first = Vec::with_capacity(base.kept.len());
    let mut acc = 1usize;
    for p in &base.kept {
        base_first.push(acc);
        acc += p.len();
    }
    let mut cur = 1usize;
    for (i, p) in inflated.iter().enumerate() {
        if let Some(j) = m.matched[i] {
            for t in 0..p.len() {
                map[base_first[j] + t] = (cur + t) as u32;
            }
        }
        cur += p.len();
    }
    let cuts: Vec<(usize, Bbox)> = m
        .moving
        .iter()
        .map(|&x| (x, Bbox::of(&index.polygons[x])))
        .collect();
    g.edges.reserve(base.edges.len() + 64);
    for e in &base.edges {
        let [a, b] = e.map(|n| map[n as usize]);
        if a == u32::MAX || b == u32::MAX || g.blocked[a as usize] || g.blocked[b as usize] {
            continue;
        }
        let (pa, pb) = (g.nodes[a as usize], g.nodes[b as usize]);
        let sb = Bbox::of(&[pa, pb]);
        let cut = cuts.iter().any(|(x, bx)| {
            let (c, r) = index.circles[*x];
            sb.overlaps(bx)
                && crate::geom::dist_point_segment(c, pa, pb) <= r
                && segment_enters_convex(pa, pb, &index.polygons[*x])
        });
        if cut {
            g.forbidden += 1;
        } else {
            g.edges.push([a.min(b), a.max(b)]);
        }
    }
    let mut s = NodeScratch::new(inflated);
    let mut rebuilt = 0;
    for &x in &m.moving {
        let first = s.first_node[x];
        for u in first..first + inflated[x].len() {
            edges_from_node(&mut g, &mut index, inflated, u, Targets::All, &mut s);
            rebuilt += 1;
        }
    }
    for (moving, u) in [(start_moving, 0), (goal_moving, k - 1)] {
        if moving {
            edges_from_node(&mut g, &mut index, inflated, u, Targets::All, &mut s);
            rebuilt += 1;
        }
    }
    sort_edges(&mut g);
    Some((g, rebuilt))
}

fn push_edge(g: &mut VisibilityGraph, a: usize, b: usize) {
    let (a, b) = if a < b { (a, b) } else { (b, a) };
    g.edges.push([a as u32, b as u32]);
    g.lengths.push((g.nodes[b] - g.nodes[a]).norm());
}

/// Whether the line u → w supports u's own polygon at u (both neighbours on one closed side).
#[inline]
fn tangent_at(u: Point, w: Point, prev: Point, next: Point) -> bool {
    let a = orient(u, w, prev);
    let b = orient(u, w, next);
    !matches!(
        (a, b),
        (Orientation::CounterClockwise, Orientation::Clockwise)
            | (Orientation::Clockwise, Orientation::CounterClockwise)
    )
}

fn neighbours_of(inflated: &[Polygon], pv: (u32, u32)) -> (Point, Point) {
    let poly = &inflated[pv.0 as usize];
    let n = poly.len();
    let i = pv.1 as usize;
    (poly[(i + n - 1) % n], poly[(i + 1) % n])
}

/// The side of each edge q_j q_{j+1} that `p` is on: 1 left, −1 right, 0 on its line.
fn edge_signs(p: Point, q: &[Point], signs: &mut Vec<i8>) {
    let m = q.len();
    signs.clear();
    signs.extend((0..m).map(|j| match orient(p, q[j], q[(j + 1) % m]) {
        Orientation::CounterClockwise => 1,
        Orientation::Clockwise => -1,
        Orientation::Collinear => 0,
    }));
}

/// Which other nodes a node's pass looks at.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Targets {
    /// Polygons after the node's own, and the goal (a full build takes each pair once).
    Later,
    /// Every other polygon, the start and the goal (a node whose edges are rebuilt alone).
    All,
}

/// Scratch buffers for [`edges_from_node`], reused across nodes.
#[derive(Default)]
struct NodeScratch {
    first_node: Vec<usize>,
    signs: Vec<i8>,
    cands: Vec<(usize, usize)>,
    occluders: Vec<(f64, f64)>,
    near: Vec<usize>,
}

impl NodeScratch {
    fn new(inflated: &[Polygon]) -> NodeScratch {
        let mut first_node = Vec::with_capacity(inflated.len() + 1);
        let mut acc = 1usize;
        for p in inflated {
            first_node.push(acc);
            acc += p.len();
        }
        first_node.push(acc);
        NodeScratch {
            first_node,
            ..Default::default()
        }
    }
}

/// Work units (cells visited, polygons and vertices looked at) the grid build may spend
/// per n² ⌈log₂ n⌉ before it hands over to the rotational sweep. The benchmarks' scenes
/// use 0.07 (1,000 vertices) and 0.03 (5,000) of n² ⌈log₂ n⌉, so the fallback is for
/// inputs that defeat the grid (long slivers crowding every cell), where it bounds the
/// whole build by O(n² log n).
pub const GRID_WORK_PER_N2_LOG_N: f64 = 0.5;

/// The exact convex build: the grid build while its work stays within
/// `budget_factor` · (n² ⌈log₂ n⌉ + 2¹⁶), else the rotational sweep, so O(n² log n) on
/// every input.
fn build_exact_convex(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Polygon],
    budget_factor: f64,
) {
    let goal = g.nodes.len() - 1;
    let budget = WorkBudget::new(g.nodes.len(), budget_factor);
    let mut s = NodeScratch::new(inflated);
    index.work = 0;
    for u in 0..goal {
        edges_from_node(g, index, inflated, u, Targets::Later, &mut s);
        g.grid_work = budget.fraction(index.work);
        if index.work > budget.limit {
            clear_for_sweep(g);
            build_exact_sweep(g, index, inflated);
            return;
        }
    }
}

/// The grid builds' work budget for k nodes: `factor` · (k² ⌈log₂ k⌉ + 2¹⁶) units.
struct WorkBudget {
    /// k² ⌈log₂ k⌉.
    scale: f64,
    limit: u64,
}

impl WorkBudget {
    fn new(k: usize, factor: f64) -> WorkBudget {
        let n = k as f64;
        let scale = n * n * n.log2().ceil().max(1.0);
        // Plus a constant, so small maps (where either build is instant) keep the grid build.
        WorkBudget {
            scale,
            limit: (factor * (scale + 65536.0)) as u64,
        }
    }

    fn fraction(&self, work: u64) -> f64 {
        work as f64 / self.scale
    }
}

/// Drop what a grid build found so far: the sweep builds the whole graph again.
fn clear_for_sweep(g: &mut VisibilityGraph) {
    g.edges.clear();
    g.lengths.clear();
    g.candidates = 0;
    g.forbidden = 0;
    g.swept = true;
}

/// The exact convex test's pass from node `u`: its tangent candidates among `targets`,
/// each tested, the visible ones pushed as edges.
fn edges_from_node(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Polygon],
    u: usize,
    targets: Targets,
    s: &mut NodeScratch,
) {
    let k = g.nodes.len();
    let goal = k - 1;
    if g.blocked[u] {
        return;
    }
    let NodeScratch {
        first_node,
        signs,
        cands,
        occluders,
        near,
    } = s;
    let pu = g.nodes[u];
    let own = g.node_polygon[u];
    let own_poly = own.map_or(usize::MAX, |o| o.0 as usize);
    let nb = own.map(|pv| neighbours_of(inflated, pv));
    cands.clear();
    let first_poly = match own {
        Some((pi, vi)) => {
            // The polygon's own edges (edge lines support a convex polygon).
            let n = inflated[pi as usize].len();
            let f = first_node[pi as usize];
            for nv in [f + (vi as usize + 1) % n, f + (vi as usize + n - 1) % n] {
                if (nv > u || targets == Targets::All) && !cands.contains(&(nv, usize::MAX)) {
                    cands.push((nv, usize::MAX));
                }
            }
            match targets {
                Targets::Later => pi as usize + 1,
                Targets::All => 0,
            }
        }
        None => 0,
    };
    // u's tangent double cone: directions d with prev and next on one side of d.
    let cone = nb.map(|(prev, next)| (prev - pu, next - pu));
    // Occluders: polygons wholly within r0 of u. A ray strictly inside one's angular
    // interval enters it before reaching anything farther than r0, so such far
    // candidates are forbidden without a walk (float angles with a guard; a ray near
    // an interval's end is left to the exact test).
    let r0 = 4.0
        * ((index.nx as f64 * index.ny as f64 * index.cell * index.cell)
            / inflated.len().max(1) as f64)
            .sqrt();
    occluders.clear();
    near.clear();
    index.polygons_within(pu, r0, near);
    for &qi in near.iter() {
        if qi == own_poly {
            continue;
        }
        let (c, r) = index.circles[qi];
        let dc = c - pu;
        let d = dc.norm();
        if d <= r || d + r >= r0 {
            continue;
        }
        // The inscribed disk's angular interval: rays inside it hit the interior.
        let rin = index.inner_radius[qi];
        if rin <= 0.0 {
            continue;
        }
        let th = dc.y.atan2(dc.x);
        let half = (rin / d).asin();
        push_interval(occluders, th - half, th + half);
    }
    merge_intervals(occluders);
    index.work += (index.polygons.len() + near.len()) as u64;
    let mut scanned = 0usize;
    for (qi, q) in index.polygons.iter().enumerate().skip(first_poly) {
        if qi == own_poly {
            continue;
        }
        let m = q.len();
        let rev = index.reversed[qi];
        // Rays in u's cone never meet a polygon whose circle lies outside it.
        if index.outside_cone(qi, pu, cone) {
            continue;
        }
        if !occluders.is_empty() {
            // A far polygon wholly hidden behind the occluders has no visible tangent.
            let (c, r) = index.circles[qi];
            let dc = c - pu;
            let d = dc.norm();
            if d - r >= r0 {
                let th = dc.y.atan2(dc.x);
                let half = (r / d).asin();
                if covered(occluders, th - half, th + half) {
                    continue;
                }
            }
        }
        scanned += m;
        edge_signs(pu, q, signs);
        for j in 0..m {
            let before = signs[(j + m - 1) % m];
            if before * signs[j] <= 0 {
                cands.push((first_node[qi] + if rev { m - 1 - j } else { j }, qi));
            }
        }
    }
    index.work += scanned as u64;
    if u != goal {
        cands.push((goal, usize::MAX));
    }
    if targets == Targets::All && u != 0 {
        cands.push((0, usize::MAX));
    }
    for &(v, _) in cands.iter() {
        if g.blocked[v] {
            continue;
        }
        let pv = g.nodes[v];
        if let Some((prev, next)) = nb {
            if !tangent_at(pu, pv, prev, next) {
                continue;
            }
        }
        let skip_u = own.map_or(u32::MAX, |o| o.0);
        let skip_v = g.node_polygon[v].map_or(u32::MAX, |o| o.0);
        g.candidates += 1;
        if !occluders.is_empty() {
            let w = pv - pu;
            if w.norm() >= r0 {
                let th = w.y.atan2(w.x);
                if covered(occluders, th, th) {
                    g.forbidden += 1;
                    continue;
                }
            }
        }
        if pu == pv || !index.segment_blocked(pu, pv, [skip_u, skip_v]) {
            push_edge(g, u, v);
        } else {
            g.forbidden += 1;
        }
    }
}

// ---- the rotational sweep (Lee): the exact convex build in O(n² log n) -----------------

/// How a polygon looks from the sweep's centre u: its vertex at the least angle (`lo`)
/// and at the greatest (`hi`, counter-clockwise), the near chain running from `hi` to `lo`.
#[derive(Debug, Clone, Copy, Default)]
struct SeenFrom {
    lo: u32,
    hi: u32,
}

/// A sweep event: at the angle of `p`, a polygon ends (0), a candidate is asked (1) or a
/// polygon starts (2); ties are taken in that order.
#[derive(Debug, Clone, Copy)]
struct SweepEvent {
    p: Point,
    kind: u8,
    poly: u32,
    node: u32,
}

/// A treap of the polygons the sweep ray crosses, nearest first. Its order is set by
/// comparisons at the ray of each insertion or removal; disjoint convex polygons keep
/// their order along every ray that meets both, so it stays right as the ray turns.
#[derive(Debug, Default)]
struct RayTreap {
    poly: Vec<u32>,
    left: Vec<u32>,
    right: Vec<u32>,
    prio: Vec<u32>,
    root: u32,
    seed: u32,
}

const NIL: u32 = u32::MAX;

impl RayTreap {
    fn clear(&mut self) {
        self.poly.clear();
        self.left.clear();
        self.right.clear();
        self.prio.clear();
        self.root = NIL;
        if self.seed == 0 {
            self.seed = 0x9E37_79B9;
        }
    }

    /// `before(y)`: whether the key goes before the polygon y.
    fn split(&mut self, t: u32, before: &mut impl FnMut(u32) -> bool) -> (u32, u32) {
        if t == NIL {
            return (NIL, NIL);
        }
        let i = t as usize;
        if before(self.poly[i]) {
            let (l, r) = self.split(self.left[i], before);
            self.left[i] = r;
            (l, t)
        } else {
            let (l, r) = self.split(self.right[i], before);
            self.right[i] = l;
            (t, r)
        }
    }

    fn merge(&mut self, a: u32, b: u32) -> u32 {
        if a == NIL {
            return b;
        }
        if b == NIL {
            return a;
        }
        if self.prio[a as usize] > self.prio[b as usize] {
            let r = self.merge(self.right[a as usize], b);
            self.right[a as usize] = r;
            a
        } else {
            let l = self.merge(a, self.left[b as usize]);
            self.left[b as usize] = l;
            b
        }
    }

    fn insert(&mut self, poly: u32, mut before: impl FnMut(u32) -> bool) {
        // xorshift32 priorities: expected O(log n) depth whatever the insertion order.
        self.seed ^= self.seed << 13;
        self.seed ^= self.seed >> 17;
        self.seed ^= self.seed << 5;
        let node = self.poly.len() as u32;
        self.poly.push(poly);
        self.left.push(NIL);
        self.right.push(NIL);
        self.prio.push(self.seed);
        let (l, r) = self.split(self.root, &mut before);
        let m = self.merge(l, node);
        self.root = self.merge(m, r);
    }

    fn remove(&mut self, poly: u32, mut before: impl FnMut(u32) -> bool) {
        self.root = self.remove_from(self.root, poly, &mut before);
    }

    fn remove_from(&mut self, t: u32, poly: u32, before: &mut impl FnMut(u32) -> bool) -> u32 {
        if t == NIL {
            debug_assert!(false, "removing a polygon the sweep does not hold");
            return NIL;
        }
        let i = t as usize;
        if self.poly[i] == poly {
            return self.merge(self.left[i], self.right[i]);
        }
        if before(self.poly[i]) {
            let l = self.remove_from(self.left[i], poly, before);
            self.left[i] = l;
        } else {
            let r = self.remove_from(self.right[i], poly, before);
            self.right[i] = r;
        }
        t
    }

    fn first(&self) -> Option<u32> {
        let mut t = self.root;
        if t == NIL {
            return None;
        }
        while self.left[t as usize] != NIL {
            t = self.left[t as usize];
        }
        Some(self.poly[t as usize])
    }
}

/// Angle order around u, exact: the half-plane (from +x counter-clockwise in maths axes),
/// then orientation.
fn angle_order(u: Point, a: Point, b: Point) -> std::cmp::Ordering {
    let half = |p: Point| u8::from(!(p.y > u.y || (p.y == u.y && p.x > u.x)));
    half(a).cmp(&half(b)).then_with(|| match orient(u, a, b) {
        Orientation::CounterClockwise => std::cmp::Ordering::Less,
        Orientation::Clockwise => std::cmp::Ordering::Greater,
        Orientation::Collinear => std::cmp::Ordering::Equal,
    })
}

/// For p, q on one ray from u: whether p is nearer (exact: one coordinate moves along it).
fn nearer_on_ray(u: Point, p: Point, q: Point) -> bool {
    if p.x != u.x {
        if p.x > u.x {
            p.x < q.x
        } else {
            p.x > q.x
        }
    } else if p.y > u.y {
        p.y < q.y
    } else {
        p.y > q.y
    }
}

/// The near-chain edge of polygon `q` (seen from u as `sf`) that the ray u → e crosses,
/// e's direction strictly inside the polygon's angular interval (binary search).
fn crossed_edge(u: Point, e: Point, q: &[Point], sf: SeenFrom) -> (Point, Point) {
    let m = q.len();
    let len = (sf.lo as usize + m - sf.hi as usize) % m;
    let at = |t: usize| q[(sf.hi as usize + t) % m];
    // Largest t with chain vertex t strictly counter-clockwise of the ray.
    let (mut lo, mut hi) = (0usize, len);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if orient(u, e, at(mid)) == Orientation::CounterClockwise {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (at(lo), at(lo + 1))
}

/// Whether point e (on no polygon's interior) lies before polygon q along the ray u → e,
/// where the ray meets q (crossing it, or touching it at an end of its interval).
fn before_polygon(u: Point, e: Point, q: &[Point], sf: SeenFrom) -> bool {
    let (lo, hi) = (q[sf.lo as usize], q[sf.hi as usize]);
    if orient(u, lo, e) == Orientation::Collinear {
        return nearer_on_ray(u, e, lo);
    }
    if orient(u, e, hi) == Orientation::Collinear {
        return nearer_on_ray(u, e, hi);
    }
    let (a, b) = crossed_edge(u, e, q, sf);
    // The near chain has u on its clockwise side; on the edge line counts as before.
    orient(a, b, e) != Orientation::CounterClockwise
}

/// Scratch for [`edges_from_node_sweep`].
#[derive(Default)]
struct SweepScratch {
    first_node: Vec<usize>,
    seen: Vec<SeenFrom>,
    in_tree: Vec<bool>,
    signs: Vec<i8>,
    events: Vec<SweepEvent>,
    touching: Vec<usize>,
    tree: RayTreap,
}

/// The exact convex build by a rotational sweep around every node: O(n log n) per node
/// (the tangent scan is linear; events sort in O(P log P) for P polygons, and each treap
/// step compares in O(log m)), so O(n² log n) in all, whatever the scene. Same graph as
/// [`build_exact_convex`]; the grid build is faster on typical maps, and falls back to
/// this one when its work passes the bound (see [`build_visibility`]).
fn build_exact_sweep(g: &mut VisibilityGraph, index: &ObstacleIndex, inflated: &[Polygon]) {
    let goal = g.nodes.len() - 1;
    let mut s = SweepScratch {
        first_node: NodeScratch::new(inflated).first_node,
        seen: vec![SeenFrom::default(); inflated.len()],
        in_tree: vec![false; inflated.len()],
        ..Default::default()
    };
    for u in 0..goal {
        edges_from_node_sweep(g, index, inflated, u, &mut s);
    }
}

/// The sweep's pass from node u: edges to later polygons' vertices and the goal.
fn edges_from_node_sweep(
    g: &mut VisibilityGraph,
    index: &ObstacleIndex,
    inflated: &[Polygon],
    u: usize,
    s: &mut SweepScratch,
) {
    let goal = g.nodes.len() - 1;
    if g.blocked[u] {
        return;
    }
    let SweepScratch {
        first_node,
        seen,
        in_tree,
        signs,
        events,
        touching,
        tree,
    } = s;
    let pu = g.nodes[u];
    let own = g.node_polygon[u];
    let own_poly = own.map_or(usize::MAX, |o| o.0 as usize);
    let nb = own.map(|pv| neighbours_of(inflated, pv));
    let first_poly = own.map_or(0, |o| o.0 as usize + 1);
    if let Some((pi, vi)) = own {
        let n = inflated[pi as usize].len();
        let f = first_node[pi as usize];
        let (a, b) = (f + (vi as usize + 1) % n, f + (vi as usize + n - 1) % n);
        for nv in [a, b] {
            if nv > u && (nv != b || a != b) {
                g.candidates += 1;
                push_edge(g, u, nv);
            }
        }
    }
    let cone = nb.map(|(prev, next)| (prev - pu, next - pu));
    events.clear();
    touching.clear();
    for (qi, q) in index.polygons.iter().enumerate() {
        if qi == own_poly {
            continue;
        }
        // Rays in u's cone never meet a polygon whose circle lies outside it.
        if index.outside_cone(qi, pu, cone) {
            continue;
        }
        let m = q.len();
        edge_signs(pu, q, signs);
        let hi = (0..m).find(|&j| signs[(j + m - 1) % m] >= 0 && signs[j] < 0);
        let lo = (0..m).find(|&j| signs[(j + m - 1) % m] < 0 && signs[j] >= 0);
        match (lo, hi) {
            (Some(lo), Some(hi)) => {
                seen[qi] = SeenFrom {
                    lo: lo as u32,
                    hi: hi as u32,
                };
                events.push(SweepEvent {
                    p: q[lo],
                    kind: 2,
                    poly: qi as u32,
                    node: 0,
                });
                events.push(SweepEvent {
                    p: q[hi],
                    kind: 0,
                    poly: qi as u32,
                    node: 0,
                });
            }
            // No near chain: u is on the boundary (a start or goal on an obstacle), and
            // segments from u are tested against this polygon directly.
            _ => touching.push(qi),
        }
        if qi < first_poly {
            continue;
        }
        let rev = index.reversed[qi];
        for j in 0..m {
            if signs[(j + m - 1) % m] * signs[j] > 0 {
                continue;
            }
            let v = first_node[qi] + if rev { m - 1 - j } else { j };
            if g.blocked[v] || nb.is_some_and(|(p, n)| !tangent_at(pu, q[j], p, n)) {
                continue;
            }
            if q[j] == pu {
                // A start or goal on this vertex: no direction to sort by, nothing between.
                g.candidates += 1;
                push_edge(g, u, v);
                continue;
            }
            events.push(SweepEvent {
                p: q[j],
                kind: 1,
                poly: qi as u32,
                node: v as u32,
            });
        }
    }
    if !g.blocked[goal] && u != goal {
        let pv = g.nodes[goal];
        if pv == pu {
            g.candidates += 1;
            push_edge(g, u, goal);
        } else if nb.is_none() || nb.is_some_and(|(p, n)| tangent_at(pu, pv, p, n)) {
            events.push(SweepEvent {
                p: pv,
                kind: 1,
                poly: u32::MAX,
                node: goal as u32,
            });
        }
    }
    events.sort_unstable_by(|a, b| angle_order(pu, a.p, b.p).then(a.kind.cmp(&b.kind)));
    tree.clear();
    for &qi in events.iter().filter(|e| e.kind != 1).map(|e| &e.poly) {
        in_tree[qi as usize] = false;
    }
    let polys = &index.polygons;
    // Two laps: the first only sets up the polygons that cross the starting ray.
    for lap in 0..2 {
        for e in events.iter() {
            match e.kind {
                0 if in_tree[e.poly as usize] => {
                    tree.remove(e.poly, |y| {
                        before_polygon(pu, e.p, &polys[y as usize], seen[y as usize])
                    });
                    in_tree[e.poly as usize] = false;
                }
                2 => {
                    debug_assert!(!in_tree[e.poly as usize]);
                    tree.insert(e.poly, |y| {
                        before_polygon(pu, e.p, &polys[y as usize], seen[y as usize])
                    });
                    in_tree[e.poly as usize] = true;
                }
                1 if lap == 1 => {
                    let v = e.node as usize;
                    g.candidates += 1;
                    let pv = e.p;
                    let hidden = tree.first().is_some_and(|y| {
                        let (a, b) = crossed_edge(pu, pv, &polys[y as usize], seen[y as usize]);
                        orient(a, b, pv) == Orientation::CounterClockwise
                    }) || touching
                        .iter()
                        .any(|&t| segment_enters_convex(pu, pv, &polys[t]));
                    if hidden {
                        g.forbidden += 1;
                    } else {
                        push_edge(g, u, v);
                    }
                }
                _ => {}
            }
        }
    }
}

/// The exact build for concave obstacles: every pair tangent at both ends, each tested
/// on the grid. Past the same work budget as the convex build it hands over to a
/// rotational sweep over the obstacles' edges (Lee's algorithm), O(n² log n), when the
/// obstacles are simple polygons (a band with a room bridge is not: it stays on the grid).
fn build_exact_general(
    g: &mut VisibilityGraph,
    index: &mut ObstacleIndex,
    inflated: &[Polygon],
    budget_factor: f64,
) {
    let k = g.nodes.len();
    let budget = WorkBudget::new(k, budget_factor);
    // Whether the sweep can take over (asked once, the first time the budget runs out).
    let mut sweepable: Option<bool> = None;
    index.work = 0;
    for u in 0..k {
        if g.blocked[u] {
            continue;
        }
        let pu = g.nodes[u];
        let nbu = g.node_polygon[u].map(|pv| neighbours_of(inflated, pv));
        index.work += (k - u) as u64;
        for v in u + 1..k {
            if g.blocked[v] {
                continue;
            }
            let pv = g.nodes[v];
            if let Some((a, b)) = nbu {
                if !tangent_at(pu, pv, a, b) {
                    continue;
                }
            }
            if let Some(pvv) = g.node_polygon[v] {
                let (a, b) = neighbours_of(inflated, pvv);
                if !tangent_at(pv, pu, a, b) {
                    continue;
                }
            }
            g.candidates += 1;
            if pu == pv || !index.segment_blocked(pu, pv, [u32::MAX, u32::MAX]) {
                push_edge(g, u, v);
            } else {
                g.forbidden += 1;
            }
        }
        g.grid_work = budget.fraction(index.work);
        if index.work > budget.limit
            && *sweepable.get_or_insert_with(|| {
                index
                    .polygons
                    .iter()
                    .all(|p| crate::stages::obstacles::is_simple(p))
            })
        {
            clear_for_sweep(g);
            build_general_sweep(g, index, inflated);
            return;
        }
    }
}

fn flip(o: Orientation) -> Orientation {
    match o {
        Orientation::CounterClockwise => Orientation::Clockwise,
        Orientation::Clockwise => Orientation::CounterClockwise,
        Orientation::Collinear => Orientation::Collinear,
    }
}

/// The concave build's sweep: around each node u, the obstacle edges the ray crosses
/// strictly, nearest first, in a treap (simple, pairwise disjoint polygons: edges meet
/// only at shared vertices, so their order along rays never changes); the vertices on
/// the ray itself are taken nearest first, each closing the ray beyond it if the ray
/// passes into an interior there.
fn build_general_sweep(g: &mut VisibilityGraph, index: &mut ObstacleIndex, inflated: &[Polygon]) {
    let k = g.nodes.len();
    let goal = k - 1;
    // Copies, so the index stays free for the few segment tests done one by one.
    let polys: Vec<Polygon> = index.polygons.clone();
    let reversed: Vec<bool> = index.reversed.clone();
    let polys = &polys;
    let first_node = NodeScratch::new(inflated).first_node;
    // Edges as (polygon, j): q_j → q_{j+1} of the counter-clockwise copy.
    let mut edges: Vec<(u32, u32)> = Vec::new();
    for (qi, q) in polys.iter().enumerate() {
        edges.extend((0..q.len() as u32).map(|j| (qi as u32, j)));
    }
    let ends = |e: u32| {
        let (qi, j) = edges[e as usize];
        let q = &polys[qi as usize];
        (q[j as usize], q[(j as usize + 1) % q.len()])
    };
    // Node of vertex j of the counter-clockwise copy of polygon qi.
    let node_of = |qi: usize, j: usize| {
        let m = polys[qi].len();
        first_node[qi] + if reversed[qi] { m - 1 - j } else { j }
    };
    let ccw_index = |qi: usize, vi: usize| {
        let m = polys[qi].len();
        if reversed[qi] {
            m - 1 - vi
        } else {
            vi
        }
    };
    let on_boundary = |p: Point| {
        polys.iter().any(|q| {
            let m = q.len();
            (0..m).any(|j| crate::geom::on_segment(p, q[j], q[(j + 1) % m]))
        })
    };
    let goal_on_boundary = on_boundary(g.nodes[goal]);
    let mut events: Vec<SweepEvent> = Vec::new();
    let mut tree = RayTreap::default();
    let mut in_tree = vec![false; edges.len()];
    // The edge e (from its start or end point p on the current ray) before edge f?
    let before_edge = |pu: Point, e: u32, p: Point, f: u32| -> bool {
        let (fa, fb) = ends(f);
        let (ea, eb) = ends(e);
        let other = if ea == p { eb } else { ea };
        if fa == p || fb == p {
            // A shared vertex: the edge whose far end lies on u's side of the other is nearer.
            let f_other = if fa == p { fb } else { fa };
            return orient(p, other, f_other) != orient(p, other, pu);
        }
        let (fs, fe) = if orient(pu, fa, fb) == Orientation::CounterClockwise {
            (fa, fb)
        } else {
            (fb, fa)
        };
        for t in [fs, fe] {
            if orient(pu, t, p) == Orientation::Collinear && angle_order(pu, t, p).is_eq() {
                return nearer_on_ray(pu, p, t);
            }
        }
        orient(fa, fb, p) != flip(orient(fa, fb, pu))
    };
    for u in 0..goal {
        if g.blocked[u] {
            continue;
        }
        let pu = g.nodes[u];
        let own = g.node_polygon[u];
        let nbu = own.map(|pv| neighbours_of(inflated, pv));
        // Pairs once (v > u), not blocked, tangent at both ends.
        let is_candidate: Vec<bool> = (0..k)
            .map(|v| {
                v > u
                    && !g.blocked[v]
                    && nbu.map_or(true, |(a, b)| tangent_at(pu, g.nodes[v], a, b))
                    && g.node_polygon[v].map_or(true, |pvv| {
                        let (a, b) = neighbours_of(inflated, pvv);
                        tangent_at(g.nodes[v], pu, a, b)
                    })
            })
            .collect();
        let candidate = |v: usize| is_candidate[v];
        if own.is_none() && on_boundary(pu) {
            // A start on an obstacle's boundary: its few segments are tested one by one.
            for v in u + 1..k {
                if candidate(v) {
                    g.candidates += 1;
                    if pu == g.nodes[v] || !index.segment_blocked(pu, g.nodes[v], [u32::MAX; 2]) {
                        push_edge(g, u, v);
                    } else {
                        g.forbidden += 1;
                    }
                }
            }
            continue;
        }
        events.clear();
        for e in 0..edges.len() {
            let (a, b) = ends(e as u32);
            let (s, t) = match orient(pu, a, b) {
                Orientation::Collinear => continue,
                Orientation::CounterClockwise => (a, b),
                Orientation::Clockwise => (b, a),
            };
            events.push(SweepEvent {
                p: s,
                kind: 2,
                poly: e as u32,
                node: 0,
            });
            events.push(SweepEvent {
                p: t,
                kind: 0,
                poly: e as u32,
                node: 0,
            });
        }
        for (qi, q) in polys.iter().enumerate() {
            for (j, &w) in q.iter().enumerate() {
                if w != pu {
                    events.push(SweepEvent {
                        p: w,
                        kind: 1,
                        poly: qi as u32,
                        node: j as u32,
                    });
                }
            }
        }
        if g.nodes[goal] != pu {
            events.push(SweepEvent {
                p: g.nodes[goal],
                kind: 1,
                poly: u32::MAX,
                node: 0,
            });
        } else if candidate(goal) {
            g.candidates += 1;
            push_edge(g, u, goal);
        }
        events.sort_unstable_by(|a, b| {
            angle_order(pu, a.p, b.p)
                .then(a.kind.cmp(&b.kind))
                .then_with(|| {
                    if a.kind != 1 || a.p == b.p {
                        std::cmp::Ordering::Equal
                    } else if nearer_on_ray(pu, a.p, b.p) {
                        std::cmp::Ordering::Less
                    } else {
                        std::cmp::Ordering::Greater
                    }
                })
        });
        tree.clear();
        in_tree.iter_mut().for_each(|x| *x = false);
        let own_wedge = own.map(|(pi, vi)| {
            let q = &polys[pi as usize];
            let m = q.len();
            let j = ccw_index(pi as usize, vi as usize);
            (q[(j + m - 1) % m], q[(j + 1) % m], pi as usize)
        });
        for lap in 0..2 {
            let mut ray_closed = false;
            let mut last_ray: Option<Point> = None;
            for ev in events.iter() {
                match ev.kind {
                    0 if in_tree[ev.poly as usize] => {
                        tree.remove(ev.poly, |f| before_edge(pu, ev.poly, ev.p, f));
                        in_tree[ev.poly as usize] = false;
                    }
                    2 => {
                        tree.insert(ev.poly, |f| before_edge(pu, ev.poly, ev.p, f));
                        in_tree[ev.poly as usize] = true;
                    }
                    1 if lap == 1 => {
                        if last_ray.map_or(true, |r| !angle_order(pu, r, ev.p).is_eq()) {
                            ray_closed = false;
                        }
                        last_ray = Some(ev.p);
                        let pv = ev.p;
                        let v = if ev.poly == u32::MAX {
                            goal
                        } else {
                            node_of(ev.poly as usize, ev.node as usize)
                        };
                        if candidate(v) {
                            g.candidates += 1;
                            let blocked = if v == goal && goal_on_boundary {
                                index.segment_blocked(pu, pv, [u32::MAX; 2])
                            } else {
                                ray_closed
                                    || tree.first().is_some_and(|f| {
                                        let (fa, fb) = ends(f);
                                        orient(fa, fb, pv) == flip(orient(fa, fb, pu))
                                    })
                                    || own_wedge.is_some_and(|(prev, next, _)| {
                                        into_interior(
                                            orient(prev, pu, next),
                                            orient(pu, next, pv),
                                            orient(pu, pv, prev),
                                        )
                                    })
                                    || (ev.poly != u32::MAX && {
                                        let q = &polys[ev.poly as usize];
                                        let m = q.len();
                                        let j = ev.node as usize;
                                        let (prev, next) = (q[(j + m - 1) % m], q[(j + 1) % m]);
                                        into_interior(
                                            orient(prev, pv, next),
                                            orient(pv, next, pu),
                                            orient(pv, pu, prev),
                                        )
                                    })
                            };
                            if blocked {
                                g.forbidden += 1;
                            } else {
                                push_edge(g, u, v);
                            }
                        }
                        if ev.poly != u32::MAX && !ray_closed {
                            // Passing through this vertex: into an interior on either side?
                            let q = &polys[ev.poly as usize];
                            let m = q.len();
                            let j = ev.node as usize;
                            let (prev, next) = (q[(j + m - 1) % m], q[(j + 1) % m]);
                            let turn = orient(prev, pv, next);
                            let (a, b) = (orient(pv, next, pu), orient(pv, pu, prev));
                            ray_closed =
                                into_interior(turn, a, b) || into_interior(turn, flip(a), flip(b));
                        }
                    }
                    _ => {}
                }
            }
        }
    }
}

fn build_paper(g: &mut VisibilityGraph, index: &ObstacleIndex) {
    let k = g.nodes.len();
    for u in 0..k {
        if g.blocked[u] {
            continue;
        }
        for v in u + 1..k {
            if g.blocked[v] {
                continue;
            }
            g.candidates += 1;
            if index.paper_detection(g.nodes[u], g.nodes[v]).is_none() {
                push_edge(g, u, v);
            } else {
                g.forbidden += 1;
            }
        }
    }
}

/// The naive exact build for comparison: every pair against every edge of every
/// obstacle, O(n³). Benchmarks only; same edges as the full (unpruned) visibility graph.
pub fn build_visibility_naive(start: Point, goal: Point, inflated: &[Polygon]) -> VisibilityGraph {
    let (nodes, owner) = network_nodes(start, goal, inflated);
    let k = nodes.len();
    let mut g = VisibilityGraph {
        nodes,
        node_polygon: owner,
        blocked: vec![false; k],
        ..Default::default()
    };
    for u in 0..k {
        for v in u + 1..k {
            g.candidates += 1;
            let (a, b) = (g.nodes[u], g.nodes[v]);
            if inflated.iter().any(|p| segment_enters_polygon(a, b, p)) {
                g.forbidden += 1;
            } else {
                push_edge(&mut g, u, v);
            }
        }
    }
    g
}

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
                        if contact.map_or(true, |(bt, _)| t < bt) {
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
        if best.as_ref().map_or(true, |(bt, _)| t < *bt) {
            best = Some((t, r));
        }
    }
    best.map(|(_, r)| r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn square(x: f64, y: f64, s: f64) -> Polygon {
        vec![pt(x, y), pt(x + s, y), pt(x + s, y + s), pt(x, y + s)]
    }

    #[test]
    fn vertical_segment_blocked_exactly_but_not_by_the_paper() {
        let obs = vec![square(-1.0, 4.0, 2.0)];
        let mut idx = ObstacleIndex::new(&obs, true);
        assert!(idx.segment_blocked(pt(0.0, 0.0), pt(0.0, 10.0), [u32::MAX; 2]));
        assert!(idx.paper_detection(pt(0.0, 0.0), pt(0.0, 10.0)).is_none());
        // Along an edge is allowed.
        assert!(!idx.segment_blocked(pt(-1.0, 0.0), pt(-1.0, 10.0), [u32::MAX; 2]));
    }

    #[test]
    fn sliver_thinner_than_a_step() {
        // A wall 0.2 px thick between detection points x = 1 and x = 2.
        let obs = vec![vec![
            pt(1.4, -5.0),
            pt(1.6, -5.0),
            pt(1.6, 5.0),
            pt(1.4, 5.0),
        ]];
        let mut idx = ObstacleIndex::new(&obs, true);
        assert!(idx.segment_blocked(pt(0.0, 0.0), pt(3.0, 0.0), [u32::MAX; 2]));
        assert!(idx.paper_detection(pt(0.0, 0.0), pt(3.0, 0.0)).is_none());
        let why = explain_exact(pt(0.0, 0.0), pt(3.0, 0.0), &obs, true).unwrap();
        assert_eq!(why.edge, Some(3)); // enters through the left side x = 1.4
        assert!((why.point.x - 1.4).abs() < 1e-12);
    }

    #[test]
    fn exact_graph_matches_naive_on_a_small_scene() {
        let obs = vec![
            square(2.0, 2.0, 2.0),
            square(6.0, 0.0, 3.0),
            square(3.0, 6.0, 1.0),
        ];
        let g = build_visibility(
            pt(0.0, 0.0),
            pt(10.0, 8.0),
            &obs,
            true,
            VisibilityMethod::Exact,
        );
        let naive = build_visibility_naive(pt(0.0, 0.0), pt(10.0, 8.0), &obs);
        // Every pruned edge is visible in the full graph.
        for e in &g.edges {
            assert!(naive.edges.contains(e), "{e:?}");
        }
        let general = build_visibility(
            pt(0.0, 0.0),
            pt(10.0, 8.0),
            &obs,
            false,
            VisibilityMethod::Exact,
        );
        for e in &general.edges {
            assert!(naive.edges.contains(e), "{e:?}");
        }
    }
}
