//! The big-map bench's obstacle edits (benches/common/map_edits.rs: a piece of furniture
//! moved, a wall corner dragged; benches/big_maps.rs measures them with the rest) alone,
//! for profiling one edit frame (`valgrind --tool=callgrind`, perf): each edit's frames
//! through `Planner::plan` on one planner, wall ms p50 / p95 / max and how each frame's
//! mesh or graph was made.
//!
//! Usage: `cargo run --release --example edit_frames -- MAP [REPEAT] [--frames N]`, MAP a
//! Moving AI `.map` file (its `.map.scen` beside it gives the longest problem) or
//! `gen-city-512` (the bench's generated city); REPEAT runs of each edit.

use std::collections::BTreeMap;
use std::time::Instant;
use turnpath::geom::Point;
use turnpath::plan::{PlanOptions, Planner};

#[path = "../benches/common/grid_maps.rs"]
#[allow(dead_code)]
mod grid_maps;
use grid_maps::{cell_centre as centre, map_scene, Grid, Rng, CELL_PX};
#[path = "../benches/common/map_edits.rs"]
#[allow(dead_code)]
mod map_edits;

/// The map's text and its longest problem (cells: sx, sy, gx, gy), as the bench picks
/// them.
fn case(name: &str) -> (String, [usize; 4]) {
    if name == "gen-city-512" {
        // The bench's: the first map of its second generator (benches/big_maps.rs).
        let mut rng = Rng(20261224);
        let g = grid_maps::city(512, &mut rng);
        let p = g.long_problems(6, &mut rng)[0];
        return (g.map_text(), p);
    }
    grid_maps::longest_scen_problem(name)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args
        .first()
        .expect("usage: edit_frames MAP [REPEAT] [--frames N]");
    let repeat: usize = args.get(1).and_then(|r| r.parse().ok()).unwrap_or(1);
    let frames = (args.iter().position(|a| a == "--frames"))
        .and_then(|i| args.get(i + 1)?.parse().ok())
        .unwrap_or(60);
    let (text, [sx, sy, gx, gy]) = case(name);
    let g = Grid::of_map_text(&text);
    let mut scene = map_scene(&text);
    (scene.start, scene.goal) = (centre(sx, sy), centre(gx, gy));
    let opts = PlanOptions::default();
    let first = Planner::default().plan(&scene, &opts);
    let cell = |p: Point| (p.y as usize / CELL_PX) * g.w + p.x as usize / CELL_PX;
    let ends = [cell(scene.start), cell(scene.goal)];
    let site = map_edits::Site {
        g: &g,
        scene: &scene,
        path: &first.path,
        ends: &ends,
        cell_px: CELL_PX as f64,
        frames,
    };
    let chosen: Vec<_> = [map_edits::furniture(&site), map_edits::wall_corner(&site)]
        .into_iter()
        .flatten()
        .collect();
    let mut planner = Planner::default();
    planner.plan(&scene, &opts);
    for edit in &chosen {
        for _ in 0..repeat {
            edit.apply(&mut scene, None);
            planner.plan(&scene, &opts);
            let (mut wall, mut builds, mut sum) = (Vec::new(), BTreeMap::new(), 0.0);
            for k in 0..edit.offsets.len() {
                edit.apply(&mut scene, Some(k));
                // (As the page's set_geometry: only the moved obstacle is checked.)
                if let Err(e) = scene.validate_changed(&[edit.obstacle]) {
                    println!("frame {k} refused: {e}");
                    break;
                }
                let t = Instant::now();
                let p = planner.plan(&scene, &opts);
                wall.push(t.elapsed().as_secs_f64() * 1e3);
                sum += p.length;
                *builds.entry(planner.last_query.name()).or_insert(0) += 1;
            }
            edit.apply(&mut scene, None);
            if wall.is_empty() {
                continue;
            }
            wall.sort_by(f64::total_cmp);
            let n = wall.len();
            let p95 = wall[((n as f64 * 0.95).ceil() as usize).clamp(1, n) - 1];
            println!(
                "{name} {}: {n} frames, wall p50 {:.3} p95 {p95:.3} max {:.3} ms; {builds:?}; lengths' sum {sum:.6}",
                edit.kind,
                wall[n / 2],
                wall[n - 1],
            );
        }
    }
}
