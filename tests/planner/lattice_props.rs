//! Touching scenes against the lattice oracle (issue 28): random lattice scenes of touching
//! triangles and quads with ends on edges and vertices, walls touching a bounded box,
//! furniture in a room, compared with an exact integer oracle that builds the blocked region
//! itself (tests/common/lattice.rs). Native only (proptest). `make test` runs a few dozen
//! cases of each; `PROPTEST_CASES=10000 cargo test --release --test planner lattice` the
//! long run (README, "Touching is closed").

#![cfg(not(target_arch = "wasm32"))]

use crate::oracle::{self, *};
use proptest::prelude::*;

#[path = "../common/lattice.rs"]
mod lattice;
use lattice::{Obstacle, World, Q};

/// What kind of touching scene a case builds.
#[derive(Debug, Clone, Copy)]
enum Kind {
    /// Triangles and quads on shared lattice points, unbounded.
    Touching,
    /// The same in a bounded box [0, 8]², points on its sides too (version 2).
    Boxed,
    /// A wall around a room [2, 8]² (a hole) with furniture on shared points (version 2).
    Room,
}

/// A ring of lattice points with 3 or 4 distinct vertices and no two consecutive edges on
/// one line (what the scene reader accepts and reads as drawn).
fn ring(pool: &[(i64, i64)], idx: &[usize], quad: bool) -> Option<Vec<(i64, i64)>> {
    let r: Vec<(i64, i64)> = idx[..if quad { 4 } else { 3 }]
        .iter()
        .map(|&i| pool[i % pool.len()])
        .collect();
    let n = r.len();
    let distinct = (0..n).all(|i| (i + 1..n).all(|j| r[i] != r[j]));
    let turns = (0..n).all(|i| {
        let (a, b, c) = (r[i], r[(i + 1) % n], r[(i + 2) % n]);
        (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0) != 0
    });
    (distinct && turns).then_some(r)
}

/// The case's oracle world, scene JSON, start and goal (rings the reader would refuse
/// are left out); `None` when none is left.
fn touching_case(
    kind: Kind,
    pool: &[(i64, i64)],
    rings: &[(bool, Vec<usize>)],
    ends: [(u8, usize, i64, (i64, i64)); 2],
) -> Option<(World, String, Q, Q)> {
    let q = |p: (i64, i64)| Q::int(p.0, p.1);
    let json_ring = |r: &[(i64, i64)]| {
        format!(
            "[{}]",
            r.iter()
                .map(|p| format!("[{},{}]", p.0, p.1))
                .collect::<Vec<_>>()
                .join(",")
        )
    };
    let mut obstacles = Vec::new();
    let mut json = Vec::new();
    for (quad, idx) in rings {
        let Some(r) = ring(pool, idx, *quad) else {
            continue;
        };
        json.push(json_ring(&r));
        obstacles.push(Obstacle {
            outer: r.iter().map(|&p| q(p)).collect(),
            holes: Vec::new(),
        });
    }
    let (wall, room) = (
        [(0, 0), (10, 0), (10, 10), (0, 10)],
        [(2, 2), (8, 2), (8, 8), (2, 8)],
    );
    if let Kind::Room = kind {
        json.push(format!(
            r#"{{"outer":{},"holes":[{}]}}"#,
            json_ring(&wall),
            json_ring(&room)
        ));
        obstacles.push(Obstacle {
            outer: wall.iter().map(|&p| q(p)).collect(),
            holes: vec![room.iter().map(|&p| q(p)).collect()],
        });
    }
    if obstacles.is_empty() {
        return None;
    }
    // An end: a pool point, a point a quarter, half or three quarters along an edge, or
    // any quarter-lattice point.
    let end = |(how, which, k, (x, y)): (u8, usize, i64, (i64, i64))| -> Q {
        let edges: Vec<(Q, Q)> = obstacles
            .iter()
            .flat_map(|o| std::iter::once(&o.outer).chain(&o.holes))
            .flat_map(|r| (0..r.len()).map(move |i| (r[i], r[(i + 1) % r.len()])))
            .collect();
        match how % 3 {
            0 => q(pool[which % pool.len()]),
            1 => {
                let (a, b) = edges[which % edges.len()];
                Q {
                    x: 4 * a.x + (b.x - a.x) * k as i128,
                    y: 4 * a.y + (b.y - a.y) * k as i128,
                    d: 4,
                }
            }
            _ => Q {
                x: x as i128,
                y: y as i128,
                d: 4,
            },
        }
    };
    let (s, g) = (end(ends[0]), end(ends[1]));
    let f = |p: Q| format!("[{},{}]", p.x as f64 / p.d as f64, p.y as f64 / p.d as f64);
    let head = match kind {
        Kind::Touching => String::new(),
        Kind::Boxed => r#""version":2,"width":8,"height":8,"bounded":true,"#.to_string(),
        Kind::Room => r#""version":2,"bounded":false,"#.to_string(),
    };
    let scene = format!(
        r#"{{{head}"start":{},"goal":{},"obstacles":[{}],"convexify":false}}"#,
        f(s),
        f(g),
        json.join(",")
    );
    let bounded = matches!(kind, Kind::Boxed).then_some((8, 8));
    Some((World { obstacles, bounded }, scene, s, g))
}

/// Plan the case and compare with the oracle: reachability exactly, length to 1e-9.
/// Ends at pinch points stand in the sector the planner's rule gives (the oracle's
/// `pinch_sector`); cases with an end at a pinch that the box makes or meets are skipped.
fn check_touching(case: Option<(World, String, Q, Q)>) -> Result<(), TestCaseError> {
    let Some((world, json, s, g)) = case else {
        return Ok(());
    };
    let Ok(want) = world.shortest(s, g) else {
        return Ok(());
    };
    if std::env::var("TP_COUNT").is_ok() {
        eprintln!("CASE {}", want.is_some());
    }
    let scene = turnpath::scene::Scene::from_json(&json)
        .map_err(|e| TestCaseError::fail(format!("{json}: {e}")))?;
    for (graph, p) in plans_on_both_graphs(&scene) {
        match want {
            None => prop_assert!(
                !p.reachable,
                "{} {:?}: the oracle finds no path, the planner {} along {:?}",
                json,
                graph,
                p.length,
                p.path
            ),
            Some(d) => {
                prop_assert!(
                    p.reachable,
                    "{} {:?}: the oracle finds {}, the planner says {:?}",
                    json,
                    graph,
                    d,
                    p.reason
                );
                prop_assert!(
                    (p.length - d).abs() <= 1e-9 * d.max(1.0),
                    "{} {:?}: length {} vs the oracle's {} ({:?})",
                    json,
                    graph,
                    p.length,
                    d,
                    p.path
                );
            }
        }
    }
    Ok(())
}

fn pool(n: i64, k: usize) -> impl Strategy<Value = Vec<(i64, i64)>> {
    prop::collection::vec((0..=n, 0..=n), k)
}

fn rings() -> impl Strategy<Value = Vec<(bool, Vec<usize>)>> {
    let shuffled = Just((0..6).collect::<Vec<usize>>()).prop_shuffle();
    prop::collection::vec((any::<bool>(), shuffled), 1..5)
}

fn ends(n: i64) -> impl Strategy<Value = [(u8, usize, i64, (i64, i64)); 2]> {
    let one = move || (0u8..3, 0usize..64, 1i64..4, (0..=4 * n, 0..=4 * n));
    [one(), one()]
}

proptest! {
    // The oracle is O(n³) in exact integers: a few dozen cases per kind in `make test`
    // (PROPTEST_CASES raises it).
    #![proptest_config(ProptestConfig::with_cases(oracle::cases(64)))]

    #[test]
    fn touching_obstacles_match_the_lattice_oracle(pool in pool(8, 6), rings in rings(), ends in ends(8)) {
        check_touching(touching_case(Kind::Touching, &pool, &rings, ends))?;
    }

    #[test]
    fn obstacles_touching_the_box_match_the_lattice_oracle(
        pool in prop::collection::vec((0i64..=8, 0i64..=8, 0u8..3), 6),
        rings in rings(),
        ends in ends(8),
    ) {
        // Points pushed onto the box's sides, so that obstacles touch the box.
        let pool: Vec<(i64, i64)> = pool.iter().map(|&(x, y, side)| match side {
            0 => (x, y),
            1 => (if x < 4 { 0 } else { 8 }, y),
            _ => (x, if y < 4 { 0 } else { 8 }),
        }).collect();
        check_touching(touching_case(Kind::Boxed, &pool, &rings, ends))?;
    }

    #[test]
    fn furniture_in_a_room_matches_the_lattice_oracle(pool in prop::collection::vec((2i64..=8, 2i64..=8), 6), rings in rings(), ends in ends(10)) {
        check_touching(touching_case(Kind::Room, &pool, &rings, ends))?;
    }
}

/// Issue 28 follow-up, found by the lattice property at 10,000 cases: a pocket walled in by
/// bow-ties and pinched to the outline at a rounded crossing (22/7, 2) that is also its
/// rightmost corner. The union's pinch cut and the pocket's bridge meet within 10⁻¹² px of
/// the crossing and leave a vertex lying on another edge of the polygon; the full graph's
/// segment test read that vertex's own two edges alone and let the path from the start
/// (on an obstacle's edge) through the obstacle to it (length 5.44 against the oracle's
/// 7.64). A vertex another edge touches no longer decides by its own corner.
#[test]
fn a_pocket_pinched_at_its_rightmost_corner_matches_the_lattice_oracle() {
    let pool = [(3, 2), (4, 2), (0, 0), (1, 7), (4, 0), (6, 5)];
    let rings = [
        (true, vec![0, 1, 3, 4]),
        (true, vec![0, 3, 2, 5]),
        (false, vec![3, 5, 0]),
        (false, vec![0, 2, 3]),
    ];
    let ends = [(2, 0, 1, (9, 26)), (2, 0, 1, (16, 8))];
    check_touching(touching_case(Kind::Touching, &pool, &rings, ends)).unwrap();
}
