//! A ring's edges on a uniform grid of cells, so that the exact tests against a big ring
//! (a map's wall outline, thousands of edges) look only at the edges near the question:
//! which edges meet a box, whether a point is strictly inside, whether two rings touch.
//! Each answer is the brute-force one (the same exact predicates on the edges that can
//! matter), found in about the edges of the cells asked.

use super::grid::{Buckets, Grid};
use super::{flips_parity, on_segment, point_strictly_inside, segments_intersect, Bbox};
use super::{Point, Ring};

/// Rings with at least this many edges are worth an index (below it every edge is cheaper).
pub const EDGE_INDEX_MIN: usize = 32;

/// The edges of one ring (edge i runs from vertex i to vertex i + 1) by grid cell.
#[derive(Debug, Clone)]
pub struct EdgeIndex {
    ring: Ring,
    /// Each edge in the cells its box covers.
    cells: Buckets,
}

impl EdgeIndex {
    /// Index `ring`'s edges on about one cell per edge.
    pub fn new(ring: &[Point]) -> EdgeIndex {
        let n = ring.len();
        let grid = Grid::over(&Bbox::of(ring), n as f64, 4096);
        let edge_box = |i: usize| Bbox::of(&[ring[i], ring[(i + 1) % n]]);
        let cells = Buckets::new(grid, n, |i, emit| {
            grid.box_cells(&edge_box(i), |c| {
                emit(c);
                false
            });
        });
        EdgeIndex {
            ring: ring.to_vec(),
            cells,
        }
    }

    /// The ring indexed.
    pub fn ring(&self) -> &[Point] {
        &self.ring
    }

    fn edge(&self, i: usize) -> (Point, Point) {
        (self.ring[i], self.ring[(i + 1) % self.ring.len()])
    }

    fn edge_box(&self, i: usize) -> Bbox {
        let (a, b) = self.edge(i);
        Bbox::of(&[a, b])
    }

    /// Whether `f` says true of some edge whose box overlaps `b` (edges of the cells `b`
    /// covers; an edge may be asked more than once).
    pub fn any_near(&self, b: &Bbox, mut f: impl FnMut(usize) -> bool) -> bool {
        if self.cells.is_empty() {
            return false;
        }
        self.cells.grid().box_cells(b, |c| {
            self.cells.cell(c).iter().any(|&i| {
                let i = i as usize;
                self.edge_box(i).overlaps(b) && f(i)
            })
        })
    }

    /// [`point_strictly_inside`] of the ring, on the edges of p's row of cells from p's
    /// cell rightwards (each edge once): only edges whose y-range holds p.y and that reach
    /// p.x can count, and an edge through p lies in p's cell.
    pub fn strictly_inside(&self, p: Point) -> bool {
        if self.cells.is_empty() {
            return false;
        }
        let g = self.cells.grid();
        let (px, row) = (g.column(p.x), g.row(p.y) * g.nx);
        let mut inside = false;
        for cx in px..g.nx {
            for &i in self.cells.cell(row + cx) {
                let i = i as usize;
                // Each edge once: in the first cell of this scan it lies in.
                if cx != g.column(self.edge_box(i).min_x).max(px) {
                    continue;
                }
                let (a, b) = self.edge(i);
                if on_segment(p, a, b) {
                    return false;
                }
                inside ^= flips_parity(p, a, b);
            }
        }
        inside
    }
}

/// A ring and, when it is big, its edge index: one side of [`rings_touch`].
#[derive(Clone, Copy)]
pub struct RingRef<'a> {
    /// The ring.
    pub ring: &'a [Point],
    /// Its edges by cell (`None`: test every edge).
    pub index: Option<&'a EdgeIndex>,
}

/// Whether the closed regions of two simple rings share a point, exactly: some edges
/// meet, or one ring's first vertex lies inside the other (as
/// [`super::convex_polygons_touch`] decides it, which tests every pair of edges). The
/// edges of the smaller ring are looked up in the bigger one's index when it has one.
pub fn rings_touch(a: RingRef, b: RingRef) -> bool {
    let (small, big) = if a.ring.len() <= b.ring.len() {
        (a, b)
    } else {
        (b, a)
    };
    let (s, g) = (small.ring, big.ring);
    let (ns, ng) = (s.len(), g.len());
    let edges_meet = match big.index {
        Some(index) => (0..ns).any(|i| {
            let (p, q) = (s[i], s[(i + 1) % ns]);
            index.any_near(&Bbox::of(&[p, q]), |j| {
                segments_intersect(p, q, g[j], g[(j + 1) % ng])
            })
        }),
        None => (0..ns).any(|i| {
            (0..ng).any(|j| segments_intersect(s[i], s[(i + 1) % ns], g[j], g[(j + 1) % ng]))
        }),
    };
    if edges_meet {
        return true;
    }
    let inside_big = |p: Point| match big.index {
        Some(index) => index.strictly_inside(p),
        None => point_strictly_inside(p, g),
    };
    (ns > 0 && inside_big(s[0])) || (ng > 0 && point_strictly_inside(g[0], s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;

    // Native only: proptest is not a wasm32 dev-dependency.
    #[cfg(not(target_arch = "wasm32"))]
    mod props {
        use super::*;
        use crate::geom::convex_polygons_touch;
        use proptest::prelude::*;

        /// A ring of `n` vertices on a small lattice: repeated vertices, touching vertices,
        /// collinear overlaps and self-crossings all happen.
        fn lattice_ring(n: usize) -> impl Strategy<Value = Ring> {
            proptest::collection::vec((0u8..9, 0u8..9), n)
                .prop_map(|v| v.into_iter().map(|(x, y)| pt(x as f64, y as f64)).collect())
        }

        /// A long ring (an index with many cells): a staircase outline on the lattice with
        /// random steps, closed back along the bottom.
        fn stair_ring() -> impl Strategy<Value = Ring> {
            proptest::collection::vec((1u8..3, 0u8..9), 8..60).prop_map(|steps| {
                let mut r = vec![pt(0.0, 0.0)];
                let mut x = 0.0;
                for (dx, y) in steps {
                    let y = 1.0 + y as f64;
                    r.push(pt(x, y));
                    x += dx as f64;
                    r.push(pt(x, y));
                }
                r.push(pt(x, 0.0));
                r
            })
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(400))]

            #[test]
            fn the_index_answers_as_every_edge(
                big in prop_oneof![stair_ring(), lattice_ring(40)],
                small in lattice_ring(4),
                points in proptest::collection::vec((0u8..19, 0u8..19), 12),
            ) {
                let index = EdgeIndex::new(&big);
                for &(x, y) in &points {
                    // Half-lattice points too: on edges, on vertices, between.
                    let p = pt(x as f64 / 2.0 - 0.5, y as f64 / 2.0);
                    prop_assert_eq!(index.strictly_inside(p), point_strictly_inside(p, &big), "{:?}", p);
                }
                let fast = rings_touch(
                    RingRef { ring: &small, index: None },
                    RingRef { ring: &big, index: Some(&index) },
                );
                prop_assert_eq!(fast, convex_polygons_touch(&small, &big));
                let b = Bbox::of(&small);
                let near = index.any_near(&b, |_| true);
                let brute = (0..big.len()).any(|j| index.edge_box(j).overlaps(&b));
                prop_assert_eq!(near, brute);
            }
        }
    }

    #[test]
    fn a_square_touching_a_wall_at_a_corner_touches() {
        let wall: Ring = (0..40)
            .map(|i| pt(i as f64, 0.0))
            .chain([pt(40.0, 0.0), pt(40.0, 2.0), pt(0.0, 2.0)])
            .collect();
        let index = EdgeIndex::new(&wall);
        let at = |x: f64, y: f64| {
            vec![
                pt(x, y),
                pt(x + 1.0, y),
                pt(x + 1.0, y + 1.0),
                pt(x, y + 1.0),
            ]
        };
        let big = RingRef {
            ring: &wall,
            index: Some(&index),
        };
        for (sq, want) in [
            (at(40.0, 2.0), true),
            (at(41.0, 2.0), false),
            (at(10.0, 0.5), true),
        ] {
            let small = RingRef {
                ring: &sq,
                index: None,
            };
            assert_eq!(rings_touch(small, big), want, "{sq:?}");
        }
    }
}
