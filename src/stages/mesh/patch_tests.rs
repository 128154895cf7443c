//! Tests of [`super::EditableMesh`]: patched meshes against fresh builds.

use super::*;
use crate::geom::pt;
use crate::stages::mesh::search;

fn rect(x: f64, y: f64, w: f64, h: f64) -> Ring {
    vec![pt(x, y), pt(x + w, y), pt(x + w, y + h), pt(x, y + h)]
}

fn world() -> Bbox {
    Bbox {
        min_x: 0.0,
        min_y: 0.0,
        max_x: 40.0,
        max_y: 40.0,
    }
}

/// The free area, each free triangle counter-clockwise and its neighbours agreeing.
fn checked_area(m: &NavMesh) -> f64 {
    let mut area = 0.0;
    for t in 0..m.tris.len() {
        let [a, b, c] = m.corners(t as u32);
        let twice = (b - a).perp(&(c - a));
        assert!(twice > 0.0, "triangle {t} is not counter-clockwise");
        area += twice / 2.0;
        for i in 0..3 {
            let x = m.adj[t][i];
            if x != NONE {
                let (u, j) = (x as usize / 3, x as usize % 3);
                assert_eq!(m.adj[u][j] as usize, 3 * t + i);
                assert_eq!(m.tris[u][j], m.tris[t][(i + 1) % 3]);
            }
        }
    }
    area
}

/// The free part an edit updated in place is the one its triangles make, worked out
/// whole: each edge's neighbour the free triangle with the reversed edge, the fans and
/// their walls those of [`super::super::fans`] on that adjacency (fans named alike up to
/// renaming), and each triangle found by the locator at its centre.
fn consistent(m: &NavMesh) -> Result<(), String> {
    let mut by_edge = HashMap::new();
    for (t, tri) in m.tris.iter().enumerate() {
        for i in 0..3 {
            if by_edge
                .insert((tri[i], tri[(i + 1) % 3]), 3 * t as u32 + i as u32)
                .is_some()
            {
                return Err(format!("edge {i} of triangle {t} twice"));
            }
        }
    }
    for (t, tri) in m.tris.iter().enumerate() {
        for i in 0..3 {
            let back = by_edge
                .get(&(tri[(i + 1) % 3], tri[i]))
                .copied()
                .unwrap_or(NONE);
            if m.adj[t][i] != back {
                return Err(format!(
                    "triangle {t} edge {i}: adj {} not {back}",
                    m.adj[t][i]
                ));
            }
        }
    }
    let (sector, open) = super::super::fans(&m.adj);
    if m.sector.len() != sector.len() || m.open != open {
        return Err("the fans' walls differ from a whole recount".into());
    }
    let mut names = HashMap::new();
    let mut back = HashMap::new();
    for (c, (&a, &b)) in m.sector.iter().zip(&sector).enumerate() {
        if *names.entry(a).or_insert(b) != b || *back.entry(b).or_insert(a) != a {
            return Err(format!("corner {c}: fan {a} where a recount has {b}"));
        }
        if m.sector[a as usize] != a {
            return Err(format!(
                "corner {c}: fan {a} not named by one of its corners"
            ));
        }
    }
    for t in 0..m.tris.len() as u32 {
        // At its corners and its centre: points its closed area holds (a sliver's
        // rounded centre may fall a hair outside it — an edge dragged through another
        // ring's corner leaves one — and then need not be located in it).
        let corners = m.corners(t);
        let centre = super::centre(corners);
        let held = corners
            .into_iter()
            .chain(m.holds(t, centre).then_some(centre));
        for (i, p) in held.enumerate() {
            if !m.locate(p).contains(&t) {
                return Err(format!("triangle {t} not located at its point {i}, {p:?}"));
            }
        }
    }
    Ok(())
}

/// The patched mesh answers as a fresh one: its free part whole ([`consistent`]), the
/// same free area, and the same lengths (1e-9) or no path between each pair of `probes`.
fn same_answers(patched: &NavMesh, fresh: &NavMesh, probes: &[Point]) -> Result<(), String> {
    consistent(patched)?;
    // The faces patched round the cavity: convex, tiling the free part, linked.
    crate::stages::mesh::tests::check_faces(patched);
    let (a, b) = (checked_area(patched), checked_area(fresh));
    if (a - b).abs() > 1e-9 * b.max(1.0) {
        return Err(format!("free area {a} against {b}"));
    }
    for s in probes {
        for g in probes {
            let (p, f) = (search(patched, *s, *g), search(fresh, *s, *g));
            let same = match (&p, &f) {
                (Some(p), Some(f)) => (p.length - f.length).abs() <= 1e-9 * f.length.max(1.0),
                (None, None) => true,
                _ => false,
            };
            if !same {
                return Err(format!(
                    "{s:?} → {g:?}: {:?} against {:?}",
                    p.map(|p| p.length),
                    f.map(|f| f.length)
                ));
            }
        }
    }
    Ok(())
}

/// The mesh followed through edits (`None`: no mesh) against a fresh build on `rings`:
/// both there or both not, and then [`same_answers`].
#[cfg(not(target_arch = "wasm32"))]
fn as_fresh(em: Option<&EditableMesh>, rings: &[Ring], probes: &[Point]) -> Result<(), String> {
    match (em, NavMesh::build(rings, world())) {
        (Some(m), Some(f)) => same_answers(m.mesh(), &f, probes),
        (None, None) => Ok(()),
        (m, f) => Err(format!(
            "followed {} against fresh {}",
            m.is_some(),
            f.is_some()
        )),
    }
}

#[test]
fn furniture_moved_inside_a_room_is_patched_and_answers_as_fresh() {
    // A walled room (outer ring, its free inside a clockwise hole) with furniture.
    let mut rings = vec![
        rect(0.0, 0.0, 40.0, 40.0),
        rect(10.0, 10.0, 4.0, 4.0),
        rect(20.0, 22.0, 3.0, 6.0),
    ];
    let hole: Ring = rect(2.0, 2.0, 36.0, 36.0).into_iter().rev().collect();
    rings.push(hole);
    let mut em = EditableMesh::new(rings.clone(), world()).unwrap();
    // The same edits told by ring (`edit_at`, as the planner tells an obstacle edit).
    let mut by_ring = EditableMesh::new(rings.clone(), world()).unwrap();
    let probes = [
        pt(3.0, 3.0),
        pt(37.0, 37.0),
        pt(15.0, 25.0),
        pt(12.0, 9.0),
        pt(1.0, 1.0),
    ];
    for (k, (dx, dy)) in [(0.5, 0.0), (0.5, 1.25), (-3.0, 2.0), (7.0, 7.5)]
        .into_iter()
        .enumerate()
    {
        rings[1] = rect(10.0 + dx, 10.0 + dy, 4.0, 4.0);
        // A wall corner dragged too: one vertex of the other piece.
        rings[2][2] = pt(23.0 + dy, 28.0 - dx);
        assert!(em.edit(rings.clone()).is_ok(), "edit {k}");
        let changes = vec![(1, rings[1].clone()), (2, rings[2].clone())];
        assert!(by_ring.edit_at(changes), "edit {k} by ring");
        let fresh = NavMesh::build(&rings, world()).unwrap();
        same_answers(em.mesh(), &fresh, &probes).unwrap();
        same_answers(by_ring.mesh(), &fresh, &probes).unwrap();
        // The old corners left the mesh: every vertex a triangle has is a ring's or a box's.
        for t in &em.mesh().tris {
            for &v in t {
                assert!(
                    em.uses[v as usize] > 0 || !em.strictly_inside(em.mesh().points[v as usize])
                );
            }
        }
    }
}

#[test]
fn a_corner_dragged_on_a_wall_along_the_edge_is_patched_near_it() {
    // A wall along the map's bottom edge (an L): its inner corner dragged; the patch
    // redoes the triangles round that corner and its two sides only (the wall's
    // other sides lie on the map's edge, where the patch does not go).
    let wall = vec![
        pt(0.0, 0.0),
        pt(40.0, 0.0),
        pt(40.0, 3.0),
        pt(20.0, 3.0),
        pt(20.0, 6.0),
        pt(0.0, 6.0),
    ];
    let mut rings = vec![wall, rect(25.0, 20.0, 4.0, 4.0), rect(8.0, 14.0, 3.0, 3.0)];
    let mut em = EditableMesh::new(rings.clone(), world()).unwrap();
    let probes = [pt(30.0, 10.0), pt(5.0, 39.0), pt(21.0, 4.0), pt(39.0, 39.0)];
    for (dx, dy) in [(0.75, 0.5), (1.5, 1.25), (-1.0, 2.0)] {
        rings[0][3] = pt(20.0 + dx, 3.0 + dy);
        let tris = em.tris.len();
        assert!(em.edit(rings.clone()).is_ok(), "{dx} {dy}");
        // The same corners, so as many triangles: the cavity's slots reused.
        assert_eq!(em.tris.len(), tris);
        let fresh = NavMesh::build(&rings, world()).unwrap();
        same_answers(em.mesh(), &fresh, &probes).unwrap();
    }
    // Dragged onto its own side (a ring through its own corner): no mesh, as fresh.
    rings[0][3] = pt(18.0, 6.0);
    assert!(em.edit(rings.clone()).is_err());
    assert!(NavMesh::build(&rings, world()).is_none());
}

#[test]
fn edits_at_the_edge_or_crossing_are_refused_and_a_fresh_build_decides() {
    let mut rings = vec![rect(5.0, 5.0, 4.0, 4.0), rect(20.0, 20.0, 4.0, 4.0)];
    let mut em = EditableMesh::new(rings.clone(), world()).unwrap();
    // Onto the map's edge: the box's sides are walls the patch does not redo.
    rings[0] = rect(0.0, 5.0, 4.0, 4.0);
    let back = em.edit(rings.clone()).unwrap_err();
    assert_eq!(back, rings);
    let mut em = EditableMesh::new(rings.clone(), world()).unwrap();
    // Across the other: no mesh, as a fresh build says.
    rings[1] = rect(2.0, 6.0, 4.0, 2.0);
    assert!(em.edit(rings.clone()).is_err());
    assert!(NavMesh::build(&rings, world()).is_none());
    // Nothing changed: kept as it is.
    let rings = vec![rect(5.0, 5.0, 4.0, 4.0)];
    let mut em = EditableMesh::new(rings.clone(), world()).unwrap();
    let before = em.mesh().tris.clone();
    assert!(em.edit(rings).is_ok());
    assert_eq!(em.mesh().tris, before);
}

/// Every ordered pair of two different `probes`.
#[cfg(not(target_arch = "wasm32"))]
fn pairs(probes: &[Point]) -> impl Iterator<Item = (Point, Point)> + '_ {
    let all = probes
        .iter()
        .flat_map(|&s| probes.iter().map(move |&g| (s, g)));
    all.filter(|(s, g)| s != g)
}

// Native only: proptest is a native dev-dependency.
#[cfg(not(target_arch = "wasm32"))]
mod props {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        #[test]
        fn random_edits_patch_as_fresh_builds(
            sizes in prop::collection::vec((1u8..=6, 1u8..=6), 16),
            moves in prop::collection::vec((0usize..16, 0usize..4, -6i8..7, -6i8..7, any::<bool>()), 1..8),
        ) {
            // A 4 × 4 grid of blocks in 10 × 10 cells (touching where a block fills its
            // cell), moved whole or one corner dragged by quarter pixels; the mesh
            // (patched, or built again where the patch does not apply) against a fresh one.
            let cell = |k: usize| (10.0 * (k % 4) as f64, 10.0 * (k / 4) as f64);
            let mut rings: Vec<Ring> = (sizes.iter().enumerate())
                .map(|(k, &(w, h))| {
                    let (x, y) = cell(k);
                    let (w, h) = (f64::from(w) * 10.0 / 6.0, f64::from(h) * 10.0 / 6.0);
                    rect(x + 5.0 - w / 2.0, y + 5.0 - h / 2.0, w, h)
                })
                .collect();
            let mut em = EditableMesh::new(rings.clone(), world());
            let probes: Vec<Point> = (0..4).flat_map(|i| [pt(0.5 + 10.0 * i as f64, 0.5), pt(9.7, 1.0 + 10.0 * i as f64)]).collect();
            for &(k, v, dx, dy, whole) in &moves {
                let (dx, dy) = (f64::from(dx) * 0.25, f64::from(dy) * 0.25);
                if whole {
                    rings[k].iter_mut().for_each(|p| *p = pt(p.x + dx, p.y + dy));
                } else {
                    rings[k][v] = pt(rings[k][v].x + dx, rings[k][v].y + dy);
                }
                em = match em.take() {
                    Some(mut m) => match m.edit(rings.clone()) {
                        Ok(()) => Some(m),
                        Err(back) => EditableMesh::new(back, world()),
                    },
                    None => EditableMesh::new(rings.clone(), world()),
                };
                let r = as_fresh(em.as_ref(), &rings, &probes);
                prop_assert!(r.is_ok(), "{:?}", r);
            }
        }

        #[test]
        fn many_edits_in_a_row_keep_the_faces_a_tiling_the_search_exact_on(
            fill in prop::collection::vec(0u8..100, 100),
            density in 5u8..40,
            pieces in prop::collection::vec((0usize..100, 1u8..=3), 1..5),
            moves in prop::collection::vec((0usize..5, 0usize..4, -8i8..9, -8i8..9, any::<bool>()), 8..40),
        ) {
            // A 10 × 10 grid map of 4-pixel cells (walls, pinches, corridors with straight
            // corners: faces that an edit splits and merges) with furniture in free cells,
            // moved whole or by a corner many times in a row, near walls and the map's
            // edge: after each edit (patched, or built again where the patch does not
            // apply) the faces are convex and tile the free part ([`check_faces`]) and
            // the search on them answers as a fresh build's.
            let blocked: Vec<bool> = fill.iter().map(|&c| c < density).collect();
            let mut rings: Vec<Ring> = (0..100)
                .filter(|&i| blocked[i])
                .map(|i| rect(4.0 * (i % 10) as f64, 4.0 * (i / 10) as f64, 4.0, 4.0))
                .collect();
            let walls = rings.len();
            let open: Vec<usize> = (0..100).filter(|&i| !blocked[i]).collect();
            prop_assume!(open.len() >= 4);
            for &(c, size) in &pieces {
                let i = open[c % open.len()];
                let s = f64::from(size);
                rings.push(rect(4.0 * (i % 10) as f64 + 2.0 - s / 2.0, 4.0 * (i / 10) as f64 + 2.0 - s / 2.0, s, s));
            }
            let probes: Vec<Point> = (0..6)
                .map(|k| open[k * 7 % open.len()])
                .map(|i| pt(4.0 * (i % 10) as f64 + 0.25, 4.0 * (i / 10) as f64 + 0.25))
                .collect();
            let mut em = EditableMesh::new(rings.clone(), world());
            for &(k, v, dx, dy, whole) in &moves {
                // The probes' paths before the edit, to check those it says it keeps.
                let before: Vec<_> = em.as_ref().map(|m| pairs(&probes).map(|(s, g)| (s, g, search(m.mesh(), s, g))).collect()).unwrap_or_default();
                let k = walls + k % pieces.len();
                let (dx, dy) = (f64::from(dx) * 0.25, f64::from(dy) * 0.25);
                if whole {
                    rings[k].iter_mut().for_each(|p| *p = pt(p.x + dx, p.y + dy));
                } else {
                    // A corner dragged while the piece stays convex (a ring whose sides
                    // overlap is another matter: see the report of session 18).
                    let mut r = rings[k].clone();
                    r[v] = pt(r[v].x + dx, r[v].y + dy);
                    let turn = |j: usize| crate::geom::orient(r[j], r[(j + 1) % 4], r[(j + 2) % 4]);
                    if (0..4).all(|j| turn(j) == crate::geom::Orientation::CounterClockwise) {
                        rings[k] = r;
                    }
                }
                em = match em.take() {
                    Some(mut m) => match m.edit_at(vec![(k, rings[k].clone())]) {
                        true => Some(m),
                        false => EditableMesh::new(rings.clone(), world()),
                    },
                    None => EditableMesh::new(rings.clone(), world()),
                };
                let r = as_fresh(em.as_ref(), &rings, &probes);
                prop_assert!(r.is_ok(), "{:?}", r);
                // A path the edit says it keeps is as long as a fresh build's.
                if let (Some(m), Some(fresh)) = (em.as_ref(), NavMesh::build(&rings, world())) {
                    for (s, g, path) in &before {
                        let Some(p) = path.as_ref().filter(|p| m.last_edit_keeps(*s, *g, p.length)) else {
                            continue;
                        };
                        let now = search(&fresh, *s, *g).map(|f| f.length);
                        prop_assert!(now.is_some_and(|l| (l - p.length).abs() <= 1e-9 * l.max(1.0)),
                            "{:?} → {:?}: kept {} against {:?}", s, g, p.length, now);
                    }
                }
            }
        }
    }
}

#[test]
fn a_piece_moved_round_a_room_a_hundred_times_keeps_few_faces_and_compacts() {
    // One piece of furniture dragged in small steps round a room with a pillar: every
    // edit patches, the faces stay about as few as a fresh build's (the greedy rule on
    // the triangles round the cavity), and the dropped faces' slots are given back.
    let mut rings = vec![rect(15.0, 15.0, 10.0, 3.0), rect(5.0, 5.0, 2.0, 2.0)];
    let mut em = EditableMesh::new(rings.clone(), world()).unwrap();
    let probes = [pt(1.0, 1.0), pt(39.0, 39.0), pt(20.0, 30.0), pt(38.0, 2.0)];
    let mut compacted = false;
    for k in 0..100 {
        let a = k as f64 * std::f64::consts::TAU / 100.0;
        let (x, y) = (19.0 - 13.0 * a.cos(), 16.5 - 13.0 * a.sin());
        rings[1] = rect((4.0 * x).round() / 4.0, (4.0 * y).round() / 4.0, 2.0, 2.0);
        let before = em.mesh().faces.vertex.len();
        assert!(em.edit_at(vec![(1, rings[1].clone())]), "edit {k}");
        compacted |= em.mesh().faces.vertex.len() < before;
        let fresh = NavMesh::build(&rings, world()).unwrap();
        same_answers(em.mesh(), &fresh, &probes).unwrap();
        let f = &em.mesh().faces;
        let live = f.dead.iter().filter(|&&d| !d).count();
        assert!(
            live <= 2 * fresh.faces.len(),
            "edit {k}: {live} faces against a fresh build's {}",
            fresh.faces.len()
        );
    }
    assert!(compacted, "no compaction in 100 edits");
}

#[test]
fn an_edit_far_from_a_path_keeps_it_one_near_it_or_round_an_end_does_not() {
    // A block the path from s to g bends round, and a piece far from it.
    let (s, g) = (pt(2.0, 20.0), pt(38.0, 20.0));
    let mut rings = vec![rect(18.0, 14.0, 4.0, 12.0), rect(4.0, 34.0, 2.0, 2.0)];
    let mut em = EditableMesh::new(rings.clone(), world()).unwrap();
    let length = search(em.mesh(), s, g).unwrap().length;
    // The far piece moved: kept, and a fresh build agrees.
    rings[1] = rect(4.5, 33.5, 2.0, 2.0);
    assert!(em.edit_at(vec![(1, rings[1].clone())]));
    assert!(em.last_edit_keeps(s, g, length));
    let fresh = search(&NavMesh::build(&rings, world()).unwrap(), s, g).unwrap();
    assert!((fresh.length - length).abs() <= 1e-9 * length);
    // The block made taller (its corners the path's bends): not kept; the way is longer.
    rings[0] = rect(18.0, 12.0, 4.0, 16.0);
    assert!(em.edit(rings.clone()).is_ok());
    assert!(!em.last_edit_keeps(s, g, length));
    let moved = search(em.mesh(), s, g).unwrap().length;
    assert!(moved > length + 1e-6, "{moved} against {length}");
    // Moved off the line between the ends (a shortcut opened): not kept.
    rings[0] = rect(18.0, 30.0, 4.0, 4.0);
    assert!(em.edit(rings.clone()).is_ok());
    assert!(!em.last_edit_keeps(s, g, moved));
    // Nothing changed: kept.
    assert!(em.edit(rings.clone()).is_ok());
    assert!(em.last_edit_keeps(s, g, 36.0));
}

#[test]
fn a_far_edit_of_a_room_round_the_ends_keeps_their_path_a_ring_put_round_them_does_not() {
    // The ends inside a room (a clockwise hole in a wall): its far corner dragged leaves
    // the windings round the ends as they were.
    let hole: Ring = rect(2.0, 2.0, 36.0, 36.0).into_iter().rev().collect();
    let mut moved = hole.clone();
    let corner = moved.iter().position(|p| *p == pt(38.0, 38.0)).unwrap();
    moved[corner] = pt(37.0, 37.5);
    let (s, g) = (pt(10.0, 20.0), pt(30.0, 20.0));
    let (olds, news) = (vec![hole.clone()], vec![moved]);
    assert!(region::leaves_ways([s, g], 20.0, &olds, &news));
    // The path's ellipse reached: not kept.
    assert!(!region::leaves_ways([s, g], 40.0, &olds, &news));
    // A ring put round both ends, far from them: the windings differ.
    assert!(!region::leaves_ways(
        [s, g],
        20.0,
        &[],
        &[rect(1.0, 1.0, 38.0, 38.0)]
    ));
    // The room's wall taken out (the same ring back as an exterior): differ too.
    let wall = rect(2.0, 2.0, 36.0, 36.0);
    assert!(!region::leaves_ways([s, g], 20.0, &olds, &[wall]));
}
