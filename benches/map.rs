//! Map benchmark (`make bench`, issue #11 item 9): picture → path on a 600 × 500 SLAM-like
//! map (benches/common/slam_map.rs): PGM bytes → occupancy → exact outlines with the
//! default corner simplification → scene → plan (query graph), and goal drags re-planned
//! by one Planner. Prints a Markdown section (medians of its own runs) and writes the map
//! to target/bench-scenes/slam_600x500.pgm for benches/wasm_map.mjs, and its scene (default
//! simplification, the bench's start and goal) to target/bench-scenes/slam_600x500.json
//! for the Polyanya comparison (benches/polyanya_plan.mjs).

use std::time::Instant;

use turnpath::geom::pt;
use turnpath::plan::{PlanOptions, Planner};
use turnpath::scene::ros::{parse_pgm, ros_map};
use turnpath::scene::Scene;

#[path = "common/slam_map.rs"]
mod slam_map;
use slam_map::{slam_pgm, SLAM_GOAL, SLAM_H, SLAM_START, SLAM_W};

// This thread's CPU ms, the clock the Polyanya comparison reads: on a shared machine wall
// time includes waiting for a core.
#[path = "common/cpu_clock.rs"]
mod cpu_clock;
use cpu_clock::cpu_ms;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

fn main() {
    let pgm = slam_pgm();
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/target/bench-scenes");
    std::fs::create_dir_all(dir).expect("target/bench-scenes");
    std::fs::write(format!("{dir}/slam_600x500.pgm"), &pgm).expect("write the map");
    let tolerance = turnpath::detect::SIMPLIFY_PX_DEFAULT;
    let runs = 21;
    let (mut open, mut read, mut planned, mut total) = (vec![], vec![], vec![], vec![]);
    let (mut vertices, mut length, mut nodes) = (0, 0.0, 0);
    let c0 = cpu_ms();
    for _ in 0..runs {
        let t0 = Instant::now();
        let map = ros_map(&parse_pgm(&pgm).expect("pgm"), None).expect("map");
        let mut json = map.scene_json(false, tolerance);
        open.push(ms(t0));
        let t1 = Instant::now();
        let mut scene = Scene::from_json(&json).expect("scene");
        scene.start = pt(SLAM_START[0], SLAM_START[1]);
        scene.goal = pt(SLAM_GOAL[0], SLAM_GOAL[1]);
        read.push(ms(t1));
        let t2 = Instant::now();
        let p = Planner::default().plan(&scene, &PlanOptions::default());
        planned.push(ms(t2));
        total.push(ms(t0));
        assert!(p.reachable, "{:?}", p.reason);
        vertices = scene
            .obstacles
            .iter()
            .map(|o| o.vertex_count())
            .sum::<usize>();
        (length, nodes) = (p.length, p.nodes.len());
        json.clear();
    }
    // Mean CPU ms of a whole run.
    let total_cpu = c0.zip(cpu_ms()).map_or("—".to_string(), |(a, b)| {
        format!("{:.2}", (b - a) / runs as f64)
    });
    // Drags: the goal moves 1 px a frame along a row of its room; one Planner keeps the
    // query graph between frames, as the app's Engine does.
    let map = ros_map(&parse_pgm(&pgm).unwrap(), None).unwrap();
    let mut scene = Scene::from_json(&map.scene_json(false, tolerance)).unwrap();
    scene.start = pt(SLAM_START[0], SLAM_START[1]);
    scene.goal = pt(SLAM_GOAL[0], SLAM_GOAL[1]);
    std::fs::write(format!("{dir}/slam_600x500.json"), scene.to_json()).expect("write the scene");
    let mut planner = Planner::default();
    let mut frames = Vec::new();
    for k in 0..60 {
        scene.goal = pt(SLAM_GOAL[0] - 30.0 + k as f64, SLAM_GOAL[1]);
        let t = Instant::now();
        let p = planner.plan(&scene, &PlanOptions::default());
        frames.push(ms(t));
        assert!(p.reachable);
    }
    let within = frames.iter().filter(|&&f| f <= 16.0).count();
    println!("\n### Map: picture → path on a {SLAM_W}×{SLAM_H} SLAM-like map (native)\n");
    println!("Default corner simplification ({tolerance} px), margin 0; {vertices} ring vertices, {nodes} nodes, path {length:.2} px. Wall-clock medians of {runs} runs; picture → path also as the mean CPU ms of this thread (the machine may be shared).\n");
    println!("| PGM → scene ms | scene read ms | plan ms | picture → path ms | picture → path CPU ms | drag frame ms (median) | frames ≤ 16 ms |");
    println!("|---:|---:|---:|---:|---:|---:|---:|");
    println!(
        "| {:.2} | {:.2} | {:.2} | {:.2} | {total_cpu} | {:.2} | {within}/{} |",
        median(open),
        median(read),
        median(planned),
        median(total),
        median(frames.clone()),
        frames.len()
    );
}
