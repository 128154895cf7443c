//! The union's holes: the free rooms it encloses, each an interior ring of the polygon
//! around it; and the keyhole rings the visibility stage reads, made from such polygons
//! here and nowhere else ([`keyholes`]).

use super::{angle, ccw, ccw_turn, not_outside, BRIDGE_FAR, CUT};
use crate::geom::{on_boundary, signed_area2, winding_number, Point, Polygon, Ring};

/// Outer loops (counter-clockwise) with the holes inside each (clockwise) as its
/// interiors, largest outer last.
pub(super) fn assemble(polys: Vec<Ring>) -> Vec<Polygon> {
    let (mut outers, holes): (Vec<Ring>, Vec<Ring>) =
        polys.into_iter().partition(|p| signed_area2(p) > 0.0);
    crate::geom::sort_by_f64_key(&mut outers, |a| signed_area2(a));
    let mut mine: Vec<Vec<Ring>> = vec![Vec::new(); outers.len()];
    for h in holes {
        // A hole vertex not on the outer boundary decides which outer holds it.
        let owner = outers.iter().position(|o| {
            h.iter()
                .find(|&&q| !on_boundary(q, o))
                .is_some_and(|&q| winding_number(q, o) != 0)
        });
        if let Some(o) = owner {
            mine[o].push(h);
        }
    }
    outers
        .into_iter()
        .zip(mine)
        .map(|(o, hs)| Polygon::new(o, hs))
        .collect()
}

/// The visibility stage's rings for banded polygons with holes: each polygon's exterior
/// (counter-clockwise when it has holes) with its holes bridged in, and the rooms.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Keyholes {
    /// One ring per polygon, read by nonzero winding: a holed polygon's exterior with
    /// each hole joined by a crossed bridge of two edges (a zero-width slit; a segment
    /// along either edge crosses the other).
    pub rings: Vec<Ring>,
    /// The rooms bridged in (clockwise in maths axes), each with its bridge's far end on
    /// its rim. The planner keeps paths from leaving or entering a room
    /// ([`crate::stages::obstacles::faces`]): the slit and a rounded crossing on a rim
    /// must not open a way in.
    pub rooms: Vec<Ring>,
}

/// [`Keyholes`] of `polygons` (holes strictly inside their exterior, not touching; rings
/// of either orientation). A polygon without holes is its exterior as given.
pub fn keyholes(polygons: &[Polygon]) -> Keyholes {
    let mut out = Keyholes::default();
    for p in polygons {
        if !p.has_holes() {
            out.rings.push(p.exterior.clone());
            continue;
        }
        let mut hs: Vec<Ring> = (p.interiors.iter())
            .map(|h| {
                let mut h = ccw(h);
                h.reverse();
                h
            })
            .collect();
        let right = |h: &Ring| h.iter().map(|q| q.x).fold(f64::NEG_INFINITY, f64::max);
        crate::geom::sort_by_f64_key(&mut hs, |h| -right(h));
        let ring = hs.iter().fold(ccw(&p.exterior), |o, h| {
            let (o, rim) = bridge(o, h);
            out.rooms.push(rim);
            o
        });
        out.rings.push(ring);
    }
    out
}

/// Join hole `h` (clockwise) into outer polygon `o` by a crossed bridge from the hole's
/// rightmost vertex, along the middle of the band's angle there, to the first boundary
/// that ray meets. Also the hole's ring with the bridge's far end on it (that end lies on
/// the room's rim, and belongs to the room).
fn bridge(o: Ring, h: &Ring) -> (Ring, Ring) {
    let hn = h.len();
    let b = (0..hn)
        .max_by(|&i, &j| h[i].x.total_cmp(&h[j].x).then(h[i].y.total_cmp(&h[j].y)))
        .unwrap_or(0);
    let (e, h0, h1) = (h[b], h[(b + hn - 1) % hn], h[(b + 1) % hn]);
    // The band's angle at e runs counter-clockwise from the way out to the way in.
    let (t_out, t_in) = (angle(h1 - e), angle(h0 - e));
    let sector = ccw_turn(t_out, t_in);
    let n = o.len();
    // Rays through the middle of the band's angle first; one that lands inside an edge
    // (not on a vertex, whose neighbours the bridge would hide) is taken.
    let mut hit = None;
    for k in [0.0, 0.125, -0.125, 0.25, -0.25, 0.375, -0.375] {
        let th = t_out + sector * (0.5 + k);
        let r = crate::geom::Vector::new(th.cos(), th.sin());
        // e is the rightmost vertex: rays to the right leave the hole. And the way out of
        // e must stay on the ray's right (turned by under π from it), or the bridge's far
        // end lands on the same side as its near end and the two edges do not cross.
        if r.x <= 0.0 || sector * (0.5 + k) >= std::f64::consts::PI {
            continue;
        }
        let h = ray_hit(&o, e, r);
        let inside = h.is_some_and(|(_, _, mu)| mu > 1e-6 && mu < 1.0 - 1e-6);
        if hit.is_none() || inside {
            hit = h.map(|(lam, i, _)| (e + r * lam, i));
        }
        if inside {
            break;
        }
    }
    let Some((a, i)) = hit else {
        return (o, h.clone()); // nothing around the hole (cannot happen for a hole inside o)
    };
    let (a, i) = if a == o[(i + 1) % n] {
        (a, (i + 1) % n)
    } else {
        (a, i)
    };
    let q = o[(i + 1) % n];
    // The bridge's ends are rounded onto the union side of the edges they split, so the
    // rest of those edges (where a start may sit) stays on the outline.
    let a = not_outside(a, o[i], q);
    let a2 = not_outside(a + (q - a) * CUT, o[i], q);
    // A hit so near the edge's end that its second point rounds onto it (every ray of a
    // tiny room landed by a vertex): the bridge starts at that vertex instead.
    let (a, i, a2) = if a2 == a {
        let i = (i + 1) % n;
        let q = o[(i + 1) % n];
        (o[i], i, not_outside(o[i] + (q - o[i]) * CUT, o[i], q))
    } else {
        (a, i, a2)
    };
    let f = not_outside(e + (h1 - e) * BRIDGE_FAR, e, h1);
    let mut out = Vec::with_capacity(n + hn + 4);
    debug_assert!(a2 != a);
    out.extend_from_slice(&o[..=i]);
    if a != o[i] {
        out.push(a);
    }
    for k in 0..=hn {
        out.push(h[(b + k) % hn]);
        if k == 0 {
            // The far end is a vertex of the rim's edge too, so it is visited twice and
            // the segment tests read it as a bridge's end (by the pieces around it), not
            // by its corner between the two bridge edges, which the rim's edge passes.
            out.push(f);
        }
    }
    out.push(f);
    out.push(a2);
    out.extend_from_slice(&o[i + 1..]);
    let mut rim = h.clone();
    rim.insert(b + 1, f);
    (out, rim)
}

/// Nearest hit `e + λ r` (λ > 0) of the ray on the closed polygon: (λ, edge, μ along it).
fn ray_hit(o: &[Point], e: Point, r: crate::geom::Vector) -> Option<(f64, usize, f64)> {
    let n = o.len();
    let mut best: Option<(f64, usize, f64)> = None;
    for i in 0..n {
        let (p, q) = (o[i], o[(i + 1) % n]);
        let s = q - p;
        let den = r.x * s.y - r.y * s.x;
        if den == 0.0 {
            continue;
        }
        let w = p - e;
        let lam = (w.x * s.y - w.y * s.x) / den;
        let mu = (w.x * r.y - w.y * r.x) / den;
        if lam > 0.0 && (0.0..=1.0).contains(&mu) && best.is_none_or(|(l, _, _)| lam < l) {
            best = Some((lam, i, mu.clamp(0.0, 1.0)));
        }
    }
    best
}
