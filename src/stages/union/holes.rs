//! The union's holes: the free rooms it encloses, each an interior ring of the polygon
//! around it (never bridged to it).

use crate::geom::{on_boundary, signed_area2, winding_number, Polygon, Ring};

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
