//! Planner benchmarks (`make bench`): whole plans (obstacles, visibility graph, search) on
//! deterministic scenes of disjoint convex 10-gons (1,000 and 5,000 vertices), beside the
//! naive O(n³) exact build and the paper's detection-point build. Criterion measures the
//! fast cases; the Markdown summary on stdout takes medians of its own runs (the slow
//! builds run once). The scenes (and the random ones, benches/common/scene_gen.rs) are also
//! written to target/bench-scenes/ for benches/pyvisgraph_plan.py, benches/wasm_plan.mjs
//! and benches/polyanya_plan.mjs (same generators as benches/scene_gen.py and .mjs). The
//! concave table times issue #16's cases (benches/common/concave_gen.rs): a
//! 10,001-vertex comb and 5,000 overlapping random triangles, with and without
//! `convexify` (written to target/bench-scenes/ too, for `turnpath plan`).

use std::time::Instant;

use criterion::{black_box, Criterion};
use turnpath::geom::{pt, Ring};
use turnpath::plan::{plan, plan_with, GraphMode, PlanOptions, Planner};
use turnpath::scene::{Scene, VisibilityMethod};
use turnpath::stages::margin::Vehicle;
use turnpath::stages::obstacles::build_obstacles;
use turnpath::stages::visibility::{build_visibility, CachedBuild, ExactBuild, VisibilityOptions};

#[path = "common/scene_gen.rs"]
mod scene_gen;
use scene_gen::{disjoint_scene, random_scene};
#[path = "common/concave_gen.rs"]
mod concave_gen;
use concave_gen::{comb_scene, triangles_scene};
// This thread's CPU ms (the planner runs on the calling thread): on a shared machine wall
// time includes waiting for a core, so the summary shows both.
#[path = "common/cpu_clock.rs"]
mod cpu_clock;
use cpu_clock::cpu_ms;

/// The browser benchmark's drag scene (benches/browser_bench.mjs): 100 decagons on a
/// 10 × 10 grid with the vehicle's safety band, 2,002 nodes once banded.
fn drag_scene() -> Scene {
    let mut obstacles: Vec<Ring> = Vec::new();
    for i in 0..10 {
        for j in 0..10 {
            let cx = 60.0 + i as f64 * 100.0 + (j % 2) as f64 * 30.0;
            let cy = 60.0 + j as f64 * 95.0;
            obstacles.push(
                (0..10)
                    .map(|k| {
                        let a = std::f64::consts::TAU * k as f64 / 10.0;
                        let r2 = |x: f64| (x * 100.0).round() / 100.0;
                        pt(r2(cx + 26.0 * a.cos()), r2(cy + 26.0 * a.sin()))
                    })
                    .collect(),
            );
        }
    }
    let mut s = Scene::new(pt(5.0, 5.0), pt(1095.0, 995.0), obstacles);
    s.width = 1100.0;
    s.height = 1000.0;
    s.vehicle = Some(Vehicle {
        wheelbase_m: 0.5,
        tread_m: 0.3,
        max_steer_deg: 35.0,
        length_m: 0.6,
        width_m: 0.4,
        turn_angle_deg: 90.0,
    });
    s.scale_m_per_px = Some(0.05);
    s
}

/// One frame per step of the browser benchmark's drag of obstacle 55's first vertex.
fn drag_frames(s: &Scene, frames: usize) -> Vec<Scene> {
    let p0 = s.obstacles[55].exterior[0];
    (1..=frames)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / frames as f64;
            let mut f = s.clone();
            f.obstacles[55].exterior[0] = pt(
                ((p0.x + 40.0 * a.sin()) * 100.0).round() / 100.0,
                ((p0.y + 25.0 * (1.0 - a.cos())) * 100.0).round() / 100.0,
            );
            f
        })
        .collect()
}

fn quantile(v: &[f64], q: f64) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}

fn median_ms(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut v: Vec<f64> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() * 1000.0
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The live-editing table: a drag re-plans every frame.
fn drag_table() {
    // Live editing: a drag re-plans every frame; the cached visibility build keeps the
    // graph of everything but the dragged obstacle.
    let drag = drag_scene();
    let frames = drag_frames(&drag, 120);
    let full = PlanOptions {
        graph: GraphMode::Full,
        ..Default::default()
    };
    let mut planner = Planner::default();
    black_box(planner.plan(&drag, &full));
    let (mut cached_ms, mut full_ms, mut kinds) = (Vec::new(), Vec::new(), [0usize; 4]);
    for f in &frames {
        let t = Instant::now();
        let p = planner.plan(f, &full);
        cached_ms.push(t.elapsed().as_secs_f64() * 1000.0);
        kinds[planner.visibility.last_build as usize] += 1;
        let t = Instant::now();
        let q = plan_with(f, &full);
        full_ms.push(t.elapsed().as_secs_f64() * 1000.0);
        assert_eq!(p.length, q.length, "cached and full plans differ");
    }
    let n = plan(&drag).nodes.len();
    println!("\n### Planner (native): dragging a vertex of a 1,000-vertex banded scene\n");
    println!("The browser benchmark's drag ({n} nodes once banded), 120 frames; every frame re-plans. Cached builds per frame: {} full, {} unchanged, {} new base, {} reused.\n", kinds[CachedBuild::Full as usize], kinds[CachedBuild::Unchanged as usize], kinds[CachedBuild::NewBase as usize], kinds[CachedBuild::Reused as usize]);
    println!("| plan per frame | p50 ms | p95 ms | max ms |");
    println!("|---|---:|---:|---:|");
    for (name, v) in [("cached (the app)", &cached_ms), ("full rebuild", &full_ms)] {
        println!(
            "| {name} | {:.2} | {:.2} | {:.2} |",
            quantile(v, 0.5),
            quantile(v, 0.95),
            quantile(v, 1.0)
        );
    }
}

/// The concave maps' table (issue #16's figures): whole plans as `turnpath plan` makes
/// them.
fn concave_table(concave: &[(&str, &str, Scene)]) {
    println!("\n### Planner (native): concave maps (issue #16: under 2 s)\n");
    println!("Whole plans as `turnpath plan` makes them (the query graph); margin 0.\n");
    println!(
        "| scene | nodes | passes | length | plan ms wall (median of 5) | plan ms CPU (mean) |"
    );
    println!("|---|---:|---:|---:|---:|---:|");
    for (name, _, s) in concave {
        let p = plan(s);
        let cpu0 = cpu_ms();
        let total = median_ms(5, || {
            black_box(plan(s));
        });
        let cpu = match (cpu0, cpu_ms()) {
            (Some(a), Some(b)) => format!("{:.0}", (b - a) / 5.0),
            _ => "—".to_string(),
        };
        println!(
            "| {name} | {} | {} | {:.3} | {total:.0} | {cpu} |",
            p.nodes.len(),
            p.expanded,
            p.length
        );
    }
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let sizes = [1000usize, 5000];
    let scenes: Vec<Scene> = sizes.iter().map(|&n| disjoint_scene(n)).collect();
    // Every bench scene, for the other pieces (benches/polyanya_plan.mjs compares both
    // kinds at three sizes).
    let _ = std::fs::create_dir_all("target/bench-scenes");
    for n in [1000usize, 5000, 20000] {
        for (kind, s) in [("disjoint", disjoint_scene(n)), ("random", random_scene(n))] {
            let _ = std::fs::write(format!("target/bench-scenes/{kind}_{n}.json"), s.to_json());
        }
    }

    let concave = [
        ("comb, 10,001 vertices", "comb_10001", comb_scene(2500)),
        (
            "5,000 random triangles, `convexify: false`",
            "triangles_5000",
            triangles_scene(5000, false),
        ),
        (
            "5,000 random triangles, convexified",
            "triangles_5000_convex",
            triangles_scene(5000, true),
        ),
    ];
    for (_, file, s) in &concave {
        let _ = std::fs::write(format!("target/bench-scenes/{file}.json"), s.to_json());
    }

    let mut c = Criterion::default().sample_size(20).configure_from_args();
    for (n, s) in sizes.iter().zip(&scenes) {
        c.bench_function(&format!("plan_exact_{n}"), |b| {
            b.iter(|| plan(black_box(s)))
        });
    }
    c.final_summary();

    drag_table();
    concave_table(&concave);

    println!("\n### Planner (native): whole plan on disjoint convex 10-gons\n");
    println!("| vertices | nodes | visible edges | plan ms wall (median) | plan ms CPU (mean) | visibility ms | grid work ÷ n² log₂ n | rotational sweep alone ms | naive O(n³) build ms | paper detection-point build ms | naive ÷ plan | paper ÷ plan |");
    println!("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (n, s) in sizes.iter().zip(&scenes) {
        let p = plan(s);
        let cpu0 = cpu_ms();
        let total = median_ms(31, || {
            black_box(plan(s));
        });
        let cpu = match (cpu0, cpu_ms()) {
            (Some(a), Some(b)) => format!("{:.2}", (b - a) / 31.0),
            _ => "—".to_string(),
        };
        let rings: Vec<_> = s.obstacles.iter().map(|o| o.exterior.clone()).collect();
        let obs = build_obstacles(&rings, true, 0.0);
        let vis = median_ms(31, || {
            black_box(build_visibility(
                s.start,
                s.goal,
                &obs.rings(),
                &VisibilityOptions::new(VisibilityMethod::Exact, true),
            ));
        });
        let work = build_visibility(
            s.start,
            s.goal,
            &obs.rings(),
            &VisibilityOptions::new(VisibilityMethod::Exact, true),
        )
        .grid_work;
        let sweep = median_ms(5, || {
            black_box(build_visibility(
                s.start,
                s.goal,
                &obs.rings(),
                &VisibilityOptions {
                    build: ExactBuild::Sweep,
                    ..VisibilityOptions::default()
                },
            ));
        });
        // The slow builds run once, and only on the small scene (minutes otherwise).
        let (naive, paper) = if *n <= 1000 && !quick {
            let naive = median_ms(1, || {
                black_box(build_visibility(
                    s.start,
                    s.goal,
                    &obs.rings(),
                    &VisibilityOptions {
                        build: ExactBuild::Naive,
                        ..VisibilityOptions::default()
                    },
                ));
            });
            let paper = median_ms(1, || {
                black_box(build_visibility(
                    s.start,
                    s.goal,
                    &obs.rings(),
                    &VisibilityOptions::new(VisibilityMethod::Paper, true),
                ));
            });
            (Some(naive), Some(paper))
        } else {
            (None, None)
        };
        let cell = |x: Option<f64>| x.map_or("not run".to_string(), |v| format!("{v:.1}"));
        let ratio = |x: Option<f64>| x.map_or("—".to_string(), |v| format!("{:.0}×", v / total));
        println!(
            "| {n} | {} | {} | {total:.2} | {cpu} | {vis:.2} | {work:.3} | {sweep:.2} | {} | {} | {} | {} |",
            p.nodes.len(),
            p.visible.len(),
            cell(naive),
            cell(paper),
            ratio(naive),
            ratio(paper)
        );
    }
}
