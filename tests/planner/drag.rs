//! Drag frames on a map's mesh (issue 25 item 3): one planner keeps the search tree of the
//! end that stays put ([`turnpath::stages::mesh::SearchTree`]) and answers each frame from
//! it; every frame is checked against a fresh planner and the full exact graph. Native
//! only (proptest).

#![cfg(not(target_arch = "wasm32"))]

use crate::grid_maps::{self, Grid, Rng};
use crate::oracle;
use proptest::prelude::*;
use turnpath::geom::{pt, Point};
use turnpath::plan::{plan_with, GraphMode, Plan, PlanOptions, Planner};
use turnpath::scene::movingai::parse_movingai;
use turnpath::scene::occupancy::mask_obstacles;
use turnpath::scene::Scene;

fn meshed() -> PlanOptions<'static> {
    PlanOptions {
        graph: GraphMode::Mesh,
        ..Default::default()
    }
}

/// The scene of `g` (2 px a cell) with its walls simplified by `tolerance` px (0: as the
/// cells are; more moves ends beside a wall's chord onto its edge: `Plan::nudged`).
fn scene_of(g: &Grid, tolerance: f64) -> Scene {
    let map = parse_movingai(&g.map_text(), grid_maps::CELL_PX).expect("map");
    Scene::from_json(&map.scene_json(false, tolerance)).expect("scene")
}

/// The kept planner's frame `kept` answers as a fresh planner on the mesh and the full
/// exact graph: the same reachability, reason and moved ends, lengths to 1e-9 (relative),
/// a path from the start to the goal.
fn same(s: &Scene, kept: &Plan, what: &str) -> Result<(), TestCaseError> {
    let fresh = plan_with(s, &meshed());
    let full = plan_with(
        s,
        &PlanOptions {
            graph: GraphMode::Full,
            ..Default::default()
        },
    );
    prop_assert_eq!(kept.reachable, fresh.reachable, "{}", what);
    prop_assert_eq!(kept.reachable, full.reachable, "{}", what);
    prop_assert_eq!(&kept.reason, &fresh.reason, "{}", what);
    prop_assert_eq!(kept.nudged, fresh.nudged, "{}", what);
    if full.reachable {
        let tol = 1e-9 * full.length.max(1.0);
        prop_assert!(
            (kept.length - full.length).abs() <= tol,
            "{}: kept {} vs full {}",
            what,
            kept.length,
            full.length
        );
        prop_assert!(
            (kept.length - fresh.length).abs() <= tol,
            "{}: kept {} vs fresh {}",
            what,
            kept.length,
            fresh.length
        );
        prop_assert_eq!(kept.path.first(), Some(&s.start), "{}", what);
        prop_assert_eq!(kept.path.last(), Some(&s.goal), "{}", what);
    } else {
        prop_assert_eq!(&kept.reason, &full.reason, "{}", what);
    }
    Ok(())
}

/// Free cells with three blocked sides (or the map's edge): dead ends, whose faces the
/// plain search never enters for another goal.
fn dead_ends(g: &Grid) -> Vec<usize> {
    let blocked = |x: isize, y: isize| {
        x < 0
            || y < 0
            || x >= g.w as isize
            || y >= g.h as isize
            || g.blocked[y as usize * g.w + x as usize]
    };
    (0..g.blocked.len())
        .filter(|&i| !g.blocked[i])
        .filter(|&i| {
            let (x, y) = ((i % g.w) as isize, (i / g.w) as isize);
            [(1, 0), (-1, 0), (0, 1), (0, -1)]
                .iter()
                .filter(|(dx, dy)| blocked(x + dx, y + dy))
                .count()
                >= 3
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(oracle::cases(48)))]

    #[test]
    fn drag_frames_on_a_kept_tree_plan_as_fresh_planners(
        (w, cells) in (6usize..26).prop_flat_map(|w| (Just(w), prop::collection::vec(0u8..100, w * w))),
        density in 5u8..45,
        simplified in any::<bool>(),
        start in any::<prop::sample::Index>(),
        frames in prop::collection::vec((0u8..10, any::<prop::sample::Index>(), -3.0..3.0f64, -3.0..3.0f64), 1..16),
    ) {
        // Random-fill maps (as simplified by the importer's default, now and then), the
        // start fixed and the goal moved a pixel or a few a frame (off the cells' centres,
        // into walls: nudged or refused), by jumps, into dead ends, in runs one way and
        // then back where the run began (the tree's keys lifted far past their goal's);
        // now and then the start moved instead (a tree from the goal), or a cell blocked
        // or freed between frames (the tree dropped with the mesh).
        let mut g = Grid::of_cells(w, cells.iter().map(|&c| c < density).collect());
        let tolerance = if simplified { turnpath::detect::SIMPLIFY_PX_DEFAULT } else { 0.0 };
        let mut s = scene_of(&g, tolerance);
        let free: Vec<usize> = (0..g.blocked.len()).filter(|&i| !g.blocked[i]).collect();
        prop_assume!(free.len() >= 2);
        s.start = g.centre(free[start.index(free.len())]);
        s.goal = g.centre(free[0]);
        let mut planner = Planner::default();
        let size = (2 * w) as f64;
        let near = |p: Point, dx: f64, dy: f64| pt((p.x + dx).clamp(0.0, size), (p.y + dy).clamp(0.0, size));
        for (step, (kind, at, dx, dy)) in frames.iter().enumerate() {
            match kind {
                0 => s.goal = g.centre(at.index(g.blocked.len())),
                1 => {
                    let ends = dead_ends(&g);
                    if !ends.is_empty() {
                        s.goal = near(g.centre(ends[at.index(ends.len())]), dx / 6.0, dy / 6.0);
                    }
                }
                2 => s.start = near(s.start, *dx, *dy),
                4 => {
                    let back = s.goal;
                    for k in 0..6 {
                        s.goal = near(s.goal, *dx, *dy);
                        let kept = planner.plan(&s, &meshed());
                        same(&s, &kept, &format!("step {step}, run {k}: {:?} → {:?}\n{}", s.start, s.goal, g.map_text()))?;
                    }
                    s.goal = back;
                }
                3 => {
                    // An edit: a cell flipped (under an end too: a new obstacle there).
                    let i = at.index(g.blocked.len());
                    g.blocked[i] = !g.blocked[i];
                    let mut e = scene_of(&g, tolerance);
                    (e.start, e.goal) = (s.start, s.goal);
                    s = e;
                }
                _ => s.goal = near(s.goal, *dx, *dy),
            }
            let kept = planner.plan(&s, &meshed());
            let what = format!("step {step} ({kind}): {:?} → {:?}\n{}", s.start, s.goal, g.map_text());
            same(&s, &kept, &what)?;
        }
    }
}

/// A bench kind's map (a 64-cell city's blocks) with its long problem's ends, the goal's
/// cell, and a planner that has planned it once.
fn city_planned() -> (Grid, Scene, [usize; 2], Planner) {
    let g = grid_maps::city(64, &mut Rng(7));
    let mut s = scene_of(&g, 0.0);
    let [sx, sy, gx, gy] = g.long_problems(1, &mut Rng(11))[0];
    (s.start, s.goal) = (
        grid_maps::cell_centre(sx, sy),
        grid_maps::cell_centre(gx, gy),
    );
    let mut planner = Planner::default();
    planner.plan(&s, &meshed());
    (g, s, [gx, gy], planner)
}

#[test]
fn a_goal_dragged_round_a_circle_is_answered_from_the_tree() {
    // A bench kind's map (a city's blocks), the goal round a 3-cell circle as the bench
    // drags it, twice round: the kept planner's frames equal fresh ones and expand far
    // fewer search nodes (the second time round, next to none).
    let (g, mut s, [gx, gy], mut planner) = city_planned();
    let (mut kept, mut fresh) = ([0usize; 2], [0usize; 2]);
    for round in 0..2 {
        for k in 0..24 {
            let a = k as f64 * std::f64::consts::TAU / 24.0;
            let x = gx as f64 + (3.0 * a.cos()).round();
            let y = gy as f64 + (3.0 * a.sin()).round();
            if x < 0.0 || y < 0.0 || g.blocked[y as usize * g.w + x as usize] {
                continue;
            }
            s.goal = grid_maps::cell_centre(x as usize, y as usize);
            planner.same_obstacles_next();
            let p = planner.plan(&s, &meshed());
            let f = plan_with(&s, &meshed());
            assert_eq!(p.reachable, f.reachable, "round {round}, frame {k}");
            assert!(
                (p.length - f.length).abs() <= 1e-9 * f.length.max(1.0),
                "round {round}, frame {k}: {} vs {}",
                p.length,
                f.length
            );
            kept[round] += p.expanded;
            fresh[round] += f.expanded;
        }
    }
    assert!(fresh[0] > 100, "a long path: {fresh:?}");
    assert!(
        2 * kept[0] < fresh[0],
        "first round: {kept:?} vs fresh {fresh:?}"
    );
    assert!(
        10 * kept[1] < fresh[1],
        "second round: {kept:?} vs fresh {fresh:?}"
    );
}

#[test]
fn a_goal_nudged_off_a_simplified_wall_while_dragged() {
    // A 14 × 10 room with a staircase in its top-left corner (pixels with x + y ≤ 6
    // blocked, as nudge.rs's test has it): the default simplification takes the chord
    // x + y = 8 over the stairs, which cuts corners off the free pixels beside them. A goal
    // dragged along them is planned from the wall's edge in its pixel, from the kept tree
    // too.
    let (w, h) = (14, 10);
    let wall = |x: usize, y: usize| x < 2 || y < 2 || x >= w - 2 || y >= h - 2 || x + y <= 6;
    let blocked: Vec<u8> = (0..w * h).map(|i| u8::from(wall(i % w, i / w))).collect();
    let tol = turnpath::detect::SIMPLIFY_PX_DEFAULT;
    let json = mask_obstacles(&blocked, w, h, tol)
        .scene(w, h, pt(10.5, 6.5), pt(8.5, 6.5), None, None)
        .to_json();
    let mut s = Scene::from_json(&json).unwrap();
    let mut planner = Planner::default();
    let mut nudged = 0;
    for (x, y) in [(5.0, 2.0), (4.0, 3.0), (3.0, 4.0), (2.0, 5.0)] {
        for k in 0..6 {
            s.goal = pt(x + 0.1 + 0.15 * k as f64, y + 0.1);
            let kept = planner.plan(&s, &meshed());
            nudged += usize::from(kept.nudged[1].is_some());
            same(&s, &kept, &format!("{:?}", s.goal)).unwrap();
        }
    }
    assert!(nudged >= 4, "{nudged} goals nudged");
}

#[test]
fn a_cell_blocked_under_the_start_is_not_planned_as_free_floor() {
    // A one-cell obstacle added in free space under the start (a kept planner's mesh
    // patched with a ring and no old one): the start is inside it, as a fresh planner says.
    let after = "type octile\nheight 9\nwidth 9\nmap\n@.@......\n......@.@\n@@@@@....\n.....@...\n.........\n.....@...\n.........\n..@..@...\n.........\n";
    let before = after.replace("......@.@", "........@");
    let scene = |text: &str| {
        let m = parse_movingai(text, grid_maps::CELL_PX).expect("map");
        let mut s = Scene::from_json(&m.scene_json(false, 0.0)).expect("scene");
        (s.start, s.goal) = (pt(13.0, 3.0), pt(15.0, 15.0));
        s
    };
    let (s0, s1) = (scene(&before), scene(after));
    let mut planner = Planner::default();
    assert!(planner.plan(&s0, &meshed()).reachable);
    let kept = planner.plan(&s1, &meshed());
    let fresh = plan_with(&s1, &meshed());
    assert!(!fresh.reachable);
    assert!(
        !kept.reachable,
        "kept planner found a path of {}",
        kept.length
    );
    assert_eq!(kept.reason, fresh.reason);
}

#[test]
fn a_goal_dragged_through_walls_after_the_idle_work_plans_as_fresh() {
    // As the browser bench drags: a 15-px circle across a city's blocks, so that some
    // frames put the goal inside a building. The idle work of a map's first plan
    // (`finish_passes`: the banded walls a blocked frame names) changes no answer.
    let (_, mut s, [gx, gy], mut planner) = city_planned();
    planner.finish_passes();
    let c = grid_maps::cell_centre(gx, gy);
    let mut blocked = 0;
    for k in 0..30 {
        let a = k as f64 * std::f64::consts::TAU / 30.0;
        s.goal = pt(c.x + 15.0 * a.cos(), c.y + 15.0 * a.sin());
        planner.same_obstacles_next();
        let p = planner.plan(&s, &meshed());
        blocked += usize::from(!p.reachable);
        same(&s, &p, &format!("frame {k}")).unwrap();
    }
    assert!(blocked > 0, "some frames' goals are inside a building");
}
