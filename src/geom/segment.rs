//! Whether a segment enters a polygon: the exact tests the visibility stage's segment test
//! is made of (convex polygons by separating axes, any ring by its crossings and the corners
//! the segment passes through), apart from the rest of the kernel.

use super::{
    on_segment, orient, point_strictly_inside_nonzero, segments_cross_properly, signed_area2,
    sort_by_f64_key, Orientation, Point,
};

/// Whether the open interior of segment `u v` meets the open interior of the convex,
/// counter-clockwise polygon `poly` (exact). Running along an edge or through a vertex is
/// allowed. Separating-axis test: the interiors are disjoint exactly when the segment's
/// line or one of the polygon's edge lines weakly separates them.
pub fn segment_enters_convex(u: Point, v: Point, poly: &[Point]) -> bool {
    if u == v || poly.len() < 3 {
        return false;
    }
    let (mut left, mut right) = (false, false);
    for &q in poly {
        match orient(u, v, q) {
            Orientation::CounterClockwise => left = true,
            Orientation::Clockwise => right = true,
            Orientation::Collinear => {}
        }
        if left && right {
            break;
        }
    }
    if !(left && right) {
        return false;
    }
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if orient(a, b, u) != Orientation::CounterClockwise
            && orient(a, b, v) != Orientation::CounterClockwise
        {
            return false;
        }
    }
    true
}

/// Whether the open interior of segment `u v` meets the interior of a simple (or
/// nonzero-winding) polygon of any shape (exact crossings; the pieces between boundary
/// contacts are classified at their midpoints).
pub fn segment_enters_polygon(u: Point, v: Point, poly: &[Point]) -> bool {
    segment_enters_polygon_among(
        u,
        v,
        poly,
        EdgeSet::All(poly.len()),
        &|i| shared_corner(poly, i),
        &|p| point_strictly_inside_nonzero(p, poly),
        signed_area2(poly) > 0.0,
    )
}

/// Whether vertex `i` of `poly` is a corner its own two edges do not describe: it occurs
/// more than once or lies on another edge (touching is closed), or one of its edges
/// crosses another edge (a room's bridge, or a pinch cut that rounding left across one):
/// the region may then lie on both sides of it, so the segment test decides there by a
/// point, not by the corner.
pub fn shared_corner(poly: &[Point], i: usize) -> bool {
    let n = poly.len();
    let (p, prev, next) = (poly[i], poly[(i + n - 1) % n], poly[(i + 1) % n]);
    (0..n).any(|j| {
        let (a, b) = (poly[j], poly[(j + 1) % n]);
        (j != i && (j + 1) % n != i && on_segment(p, a, b))
            || segments_cross_properly(prev, p, a, b)
            || segments_cross_properly(p, next, a, b)
    })
}

/// The edges of a polygon a test looks at (edge i runs from vertex i to i + 1): all `n`,
/// or those listed by global id, less the polygon's first id. One type for both keeps
/// one copy of [`segment_enters_polygon_among`] in the wasm.
#[derive(Debug, Clone, Copy)]
pub enum EdgeSet<'a> {
    /// Edges 0 … n − 1.
    All(usize),
    /// The listed ids less `first`.
    Among(&'a [u32], u32),
}

impl<'a> EdgeSet<'a> {
    fn iter(self) -> impl Iterator<Item = usize> + Clone + 'a {
        let (n, ids, first) = match self {
            EdgeSet::All(n) => (n, &[][..], 0),
            EdgeSet::Among(ids, first) => (ids.len(), ids, first),
        };
        (0..n).map(move |k| ids.get(k).map_or(k, |&e| (e - first) as usize))
    }
}

/// [`segment_enters_polygon`] looking only at the edges `edges` (edge i runs from vertex i
/// to i + 1), which must include every edge that meets the closed segment `u v`: an
/// index over a big polygon passes the edges near the segment. `shared(i)` says whether
/// vertex i is a [`shared_corner`] (a room bridge's ends, a touching point), and
/// `strictly_inside(p)` whether a point of the segment lies strictly inside the polygon
/// (asked only where no listed edge decides); `ccw` whether the polygon's signed area is
/// positive (given, so that a test near a few edges of a big polygon stays O(those edges)).
pub fn segment_enters_polygon_among(
    u: Point,
    v: Point,
    poly: &[Point],
    edges: EdgeSet,
    shared: &dyn Fn(usize) -> bool,
    strictly_inside: &dyn Fn(Point) -> bool,
    ccw: bool,
) -> bool {
    let edges = edges.iter();
    let n = poly.len();
    if u == v || n < 3 {
        return false;
    }
    // Contacts along u v: its ends and the polygon's vertices on it (with their index).
    let mut contacts: Vec<(f64, Option<usize>)> = vec![(0.0, None), (1.0, None)];
    // Pieces of u v that run along an edge: boundary.
    let mut along: Vec<(f64, f64)> = Vec::new();
    let d = v - u;
    let len2 = d.norm_squared();
    let param = |p: Point| {
        if p == u {
            0.0
        } else if p == v {
            1.0
        } else {
            (p - u).dot(&d) / len2
        }
    };
    // An edge with both ends strictly on one side of the line u v can neither cross u v
    // nor touch it, and is passed over (on a wall of a thousand edges, nearly all).
    for i in edges.clone() {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let (oa, ob) = (orient(u, v, a), orient(u, v, b));
        if oa == ob && oa != Orientation::Collinear {
            continue;
        }
        // segments_cross_properly(u, v, a, b), its first two orientations reused.
        if oa != Orientation::Collinear && ob != Orientation::Collinear && oa != ob {
            let (oc, od) = (orient(a, b, u), orient(a, b, v));
            if oc != Orientation::Collinear && od != Orientation::Collinear && oc != od {
                return true;
            }
        }
        // on_segment(a, u, v): its orientation is oa.
        if oa == Orientation::Collinear
            && a.x >= u.x.min(v.x)
            && a.x <= u.x.max(v.x)
            && a.y >= u.y.min(v.y)
            && a.y <= u.y.max(v.y)
        {
            contacts.push((param(a), Some(i)));
        }
        if oa == Orientation::Collinear && ob == Orientation::Collinear {
            let (ta, tb) = (param(a), param(b));
            along.push((ta.min(tb), ta.max(tb)));
        }
    }
    // By position; at one position a vertex contact before the bare end. A segment has
    // few contacts: an insertion sort (not another copy of the library's sort in the
    // wasm), two stable passes of the shared sort when there are many.
    if contacts.len() <= 16 {
        let before = |x: &(f64, Option<usize>), y: &(f64, Option<usize>)| {
            x.0.total_cmp(&y.0)
                .then(x.1.is_none().cmp(&y.1.is_none()))
                .is_lt()
        };
        for i in 1..contacts.len() {
            let mut j = i;
            while j > 0 && before(&contacts[j], &contacts[j - 1]) {
                contacts.swap(j, j - 1);
                j -= 1;
            }
        }
    } else {
        sort_by_f64_key(&mut contacts, |c| f64::from(u8::from(c.1.is_none())));
        sort_by_f64_key(&mut contacts, |c| c.0);
    }
    contacts.dedup_by(|later, first| later.0 == first.0);
    let point_at = |c: (f64, Option<usize>)| match c.1 {
        Some(i) => poly[i],
        None if c.0 == 0.0 => u,
        None => v,
    };
    contacts.windows(2).any(|w| {
        if along.iter().any(|&(lo, hi)| lo <= w[0].0 && w[1].0 <= hi) {
            return false;
        }
        // No crossing and no contact inside the piece: it is wholly inside or outside,
        // decided exactly at one of its ends.
        let (p0, p1) = (point_at(w[0]), point_at(w[1]));
        for (end, towards) in [(w[0], p1), (w[1], p0)] {
            let here = point_at(end);
            match end.1 {
                Some(i) if !shared(i) => {
                    let (mut prev, mut next) = (poly[(i + n - 1) % n], poly[(i + 1) % n]);
                    if !ccw {
                        std::mem::swap(&mut prev, &mut next);
                    }
                    return runs_into_interior(here, prev, next, towards);
                }
                None if !edges
                    .clone()
                    .any(|j| on_segment(here, poly[j], poly[(j + 1) % n])) =>
                {
                    return strictly_inside(here);
                }
                _ => {}
            }
        }
        for (end, towards) in [(w[0], p1), (w[1], p0)] {
            let here = point_at(end);
            if end.1.is_none() {
                if let Some(j) = edges
                    .clone()
                    .find(|&j| on_segment(here, poly[j], poly[(j + 1) % n]))
                {
                    let side = orient(poly[j], poly[(j + 1) % n], towards);
                    let inward = if ccw {
                        Orientation::CounterClockwise
                    } else {
                        Orientation::Clockwise
                    };
                    return side == inward;
                }
            }
        }
        // A piece between shared corners (a band's room bridge): its midpoint decides.
        let m = u + d * ((w[0].0 + w[1].0) * 0.5);
        strictly_inside(m)
    })
}

/// Whether the direction from vertex w of a counter-clockwise polygon (neighbours prev
/// and next) towards x runs strictly into the interior at w (exact).
pub fn runs_into_interior(w: Point, prev: Point, next: Point, x: Point) -> bool {
    into_interior(
        orient(prev, w, next),
        orient(w, next, x),
        orient(w, x, prev),
    )
}

/// [`runs_into_interior`] from its orientations: the turn prev → w → next,
/// a = orient(w, next, x) and b = orient(w, x, prev). (The opposite direction, w − (x − w),
/// has the orientations a and b reversed.)
pub fn into_interior(turn: Orientation, a: Orientation, b: Orientation) -> bool {
    use Orientation::CounterClockwise as Ccw;
    match turn {
        Ccw => a == Ccw && b == Ccw,
        Orientation::Clockwise => a == Ccw || b == Ccw,
        Orientation::Collinear => a == Ccw,
    }
}
