#[cfg(not(target_arch = "wasm32"))]
use super::grid::{near_radius, rings_pay};
use super::taut::{taut, taut_side};
use super::*;
use crate::geom::segment_enters_polygon;
use crate::geom::{lcg, pt};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn square(x: f64, y: f64, s: f64) -> Ring {
    vec![pt(x, y), pt(x + s, y), pt(x + s, y + s), pt(x, y + s)]
}

#[test]
fn vertical_segment_blocked_exactly_but_not_by_the_paper() {
    let obs = vec![square(-1.0, 4.0, 2.0)];
    let mut idx = ObstacleIndex::new(&obs, true);
    assert!(idx.segment_blocked(pt(0.0, 0.0), pt(0.0, 10.0), [u32::MAX; 2]));
    assert!(idx.paper_detection(pt(0.0, 0.0), pt(0.0, 10.0)).is_none());
    // Along an edge is allowed.
    assert!(!idx.segment_blocked(pt(-1.0, 0.0), pt(-1.0, 10.0), [u32::MAX; 2]));
}

#[test]
fn a_vertex_on_another_edge_is_closed_both_ways() {
    // A V-notch from the top whose tip (2, 0) lies on the bottom edge (touching is
    // closed): the tip's own corner is reflex, yet below it is outside and beside it
    // inside. Small (tested whole) and big (through the edge grid: the left side split).
    let mut w = vec![
        pt(0.0, 0.0),
        pt(4.0, 0.0),
        pt(4.0, 4.0),
        pt(3.0, 4.0),
        pt(2.0, 0.0),
        pt(1.0, 4.0),
    ];
    let small = {
        let mut p = w.clone();
        p.push(pt(0.0, 4.0));
        p
    };
    w.extend((0..60).map(|k| pt(0.0, 4.0 - k as f64 / 15.0)));
    for obs in [small, w] {
        let mut idx = ObstacleIndex::new(std::slice::from_ref(&obs), false);
        let tip = pt(2.0, 0.0);
        let blocked = |idx: &mut ObstacleIndex, q| idx.segment_blocked(tip, q, [u32::MAX; 2]);
        assert!(!blocked(&mut idx, pt(2.0, -1.0)), "{} vertices", obs.len());
        assert!(!blocked(&mut idx, pt(2.0, 3.0)), "{} vertices", obs.len());
        assert!(blocked(&mut idx, pt(1.0, 1.0)), "{} vertices", obs.len());
        assert!(blocked(&mut idx, pt(3.5, 0.5)), "{} vertices", obs.len());
    }
}

#[test]
fn sliver_thinner_than_a_step() {
    // A wall 0.2 px thick between detection points x = 1 and x = 2.
    let obs = vec![vec![
        pt(1.4, -5.0),
        pt(1.6, -5.0),
        pt(1.6, 5.0),
        pt(1.4, 5.0),
    ]];
    let mut idx = ObstacleIndex::new(&obs, true);
    assert!(idx.segment_blocked(pt(0.0, 0.0), pt(3.0, 0.0), [u32::MAX; 2]));
    assert!(idx.paper_detection(pt(0.0, 0.0), pt(3.0, 0.0)).is_none());
    let why = explain_exact(pt(0.0, 0.0), pt(3.0, 0.0), &obs, &Default::default(), true).unwrap();
    assert_eq!(why.edge, Some(3)); // enters through the left side x = 1.4
    assert!((why.point.x - 1.4).abs() < 1e-12);
}

#[test]
fn exact_graph_matches_naive_on_a_small_scene() {
    let obs = vec![
        square(2.0, 2.0, 2.0),
        square(6.0, 0.0, 3.0),
        square(3.0, 6.0, 1.0),
    ];
    let g = build_visibility(
        pt(0.0, 0.0),
        pt(10.0, 8.0),
        &obs,
        &VisibilityOptions::new(VisibilityMethod::Exact, true),
    );
    let naive = build_visibility(
        pt(0.0, 0.0),
        pt(10.0, 8.0),
        &obs,
        &VisibilityOptions {
            build: ExactBuild::Naive,
            ..VisibilityOptions::default()
        },
    );
    // Every pruned edge is visible in the full graph.
    for e in &g.edges {
        assert!(naive.edges.contains(e), "{e:?}");
    }
    let general = build_visibility(
        pt(0.0, 0.0),
        pt(10.0, 8.0),
        &obs,
        &VisibilityOptions::new(VisibilityMethod::Exact, false),
    );
    for e in &general.edges {
        assert!(naive.edges.contains(e), "{e:?}");
    }
}

/// A comb of `teeth` teeth on a bar (4 vertices a tooth, corners lined up along axes).
fn comb(teeth: usize) -> Ring {
    let mut p = vec![pt(0.0, 30.0)];
    for t in 0..teeth {
        let x = 4.0 * t as f64;
        p.extend([pt(x, 2.0), pt(x + 2.0, 2.0), pt(x + 2.0, 20.0)]);
        if t + 1 < teeth {
            p.push(pt(x + 4.0, 20.0));
        }
    }
    p.push(pt(4.0 * teeth as f64 - 2.0, 30.0));
    p
}

#[test]
fn the_edge_grid_answers_as_the_whole_polygon_test() {
    // Random segments between lattice points (many collinear with the teeth's edges and
    // through their corners) on a comb big enough for the edge grid, in both orientations.
    for reverse in [false, true] {
        let mut poly = comb(30);
        if reverse {
            poly.reverse();
        }
        assert!(poly.len() > edges::BIG_POLYGON);
        let mut idx = ObstacleIndex::new(std::slice::from_ref(&poly), false);
        assert!(idx.edge_grid.covers(0));
        let mut next = lcg(12345);
        for _ in 0..4000 {
            let mut p = || pt(next(125) as f64 - 2.0, next(36) as f64 - 2.0);
            let (u, v) = (p(), p());
            assert_eq!(
                idx.segment_blocked(u, v, [u32::MAX; 2]),
                segment_enters_polygon(u, v, &idx.polygons[0].clone()),
                "{u:?} {v:?} reverse {reverse}"
            );
            assert_eq!(
                idx.edge_grid.strictly_inside(u, &idx.polygons[0], 0),
                crate::geom::point_strictly_inside_nonzero(u, &idx.polygons[0]),
                "{u:?}"
            );
        }
    }
}

#[test]
fn the_edge_grid_finds_the_shared_corners_of_the_whole_polygon_test() {
    // Random lattice outlines on a 7 × 7 board (vertices on other edges, edges crossing,
    // vertices repeated), small and big, several to a scene: the grid's shared corners are
    // [`crate::geom::shared_corner`]'s.
    let mut next = lcg(2024);
    let mut found = 0;
    for _ in 0..200 {
        let polys: Vec<Ring> = (0..1 + next(3))
            .map(|_| {
                let big = next(2) == 0;
                let n = 3 + next(if big { 70 } else { 8 }) as usize;
                (0..n).map(|_| pt(next(7) as f64, next(7) as f64)).collect()
            })
            .collect();
        let idx = ObstacleIndex::new(&polys, false);
        for (pi, p) in idx.polygons.iter().enumerate() {
            for i in 0..p.len() {
                let want = crate::geom::shared_corner(p, i);
                found += usize::from(want);
                assert_eq!(idx.edge_grid.shared(pi, i), want, "{p:?} vertex {i}");
            }
        }
    }
    assert!(found > 100, "{found}");
}

#[test]
fn a_comb_is_answered_on_demand_with_the_full_graphs_length() {
    // The teeth's tips line up: before the on-demand pass kept only the nearest corner
    // along each axis and skipped reflex corners, the query ran past its budget and the
    // full build took minutes at 10,000 vertices.
    let poly = comb(150);
    let (s, goal) = (pt(1.0, 0.5), pt(4.0 * 150.0 - 1.0, 40.0));
    let full = build_visibility(
        s,
        goal,
        std::slice::from_ref(&poly),
        &VisibilityOptions {
            convex: false,
            ..Default::default()
        },
    );
    let k = full.nodes.len();
    let want = crate::stages::path::dijkstra(k, &full.edges, &full.lengths, false).length;
    let mut lazy = LazyGraph::new(s, goal, std::slice::from_ref(&poly), false, None);
    let nodes = lazy.nodes().to_vec();
    let got = crate::stages::path::astar(&nodes, |u, from, out| {
        lazy.neighbours(u, from, out);
        !lazy.over_budget()
    })
    .expect("within the on-demand budget");
    assert!(
        (got.length - want).abs() <= 1e-9 * want,
        "{} vs {want}",
        got.length
    );
    assert!(
        lazy.passes() < k / 2,
        "{} passes over {k} nodes",
        lazy.passes()
    );
}

/// A scene big enough for the far occluder rings of the convex pass (about 1,200 convex
/// polygons of 3 to 9 corners on a jittered grid, with gaps to see through): the grid
/// build with them equals the rotational sweep, and a lazy graph expanded at every node
/// finds the same edges. Native only: the sweep takes seconds in the wasm test runner.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn far_occluder_rings_keep_every_edge() {
    let mut seed = 777u64;
    let mut next = || {
        seed = (seed * 48271) % 2147483647;
        seed as f64 / 2147483647.0
    };
    let mut obs: Vec<Ring> = Vec::new();
    for i in 0..35 {
        for j in 0..35 {
            let (cx, cy) = (
                30.0 * i as f64 + 8.0 * next(),
                30.0 * j as f64 + 8.0 * next(),
            );
            let (r, k, rot) = (
                3.0 + 7.0 * next(),
                3 + (next() * 7.0) as usize,
                next() * 6.3,
            );
            obs.push(
                (0..k)
                    .map(|t| {
                        let a = rot + std::f64::consts::TAU * t as f64 / k as f64;
                        pt(cx + r * a.cos(), cy + r * a.sin())
                    })
                    .collect(),
            );
        }
    }
    let (s, g) = (pt(-5.0, -5.0), pt(1060.0, 1055.0));
    let index = ObstacleIndex::new(&obs, true);
    assert!(rings_pay(&index, near_radius(&index, obs.len())));
    let grid = build_visibility(
        s,
        g,
        &obs,
        &VisibilityOptions::new(VisibilityMethod::Exact, true),
    );
    assert!(!grid.swept);
    let sweep = build_visibility(
        s,
        g,
        &obs,
        &VisibilityOptions {
            build: ExactBuild::Sweep,
            ..VisibilityOptions::default()
        },
    );
    assert_eq!(grid.edges, sweep.edges);
    let mut lazy = LazyGraph::new(s, g, &obs, true, None);
    let mut out = Vec::new();
    for u in 0..lazy.len() {
        lazy.neighbours(u, None, &mut out);
    }
    assert_eq!(lazy.graph().edges, grid.edges);
}

/// Random convex polygons of 3 to 10 corners on tilted ellipses of random size, kept
/// disjoint by their bounding circles (as the benchmark's random scenes): the outward
/// visit of the on-demand pass stops early there, and every node's edges must still be
/// the full build's, with the start on a polygon's edge and the goal on a vertex.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn the_outward_pass_finds_the_full_graphs_edges() {
    let mut seed = 4242u64;
    let mut next = || {
        seed = (seed * 48271) % 2147483647;
        seed as f64 / 2147483647.0
    };
    let side = 1400.0;
    let (mut obs, mut circles): (Vec<Ring>, Vec<(f64, f64, f64)>) = (vec![], vec![]);
    while obs.len() < 450 {
        let rad = 6.0 + 30.0 * next();
        let (cx, cy) = (rad + side * next(), rad + side * next());
        if circles
            .iter()
            .any(|&(x, y, q)| (cx - x).hypot(cy - y) < rad + q + 1.0)
        {
            continue;
        }
        circles.push((cx, cy, rad));
        let (k, rot, aspect) = (
            3 + (next() * 8.0) as usize,
            next() * 6.3,
            0.3 + 0.7 * next(),
        );
        obs.push(
            (0..k)
                .map(|t| {
                    let a = std::f64::consts::TAU * t as f64 / k as f64;
                    let (x, y) = (rad * a.cos(), rad * aspect * a.sin());
                    pt(
                        cx + x * rot.cos() - y * rot.sin(),
                        cy + x * rot.sin() + y * rot.cos(),
                    )
                })
                .collect(),
        );
    }
    let e = (obs[7][0] + obs[7][1].coords) / 2.0;
    for (s, g) in [(pt(0.0, 0.0), pt(side, side)), (e, obs[300][2])] {
        let full = build_visibility(s, g, &obs, &VisibilityOptions::default());
        assert!(!full.swept);
        let mut lazy = LazyGraph::new(s, g, &obs, true, None);
        let mut out = Vec::new();
        for u in 0..lazy.len() {
            lazy.neighbours(u, None, &mut out);
        }
        assert_eq!(lazy.graph().edges, full.edges);
    }
}

#[test]
fn the_taut_rule_keeps_the_side_a_path_bends_to() {
    // Corner (2, 0) of the square [0, 2]², reached from (−2, −1) (maths axes): the square
    // lies to the left of that line, so a path bending at the corner turns left (on to
    // (2, 2), say) or goes straight on; turning right is never shortest.
    let (from, u) = (pt(-2.0, -1.0), pt(2.0, 0.0));
    let side = taut_side(from, u, pt(0.0, 0.0), pt(2.0, 2.0)).expect("not along an edge");
    assert_eq!(side, Orientation::CounterClockwise);
    assert!(taut(from, u, pt(2.0, 2.0), side));
    assert!(taut(from, u, pt(6.0, 1.0), side), "straight on");
    assert!(!taut(from, u, pt(-6.0, -2.0), side), "straight back");
    assert!(!taut(from, u, pt(5.0, -3.0), side));
    // Along the edge line both neighbours may be on it: no side, no pruning.
    assert_eq!(
        taut_side(pt(-1.0, 0.0), u, pt(0.0, 0.0), pt(4.0, 0.0)),
        None
    );
}

#[test]
fn a_one_way_pass_finds_the_taut_edges_of_the_full_pass() {
    // Every corner, reached from every other node: the one-way pass keeps exactly the
    // full pass's edges on the taut side.
    let polys: Vec<Ring> = (0..12)
        .map(|i| {
            let (cx, cy) = (10.0 + 17.0 * (i % 4) as f64, 10.0 + 15.0 * (i / 4) as f64);
            (0..5)
                .map(|k| {
                    let a = 1.3 * k as f64 + 0.4 * i as f64;
                    pt(cx + 5.0 * a.cos(), cy + 5.0 * a.sin())
                })
                .collect::<Ring>()
        })
        .map(|p| crate::stages::obstacles::convexify_polygon(&p))
        .collect();
    let mut lazy = LazyGraph::new(pt(0.0, 0.0), pt(80.0, 50.0), &polys, true, None);
    let k = lazy.len();
    let (mut full, mut one_way, mut pruned) = (Vec::new(), Vec::new(), 0);
    for u in 1..k - 1 {
        for from in (0..k - 1).filter(|&f| f != u).step_by(7) {
            let mut fresh = LazyGraph::new(pt(0.0, 0.0), pt(80.0, 50.0), &polys, true, None);
            fresh.neighbours(u, Some(from), &mut one_way);
            lazy.neighbours(u, None, &mut full);
            let (pf, pu) = (lazy.nodes()[from], lazy.nodes()[u]);
            let owner = lazy.owners()[u].unwrap();
            let (prev, next) = neighbours_of(&polys, owner);
            let mut want: Vec<u32> = match taut_side(pf, pu, prev, next) {
                Some(side) => full
                    .iter()
                    .copied()
                    .filter(|&v| taut(pf, pu, lazy.nodes()[v as usize], side))
                    .collect(),
                None => full.clone(),
            };
            // (Whether the goal is seen comes from the goal's own pass, not from this one.)
            want.retain(|&v| v as usize != k - 1);
            one_way.retain(|&v| v as usize != k - 1);
            want.sort_unstable();
            one_way.sort_unstable();
            assert_eq!(one_way, want, "corner {u} from {from}");
            pruned += full.iter().filter(|&&v| v as usize != k - 1).count() - want.len();
        }
    }
    assert!(pruned > 0, "the rule pruned nothing");
}

/// Assert that an edited graph `g` answers each of `asks` (a corner, maybe the node it was
/// reached from; those past its nodes skipped) and each end as the graph made afresh does.
fn same_answers(
    g: &mut LazyGraph,
    fresh: &mut LazyGraph,
    asks: &[(usize, Option<usize>)],
    trial: usize,
) {
    let k = g.len();
    let (mut a, mut b) = (Vec::new(), Vec::new());
    let asked = asks
        .iter()
        .filter(|a| a.0 < k - 1 && a.1.is_none_or(|f| f < k));
    for (u, from) in asked.copied().chain([(0, None), (k - 1, None)]) {
        g.neighbours(u, from, &mut a);
        fresh.neighbours(u, from, &mut b);
        a.sort_unstable();
        b.sort_unstable();
        assert_eq!(a, b, "trial {trial}: node {u} from {from:?}");
    }
}

#[test]
fn an_obstacle_edit_leaves_every_corner_the_neighbours_a_fresh_graph_finds() {
    // A wall with two rooms joined by a door, furniture on slots in the rooms; corners
    // asked in every direction and one way (from a random node), then one piece moved:
    // the edited graph answers every question as a graph made afresh on the new map.
    use crate::geom::Polygon;
    use crate::stages::obstacles::build_obstacles_with_holes;
    use std::sync::Arc;
    let wall = square(0.0, 0.0, 100.0);
    let room = [
        4.0, 4.0, 46.0, 4.0, 46.0, 44.0, 54.0, 44.0, 54.0, 4.0, 96.0, 4.0, 96.0, 96.0, 54.0, 96.0,
        54.0, 56.0, 46.0, 56.0, 46.0, 96.0, 4.0, 96.0,
    ];
    let room: Ring = room.chunks(2).map(|c| pt(c[0], c[1])).collect();
    let mut next = lcg(5);
    let mut followed = 0;
    for trial in 0..60 {
        let mut input: Vec<Ring> = (0..6)
            .map(|i| {
                let (x, y) = (
                    12.0 + 12.0 * (i % 3) as f64 + 50.0 * (i / 3) as f64,
                    12.0 + 12.0 * next(7) as f64,
                );
                let n = 3 + next(4) as usize;
                let r = 2.5 + next(3) as f64 * 0.5;
                (0..n)
                    .map(|j| {
                        let a = 0.3 * trial as f64 + std::f64::consts::TAU * j as f64 / n as f64;
                        pt((x + r * a.cos()).round(), (y + r * a.sin()).round())
                    })
                    .collect()
            })
            .collect();
        input.push(wall.clone());
        let margin = if trial % 3 == 0 { 0.3 } else { 0.0 };
        let bands = |input: &[Ring]| {
            let mut polygons: Vec<Polygon> = input.iter().cloned().map(Polygon::from).collect();
            polygons[6].interiors = vec![room.clone()];
            let (rings, holes) =
                Holes::flatten(&build_obstacles_with_holes(&polygons, false, margin).inflated);
            (Arc::new(rings), holes)
        };
        let (start, goal) = (pt(8.0, 90.0), pt(90.0, 8.0));
        let (before, holes) = bands(&input);
        let mut g =
            LazyGraph::shared_with_holes(start, goal, Arc::clone(&before), &holes, false, None);
        let k = g.len();
        let asks: Vec<(usize, Option<usize>)> = (0..k / 2)
            .map(|_| {
                (
                    1 + next(k as u64 - 2) as usize,
                    (next(2) == 0).then(|| next(k as u64) as usize),
                )
            })
            .collect();
        let mut out = Vec::new();
        for &(u, from) in &asks {
            g.neighbours(u, from, &mut out);
        }
        let piece = next(6) as usize;
        let (dx, dy) = (next(7) as f64 - 3.0, next(7) as f64 - 3.0 + 0.5);
        input[piece]
            .iter_mut()
            .for_each(|p| *p = pt(p.x + dx, p.y + dy));
        let (after, holes) = bands(&input);
        assert_eq!(after.len(), before.len());
        if !g.edit_obstacles(&after, &holes, false, None) {
            continue;
        }
        followed += 1;
        let mut fresh =
            LazyGraph::shared_with_holes(start, goal, Arc::clone(&after), &holes, false, None);
        same_answers(&mut g, &mut fresh, &asks, trial);
    }
    assert!(followed >= 50, "{followed} of 60 edits followed");
}

#[test]
fn convex_edits_leave_every_corner_the_neighbours_a_fresh_graph_finds() {
    // Convex obstacles jittered on a grid (banded or not: bands that touch merge), corners
    // asked in every direction and one way; then runs of edits (an obstacle moved, a
    // vertex dragged, so hulls and vertex counts change), each followed in place: after
    // every one the edited graph answers every question, again, as a fresh graph.
    use crate::stages::obstacles::build_obstacles;
    use std::sync::Arc;
    let mut next = lcg(17);
    let (mut followed, mut edits) = (0, 0);
    for trial in 0..40 {
        let mut input: Vec<Ring> = (0..36)
            .map(|i| {
                let (x, y) = (
                    12.0 + 20.0 * (i % 6) as f64 + next(5) as f64,
                    12.0 + 20.0 * (i / 6) as f64 + next(5) as f64,
                );
                let (n, r) = (3 + next(5) as usize, 4.0 + next(4) as f64);
                let a0 = next(10) as f64 * 0.6;
                (0..n)
                    .map(|j| {
                        let a = a0 + std::f64::consts::TAU * j as f64 / n as f64;
                        pt((x + r * a.cos()).round(), (y + r * a.sin()).round())
                    })
                    .collect()
            })
            .collect();
        let margin = [0.0, 0.0, 1.5][trial % 3];
        let bands = |input: &[Ring]| Arc::new(build_obstacles(input, true, margin).rings());
        let (start, goal) = (pt(1.0, 1.0), pt(131.0, 129.0));
        let mut g = LazyGraph::shared(start, goal, bands(&input), true, None);
        let k = g.len();
        let asks: Vec<(usize, Option<usize>)> = (0..k / 2)
            .map(|_| {
                let u = 1 + next(k as u64 - 2) as usize;
                (u, (next(2) == 0).then(|| next(k as u64) as usize))
            })
            .collect();
        let mut out = Vec::new();
        for &(u, from) in &asks {
            g.neighbours(u, from, &mut out);
        }
        for _ in 0..6 {
            let piece = next(input.len() as u64) as usize;
            let (dx, dy) = (next(9) as f64 - 4.0, next(9) as f64 - 4.0 + 0.5);
            match next(4) {
                0 | 1 => input[piece]
                    .iter_mut()
                    .for_each(|p| *p = pt(p.x + dx, p.y + dy)),
                2 => input[piece][0] = pt(input[piece][0].x + 2.0 * dx, input[piece][0].y + dy),
                // Out past the other obstacles' box (a pass may have taken that as empty).
                _ => input[piece]
                    .iter_mut()
                    .for_each(|p| *p = pt(p.x - 30.0, p.y - 26.0)),
            }
            let after = bands(&input);
            edits += 1;
            if g.edit_obstacles(&after, &Default::default(), true, None) {
                followed += 1;
            } else {
                g = LazyGraph::shared(start, goal, Arc::clone(&after), true, None);
            }
            let mut fresh = LazyGraph::shared(start, goal, Arc::clone(&after), true, None);
            same_answers(&mut g, &mut fresh, &asks, trial);
        }
    }
    assert!(
        followed * 10 >= edits * 9,
        "{followed} of {edits} edits followed"
    );
}

#[test]
fn every_build_stops_at_the_work_cap() {
    let obs = vec![square(10.0, -2.0, 4.0), square(30.0, 3.0, 4.0)];
    let (s, t) = (pt(0.0, 0.0), pt(50.0, 0.0));
    let builds = [
        ExactBuild::Sweep,
        ExactBuild::default(),
        ExactBuild::Grid { budget: 0.0 },
    ];
    for convex in [true, false] {
        for method in [VisibilityMethod::Exact, VisibilityMethod::Paper] {
            for build in builds {
                let options = VisibilityOptions {
                    build,
                    ..VisibilityOptions::new(method, convex)
                };
                let g = build_visibility(s, t, &obs, &options);
                assert!(!g.truncated && !g.edges.is_empty(), "{options:?}");
                let capped = VisibilityOptions {
                    max_work: 0.0,
                    ..options
                };
                let g = build_visibility(s, t, &obs, &capped);
                assert!(g.truncated, "{capped:?}");
            }
        }
    }
}

#[test]
fn one_pass_containment_names_the_obstacle_the_index_names() {
    // Rooms in a wall with furniture in them (some touching, some banded, convexified or
    // not), probed on a quarter-pixel lattice and at every corner and side's middle:
    // the one pass over the rings answers as the built index.
    use crate::geom::Polygon;
    use crate::stages::obstacles::build_obstacles_with_holes;
    let room: Ring = [
        4.0, 4.0, 26.0, 4.0, 26.0, 20.0, 34.0, 20.0, 34.0, 4.0, 56.0, 4.0, 56.0, 36.0, 4.0, 36.0,
    ]
    .chunks(2)
    .map(|c| pt(c[0], c[1]))
    .collect();
    let mut next = lcg(11);
    for trial in 0..24 {
        let mut polygons: Vec<Polygon> = (0..5)
            .map(|i| {
                let (x, y) = (10.0 + 10.0 * i as f64, 10.0 + next(18) as f64);
                let n = 3 + next(5) as usize;
                let r = 2.0 + next(5) as f64;
                let ring: Ring = (0..n)
                    .map(|j| {
                        // Every other corner pulled in on the odd trials: concave pieces.
                        let k = if trial % 2 == 1 && j % 2 == 1 {
                            0.5
                        } else {
                            1.0
                        };
                        let a = 0.4 * trial as f64 + std::f64::consts::TAU * j as f64 / n as f64;
                        pt((x + k * r * a.cos()).round(), (y + k * r * a.sin()).round())
                    })
                    .collect();
                Polygon::from(ring)
            })
            .collect();
        let mut wall = Polygon::from(square(0.0, 0.0, 60.0));
        wall.interiors = vec![room.clone()];
        polygons.push(wall);
        let (convexify, margin) = (trial % 3 == 0, if trial % 4 == 0 { 0.7 } else { 0.0 });
        let made = build_obstacles_with_holes(&polygons, convexify, margin);
        let (rings, holes) = Holes::flatten(&made.inflated);
        let index = ObstacleIndex::with_holes(&rings, &holes, made.convex);
        let lattice =
            (0..=240).flat_map(|i| (0..=160).map(move |j| pt(i as f64 * 0.25, j as f64 * 0.25)));
        let on_rings = rings.iter().flat_map(|r| {
            (0..r.len()).flat_map(move |k| {
                let (a, b) = (r[k], r[(k + 1) % r.len()]);
                [a, pt((a.x + b.x) / 2.0, (a.y + b.y) / 2.0)]
            })
        });
        let mut inside = 0;
        for p in lattice.chain(on_rings) {
            let want = index.containing(p);
            inside += usize::from(want.is_some());
            assert_eq!(
                ObstacleIndex::containing_once(&rings, &holes, made.convex, p),
                want,
                "trial {trial} at {p:?}"
            );
        }
        assert!(
            inside > 100,
            "trial {trial}: the probes reach inside obstacles"
        );
    }
}
