//! Planner properties over random scenes (native only: proptest does not run under the
//! wasm test runner): plans match the brute-force oracle of tests/common/oracle.rs, the
//! cached, swept and on-demand builds equal the full grid build, and the band stays within
//! 3 % of the round offset.

#![cfg(not(target_arch = "wasm32"))]

// The planner binary's one copy of the oracle (tests/planner.rs loads it).
use crate::oracle;
use oracle::*;

use proptest::prelude::*;
use turnpath::geom::{pt, Point, Ring, Vector};
use turnpath::plan::{plan, plan_with, GraphMode, PlanOptions, Planner, QueryBuild};
use turnpath::scene::VisibilityMethod;

fn regular(cx: f64, cy: f64, r: f64, n: usize, rot: f64) -> Ring {
    (0..n)
        .map(|j| {
            let a = rot + std::f64::consts::TAU * j as f64 / n as f64;
            pt((cx + r * a.cos()).round(), (cy + r * a.sin()).round())
        })
        .collect()
}

fn star(cx: f64, cy: f64, r: f64, n: usize, rot: f64) -> Ring {
    (0..2 * n)
        .map(|j| {
            let a = rot + std::f64::consts::PI * j as f64 / n as f64;
            let rr = if j % 2 == 0 { r } else { r * 0.45 };
            pt(cx + rr * a.cos(), cy + rr * a.sin())
        })
        .collect()
}

fn obstacle() -> impl Strategy<Value = (f64, f64, f64, usize, f64)> {
    (
        0.0..100.0f64,
        0.0..100.0f64,
        3.0..18.0f64,
        3usize..9,
        0.0..6.3f64,
    )
}

proptest! {
    // The sweep property skips scenes whose bands are not simple (about one in ten): a long
    // run needs room for as many skips.
    #![proptest_config(ProptestConfig {
        max_global_rejects: oracle::cases(96).max(1024),
        ..ProptestConfig::with_cases(oracle::cases(96))
    })]

    #[test]
    fn convex_scenes_match_the_oracle(
        obs in prop::collection::vec(obstacle(), 0..7),
        start in (0.0..100.0f64, 0.0..100.0f64),
        goal in (0.0..100.0f64, 0.0..100.0f64),
        margin in prop_oneof![Just(0.0), 0.0..4.0f64],
    ) {
        let polys: Vec<Ring> = obs.iter().map(|&(x, y, r, n, a)| regular(x, y, r, n, a)).collect();
        let mut s = scene(pt(start.0, start.1), pt(goal.0, goal.1), polys);
        s.margin = Some(margin);
        check_plan(&s);
    }

    #[test]
    fn dense_grids_match_the_oracle(
        jitter in prop::collection::vec((-8.0..8.0f64, -8.0..8.0f64, 5.0..14.0f64, 3usize..7, 0.0..6.3f64), 36),
        start in (-20.0..200.0f64, -20.0..200.0f64),
        goal in (-20.0..200.0f64, -20.0..200.0f64),
    ) {
        // Many polygons on a 6×6 grid: exercises the occlusion shortcut of the exact build.
        let polys: Vec<Ring> = jitter
            .iter()
            .enumerate()
            .map(|(i, &(dx, dy, r, n, a))| regular(15.0 + 30.0 * (i % 6) as f64 + dx, 15.0 + 30.0 * (i / 6) as f64 + dy, r, n, a))
            .collect();
        check_plan(&scene(pt(start.0, start.1), pt(goal.0, goal.1), polys));
    }

    #[test]
    fn cached_builds_equal_full_builds(
        jitter in prop::collection::vec((-6.0..6.0f64, -6.0..6.0f64, 5.0..12.0f64, 3usize..8, 0.0..6.3f64), 25),
        start in (-10.0..160.0f64, -10.0..160.0f64),
        goal in (-10.0..160.0f64, -10.0..160.0f64),
        margin in prop_oneof![Just(0.0), 0.5..3.0f64],
        moves in prop::collection::vec((0usize..27, -9.0..9.0f64, -9.0..9.0f64), 1..12),
    ) {
        use turnpath::stages::obstacles::build_obstacles;
        use turnpath::stages::visibility::{build_visibility, VisibilityCache, VisibilityOptions};
        // A drag: each move shifts the start (0), the goal (1) or one obstacle, and the
        // cached build must give exactly the full build's graph.
        let mut polys: Vec<Ring> = jitter
            .iter()
            .enumerate()
            .map(|(i, &(dx, dy, r, n, a))| regular(15.0 + 30.0 * (i % 5) as f64 + dx, 15.0 + 30.0 * (i / 5) as f64 + dy, r, n, a))
            .collect();
        let (mut s, mut g) = (pt(start.0, start.1), pt(goal.0, goal.1));
        let mut cache = VisibilityCache::default();
        for step in 0..=moves.len() {
            if step > 0 {
                let (what, dx, dy) = moves[step - 1];
                match what {
                    0 => s += Vector::new(dx, dy),
                    1 => g += Vector::new(dx, dy),
                    i => {
                        let i = (i - 2) % polys.len();
                        for q in polys[i].iter_mut() {
                            *q += Vector::new(dx.round(), dy.round());
                        }
                    }
                }
            }
            let obs = build_obstacles(&polys, true, margin);
            let cached = cache.build(s, g, &obs.rings(), &VisibilityOptions::new(VisibilityMethod::Exact, true));
            let full = build_visibility(s, g, &obs.rings(), &VisibilityOptions::new(VisibilityMethod::Exact, true));
            prop_assert_eq!(&cached.edges, &full.edges, "step {} ({:?})", step, cache.last_build);
            prop_assert_eq!(&cached.lengths, &full.lengths);
            prop_assert_eq!(&cached.blocked, &full.blocked);
            prop_assert_eq!(&cached.nodes, &full.nodes);
        }
    }

    #[test]
    fn query_reuse_on_a_static_map_equals_fresh_plans(
        jitter in prop::collection::vec((-6.0..6.0f64, -6.0..6.0f64, 5.0..12.0f64, 3usize..8, 0.0..6.3f64), 25),
        convexify in any::<bool>(),
        margin in prop_oneof![Just(0.0), 0.5..3.0f64],
        ends in prop::collection::vec(((-10.0..160.0f64, -10.0..160.0f64), (-10.0..160.0f64, -10.0..160.0f64), 0usize..3, 0usize..3), 1..8),
    ) {
        // The start and goal move over a static map (onto vertices and edge midpoints
        // too; one end at a time, as a drag moves them, or both): the kept query graph
        // plans what a fresh planner plans.
        let polys: Vec<Ring> = jitter
            .iter()
            .enumerate()
            .map(|(i, &(dx, dy, r, n, a))| regular(15.0 + 30.0 * (i % 5) as f64 + dx, 15.0 + 30.0 * (i / 5) as f64 + dy, r, n, a))
            .collect();
        let mut s = scene(pt(0.0, 0.0), pt(1.0, 1.0), polys);
        s.convexify = convexify;
        s.margin = Some(margin);
        let mut planner = Planner::default();
        let bands = plan(&s).inflated;
        let mut queried = false;
        for (step, &(a, b, on, keep)) in ends.iter().enumerate() {
            if keep != 1 || step == 0 {
                s.start = pt(a.0, a.1);
            }
            if keep != 2 || step == 0 {
                s.goal = pt(b.0, b.1);
            }
            if on > 0 && !bands.is_empty() && keep != 1 {
                let q = &bands[step % bands.len()];
                s.start = if on == 1 { q[0] } else { pt((q[0].x + q[1].x) / 2.0, (q[0].y + q[1].y) / 2.0) };
            }
            let kept = planner.plan(&s, &PlanOptions::default());
            if queried {
                // (A query past its work budget falls back to the full build.)
                prop_assert_eq!(planner.last_query, QueryBuild::Reused);
            }
            queried = kept.graph == GraphMode::Query;
            let fresh = plan_with(&s, &PlanOptions { graph: GraphMode::Full, ..Default::default() });
            prop_assert_eq!(kept.reachable, fresh.reachable, "step {}", step);
            if fresh.reachable {
                prop_assert!((kept.length - fresh.length).abs() <= 1e-9 * fresh.length.max(1.0), "step {}: {} vs {}", step, kept.length, fresh.length);
            }
        }
    }

    #[test]
    fn rotational_sweep_equals_the_grid_build(
        jitter in prop::collection::vec((-8.0..8.0f64, -8.0..8.0f64, 3.0..14.0f64, 3usize..9, 0.0..6.3f64), 1..30),
        start in (-20.0..200.0f64, -20.0..200.0f64),
        goal in (-20.0..200.0f64, -20.0..200.0f64),
        margin in prop_oneof![Just(0.0), 0.5..3.0f64],
        on_boundary in 0usize..3,
    ) {
        use turnpath::stages::obstacles::build_obstacles;
        use turnpath::stages::visibility::{build_visibility, ExactBuild, VisibilityOptions};
        let polys: Vec<Ring> = jitter
            .iter()
            .enumerate()
            .map(|(i, &(dx, dy, r, n, a))| regular(15.0 + 30.0 * (i % 6) as f64 + dx, 15.0 + 30.0 * (i / 6) as f64 + dy, r, n, a))
            .collect();
        let obs = build_obstacles(&polys, true, margin);
        let mut s = pt(start.0, start.1);
        let g = pt(goal.0, goal.1);
        if on_boundary > 0 {
            // The start on a banded obstacle's vertex or edge midpoint.
            let q = &obs.inflated[0].exterior;
            s = if on_boundary == 1 { q[0] } else { pt((q[0].x + q[1].x) / 2.0, (q[0].y + q[1].y) / 2.0) };
        }
        let grid = build_visibility(s, g, &obs.rings(), &VisibilityOptions::new(VisibilityMethod::Exact, true));
        let sweep = build_visibility(s, g, &obs.rings(), &VisibilityOptions { build: ExactBuild::Sweep, ..VisibilityOptions::default() });
        prop_assert_eq!(&sweep.edges, &grid.edges);
        // A spent budget hands over to the sweep mid-build: same graph.
        let handed = build_visibility(s, g, &obs.rings(), &VisibilityOptions { build: ExactBuild::Grid { budget: 0.0 }, ..VisibilityOptions::new(VisibilityMethod::Exact, true) });
        prop_assert!(handed.swept);
        prop_assert_eq!(&handed.edges, &grid.edges);
        prop_assert_eq!(&handed.lengths, &grid.lengths);
    }

    #[test]
    fn concave_sweep_equals_the_grid_build(
        obs in prop::collection::vec(obstacle(), 1..7),
        start in (0.0..100.0f64, 0.0..100.0f64),
        goal in (0.0..100.0f64, 0.0..100.0f64),
        margin in prop_oneof![Just(0.0), 0.5..3.0f64],
        on_boundary in 0usize..3,
    ) {
        use turnpath::stages::obstacles::build_obstacles;
        use turnpath::stages::visibility::{build_visibility, ExactBuild, VisibilityOptions};
        let polys: Vec<Ring> = obs.iter().map(|&(x, y, r, n, a)| star(x, y, r, n, a)).collect();
        let bands = build_obstacles(&polys, false, margin);
        prop_assume!(bands.rings().iter().all(|p| turnpath::geom::is_simple(p)));
        let mut s = pt(start.0, start.1);
        let g = pt(goal.0, goal.1);
        // The start on a band's vertex, or an edge's rounded midpoint (on it or an ulp
        // off it: both builds decide exactly).
        if on_boundary > 0 {
            let q = &bands.inflated[0].exterior;
            s = if on_boundary == 1 { q[0] } else { pt((q[0].x + q[1].x) / 2.0, (q[0].y + q[1].y) / 2.0) };
        }
        let grid = build_visibility(s, g, &bands.rings(), &VisibilityOptions::new(VisibilityMethod::Exact, false));
        let sweep = build_visibility(s, g, &bands.rings(), &VisibilityOptions { build: ExactBuild::Grid { budget: 0.0 }, ..VisibilityOptions::new(VisibilityMethod::Exact, false) });
        prop_assert!(sweep.swept);
        prop_assert_eq!(&sweep.edges, &grid.edges);
    }

    #[test]
    fn concave_scenes_match_the_oracle(
        obs in prop::collection::vec(obstacle(), 0..5),
        start in (0.0..100.0f64, 0.0..100.0f64),
        goal in (0.0..100.0f64, 0.0..100.0f64),
    ) {
        let polys: Vec<Ring> = obs.iter().map(|&(x, y, r, n, a)| star(x, y, r, n, a)).collect();
        let mut s = scene(pt(start.0, start.1), pt(goal.0, goal.1), polys);
        s.convexify = false;
        check_plan(&s);
    }

    #[test]
    fn concave_scenes_with_bands_match_the_oracle(
        obs in prop::collection::vec(obstacle(), 1..5),
        start in (0.0..100.0f64, 0.0..100.0f64),
        goal in (0.0..100.0f64, 0.0..100.0f64),
        margin in 0.5..6.0f64,
    ) {
        // Stars' notches are often narrower than the band: the bands overlap
        // themselves and each other.
        let polys: Vec<Ring> = obs.iter().map(|&(x, y, r, n, a)| star(x, y, r, n, a)).collect();
        let mut s = scene(pt(start.0, start.1), pt(goal.0, goal.1), polys.clone());
        s.convexify = false;
        s.margin = Some(margin);
        let p = check_plan(&s);
        // Every band edge with free space on one side keeps the margin from every
        // obstacle (a room's ring too: rooms are rings of their own, never bridged).
        let regions = band_regions(&p);
        for band in p.inflated.iter() {
            let nb = band.len();
            let edge = |j: usize| (band[j], band[(j + 1) % nb]);
            for j in 0..nb {
                let (a, b) = edge(j);
                let (m, t) = (a + (b - a) * 0.5, b - a);
                let n = Vector::new(-t.y, t.x) * (1e-6 / t.norm().max(1e-300));
                let inside = |q: Point| regions.iter().any(|r| inside_region(q, r));
                if inside(m + n) && inside(m - n) {
                    continue;
                }
                for (i, o) in polys.iter().enumerate() {
                    let d = dist_segment_polygon(a, b, o);
                    prop_assert!(d >= margin - 1e-9, "band edge {j} is {d} from obstacle {i}");
                }
            }
        }
    }

    #[test]
    fn touching_concave_shapes_match_the_oracle(
        cells in prop::collection::vec((0usize..4, 0usize..4, 0usize..4), 2..7),
        start in (-5.0..45.0f64, -5.0..45.0f64),
        goal in (-5.0..45.0f64, -5.0..45.0f64),
        margin in prop_oneof![Just(0.0), 0.0..3.0f64],
    ) {
        // L shapes on a 10-unit grid in four turns: they touch at corners and along
        // edges, and overlap.
        let polys: Vec<Ring> = cells
            .iter()
            .map(|&(cx, cy, turn)| {
                let (x, y) = (10.0 * cx as f64, 10.0 * cy as f64);
                let l = [(0.0, 0.0), (10.0, 0.0), (10.0, 5.0), (5.0, 5.0), (5.0, 10.0), (0.0, 10.0)];
                l.iter()
                    .map(|&(u, v)| {
                        let (u, v) = match turn {
                            0 => (u, v),
                            1 => (10.0 - v, u),
                            2 => (10.0 - u, 10.0 - v),
                            _ => (v, 10.0 - u),
                        };
                        pt(x + u, y + v)
                    })
                    .collect()
            })
            .collect();
        let mut s = scene(pt(start.0, start.1), pt(goal.0, goal.1), polys);
        s.convexify = false;
        s.margin = Some(margin);
        let p = check_plan(&s);
        // The rotational sweep (forced) gives the grid build's graph on these unions too.
        use turnpath::stages::visibility::{build_visibility, ExactBuild, VisibilityOptions};
        let grid = build_visibility(s.start, s.goal, &p.inflated, &VisibilityOptions::new(VisibilityMethod::Exact, false));
        let sweep = build_visibility(s.start, s.goal, &p.inflated, &VisibilityOptions { build: ExactBuild::Grid { budget: 0.0 }, ..VisibilityOptions::new(VisibilityMethod::Exact, false) });
        let simple = p.inflated.iter().all(|q| turnpath::geom::is_simple(q));
        prop_assert_eq!(sweep.swept, simple);
        prop_assert_eq!(&sweep.edges, &grid.edges);
    }

    #[test]
    fn band_is_within_three_percent_of_the_round_offset(
        obs in prop::collection::vec(obstacle(), 1..5),
        margin in 0.5..5.0f64,
    ) {
        use turnpath::stages::margin::inflate_convex_with_step;
        let polys: Vec<Ring> = obs.iter().map(|&(x, y, r, n, a)| regular(x, y, r, n, a)).collect();
        let mut s = scene(pt(-30.0, -30.0), pt(130.0, 130.0), polys);
        s.margin = Some(margin);
        let p = plan(&s);
        prop_assume!(p.reachable);
        // Near-round offset of the same obstacles (1° steps) as the reference optimum.
        let fine: Vec<Ring> = p.obstacles.iter().map(|o| inflate_convex_with_step(o, margin, 1f64.to_radians())).collect();
        let g = turnpath::stages::visibility::build_visibility(s.start, s.goal, &fine, &turnpath::stages::visibility::VisibilityOptions::new(VisibilityMethod::Exact, true));
        let opt = turnpath::stages::path::dijkstra(g.nodes.len(), &g.edges, &g.lengths, false).length;
        prop_assume!(opt.is_finite());
        prop_assert!(p.length <= opt * 1.03, "{} vs {}", p.length, opt);
    }
}

/// Two rooms joined by a door, as the one hole of a wall (120 × 100).
fn two_rooms() -> (Ring, Ring) {
    let wall = [0.0, 0.0, 120.0, 0.0, 120.0, 100.0, 0.0, 100.0];
    let wall = wall.chunks(2).map(|c| pt(c[0], c[1])).collect();
    let free = [
        4.0, 4.0, 56.0, 4.0, 56.0, 44.0, 64.0, 44.0, 64.0, 4.0, 116.0, 4.0, 116.0, 96.0, 64.0,
        96.0, 64.0, 56.0, 56.0, 56.0, 56.0, 96.0, 4.0, 96.0,
    ];
    (wall, free.chunks(2).map(|c| pt(c[0], c[1])).collect())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(oracle::cases(48)))]

    #[test]
    fn obstacle_edits_on_a_walled_map_plan_as_fresh_plans(
        slots in prop::sample::subsequence((0..56).collect::<Vec<usize>>(), 3..12),
        shapes in prop::collection::vec((2.5..4.0f64, 3usize..7, 0.0..6.3f64), 12),
        edits in prop::collection::vec((0usize..12, -3.0..3.0f64, -3.0..3.0f64, 0usize..3, -2.0..2.0f64), 2..8),
        margin in prop_oneof![Just(0.0), Just(0.0), 0.3..1.5f64],
        ends in ((6.0..54.0f64, 6.0..94.0f64), (66.0..114.0f64, 6.0..94.0f64)),
    ) {
        // Furniture in both rooms of a walled map (on slots 12 px apart, clear of the
        // walls) is moved, and one vertex at a time dragged (through its neighbours' line
        // too, so outlines cross themselves and the count of polygons changes): the kept
        // query graph, following each edit, plans what the full exact graph gives a fresh
        // planner.
        let furniture: Vec<Ring> = slots
            .iter()
            .zip(&shapes)
            .map(|(&k, &(r, n, a))| {
                let (x, y) = (12.0 + 12.0 * (k % 4) as f64 + 60.0 * (k / 28) as f64, 12.0 + 12.0 * ((k % 28) / 4) as f64);
                regular(x, y, r, n, a)
            })
            .collect();
        let (wall, room) = two_rooms();
        let mut polys = furniture;
        polys.push(wall);
        let mut s = scene(pt(ends.0 .0, ends.0 .1), pt(ends.1 .0, ends.1 .1), polys.clone());
        s.obstacles[polys.len() - 1].interiors = vec![room];
        s.convexify = false;
        s.bounded = true;
        s.margin = Some(margin);
        let mut planner = Planner::default();
        planner.plan(&s, &PlanOptions::default());
        for (step, &(which, dx, dy, how, t)) in edits.iter().enumerate() {
            let i = which % (polys.len() - 1);
            let o = &mut s.obstacles[i].exterior;
            // The first edit moves a piece at most 3.5 px, never by nothing.
            let (how, dx) = if step == 0 { (how % 2, dx + 0.5) } else { (how, dx) };
            match how {
                0 => o.iter_mut().for_each(|p| *p = pt(p.x + dx, p.y + dy)),
                1 => o[0] = pt(o[0].x + dx, o[0].y + dy),
                // Towards the next vertex and past it.
                _ => o[0] = pt(o[0].x + t * (o[1].x - o[0].x), o[0].y + t * (o[1].y - o[0].y)),
            }
            let simple = turnpath::geom::is_simple(&s.obstacles[i].exterior);
            let kept = planner.plan(&s, &PlanOptions::default());
            if step == 0 && margin == 0.0 && simple {
                // Furniture clear of the walls and of each other is followed in place (a
                // vertex dragged across its own outline is not: the repaired outline may
                // have many more corners than the few the edit moved, and a new graph is
                // the cheaper answer on a map this small).
                prop_assert_eq!(planner.last_query, QueryBuild::Edited);
            }
            let fresh = plan_with(&s, &PlanOptions { graph: GraphMode::Full, ..Default::default() });
            prop_assert_eq!(kept.reachable, fresh.reachable, "step {}", step);
            if fresh.reachable {
                prop_assert!((kept.length - fresh.length).abs() <= 1e-9 * fresh.length.max(1.0), "step {}: {} vs {}", step, kept.length, fresh.length);
            }
        }
    }

    #[test]
    fn obstacle_edits_on_convex_scenes_plan_as_fresh_plans(
        slots in prop::sample::subsequence((0..42).collect::<Vec<usize>>(), 16..42),
        shapes in prop::collection::vec((3.0..7.0f64, 3usize..9, 0.0..6.3f64, -3.0..3.0f64), 42),
        edits in prop::collection::vec((0usize..42, -4.0..4.0f64, -4.0..4.0f64, 0usize..3, -2.0..2.0f64), 2..8),
        margin in prop_oneof![Just(0.0), 0.3..3.0f64],
        ends in ((2.0..20.0f64, 2.0..128.0f64), (120.0..150.0f64, 2.0..128.0f64)),
    ) {
        // Convex obstacles (convexified, banded: bands that touch merge) on slots of a grid
        // are moved, and one vertex at a time dragged (through its neighbours' line too):
        // the kept query graph, following each edit, plans what the full exact graph gives a
        // fresh planner.
        let polys: Vec<Ring> = slots
            .iter()
            .zip(&shapes)
            .map(|(&k, &(r, n, a, j))| regular(14.0 + 20.0 * (k % 7) as f64 + j, 10.0 + 20.0 * (k / 7) as f64 - j, r, n, a))
            .collect();
        let mut s = scene(pt(ends.0 .0, ends.0 .1), pt(ends.1 .0, ends.1 .1), polys.clone());
        s.margin = Some(margin);
        let mut planner = Planner::default();
        planner.plan(&s, &PlanOptions::default());
        let (mut followed, mut planned, mut kinds) = (0, 0, Vec::new());
        for (step, &(which, dx, dy, how, t)) in edits.iter().enumerate() {
            let o = &mut s.obstacles[which % polys.len()].exterior;
            match how {
                0 => o.iter_mut().for_each(|p| *p = pt(p.x + dx, p.y + dy)),
                1 => o[0] = pt(o[0].x + dx, o[0].y + dy),
                _ => o[0] = pt(o[0].x + t * (o[1].x - o[0].x), o[0].y + t * (o[1].y - o[0].y)),
            }
            let kept = planner.plan(&s, &PlanOptions::default());
            if kept.reachable {
                planned += 1;
                followed += usize::from(matches!(planner.last_query, QueryBuild::Edited | QueryBuild::Reused));
            }
            kinds.push(planner.last_query.name());
            let fresh = plan_with(&s, &PlanOptions { graph: GraphMode::Full, ..Default::default() });
            prop_assert_eq!(kept.reachable, fresh.reachable, "step {}", step);
            if fresh.reachable {
                prop_assert!((kept.length - fresh.length).abs() <= 1e-9 * fresh.length.max(1.0), "step {}: {} vs {}", step, kept.length, fresh.length);
            }
        }
        // Most edits are followed in place (or change nothing); a merge or split of bands,
        // or a polygon with many band corners on a small map, may start afresh.
        prop_assert!(followed * 2 >= planned, "{} of {} edits followed: {:?}", followed, planned, kinds);
    }
}

/// A random-fill grid map's scene (the importer's, [`crate::grid_maps::map_scene`]) and the
/// centre of each free cell.
fn grid_scene(blocked: &[u8], w: usize) -> (turnpath::scene::Scene, Vec<Point>) {
    let g = crate::grid_maps::Grid::of_cells(w, blocked.iter().map(|&b| b != 0).collect());
    let free = (0..blocked.len()).filter(|&i| blocked[i] == 0);
    (g.scene(), free.map(|i| g.centre(i)).collect())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(oracle::cases(40)))]

    #[test]
    fn partial_passes_on_grid_maps_plan_the_full_graphs_length(
        (w, cells) in (8usize..28).prop_flat_map(|w| (Just(w), prop::collection::vec(0u8..100, w * w))),
        density in 5u8..35,
        ends in prop::collection::vec((any::<prop::sample::Index>(), any::<prop::sample::Index>(), 0usize..7, (0u32..101, 0u32..101)), 1..8),
    ) {
        // Random-fill maps (the benchmark's kinds, small), the ends moved over the free
        // cells on one planner (both, or one, or the goal one cell on as a drag's frame
        // moves it, or off the cells' centres by a fraction of a cell to a few cells, as
        // a pointer drags it): the partial passes (a corner tests a target only when the
        // search's bound reaches it; a drag's frame goes on with them, their keys kept
        // for the old goal while it moved less than a grid cell) plan the full exact
        // graph's length, and a fresh planner's.
        let blocked: Vec<u8> = cells.iter().map(|&c| u8::from(c < density)).collect();
        let (mut s, free) = grid_scene(&blocked, w);
        prop_assume!(free.len() >= 2);
        let mut planner = Planner::default();
        for (step, (a, b, keep, (fx, fy))) in ends.iter().enumerate() {
            if (*keep != 1 && *keep < 5) || step == 0 {
                s.start = free[a.index(free.len())];
            }
            if *keep >= 5 && step > 0 {
                // A pointer's frame: up to three cells each way, then off the centre of
                // the free cell nearest there (within it: the goal stays free).
                let (i, j) = (a.index(7) as f64 - 3.0, b.index(7) as f64 - 3.0);
                let to = pt(s.goal.x + 2.0 * i, s.goal.y + 2.0 * j);
                let c = free.iter().copied().min_by(|p, q| (*p - to).norm().total_cmp(&(*q - to).norm())).unwrap_or(s.goal);
                let f = |x: u32| (f64::from(x) / 100.0 - 0.5) * 1.8;
                s.goal = pt(c.x + f(*fx), c.y + f(*fy));
            } else if *keep >= 3 && step > 0 {
                // The nearest other free cell a cell to the right or below.
                let to = pt(s.goal.x + 2.0, s.goal.y + 2.0 * (*keep - 3) as f64);
                let near = free.iter().copied().filter(|&c| c != s.goal);
                s.goal = near.min_by(|p, q| (*p - to).norm().total_cmp(&(*q - to).norm())).unwrap_or(s.goal);
            } else if *keep != 2 || step == 0 {
                s.goal = free[b.index(free.len())];
            }
            let kept = planner.plan(&s, &PlanOptions { graph: GraphMode::Query, ..Default::default() });
            let once = plan(&s);
            let full = plan_with(&s, &PlanOptions { graph: GraphMode::Full, ..Default::default() });
            prop_assert_eq!(kept.graph, GraphMode::Query);
            prop_assert_eq!(kept.reachable, full.reachable, "step {}", step);
            prop_assert_eq!(once.reachable, full.reachable, "step {}", step);
            if full.reachable {
                let tol = 1e-9 * full.length.max(1.0);
                prop_assert!((kept.length - full.length).abs() <= tol, "step {}: kept {} vs full {}", step, kept.length, full.length);
                prop_assert!((once.length - full.length).abs() <= tol, "step {}: fresh {} vs full {}", step, once.length, full.length);
            }
        }
    }
}

/// The mesh query's options ([`GraphMode::Mesh`]).
fn meshed() -> PlanOptions<'static> {
    PlanOptions {
        graph: GraphMode::Mesh,
        ..Default::default()
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(oracle::cases(120)))]

    #[test]
    fn mesh_plans_grid_maps_at_the_full_graphs_length(
        (w, cells) in (6usize..32).prop_flat_map(|w| (Just(w), prop::collection::vec(0u8..100, w * w))),
        density in 5u8..45,
        ends in prop::collection::vec((any::<prop::sample::Index>(), any::<prop::sample::Index>(), 0usize..3), 1..6),
        margin in prop_oneof![Just(0.0), 0.1..1.2f64],
    ) {
        // Random-fill maps (diagonal pinches everywhere, free rooms walled in by blocked
        // cells), the ends moved on one planner: the mesh is built once and reused, and
        // every path is the full exact graph's length; with a band too (the walls' bands
        // are rings with holes, pinches closed where the bands meet).
        let blocked: Vec<u8> = cells.iter().map(|&c| u8::from(c < density)).collect();
        let (mut s, free) = grid_scene(&blocked, w);
        s.margin = Some(margin);
        prop_assume!(free.len() >= 2);
        let mut planner = Planner::default();
        let mut meshes = 0;
        for (step, (a, b, keep)) in ends.iter().enumerate() {
            if *keep != 1 || step == 0 {
                s.start = free[a.index(free.len())];
            }
            if *keep != 2 || step == 0 {
                s.goal = free[b.index(free.len())];
            }
            let kept = planner.plan(&s, &meshed());
            let full = plan_with(&s, &PlanOptions { graph: GraphMode::Full, ..Default::default() });
            prop_assert_eq!(kept.reachable, full.reachable, "step {}", step);
            if full.reachable {
                // Grid maps' outlines never cross: the mesh applies, built once.
                prop_assert_eq!(kept.graph, GraphMode::Mesh, "step {}", step);
                {
                    let reused = matches!(planner.last_query, QueryBuild::MeshReused);
                    prop_assert!(reused || planner.last_query == QueryBuild::Mesh, "step {}", step);
                    prop_assert!(step == 0 || reused || meshes == 0, "step {}: the mesh is kept", step);
                    meshes += 1;
                }
                let tol = 1e-9 * full.length.max(1.0);
                prop_assert!((kept.length - full.length).abs() <= tol, "step {}: mesh {} vs full {}", step, kept.length, full.length);
                prop_assert_eq!(kept.path.first(), Some(&s.start));
                prop_assert_eq!(kept.path.last(), Some(&s.goal));
            }
        }
    }

    #[test]
    fn mesh_plans_mazes_at_the_full_graphs_length(
        n in 10usize..36,
        corridor in 1usize..5,
        seed in 1u64..1_000_000,
        ends in prop::collection::vec((any::<prop::sample::Index>(), any::<prop::sample::Index>()), 1..5),
    ) {
        // Mazes (the benchmark's kind, small): corridors whose triangles merge into long
        // convex faces with straight corners where side corridors open; the mesh's path
        // is the full exact graph's length.
        let g = crate::grid_maps::maze(n, corridor, &mut crate::grid_maps::Rng(seed));
        let mut s = g.scene();
        let free: Vec<Point> = (0..g.blocked.len()).filter(|&i| !g.blocked[i]).map(|i| g.centre(i)).collect();
        prop_assume!(free.len() >= 2);
        let mut planner = Planner::default();
        for (step, (a, b)) in ends.iter().enumerate() {
            (s.start, s.goal) = (free[a.index(free.len())], free[b.index(free.len())]);
            let kept = planner.plan(&s, &meshed());
            let full = plan_with(&s, &PlanOptions { graph: GraphMode::Full, ..Default::default() });
            prop_assert_eq!(kept.reachable, full.reachable, "step {}", step);
            if full.reachable {
                prop_assert_eq!(kept.graph, GraphMode::Mesh, "step {}", step);
                let tol = 1e-9 * full.length.max(1.0);
                prop_assert!((kept.length - full.length).abs() <= tol, "step {}: mesh {} vs full {}", step, kept.length, full.length);
            }
        }
    }

    #[test]
    fn mesh_plans_polygon_scenes_at_the_full_graphs_length(
        obs in prop::collection::vec((obstacle(), any::<bool>()), 0..9),
        start in (0.0..100.0f64, 0.0..100.0f64),
        goal in (0.0..100.0f64, 0.0..100.0f64),
        convexify in any::<bool>(),
        margin in prop_oneof![Just(0.0), 0.0..4.0f64],
    ) {
        // Regular polygons and stars that overlap, touch or nest, with and without
        // convexify and a band: the mesh's path is the full exact graph's length.
        let polys: Vec<Ring> = obs
            .iter()
            .map(|&((x, y, r, n, a), concave)| if concave { star(x, y, r, n, a) } else { regular(x, y, r, n, a) })
            .collect();
        let mut s = scene(pt(start.0, start.1), pt(goal.0, goal.1), polys);
        s.convexify = convexify;
        s.margin = Some(margin);
        let m = plan_with(&s, &meshed());
        let full = plan_with(&s, &PlanOptions { graph: GraphMode::Full, ..Default::default() });
        prop_assert_eq!(m.reachable, full.reachable);
        if full.reachable {
            // Convex bands are disjoint rings (no rooms): the mesh applies. Overlapping
            // concave ones cross or bridge rooms, where the plan falls back to the query
            // graph (also checked here).
            if convexify {
                prop_assert_eq!(m.graph, GraphMode::Mesh);
            }
            let tol = 1e-9 * full.length.max(1.0);
            prop_assert!((m.length - full.length).abs() <= tol, "mesh {} vs full {}", m.length, full.length);
        }
    }
}
