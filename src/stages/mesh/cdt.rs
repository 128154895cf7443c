//! The mesh's constrained triangulation: the one seam between the navigation mesh and the
//! code that triangulates (today the `spade` crate's constrained Delaunay triangulation,
//! exact predicates). Everything the mesh needs from it is [`Triangulation`]; nothing else
//! of the triangulator is seen outside this file.
//!
//! ```
//! use turnpath::geom::pt;
//! use turnpath::stages::mesh::cdt::{triangulate, NONE};
//! // A square cut by its diagonal 0–2: two triangles sharing that edge.
//! let square = [pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
//! let t = triangulate(&square, &[[0, 2]]).unwrap();
//! assert_eq!(t.tris.len(), 2);
//! assert_eq!(t.across.iter().flatten().filter(|&&x| x == NONE).count(), 4); // the hull
//! ```

use crate::geom::Point;
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation as _};

pub use super::NONE;

/// A triangulation of the convex hull of a point set.
#[derive(Debug, Clone, Default)]
pub struct Triangulation {
    /// Triangles as indices into the input points, counter-clockwise in maths axes
    /// ([`crate::geom::orient`] says `CounterClockwise`). Edge `i` of triangle `t` runs
    /// from `tris[t][i]` to `tris[t][(i + 1) % 3]`.
    pub tris: Vec<[u32; 3]>,
    /// Across edge `i` of triangle `t`: `3 t' + i'` (triangle `t'`, its edge `i'`), or
    /// [`NONE`] on the hull.
    pub across: Vec<[u32; 3]>,
}

/// The constrained Delaunay triangulation of `points` (distinct; each one a vertex, its
/// index kept) in which every wall `[a, b]` (indices into `points`) is a triangle edge.
/// `None` when walls cross each other (the caller plans another way) or when a
/// coordinate is not finite.
pub fn triangulate(points: &[Point], walls: &[[usize; 2]]) -> Option<Triangulation> {
    let verts: Vec<Point2<f64>> = points.iter().map(|p| Point2::new(p.x, p.y)).collect();
    let mut conflict = false;
    let cdt = ConstrainedDelaunayTriangulation::<Point2<f64>>::try_bulk_load_cdt(
        verts,
        walls.to_vec(),
        |_| conflict = true,
    )
    .ok()?;
    if conflict || cdt.num_vertices() != points.len() {
        return None;
    }
    let n = cdt.num_inner_faces();
    let mut tris = vec![[0u32; 3]; n];
    let mut across = vec![[NONE; 3]; n];
    for f in cdt.inner_faces() {
        // spade's face 0 is the outer face.
        let t = f.fix().index() - 1;
        for (i, e) in f.adjacent_edges().iter().enumerate() {
            tris[t][i] = e.from().fix().index() as u32;
            if let Some(g) = e.rev().face().as_inner() {
                let j = g
                    .adjacent_edges()
                    .iter()
                    .position(|x| x.fix() == e.rev().fix())?;
                across[t][i] = (3 * (g.fix().index() - 1) + j) as u32;
            }
        }
    }
    Some(Triangulation { tris, across })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{orient, pt, Orientation};

    #[test]
    fn triangles_are_counter_clockwise_and_neighbours_agree() {
        let pts = [
            pt(0.0, 0.0),
            pt(4.0, 0.0),
            pt(4.0, 4.0),
            pt(0.0, 4.0),
            pt(1.0, 1.0),
            pt(3.0, 2.0),
        ];
        let t = triangulate(&pts, &[[4, 5], [0, 2]]).unwrap_or_default();
        assert!(!t.tris.is_empty());
        for (k, tri) in t.tris.iter().enumerate() {
            let [a, b, c] = tri.map(|v| pts[v as usize]);
            assert_eq!(orient(a, b, c), Orientation::CounterClockwise);
            for i in 0..3 {
                let x = t.across[k][i];
                if x != NONE {
                    let (u, j) = (x as usize / 3, x as usize % 3);
                    assert_eq!(t.across[u][j] as usize, 3 * k + i);
                    assert_eq!(t.tris[u][j], tri[(i + 1) % 3]);
                    assert_eq!(t.tris[u][(j + 1) % 3], tri[i]);
                }
            }
        }
    }

    #[test]
    fn crossing_walls_are_refused() {
        let square = [pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
        assert!(triangulate(&square, &[[0, 2], [1, 3]]).is_none());
    }
}
