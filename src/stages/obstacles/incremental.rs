//! The concave model's obstacle stage kept between builds (`convexify: false`, a drag):
//! an edit re-runs the bands and their union only for the obstacles it can change, the
//! connected component of each edited obstacle in the "bands touch" relation (the one
//! rule: obstacles whose bands touch merge), before and after the edit. Every other group
//! of touching bands, and every unedited obstacle's cleaned polygons and band, are the
//! last build's. The result equals [`build_obstacles_with_holes`]'s on the same input:
//! each group's union is made by the same function from the same pieces, and the groups
//! are put together in the order a fresh build makes them (by their first polygon).
//!
//! [`build_obstacles_with_holes`]: super::build_obstacles_with_holes

use super::{
    bands_touch, clean_polygon, cleaned, concave_obstacles, own_band, touching_groups_by,
    Obstacles, Whole,
};
use crate::geom::{Bbox, EdgeIndex, Polygon, Ring, RingRef, EDGE_INDEX_MIN};
use std::cell::OnceCell;

/// One input obstacle's cleaned polygons as the concave model reads them.
#[derive(Debug, Clone)]
struct Pieces {
    /// Its outer ring walls in free rooms (then it is one polygon, placed after the
    /// others, as [`super::build_obstacles_with_holes`] places it).
    holed: bool,
    polygons: Vec<Ring>,
    rooms: Vec<Vec<Ring>>,
    /// The outline crossing itself that the polygons were cut from, if so.
    whole: Option<Ring>,
    /// The outline crosses itself too often to be read.
    tangled: bool,
    /// Each polygon's own band, its box, and its edge index (big bands, made when asked).
    bands: Vec<Ring>,
    boxes: Vec<Bbox>,
    indexes: Vec<OnceCell<EdgeIndex>>,
}

impl Pieces {
    fn new(p: &Polygon, margin: f64) -> Pieces {
        let rooms: Vec<Ring> = (p.interiors.iter())
            .map(|h| clean_polygon(h))
            .filter(|h| h.len() >= 3)
            .collect();
        let outer = clean_polygon(&p.exterior);
        let mut out = if !rooms.is_empty() && outer.len() >= 3 {
            Pieces {
                holed: true,
                polygons: vec![outer],
                rooms: vec![rooms],
                whole: None,
                tangled: false,
                bands: Vec::new(),
                boxes: Vec::new(),
                indexes: Vec::new(),
            }
        } else {
            let c = cleaned(std::slice::from_ref(&p.exterior), 0..1, false, margin);
            Pieces {
                holed: false,
                whole: c.whole.outlines.into_iter().next(),
                polygons: c.polygons,
                rooms: c.rooms,
                tangled: c.tangled.is_some(),
                bands: Vec::new(),
                boxes: Vec::new(),
                indexes: Vec::new(),
            }
        };
        out.bands = out.polygons.iter().map(|q| own_band(q, margin)).collect();
        out.boxes = out.bands.iter().map(|b| Bbox::of(b)).collect();
        out.indexes = vec![OnceCell::new(); out.bands.len()];
        out
    }
}

/// What [`build_concave_kept`] keeps from the last build.
#[derive(Debug, Clone, Default)]
pub struct KeptConcave {
    margin: f64,
    input: Vec<Polygon>,
    pieces: Vec<Pieces>,
    /// The polygons in the fresh build's order: (input, piece) each.
    layout: Vec<(usize, usize)>,
    /// The groups of touching bands (polygon numbers in `layout`, increasing), each with
    /// its own stage; and each polygon's group.
    groups: Vec<(Vec<usize>, Obstacles)>,
    group_of: Vec<usize>,
}

/// The polygons in the order [`super::build_obstacles_with_holes`] makes them: the
/// obstacles without rooms first, then those with.
fn layout(pieces: &[Pieces]) -> Vec<(usize, usize)> {
    let of = |holed: bool| {
        (pieces.iter().enumerate())
            .filter(move |(_, p)| p.holed == holed)
            .flat_map(|(i, p)| (0..p.polygons.len()).map(move |k| (i, k)))
    };
    of(false).chain(of(true)).collect()
}

impl KeptConcave {
    fn piece(&self, n: usize) -> (&Pieces, usize) {
        let (i, k) = self.layout[n];
        (&self.pieces[i], k)
    }

    /// Whether the bands of polygons `a` and `b` touch (as the fresh build decides).
    fn touch(&self, a: usize, b: usize) -> bool {
        let side = |n: usize| {
            let (p, k) = self.piece(n);
            let band = &p.bands[k];
            let index = (band.len() >= EDGE_INDEX_MIN)
                .then(|| p.indexes[k].get_or_init(|| EdgeIndex::new(band)));
            let rooms = p.rooms.get(k).map_or(&[][..], |r| r.as_slice());
            (RingRef { ring: band, index }, rooms)
        };
        bands_touch(side(a), side(b), self.margin)
    }

    /// The stage of one group of touching bands (polygon numbers), by the fresh build's
    /// own function.
    fn group_stage(&self, members: &[usize]) -> Obstacles {
        let (mut polygons, mut sources, mut rooms) = (Vec::new(), Vec::new(), Vec::new());
        let mut whole = Whole::default();
        let mut outline_of: Vec<usize> = Vec::new();
        for &n in members {
            let (i, k) = self.layout[n];
            let p = &self.pieces[i];
            polygons.push(p.polygons[k].clone());
            sources.push(vec![i]);
            rooms.push(p.rooms.get(k).cloned().unwrap_or_default());
            whole.of.push(p.whole.as_ref().map(|w| {
                // One outline per input obstacle, numbered within the group.
                outline_of.iter().position(|&j| j == i).unwrap_or_else(|| {
                    outline_of.push(i);
                    whole.outlines.push(w.clone());
                    outline_of.len() - 1
                })
            }));
        }
        concave_obstacles(polygons, sources, &rooms, self.margin, &whole)
    }
}

/// [`super::build_obstacles_with_holes`] without `convexify`, keeping `kept`'s pieces and
/// groups for every obstacle the edit cannot change (see the module doc).
pub fn build_concave_kept(input: &[Polygon], margin: f64, kept: &mut KeptConcave) -> Obstacles {
    let same_frame = kept.margin.to_bits() == margin.to_bits() && kept.input.len() == input.len();
    let mut old_pieces = if same_frame {
        std::mem::take(&mut kept.pieces)
    } else {
        Vec::new()
    };
    let mut edited = Vec::new();
    let pieces: Vec<Pieces> = (input.iter().enumerate())
        .map(|(i, p)| match old_pieces.get_mut(i) {
            Some(old) if kept.input[i] == *p => std::mem::replace(old, Pieces::new_empty()),
            _ => {
                edited.push(i);
                Pieces::new(p, margin)
            }
        })
        .collect();
    let layout = layout(&pieces);
    let regroup_all = !same_frame || layout != kept.layout || kept.groups.is_empty();
    let old_groups = std::mem::take(&mut kept.groups);
    let old_group_of = std::mem::take(&mut kept.group_of);
    *kept = KeptConcave {
        margin,
        input: input.to_vec(),
        pieces,
        layout,
        groups: Vec::new(),
        group_of: Vec::new(),
    };
    let n = kept.layout.len();
    let mut groups: Vec<(Vec<usize>, Option<Obstacles>)> = Vec::new();
    if regroup_all {
        let all: Vec<usize> = (0..n).collect();
        groups = regroup(kept, &all);
    } else {
        // The edited polygons, their groups before, and every polygon whose band touches an
        // edited one's now, with its group: a union of whole groups, before and after.
        let edited_polygons: Vec<usize> = (0..n)
            .filter(|&m| edited.contains(&kept.layout[m].0))
            .collect();
        let mut redo = vec![false; old_groups.len()];
        for &e in &edited_polygons {
            redo[old_group_of[e]] = true;
            let (p, k) = kept.piece(e);
            let b = p.boxes[k];
            for m in 0..n {
                let (q, l) = kept.piece(m);
                if m != e && !redo[old_group_of[m]] && q.boxes[l].overlaps(&b) && kept.touch(e, m) {
                    redo[old_group_of[m]] = true;
                }
            }
        }
        let mut affected = Vec::new();
        for (g, (members, stage)) in old_groups.into_iter().enumerate() {
            if redo[g] {
                affected.extend(members);
            } else {
                groups.push((members, Some(stage)));
            }
        }
        affected.sort_unstable();
        groups.extend(regroup(kept, &affected));
    }
    for (members, stage) in groups.iter_mut() {
        if stage.is_none() {
            *stage = Some(kept.group_stage(members));
        }
    }
    // The fresh build's order: groups by their first polygon.
    // (The one f64-key sort: a `sort_by_key` here was a whole copy of a stable sort.)
    crate::geom::sort_by_f64_key(&mut groups, |(members, _)| members[0] as f64);
    let groups: Vec<(Vec<usize>, Obstacles)> = (groups.into_iter())
        .map(|(m, s)| (m, s.unwrap_or_default()))
        .collect();
    let out = assemble(kept, &groups);
    kept.group_of = vec![0; n];
    for (g, (members, _)) in groups.iter().enumerate() {
        members.iter().for_each(|&m| kept.group_of[m] = g);
    }
    kept.groups = groups;
    out
}

impl Pieces {
    /// A placeholder for pieces moved out (never read).
    fn new_empty() -> Pieces {
        Pieces {
            holed: false,
            polygons: Vec::new(),
            rooms: Vec::new(),
            whole: None,
            tangled: false,
            bands: Vec::new(),
            boxes: Vec::new(),
            indexes: Vec::new(),
        }
    }
}

/// The groups of touching bands among polygons `which` (increasing), stages not made yet.
fn regroup(kept: &KeptConcave, which: &[usize]) -> Vec<(Vec<usize>, Option<Obstacles>)> {
    let bands: Vec<Ring> = (which.iter())
        .map(|&m| {
            let (p, k) = kept.piece(m);
            p.bands[k].clone()
        })
        .collect();
    let touch = |a: usize, b: usize| kept.touch(which[a], which[b]);
    touching_groups_by(&bands, &touch)
        .into_iter()
        .map(|g| (g.into_iter().map(|a| which[a]).collect(), None))
        .collect()
}

/// The whole stage from its groups' stages (in the fresh build's order).
fn assemble(kept: &KeptConcave, groups: &[(Vec<usize>, Obstacles)]) -> Obstacles {
    let n = kept.layout.len();
    let mut out = Obstacles {
        polygons: vec![Polygon::default(); n],
        band_of: vec![0; n],
        convex: false,
        margin: kept.margin,
        ..Default::default()
    };
    for (members, stage) in groups {
        let first = out.inflated.len();
        for (local, &m) in members.iter().enumerate() {
            out.polygons[m] = stage.polygons[local].clone();
            out.band_of[m] = first + stage.band_of[local];
        }
        out.inflated.extend(stage.inflated.iter().cloned());
        out.sources.extend(stage.sources.iter().cloned());
    }
    // The first obstacle without rooms that is too tangled (a fresh build's `cleaned`).
    out.tangled = (kept.pieces.iter()).position(|p| !p.holed && p.tangled);
    out
}
