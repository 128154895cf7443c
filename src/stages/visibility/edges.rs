//! The concave build's edge index: a uniform grid over the edges of the big polygons, so
//! the exact segment test looks only at the edges near a segment (a map's walls are one
//! polygon of thousands of edges, and testing them all made every segment O(n)).

use super::*;

/// Polygons with more vertices than this are tested through the edge grid; smaller ones
/// whole (scanning a few edges costs less than walking cells).
pub(super) const BIG_POLYGON: usize = 48;

/// The guard, in cells, around what a segment meets: far above the rounding of grid
/// coordinates (about 1e-12 cells), far below a cell.
const CELL_GUARD: f64 = 1e-6;

/// An exact rotation by a multiple of 90°.
type QuarterTurn = fn(Point) -> Point;

/// Edges of the big polygons, bucketed by the cells they pass near.
#[derive(Debug, Clone, Default)]
pub(super) struct EdgeGrid {
    origin: Point,
    cell: f64,
    nx: usize,
    ny: usize,
    start: Vec<u32>,
    items: Vec<u32>,
    /// Per global edge id: its polygon and its index there (edge i: vertex i → i + 1).
    edge_poly: Vec<u32>,
    edge_index: Vec<u32>,
    /// Per polygon: its first global edge id (`u32::MAX` for a small polygon).
    first: Vec<u32>,
    /// Per polygon: its number of edges.
    lens: Vec<u32>,
    /// Per global edge id: whether its first vertex occurs more than once in the polygon.
    repeated: Vec<bool>,
}

impl EdgeGrid {
    /// The grid over the edges of the polygons with more than [`BIG_POLYGON`] vertices
    /// (empty when there are none).
    pub(super) fn new(polygons: &[Polygon]) -> EdgeGrid {
        let mut g = EdgeGrid {
            first: vec![u32::MAX; polygons.len()],
            lens: polygons.iter().map(|p| p.len() as u32).collect(),
            ..Default::default()
        };
        let mut bb: Option<Bbox> = None;
        for (pi, p) in polygons.iter().enumerate() {
            if p.len() <= BIG_POLYGON {
                continue;
            }
            g.first[pi] = g.edge_poly.len() as u32;
            let mut seen: std::collections::HashMap<(u64, u64), u32> = Default::default();
            for q in p {
                *seen.entry((q.x.to_bits(), q.y.to_bits())).or_default() += 1;
            }
            for (i, q) in p.iter().enumerate() {
                g.edge_poly.push(pi as u32);
                g.edge_index.push(i as u32);
                g.repeated.push(seen[&(q.x.to_bits(), q.y.to_bits())] > 1);
            }
            let b = Bbox::of(p);
            bb = Some(match bb {
                None => b,
                Some(a) => Bbox {
                    min_x: a.min_x.min(b.min_x),
                    min_y: a.min_y.min(b.min_y),
                    max_x: a.max_x.max(b.max_x),
                    max_y: a.max_y.max(b.max_y),
                },
            });
        }
        let Some(bb) = bb else { return g };
        let m = g.edge_poly.len();
        let w = (bb.max_x - bb.min_x).max(1e-9);
        let h = (bb.max_y - bb.min_y).max(1e-9);
        // About one edge per cell, at most 2²² cells.
        g.cell = ((w * h) / m as f64)
            .sqrt()
            .max(w.max(h) / 4096.0)
            .max((w * h / (1 << 22) as f64).sqrt());
        g.nx = ((w / g.cell).ceil() as usize).max(1);
        g.ny = ((h / g.cell).ceil() as usize).max(1);
        g.origin = Point::new(bb.min_x, bb.min_y);
        let ends = |e: usize| {
            let p = &polygons[g.edge_poly[e] as usize];
            let i = g.edge_index[e] as usize;
            (p[i], p[(i + 1) % p.len()])
        };
        let mut counts = vec![0u32; g.nx * g.ny];
        for e in 0..m {
            let (a, b) = ends(e);
            g.cells_near(a, b, |c| counts[c] += 1);
        }
        g.start = Vec::with_capacity(counts.len() + 1);
        let mut acc = 0u32;
        for c in &counts {
            g.start.push(acc);
            acc += c;
        }
        g.start.push(acc);
        g.items = vec![0; acc as usize];
        let mut fill = g.start.clone();
        for e in 0..m {
            let (a, b) = ends(e);
            let mut cells = Vec::new();
            g.cells_near(a, b, |c| cells.push(c));
            for c in cells {
                g.items[fill[c] as usize] = e as u32;
                fill[c] += 1;
            }
        }
        g
    }

    /// Whether polygon `pi` goes through the grid.
    pub(super) fn covers(&self, pi: usize) -> bool {
        self.first.get(pi).is_some_and(|&f| f != u32::MAX)
    }

    /// Every cell whose closed square the closed segment a–b meets, and a few next to it
    /// where rounding could decide (a guard of [`CELL_GUARD`] cells, wider along x where
    /// the segment is nearly flat and its x at a row's edge is ill-conditioned). Two
    /// segments that meet share the cell of their common point, so an edge that can touch
    /// a segment is among the edges of that segment's cells.
    fn cells_near(&self, a: Point, b: Point, mut f: impl FnMut(usize)) {
        let gx = |x: f64| (x - self.origin.x) / self.cell;
        let gy = |y: f64| (y - self.origin.y) / self.cell;
        let (ax, ay, bx, by) = (gx(a.x), gy(a.y), gx(b.x), gy(b.y));
        let clamp = |v: f64, n: usize| v.floor().clamp(0.0, (n - 1) as f64) as usize;
        let (ylo, yhi) = (ay.min(by), ay.max(by));
        let (sxlo, sxhi) = (ax.min(bx), ax.max(bx));
        let e = CELL_GUARD;
        if yhi < -e || ylo > self.ny as f64 + e || sxhi < -e || sxlo > self.nx as f64 + e {
            return;
        }
        // x along the segment is exact to about 1e-12 cells times its slope dx/dy.
        let slope = if ay == by {
            f64::INFINITY
        } else {
            ((bx - ax) / (by - ay)).abs()
        };
        let ex = e + slope * 1e-9;
        let (r0, r1) = (clamp(ylo - e, self.ny), clamp(yhi + e, self.ny));
        for r in r0..=r1 {
            // The segment's x-range over the row's band (and the guard).
            let (band_lo, band_hi) = (r as f64 - e, r as f64 + 1.0 + e);
            let (xlo, xhi) = if !ex.is_finite() {
                (sxlo, sxhi)
            } else {
                let t = |y: f64| ((y - ay) / (by - ay)).clamp(0.0, 1.0);
                let (x0, x1) = (ax + (bx - ax) * t(band_lo), ax + (bx - ax) * t(band_hi));
                ((x0.min(x1) - ex).max(sxlo), (x0.max(x1) + ex).min(sxhi))
            };
            if xhi < -e || xlo > self.nx as f64 + e {
                continue;
            }
            let (c0, c1) = (clamp(xlo - e, self.nx), clamp(xhi + e, self.nx));
            for c in c0..=c1 {
                f(r * self.nx + c);
            }
        }
    }

    /// The global ids of the edges near the closed segment a–b, sorted (so grouped by
    /// polygon), into `out`.
    pub(super) fn edges_near(&self, a: Point, b: Point, out: &mut Vec<u32>) {
        out.clear();
        if self.nx == 0 {
            return;
        }
        self.cells_near(a, b, |c| {
            out.extend_from_slice(&self.items[self.start[c] as usize..self.start[c + 1] as usize])
        });
        out.sort_unstable();
        out.dedup();
    }

    /// The part of sorted global ids `near` that belongs to polygon `pi`, as its edge
    /// indices.
    pub(super) fn of_polygon<'a>(
        &self,
        near: &'a [u32],
        pi: usize,
    ) -> impl Iterator<Item = usize> + Clone + 'a {
        let f = self.first[pi];
        let lo = near.partition_point(|&e| e < f);
        let hi = near.partition_point(|&e| e < f + self.lens[pi]);
        near[lo..hi].iter().map(move |&e| (e - f) as usize)
    }

    /// Whether vertex `i` of big polygon `pi` occurs more than once in it.
    pub(super) fn repeated(&self, pi: usize, i: usize) -> bool {
        self.repeated[self.first[pi] as usize + i]
    }

    /// Whether `p` lies strictly inside big polygon `pi` (nonzero winding), from the
    /// edges along the shortest axis ray from p out of the grid: exactly the edges that
    /// ray can cross, plus those through p itself.
    pub(super) fn strictly_inside(&self, p: Point, poly: &[Point], pi: usize) -> bool {
        if self.nx == 0 {
            return false;
        }
        let (x0, y0) = (self.origin.x - self.cell, self.origin.y - self.cell);
        let x1 = self.origin.x + self.cell * (self.nx as f64 + 1.0);
        let y1 = self.origin.y + self.cell * (self.ny as f64 + 1.0);
        // Ray directions +x, −x, +y, −y, each with the exact quarter turn taking it to
        // +x (turns keep orientations, so the winding number is the same).
        let rays: [(f64, Point, QuarterTurn); 4] = [
            (x1 - p.x, Point::new(x1.max(p.x), p.y), |q| q),
            (p.x - x0, Point::new(x0.min(p.x), p.y), |q| {
                Point::new(-q.x, -q.y)
            }),
            (y1 - p.y, Point::new(p.x, y1.max(p.y)), |q| {
                Point::new(q.y, -q.x)
            }),
            (p.y - y0, Point::new(p.x, y0.min(p.y)), |q| {
                Point::new(-q.y, q.x)
            }),
        ];
        let &(_, end, turn) = rays
            .iter()
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap_or(&rays[0]);
        let mut near = Vec::new();
        self.edges_near(p, end, &mut near);
        let n = poly.len();
        let tp = turn(p);
        let mut w = 0;
        for i in self.of_polygon(&near, pi) {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            if crate::geom::on_segment(p, a, b) {
                return false;
            }
            let (a, b) = (turn(a), turn(b));
            if a.y <= tp.y {
                if b.y > tp.y && orient(a, b, tp) == Orientation::CounterClockwise {
                    w += 1;
                }
            } else if b.y <= tp.y && orient(a, b, tp) == Orientation::Clockwise {
                w -= 1;
            }
        }
        w != 0
    }
}
