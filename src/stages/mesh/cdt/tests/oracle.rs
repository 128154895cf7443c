//! Against an independent triangulator: the `spade` crate's constrained Delaunay
//! triangulation (exact predicates), which `triangulate` wrapped before it was our own.

use super::*;
use proptest::prelude::*;
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation as _};

/// spade's answer: its triangles as sorted vertex triples, or `None` where it reports
/// crossing walls (or merges points).
fn spade_tris(points: &[Point], walls: &[[usize; 2]]) -> Option<Vec<[u32; 3]>> {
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
    let mut out: Vec<[u32; 3]> = cdt
        .inner_faces()
        .map(|f| {
            let mut v = f.vertices().map(|v| v.fix().index() as u32);
            v.sort_unstable();
            v
        })
        .collect();
    out.sort_unstable();
    Some(out)
}

fn sorted_tris(t: &Triangulation) -> Vec<[u32; 3]> {
    let mut out: Vec<[u32; 3]> = t
        .tris
        .iter()
        .map(|tri| {
            let mut v = *tri;
            v.sort_unstable();
            v
        })
        .collect();
    out.sort_unstable();
    out
}

/// Every edge that is no wall piece has its far vertex outside (or exactly on) each
/// triangle's circle, by the exact circle test.
fn locally_delaunay(
    pts: &[Point],
    t: &Triangulation,
    pieces: &HashSet<(u32, u32)>,
) -> Result<(), String> {
    let c = |p: Point| robust::Coord { x: p.x, y: p.y };
    for (k, tri) in t.tris.iter().enumerate() {
        for i in 0..3 {
            let (p, q) = (tri[i], tri[(i + 1) % 3]);
            let x = t.across[k][i];
            if x == NONE || pieces.contains(&(p.min(q), p.max(q))) {
                continue;
            }
            let s = t.tris[x as usize / 3][(x as usize % 3 + 2) % 3];
            let [a, b, d] = tri.map(|v| c(pts[v as usize]));
            if robust::incircle(a, b, d, c(pts[s as usize])) > 0.0 {
                return Err(format!("edge {p}–{q} of triangle {k} is not Delaunay"));
            }
        }
    }
    Ok(())
}

/// Whether segments a–b and c–d cross at a point inside both (exact; a shared end or a
/// touch is no crossing).
fn cross(a: Point, b: Point, c: Point, d: Point) -> bool {
    let opposite = |x: Orientation, y: Orientation| {
        x != Orientation::Collinear && y != Orientation::Collinear && x != y
    };
    opposite(orient(a, b, c), orient(a, b, d)) && opposite(orient(c, d, a), orient(c, d, b))
}

/// The walls of `pairs` that cross no wall kept before them.
fn non_crossing(pts: &[Point], pairs: &[(usize, usize)]) -> Vec<[usize; 2]> {
    let mut kept: Vec<[usize; 2]> = Vec::new();
    for &(a, b) in pairs {
        let (a, b) = (a % pts.len(), b % pts.len());
        if a != b
            && !kept
                .iter()
                .any(|w| cross(pts[a], pts[b], pts[w[0]], pts[w[1]]))
        {
            kept.push([a, b]);
        }
    }
    kept
}

fn boxed(w: f64, h: f64, inner: impl IntoIterator<Item = Point>) -> Vec<Point> {
    let mut pts = vec![pt(0.0, 0.0), pt(w, 0.0), pt(w, h), pt(0.0, h)];
    let mut seen: HashSet<(u64, u64)> =
        pts.iter().map(|p| (p.x.to_bits(), p.y.to_bits())).collect();
    for p in inner {
        if seen.insert((p.x.to_bits(), p.y.to_bits())) {
            pts.push(p);
        }
    }
    pts
}

/// A grid map's walls: cells of an `n` × `n` grid (a free rim) blocked where `blocked`
/// says, each boundary a maximal straight run (so it passes the corners of other runs,
/// which cut it), the points every corner of the blocked region plus `extra` lattice
/// points (some of them on walls).
fn grid_map(n: usize, blocked: &[bool], extra: &[(usize, usize)]) -> (Vec<Point>, Vec<[usize; 2]>) {
    let cell = |x: i64, y: i64| {
        x > 0
            && y > 0
            && x < n as i64 - 1
            && y < n as i64 - 1
            && blocked[y as usize * n + x as usize]
    };
    // Horizontal boundary unit edge from (x, y) to (x + 1, y), and vertical from (x, y) to (x, y + 1).
    let hor = |x: i64, y: i64| cell(x, y - 1) != cell(x, y);
    let ver = |x: i64, y: i64| cell(x - 1, y) != cell(x, y);
    let mut corners = Vec::new();
    for y in 0..=n as i64 {
        for x in 0..=n as i64 {
            if (hor(x, y) || hor(x - 1, y)) && (ver(x, y) || ver(x, y - 1)) {
                corners.push(pt(x as f64, y as f64));
            }
        }
    }
    let extra = extra
        .iter()
        .map(|&(x, y)| pt((x % (n + 1)) as f64, (y % (n + 1)) as f64));
    let pts = boxed(n as f64, n as f64, corners.into_iter().chain(extra));
    let id: std::collections::HashMap<(i64, i64), usize> = pts
        .iter()
        .enumerate()
        .map(|(k, p)| ((p.x as i64, p.y as i64), k))
        .collect();
    let mut walls = Vec::new();
    for y in 0..=n as i64 {
        let mut from = None;
        for x in 0..=n as i64 {
            match (from, hor(x, y)) {
                (None, true) => from = Some(x),
                (Some(x0), false) => {
                    walls.push([id[&(x0, y)], id[&(x, y)]]);
                    from = None;
                }
                _ => {}
            }
        }
    }
    for x in 0..=n as i64 {
        let mut from = None;
        for y in 0..=n as i64 {
            match (from, ver(x, y)) {
                (None, true) => from = Some(y),
                (Some(y0), false) => {
                    walls.push([id[&(x, y0)], id[&(x, y)]]);
                    from = None;
                }
                _ => {}
            }
        }
    }
    (pts, walls)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Points in general position: the constrained Delaunay triangulation is unique, so
    /// ours and spade's are the same triangles.
    #[test]
    fn general_points_triangulate_as_spade_does(
        inner in prop::collection::vec((0.0..100.0f64, 0.0..100.0f64), 1..600),
        edge in prop::collection::vec((0usize..4, 0.0..100.0f64), 0..20),
        pairs in prop::collection::vec((0usize..1000, 0usize..1000), 0..80),
    ) {
        let on_edge = edge.iter().map(|&(s, v)| [pt(v, 0.0), pt(100.0, v), pt(v, 100.0), pt(0.0, v)][s]);
        let pts = boxed(100.0, 100.0, inner.iter().map(|&(x, y)| pt(x, y)).chain(on_edge));
        let walls = non_crossing(&pts, &pairs);
        let ours = triangulate(&pts, &walls);
        prop_assert!(ours.is_some(), "walls that do not cross were refused");
        let ours = ours.unwrap_or_default();
        let pieces = check(&pts, &walls, &ours).map_err(TestCaseError::fail)?;
        locally_delaunay(&pts, &ours, &pieces).map_err(TestCaseError::fail)?;
        prop_assert_eq!(Some(sorted_tris(&ours)), spade_tris(&pts, &walls));
    }

    /// Grid maps: very many collinear and cocircular points, long walls cut at the
    /// corners on them. Any Delaunay choice among cocircular points is right, so the
    /// count is compared with spade's, and every free edge checked by the exact test.
    #[test]
    fn grid_maps_triangulate_with_their_walls(
        n in 4usize..48,
        blocked in prop::collection::vec(prop::bool::weighted(0.35), 48 * 48),
        extra in prop::collection::vec((0usize..49, 0usize..49), 0..200),
    ) {
        let (pts, walls) = grid_map(n, &blocked, &extra);
        let ours = triangulate(&pts, &walls);
        let theirs = spade_tris(&pts, &walls);
        prop_assert_eq!(ours.is_some(), theirs.is_some());
        let ours = ours.unwrap_or_default();
        let pieces = check(&pts, &walls, &ours).map_err(TestCaseError::fail)?;
        locally_delaunay(&pts, &ours, &pieces).map_err(TestCaseError::fail)?;
        prop_assert_eq!(ours.tris.len(), theirs.map_or(0, |t| t.len()));
    }

    /// Any walls on a small lattice (crossing, overlapping, through points, repeated):
    /// refused exactly where spade refuses, and otherwise valid.
    #[test]
    fn crossing_walls_are_refused_as_spade_refuses(
        inner in prop::collection::vec((0u8..=8, 0u8..=8), 1..40),
        pairs in prop::collection::vec((0usize..100, 0usize..100), 1..8),
    ) {
        let pts = boxed(8.0, 8.0, inner.iter().map(|&(x, y)| pt(x as f64, y as f64)));
        let walls: Vec<[usize; 2]> = pairs.iter().map(|&(a, b)| [a % pts.len(), b % pts.len()]).filter(|w| w[0] != w[1]).collect();
        let ours = triangulate(&pts, &walls);
        let theirs = spade_tris(&pts, &walls);
        prop_assert_eq!(ours.is_some(), theirs.is_some(), "walls {:?}", walls);
        if let Some(ours) = ours {
            let pieces = check(&pts, &walls, &ours).map_err(TestCaseError::fail)?;
            locally_delaunay(&pts, &ours, &pieces).map_err(TestCaseError::fail)?;
            prop_assert_eq!(ours.tris.len(), theirs.map_or(0, |t| t.len()));
        }
    }
}
