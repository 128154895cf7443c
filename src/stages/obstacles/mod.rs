//! Stage 6: obstacle polygons — clean, merge touching ones, convexify (paper, "Convex
//! model of obstacle distribution": "the concave-shaped obstacles were made convex-shaped").
//!
//! Each input polygon is cleaned (repeated and collinear vertices dropped; its orientation
//! and first vertex are kept so nodes are numbered as given). With `convexify` (the paper's model) it is replaced
//! by its convex hull; obstacles whose *banded* shapes touch or overlap are merged into
//! the hull of their union, repeated until no two bands touch, so no path squeezes
//! between them. Without `convexify`, simple concave polygons are kept as they are and
//! the planner avoids the union of their bands exactly: obstacles whose bands share an
//! edge or a point become one polygon ([`crate::stages::union`]), so an edge they share is
//! inside and no path passes where they touch (the README's rule, "Touching is closed").
//!
//! ```
//! use turnpath::geom::pt;
//! use turnpath::stages::obstacles::build_obstacles;
//! // Two touching squares act as one (convex) obstacle.
//! let a = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
//! let b = vec![pt(1.0, 0.0), pt(2.0, 0.0), pt(2.0, 1.0), pt(1.0, 1.0)];
//! let obs = build_obstacles(&[a, b], true, 0.0);
//! assert_eq!(obs.polygons.len(), 1);
//! assert!(obs.inflated[0].interiors.is_empty());
//! assert_eq!(obs.sources[0], vec![0, 1]);
//! ```

use crate::geom::{
    convex_hull, convex_polygons_touch, is_simple, on_boundary, orient, rings_touch, signed_area2,
    winding_number, Bbox, EdgeIndex, Holes, Orientation, Point, Polygon, Ring, RingRef,
    EDGE_INDEX_MIN,
};
use crate::stages::margin::{band_pieces, hole_band_pieces, inflate_convex, inflate_simple};
use crate::stages::nonzero::{nonzero_regions, Reading};
use crate::stages::union::union_with_holes;

mod incremental;
pub use incremental::{build_concave_kept, KeptConcave};

/// The planner's obstacles: before and after the safety band, as polygons with holes (a
/// free room walled in is an interior; nothing is bridged).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Obstacles {
    /// Cleaned (and, with `convexify`, merged and convex) polygons in the input's
    /// orientation (merged hulls: counter-clockwise in maths axes); an obstacle with
    /// holes keeps its rooms as interiors, its exterior counter-clockwise.
    pub polygons: Vec<Polygon>,
    /// The same polygons offset outward by the margin: what a path must avoid. The free
    /// rooms inside a band (a scene's holes, or pockets that overlapping bands close) are
    /// its interiors, clockwise in maths axes.
    pub inflated: Vec<Polygon>,
    /// For each polygon, the input obstacle indices it came from (sorted).
    pub sources: Vec<Vec<usize>>,
    /// For each polygon, the index of the banded polygon holding it (several obstacles
    /// share one when their bands touch or overlap without `convexify`).
    pub band_of: Vec<usize>,
    /// Whether every polygon is convex (true with `convexify`).
    pub convex: bool,
    /// The band width used (pixels).
    pub margin: f64,
    /// The first input obstacle whose outline crosses itself too often to be read
    /// ([`crate::stages::nonzero::MAX_SELF_CROSSINGS`]): the planner refuses the map.
    pub tangled: Option<usize>,
}

impl Obstacles {
    /// The banded polygons' rings as the visibility stage reads them (exteriors, then
    /// interiors: [`Holes::flatten`], which also says which are holes).
    pub fn rings(&self) -> Vec<Ring> {
        Holes::flatten(&self.inflated).0
    }
}

/// Drop repeated and collinear vertices (exact), keeping the input's orientation and
/// first vertex (so nodes are numbered as the user gave them, like the paper's D2 … D7).
/// Returns fewer than 3 points when nothing with area is left.
pub fn clean_polygon(poly: &[Point]) -> Ring {
    let mut pts: Vec<Point> = Vec::with_capacity(poly.len());
    for &p in poly {
        if pts.last() != Some(&p) {
            pts.push(p);
        }
    }
    while pts.len() > 1 && pts.first() == pts.last() {
        pts.pop();
    }
    // Remove collinear vertices until none is left (each pass is linear).
    loop {
        let n = pts.len();
        if n < 3 {
            return pts;
        }
        let keep: Vec<Point> = (0..n)
            .filter(|&i| {
                orient(pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]) != Orientation::Collinear
            })
            .map(|i| pts[i])
            .collect();
        if keep.len() == n {
            break;
        }
        pts = keep;
    }
    pts
}

/// The convex obstacle for one input polygon: the cleaned polygon itself when it is
/// already convex (keeping its vertex order), else its convex hull.
pub fn convexify_polygon(poly: &[Point]) -> Ring {
    let cleaned = clean_polygon(poly);
    let hull = if cleaned.len() == poly.len() {
        // Most inputs are convex already: their hull is then the polygon itself, so it
        // is read off (what the hull would give, in the same order) instead of sorted.
        hull_of_strictly_convex(&cleaned).unwrap_or_else(|| convex_hull(poly))
    } else {
        convex_hull(poly)
    };
    if cleaned.len() == hull.len() && hull.len() >= 3 {
        let (a, h) = (signed_area2(&cleaned).abs(), signed_area2(&hull));
        if (a - h).abs() <= 1e-12 * h.abs() {
            return cleaned;
        }
    }
    hull
}

/// When `p` (no repeated points) is strictly convex (every turn the same way, exactly,
/// and its edges turn once around), its convex hull exactly as [`convex_hull`] gives it:
/// counter-clockwise from the least point by (x, y). `None` otherwise.
fn hull_of_strictly_convex(p: &[Point]) -> Option<Ring> {
    let n = p.len();
    if n < 3 {
        return None;
    }
    let turn = orient(p[n - 1], p[0], p[1]);
    if turn == Orientation::Collinear
        || (1..n).any(|i| orient(p[i - 1], p[i], p[(i + 1) % n]) != turn)
    {
        return None;
    }
    // Every turn is under a half-turn, so the edge direction sweeps round monotonically
    // and its x component changes sign twice per full turn: twice means a simple polygon
    // (a star's edges turn round more than once). Float differences keep their sign.
    let dx: Vec<f64> = (0..n)
        .map(|i| p[(i + 1) % n].x - p[i].x)
        .filter(|&d| d != 0.0)
        .collect();
    let changes = (0..dx.len())
        .filter(|&i| (dx[i] > 0.0) != (dx[(i + 1) % dx.len()] > 0.0))
        .count();
    if changes != 2 {
        return None;
    }
    let mut h: Ring = if turn == Orientation::CounterClockwise {
        p.to_vec()
    } else {
        p.iter().rev().copied().collect()
    };
    let least = (0..n)
        .min_by(|&a, &b| h[a].x.total_cmp(&h[b].x).then(h[a].y.total_cmp(&h[b].y)))
        .unwrap_or(0);
    h.rotate_left(least);
    Some(h)
}

/// Build the obstacle model: clean, (convexify and merge until stable), band.
pub fn build_obstacles(input: &[Ring], convexify: bool, margin: f64) -> Obstacles {
    let c = cleaned(input, 0..input.len(), convexify, margin);
    if !convexify {
        let mut obs = concave_obstacles(c.polygons, c.sources, &c.rooms, margin, &c.whole);
        obs.tangled = c.tangled;
        return obs;
    }
    merge_convex(c.polygons, c.sources, margin, None)
}

/// [`build_obstacles`] of polygons whose holes are free rooms (a scene's obstacles). An
/// obstacle with holes is never
/// convexified (an enclosing wall is not its hull); the others are, with `convexify`,
/// and are merged among themselves as usual. Then every obstacle goes through the concave
/// model: a holed one's band is the union of its region (outer ring minus rooms), the
/// outward band of its outer ring and the inward band of each room's ring, so walls grow
/// into rooms, a door narrower than twice the margin closes and what is left of each room
/// is an interior of the band (see [`crate::stages::union`]). With margin 0 the band is
/// the outer ring with the rooms as its interiors. `polygons[i]` of a holed obstacle is
/// likewise its outer ring, counter-clockwise, with its rooms.
pub fn build_obstacles_with_holes(input: &[Polygon], convexify: bool, margin: f64) -> Obstacles {
    let rooms: Vec<Vec<Ring>> = (input.iter())
        .map(|p| {
            (p.interiors.iter())
                .map(|h| clean_polygon(h))
                .filter(|h| h.len() >= 3)
                .collect()
        })
        .collect();
    // The stage below works on the exteriors, with the rooms beside them.
    let input: Vec<Ring> = input.iter().map(|p| p.exterior.clone()).collect();
    let input = input.as_slice();
    let holed: Vec<usize> = (0..input.len())
        .filter(|&i| !rooms[i].is_empty() && clean_polygon(&input[i]).len() >= 3)
        .collect();
    if holed.is_empty() {
        return build_obstacles(input, convexify, margin);
    }
    let plain = (0..input.len()).filter(|i| !holed.contains(i));
    let c = cleaned(input, plain, convexify, margin);
    let (mut polygons, mut sources, mut polygon_rooms) = (c.polygons, c.sources, c.rooms);
    let mut whole = c.whole;
    if convexify {
        whole = Whole::default();
        let merged = merge_convex(polygons, sources, margin, None);
        polygons = merged.polygons.into_iter().map(|p| p.exterior).collect();
        sources = merged.sources;
        polygon_rooms = vec![Vec::new(); polygons.len()];
    }
    for i in holed {
        // The scene's checks keep a holed obstacle's outer ring simple.
        polygons.push(clean_polygon(&input[i]));
        sources.push(vec![i]);
        polygon_rooms.push(rooms[i].clone());
    }
    let mut obs = concave_obstacles(polygons, sources, &polygon_rooms, margin, &whole);
    obs.tangled = c.tangled;
    obs
}

/// The obstacle polygons [`cleaned`] keeps, with the input each came from and the rooms
/// inside it (from an outline that crosses itself).
struct Cleaned {
    polygons: Vec<Ring>,
    sources: Vec<Vec<usize>>,
    rooms: Vec<Vec<Ring>>,
    tangled: Option<usize>,
    /// For each polygon cut from an outline that crosses itself, that whole outline.
    whole: Whole,
}

/// For each polygon, the outline that crosses itself it was cut from (an index into
/// `outlines`), if any. Without a band the union takes the whole outline instead of its
/// regions: their cut points are rounded, and a rounded point is never exactly on another
/// obstacle's edge through the true crossing (slivers the union cannot chain).
#[derive(Default)]
struct Whole {
    of: Vec<Option<usize>>,
    outlines: Vec<Ring>,
}

/// The cleaned (with `convexify`: convex) polygons of the obstacles `which`, each with
/// its input index; walls without area are kept when a band will give them one. Without
/// `convexify` an outline that crosses itself becomes the regions it winds around
/// ([`crate::stages::nonzero`]), each with its rooms.
fn cleaned(
    input: &[Ring],
    which: impl Iterator<Item = usize>,
    convexify: bool,
    margin: f64,
) -> Cleaned {
    let mut out = Cleaned {
        polygons: Vec::new(),
        sources: Vec::new(),
        rooms: Vec::new(),
        tangled: None,
        whole: Whole::default(),
    };
    for i in which {
        let p = &input[i];
        if convexify {
            if let Some(c) = convex_piece(p, margin) {
                out.whole.of.push(None);
                out.polygons.push(c);
                out.sources.push(vec![i]);
                out.rooms.push(Vec::new());
            }
            continue;
        }
        let c = concave_outline(p);
        if c.len() >= 3 && !is_simple(&c) {
            match nonzero_regions(&c) {
                Reading::Simple => {}
                Reading::TooTangled => {
                    out.tangled.get_or_insert(i);
                }
                Reading::Regions(regions) => {
                    let w = out.whole.outlines.len();
                    out.whole.outlines.push(c.clone());
                    for r in regions {
                        let outer = clean_polygon(&r.exterior);
                        if outer.len() >= 3 {
                            out.polygons.push(outer);
                            out.whole.of.push(Some(w));
                            out.sources.push(vec![i]);
                            out.rooms.push(
                                r.interiors
                                    .iter()
                                    .map(|h| clean_polygon(h))
                                    .filter(|h| h.len() >= 3)
                                    .collect(),
                            );
                        }
                    }
                    continue;
                }
            }
        }
        if c.len() >= 3 || (c.len() == 2 && margin > 0.0) {
            out.whole.of.push(None);
            out.polygons.push(c);
            out.sources.push(vec![i]);
            out.rooms.push(Vec::new());
        }
    }
    out
}

/// One obstacle's cleaned outline as the concave model reads it (a wall with no area:
/// nothing to block without a band, a band around the segment with one: its hull).
fn concave_outline(p: &[Point]) -> Ring {
    let c = clean_polygon(p);
    if c.len() < 3 {
        return convex_hull(p);
    }
    c
}

/// The first of `input` (a scene's obstacles) whose outline the concave model refuses as
/// crossing itself too often: what [`build_obstacles_with_holes`] without `convexify`
/// says in [`Obstacles::tangled`], without building the rest (an obstacle with rooms keeps
/// a simple outer ring; only the others are read).
pub fn first_tangled(input: &[Polygon]) -> Option<usize> {
    input.iter().position(|p| {
        let c = concave_outline(&p.exterior);
        !walls_rooms(p)
            && c.len() >= 3
            && !is_simple(&c)
            && matches!(nonzero_regions(&c), Reading::TooTangled)
    })
}

/// Whether the stage reads `p` as walls round free rooms (its outer ring and a room keep
/// their area when cleaned): never convexified, banded by the concave model, so that a
/// stage with one is not [`Obstacles::convex`] even with `convexify`.
pub fn walls_rooms(p: &Polygon) -> bool {
    clean_polygon(&p.exterior).len() >= 3
        && (p.interiors.iter()).any(|h| clean_polygon(h).len() >= 3)
}

/// The convex model's polygon for one input obstacle: its hull, cleaned (a wall with no
/// area: the segment's hull), or none when it blocks nothing (no area and no band).
fn convex_piece(p: &[Point], margin: f64) -> Option<Ring> {
    let mut c = convexify_polygon(p);
    if c.len() < 3 {
        c = convex_hull(p);
    }
    (c.len() >= 3 || (c.len() == 2 && margin > 0.0)).then_some(c)
}

/// Each input obstacle's convex polygon and band as the convex model first makes them,
/// kept between builds ([`build_obstacles_kept`]) so that a drag bands only what it edited.
#[derive(Debug, Clone, Default)]
pub struct KeptPieces {
    margin: f64,
    input: Vec<Polygon>,
    pieces: Vec<Option<(Ring, Ring)>>,
    /// The concave model's groups of touching bands (`convexify: false`).
    concave: KeptConcave,
}

/// [`build_obstacles_with_holes`], the same obstacles, reusing `kept`'s polygon and band
/// for each input obstacle equal to the last build's at its index (same margin), and
/// keeping this build's for the next. Only the convex model without holes keeps pieces;
/// the concave model keeps its groups of touching bands instead ([`build_concave_kept`]);
/// convex scenes with holes build afresh.
pub fn build_obstacles_kept(
    input: &[Polygon],
    convexify: bool,
    margin: f64,
    kept: &mut KeptPieces,
) -> Obstacles {
    if !convexify {
        (kept.input, kept.pieces) = (Vec::new(), Vec::new());
        return build_concave_kept(input, margin, &mut kept.concave);
    }
    if input.iter().any(Polygon::has_holes) {
        *kept = KeptPieces::default();
        return build_obstacles_with_holes(input, convexify, margin);
    }
    let same_margin = kept.margin.to_bits() == margin.to_bits();
    let pieces: Vec<Option<(Ring, Ring)>> = (input.iter().enumerate())
        .map(|(i, p)| match kept.input.get(i) {
            // Taken, not copied: `kept` is replaced below.
            Some(q) if same_margin && q == p => kept.pieces[i].take(),
            _ => convex_piece(&p.exterior, margin).map(|c| {
                let band = inflate_convex(&c, margin);
                (c, band)
            }),
        })
        .collect();
    let (mut polygons, mut bands, mut sources) = (Vec::new(), Vec::new(), Vec::new());
    for (i, (c, band)) in pieces
        .iter()
        .enumerate()
        .filter_map(|(i, p)| Some((i, p.as_ref()?)))
    {
        polygons.push(c.clone());
        bands.push(band.clone());
        sources.push(vec![i]);
    }
    *kept = KeptPieces {
        margin,
        input: input.to_vec(),
        pieces,
        concave: KeptConcave::default(),
    };
    merge_convex(polygons, sources, margin, Some(bands))
}

/// The convex model: band the convex polygons (the first bands may be given), merge those
/// whose bands touch into the hull of their union, until stable.
fn merge_convex(
    mut polygons: Vec<Ring>,
    mut sources: Vec<Vec<usize>>,
    margin: f64,
    mut bands: Option<Vec<Ring>>,
) -> Obstacles {
    loop {
        let inflated: Vec<Ring> = bands
            .take()
            .unwrap_or_else(|| polygons.iter().map(|p| inflate_convex(p, margin)).collect());
        let groups = touching_groups(&inflated);
        if groups.iter().all(|g| g.len() == 1) {
            return Obstacles {
                band_of: (0..polygons.len()).collect(),
                polygons: polygons.into_iter().map(Polygon::from).collect(),
                inflated: inflated.into_iter().map(Polygon::from).collect(),
                sources,
                convex: true,
                margin,
                tangled: None,
            };
        }
        let mut next_polys = Vec::with_capacity(groups.len());
        let mut next_sources = Vec::with_capacity(groups.len());
        for g in groups {
            if g.len() == 1 {
                next_polys.push(std::mem::take(&mut polygons[g[0]]));
                next_sources.push(std::mem::take(&mut sources[g[0]]));
            } else {
                let pts: Vec<Point> = g
                    .iter()
                    .flat_map(|&i| polygons[i].iter().copied())
                    .collect();
                let mut src: Vec<usize> =
                    g.iter().flat_map(|&i| sources[i].iter().copied()).collect();
                crate::geom::sort_by_f64_key(&mut src, |&i| i as f64);
                next_polys.push(convex_hull(&pts));
                next_sources.push(src);
            }
        }
        polygons = next_polys;
        sources = next_sources;
    }
}

/// The concave model: each obstacle's band is its raw offset when that is a simple
/// polygon touching no other band; bands that overlap themselves, and groups of bands
/// that touch or overlap, are replaced by the union of their pieces
/// ([`band_pieces`], [`crate::stages::union::union_polygons`]), so they act as one. `rooms[i]` (empty, or one
/// list per polygon) are the hole rings of polygon i: such a polygon always takes the
/// union (see [`build_obstacles_with_holes`]).
fn concave_obstacles(
    polygons: Vec<Ring>,
    input_sources: Vec<Vec<usize>>,
    rooms: &[Vec<Ring>],
    margin: f64,
    whole: &Whole,
) -> Obstacles {
    let rooms_of = |i: usize| rooms.get(i).map_or(&[][..], |r| r.as_slice());
    let raw: Vec<Ring> = polygons.iter().map(|p| own_band(p, margin)).collect();
    let mut inflated = Vec::new();
    let mut sources = Vec::new();
    let mut band_of = vec![0; polygons.len()];
    // A band clear inside a holed obstacle's room does not touch that obstacle's region
    // (though it lies within its outer ring): furniture in a room stays its own obstacle,
    // out of the walls' union (which an edit of it then leaves alone).
    // Big bands (a map's wall outline) get an edge index, made the first time a pair asks:
    // a band touching many small ones is tested in the edges near each, not every pair of
    // edges (on a 1024-cell city map that was most of the obstacle stage).
    let indexes: Vec<std::cell::OnceCell<EdgeIndex>> = vec![Default::default(); raw.len()];
    let band = |i: usize| RingRef {
        ring: &raw[i],
        index: (raw[i].len() >= EDGE_INDEX_MIN)
            .then(|| indexes[i].get_or_init(|| EdgeIndex::new(&raw[i]))),
    };
    let touch =
        |i: usize, j: usize| bands_touch((band(i), rooms_of(i)), (band(j), rooms_of(j)), margin);
    for g in touching_groups_by(&raw, &touch) {
        if let [i] = g[..] {
            if rooms_of(i).is_empty()
                && is_simple(&raw[i])
                && (raw[i].len() == polygons[i].len() || is_simple(&polygons[i]))
            {
                band_of[i] = inflated.len();
                inflated.push(Polygon::from(raw[i].clone()));
                sources.push(input_sources[i].clone());
                continue;
            }
        }
        let mut pieces: Vec<Ring> = Vec::new();
        let mut holed: Vec<Polygon> = Vec::new();
        let mut taken: Vec<usize> = Vec::new();
        for &i in &g {
            if let Some(&Some(w)) = whole.of.get(i).filter(|_| margin == 0.0) {
                if !taken.contains(&w) {
                    taken.push(w);
                    pieces.push(whole.outlines[w].clone());
                }
                continue;
            }
            let mut band = band_pieces(&polygons[i], margin);
            if rooms_of(i).is_empty() {
                pieces.append(&mut band);
                continue;
            }
            // The region itself is one holed piece; its outer ring's strips and each
            // room's inward strips are ordinary pieces.
            holed.push(Polygon::new(band.swap_remove(0), rooms_of(i).to_vec()));
            pieces.append(&mut band);
            for r in rooms_of(i) {
                pieces.extend(hole_band_pieces(r, margin));
            }
        }
        let first = inflated.len();
        // Without a band the pieces are the user's polygons: their vertices stay exact.
        let mut merged = union_with_holes(&pieces, &holed, margin > 0.0);
        if merged.is_empty() {
            // Nothing came out (rounding broke every loop): keep the raw bands, which the
            // visibility stage reads by nonzero winding.
            merged = g.iter().map(|&i| Polygon::from(raw[i].clone())).collect();
        }
        let mut src: Vec<Vec<usize>> = vec![Vec::new(); merged.len()];
        for &i in &g {
            // The band holding this obstacle: the smallest one around its first vertex
            // (its region or a room's rim).
            let v = polygons[i][0];
            let around = |k: usize| {
                let (o, rooms) = (&merged[k].exterior, &merged[k].interiors);
                (on_boundary(v, o) || winding_number(v, o) != 0)
                    && !rooms
                        .iter()
                        .any(|r| !on_boundary(v, r) && winding_number(v, r) != 0)
            };
            let area = |k: usize| signed_area2(&merged[k].exterior);
            let k = (0..merged.len())
                .filter(|&k| around(k))
                .min_by(|&a, &b| area(a).total_cmp(&area(b)))
                .unwrap_or(0);
            band_of[i] = first + k;
            src[k].extend_from_slice(&input_sources[i]);
        }
        for (poly, mut s) in merged.into_iter().zip(src) {
            crate::geom::sort_by_f64_key(&mut s, |&i| i as f64);
            // Pieces of one self-crossing outline share their input.
            s.dedup();
            inflated.push(poly);
            sources.push(s);
        }
    }
    // A holed core is its outer ring, counter-clockwise, with its rooms.
    let polygons = (polygons.into_iter().enumerate())
        .map(|(i, p)| match rooms_of(i) {
            [] => Polygon::from(p),
            r => {
                let o = if signed_area2(&p) < 0.0 {
                    p.into_iter().rev().collect()
                } else {
                    p
                };
                Polygon::new(o, r.to_vec())
            }
        })
        .collect();
    Obstacles {
        polygons,
        inflated,
        sources,
        band_of,
        convex: false,
        margin,
        tangled: None,
    }
}

/// A cleaned polygon's own band, before any union (a wall without area: around the
/// segment). Bands that touch ([`bands_touch`]) are merged.
pub(crate) fn own_band(p: &[Point], margin: f64) -> Ring {
    if p.len() == 2 {
        inflate_convex(p, margin)
    } else {
        inflate_simple(p, margin)
    }
}

/// Whether two obstacles' own bands (each with the rooms of its obstacle) touch, so that
/// the concave model merges them: their closed regions meet, unless one lies clear inside
/// a room of the other.
fn bands_touch(a: (RingRef, &[Ring]), b: (RingRef, &[Ring]), margin: f64) -> bool {
    rings_touch(a.0, b.0)
        && !clear_inside_a_room(b.0.ring, a.1, margin)
        && !clear_inside_a_room(a.0.ring, b.1, margin)
}

/// Whether `band` (an obstacle's band) lies inside one of `rooms` farther from its ring
/// than the room's own inward band reaches: `margin`, and at the corners that stick into
/// the room the circumscribed steps, up to margin / cos(MITER_STEP / 2). At margin 0 the
/// test is exact (no shared point); with a band the reach carries a guard, so a near call
/// counts as touching (the union then decides).
fn clear_inside_a_room(band: &[Point], rooms: &[Ring], margin: f64) -> bool {
    let Some(&first) = band.first() else {
        return false;
    };
    let fb = Bbox::of(band);
    let reach = if margin > 0.0 {
        margin / (crate::stages::margin::MITER_STEP / 2.0).cos() * (1.0 + 1e-9) + 1e-9
    } else {
        0.0
    };
    let near = Bbox {
        min_x: fb.min_x - reach,
        min_y: fb.min_y - reach,
        max_x: fb.max_x + reach,
        max_y: fb.max_y + reach,
    };
    let n = band.len();
    rooms.iter().any(|r| {
        let m = r.len();
        let rb = Bbox::of(r);
        let clear_of_ring = || {
            (0..m).all(|e| {
                let (a, b) = (r[e], r[(e + 1) % m]);
                !near.overlaps(&Bbox::of(&[a, b]))
                    || (0..n).all(|t| {
                        let d = crate::geom::dist_segment_segment(a, b, band[t], band[(t + 1) % n]);
                        d > reach || (margin == 0.0 && d > 0.0)
                    })
            })
        };
        rb.min_x < fb.min_x
            && rb.min_y < fb.min_y
            && rb.max_x > fb.max_x
            && rb.max_y > fb.max_y
            && winding_number(first, r) != 0
            && clear_of_ring()
    })
}

/// Groups of convex polygons connected by touching (closed intersection), each group in
/// increasing index order, groups ordered by their first index. Sweep over x on bounding
/// boxes, so only nearby pairs are tested exactly.
pub fn touching_groups(polys: &[Ring]) -> Vec<Vec<usize>> {
    touching_groups_by(polys, &|i, j| convex_polygons_touch(&polys[i], &polys[j]))
}

/// [`touching_groups`] with the exact contact test given.
fn touching_groups_by(polys: &[Ring], touch: &dyn Fn(usize, usize) -> bool) -> Vec<Vec<usize>> {
    let n = polys.len();
    // The boxes in order of min_x, packed together: each box is compared with the later
    // ones until their min_x passes its max_x (the pairs that overlap in x), reading
    // consecutive memory. Groups are the connected components, so the order in which
    // pairs are found does not change them.
    let mut sorted: Vec<(Bbox, usize)> = polys.iter().map(|p| Bbox::of(p)).zip(0..n).collect();
    // (Stable by min_x: ties stay in index order.)
    crate::geom::sort_by_f64_key(&mut sorted, |a| a.0.min_x);
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for (s, (bi, i)) in sorted.iter().enumerate() {
        for (bj, j) in &sorted[s + 1..] {
            if bj.min_x > bi.max_x {
                break;
            }
            if bi.overlaps(bj) && touch(*i, *j) {
                let (ri, rj) = (find(&mut parent, *i), find(&mut parent, *j));
                if ri != rj {
                    parent[ri.max(rj)] = ri.min(rj);
                }
            }
        }
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut slot = vec![usize::MAX; n];
    for i in 0..n {
        let r = find(&mut parent, i);
        if slot[r] == usize::MAX {
            slot[r] = groups.len();
            groups.push(Vec::new());
        }
        groups[slot[r]].push(i);
    }
    groups
}

#[cfg(test)]
mod tests;
