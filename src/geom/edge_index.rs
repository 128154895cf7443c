//! A ring's edges on a uniform grid of cells, so that the exact tests against a big ring
//! (a map's wall outline, thousands of edges) look only at the edges near the question:
//! which edges meet a box, whether a point is strictly inside, whether two rings touch.
//! Each answer is the brute-force one (the same exact predicates on the edges that can
//! matter), found in about the edges of the cells asked.

use super::{flips_parity, on_segment, point_strictly_inside, segments_intersect, Bbox};
use super::{Point, Ring};

/// Rings with at least this many edges are worth an index (below it every edge is cheaper).
pub const EDGE_INDEX_MIN: usize = 32;

/// The edges of one ring (edge i runs from vertex i to vertex i + 1) by grid cell.
#[derive(Debug, Clone)]
pub struct EdgeIndex {
    ring: Ring,
    origin: Point,
    cell: f64,
    nx: usize,
    ny: usize,
    /// Cell c's edges are `items[start[c]..start[c + 1]]`.
    start: Vec<u32>,
    items: Vec<u32>,
}

impl EdgeIndex {
    /// Index `ring`'s edges on about one cell per edge.
    pub fn new(ring: &[Point]) -> EdgeIndex {
        let n = ring.len();
        let all = Bbox::of(ring);
        let (w, h) = (
            (all.max_x - all.min_x).max(1e-9),
            (all.max_y - all.min_y).max(1e-9),
        );
        let cell = ((w * h) / n.max(1) as f64).sqrt().max(w.max(h) / 4096.0);
        let mut index = EdgeIndex {
            ring: ring.to_vec(),
            origin: Point::new(all.min_x, all.min_y),
            cell,
            nx: ((w / cell).ceil() as usize).max(1),
            ny: ((h / cell).ceil() as usize).max(1),
            start: Vec::new(),
            items: Vec::new(),
        };
        if n == 0 || !all.min_x.is_finite() {
            (index.nx, index.ny) = (0, 0);
            return index;
        }
        // Counting sort of (cell, edge): two passes over each edge's cells.
        let mut counts = vec![0u32; index.nx * index.ny + 1];
        for i in 0..n {
            let [x0, y0, x1, y1] = index.cells_of(&index.edge_box(i));
            for cy in y0..=y1 {
                for cx in x0..=x1 {
                    counts[cy * index.nx + cx + 1] += 1;
                }
            }
        }
        for c in 1..counts.len() {
            counts[c] += counts[c - 1];
        }
        let mut fill = counts.clone();
        index.items = vec![0; counts[index.nx * index.ny] as usize];
        for i in 0..n {
            let [x0, y0, x1, y1] = index.cells_of(&index.edge_box(i));
            for cy in y0..=y1 {
                for cx in x0..=x1 {
                    let c = cy * index.nx + cx;
                    index.items[fill[c] as usize] = i as u32;
                    fill[c] += 1;
                }
            }
        }
        index.start = counts;
        index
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

    /// The cell column (row) of coordinate `v` along x (y): monotone in `v`, clamped to
    /// the grid, so a box's cells hold every point of it that lies in the grid.
    fn col(&self, v: f64, o: f64, n: usize) -> usize {
        let c = ((v - o) / self.cell).floor();
        c.clamp(0.0, (n - 1) as f64) as usize
    }

    /// [x0, y0, x1, y1]: the cells a box covers.
    fn cells_of(&self, b: &Bbox) -> [usize; 4] {
        let (ox, oy) = (self.origin.x, self.origin.y);
        [
            self.col(b.min_x, ox, self.nx),
            self.col(b.min_y, oy, self.ny),
            self.col(b.max_x, ox, self.nx),
            self.col(b.max_y, oy, self.ny),
        ]
    }

    /// Whether `f` says true of some edge whose box overlaps `b` (edges of the cells `b`
    /// covers; an edge may be asked more than once).
    pub fn any_near(&self, b: &Bbox, mut f: impl FnMut(usize) -> bool) -> bool {
        if self.nx == 0 {
            return false;
        }
        let [x0, y0, x1, y1] = self.cells_of(b);
        for cy in y0..=y1 {
            for cx in x0..=x1 {
                let c = cy * self.nx + cx;
                for &i in &self.items[self.start[c] as usize..self.start[c + 1] as usize] {
                    let i = i as usize;
                    if self.edge_box(i).overlaps(b) && f(i) {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// [`point_strictly_inside`] of the ring, on the edges of p's row of cells from p's
    /// cell rightwards (each edge once): only edges whose y-range holds p.y and that reach
    /// p.x can count, and an edge through p lies in p's cell.
    pub fn strictly_inside(&self, p: Point) -> bool {
        if self.nx == 0 {
            return false;
        }
        let (ox, oy) = (self.origin.x, self.origin.y);
        let (px, py) = (self.col(p.x, ox, self.nx), self.col(p.y, oy, self.ny));
        let mut inside = false;
        for cx in px..self.nx {
            let c = py * self.nx + cx;
            for &i in &self.items[self.start[c] as usize..self.start[c + 1] as usize] {
                let i = i as usize;
                // Each edge once: in the first cell of this scan it lies in.
                if cx != self.col(self.edge_box(i).min_x, ox, self.nx).max(px) {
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
