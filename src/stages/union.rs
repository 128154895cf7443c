//! The union of overlapping or touching polygons as simple polygons the visibility stage
//! can plan around (used for concave obstacles and their safety bands, `convexify: false`).
//!
//! This is where the planner's one rule for touching lives (README, "Touching is closed"):
//! obstacles that share an edge or a point are one blocked region; an edge they share is
//! inside it, and no path passes a pinch point from one free sector into another.
//!
//! The pieces' edges are split where they meet (crossing points computed once per pair of
//! lines, so every edge along one line shares them; touching and collinear contacts are
//! exact), and each piece of edge is kept when exactly one of its sides is covered: the
//! union's boundary, turned so the region is on its left. A piece may be an outline that
//! crosses itself (read by nonzero winding: its own winding decides the sides of its
//! edges). The pieces are chained into loops, turning at each vertex into the same free
//! sector, so two obstacles touching at a point give one loop through that point twice.
//!
//! Crossings of two outlines are reflex vertices of the union and cannot be represented
//! exactly; each is rounded to a grid point inside *both* pieces (see `inward`), never
//! out of the union, so every point of the pieces' outer edges (a start placed on the
//! merged outline) stays outside the union polygon. Without a band the pieces' own
//! vertices are kept exactly ([`union_polygons_with`]), and a boundary piece that ends at
//! a rounded crossing gets a stub a millionth long onto the union's side of its edge
//! (`push_piece`), so an end on the edge stays on the outline whichever way the crossing
//! was rounded (a bow-tie's crossing cannot lie inside both its lobes).
//!
//! Two things the visibility stage cannot read from such loops are then made explicit:
//!
//! * **Pinch points.** Where the union touches itself at a point (two obstacles corner to
//!   corner, a band closing a gap exactly), a path could pass through the point. Every
//!   free sector at such a point but one is closed by a tiny triangle at its apex (the
//!   sector is narrower than 180°, so no shortest path bends in it; the cut points are
//!   rounded onto the union's side, so the rest of the cut edges stays on the outline): the
//!   union then meets the point once and no path passes through it. The one kept is the
//!   sector an end placed at the point stands in ([`crate::geom::pinch_sector`]: the
//!   widest, equal ones by a fixed order, decided exactly; the mesh of the scene's own
//!   rings applies the same rule to its ends). A path may still bend at the point inside
//!   it.
//! * **Holes.** A free region enclosed by the union (a room walled in by obstacles) is
//!   kept free: it is an interior ring of the polygon around it ([`Polygon`]), clockwise,
//!   never joined to the exterior by a bridge (the visibility stage reads rings with
//!   holes: [`crate::geom::Holes`]).
//!
//! ```
//! use turnpath::geom::pt;
//! use turnpath::stages::union::union_polygons;
//! // Two squares sharing an edge: one rectangle.
//! let a = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
//! let b = vec![pt(1.0, 0.0), pt(2.0, 0.0), pt(2.0, 1.0), pt(1.0, 1.0)];
//! let u = union_polygons(&[a, b]);
//! assert_eq!(u.len(), 1);
//! assert_eq!(u[0].exterior.len(), 4);
//! assert!(u[0].interiors.is_empty());
//! ```

use crate::geom::{
    line_intersection, on_boundary, on_segment, orient, pinch_sector, segments_cross_properly,
    signed_area2, winding_number, Bbox, Orientation, Point, Polygon, Ring,
};
use std::collections::HashMap;

mod holes;
use holes::assemble;

/// Fraction of an edge that a pinch cut takes.
const CUT: f64 = 1e-6;

struct Edge {
    a: Point,
    b: Point,
    piece: usize,
}

/// Boundary piece of the union: `a → b`, region on the left, from input edge `parent`.
#[derive(Clone, Copy)]
struct Seg {
    a: Point,
    b: Point,
    parent: usize,
}

fn key(p: Point) -> (u64, u64) {
    // +0.0 and −0.0 are one point.
    ((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits())
}

fn ccw(p: &[Point]) -> Ring {
    if signed_area2(p) < 0.0 {
        p.iter().rev().copied().collect()
    } else {
        p.to_vec()
    }
}

/// Angle of `v` in [0, 2π).
fn angle(v: crate::geom::Vector) -> f64 {
    let a = v.y.atan2(v.x);
    if a < 0.0 {
        a + std::f64::consts::TAU
    } else {
        a
    }
}

/// Counter-clockwise turn from direction angle `from` to `to`, in (0, 2π].
fn ccw_turn(from: f64, to: f64) -> f64 {
    let mut d = to - from;
    while d <= 0.0 {
        d += std::f64::consts::TAU;
    }
    while d > std::f64::consts::TAU {
        d -= std::f64::consts::TAU;
    }
    d
}

/// The union of the closed regions of `pieces` (each a simple polygon of either
/// orientation, read by nonzero winding) as polygons with holes, one per connected part:
/// exteriors counter-clockwise (maths axes), the free rooms they enclose their interiors,
/// clockwise (see the module doc). Touching pieces come out as one polygon.
pub fn union_polygons(pieces: &[Ring]) -> Vec<Polygon> {
    union_with_holes(pieces, &[], true)
}

/// [`union_polygons`]; with `snap_vertices` false the pieces' own vertices are kept
/// exactly (right for polygons given by the user: a start on one of their vertices or
/// edges must stay on the union's outline), and only computed crossings are rounded.
pub fn union_polygons_with(pieces: &[Ring], snap_vertices: bool) -> Vec<Polygon> {
    union_with_holes(pieces, &[], snap_vertices)
}

/// [`union_polygons_with`] of `pieces` and of `holed` regions: each an outer ring with hole
/// rings strictly inside it (a wall around free rooms; rings of either orientation, not
/// touching one another). A holed region covers what its outer ring covers but its holes,
/// so its rooms stay free (interiors of the result) unless other pieces cover them.
pub fn union_with_holes(pieces: &[Ring], holed: &[Polygon], snap_vertices: bool) -> Vec<Polygon> {
    let cell = snap_cell(pieces, holed);
    let rings_of = piece_rings(pieces, holed, snap_vertices, cell);
    let mut edges: Vec<Edge> = Vec::new();
    for (k, rings) in rings_of.iter().enumerate() {
        for p in rings {
            let n = p.len();
            for i in 0..n {
                let (a, b) = (p[i], p[(i + 1) % n]);
                if a != b {
                    edges.push(Edge { a, b, piece: k });
                }
            }
        }
    }
    let (splits, collinear) = split_points(&edges, cell);
    let segs = boundary_segments(&edges, splits, &collinear, &rings_of, !snap_vertices);
    let loops = chain(&segs);
    let loops = cut_pinches(loops, &edges);
    assemble(loops)
}

/// The snapping grid: about 2⁻⁴² of the scene's size. The bands' corner steps land a few
/// ulps off the strips they meet, and snapping makes such near-contacts exact (it moves
/// nothing by more than a 10¹²th of the scene).
fn snap_cell(pieces: &[Ring], holed: &[Polygon]) -> f64 {
    let big = pieces
        .iter()
        .flatten()
        .chain(holed.iter().flat_map(|p| p.rings().flatten()))
        .map(|q| q.x.abs().max(q.y.abs()))
        .fold(1.0, f64::max);
    2f64.powi(big.log2().ceil() as i32 - 42)
}

/// `q` on the snapping grid of `cell`.
fn snap(q: Point, cell: f64) -> Point {
    Point::new((q.x / cell).round() * cell, (q.y / cell).round() * cell)
}

/// Each piece as its rings: the outer one counter-clockwise, holes clockwise, so the
/// region is on the left of every edge. Rings are snapped (when `snap_vertices`), and
/// ones left with fewer than 3 vertices or no area are dropped.
fn piece_rings(
    pieces: &[Ring],
    holed: &[Polygon],
    snap_vertices: bool,
    cell: f64,
) -> Vec<Vec<Ring>> {
    let snapped = |p: &Ring| -> Option<Ring> {
        let mut v: Ring = if snap_vertices {
            p.iter().map(|&q| snap(q, cell)).collect()
        } else {
            p.clone()
        };
        v.dedup();
        while v.len() > 1 && v.first() == v.last() {
            v.pop();
        }
        // (An outline that crosses itself may have lobes whose areas cancel: it is kept
        // when its vertices are not all on one line.)
        let flat = v.len() < 3
            || v.iter()
                .all(|&q| orient(v[0], v[1], q) == Orientation::Collinear);
        (!flat).then_some(v)
    };
    let mut rings_of: Vec<Vec<Ring>> = pieces
        .iter()
        .filter_map(|p| snapped(p).map(|p| vec![ccw(&p)]))
        .collect();
    for p in holed {
        if let Some(o) = snapped(&p.exterior) {
            let mut rings = vec![ccw(&o)];
            for h in p.interiors.iter().filter_map(&snapped) {
                let mut h = ccw(&h);
                h.reverse();
                rings.push(h);
            }
            rings_of.push(rings);
        }
    }
    rings_of
}

/// Split points along each edge (crossings, snapped inward, and touching ends), and each
/// edge's collinear overlapping partners: a sweep over the edges' boxes by x.
fn split_points(edges: &[Edge], cell: f64) -> (Vec<Vec<Point>>, Vec<Vec<usize>>) {
    let m = edges.len();
    let mut splits: Vec<Vec<Point>> = vec![Vec::new(); m];
    let mut collinear: Vec<Vec<usize>> = vec![Vec::new(); m];
    let eb: Vec<Bbox> = edges.iter().map(|e| Bbox::of(&[e.a, e.b])).collect();
    let mut crossing: Vec<(usize, usize)> = Vec::new();
    crate::geom::overlapping_pairs(&eb, &mut |i, j| {
        let (a, b, c, d) = (edges[i].a, edges[i].b, edges[j].a, edges[j].b);
        if segments_cross_properly(a, b, c, d) {
            crossing.push((i, j));
            return true;
        }
        let col =
            orient(a, b, c) == Orientation::Collinear && orient(a, b, d) == Orientation::Collinear;
        let mut touch = false;
        for (p, e) in [(c, i), (d, i), (a, j), (b, j)] {
            if on_segment(p, edges[e].a, edges[e].b) {
                splits[e].push(p);
                touch = true;
            }
        }
        if col && touch {
            collinear[i].push(j);
            collinear[j].push(i);
        }
        true
    });
    // Edges along one line (two obstacles' shared edge) cross a third edge at one point,
    // rounded once: split at different roundings, the shared edge's copies would not
    // cancel.
    // Three lines through one point cross pairwise at roundings a cell or two apart: the
    // crossings within a few cells of one another are one point, or the loops through
    // them would not close.
    let line = lines(&collinear);
    let mut at: HashMap<(usize, usize), Point> = HashMap::new();
    let near = 8.0 * cell;
    let mut placed: HashMap<(i64, i64), Vec<Point>> = HashMap::new();
    let mut one_of = |x: Point| {
        let c = ((x.x / near).floor() as i64, (x.y / near).floor() as i64);
        for (dx, dy) in (-1..=1).flat_map(|dx| (-1..=1).map(move |dy| (dx, dy))) {
            if let Some(ps) = placed.get(&(c.0 + dx, c.1 + dy)) {
                if let Some(&p) = ps
                    .iter()
                    .find(|p| (p.x - x.x).abs() <= near && (p.y - x.y).abs() <= near)
                {
                    return p;
                }
            }
        }
        placed.entry(c).or_default().push(x);
        x
    };
    for (i, j) in crossing {
        let (a, b, c, d) = (edges[i].a, edges[i].b, edges[j].a, edges[j].b);
        let k = (line[i].min(line[j]), line[i].max(line[j]));
        let x = match at.get(&k) {
            Some(&x) => Some(x),
            None => line_intersection(a, b, c, d).map(|x| {
                let x = one_of(inward(snap(x, cell), cell, (a, b), (c, d)));
                at.insert(k, x);
                x
            }),
        };
        if let Some(x) = x {
            splits[i].push(x);
            splits[j].push(x);
        }
    }
    (splits, collinear)
}

/// For each edge, the least edge along the same line through collinear contacts.
fn lines(collinear: &[Vec<usize>]) -> Vec<usize> {
    let mut line: Vec<usize> = (0..collinear.len()).collect();
    for i in 0..collinear.len() {
        if line[i] != i {
            continue;
        }
        let mut stack = vec![i];
        while let Some(u) = stack.pop() {
            for &v in &collinear[u] {
                if line[v] == v && v != i {
                    line[v] = i;
                    stack.push(v);
                }
            }
        }
    }
    line
}

/// Cut every edge at its split points and keep the pieces on the union's boundary: those
/// whose midpoint no other piece covers (and, along a shared edge, one copy only).
fn boundary_segments(
    edges: &[Edge],
    mut splits: Vec<Vec<Point>>,
    collinear: &[Vec<usize>],
    rings_of: &[Vec<Ring>],
    exact_edges: bool,
) -> Vec<Seg> {
    let boxes: Vec<Bbox> = rings_of.iter().map(|r| Bbox::of(&r[0])).collect();
    let crossed: Vec<bool> = rings_of
        .iter()
        .map(|r| r.len() == 1 && !crate::geom::is_simple(&r[0]))
        .collect();
    let mut segs: Vec<Seg> = Vec::new();
    for (i, e) in edges.iter().enumerate() {
        let d = e.b - e.a;
        let len2 = d.norm_squared();
        let mut pts = std::mem::take(&mut splits[i]);
        pts.push(e.a);
        pts.push(e.b);
        crate::geom::sort_by_f64_key(&mut pts, |p| (p - e.a).dot(&d));
        pts.dedup();
        for w in pts.windows(2) {
            let (p, q) = (w[0], w[1]);
            if p == q {
                continue;
            }
            let mid = p + (q - p) * 0.5;
            // Which sides of p → q a piece with an edge along it covers: a simple one
            // its edge's left, one whose outline crosses itself by its winding there.
            let sides = |f: &Edge| {
                if crossed[f.piece] {
                    own_sides(p, q, &rings_of[f.piece])
                } else {
                    let same = (f.b - f.a).dot(&d) > 0.0;
                    (same, !same)
                }
            };
            let (own_left, own_right) = sides(e);
            let (mut left, mut right) = (own_left, own_right);
            // Edges along this piece of edge (another obstacle's shared edge): their
            // sides are known exactly (a rounded midpoint may fall either side of them).
            let mut along: Vec<(usize, bool, bool)> = Vec::new();
            for &j in &collinear[i] {
                let f = &edges[j];
                let t = (mid - e.a).dot(&d) / len2;
                let (ta, tb) = ((f.a - e.a).dot(&d) / len2, (f.b - e.a).dot(&d) / len2);
                if t <= ta.min(tb) || t >= ta.max(tb) {
                    continue;
                }
                let (l, r) = sides(f);
                (left, right) = (left || l, right || r);
                along.push((j, l, r));
            }
            // A boundary piece, kept once: by the least edge along it whose own piece
            // covers the region's side.
            if left == right
                || own_left == own_right
                || own_left != left
                || along
                    .iter()
                    .any(|&(j, l, r)| j < i && if left { l } else { r })
            {
                continue;
            }
            let covered = rings_of.iter().enumerate().any(|(k, rings)| {
                let bx = &boxes[k];
                k != e.piece
                    && !along.iter().any(|&(j, ..)| edges[j].piece == k)
                    && mid.x >= bx.min_x
                    && mid.x <= bx.max_x
                    && mid.y >= bx.min_y
                    && mid.y <= bx.max_y
                    && !rings.iter().any(|r| on_boundary(mid, r))
                    && rings.iter().map(|r| winding_number(mid, r)).sum::<i32>() != 0
            });
            if !covered {
                let (a, b) = if left { (p, q) } else { (q, p) };
                let line = if left { (e.a, e.b) } else { (e.b, e.a) };
                push_piece(&mut segs, Seg { a, b, parent: i }, line, exact_edges);
            }
        }
    }
    segs
}

/// Push boundary piece `s` of the edge `line` (oriented as `s`, region on the left). With
/// `exact_edges` (the user's polygons), an end of `s` that is a rounded crossing off the
/// edge's line gets a stub to a point a millionth along the piece, rounded onto the
/// union's side of the line: the piece then runs along the line or inside it, so an end
/// placed on the edge stays on the outline (whichever side the rounding went).
fn push_piece(segs: &mut Vec<Seg>, s: Seg, line: (Point, Point), exact_edges: bool) {
    let off = |x: Point| exact_edges && orient(line.0, line.1, x) != Orientation::Collinear;
    let stub = |from: Point, to: Point| not_outside(from + (to - from) * CUT, line.0, line.1);
    let (mut a, b) = (s.a, s.b);
    let unique = |segs: &Vec<Seg>| usize::MAX - segs.len();
    if off(a) {
        let m = stub(a, b);
        if m != a && m != b {
            segs.push(Seg {
                a,
                b: m,
                parent: unique(segs),
            });
            a = m;
        }
    }
    if off(b) {
        let m = stub(b, a);
        if m != a && m != b {
            segs.push(Seg {
                a,
                b: m,
                parent: s.parent,
            });
            segs.push(Seg {
                a: m,
                b,
                parent: unique(segs),
            });
            return;
        }
    }
    segs.push(Seg {
        a,
        b,
        parent: s.parent,
    });
}

/// Whether the region of `rings` (nonzero winding) lies left and right of the piece
/// `p → q` of one of its edges: tested a little way off the piece's midpoint (no other
/// edge comes near it there: every crossing and contact is a split point).
fn own_sides(p: Point, q: Point, rings: &[Ring]) -> (bool, bool) {
    let d = q - p;
    let off = crate::geom::Vector::new(-d.y, d.x) * 1e-7;
    let mid = p + d * 0.5;
    let covers = |x: Point| rings.iter().map(|r| winding_number(x, r)).sum::<i32>() != 0;
    (covers(mid + off), covers(mid - off))
}

/// A grid point near the crossing `x` of edges `e` and `f` (both with their piece on the
/// left) that lies in the closed quadrant inside *both* pieces, when one is within a few
/// cells. The crossing is a reflex vertex of the union; rounding it into the union (never
/// out of it) keeps every point of the two edges' outer parts outside the union polygon,
/// so a start or goal placed on the merged outline stays plannable. `x` itself when no
/// such point is near (edges so nearly parallel that the quadrant is thinner than a cell).
fn inward(x: Point, cell: f64, e: (Point, Point), f: (Point, Point)) -> Point {
    let ok = |q: Point| {
        orient(e.0, e.1, q) != Orientation::Clockwise
            && orient(f.0, f.1, q) != Orientation::Clockwise
    };
    if ok(x) {
        return x;
    }
    // Step into the quadrant along the sum of the two inward normals, then look around.
    let n = |(a, b): (Point, Point)| {
        let d = b - a;
        crate::geom::Vector::new(-d.y, d.x) / d.norm()
    };
    let dir = n(e) + n(f);
    let dir = if dir.norm() > 0.0 {
        dir / dir.norm()
    } else {
        n(e)
    };
    for k in 1..=16 {
        let c = x + dir * (cell * k as f64);
        let c = Point::new((c.x / cell).round() * cell, (c.y / cell).round() * cell);
        for (dx, dy) in [(0.0, 0.0), (1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
            let q = Point::new(c.x + dx * cell, c.y + dy * cell);
            if ok(q) {
                return q;
            }
        }
    }
    x
}

/// Chain boundary pieces into loops: at each vertex, leave by the first outgoing piece
/// counter-clockwise from the way in (so the free sector on the right stays the same).
fn chain(segs: &[Seg]) -> Vec<Vec<Seg>> {
    let mut out_of: HashMap<(u64, u64), Vec<usize>> = HashMap::new();
    for (i, s) in segs.iter().enumerate() {
        out_of.entry(key(s.a)).or_default().push(i);
    }
    let mut used = vec![false; segs.len()];
    let mut loops = Vec::new();
    for first in 0..segs.len() {
        if used[first] {
            continue;
        }
        let mut lp = Vec::new();
        let mut cur = first;
        loop {
            used[cur] = true;
            lp.push(segs[cur]);
            let s = segs[cur];
            let back = angle(s.a - s.b);
            let next = out_of.get(&key(s.b)).and_then(|c| {
                c.iter()
                    .copied()
                    .filter(|&j| !used[j] || j == first)
                    .min_by(|&x, &y| {
                        ccw_turn(back, angle(segs[x].b - segs[x].a))
                            .total_cmp(&ccw_turn(back, angle(segs[y].b - segs[y].a)))
                    })
            });
            match next {
                Some(j) if j == first => break,
                Some(j) => cur = j,
                None => break, // open chain (rounding): dropped below
            }
        }
        if lp.len() >= 3 && lp.last().map(|s| s.b) == Some(lp[0].a) {
            loops.push(lp);
        }
    }
    loops
}

/// Loops as vertex lists, straight runs of one input edge joined, pinch points cut
/// (`edges`: the input edges the pieces' `parent`s name).
fn cut_pinches(loops: Vec<Vec<Seg>>, edges: &[Edge]) -> Vec<Ring> {
    // Vertices: a piece's start, unless it continues the same input edge as the one before.
    let mut polys: Vec<Vec<Point>> = Vec::new();
    let mut visits: HashMap<(u64, u64), usize> = HashMap::new();
    for lp in &loops {
        for s in lp {
            *visits.entry(key(s.a)).or_default() += 1;
        }
    }
    // The ray from `x` along the input edge that piece `s` runs on, towards `to`: as a
    // point on it, the edge's far end (exact: the piece's own end may be a rounded
    // crossing or a stub's); the piece's end when it is on no input edge through `x`.
    let ray = |s: &Seg, x: Point, to: Point| match edges.get(s.parent) {
        Some(e) if on_segment(x, e.a, e.b) => {
            if (e.b - e.a).dot(&(to - x)) > 0.0 {
                e.b
            } else {
                e.a
            }
        }
        _ => to,
    };
    // Per polygon, each pinch vertex's free sector ([`pinch_sector`]'s form: counter-
    // clockwise from the ray back along the way in to the ray along the way out).
    let mut sectors: Vec<Vec<Option<[Point; 2]>>> = Vec::new();
    for lp in &loops {
        let n = lp.len();
        let mut poly = Vec::with_capacity(n);
        let mut pinched = Vec::with_capacity(n);
        for i in 0..n {
            let prev = lp[(i + n - 1) % n];
            let s = lp[i];
            let seen = visits[&key(s.a)];
            if prev.parent == s.parent && seen == 1 {
                continue;
            }
            poly.push(s.a);
            pinched.push((seen > 1).then(|| [ray(&prev, s.a, prev.a), ray(&s, s.a, s.b)]));
        }
        // Vertices where the boundary runs straight on (two inputs' collinear edges).
        let k = poly.len();
        let straight: Vec<bool> = (0..k)
            .map(|i| {
                let (p, v, q) = (poly[(i + k - 1) % k], poly[i], poly[(i + 1) % k]);
                visits[&key(v)] == 1
                    && orient(p, v, q) == Orientation::Collinear
                    && (v - p).dot(&(q - v)) > 0.0
            })
            .collect();
        let poly: Ring = (0..k).filter(|&i| !straight[i]).map(|i| poly[i]).collect();
        if poly.len() >= 3 {
            polys.push(poly);
            sectors.push(
                (0..k)
                    .filter(|&i| !straight[i])
                    .map(|i| pinched[i])
                    .collect(),
            );
        }
    }
    // For each pinch point, every visit but the one whose free sector an end there stands
    // in (the widest, ties by a fixed order: the one rule, `pinch_sector`) is cut.
    // Per point: (polygon, vertex, free sector) of each visit.
    type Visits = Vec<(usize, usize, [Point; 2])>;
    let mut at: HashMap<(u64, u64), (Point, Visits)> = HashMap::new();
    for (li, p) in polys.iter().enumerate() {
        for (i, sector) in sectors[li].iter().enumerate() {
            if let Some(sector) = *sector {
                let x = p[i];
                let entry = at.entry(key(x)).or_insert_with(|| (x, Vec::new()));
                entry.1.push((li, i, sector));
            }
        }
    }
    let mut cuts: Vec<Vec<usize>> = vec![Vec::new(); polys.len()];
    for (_, (x, v)) in at {
        if v.len() < 2 {
            continue;
        }
        let sectors: Vec<[Point; 2]> = v.iter().map(|s| s.2).collect();
        let kept = pinch_sector(x, &sectors);
        for (k, &(li, i, _)) in v.iter().enumerate() {
            if Some(k) != kept {
                cuts[li].push(i);
            }
        }
    }
    polys
        .into_iter()
        .zip(cuts)
        .map(|(p, c)| {
            if c.is_empty() {
                return p;
            }
            let n = p.len();
            let mut out = Vec::with_capacity(n + c.len());
            for i in 0..n {
                if !c.contains(&i) {
                    out.push(p[i]);
                    continue;
                }
                let (pin, x, pout) = (p[(i + n - 1) % n], p[i], p[(i + 1) % n]);
                let e = CUT * (pin - x).norm().min((pout - x).norm());
                // Rounded onto the union's side of the edges they cut, so the rest of
                // those edges (where an end may sit) stays on the outline.
                out.push(not_outside(x + (pin - x).normalize() * e, pin, x));
                out.push(not_outside(x + (pout - x).normalize() * e, x, pout));
            }
            out
        })
        .collect()
}

/// `p` (a rounded point on edge `u → v`, region on the left), moved by a few ulps to
/// the left if rounding put it on the right (free) side of the edge's line.
fn not_outside(p: Point, u: Point, v: Point) -> Point {
    if orient(u, v, p) != Orientation::Clockwise {
        return p;
    }
    let d = v - u;
    let left = crate::geom::Vector::new(-d.y, d.x) / d.norm();
    let ulp = p.x.abs().max(p.y.abs()).max(f64::MIN_POSITIVE) * f64::EPSILON;
    let mut step = ulp;
    for _ in 0..60 {
        let q = p + left * step;
        if orient(u, v, q) != Orientation::Clockwise {
            return q;
        }
        step *= 2.0;
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Ring {
        vec![pt(x0, y0), pt(x1, y0), pt(x1, y1), pt(x0, y1)]
    }

    fn area(ps: &[Polygon]) -> f64 {
        ps.iter()
            .flat_map(Polygon::rings)
            .map(|p| signed_area2(p) / 2.0)
            .sum()
    }

    #[test]
    fn overlapping_squares_make_one_polygon_of_their_area() {
        let u = union_polygons(&[rect(0.0, 0.0, 2.0, 2.0), rect(1.0, 1.0, 3.0, 3.0)]);
        assert_eq!(u.len(), 1);
        assert_eq!(u[0].exterior.len(), 8);
        assert!((area(&u) - 7.0).abs() < 1e-12);
    }

    #[test]
    fn corner_touch_is_closed_on_the_narrow_side() {
        let u = union_polygons(&[rect(0.0, 0.0, 1.0, 1.0), rect(1.0, 1.0, 2.0, 2.0)]);
        assert_eq!(u.len(), 1);
        // The touching point is visited once; one 90° sector got a tiny triangle.
        let x = pt(1.0, 1.0);
        assert_eq!(u[0].exterior.iter().filter(|&&q| q == x).count(), 1);
        assert_eq!(u[0].exterior.len(), 9);
        assert!((area(&u) - 2.0).abs() < 1e-9);
    }

    #[test]
    fn an_outline_crossing_itself_is_one_piece_even_when_its_lobes_cancel() {
        // A bow-tie whose two lobes have equal areas (signed area 0) and a square sharing
        // an edge with one lobe: one polygon; the shared edge is inside it.
        let bowtie = vec![pt(0.0, 0.0), pt(2.0, 2.0), pt(2.0, 0.0), pt(0.0, 2.0)];
        let sq = rect(2.0, 0.0, 3.0, 2.0);
        let u = union_polygons_with(&[bowtie, sq], false);
        assert_eq!(u.len(), 1, "{u:?}");
        assert!((area(&u) - 4.0).abs() < 1e-9, "{}", area(&u));
        let p = &u[0].exterior;
        assert!(!on_boundary(pt(2.0, 1.0), p) && winding_number(pt(2.0, 1.0), p) != 0);
        // The lobes meet at (1, 1) once (a pinch, closed on its narrow side).
        assert_eq!(p.iter().filter(|&&q| q == pt(1.0, 1.0)).count(), 1);
    }

    #[test]
    fn three_edges_through_one_crossing_meet_at_one_point() {
        // Two bow-ties whose crossings lie on a third edge (through (13/3, 13/3)): the
        // three pairwise roundings are one point, so the loop closes.
        let q = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| pt(x, y)).collect::<Ring>();
        let a = q(&[(4.0, 4.0), (8.0, 8.0), (4.0, 6.0), (7.0, 5.0)]);
        let b = q(&[(3.0, 4.0), (5.0, 1.0), (4.0, 6.0), (7.0, 5.0)]);
        let u = union_polygons_with(&[a, b], false);
        assert_eq!(u.len(), 1, "{u:?}");
        // (4.75, 5.75) is on the edge the two share: inside the union.
        let p = pt(4.75, 5.75);
        assert!(u[0].contains(p));
    }

    #[test]
    fn enclosed_room_stays_free_as_an_interior_without_a_bridge() {
        // Four walls around a room: one polygon whose interior is the room, exactly.
        let walls = [
            rect(0.0, 0.0, 10.0, 1.0),
            rect(9.0, 0.0, 10.0, 10.0),
            rect(0.0, 9.0, 10.0, 10.0),
            rect(0.0, 0.0, 1.0, 10.0),
        ];
        let u = union_polygons(&walls);
        assert_eq!(u.len(), 1);
        assert_eq!(u[0].interiors.len(), 1);
        assert!((area(&u) - 36.0).abs() < 1e-9, "{}", area(&u));
        // Each ring is simple, the room's clockwise, and no edge of one ring meets another
        // ring (no bridge between them).
        let (o, h) = (&u[0].exterior, &u[0].interiors[0]);
        assert!(crate::geom::is_simple(o) && crate::geom::is_simple(h));
        assert!(signed_area2(o) > 0.0 && signed_area2(h) < 0.0);
        assert_eq!(o.len(), 4);
        assert_eq!(h.len(), 4);
        for q in h {
            assert!(!on_boundary(*q, o) && winding_number(*q, o) != 0);
        }
        assert!(!u[0].contains(pt(5.0, 5.0)));
        assert!(u[0].contains(pt(0.5, 5.0)));
        assert!(!u[0].contains(pt(-1.0, 5.0)));
    }
}
