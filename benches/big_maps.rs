//! Real maps at scale (issue 25, `make bench`): turnpath against Polyanya on big Moving AI
//! grid maps, the ten of ../shared/realmaps/movingai-large/ when that folder is there
//! (each map's six longest `.scen` problems) and generated maps of the same kinds
//! (benches/common/grid_maps.rs) that every clone has.
//!
//! The same free region for both: each cell is 2 × 2 px (the importer's default,
//! `CELL_PX_DEFAULT`); turnpath plans the map's scene at corner simplification 0 (the
//! exact pixel outlines of the blocked cells, `convexify: false`, the map's edge a wall,
//! margin 0); Polyanya bakes the exact outline of the 4-connected free cells that hold
//! the start (its rings traced by turnpath's `trace_outlines` on the free mask; the
//! blocked islands in it are its holes). A problem's ends are cell centres. Both close a
//! diagonal pinch (no corner cutting). Every length is checked, to 1e-5 relative.
//!
//! Times (CPU ms of this thread, benches/common/cpu_clock.rs: `CLOCK_THREAD_CPUTIME_ID`; means
//! over batches that ran at least `BATCH_MS` of CPU; the raw figures are JSON lines on
//! stderr):
//! - open: the `.map` text → cells → outlines → scene → the first problem's path, a fresh
//!   planner (what the app does when a file is chosen, after reading it), the problem's
//!   ends given to the importer as Polyanya is given its query (a file opened without ends
//!   also sweeps the map for its own: `OccupancyMap::free_ends`);
//! - plan: the scene in memory → the first path, a fresh planner (Polyanya's bake +
//!   query starts from its rings in memory too);
//! - query: the six problems in turn on one planner (the ends moved across the map; the
//!   obstacle stage and the corners' edges kept), round after round until the batch is
//!   long enough; Polyanya's query on its baked mesh, batched the same way;
//! - drag: the first problem's goal moved a few cells a frame round a 3-cell circle, round
//!   after round likewise (per-frame CPU p95 too).
//!
//! Usage: `cargo bench --bench big_maps -- [--peer PATH] [--only NAME[,NAME…]] [--graph query]`
//! (or `BENCH_MAPS=NAME[,NAME…]`; `BENCH_REALMAPS=DIR` for another folder of shared maps;
//! `--graph`: the graph turnpath plans with, the planner's choice without it); with a peer
//! binary (benches/polyanya/, built by benches/run.sh) it is run on the written scenes.
//! The rows' raw figures go to target/bench/big_maps.json for benches/issue25.mjs.

use std::time::Instant;

use turnpath::geom::Point;
use turnpath::plan::{GraphMode, Plan, PlanOptions, Planner};
use turnpath::scene::Scene;
use turnpath::stages::outline::{trace_outlines, Lattice};

// (Grid::scene and its kin serve the tests.)
#[path = "common/grid_maps.rs"]
#[allow(dead_code)]
mod grid_maps;
use grid_maps::{cell_centre as centre, map_scene_at, Grid, Rng, CELL_PX};
#[path = "common/map_edits.rs"]
mod map_edits;
#[path = "big_maps/report.rs"]
mod report;
use map_edits::Edit;
use report::{report, report_edits};

#[path = "common/cpu_clock.rs"]
mod cpu_clock;
use cpu_clock::{batch, cpu_ms, BATCH_MS};

const TOL: f64 = 1e-5;
const PROBLEMS: usize = 6;
/// Frames of each obstacle edit (issue 25 item 3).
const EDIT_FRAMES: usize = 60;
/// Wall seconds after which an edit's frames stop (a frame of seconds on a big map would
/// hold the whole run for minutes).
const EDIT_BUDGET_S: f64 = 30.0;

/// The graph turnpath's figures use (`--graph query|full|mesh`; the planner's default,
/// [`GraphMode::Auto`], without it): `query` measures the query graph, which plans every
/// map in the page until the mesh ships in the wasm.
static GRAPH: std::sync::OnceLock<GraphMode> = std::sync::OnceLock::new();

fn options() -> PlanOptions<'static> {
    PlanOptions {
        graph: GRAPH.get().copied().unwrap_or_default(),
        ..Default::default()
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn p95(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[((v.len() as f64 * 0.95).ceil() as usize).clamp(1, v.len()) - 1]
}

/// One map of the benchmark: its `.map` text and problems (cells: sx, sy, gx, gy).
struct Case {
    name: String,
    text: String,
    problems: Vec<[usize; 4]>,
}

/// Where the shared maps are: `BENCH_REALMAPS` when set (a folder that is not there runs
/// the bench as a clone without ../shared does), else ../shared/realmaps/movingai-large.
fn shared_dir() -> String {
    std::env::var("BENCH_REALMAPS").unwrap_or_else(|_| {
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../shared/realmaps/movingai-large"
        )
        .to_string()
    })
}

/// The maps to run: `--only NAME[,NAME…]`, else `BENCH_MAPS=NAME[,NAME…]` (`make bench`
/// passes it through), else all; a map runs when its name holds one of the names.
fn map_filter(only: Option<String>) -> Vec<String> {
    let names = only.or_else(|| std::env::var("BENCH_MAPS").ok());
    names.map_or(Vec::new(), |n| {
        n.split(',')
            .map(str::trim)
            .filter(|x| !x.is_empty())
            .map(String::from)
            .collect()
    })
}

/// The shared maps with their six longest `.scen` problems, when the folder is there.
fn shared_cases() -> Vec<Case> {
    let dir = shared_dir();
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return Vec::new();
    };
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".map"))
        .collect();
    names.sort();
    names
        .into_iter()
        .filter_map(|n| {
            let text = std::fs::read_to_string(format!("{dir}/{n}")).ok()?;
            let scen = std::fs::read_to_string(format!("{dir}/{n}.scen")).ok()?;
            let mut rows: Vec<(f64, [usize; 4])> = scen
                .lines()
                .skip(1)
                .filter_map(|l| {
                    // Tab-separated, or spaces in some of the older files.
                    let f: Vec<&str> = l.split_whitespace().collect();
                    let c = |i: usize| f.get(i)?.parse::<usize>().ok();
                    let p = [c(4)?, c(5)?, c(6)?, c(7)?];
                    Some((f.get(8)?.parse().ok()?, p))
                })
                .collect();
            rows.sort_by(|a, b| b.0.total_cmp(&a.0));
            let problems = rows.into_iter().take(PROBLEMS).map(|r| r.1).collect();
            Some(Case {
                name: n.trim_end_matches(".map").to_string(),
                text,
                problems,
            })
        })
        .collect()
}

/// Generated maps of the same kinds, 256 cells square, and cities of 512 and 1024 cells
/// (the sizes of the targets; the browser bench opens them when ../shared is
/// not there).
fn generated_cases() -> Vec<Case> {
    let mut rng = Rng(20251224);
    let n = 256;
    let grids: Vec<(&str, Grid)> = vec![
        ("gen-city-256", grid_maps::city(n, &mut rng)),
        ("gen-maze-256", grid_maps::maze(n, 6, &mut rng)),
        ("gen-random10-256", grid_maps::random(n, 10, &mut rng)),
        ("gen-rooms-256", grid_maps::rooms(n, 31, &mut rng)),
    ];
    let case = |(name, g): (&str, Grid), rng: &mut Rng| Case {
        name: name.to_string(),
        problems: g.long_problems(PROBLEMS, rng),
        text: g.map_text(),
    };
    let mut cases: Vec<Case> = grids.into_iter().map(|x| case(x, &mut rng)).collect();
    // Their own numbers: the 256-cell maps above stay what they were.
    let mut rng = Rng(20261224);
    for n in [512, 1024] {
        let g = grid_maps::city(n, &mut rng);
        cases.push(case((&format!("gen-city-{n}"), g), &mut rng));
    }
    cases
}

/// The open: `.map` text → the first path (fresh planner), and the scene it planned.
fn open(text: &str, start: Point, goal: Point) -> (Scene, Plan) {
    let scene = map_scene_at(text, Some((start, goal)));
    let mut planner = Planner::default();
    // The importer's exact crack rings at simplification 0, as the wasm Engine's open says.
    planner.simple_rings_next();
    let p = planner.plan(&scene, &options());
    (scene, p)
}

/// The graph modes that answered (`GraphMode::name`: the default planner's choice), in order.
fn add_graph(graphs: &mut Vec<&'static str>, g: GraphMode) {
    if !graphs.contains(&g.name()) {
        graphs.push(g.name());
    }
}

/// Polyanya's scene: the free component holding cell `at`, as a room (the one hole of a
/// frame obstacle) with the blocked islands in it as obstacles; pixels. The first
/// `problems` queries are the map's problems, the rest the drag's frames (the peer times
/// each group as one batch).
fn peer_scene(g: &Grid, at: usize, queries: &[[Point; 2]], problems: usize) -> serde_json::Value {
    let (w, h) = (g.w + 2, g.h + 2);
    let mut free = vec![0u8; w * h];
    for y in 0..g.h {
        for x in 0..g.w {
            free[(y + 1) * w + x + 1] = !g.blocked[y * g.w + x] as u8;
        }
    }
    let px = |r: &[Lattice]| -> serde_json::Value {
        r.iter()
            .map(|p| {
                let c = CELL_PX as f64;
                serde_json::json!([(p[0] - 1) as f64 * c, (p[1] - 1) as f64 * c])
            })
            .collect()
    };
    let c = centre(at % g.w, at / g.w);
    let holds = |r: &[Lattice]| {
        let q = |p: &Lattice| {
            let k = CELL_PX as f64;
            ((p[0] - 1) as f64 * k, (p[1] - 1) as f64 * k)
        };
        let mut odd = false;
        for i in 0..r.len() {
            let (a, b) = (q(&r[i]), q(&r[(i + 1) % r.len()]));
            if (a.1 > c.y) != (b.1 > c.y) && c.x < a.0 + (c.y - a.1) * (b.0 - a.0) / (b.1 - a.1) {
                odd = !odd;
            }
        }
        odd
    };
    let outline = trace_outlines(&free, w, h)
        .into_iter()
        .find(|o| holds(&o.exterior) && !o.interiors.iter().any(|r| holds(r)))
        .expect("the start's free component");
    let (fw, fh) = ((g.w * CELL_PX) as f64 + 4.0, (g.h * CELL_PX) as f64 + 4.0);
    let frame = serde_json::json!([[-4.0, -4.0], [fw, -4.0], [fw, fh], [-4.0, fh]]);
    let mut obstacles = vec![serde_json::json!({"outer": frame, "holes": [px(&outline.exterior)]})];
    obstacles.extend(outline.interiors.iter().map(|r| px(r)));
    let [s, t] = queries[0];
    serde_json::json!({
        "version": 2,
        "width": g.w * CELL_PX,
        "height": g.h * CELL_PX,
        "start": [s.x, s.y],
        "goal": [t.x, t.y],
        "obstacles": obstacles,
        "queries": queries.iter().map(|[a, b]| [a.x, a.y, b.x, b.y]).collect::<Vec<_>>(),
        "problems": problems,
    })
}

/// turnpath's figures on one map (one JSON object), and its edits for the wasm side.
fn measure(
    case: &Case,
    g: &Grid,
    queries: &[[Point; 2]],
    drags: usize,
) -> (serde_json::Value, Vec<serde_json::Value>) {
    let [s0, g0] = queries[0];
    let (scene, first) = open(&case.text, s0, g0);
    let mut graphs = Vec::new();
    add_graph(&mut graphs, first.graph);
    // (The banded rings' vertices: a mesh plan's nodes are only its path's.)
    let corners: usize = first.inflated.iter().map(Vec::len).sum();
    let runs = if corners > 20_000 { 2 } else { 3 };
    let opens = batch(1, runs, false, |_| open(&case.text, s0, g0).1.length);
    let plans = batch(1, runs, false, |_| {
        Planner::default().plan(&scene, &options()).length
    });
    // One plan with the stage clock: where a fresh plan's time goes (this thread's CPU
    // ms where Linux gives it: on a loaded machine wall time counts the waits).
    let t0 = Instant::now();
    let clock = || cpu_ms().unwrap_or_else(|| t0.elapsed().as_secs_f64() * 1e3);
    let timed = PlanOptions {
        clock: Some(&clock),
        ..options()
    };
    let profile = Planner::default().plan(&scene, &timed);
    // The ends moved across the map: the problems in turn on one planner.
    let mut planner = Planner::default();
    planner.plan(&scene, &options());
    // The rest of the first plan's passes in parts, as the app can do while the first
    // path is shown: the queries then find whole lists.
    // (Once: a second call has nothing left to do.)
    let c0 = cpu_ms();
    planner.finish_passes();
    let finish_cpu = c0.zip(cpu_ms()).map_or(f64::NAN, |(a, b)| b - a);
    let mut tests_before = planner.plan(&scene, &options()).candidates;
    let mut moved = scene.clone();
    let problems = PROBLEMS.min(queries.len() - drags);
    // The six in turn, at least twice, until the batch has used BATCH_MS of CPU.
    let order: Vec<usize> = (1..problems).chain([0]).collect();
    let asked = batch(order.len(), 2, false, |i| {
        [moved.start, moved.goal] = queries[order[i]];
        planner.same_obstacles_next();
        let p = planner.plan(&moved, &options());
        add_graph(&mut graphs, p.graph);
        // A kept graph counts its tests since it was made: this query's are the increase.
        let tests = p.candidates.saturating_sub(tests_before);
        tests_before = p.candidates;
        (order[i], p.length, p.expanded, tests)
    });
    let mut lengths = vec![f64::NAN; queries.len()];
    let (mut passes, mut tests) = (0usize, 0usize);
    for &(i, l, e, c) in &asked.out {
        lengths[i] = l;
        (passes, tests) = (passes + e, tests + c);
    }
    // The drag: the first problem's goal moved a few cells a frame.
    [moved.start, moved.goal] = queries[0];
    planner.plan(&moved, &options());
    // Round the circle (its last frame is next to its first) until BATCH_MS of CPU.
    let dragged = batch(drags, 1, true, |i| {
        moved.goal = queries[problems + i][1];
        planner.same_obstacles_next();
        let p = planner.plan(&moved, &options());
        add_graph(&mut graphs, p.graph);
        (p.length, p.expanded)
    });
    let drag = &dragged.out;
    for (i, &(l, _)) in drag.iter().enumerate() {
        lengths[problems + i] = l;
    }
    // The obstacle edits, on the first problem, on the same planner.
    [moved.start, moved.goal] = queries[0];
    let cell = |p: Point| (p.y as usize / CELL_PX) * g.w + p.x as usize / CELL_PX;
    let ends = [cell(queries[0][0]), cell(queries[0][1])];
    let site = map_edits::Site {
        g,
        scene: &scene,
        path: &first.path,
        ends: &ends,
        cell_px: CELL_PX as f64,
        frames: EDIT_FRAMES,
    };
    let chosen = [map_edits::furniture(&site), map_edits::wall_corner(&site)];
    let (edits, edit_cases): (Vec<_>, Vec<_>) = chosen
        .iter()
        .flatten()
        .map(|e| measure_edit(&mut planner, &mut moved, e))
        .unzip();
    let t = profile.timings;
    let row = serde_json::json!({
        "map": case.name,
        "cells": [scene.width as usize / CELL_PX, scene.height as usize / CELL_PX],
        "corners": corners,
        "graphs": graphs,
        "open_ms": median(opens.wall.clone()), "open_cpu_ms": opens.mean, "open_runs": opens.calls(),
        "plan_ms": median(plans.wall.clone()), "plan_cpu_ms": plans.mean, "plan_runs": plans.calls(),
        "obstacles_ms": t.obstacles, "visibility_ms": t.visibility, "search_ms": t.search,
        "first_passes": profile.expanded, "first_tests": profile.candidates,
        "finish_cpu_ms": finish_cpu,
        "query_ms": asked.wall.iter().sum::<f64>() / asked.calls() as f64,
        "query_cpu_ms": asked.mean,
        "query_calls": asked.calls(),
        "query_passes": passes as f64 / asked.out.len() as f64,
        "query_tests": tests as f64 / asked.out.len() as f64,
        "drag_ms": median(dragged.wall.clone()), "drag_p95_ms": p95(dragged.wall.clone()),
        "drag_cpu_ms": dragged.mean, "drag_cpu_p95_ms": p95(dragged.cpu.clone()),
        "drag_calls": dragged.calls(),
        "drag_passes": drag.iter().map(|d| d.1).sum::<usize>() as f64 / drag.len().max(1) as f64,
        "reachable": first.reachable,
        "lengths": lengths,
        "edits": edits,
    });
    (row, edit_cases)
}

/// One obstacle edit's frames through the planner's live-edit path (`Planner::plan` on
/// the edited scene, as the Engine's `set_geometry` + `plan` do in wasm; every frame's
/// scene checked first, as `set_geometry` checks it, outside the clock): wall ms per
/// frame, the lengths, and the edit for the wasm side.
fn measure_edit(
    planner: &mut Planner,
    scene: &mut Scene,
    edit: &Edit,
) -> (serde_json::Value, serde_json::Value) {
    edit.apply(scene, None);
    planner.plan(scene, &options());
    let (mut wall, mut cpu, mut lengths, mut builds) = (vec![], vec![], vec![], vec![]);
    let mut invalid = None;
    let t0 = Instant::now();
    for k in 0..edit.offsets.len() {
        // A slow edit stops after EDIT_BUDGET_S of frames (the row says how many ran).
        if t0.elapsed().as_secs_f64() > EDIT_BUDGET_S {
            break;
        }
        edit.apply(scene, Some(k));
        if let Err(e) = scene.validate() {
            invalid = Some(format!("frame {k}: {e}"));
            break;
        }
        let (t, c0) = (Instant::now(), cpu_ms());
        let p = planner.plan(scene, &options());
        wall.push(t.elapsed().as_secs_f64() * 1e3);
        cpu.push(c0.zip(cpu_ms()).map_or(f64::NAN, |(a, b)| b - a));
        lengths.push(p.length);
        builds.push(planner.last_query.name());
    }
    edit.apply(scene, None);
    // Frames that followed the edit in place: the query graph edited, or the mesh patched.
    let edited = (builds.iter())
        .filter(|&&b| b == "edited" || b == "mesh patched")
        .count();
    let max = wall.iter().copied().fold(f64::NAN, f64::max);
    let row = serde_json::json!({
        "kind": edit.kind,
        "obstacle": edit.obstacle,
        "vertices": edit.vertices.len(),
        "frames": wall.len(),
        "p50_ms": if wall.is_empty() { f64::NAN } else { median(wall.clone()) },
        "p95_ms": if wall.is_empty() { f64::NAN } else { p95(wall.clone()) },
        "max_ms": max,
        "cpu_p50_ms": if cpu.is_empty() { f64::NAN } else { median(cpu.clone()) },
        "cpu_p95_ms": if cpu.is_empty() { f64::NAN } else { p95(cpu) },
        "edited_builds": edited,
        "invalid": invalid,
    });
    let case = if invalid.is_none() {
        edit.to_json(&lengths)
    } else {
        serde_json::Value::Null
    };
    (row, case)
}

/// The mesh planner's figures on one map ([`GraphMode::Mesh`]): open, the queries, the drag,
/// as [`measure`] takes them for the query graph, and its lengths.
fn measure_mesh(case: &Case, queries: &[[Point; 2]], drags: usize) -> serde_json::Value {
    let mesh = PlanOptions {
        graph: GraphMode::Mesh,
        ..Default::default()
    };
    let [s0, g0] = queries[0];
    let scene = map_scene_at(&case.text, Some((s0, g0)));
    let first = Planner::default().plan(&scene, &mesh);
    let runs = 3;
    let opens = batch(1, runs, false, |_| {
        let s = map_scene_at(&case.text, Some((s0, g0)));
        Planner::default().plan(&s, &mesh).length
    });
    let plans = batch(1, runs, false, |_| {
        Planner::default().plan(&scene, &mesh).length
    });
    let mut planner = Planner::default();
    planner.plan(&scene, &mesh);
    let problems = PROBLEMS.min(queries.len() - drags);
    let order: Vec<usize> = (1..problems).chain([0]).collect();
    let mut moved = scene.clone();
    let asked = batch(order.len(), 2, false, |i| {
        [moved.start, moved.goal] = queries[order[i]];
        planner.same_obstacles_next();
        let p = planner.plan(&moved, &mesh);
        (order[i], p.length, p.graph == GraphMode::Mesh, p.expanded)
    });
    let answers = &asked.out;
    let mut lengths = vec![f64::NAN; queries.len()];
    for &(i, l, _, _) in answers {
        lengths[i] = l;
    }
    [moved.start, moved.goal] = queries[0];
    planner.plan(&moved, &mesh);
    let dragged = batch(drags, 1, true, |i| {
        moved.goal = queries[problems + i][1];
        planner.same_obstacles_next();
        planner.plan(&moved, &mesh).length
    });
    for (i, &l) in dragged.out.iter().enumerate() {
        lengths[problems + i] = l;
    }
    serde_json::json!({
        "meshed": first.graph == GraphMode::Mesh && answers.iter().all(|a| a.2),
        "open_cpu_ms": opens.mean, "plan_cpu_ms": plans.mean,
        "query_ms": asked.wall.iter().sum::<f64>() / asked.calls() as f64,
        "query_cpu_ms": asked.mean, "query_calls": asked.calls(),
        "query_expanded": answers.iter().map(|a| a.3).sum::<usize>() as f64 / answers.len() as f64,
        "drag_ms": median(dragged.wall.clone()), "drag_p95_ms": p95(dragged.wall.clone()),
        "drag_cpu_ms": dragged.mean, "drag_cpu_p95_ms": p95(dragged.cpu.clone()),
        "drag_calls": dragged.calls(),
        "lengths": lengths,
    })
}

fn run_peer(peer: &str, file: &str) -> Option<serde_json::Value> {
    let out = std::process::Command::new(peer).arg(file).output().ok()?;
    if !out.status.success() {
        eprintln!("{peer} {file}: {}", String::from_utf8_lossy(&out.stderr));
        return None;
    }
    serde_json::from_slice(
        String::from_utf8_lossy(&out.stdout)
            .lines()
            .next()?
            .as_bytes(),
    )
    .ok()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let opt = |k: &str| {
        args.iter()
            .position(|a| a == k)
            .and_then(|i| args.get(i + 1).cloned())
    };
    let (peer, only) = (opt("--peer"), opt("--only"));
    let graph = match opt("--graph").as_deref() {
        None | Some("auto") => GraphMode::Auto,
        Some("query") => GraphMode::Query,
        Some("full") => GraphMode::Full,
        Some("mesh") => GraphMode::Mesh,
        Some(g) => panic!("--graph {g}: query, full or mesh"),
    };
    GRAPH.set(graph).expect("set once");
    let shared = shared_cases();
    if let Some(name) = opt("--memory") {
        let case = shared
            .into_iter()
            .chain(generated_cases())
            .find(|c| c.name == name);
        let case = case.expect("--memory: no map of that name");
        let queries = case_queries(&case, &Grid::of_map_text(&case.text))
            .expect("problems")
            .0;
        println!("{}", memory_run(&case, &queries));
        return;
    }
    let filter = map_filter(only);
    let mut note = if shared.is_empty() {
        format!(
            "{} is not here: the shared maps are skipped, the generated ones measured.",
            shared_dir()
        )
    } else {
        "The ten shared maps (../shared/realmaps/movingai-large/, six longest `.scen` problems each) and the generated ones.".to_string()
    };
    if !filter.is_empty() {
        note += &format!(
            " Only the maps whose name holds one of: {} (`BENCH_MAPS`).",
            filter.join(", ")
        );
    }
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/target/bench-scenes/maps");
    std::fs::create_dir_all(dir).expect("target/bench-scenes/maps");
    let generated = generated_cases();
    write_openable(dir, &generated);
    let mut rows = Vec::new();
    for case in shared.into_iter().chain(generated) {
        if !filter.is_empty() && !filter.iter().any(|o| case.name.contains(o.as_str())) {
            continue;
        }
        let g = Grid::of_map_text(&case.text);
        let Some((queries, drags)) = case_queries(&case, &g) else {
            eprintln!("{}: no problems, skipped", case.name);
            continue;
        };
        let [sx, sy, ..] = case.problems[0];
        let (mut ours, edits) = measure(&case, &g, &queries, drags);
        // The memory peak in a process of its own (this one's holds every map before).
        ours["memory"] = memory_of(&case.name).unwrap_or_default();
        ours["mesh"] = measure_mesh(&case, &queries, drags);
        // The map and its problems for the wasm side (benches/wasm_big_maps.mjs), with the
        // native lengths it must match.
        let case_file = format!("{dir}/{}.case.json", case.name);
        let case_json = serde_json::json!({
            "map": case.name,
            "text": case.text,
            "queries": queries.iter().map(|[a, b]| [a.x, a.y, b.x, b.y]).collect::<Vec<_>>(),
            "drags": drags,
            "lengths": ours["lengths"],
            "edits": edits,
            // The batches' least CPU ms: the wasm side batches as this run did.
            "batch_ms": BATCH_MS,
        });
        std::fs::write(&case_file, case_json.to_string()).expect("write the case");
        let file = format!("{dir}/{}.peer.json", case.name);
        let theirs = peer.as_ref().and_then(|p| {
            let scene = peer_scene(&g, sy * g.w + sx, &queries, queries.len() - drags);
            std::fs::write(&file, scene.to_string()).expect("write the peer scene");
            run_peer(p, &file)
        });
        eprintln!("{ours}");
        if let Some(t) = &theirs {
            eprintln!("{t}");
        }
        rows.push((ours, theirs));
    }
    report(&note, &rows);
    report_edits(&rows);
    // Every row's raw figures for the one table of issue 25's targets (benches/issue25.mjs).
    let all: Vec<_> = rows
        .iter()
        .map(|(a, b)| serde_json::json!({"turnpath": a, "polyanya": b}))
        .collect();
    let out = serde_json::json!({"note": note, "maps": all, "batch_ms": BATCH_MS});
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/target/bench/big_maps.json");
    std::fs::create_dir_all(std::path::Path::new(file).parent().expect("target/bench"))
        .expect("target/bench");
    std::fs::write(file, out.to_string()).expect("write target/bench/big_maps.json");
}

/// Each generated map's `.map` text and problems (`NAME.open.json`: map, text, queries in
/// px), whatever the filter: the browser bench opens the 1024-cell city from it for the
/// tab's memory when this run measured no case file for it.
fn write_openable(dir: &str, cases: &[Case]) {
    for case in cases {
        let g = Grid::of_map_text(&case.text);
        let Some((queries, _)) = case_queries(case, &g) else {
            continue;
        };
        let open = serde_json::json!({
            "map": case.name,
            "text": case.text,
            "queries": queries.iter().map(|[a, b]| [a.x, a.y, b.x, b.y]).collect::<Vec<_>>(),
        });
        std::fs::write(format!("{dir}/{}.open.json", case.name), open.to_string())
            .expect("write the open file");
    }
}

/// A map's problems as points (the `.scen` or generated ones, then the drag's frames: the
/// first start, the goal round a 3-cell circle), and how many drag frames there are.
fn case_queries(case: &Case, g: &Grid) -> Option<(Vec<[Point; 2]>, usize)> {
    let &[sx, sy, gx, gy] = case.problems.first()?;
    let mut queries: Vec<[Point; 2]> = case
        .problems
        .iter()
        .map(|&[a, b, c, d]| [centre(a, b), centre(c, d)])
        .collect();
    let drags = g.drag_goals([gx, gy]);
    queries.extend(drags.iter().map(|&d| [centre(sx, sy), d]));
    Some((queries, drags.len()))
}

/// A field of /proc/self/status in MB ("VmHWM:": the peak resident set), Linux only.
fn status_mb(key: &str) -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let kb: f64 = s
        .lines()
        .find(|l| l.starts_with(key))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()?;
    Some(kb / 1024.0)
}

/// The child's run for the memory figure (issue 25 item 5): the map opened (text → first
/// path, a fresh planner), then on one planner its first path, the rest of its passes and
/// the problems in turn; the process's peak resident set, and its resident set before.
fn memory_run(case: &Case, queries: &[[Point; 2]]) -> serde_json::Value {
    let before = status_mb("VmRSS:");
    let [s0, g0] = queries[0];
    let (mut scene, _) = open(&case.text, s0, g0);
    let mut planner = Planner::default();
    planner.plan(&scene, &options());
    planner.finish_passes();
    for &[s, t] in queries.iter().take(PROBLEMS) {
        [scene.start, scene.goal] = [s, t];
        planner.same_obstacles_next();
        planner.plan(&scene, &options());
    }
    serde_json::json!({"peak_mb": status_mb("VmHWM:"), "before_mb": before})
}

/// [`memory_run`] in a child process (this binary with `--memory NAME`).
fn memory_of(name: &str) -> Option<serde_json::Value> {
    let exe = std::env::current_exe().ok()?;
    let out = std::process::Command::new(exe)
        .args([
            "--memory",
            name,
            "--graph",
            GRAPH.get().map_or("auto", |g| g.name()),
        ])
        .output()
        .ok()?;
    if !out.status.success() {
        eprintln!("memory of {name}: {}", String::from_utf8_lossy(&out.stderr));
        return None;
    }
    serde_json::from_slice(out.stdout.trim_ascii()).ok()
}
