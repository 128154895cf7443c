use super::*;
use crate::geom::{orient, pt, Orientation};
use std::collections::HashSet;

/// Every check that holds for any valid answer; the walls' pieces (each wall cut at the
/// points on it) are returned for the caller's further checks.
fn check(
    pts: &[Point],
    walls: &[[usize; 2]],
    t: &Triangulation,
) -> Result<HashSet<(u32, u32)>, String> {
    let n = t.tris.len();
    if t.across.len() != n {
        return Err("across and tris differ in length".into());
    }
    let mut edges = HashSet::new();
    let mut used = vec![false; pts.len()];
    let mut area = 0.0;
    for (k, tri) in t.tris.iter().enumerate() {
        let [a, b, c] = tri.map(|v| pts[v as usize]);
        if orient(a, b, c) != Orientation::CounterClockwise {
            return Err(format!("triangle {k} {tri:?} is not counter-clockwise"));
        }
        area += ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)) / 2.0;
        for i in 0..3 {
            used[tri[i] as usize] = true;
            let (p, q) = (tri[i], tri[(i + 1) % 3]);
            edges.insert((p.min(q), p.max(q)));
            let x = t.across[k][i];
            if x == NONE {
                continue;
            }
            let (u, j) = (x as usize / 3, x as usize % 3);
            if t.across[u][j] as usize != 3 * k + i
                || t.tris[u][j] != q
                || t.tris[u][(j + 1) % 3] != p
            {
                return Err(format!("triangles {k} and {u} disagree across edge {i}"));
            }
        }
    }
    if let Some(v) = used.iter().position(|&u| !u) {
        return Err(format!("point {v} is no vertex"));
    }
    let b = crate::geom::Bbox::of(&pts[..4]);
    let whole = (b.max_x - b.min_x) * (b.max_y - b.min_y);
    if (area - whole).abs() > 1e-9 * whole {
        return Err(format!("areas sum to {area}, the box is {whole}"));
    }
    let on_hull = |p: &Point| p.x == b.min_x || p.x == b.max_x || p.y == b.min_y || p.y == b.max_y;
    let h = pts.iter().filter(|p| on_hull(p)).count();
    if n != 2 * pts.len() - h - 2 {
        return Err(format!(
            "{n} triangles, not 2n - h - 2 = {}",
            2 * pts.len() - h - 2
        ));
    }
    let pieces = wall_pieces(pts, walls);
    if let Some(w) = pieces.iter().find(|w| !edges.contains(w)) {
        return Err(format!("wall piece {w:?} is no edge"));
    }
    Ok(pieces)
}

/// Each wall cut at the points exactly on it, as sorted index pairs.
fn wall_pieces(pts: &[Point], walls: &[[usize; 2]]) -> HashSet<(u32, u32)> {
    let mut out = HashSet::new();
    for &[a, b] in walls {
        let (pa, pb) = (pts[a], pts[b]);
        let mut on: Vec<(f64, u32)> = (0..pts.len())
            .filter(|&k| {
                let p = pts[k];
                orient(pa, pb, p) == Orientation::Collinear
                    && p.x >= pa.x.min(pb.x)
                    && p.x <= pa.x.max(pb.x)
                    && p.y >= pa.y.min(pb.y)
                    && p.y <= pa.y.max(pb.y)
            })
            .map(|k| ((pts[k].x - pa.x).abs() + (pts[k].y - pa.y).abs(), k as u32))
            .collect();
        on.sort_by(|x, y| x.0.total_cmp(&y.0));
        for w in on.windows(2) {
            out.insert((w[0].1.min(w[1].1), w[0].1.max(w[1].1)));
        }
    }
    out
}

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
    let walls = [[4, 5], [0, 2]];
    let t = triangulate(&pts, &walls).unwrap_or_default();
    assert_eq!(check(&pts, &walls, &t).err(), None);
}

#[test]
fn crossing_walls_are_refused() {
    let square = [pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
    assert!(triangulate(&square, &[[0, 2], [1, 3]]).is_none());
}

#[test]
fn a_wall_through_a_point_is_cut_there() {
    // The diagonal 0–2 passes through point 4 (the centre) and point 5.
    let pts = [
        pt(0.0, 0.0),
        pt(4.0, 0.0),
        pt(4.0, 4.0),
        pt(0.0, 4.0),
        pt(2.0, 2.0),
        pt(1.0, 1.0),
        pt(3.0, 1.0),
    ];
    // 3–6 runs from (0, 4) to (3, 1) through (2, 2) = point 4: cut there too.
    let walls = [[0, 2], [3, 6]];
    let t = triangulate(&pts, &walls).unwrap_or_default();
    assert_eq!(check(&pts, &walls, &t).err(), None);
    // The two diagonals meet at point 4: both cut there. Without point 4 they cross.
    assert!(triangulate(&pts, &[[0, 2], [1, 3]]).is_some());
    let no_centre = [pts[0], pts[1], pts[2], pts[3], pts[5], pts[6]];
    assert!(triangulate(&no_centre, &[[0, 2], [1, 3]]).is_none());
}

#[test]
fn grid_points_all_cocircular_triangulate() {
    // Every 4 neighbours of a lattice are cocircular: the filtered circle test says "not
    // inside" and no flip loops.
    let mut pts = vec![pt(0.0, 0.0), pt(8.0, 0.0), pt(8.0, 8.0), pt(0.0, 8.0)];
    for y in 0..=8 {
        for x in 0..=8 {
            if !((x == 0 || x == 8) && (y == 0 || y == 8)) {
                pts.push(pt(x as f64, y as f64));
            }
        }
    }
    let walls = [[0, 2]];
    let t = triangulate(&pts, &walls).unwrap_or_default();
    assert_eq!(check(&pts, &walls, &t).err(), None);
    assert_eq!(t.tris.len(), 128);
}

#[test]
fn bad_input_is_refused() {
    let square = [pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
    let mut more = square.to_vec();
    more.push(pt(0.5, 0.5));
    more.push(pt(0.5, 0.5));
    assert!(triangulate(&more, &[]).is_none(), "a repeated point");
    more.pop();
    more.push(pt(2.0, 0.5));
    assert!(triangulate(&more, &[]).is_none(), "a point outside the box");
    more.pop();
    more.push(pt(f64::NAN, 0.5));
    assert!(triangulate(&more, &[]).is_none(), "not finite");
    assert!(
        triangulate(&square, &[[0, 4]]).is_none(),
        "a wall to no point"
    );
    let skew = [pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 2.0)];
    assert!(triangulate(&skew, &[]).is_none(), "not a box");
    // The corners in another order are still the box.
    let t = triangulate(&[square[2], square[0], square[3], square[1]], &[]).unwrap_or_default();
    assert_eq!(t.tris.len(), 2);
}

#[test]
fn hilbert_order_visits_every_cell_once() {
    let mut seen = HashSet::new();
    for y in 0..4u32 {
        for x in 0..4u32 {
            seen.insert(hilbert(x << 14, y << 14) >> 28);
        }
    }
    assert_eq!(seen.len(), 16);
}

// Native only: proptest and spade (the oracle) are native dev-dependencies.
#[cfg(not(target_arch = "wasm32"))]
mod oracle;
