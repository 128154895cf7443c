//! The concave build's edge index: a uniform grid over the obstacles' edges, so the exact
//! segment test looks only at the edges near a segment (a map's walls are one polygon of
//! thousands of edges, and testing them all made every segment O(n)), and a blocked
//! segment is found at its first proper crossing, walking out from its start.

use crate::geom::grid::{Buckets, Grid};
use crate::geom::{orient, Bbox, Orientation, Point, Ring};

/// Polygons with more vertices than this are tested through the edge grid; smaller ones
/// whole (scanning a few edges costs less than walking cells).
pub(super) const BIG_POLYGON: usize = 48;

/// An obstacle vertex as the concave passes see it.
#[derive(Debug, Clone, Copy)]
pub(super) struct Corner {
    /// The vertex's neighbours in its given polygon.
    pub(super) prev: Point,
    pub(super) next: Point,
    /// Whether a shortest path can turn there (see [`turns_at`]).
    pub(super) turns: bool,
}

/// Whether a shortest path can turn at vertex `w` (neighbours `prev`, `next`, of a
/// polygon given clockwise when `reversed`): the obstacle's corner there is convex (its
/// interior angle under 180°). At a reflex or straight corner the free space is a wedge
/// of at most 180°, where a path gains nothing by bending, and no segment tangent at
/// both ends reaches it from the free side, so its pass and the tests towards it can
/// only fail (a comb's tooth gaps made half of all tests).
fn turns_at(prev: Point, w: Point, next: Point, reversed: bool) -> bool {
    let convex = if reversed {
        Orientation::Clockwise
    } else {
        Orientation::CounterClockwise
    };
    orient(prev, w, next) == convex
}

/// An exact rotation by a multiple of 90°.
type QuarterTurn = fn(Point) -> Point;

/// Edges of the big polygons, bucketed by the cells they pass near.
#[derive(Debug, Clone, Default)]
pub(super) struct EdgeGrid {
    /// Each edge (global id) in the cells of [`Grid::segment_cells`] along it.
    cells: Buckets,
    /// Per global edge id: its polygon and its index there (edge i: vertex i → i + 1).
    edge_poly: Vec<u32>,
    edge_index: Vec<u32>,
    /// Per polygon: its first global edge id (`u32::MAX` for a small polygon).
    first: Vec<u32>,
    /// Per polygon: its number of edges.
    lens: Vec<u32>,
    /// Per polygon: whether it has more than [`BIG_POLYGON`] vertices.
    big: Vec<bool>,
    /// Per polygon: whether it runs counter-clockwise (signed area > 0), once, not per
    /// segment test.
    ccw: Vec<bool>,
    /// Per obstacle vertex, in node order (node i + 1): its neighbours in the given
    /// polygon and whether a path can turn there, read by every on-demand pass.
    corners: Vec<Corner>,
    /// Per global edge id: whether its first vertex is a [`crate::geom::shared_corner`]
    /// (its own two edges do not tell the segment test the sides there).
    shared: Vec<bool>,
    /// Per global edge id: the scan that last saw it (each edge is in several cells).
    seen: Vec<u32>,
    scan: u32,
    /// The edge the last blocked segment crossed: a pass tests its segments in angular
    /// order, and an edge near the pass's node crosses many of them in a row.
    hint: u32,
}

impl EdgeGrid {
    /// The grid over the edges of every polygon of three or more vertices of `polygons`
    /// (the counter-clockwise copies of `input`, `reversed` saying which were turned),
    /// empty when there are none; those with more than [`BIG_POLYGON`] are its
    /// [`Self::covers`].
    pub(super) fn new(polygons: &[Ring], input: &[Ring], reversed: &[bool]) -> EdgeGrid {
        let mut g = EdgeGrid {
            corners: input
                .iter()
                .zip(reversed)
                .flat_map(|(p, &r)| {
                    let m = p.len();
                    (0..m).map(move |i| {
                        let (prev, next) = (p[(i + m - 1) % m], p[(i + 1) % m]);
                        Corner {
                            prev,
                            next,
                            turns: turns_at(prev, p[i], next, r),
                        }
                    })
                })
                .collect(),
            first: vec![u32::MAX; polygons.len()],
            lens: polygons.iter().map(|p| p.len() as u32).collect(),
            big: polygons.iter().map(|p| p.len() > BIG_POLYGON).collect(),
            ccw: polygons
                .iter()
                .map(|p| crate::geom::signed_area2(p) > 0.0)
                .collect(),
            ..Default::default()
        };
        let mut bb: Option<Bbox> = None;
        for (pi, p) in polygons.iter().enumerate() {
            if p.len() < 3 {
                continue;
            }
            g.first[pi] = g.edge_poly.len() as u32;
            for i in 0..p.len() {
                g.edge_poly.push(pi as u32);
                g.edge_index.push(i as u32);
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
        // About one edge per cell, at most 2²² cells.
        let grid = Grid::over(&bb, m.min(1 << 22) as f64, 4096);
        let ends = |e: usize| {
            let p = &polygons[g.edge_poly[e] as usize];
            let i = g.edge_index[e] as usize;
            (p[i], p[(i + 1) % p.len()])
        };
        g.cells = Buckets::new(grid, m, |e, emit| {
            let (a, b) = ends(e);
            grid.segment_cells(a, b, |c| {
                emit(c);
                false
            });
        });
        g.seen = vec![0; m];
        g.shared = g.shared_corners(polygons);
        g
    }

    /// Per global edge id: whether its first vertex is a [`crate::geom::shared_corner`],
    /// from the pairs of one polygon's edges that share a cell (edges that meet do).
    fn shared_corners(&self, polygons: &[Ring]) -> Vec<bool> {
        let mut shared = vec![false; self.edge_poly.len()];
        let ends = |e: u32| {
            let p = &polygons[self.edge_poly[e as usize] as usize];
            let i = self.edge_index[e as usize] as usize;
            (p[i], p[(i + 1) % p.len()])
        };
        for c in 0..self.cells.grid().len() {
            let cell = self.cells.cell(c);
            for &e in cell {
                let (pi, (a, b)) = (self.edge_poly[e as usize], ends(e));
                let n = self.lens[pi as usize];
                let before = self.first[pi as usize] + (self.edge_index[e as usize] + n - 1) % n;
                for &f in cell {
                    if f == e || self.edge_poly[f as usize] != pi {
                        continue;
                    }
                    let (c, d) = ends(f);
                    if f != before && crate::geom::on_segment(a, c, d) {
                        shared[e as usize] = true;
                    }
                    if crate::geom::segments_cross_properly(a, b, c, d) {
                        let next = self.first[pi as usize] + (self.edge_index[e as usize] + 1) % n;
                        shared[e as usize] = true;
                        shared[next as usize] = true;
                    }
                }
            }
        }
        shared
    }

    /// Whether polygon `pi` is tested through the grid (a big one; the small ones' edges
    /// are there for [`Self::crossed_or_near`]).
    pub(super) fn covers(&self, pi: usize) -> bool {
        self.big.get(pi).is_some_and(|&b| b)
    }

    /// The global ids of the edges near the closed segment a–b, sorted (so grouped by
    /// polygon), into `out`.
    fn edges_near(&self, a: Point, b: Point, out: &mut Vec<u32>) {
        out.clear();
        if self.cells.is_empty() {
            return;
        }
        self.cells.grid().segment_cells(a, b, |c| {
            out.extend_from_slice(self.cells.cell(c));
            false
        });
        out.sort_unstable();
        out.dedup();
    }

    /// Whether `f` holds for an edge (its two ends, of `polygons`) listed in a cell near
    /// the segment a–b, the cells asked from a on (an edge in several cells may be asked
    /// more than once). The edit path looks here for an edge hiding a box
    /// (`lazy/relist.rs`).
    pub(super) fn any_edge_along(
        &self,
        polygons: &[Ring],
        (a, b): (Point, Point),
        mut f: impl FnMut(Point, Point) -> bool,
    ) -> bool {
        !self.cells.is_empty()
            && self.cells.grid().segment_cells(a, b, |c| {
                self.cells.cell(c).iter().any(|&e| {
                    let p = &polygons[self.edge_poly[e as usize] as usize];
                    let i = self.edge_index[e as usize] as usize;
                    f(p[i], p[(i + 1) % p.len()])
                })
            })
    }

    /// The segment test's first step: whether the segment u–v crosses an edge of a
    /// polygon (not in `skip`) properly, at a point inside both. It then passes into that
    /// polygon's interior, as [`crate::geom::segment_enters_polygon_among`] would answer
    /// on that edge, so the test can stop there. The cells are walked from u and each edge
    /// is looked at once, so a blocked segment costs what lies before its first crossing
    /// (collecting every edge along a long segment and sorting them was most of a concave
    /// plan's time). Otherwise `out` gets [`Self::edges_near`]'s list.
    pub(super) fn crossed_or_near(
        &mut self,
        polygons: &[Ring],
        (u, v): (Point, Point),
        skip: [u32; 2],
        out: &mut Vec<u32>,
    ) -> bool {
        out.clear();
        if self.cells.is_empty() {
            return false;
        }
        self.scan = self.scan.wrapping_add(1);
        if self.scan == 0 {
            self.seen.iter_mut().for_each(|s| *s = 0);
            self.scan = 1;
        }
        let crosses = |e: u32| {
            let pi = self.edge_poly[e as usize];
            if pi == skip[0] || pi == skip[1] {
                return false;
            }
            let p = &polygons[pi as usize];
            let i = self.edge_index[e as usize] as usize;
            crate::geom::segments_cross_properly(u, v, p[i], p[(i + 1) % p.len()])
        };
        if (self.hint as usize) < self.seen.len() && crosses(self.hint) {
            return true;
        }
        let (scan, mut seen, mut hint) = (self.scan, std::mem::take(&mut self.seen), self.hint);
        let crossed = self.cells.grid().segment_cells(u, v, |c| {
            for &e in self.cells.cell(c) {
                if seen[e as usize] == scan {
                    continue;
                }
                seen[e as usize] = scan;
                out.push(e);
                if crosses(e) {
                    hint = e;
                    return true;
                }
            }
            false
        });
        (self.seen, self.hint) = (seen, hint);
        if !crossed {
            out.sort_unstable();
        }
        crossed
    }

    /// The part of sorted global ids `near` that belongs to polygon `pi`, as its edge
    /// indices.
    fn of_polygon<'a>(
        &self,
        near: &'a [u32],
        pi: usize,
    ) -> impl Iterator<Item = usize> + Clone + 'a {
        let f = self.first[pi];
        self.near_ids(near, pi)
            .iter()
            .map(move |&e| (e - f) as usize)
    }

    /// [`Self::of_polygon`] as the exact segment test takes it.
    pub(super) fn edge_set<'a>(&self, near: &'a [u32], pi: usize) -> crate::geom::EdgeSet<'a> {
        crate::geom::EdgeSet::Among(self.near_ids(near, pi), self.first[pi])
    }

    /// The ids in `near` (sorted) of polygon `pi`'s edges.
    fn near_ids<'a>(&self, near: &'a [u32], pi: usize) -> &'a [u32] {
        let f = self.first[pi];
        let lo = near.partition_point(|&e| e < f);
        let hi = near.partition_point(|&e| e < f + self.lens[pi]);
        &near[lo..hi]
    }

    /// Whether polygon `pi` runs counter-clockwise.
    pub(super) fn ccw(&self, pi: usize) -> bool {
        self.ccw[pi]
    }

    /// Obstacle vertex `i` (node i + 1).
    pub(super) fn corner(&self, i: usize) -> &Corner {
        &self.corners[i]
    }

    /// Whether vertex `i` of polygon `pi` (of three or more vertices) is a
    /// [`crate::geom::shared_corner`].
    pub(super) fn shared(&self, pi: usize, i: usize) -> bool {
        self.shared[self.first[pi] as usize + i]
    }

    /// Whether `p` lies on an edge of big polygon `pi` (the edges of its cell).
    pub(super) fn on_edge(&self, p: Point, poly: &[Point], pi: usize) -> bool {
        let mut near = Vec::new();
        self.edges_near(p, p, &mut near);
        let n = poly.len();
        let on = self
            .of_polygon(&near, pi)
            .any(|i| crate::geom::on_segment(p, poly[i], poly[(i + 1) % n]));
        on
    }

    /// Whether `p` lies strictly inside big polygon `pi` (nonzero winding), from the
    /// edges along the shortest axis ray from p out of the grid: exactly the edges that
    /// ray can cross, plus those through p itself.
    pub(super) fn strictly_inside(&self, p: Point, poly: &[Point], pi: usize) -> bool {
        if self.cells.is_empty() {
            return false;
        }
        let g = self.cells.grid();
        let (x0, y0) = (g.origin.x - g.cell, g.origin.y - g.cell);
        let x1 = g.origin.x + g.cell * (g.nx as f64 + 1.0);
        let y1 = g.origin.y + g.cell * (g.ny as f64 + 1.0);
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
