//! Stage 8's obstacle index: the banded polygons (counter-clockwise copies) on a uniform
//! grid of cells, with boxes, bounding circles and inscribed disks for cheap rejections,
//! and the exact segment test every build asks ([`ObstacleIndex::segment_blocked`]).

use super::edges::{self, EdgeGrid};
use super::explain::detection_points;
use super::Holes;
use crate::geom::{
    on_boundary, orient, point_strictly_inside_nonzero, segment_enters_convex,
    segment_enters_polygon_among, segment_leaves_hole, winding_number, Bbox, EdgeSet, Orientation,
    Point, Ring, Vector,
};

/// The banded obstacles with a uniform grid for fast segment rejection.
#[derive(Debug, Clone)]
pub struct ObstacleIndex {
    /// The polygons, counter-clockwise (maths axes) copies of the input; holes'
    /// rings (from [`Self::first_hole`] on) clockwise: the wall on every edge's left.
    pub polygons: Vec<Ring>,
    /// Whether each copy reverses its input polygon (node numbers follow the input).
    pub reversed: Vec<bool>,
    /// The first hole's ring (the number of polygons); the grid holds only the rings
    /// before it, each exterior's holes listed in `holes_of`.
    pub first_hole: usize,
    /// Per exterior ring, its holes' rings.
    holes_of: Vec<Vec<u32>>,
    /// Which rings are holes, as given.
    pub holes: Holes,
    /// Polygons are convex and counter-clockwise (enables the fast exact test).
    pub convex: bool,
    boxes: Vec<Bbox>,
    /// A bounding circle per polygon (centre, radius) for cheap float rejections.
    pub(super) circles: Vec<(Point, f64)>,
    /// Radius of a disk around the circle's centre inside each convex polygon (0 if none).
    pub(super) inner_radius: Vec<f64>,
    pub(super) origin: Point,
    pub(super) cell: f64,
    pub(super) nx: usize,
    pub(super) ny: usize,
    pub(super) cell_start: Vec<u32>,
    pub(super) cell_items: Vec<u32>,
    pub(super) stamp: Vec<u32>,
    pub(super) epoch: u32,
    /// Work done by the grid build so far (cells visited, polygons scanned, vertices), for
    /// its O(n² log n) budget.
    pub(super) work: u64,
    /// The big concave polygons' edges by cell (empty for convex obstacles).
    pub(super) edge_grid: EdgeGrid,
    /// Scratch for the edges near one segment.
    near: Vec<u32>,
    /// Some polygon visits a point twice (an outline that crosses itself, kept whole):
    /// see `nearest_along_axes`.
    pub(super) bridged: bool,
}

impl ObstacleIndex {
    /// Index banded polygons of either orientation (convex when `convex`).
    pub fn new(input: &[Ring], convex: bool) -> ObstacleIndex {
        Self::with_holes(input, &Holes::default(), convex)
    }

    /// [`Self::new`] over rings some of which are `holes` (of either orientation).
    pub fn with_holes(input: &[Ring], holes: &Holes, convex: bool) -> ObstacleIndex {
        let first_hole = input.len() - holes.of.len();
        let reversed: Vec<bool> = (input.iter().enumerate())
            .map(|(i, p)| (crate::geom::signed_area2(p) < 0.0) != (i >= first_hole))
            .collect();
        let mut holes_of: Vec<Vec<u32>> = vec![Vec::new(); first_hole];
        for (j, &pi) in holes.of.iter().enumerate() {
            holes_of[pi as usize].push((first_hole + j) as u32);
        }
        let polygons: Vec<Ring> = input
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
            // About one cell per polygon: fewer cells for a pass's outward visit to test
            // (measured: 5–17% off a wasm plan against two per polygon).
            let target = input.len().clamp(1, 1 << 16) as f64;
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
            first_hole,
            holes_of,
            holes: holes.clone(),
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
            edge_grid: EdgeGrid::default(),
            near: Vec::new(),
            bridged: false,
        };
        if !convex {
            // A ring visiting a point twice (by bits), found by a sort: a hash set per
            // index (each obstacle edit makes one) hashed every vertex, slowly in the wasm.
            index.bridged = index.polygons.iter().any(|p| {
                let mut at: Vec<(u64, u64)> =
                    p.iter().map(|q| (q.x.to_bits(), q.y.to_bits())).collect();
                at.sort_unstable();
                at.windows(2).any(|w| w[0] == w[1])
            });
        }
        if !convex {
            index.edge_grid = EdgeGrid::new(&index.polygons, input, &index.reversed);
        }
        if nx > 0 {
            let mut counts = vec![0u32; nx * ny];
            for b in &index.boxes[..first_hole] {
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
            for (pi, b) in index.boxes[..first_hole].iter().enumerate() {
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

    pub(super) fn cell_of(&self, x: f64, y: f64) -> (usize, usize) {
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

    pub(super) fn next_epoch(&mut self) {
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
                // (Comparisons, not f64::max/min: those are calls in the wasm.)
                if p < 0.0 && r > t0 {
                    t0 = r;
                } else if p > 0.0 && r < t1 {
                    t1 = r;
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
                    self.work += if self.edge_grid.covers(pi) {
                        edges::BIG_POLYGON as u64
                    } else {
                        self.polygons[pi].len() as u64
                    };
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
        let mut near = std::mem::take(&mut self.near);
        let crossed = self
            .edge_grid
            .crossed_or_near(&self.polygons, (u, v), skip, &mut near);
        self.work += near.len() as u64;
        if crossed {
            self.near = near;
            return true;
        }
        let blocked = self.for_each_polygon_near(u, v, |me, pi| {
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
            } else if me.edge_grid.covers(pi) {
                let g = &me.edge_grid;
                segment_enters_polygon_among(
                    u,
                    v,
                    poly,
                    g.edge_set(&near, pi),
                    &|i| g.shared(pi, i),
                    &|p| g.strictly_inside(p, poly, pi),
                    g.ccw(pi),
                ) && !me.within_a_hole(pi, (u, v), &sb, &near)
            } else {
                // The grid's shared corners, found once rather than on every test.
                let g = &me.edge_grid;
                poly.len() >= 3
                    && segment_enters_polygon_among(
                        u,
                        v,
                        poly,
                        EdgeSet::All(poly.len()),
                        &|i| g.shared(pi, i),
                        &|p| point_strictly_inside_nonzero(p, poly),
                        g.ccw(pi),
                    )
                    && !me.within_a_hole(pi, (u, v), &sb, &near)
            }
        });
        self.near = near;
        blocked
    }

    /// Whether the segment u–v (box `sb`) lies wholly within one closed hole of polygon
    /// `pi` (`near`: the edges near it, from the edge grid). Only a hole whose box holds
    /// the segment's can.
    fn within_a_hole(&self, pi: usize, (u, v): (Point, Point), sb: &Bbox, near: &[u32]) -> bool {
        self.holes_of[pi].iter().any(|&h| {
            let (h, b) = (h as usize, &self.boxes[h as usize]);
            let holds = b.min_x <= sb.min_x
                && b.min_y <= sb.min_y
                && b.max_x >= sb.max_x
                && b.max_y >= sb.max_y;
            let ring = &self.polygons[h];
            holds
                && !if self.edge_grid.covers(h) {
                    let g = &self.edge_grid;
                    // The wall is on the left of the clockwise ring: its side is "inside".
                    segment_enters_polygon_among(
                        u,
                        v,
                        ring,
                        g.edge_set(near, h),
                        &|i| g.shared(h, i),
                        &|p| !g.strictly_inside(p, ring, h) && !g.on_edge(p, ring, h),
                        true,
                    )
                } else {
                    segment_leaves_hole(u, v, ring)
                }
        })
    }

    /// Whether `p` lies in a closed hole of polygon `pi` (rim included).
    fn in_a_hole(&self, pi: usize, p: Point) -> bool {
        self.holes_of[pi].iter().any(|&h| {
            let (h, ring) = (h as usize, &self.polygons[h as usize]);
            let b = &self.boxes[h];
            p.x >= b.min_x
                && p.x <= b.max_x
                && p.y >= b.min_y
                && p.y <= b.max_y
                && if self.edge_grid.covers(h) {
                    self.edge_grid.strictly_inside(p, ring, h) || self.edge_grid.on_edge(p, ring, h)
                } else {
                    on_boundary(p, ring) || winding_number(p, ring) != 0
                }
        })
    }

    /// Whether some polygon has a hole.
    pub fn has_holes(&self) -> bool {
        self.first_hole < self.polygons.len()
    }

    /// Whether polygon `qi`'s bounding circle lies wholly outside the double cone of
    /// lines through `p` that keep `a` and `b` on one side (`None`: no cone).
    pub(super) fn outside_cone(&self, qi: usize, p: Point, cone: Option<(Vector, Vector)>) -> bool {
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
                    && !self.in_a_hole(pi, p)
            })
    }

    /// [`ObstacleIndex::containing`]'s answer for one point by one pass over the rings
    /// `input` (holes as [`ObstacleIndex::with_holes`] takes them), without building the
    /// index: for a single question on a big map, where the build costs far more than
    /// the pass (a blocked end's reason on each frame of a drag: 8,578 rings, 38k corners).
    /// The same tests in the same order, so the same obstacle.
    pub fn containing_once(input: &[Ring], holes: &Holes, convex: bool, p: Point) -> Option<usize> {
        let first_hole = input.len() - holes.of.len();
        let strict_box = |r: &Ring| {
            let b = Bbox::of(r);
            p.x > b.min_x && p.x < b.max_x && p.y > b.min_y && p.y < b.max_y
        };
        let inside = |r: &Ring| {
            if convex {
                // As the index's counter-clockwise copy: each edge taken the way round that
                // copy runs.
                let (n, ccw) = (r.len(), crate::geom::signed_area2(r) >= 0.0);
                n >= 3
                    && (0..n).all(|j| {
                        let (a, b) = (r[j], r[(j + 1) % n]);
                        let (a, b) = if ccw { (a, b) } else { (b, a) };
                        orient(a, b, p) == Orientation::CounterClockwise
                    })
            } else {
                point_strictly_inside_nonzero(p, r)
            }
        };
        let in_a_hole = |pi: usize| {
            (holes.of.iter().enumerate())
                .filter(|&(_, &of)| of as usize == pi)
                .any(|(j, _)| {
                    let ring = &input[first_hole + j];
                    let b = Bbox::of(ring);
                    p.x >= b.min_x
                        && p.x <= b.max_x
                        && p.y >= b.min_y
                        && p.y <= b.max_y
                        && (on_boundary(p, ring) || winding_number(p, ring) != 0)
                })
        };
        (0..first_hole).find(|&pi| strict_box(&input[pi]) && inside(&input[pi]) && !in_a_hole(pi))
    }

    pub(super) fn strictly_inside(&self, p: Point, pi: usize) -> bool {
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
        // A vertical segment has no x steps: the paper never looks (its blind spot).
        detection_points(a, b, MAX_DETECTION_POINTS)
            .find_map(|d| self.containing(d).map(|pi| (d, pi)))
    }
}

/// Most detection points the paper's test samples on one segment (a 10⁶-pixel-wide scene).
pub const MAX_DETECTION_POINTS: usize = 1_000_000;
