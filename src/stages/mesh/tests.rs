use super::*;
use crate::geom::pt;

pub(super) fn square(x: f64, y: f64, s: f64) -> Ring {
    vec![pt(x, y), pt(x + s, y), pt(x + s, y + s), pt(x, y + s)]
}

pub(super) fn world(w: f64, h: f64) -> Bbox {
    Bbox {
        min_x: 0.0,
        min_y: 0.0,
        max_x: w,
        max_y: h,
    }
}

#[test]
fn empty_box_is_two_free_triangles_and_a_straight_path() {
    let mesh = NavMesh::build(&[], world(4.0, 3.0)).unwrap();
    assert_eq!(mesh.tris.len(), 2);
    for t in 0..2 {
        let [a, b, c] = mesh.corners(t);
        assert_eq!(orient(a, b, c), Orientation::CounterClockwise);
    }
    let p = search(&mesh, pt(0.5, 0.5), pt(3.5, 2.5)).unwrap();
    assert_eq!(p.points, vec![pt(0.5, 0.5), pt(3.5, 2.5)]);
}

#[test]
fn square_obstacle_is_blocked_either_orientation() {
    for ring in [
        square(4.0, 4.0, 2.0),
        square(4.0, 4.0, 2.0).into_iter().rev().collect(),
    ] {
        let mesh = NavMesh::build(&[ring], world(10.0, 10.0)).unwrap();
        assert!(mesh.locate(pt(5.0, 5.0)).is_empty(), "inside the square");
        assert!(!mesh.locate(pt(4.0, 5.0)).is_empty(), "its edge is free");
        let p = search(&mesh, pt(5.0, 1.0), pt(5.0, 9.0)).unwrap();
        assert!(
            (p.length - (2.0 * 10f64.sqrt() + 2.0)).abs() < 1e-12,
            "{}",
            p.length
        );
        assert_eq!(p.vertices.len(), 2);
    }
}

#[test]
fn pocket_path_leaves_by_its_mouth() {
    // A U open to the top: from inside the cup to below it, out over the lip.
    let cup = vec![
        pt(2.0, 2.0),
        pt(8.0, 2.0),
        pt(8.0, 8.0),
        pt(7.0, 8.0),
        pt(7.0, 3.0),
        pt(3.0, 3.0),
        pt(3.0, 8.0),
        pt(2.0, 8.0),
    ];
    let mesh = NavMesh::build(&[cup], world(10.0, 10.0)).unwrap();
    let p = search(&mesh, pt(5.0, 4.0), pt(5.0, 1.0)).unwrap();
    // Up to the inner lip (3, 8), over the outer lip (2, 8), down to (2, 2), on.
    let want =
        (pt(3.0, 8.0) - pt(5.0, 4.0)).norm() + 1.0 + 6.0 + (pt(5.0, 1.0) - pt(2.0, 2.0)).norm();
    assert!((p.length - want).abs() < 1e-12, "{} vs {want}", p.length);
}

#[test]
fn pinch_is_closed_as_one_ring_or_two() {
    let one = vec![
        pt(0.0, 0.0),
        pt(2.0, 0.0),
        pt(2.0, 2.0),
        pt(4.0, 2.0),
        pt(4.0, 4.0),
        pt(2.0, 4.0),
        pt(2.0, 2.0),
        pt(0.0, 2.0),
    ];
    let two = vec![square(0.0, 0.0, 2.0), square(2.0, 2.0, 2.0)];
    for rings in [vec![one], two] {
        let mesh = NavMesh::build(&rings, world(6.0, 6.0)).unwrap();
        let fans: std::collections::HashSet<u32> = (0..mesh.tris.len() as u32)
            .flat_map(|t| (0..3).map(move |i| (t, i)))
            .filter(|&(t, i)| mesh.points[mesh.tris[t as usize][i] as usize] == pt(2.0, 2.0))
            .map(|(t, i)| mesh.fan(t, i))
            .collect();
        assert_eq!(fans.len(), 2, "two fans meet at the pinch");
        let p = search(&mesh, pt(1.0, 3.0), pt(3.0, 1.0)).unwrap();
        let want = 4.0 + 2.0 * 2f64.sqrt();
        assert!((p.length - want).abs() < 1e-12, "{} vs {want}", p.length);
        // An end at the pinch stands in one fan (geom::pinch_sector: of the two 90°
        // sectors, the one whose first ray, (0, 1), comes first from +x): towards (1, 3).
        let x = pt(2.0, 2.0);
        let at = mesh.locate_end(x);
        assert!(mesh.locate(x).len() > at.len() && !at.is_empty());
        for &t in &at {
            let c = mesh.corners(t);
            let centre = pt(
                (c[0].x + c[1].x + c[2].x) / 3.0,
                (c[0].y + c[1].y + c[2].y) / 3.0,
            );
            assert!(centre.x < 2.0 && centre.y > 2.0, "{c:?}");
        }
        let near = search(&mesh, x, pt(1.0, 3.0)).unwrap();
        assert!((near.length - 2f64.sqrt()).abs() < 1e-12, "{}", near.length);
        // The other side: round either square, three of its sides and √2.
        let far = search(&mesh, pt(3.0, 1.0), x).unwrap();
        let want = 6.0 + 2f64.sqrt();
        assert!(
            (far.length - want).abs() < 1e-12,
            "{} vs {want}",
            far.length
        );
    }
}

#[test]
fn walled_in_goal_has_no_path() {
    // A ring of wall with a room: the room's inside is free but closed.
    let wall = vec![
        pt(2.0, 2.0),
        pt(8.0, 2.0),
        pt(8.0, 8.0),
        pt(2.0, 8.0),
        pt(2.0, 2.0),
        pt(3.0, 3.0),
        pt(3.0, 7.0),
        pt(7.0, 7.0),
        pt(7.0, 3.0),
        pt(3.0, 3.0),
    ];
    let mesh = NavMesh::build(&[wall], world(10.0, 10.0)).unwrap();
    assert!(!mesh.locate(pt(5.0, 5.0)).is_empty(), "the room is free");
    assert!(mesh.locate(pt(2.5, 5.0)).is_empty(), "the wall is not");
    assert!(search(&mesh, pt(1.0, 1.0), pt(5.0, 5.0)).is_none());
    assert!(search(&mesh, pt(4.0, 4.0), pt(6.0, 6.5)).is_some());
}

#[test]
fn crossing_rings_are_refused() {
    assert!(NavMesh::build(
        &[square(0.0, 0.0, 2.0), square(1.0, 1.0, 2.0)],
        world(5.0, 5.0)
    )
    .is_none());
}

#[test]
fn a_slanted_edge_across_the_box_is_cut_there() {
    // A triangle through the box's right side: no way past it on that side, round its
    // two corners inside instead.
    let slanted = vec![pt(4.0, 1.0), pt(6.0, 2.0), pt(4.0, 3.0)];
    let mesh = NavMesh::build(&[slanted], world(5.0, 5.0)).unwrap();
    assert!(mesh.locate(pt(4.8, 2.0)).is_empty());
    assert!(!mesh.locate(pt(4.9, 1.2)).is_empty());
    let p = search(&mesh, pt(4.5, 0.5), pt(4.5, 3.5)).unwrap();
    let want = 2.0 + 2f64.sqrt();
    assert!((p.length - want).abs() < 1e-12, "{} vs {want}", p.length);
}

#[test]
fn a_wall_past_the_box_is_cut_at_its_edge() {
    // A border wall reaching 1 past the box (as the map importers draw them), and a
    // block touching the box's right side: no way past the block along that side.
    let border = vec![pt(-1.0, -1.0), pt(11.0, -1.0), pt(11.0, 1.0), pt(-1.0, 1.0)];
    let block = vec![pt(6.0, 3.0), pt(10.0, 3.0), pt(10.0, 5.0), pt(6.0, 5.0)];
    let mesh = NavMesh::build(&[border, block], world(10.0, 10.0)).unwrap();
    assert!(
        mesh.locate(pt(5.0, 0.5)).is_empty(),
        "the wall inside the box"
    );
    assert!(mesh.tris.iter().all(|t| t
        .iter()
        .all(|&v| mesh.world.contains(mesh.points[v as usize]))));
    let p = search(&mesh, pt(2.0, 2.0), pt(9.0, 6.0)).unwrap();
    let want = (pt(6.0, 5.0) - pt(2.0, 2.0)).norm() + (pt(9.0, 6.0) - pt(6.0, 5.0)).norm();
    assert!((p.length - want).abs() < 1e-12, "{} vs {want}", p.length);
}

#[test]
fn a_path_grazing_a_corner_on_its_way_to_a_bend() {
    // Grid cells (2 px each): the shortest path from (19, 19) runs through the corner
    // (22, 20) collinearly and bends at (28, 22).
    let rings = vec![
        vec![
            pt(24.0, 16.0),
            pt(24.0, 18.0),
            pt(26.0, 18.0),
            pt(26.0, 16.0),
        ],
        vec![
            pt(22.0, 18.0),
            pt(22.0, 20.0),
            pt(24.0, 20.0),
            pt(24.0, 18.0),
        ],
        vec![
            pt(26.0, 22.0),
            pt(26.0, 24.0),
            pt(28.0, 24.0),
            pt(28.0, 22.0),
        ],
    ];
    let mesh = NavMesh::build(&rings, world(36.0, 36.0)).unwrap();
    let p = search(&mesh, pt(19.0, 19.0), pt(29.0, 23.0)).unwrap();
    let want = (pt(28.0, 22.0) - pt(19.0, 19.0)).norm() + 2f64.sqrt();
    assert!(
        (p.length - want).abs() < 1e-12,
        "{} vs {want}: {:?}",
        p.length,
        p.points
    );
}

/// A 20 × 20 wall round a room 2..18 (the hole clockwise), a 4 × 4 table in the room's
/// middle and a diamond stool by the room's side, its tip on the rim's vertex (18, 16).
fn walled_room() -> Vec<Ring> {
    let hole = vec![
        pt(2.0, 2.0),
        pt(2.0, 18.0),
        pt(18.0, 18.0),
        pt(18.0, 16.0),
        pt(18.0, 2.0),
    ];
    vec![
        square(0.0, 0.0, 20.0),
        hole,
        square(8.0, 8.0, 4.0),
        vec![
            pt(16.0, 16.0),
            pt(17.0, 15.0),
            pt(18.0, 16.0),
            pt(17.0, 17.0),
        ],
    ]
}

#[test]
fn a_room_in_a_walls_band_is_free_and_its_furniture_blocked() {
    let mesh = NavMesh::build(&walled_room(), world(24.0, 24.0)).unwrap();
    for (p, free) in [
        (pt(1.0, 10.0), false),  // the wall
        (pt(5.0, 10.0), true),   // the room
        (pt(10.0, 10.0), false), // the table
        (pt(17.0, 16.0), false), // the stool
        (pt(22.0, 10.0), true),  // outside
    ] {
        assert_eq!(!mesh.locate(p).is_empty(), free, "{p:?}");
    }
    // Round the table: two of its corners.
    let p = search(&mesh, pt(5.0, 10.0), pt(15.0, 10.0)).unwrap();
    let want = 2.0 * 13f64.sqrt() + 4.0;
    assert!((p.length - want).abs() < 1e-12, "{} vs {want}", p.length);
    // From outside into the room: none (the room is closed).
    assert!(search(&mesh, pt(22.0, 10.0), pt(5.0, 10.0)).is_none());
}

#[test]
fn a_pinch_between_furniture_and_a_rooms_rim_is_closed() {
    // The stool's tip meets the rim at (18, 16): the way between them is shut, so a path
    // from just above to just below the tip goes round the stool's other side.
    let mesh = NavMesh::build(&walled_room(), world(24.0, 24.0)).unwrap();
    let (a, b) = (pt(17.9, 17.5), pt(17.9, 14.5));
    let p = search(&mesh, a, b).unwrap();
    let want = (pt(17.0, 17.0) - a).norm()
        + (pt(16.0, 16.0) - pt(17.0, 17.0)).norm()
        + (pt(17.0, 15.0) - pt(16.0, 16.0)).norm()
        + (b - pt(17.0, 15.0)).norm();
    assert!(
        (p.length - want).abs() < 1e-12,
        "{} vs {want}: {:?}",
        p.length,
        p.points
    );
}

/// The blocked cells of a `w`-wide grid (row-major, `true` blocked) as unit squares, and
/// the centres of its free cells (for the native property test).
#[cfg(not(target_arch = "wasm32"))]
pub(super) fn cells(blocked: &[bool], w: usize) -> (Vec<Ring>, Vec<Point>) {
    let (mut rings, mut free) = (Vec::new(), Vec::new());
    for (i, &b) in blocked.iter().enumerate() {
        let (x, y) = ((i % w) as f64, (i / w) as f64);
        if b {
            rings.push(square(x, y, 1.0));
        } else {
            free.push(pt(x + 0.5, y + 0.5));
        }
    }
    (rings, free)
}

/// Each face convex (corners counter-clockwise or straight on), its neighbours agreeing,
/// and the faces tiling the free triangles (each triangle's centre in its face).
/// Faces an edit dropped are skipped, and no live face's neighbour or free triangle's
/// face is one of them.
pub(super) fn check_faces(m: &NavMesh) {
    let f = &m.faces;
    let p = |s: usize| m.points[f.vertex[s] as usize];
    let mut area = 0.0;
    assert_eq!(f.dead.len(), f.len());
    assert_eq!(f.of_tri.len(), m.tris.len());
    for face in (0..f.len() as u32).filter(|&g| !f.dead[g as usize]) {
        let r = f.slots(face);
        let ways = r.clone().filter(|&k| f.adj[k] != NONE).count().min(2);
        assert_eq!(f.ways[face as usize] as usize, ways, "face {face}'s ways");
        let n = r.len();
        assert!(n >= 3);
        for k in r.clone() {
            let at = |j: usize| r.start + (k - r.start + j) % n;
            let (a, b, c) = (p(k), p(at(1)), p(at(2)));
            let turn = orient(a, b, c);
            assert!(
                turn == Orientation::CounterClockwise
                    || (turn == Orientation::Collinear && (b - a).dot(&(c - b)) > 0.0),
                "face {face} not convex at {b:?}"
            );
            area += a.x * b.y - b.x * a.y;
            assert_eq!(f.face[k], face);
            let x = f.adj[k];
            if x != NONE {
                assert!(
                    !f.dead[f.face[x as usize] as usize],
                    "face {face} beside a dropped one"
                );
                assert_eq!(f.adj[x as usize], k as u32);
                let r2 = f.slots(f.face[x as usize]);
                let after = r2.start + (x as usize - r2.start + 1) % r2.len();
                assert_eq!(
                    (f.vertex[x as usize], f.vertex[after]),
                    (f.vertex[at(1)], f.vertex[k])
                );
            }
        }
    }
    let tris: f64 = (0..m.tris.len() as u32)
        .map(|t| signed_area2(&m.corners(t)))
        .sum();
    assert!(
        (area - tris).abs() <= 1e-9 * tris.max(1.0),
        "{area} vs {tris}"
    );
    for t in 0..m.tris.len() as u32 {
        let c = m.corners(t);
        let centre = pt(
            (c[0].x + c[1].x + c[2].x) / 3.0,
            (c[0].y + c[1].y + c[2].y) / 3.0,
        );
        let face = f.of_tri[t as usize];
        assert!(!f.dead[face as usize], "triangle {t} in a dropped face");
        // The slot at each of the triangle's corners on its face's boundary is that edge's.
        for i in 0..3 {
            let k = f.corner[3 * t as usize + i];
            if k != NONE {
                assert_eq!(f.face[k as usize], face);
                assert_eq!(f.vertex[k as usize], m.tris[t as usize][i]);
                assert_eq!(
                    f.sector[k as usize],
                    m.sector[3 * t as usize + i],
                    "triangle {t} corner {i}'s fan"
                );
                assert_eq!(f.open[k as usize], m.open[3 * t as usize + i]);
            }
        }
        // (A sliver's rounded centre may fall a hair outside it — an edge dragged through
        // another ring's corner leaves one — and says nothing then.)
        let inside =
            (0..3).all(|i| orient(c[i], c[(i + 1) % 3], centre) == Orientation::CounterClockwise);
        assert!(
            !inside
                || f.slots(face).all(|k| {
                    let r = f.slots(face);
                    let next = r.start + (k - r.start + 1) % r.len();
                    orient(p(k), p(next), centre) == Orientation::CounterClockwise
                })
        );
    }
}

#[test]
fn a_corridor_is_one_face() {
    // A 1-wide corridor round a 3 × 1 block in a 5 × 3 box: four rectangles' worth of
    // triangles merge into few faces (a straight corner allowed), and the path is the same.
    let mesh = NavMesh::build(
        &[
            square(1.0, 1.0, 1.0),
            square(2.0, 1.0, 1.0),
            square(3.0, 1.0, 1.0),
        ],
        world(5.0, 3.0),
    )
    .unwrap();
    check_faces(&mesh);
    assert!(
        mesh.faces.len() * 2 <= mesh.tris.len(),
        "{} faces of {} triangles",
        mesh.faces.len(),
        mesh.tris.len()
    );
    let p = search(&mesh, pt(0.5, 1.5), pt(4.5, 1.5)).unwrap();
    let want = 2.0 * (0.5f64.powi(2) + 0.5f64.powi(2)).sqrt() + 3.0;
    assert!((p.length - want).abs() < 1e-12, "{} vs {want}", p.length);
}

// Native only: proptest is a native dev-dependency.
#[cfg(not(target_arch = "wasm32"))]
mod props {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn merged_faces_search_as_the_triangles(
            (w, fill) in (4usize..20).prop_flat_map(|w| (Just(w), prop::collection::vec(0u8..100, w * w))),
            density in 5u8..50,
            pairs in prop::collection::vec((any::<prop::sample::Index>(), any::<prop::sample::Index>()), 1..8),
        ) {
            // Random grid maps (pinches, rooms, corridors with straight corners): the merged
            // faces are convex and tile the free region, and their search finds the length
            // the triangles' finds, or no path where it finds none.
            let blocked: Vec<bool> = fill.iter().map(|&c| c < density).collect();
            let (rings, free) = cells(&blocked, w);
            prop_assume!(free.len() >= 2);
            let Some(merged) = NavMesh::build(&rings, world(w as f64, w as f64)) else {
                return Ok(());
            };
            check_faces(&merged);
            let mut tri = merged.clone();
            tri.faces = faces::Faces::triangles(&tri);
            for (a, b) in &pairs {
                let (s, g) = (free[a.index(free.len())], free[b.index(free.len())]);
                let (m, t) = (search(&merged, s, g), search(&tri, s, g));
                prop_assert_eq!(m.is_some(), t.is_some(), "{:?} → {:?}", s, g);
                if let (Some(m), Some(t)) = (m, t) {
                    prop_assert!((m.length - t.length).abs() <= 1e-9 * t.length.max(1.0), "{:?} → {:?}: {} vs {}", s, g, m.length, t.length);
                }
            }
        }
    }
}
