//! One uniform grid of square cells over a box, and items bucketed by the cells they
//! meet (a counting sort): the spatial index behind a ring's edges ([`super::EdgeIndex`]),
//! the concave build's edges, and the lazy graph's corners and nodes. Points (one cell
//! each) and segments or boxes (several cells each) differ only in how an item's cells
//! are listed, which is [`Buckets::new`]'s argument.
//!
//! Points off the grid belong to the nearest edge cell (coordinates are clamped), so a
//! point's or a box's cells hold every item that can meet it even at the grid's rim; a
//! segment walk ([`Grid::segment_cells`]) lists only the cells it crosses on the grid.

use super::{Bbox, Point};

/// The guard, in cells, around what a segment meets ([`Grid::segment_cells`]): far above
/// the rounding of grid coordinates (about 1e-12 cells), far below a cell.
const CELL_GUARD: f64 = 1e-6;

/// A uniform grid: cell (i, j) is the square `origin + [i, i + 1] × [j, j + 1]` (times
/// `cell`), numbered `j · nx + i`. The default grid has no cells.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Grid {
    /// The corner of cell 0 (the least x and y).
    pub origin: Point,
    /// A cell's side.
    pub cell: f64,
    /// Columns.
    pub nx: usize,
    /// Rows.
    pub ny: usize,
}

impl Grid {
    /// A grid over `b` of about `target` square cells (at least one), with cells no
    /// smaller than `b`'s longer side over `max_side` (so at most `max_side + 1` a side).
    /// `b` is covered (`nx · cell` > its width); an empty box gives one unit cell at 0.
    ///
    /// ```
    /// use turnpath::geom::{grid::Grid, pt, Bbox};
    /// let g = Grid::over(&Bbox::of(&[pt(0.0, 0.0), pt(10.0, 5.0)]), 50.0, 4096);
    /// assert_eq!((g.cell, g.nx, g.ny), (1.0, 11, 6));
    /// assert_eq!(g.cell_of(pt(3.5, 2.0)), 2 * 11 + 3);
    /// assert_eq!(g.cell_of(pt(-7.0, 99.0)), 5 * 11); // clamped into the rim
    /// ```
    pub fn over(b: &Bbox, target: f64, max_side: usize) -> Grid {
        if !(b.min_x <= b.max_x && b.min_y <= b.max_y) {
            return Grid {
                origin: Point::new(0.0, 0.0),
                cell: 1.0,
                nx: 1,
                ny: 1,
            };
        }
        let (w, h) = (b.max_x - b.min_x, b.max_y - b.min_y);
        // (A flat box's cells are sized as if it were a little thick.)
        let area = w.max(1e-9) * h.max(1e-9);
        let cell = (area / target.max(1.0))
            .sqrt()
            .max(w.max(h).max(1e-9) / max_side.max(1) as f64);
        Grid {
            origin: Point::new(b.min_x, b.min_y),
            cell,
            // (floor + 1, not ceil: the far side is inside the last cell, not on its rim.)
            nx: (w / cell) as usize + 1,
            ny: (h / cell) as usize + 1,
        }
    }

    /// The number of cells.
    pub fn len(&self) -> usize {
        self.nx * self.ny
    }

    /// Whether the grid has no cells.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The column of `x`: monotone in `x`, clamped to the grid (NaN gives 0).
    #[inline]
    pub fn column(&self, x: f64) -> usize {
        clamped((x - self.origin.x) / self.cell, self.nx)
    }

    /// The row of `y` (as [`Self::column`]).
    #[inline]
    pub fn row(&self, y: f64) -> usize {
        clamped((y - self.origin.y) / self.cell, self.ny)
    }

    /// The cell holding `p` (points off the grid in the nearest edge cell).
    #[inline]
    pub fn cell_of(&self, p: Point) -> usize {
        self.row(p.y) * self.nx + self.column(p.x)
    }

    /// The closed square of cell `c`.
    pub fn cell_box(&self, c: usize) -> Bbox {
        let (i, j) = ((c % self.nx) as f64, (c / self.nx) as f64);
        Bbox {
            min_x: self.origin.x + i * self.cell,
            min_y: self.origin.y + j * self.cell,
            max_x: self.origin.x + (i + 1.0) * self.cell,
            max_y: self.origin.y + (j + 1.0) * self.cell,
        }
    }

    /// Every cell whose half-open square `[x, x + cell)²` (rims reaching out) a closed box
    /// meets: its corners' cells and those between, row by row. Two boxes that share a
    /// point share that point's cell. Stops when `f` returns true, and says whether it did.
    pub fn box_cells(&self, b: &Bbox, mut f: impl FnMut(usize) -> bool) -> bool {
        let (x0, x1) = (self.column(b.min_x), self.column(b.max_x));
        for r in self.row(b.min_y)..=self.row(b.max_y) {
            for c in x0..=x1 {
                if f(r * self.nx + c) {
                    return true;
                }
            }
        }
        false
    }

    /// Every cell whose closed square the closed segment a–b meets, each once, and a few
    /// next to it where rounding could decide (a guard of a millionth of a cell, wider
    /// along x where the segment is nearly flat and its x at a row's edge is
    /// ill-conditioned); nothing for its parts beyond the grid (not clamped into the rim:
    /// build the grid over the items walked). Two segments that meet
    /// share the cell of their common point, so an item that can touch a segment is among
    /// the items of that segment's cells. Rows and columns are taken from a's side, so a
    /// walk that stops at the first hit looks near a first. Stops when `f` returns true,
    /// and says whether it did.
    ///
    /// ```
    /// use turnpath::geom::{grid::Grid, pt, Bbox};
    /// let g = Grid::over(&Bbox::of(&[pt(0.0, 0.0), pt(4.0, 4.0)]), 16.0, 4096);
    /// assert_eq!((g.cell, g.nx), (1.0, 5));
    /// let mut cells = Vec::new();
    /// g.segment_cells(pt(0.5, 0.5), pt(3.5, 1.25), |c| { cells.push(c); false });
    /// assert_eq!(cells, [0, 1, 2, 7, 8]); // row 0: columns 0 to 2; row 1: 2, 3
    /// ```
    pub fn segment_cells(&self, a: Point, b: Point, mut f: impl FnMut(usize) -> bool) -> bool {
        if self.is_empty() {
            return false;
        }
        let gx = |x: f64| (x - self.origin.x) / self.cell;
        let gy = |y: f64| (y - self.origin.y) / self.cell;
        let (ax, ay, bx, by) = (gx(a.x), gy(a.y), gx(b.x), gy(b.y));
        let clamp = |v: f64, n: usize| v.floor().clamp(0.0, (n - 1) as f64) as usize;
        let (ylo, yhi) = (ay.min(by), ay.max(by));
        let (sxlo, sxhi) = (ax.min(bx), ax.max(bx));
        let e = CELL_GUARD;
        if yhi < -e || ylo > self.ny as f64 + e || sxhi < -e || sxlo > self.nx as f64 + e {
            return false;
        }
        // x along the segment is exact to about 1e-12 cells times its slope dx/dy.
        let slope = if ay == by {
            f64::INFINITY
        } else {
            ((bx - ax) / (by - ay)).abs()
        };
        let ex = e + slope * 1e-9;
        let (r0, r1) = (clamp(ylo - e, self.ny), clamp(yhi + e, self.ny));
        for i in 0..=r1 - r0 {
            let r = if ay <= by { r0 + i } else { r1 - i };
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
            for j in 0..=c1 - c0 {
                let c = if ax <= bx { c0 + j } else { c1 - j };
                if f(r * self.nx + c) {
                    return true;
                }
            }
        }
        false
    }
}

/// `v`'s integer part clamped to 0 … n − 1 (NaN to 0).
#[inline]
fn clamped(v: f64, n: usize) -> usize {
    // (`as` saturates: huge values give the last cell.)
    (v.floor().max(0.0) as usize).min(n.saturating_sub(1))
}

/// Items 0 … n − 1 bucketed by the cells of a [`Grid`] they meet: cell c holds its items
/// in increasing order. The default has no cells and no items.
#[derive(Debug, Clone, Default)]
pub struct Buckets {
    grid: Grid,
    /// Cell c holds `items[start[c]..start[c + 1]]`.
    start: Vec<u32>,
    items: Vec<u32>,
}

impl Buckets {
    /// Items `0..n` on `grid`, item i in each cell `cells_of(i, emit)` emits (each cell
    /// once an item): [`Grid::cell_of`] for a point, [`Grid::box_cells`] or
    /// [`Grid::segment_cells`] for an edge.
    ///
    /// ```
    /// use turnpath::geom::{grid::{Buckets, Grid}, pt, Bbox};
    /// let g = Grid::over(&Bbox::of(&[pt(0.0, 0.0), pt(2.0, 2.0)]), 1.0, 4096); // 2 × 2
    /// let boxes = [Bbox::of(&[pt(0.2, 0.2), pt(2.4, 0.4)]), Bbox::of(&[pt(1.0, 3.0)])];
    /// let b = Buckets::new(g, 2, |i, emit| {
    ///     g.box_cells(&boxes[i], |c| { emit(c); false });
    /// });
    /// assert_eq!((b.cell(0), b.cell(1), b.cell(2), b.cell(3)), (&[0][..], &[0][..], &[1][..], &[][..]));
    /// ```
    pub fn new(
        grid: Grid,
        n: usize,
        mut cells_of: impl FnMut(usize, &mut dyn FnMut(usize)),
    ) -> Buckets {
        let (mut cells, mut owner) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for i in 0..n {
            cells_of(i, &mut |c| {
                cells.push(c as u32);
                owner.push(i as u32);
            });
        }
        let (start, mut items) = bucket_by_cell(&cells, grid.len());
        items.iter_mut().for_each(|k| *k = owner[*k as usize]);
        Buckets { grid, start, items }
    }

    /// `points` on `grid`, point i in [`Grid::cell_of`] it (one cell each).
    ///
    /// ```
    /// use turnpath::geom::{grid::{Buckets, Grid}, pt, Bbox};
    /// let p = [pt(0.0, 0.0), pt(9.0, 9.0), pt(0.5, 0.5), pt(9.0, 0.0)];
    /// let b = Buckets::of_points(Grid::over(&Bbox::of(&p), 1.0, 4096), &p);
    /// assert_eq!(b.grid().len(), 4); // a 2 × 2 grid of 9-unit cells
    /// assert_eq!((b.cell(0), b.cell(1), b.cell(3)), (&[0, 2][..], &[3][..], &[1][..]));
    /// ```
    pub fn of_points(grid: Grid, points: &[Point]) -> Buckets {
        let cells: Vec<u32> = points.iter().map(|&p| grid.cell_of(p) as u32).collect();
        let (start, items) = bucket_by_cell(&cells, grid.len());
        Buckets { grid, start, items }
    }

    /// The same buckets with every item numbered `by` more (items that are nodes `by`
    /// onwards of a longer list).
    pub fn numbered_from(mut self, by: u32) -> Buckets {
        self.items.iter_mut().for_each(|v| *v += by);
        self
    }

    /// The grid.
    #[inline]
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Whether no cell holds an item (nothing to find).
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The items of cell `c`.
    #[inline]
    pub fn cell(&self, c: usize) -> &[u32] {
        &self.items[self.start[c] as usize..self.start[c + 1] as usize]
    }

    /// The items of cells `first..=last` (consecutive cells: a run of one row), cell by
    /// cell.
    #[inline]
    pub fn run(&self, first: usize, last: usize) -> &[u32] {
        &self.items[self.start[first] as usize..self.start[last + 1] as usize]
    }
}

/// Items bucketed by cell (a counting sort): item i is in cell `cells[i]` (< `n_cells`).
/// Returns `(start, items)`: cell c holds `items[start[c]..start[c + 1]]`, item indices in
/// increasing order. The one construction behind [`Buckets`].
///
/// ```
/// let (start, items) = turnpath::geom::grid::bucket_by_cell(&[2, 0, 2, 1], 3);
/// assert_eq!(start, [0, 1, 2, 4]);
/// assert_eq!(items, [1, 3, 0, 2]);
/// ```
pub fn bucket_by_cell(cells: &[u32], n_cells: usize) -> (Vec<u32>, Vec<u32>) {
    let mut start = vec![0u32; n_cells + 1];
    for &c in cells {
        start[c as usize + 1] += 1;
    }
    for c in 1..start.len() {
        start[c] += start[c - 1];
    }
    let mut fill = start.clone();
    let mut items = vec![0u32; cells.len()];
    for (i, &c) in cells.iter().enumerate() {
        items[fill[c as usize] as usize] = i as u32;
        fill[c as usize] += 1;
    }
    (start, items)
}

// Native only: proptest is not a wasm32 dev-dependency.
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::geom::pt;
    use proptest::prelude::*;

    /// Far enough to stand for ±∞ at the rim (the rim cells hold what lies beyond).
    const BEYOND: f64 = 1e6;

    /// Cell c's square as the grid files things: its closed square, the rim cells reaching
    /// out to [`BEYOND`].
    fn filed_box(g: &Grid, c: usize) -> Bbox {
        let (i, j) = (c % g.nx, c / g.nx);
        let mut b = g.cell_box(c);
        if i == 0 {
            b.min_x = -BEYOND;
        }
        if j == 0 {
            b.min_y = -BEYOND;
        }
        if i + 1 == g.nx {
            b.max_x = BEYOND;
        }
        if j + 1 == g.ny {
            b.max_y = BEYOND;
        }
        b
    }

    /// A grid of power-of-two cells at a quarter-lattice origin (its arithmetic exact) and
    /// points of the quarter lattice round it (on cell sides, corners, off the grid).
    fn grid() -> impl Strategy<Value = Grid> {
        (-8i32..8, -8i32..8, 0u32..3, 1usize..7, 1usize..7).prop_map(|(x, y, k, nx, ny)| Grid {
            origin: pt(x as f64 / 4.0, y as f64 / 4.0),
            cell: (1u32 << k) as f64 / 2.0,
            nx,
            ny,
        })
    }

    fn lattice_point() -> impl Strategy<Value = Point> {
        (-24i32..72, -24i32..72).prop_map(|(x, y)| pt(x as f64 / 4.0, y as f64 / 4.0))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// A point is filed in the one cell whose half-open square holds it (rims
        /// reaching out), against every cell.
        #[test]
        fn points_are_in_the_cell_that_holds_them(
            g in grid(),
            points in proptest::collection::vec(lattice_point(), 0..30),
        ) {
            let b = Buckets::of_points(g, &points);
            for c in 0..g.len() {
                let f = filed_box(&g, c);
                let brute: Vec<u32> = (0..points.len() as u32)
                    .filter(|&i| {
                        let p = points[i as usize];
                        let last = |v: f64, hi: f64| v < hi || hi == BEYOND;
                        p.x >= f.min_x && p.y >= f.min_y && last(p.x, f.max_x) && last(p.y, f.max_y)
                    })
                    .collect();
                prop_assert_eq!(b.cell(c), &brute[..], "cell {}", c);
            }
        }

        /// A box is filed in exactly the cells whose half-open squares (rims reaching out)
        /// it overlaps (two boxes that share a point share the cell of that point), and `box_cells` stops at the first cell asked to.
        #[test]
        fn boxes_are_in_the_cells_they_overlap(
            g in grid(),
            corners in proptest::collection::vec((lattice_point(), lattice_point()), 0..20),
        ) {
            let boxes: Vec<Bbox> = corners.iter().map(|&(a, b)| Bbox::of(&[a, b])).collect();
            let b = Buckets::new(g, boxes.len(), |i, emit| {
                g.box_cells(&boxes[i], |c| {
                    emit(c);
                    false
                });
            });
            for c in 0..g.len() {
                // Half-open squares: a box from a cell's far side is in the next cell only.
                let f = filed_box(&g, c);
                let brute: Vec<u32> = (0..boxes.len() as u32)
                    .filter(|&i| {
                        let o = &boxes[i as usize];
                        let below = |v: f64, hi: f64| v < hi || hi == BEYOND;
                        o.max_x >= f.min_x && o.max_y >= f.min_y && below(o.min_x, f.max_x) && below(o.min_y, f.max_y)
                    })
                    .collect();
                prop_assert_eq!(b.cell(c), &brute[..], "cell {}", c);
                let row = c - c % g.nx;
                prop_assert_eq!(b.run(row, c).len(), (row..=c).map(|d| b.cell(d).len()).sum::<usize>());
            }
            for bx in &boxes {
                let mut asked = 0;
                let stopped = g.box_cells(bx, |_| {
                    asked += 1;
                    true
                });
                prop_assert!(stopped);
                prop_assert_eq!(asked, 1);
            }
        }

        /// The segment walk lists every cell whose closed square the segment meets, each
        /// once, and only cells within a thousandth of a cell of it (nothing off the grid:
        /// unlike points and boxes, a segment's part beyond the rim is not filed there).
        #[test]
        fn the_segment_walk_lists_the_cells_a_segment_meets(
            g in grid(),
            a in lattice_point(),
            d in (-40i32..40, -40i32..40),
            fine in any::<bool>(),
        ) {
            // Fine steps: segments through cell corners, along sides, nearly flat.
            let s = if fine { 64.0 } else { 4.0 };
            let b = pt(a.x + d.0 as f64 / s, a.y + d.1 as f64 / s);
            let mut listed = Vec::new();
            let stopped = g.segment_cells(a, b, |c| {
                listed.push(c);
                false
            });
            prop_assert!(!stopped);
            let mut once = listed.clone();
            once.sort_unstable();
            once.dedup();
            prop_assert_eq!(once.len(), listed.len(), "a cell twice: {:?}", listed);
            for c in 0..g.len() {
                if g.cell_box(c).meets_segment(a, b) {
                    prop_assert!(listed.contains(&c), "cell {} missed: {:?}", c, listed);
                }
            }
            for &c in &listed {
                let mut f = g.cell_box(c);
                let e = g.cell * 1e-3;
                (f.min_x, f.min_y, f.max_x, f.max_y) = (f.min_x - e, f.min_y - e, f.max_x + e, f.max_y + e);
                prop_assert!(f.meets_segment(a, b), "cell {} far from the segment", c);
            }
        }

        /// `over` covers its box with at least one cell, no more than `max_side + 1` a
        /// side, the box's corners in the first and last cells.
        #[test]
        fn a_grid_over_a_box_covers_it(
            x in -1e4f64..1e4, y in -1e4f64..1e4,
            w in prop_oneof![Just(0.0), 0.0f64..1e4], h in prop_oneof![Just(0.0), 0.0f64..1e4],
            target in 0.0f64..1e7, max_side in 1usize..5000,
        ) {
            let b = Bbox::of(&[pt(x, y), pt(x + w, y + h)]);
            let g = Grid::over(&b, target, max_side);
            prop_assert!(g.nx >= 1 && g.ny >= 1 && g.nx <= max_side + 1 && g.ny <= max_side + 1);
            prop_assert!(g.len() as f64 <= target.max(1.0) * 4.0 + 2.0 * (max_side as f64 + 1.0) + 1.0);
            prop_assert!(g.origin.x + g.nx as f64 * g.cell >= b.max_x);
            prop_assert!(g.origin.y + g.ny as f64 * g.cell >= b.max_y);
            prop_assert_eq!(g.cell_of(pt(b.min_x, b.min_y)), 0);
            prop_assert_eq!(g.cell_of(pt(b.max_x, b.max_y)), g.len() - 1);
        }
    }

    #[test]
    fn an_empty_box_gives_one_empty_cell() {
        let g = Grid::over(&Bbox::of(&[]), 10.0, 4096);
        assert_eq!((g.nx, g.ny, g.cell), (1, 1, 1.0));
        let b = Buckets::of_points(g, &[]);
        assert!(b.is_empty() && b.cell(0).is_empty());
        assert!(Buckets::default().is_empty() && Buckets::default().grid().is_empty());
        assert!(!Grid::default().segment_cells(pt(0.0, 0.0), pt(1.0, 1.0), |_| true));
    }
}
