//! Obstacle edits on generated grid maps (issue 25 item 3): the bench's edits
//! (benches/common/map_edits.rs: a piece of furniture moved, a wall corner dragged) on
//! maps of the bench's kinds (benches/common/grid_maps.rs), every frame planned by one
//! planner that follows the edit in place and checked against a fresh planner's full
//! exact graph on the edited scene.

use crate::grid_maps::{self, Grid, Rng};
use crate::map_edits::{self, Edit, Site};
use proptest::prelude::*;
use turnpath::geom::pt;
use turnpath::plan::{plan_with, GraphMode, Plan, PlanOptions, Planner, QueryBuild};
use turnpath::scene::movingai::parse_movingai;
use turnpath::scene::Scene;

/// One of the bench's map kinds, `n` cells a side.
fn grid(kind: usize, n: usize, rng: &mut Rng) -> Grid {
    match kind {
        0 => grid_maps::city(n, rng),
        1 => grid_maps::maze(n, 4, rng),
        2 => grid_maps::random(n, 10, rng),
        _ => grid_maps::rooms(n, 11, rng),
    }
}

/// The map's scene (2 px a cell) with the ends at its longest problem's cell centres, and
/// the cells of the ends.
fn map_scene(g: &Grid, rng: &mut Rng) -> Option<(Scene, [usize; 2])> {
    let map = parse_movingai(&g.map_text(), 2).ok()?;
    let mut scene = Scene::from_json(&map.scene_json(false, 0.0)).ok()?;
    let [sx, sy, gx, gy] = *g.long_problems(1, rng).first()?;
    let c = |x: usize, y: usize| pt(2.0 * x as f64 + 1.0, 2.0 * y as f64 + 1.0);
    (scene.start, scene.goal) = (c(sx, sy), c(gx, gy));
    Some((scene, [sy * g.w + sx, gy * g.w + gx]))
}

/// The furniture and wall-corner edits of the bench near the first path, `frames` each.
fn edits(g: &Grid, scene: &Scene, ends: &[usize; 2], frames: usize) -> Vec<Edit> {
    let first = plan_with(scene, &PlanOptions::default());
    let site = Site {
        g,
        scene,
        path: &first.path,
        ends,
        cell_px: 2.0,
        frames,
    };
    [map_edits::furniture(&site), map_edits::wall_corner(&site)]
        .into_iter()
        .flatten()
        .collect()
}

/// What a query plan shows of its graph (`visible`, `lengths`, see `LazyGraph::graph`):
/// sorted pairs each once, every one an edge of the full graph `full` over the same nodes,
/// each length the distance between its ends; none when the plan asked nothing.
fn shows_full_edges(kept: &Plan, full: &Plan) -> Result<(), String> {
    if kept.nodes != full.nodes {
        return Err("the query graph's nodes are not the full graph's".into());
    }
    if !kept.visible.windows(2).all(|w| w[0] < w[1]) {
        return Err("visible edges not sorted and each once".into());
    }
    if kept.reachable && kept.visible.is_empty() {
        return Err("a path and no edges shown".into());
    }
    let n = &kept.nodes;
    for (e, &l) in kept.visible.iter().zip(&kept.lengths) {
        if full.visible.binary_search(e).is_err() {
            return Err(format!("edge {e:?} is not the full graph's"));
        }
        if l != (n[e[1] as usize] - n[e[0] as usize]).norm() {
            return Err(format!("edge {e:?}: length {l}"));
        }
    }
    (kept.lengths.len() == kept.visible.len())
        .then_some(())
        .ok_or_else(|| "a length per edge".into())
}

/// Plan every frame of `edit` on `planner` (by `graph`: the query graph, or the map's
/// default, the mesh) and on a fresh planner's full graph: the lengths must agree (1e-9
/// relative). Returns how each frame's query graph or mesh was made.
fn follow(
    planner: &mut Planner,
    scene: &mut Scene,
    edit: &Edit,
    graph: GraphMode,
) -> Result<Vec<QueryBuild>, String> {
    let full = PlanOptions {
        graph: GraphMode::Full,
        ..Default::default()
    };
    let mut builds = Vec::new();
    for k in 0..edit.offsets.len() {
        edit.apply(scene, Some(k));
        if scene.validate().is_err() {
            break;
        }
        let kept = planner.plan(
            scene,
            &PlanOptions {
                graph,
                ..Default::default()
            },
        );
        builds.push(planner.last_query);
        let fresh = plan_with(scene, &full);
        let same = kept.reachable == fresh.reachable
            && (!fresh.reachable
                || (kept.length - fresh.length).abs() <= 1e-9 * fresh.length.max(1.0));
        if !same {
            return Err(format!(
                "{} frame {k}: kept {} ({}), fresh {} ({})",
                edit.kind, kept.length, kept.reachable, fresh.length, fresh.reachable
            ));
        }
        if kept.graph == GraphMode::Query {
            shows_full_edges(&kept, &fresh).map_err(|e| format!("{} frame {k}: {e}", edit.kind))?;
        }
    }
    edit.apply(scene, None);
    Ok(builds)
}

#[test]
fn furniture_and_a_wall_corner_on_a_random_map_are_followed_in_place() {
    let mut rng = Rng(20261224);
    let g = grid_maps::random(40, 10, &mut rng);
    let (mut scene, ends) = map_scene(&g, &mut rng).expect("a problem");
    let found = edits(&g, &scene, &ends, 6);
    let kinds: Vec<&str> = found.iter().map(|e| e.kind).collect();
    assert_eq!(kinds, ["furniture", "wall corner"]);
    let query = PlanOptions {
        graph: GraphMode::Query,
        ..Default::default()
    };
    let mut planner = Planner::default();
    planner.plan(&scene, &query);
    for edit in &found {
        let builds = follow(&mut planner, &mut scene, edit, GraphMode::Query).unwrap();
        assert_eq!(builds.len(), 6);
        // Every frame's query graph is the last one's, edited (the wall's outline patched
        // near the dragged corner).
        assert!(
            builds.iter().all(|&b| b == QueryBuild::Edited),
            "{}: {builds:?}",
            edit.kind
        );
    }
    // The map's default, the mesh: the last frame's, patched round the edit.
    let mut planner = Planner::default();
    planner.plan(&scene, &PlanOptions::default());
    for edit in &found {
        let builds = follow(&mut planner, &mut scene, edit, GraphMode::Auto).unwrap();
        assert!(
            builds.iter().all(|&b| b == QueryBuild::MeshPatched),
            "{}: {builds:?}",
            edit.kind
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn edits_on_generated_grid_maps_plan_as_fresh_plans(
        seed in 1u64..2_000_000_000,
        kind in 0usize..4,
        frames in 2usize..7,
    ) {
        let mut rng = Rng(seed);
        let g = grid(kind, 36, &mut rng);
        let Some((mut scene, ends)) = map_scene(&g, &mut rng) else {
            return Ok(());
        };
        // The query graph following each edit, and the map's default (the mesh).
        for graph in [GraphMode::Query, GraphMode::Auto] {
            let mut planner = Planner::default();
            planner.plan(&scene, &PlanOptions { graph, ..Default::default() });
            for edit in edits(&g, &scene, &ends, frames) {
                let r = follow(&mut planner, &mut scene, &edit, graph);
                prop_assert!(r.is_ok(), "seed {} kind {} {:?}: {:?}", seed, kind, graph, r);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn the_kept_concave_stage_equals_a_fresh_one_after_each_edit(
        seed in 1u64..2_000_000_000,
        kind in 0usize..4,
        margin in prop_oneof![Just(0.0), 0.2..0.9f64],
        moves in prop::collection::vec((0usize..1000, 0usize..1000, -3i32..4, -3i32..4), 1..6),
    ) {
        // The obstacle stage the planner keeps between edits (each group of touching bands
        // redone only when an edit can change it) is the very stage a fresh build makes:
        // obstacles moved or one vertex dragged (cells, so bands touch and merge, walls
        // are reached and rooms closed), on maps of the bench's kinds.
        use turnpath::stages::obstacles::{build_concave_kept, build_obstacles_with_holes, KeptConcave};
        let mut rng = Rng(seed);
        let g = grid(kind, 24, &mut rng);
        let Some((mut scene, _)) = map_scene(&g, &mut rng) else {
            return Ok(());
        };
        let mut kept = KeptConcave::default();
        let first = build_concave_kept(&scene.obstacles, margin, &mut kept);
        prop_assert_eq!(&first, &build_obstacles_with_holes(&scene.obstacles, false, margin));
        for (step, &(which, vertex, dx, dy)) in moves.iter().enumerate() {
            let mut next = scene.clone();
            let o = &mut next.obstacles[which % scene.obstacles.len()];
            let (dx, dy) = (f64::from(dx) * 0.5, f64::from(dy) * 0.5);
            if vertex % 2 == 0 && !o.has_holes() {
                o.exterior.iter_mut().for_each(|p| *p = pt(p.x + dx, p.y + dy));
            } else {
                let v = vertex % o.exterior.len();
                o.exterior[v] = pt(o.exterior[v].x + dx, o.exterior[v].y + dy);
            }
            // Only scenes the app accepts (set_geometry checks each frame).
            if next.validate().is_err() {
                continue;
            }
            scene = next;
            let kept_stage = build_concave_kept(&scene.obstacles, margin, &mut kept);
            let fresh = build_obstacles_with_holes(&scene.obstacles, false, margin);
            prop_assert_eq!(&kept_stage, &fresh, "step {}", step);
        }
    }
}

/// A plan's obstacle-stage fields, read (made now if the plan did not need them).
type StageFields = (
    Vec<turnpath::geom::Ring>,
    turnpath::geom::Holes,
    Vec<Vec<usize>>,
    Vec<usize>,
    Vec<turnpath::geom::Ring>,
    turnpath::geom::Holes,
    bool,
);

fn stage_of(p: &turnpath::plan::Plan) -> StageFields {
    (
        p.obstacles.to_vec(),
        (*p.obstacle_holes).clone(),
        p.obstacle_sources.to_vec(),
        p.obstacle_band.to_vec(),
        p.inflated.to_vec(),
        (*p.inflated_holes).clone(),
        p.convex,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn a_mesh_plan_makes_the_obstacle_stage_only_when_read_and_as_a_fresh_plan(
        seed in 1u64..2_000_000_000,
        kind in 0usize..4,
        frames in 2usize..5,
    ) {
        // A map at margin 0 on its mesh reads the scene's own rings: its obstacle stage
        // (the union of touching obstacles) is made only when read, and then equals a
        // fresh plan's, whether one planner made it with the pieces it kept from frames
        // before (a query plan after the mesh plan) or the plan made it alone (a read).
        let mut rng = Rng(seed);
        let g = grid(kind, 30, &mut rng);
        let Some((mut scene, ends)) = map_scene(&g, &mut rng) else {
            return Ok(());
        };
        let query = PlanOptions { graph: GraphMode::Query, ..Default::default() };
        let mut planner = Planner::default();
        let mut frame = 0;
        for edit in edits(&g, &scene, &ends, frames) {
            for k in 0..edit.offsets.len() {
                edit.apply(&mut scene, Some(k));
                if scene.validate().is_err() {
                    break;
                }
                frame += 1;
                let m = planner.plan(&scene, &PlanOptions::default());
                let fresh = plan_with(&scene, &query);
                let lazy = m.graph == GraphMode::Mesh && m.reachable;
                prop_assert!(!lazy || !m.inflated.is_made(), "frame {}: made", frame);
                if frame % 2 == 0 {
                    // The planner makes it (its kept pieces), the mesh plan reads it.
                    let q = planner.plan(&scene, &query);
                    prop_assert_eq!(stage_of(&q), stage_of(&fresh), "frame {}", frame);
                }
                prop_assert!(!lazy || m.inflated.is_made() == (frame % 2 == 0));
                prop_assert_eq!(stage_of(&m), stage_of(&fresh), "frame {}", frame);
                prop_assert_eq!(m.reachable, fresh.reachable);
                prop_assert!(!m.reachable || (m.length - fresh.length).abs() <= 1e-9 * fresh.length);
            }
            edit.apply(&mut scene, None);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn a_drag_on_a_kept_query_graph_shows_full_graph_edges(
        seed in 1u64..2_000_000_000,
        kind in 0usize..4,
        finish in any::<bool>(),
        steps in prop::collection::vec((-3i32..4, -3i32..4), 1..6),
    ) {
        // The goal dragged a cell or so a frame on one planner's query graph (its passes
        // finished first or not), every frame against a fresh full graph: the same length,
        // and the edges shown (those of what the frame asked, not the graph's every list)
        // are full-graph edges with their lengths.
        let mut rng = Rng(seed);
        let g = grid(kind, 30, &mut rng);
        let Some((mut scene, _)) = map_scene(&g, &mut rng) else {
            return Ok(());
        };
        let query = PlanOptions { graph: GraphMode::Query, ..Default::default() };
        let full = PlanOptions { graph: GraphMode::Full, ..Default::default() };
        let mut planner = Planner::default();
        let first = planner.plan(&scene, &query);
        prop_assert!(shows_full_edges(&first, &plan_with(&scene, &full)).is_ok());
        if finish {
            planner.finish_passes();
        }
        for (i, &(dx, dy)) in steps.iter().enumerate() {
            let (x, y) = (scene.goal.x + 2.0 * f64::from(dx), scene.goal.y + 2.0 * f64::from(dy));
            if x <= 0.0 || y <= 0.0 || x >= scene.width || y >= scene.height {
                continue;
            }
            scene.goal = pt(x, y);
            planner.same_obstacles_next();
            let kept = planner.plan(&scene, &query);
            prop_assert_eq!(planner.last_query, QueryBuild::Reused);
            let fresh = plan_with(&scene, &full);
            prop_assert_eq!(kept.reachable, fresh.reachable, "frame {}", i);
            if fresh.reachable {
                prop_assert!((kept.length - fresh.length).abs() <= 1e-9 * fresh.length.max(1.0),
                    "frame {}: kept {} fresh {}", i, kept.length, fresh.length);
            }
            let shown = shows_full_edges(&kept, &fresh);
            prop_assert!(shown.is_ok(), "frame {}: {:?}", i, shown);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn random_edit_sequences_on_one_planner_plan_as_fresh_planners(
        seed in 1u64..2_000_000_000,
        kind in 0usize..4,
        model in 0usize..4,
        moves in prop::collection::vec(
            (0usize..1000, 0usize..1000, -6i32..7, -6i32..7, 0usize..4), 1..10),
    ) {
        // One planner on the map's default graph through random frames (obstacles moved
        // whole or one vertex dragged by quarter pixels, one or two at once, now and then
        // the goal moved too): the mesh patched where an edit allows, at margin 0 (the
        // scene's own rings, only the changed obstacles read), with a band (the banded
        // rings), with hulls (`convexify`), or the paper's test (the full graph). Every
        // frame against fresh planners on the edited scene: the same reachability and
        // reason as a fresh one with the same options, the length of a fresh full exact
        // graph (1e-9; the paper's test: its own fresh full graph's).
        let mut rng = Rng(seed);
        let g = grid(kind, 28, &mut rng);
        let Some((mut scene, _)) = map_scene(&g, &mut rng) else {
            return Ok(());
        };
        match model {
            1 => scene.margin = Some(0.5),
            2 => scene.convexify = true,
            3 => scene.visibility = turnpath::scene::VisibilityMethod::Paper,
            _ => {}
        }
        let full = PlanOptions { graph: GraphMode::Full, ..Default::default() };
        let mut planner = Planner::default();
        planner.plan(&scene, &PlanOptions::default());
        let mut patched = 0;
        for (step, &(which, vertex, dx, dy, how)) in moves.iter().enumerate() {
            let mut next = scene.clone();
            let n = scene.obstacles.len();
            let (dx, dy) = (f64::from(dx) * 0.25, f64::from(dy) * 0.25);
            for o in [which % n, (which + vertex) % n].iter().take(1 + how / 3) {
                let o = &mut next.obstacles[*o];
                if how % 2 == 0 && !o.has_holes() {
                    o.exterior.iter_mut().for_each(|p| *p = pt(p.x + dx, p.y + dy));
                } else {
                    let v = vertex % o.exterior.len();
                    o.exterior[v] = pt(o.exterior[v].x + dx, o.exterior[v].y + dy);
                }
            }
            if how == 2 {
                next.goal = pt(next.goal.x + dy, next.goal.y + dx);
            }
            if next.validate().is_err() {
                continue;
            }
            scene = next;
            let kept = planner.plan(&scene, &PlanOptions::default());
            patched += usize::from(planner.last_query == QueryBuild::MeshPatched);
            let fresh = plan_with(&scene, &PlanOptions::default());
            let exact = plan_with(&scene, &full);
            prop_assert_eq!(kept.reachable, fresh.reachable, "step {}", step);
            prop_assert_eq!(&kept.reason, &fresh.reason, "step {}", step);
            prop_assert_eq!(kept.nudged, fresh.nudged, "step {}", step);
            prop_assert_eq!(kept.reachable, exact.reachable, "step {}", step);
            prop_assert!(
                !exact.reachable || (kept.length - exact.length).abs() <= 1e-9 * exact.length.max(1.0),
                "step {}: kept {} exact {} ({:?})", step, kept.length, exact.length, planner.last_query
            );
        }
        // (The paper's test plans on the full graph: no mesh to patch.)
        prop_assert!(model != 3 || patched == 0);
    }
}

/// A bounded 40 × 40 scene of `rings`, from (2, 20) to (38, 20).
fn boxed(rings: Vec<turnpath::geom::Ring>) -> Scene {
    let mut s = Scene::new(pt(2.0, 20.0), pt(38.0, 20.0), rings);
    (s.width, s.height, s.bounded) = (40.0, 40.0, true);
    s
}

fn rect(x: f64, y: f64, w: f64, h: f64) -> turnpath::geom::Ring {
    vec![pt(x, y), pt(x + w, y), pt(x + w, y + h), pt(x, y + h)]
}

#[test]
fn a_far_edit_keeps_the_mesh_path_and_near_ones_opening_or_closing_the_way_plan_again() {
    // A block the path bends round and a piece far from it; each frame on one planner's
    // patched mesh against a fresh full exact graph. `kept`: the frame searches nothing.
    let mesh = PlanOptions {
        graph: GraphMode::Mesh,
        ..Default::default()
    };
    let full = PlanOptions {
        graph: GraphMode::Full,
        ..Default::default()
    };
    let (block, piece) = (rect(18.0, 14.0, 4.0, 12.0), rect(4.0, 34.0, 2.0, 2.0));
    let mut planner = Planner::default();
    let first = planner.plan(&boxed(vec![block.clone(), piece.clone()]), &mesh);
    assert!(first.reachable && first.expanded > 0);
    let frames = [
        (
            "far piece moved",
            vec![block.clone(), rect(4.5, 33.5, 2.0, 2.0)],
            true,
        ),
        ("far piece back", vec![block.clone(), piece.clone()], true),
        (
            "block taller",
            vec![rect(18.0, 12.0, 4.0, 16.0), piece.clone()],
            false,
        ),
        (
            "shortcut opened",
            vec![rect(18.0, 30.0, 4.0, 4.0), piece.clone()],
            false,
        ),
        // (The goal in no free triangle: no path, without a search.)
        (
            "goal walled in",
            vec![rect(18.0, 30.0, 4.0, 4.0), rect(37.0, 19.0, 2.0, 2.0)],
            true,
        ),
        ("way open again", vec![block.clone(), piece.clone()], false),
    ];
    let mut last = first.length;
    for (what, rings, kept) in frames {
        let scene = boxed(rings);
        let p = planner.plan(&scene, &mesh);
        let fresh = plan_with(&scene, &full);
        assert_eq!(p.graph, GraphMode::Mesh, "{what}");
        assert_eq!(planner.last_query, QueryBuild::MeshPatched, "{what}");
        assert_eq!(p.reachable, fresh.reachable, "{what}");
        if fresh.reachable {
            assert!(
                (p.length - fresh.length).abs() <= 1e-9 * fresh.length,
                "{what}: {} against {}",
                p.length,
                fresh.length
            );
        }
        assert_eq!(p.expanded == 0, kept, "{what}: {} expanded", p.expanded);
        if kept && p.reachable {
            assert_eq!(p.length, last, "{what}");
        }
        last = p.length;
    }
}
