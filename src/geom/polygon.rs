//! The one polygon-with-holes type: an exterior ring and its interior rings (georust/geo's
//! `Polygon` shape). A scene's obstacle, a map's blocked region, a detected object and a
//! region of a self-crossing outline are all one of these.
//!
//! ```
//! use turnpath::geom::{pt, Polygon};
//! let square = vec![pt(0.0, 0.0), pt(4.0, 0.0), pt(4.0, 4.0), pt(0.0, 4.0)];
//! let hole = vec![pt(1.0, 1.0), pt(3.0, 1.0), pt(3.0, 3.0), pt(1.0, 3.0)];
//! let p = Polygon::new(square.clone(), vec![hole]);
//! assert_eq!(p.vertex_count(), 8);
//! assert_eq!(p.rings().count(), 2);
//! assert!(p.contains(pt(0.5, 2.0)) && !p.contains(pt(2.0, 2.0)));
//! assert!(Polygon::from(square).interiors.is_empty());
//! ```

use super::{
    on_boundary, point_strictly_inside_nonzero, segment_enters_polygon,
    segment_enters_polygon_among, signed_area2, winding_number, EdgeSet, Point, Ring,
};

/// A polygon with holes: its exterior ring and the interior rings (holes, free rooms)
/// inside it. Rings are in either orientation and not closed (last ≠ first); what holds
/// them together (holes strictly inside, not touching) is the caller's contract, checked
/// for scenes by [`crate::scene::validate_holes`]. The vertices are points; a map's
/// traced outline is the same shape on the pixel lattice
/// ([`crate::stages::outline::Outline`], `Polygon<Lattice>`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Polygon<V = Point> {
    /// The outer boundary.
    pub exterior: Vec<V>,
    /// The holes inside it.
    pub interiors: Vec<Vec<V>>,
}

impl<V> Polygon<V> {
    /// A polygon of `exterior` with `interiors` as its holes.
    pub fn new(exterior: Vec<V>, interiors: Vec<Vec<V>>) -> Polygon<V> {
        Polygon {
            exterior,
            interiors,
        }
    }

    /// Every ring: the exterior, then the interiors in order.
    pub fn rings(&self) -> impl Iterator<Item = &Vec<V>> {
        std::iter::once(&self.exterior).chain(&self.interiors)
    }

    /// Number of vertices over every ring.
    pub fn vertex_count(&self) -> usize {
        self.rings().map(Vec::len).sum()
    }

    /// Whether it has a hole.
    pub fn has_holes(&self) -> bool {
        !self.interiors.is_empty()
    }

    /// The same polygon, every vertex mapped by `f` (a traced outline's lattice corners
    /// as points, say).
    pub fn map<W>(&self, f: impl Fn(&V) -> W) -> Polygon<W> {
        let ring = |r: &Vec<V>| r.iter().map(&f).collect();
        Polygon::new(
            ring(&self.exterior),
            self.interiors.iter().map(ring).collect(),
        )
    }
}

impl Polygon {
    /// Whether `p` lies strictly inside the exterior (nonzero rule, boundary excluded) and
    /// not strictly inside any hole: the solid part, a hole's outline counted solid.
    pub fn contains(&self, p: Point) -> bool {
        point_strictly_inside_nonzero(p, &self.exterior)
            && !self
                .interiors
                .iter()
                .any(|h| point_strictly_inside_nonzero(p, h))
    }
}

impl Polygon {
    /// Whether the open segment `u v` passes through the solid part's interior (exact):
    /// it enters the exterior and is not wholly within one closed hole.
    pub fn segment_enters(&self, u: Point, v: Point) -> bool {
        segment_enters_polygon(u, v, &self.exterior)
            && self.interiors.iter().all(|h| {
                let cw: Ring = if signed_area2(h) < 0.0 {
                    h.clone()
                } else {
                    h.iter().rev().copied().collect()
                };
                segment_leaves_hole(u, v, &cw)
            })
    }
}

/// A polygon without holes.
impl From<Ring> for Polygon {
    fn from(exterior: Ring) -> Polygon {
        Polygon::new(exterior, Vec::new())
    }
}

/// Whether the open segment `u v` meets the open outside of the closed region of hole
/// ring `h`, given clockwise (maths axes; the wall on the left of its edges): whether it
/// is not wholly within the closed hole. A segment enters a polygon with holes when it
/// enters its exterior and leaves each of its holes (the holes lie strictly inside, apart).
pub fn segment_leaves_hole(u: Point, v: Point, h: &[Point]) -> bool {
    segment_enters_polygon_among(
        u,
        v,
        h,
        EdgeSet::All(h.len()),
        &|i| h.iter().filter(|&&q| q == h[i]).count() > 1,
        &|p| !on_boundary(p, h) && winding_number(p, h) == 0,
        true,
    )
}

/// Which rings of a ring list (a stage's banded polygons) are holes. The list holds every polygon's exterior
/// first (ring `i < P` is polygon `i`'s exterior, so a node's ring below `P` is its
/// polygon, as without holes), then every interior: ring `P + j` is a hole of polygon
/// `of[j]`. Empty: no holes (every ring is its own polygon).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Holes {
    /// For each hole ring (from `P` on), the polygon (its exterior's ring) it belongs to.
    pub of: Vec<u32>,
}

impl Holes {
    /// The rings of `polygons` as the visibility stage reads them (exteriors, then
    /// interiors), and which are holes: the one place polygons with holes become rings.
    pub fn flatten(polygons: &[Polygon]) -> (Vec<Ring>, Holes) {
        let mut rings: Vec<Ring> = polygons.iter().map(|p| p.exterior.clone()).collect();
        let mut of = Vec::new();
        for (i, p) in polygons.iter().enumerate() {
            for h in &p.interiors {
                rings.push(h.clone());
                of.push(i as u32);
            }
        }
        (rings, Holes { of })
    }

    /// Whether some ring is a hole.
    pub fn any(&self) -> bool {
        !self.of.is_empty()
    }

    /// The polygon of ring `r` in a list of `n` rings.
    pub fn polygon(&self, r: usize, n: usize) -> usize {
        let first_hole = n - self.of.len();
        if r < first_hole {
            r
        } else {
            self.of[r - first_hole] as usize
        }
    }
}
