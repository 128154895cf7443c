//! Planner benchmarks (`make bench`): whole plans (obstacles, visibility graph, search) on
//! deterministic scenes of disjoint convex 10-gons (1,000 and 5,000 vertices), beside the
//! naive O(n³) exact build and the paper's detection-point build. Criterion measures the
//! fast cases; the Markdown summary on stdout takes medians of its own runs (the slow
//! builds run once). The scenes are also written to target/bench-scenes/ for
//! benches/pyvisgraph_plan.py and benches/wasm_plan.mjs (same generator as
//! benches/scene_gen.py).

use std::time::Instant;

use criterion::{black_box, Criterion};
use turnpath::geom::{pt, Polygon};
use turnpath::plan::plan;
use turnpath::scene::{Scene, VisibilityMethod};
use turnpath::stages::obstacles::build_obstacles;
use turnpath::stages::visibility::{build_visibility, build_visibility_naive};

/// MINSTD generator, as in benches/scene_gen.py.
struct Minstd(u64);
impl Minstd {
    fn next(&mut self) -> f64 {
        self.0 = (self.0 * 48271) % 2147483647;
        self.0 as f64 / 2147483647.0
    }
}

fn round3(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

/// n/10 disjoint convex 10-gons on a jittered 100 px grid, start and goal at opposite corners.
fn disjoint_scene(n_vertices: usize) -> Scene {
    let mut r = Minstd(12345);
    let polys = n_vertices / 10;
    let cols = (polys as f64).sqrt().ceil() as usize;
    let rows = polys.div_ceil(cols);
    let mut obstacles: Vec<Polygon> = Vec::with_capacity(polys);
    for i in 0..polys {
        let cx = 100.0 * ((i % cols) as f64 + 0.5) + (r.next() - 0.5) * 20.0;
        let cy = 100.0 * ((i / cols) as f64 + 0.5) + (r.next() - 0.5) * 20.0;
        let rad = 25.0 + r.next() * 15.0;
        let rot = r.next() * 2.0 * std::f64::consts::PI;
        obstacles.push(
            (0..10)
                .map(|j| {
                    let a = rot + 2.0 * std::f64::consts::PI * j as f64 / 10.0;
                    pt(round3(cx + rad * a.cos()), round3(cy + rad * a.sin()))
                })
                .collect(),
        );
    }
    let (w, h) = (cols as f64 * 100.0, rows as f64 * 100.0);
    let mut s = Scene::new(pt(0.0, 0.0), pt(w, h), obstacles);
    s.width = w;
    s.height = h;
    s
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

/// This process's CPU time in ms (Linux /proc; None elsewhere). On a shared machine wall
/// time includes waiting for a core, so the summary shows both.
fn cpu_ms() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks * 10.0) // USER_HZ = 100 on Linux
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let sizes = [1000usize, 5000];
    let scenes: Vec<Scene> = sizes.iter().map(|&n| disjoint_scene(n)).collect();
    let _ = std::fs::create_dir_all("target/bench-scenes");
    for (n, s) in sizes.iter().zip(&scenes) {
        let _ = std::fs::write(
            format!("target/bench-scenes/disjoint_{n}.json"),
            s.to_json(),
        );
    }

    let mut c = Criterion::default().sample_size(20).configure_from_args();
    for (n, s) in sizes.iter().zip(&scenes) {
        c.bench_function(&format!("plan_exact_{n}"), |b| {
            b.iter(|| plan(black_box(s)))
        });
    }
    c.final_summary();

    println!("\n### Planner (native): whole plan on disjoint convex 10-gons\n");
    println!("| vertices | nodes | visible edges | plan ms wall (median) | plan ms CPU (mean) | visibility ms | naive O(n³) build ms | paper detection-point build ms | naive ÷ plan | paper ÷ plan |");
    println!("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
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
        let obs = build_obstacles(&s.obstacles, true, 0.0);
        let vis = median_ms(31, || {
            black_box(build_visibility(
                s.start,
                s.goal,
                &obs.inflated,
                true,
                VisibilityMethod::Exact,
            ));
        });
        // The slow builds run once, and only on the small scene (minutes otherwise).
        let (naive, paper) = if *n <= 1000 && !quick {
            let naive = median_ms(1, || {
                black_box(build_visibility_naive(s.start, s.goal, &obs.inflated));
            });
            let paper = median_ms(1, || {
                black_box(build_visibility(
                    s.start,
                    s.goal,
                    &obs.inflated,
                    true,
                    VisibilityMethod::Paper,
                ));
            });
            (Some(naive), Some(paper))
        } else {
            (None, None)
        };
        let cell = |x: Option<f64>| x.map_or("not run".to_string(), |v| format!("{v:.1}"));
        let ratio = |x: Option<f64>| x.map_or("—".to_string(), |v| format!("{:.0}×", v / total));
        println!(
            "| {n} | {} | {} | {total:.2} | {cpu} | {vis:.2} | {} | {} | {} | {} |",
            p.nodes.len(),
            p.visible.len(),
            cell(naive),
            cell(paper),
            ratio(naive),
            ratio(paper)
        );
    }
}
