//! turnpath's side of the Polyanya comparison (benches/polyanya_plan.mjs runs it with the
//! scene files as arguments): per scene, one JSON line with the whole plan's median time
//! (`plan`, a fresh planner each time: obstacles, on-demand graph, A*), its stage split
//! and per-node passes, and the re-plan with the goal moved on the same obstacles (one
//! `Planner`, whose query graph is reused). The goal moves where benches/polyanya/ moves
//! it. Each scene is also checked against this language's generator
//! (benches/common/scene_gen.rs), so every engine is known to read the same numbers.

use std::time::Instant;

use turnpath::geom::pt;
use turnpath::plan::{plan, GraphMode, PlanOptions, Planner, QueryBuild};
use turnpath::scene::Scene;

#[path = "common/cpu_clock.rs"]
mod cpu_clock;
use cpu_clock::cpu_ms;

#[path = "common/scene_gen.rs"]
mod scene_gen;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn time_ms<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let out = f();
    (out, t.elapsed().as_secs_f64() * 1000.0)
}

/// Whether `file` (target/bench-scenes/KIND_N.json) holds what the generator makes.
fn generator_agrees(file: &str, s: &Scene) -> Option<bool> {
    let stem = std::path::Path::new(file).file_stem()?.to_str()?;
    let (kind, n) = stem.split_once('_')?;
    let n: usize = n.parse().ok()?;
    let g = match kind {
        "disjoint" => scene_gen::disjoint_scene(n),
        "random" => scene_gen::random_scene(n),
        _ => return None,
    };
    Some(g.obstacles == s.obstacles && g.width == s.width && g.height == s.height)
}

/// Whether turnpath plans around the obstacles as given, as Polyanya does: the scene keeps
/// concave obstacles (`convexify: false`, as maps do), or every obstacle is strictly convex
/// (one turn sign), so its hull is itself.
fn obstacles_as_given(s: &Scene) -> bool {
    !s.convexify
        || s.obstacles.iter().map(|o| &o.exterior).all(|o| {
            let k = o.len();
            let turns: Vec<f64> = (0..k)
                .map(|i| {
                    let (a, b, c) = (o[i], o[(i + 1) % k], o[(i + 2) % k]);
                    (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x)
                })
                .collect();
            turns.iter().all(|&t| t > 0.0) || turns.iter().all(|&t| t < 0.0)
        })
}

fn main() {
    let files: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{file}: {e}"));
        let s = Scene::from_json(&text).unwrap_or_else(|e| panic!("{file}: {e}"));
        let vertices: usize = s.obstacles.iter().map(|o| o.vertex_count()).sum();
        let runs = match vertices {
            0..=2000 => 21,
            2001..=8000 => 9,
            _ => 5,
        };
        let first = plan(&s);
        // Median wall ms; mean CPU ms over the batch.
        let c0 = cpu_ms();
        let whole = median((0..runs).map(|_| time_ms(|| plan(&s)).1).collect());
        let whole_cpu = c0.zip(cpu_ms()).map(|(a, b)| (b - a) / runs as f64);

        // One plan with the stage clock: where the time goes.
        let t0 = Instant::now();
        let clock = || t0.elapsed().as_secs_f64() * 1000.0;
        let timed = PlanOptions {
            clock: Some(&clock),
            ..Default::default()
        };
        let profile = Planner::default().plan(&s, &timed);

        // Static map, moving goal: alternate the corner and the moved goal; every plan
        // after the first reuses the query graph.
        let mut moved = s.clone();
        moved.goal = pt(s.goal.x - 0.05 * s.width, s.goal.y);
        let mut planner = Planner::default();
        planner.plan(&s, &timed);
        let (mut replans, mut reused, mut moved_plan) = (Vec::new(), true, None);
        let replan_runs = 10 * runs;
        let c0 = cpu_ms();
        for _ in 0..replan_runs {
            let (p, ms) = time_ms(|| planner.plan(&moved, &PlanOptions::default()));
            reused &= planner.last_query == QueryBuild::Reused;
            replans.push(ms);
            moved_plan = Some(p);
            planner.plan(&s, &PlanOptions::default());
            reused &= planner.last_query == QueryBuild::Reused;
        }
        // Both plans of each pair are re-plans with a moved goal.
        let replan_cpu = c0
            .zip(cpu_ms())
            .map(|(a, b)| (b - a) / (2 * replan_runs) as f64);
        let moved_plan = moved_plan.expect("at least one run");
        let t = profile.timings;
        let out = serde_json::json!({
            "file": file,
            "vertices": vertices,
            "generator_agrees": generator_agrees(file, &s),
            "as_given": obstacles_as_given(&s),
            "query_graph": first.graph == GraphMode::Query,
            "plan_ms": whole,
            "plan_cpu_ms": whole_cpu,
            "obstacles_ms": t.obstacles,
            "visibility_ms": t.visibility,
            "search_ms": t.search,
            "expanded": profile.expanded,
            "nodes": profile.nodes.len(),
            "replan_ms": median(replans),
            "replan_cpu_ms": replan_cpu,
            "replan_reused": reused,
            "replan_expanded": moved_plan.expanded,
            "length": first.length,
            "moved_length": moved_plan.length,
            "runs": runs,
        });
        println!("{out}");
    }
}
