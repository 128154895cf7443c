//! The big-map bench's drag (benches/big_maps.rs: the first problem's goal round a 3-cell
//! circle, the start fixed) alone, for profiling a drag frame: each frame through
//! `Planner::plan` on one planner (CPU ms of this thread, as the bench), then on the map's mesh through a
//! [`SearchTree`] alone with what each frame did ([`turnpath::stages::mesh::TreeFrame`]:
//! the goal face's nodes scanned, the nodes expanded, the open list's entries re-keyed, the
//! tree's size, whether it was seeded or dropped).
//!
//! Usage: `cargo run --release --example drag_frames -- MAP [ROUNDS] [--frames]`, MAP a Moving
//! AI `.map` file (its `.map.scen` beside it gives the longest problem) or `gen-city-512` /
//! `gen-city-1024` (the bench's generated cities); ROUNDS times round the circle (default
//! 3); `--frames` prints every frame, not only each round's summary.

use turnpath::geom::{signed_area2, Bbox, Ring};
use turnpath::plan::{GraphMode, PlanOptions, Planner};
use turnpath::stages::mesh::{NavMesh, SearchTree, Searched};

#[path = "../benches/common/grid_maps.rs"]
#[allow(dead_code)]
mod grid_maps;
use grid_maps::{cell_centre as centre, map_scene_at, Grid, Rng};
#[path = "../benches/common/cpu_clock.rs"]
mod cpu_clock;

/// This thread's CPU ms (the bench's clock: on a shared machine wall time waits for a core).
fn now() -> f64 {
    cpu_clock::cpu_ms().unwrap_or(f64::NAN)
}

/// The map's text and its longest problem (cells: sx, sy, gx, gy), as the bench picks
/// them.
fn case(name: &str) -> (String, [usize; 4]) {
    if let Some(n) = name.strip_prefix("gen-city-") {
        // The bench's: its second generator's cities, 512 then 1024 (benches/big_maps.rs).
        let mut rng = Rng(20261224);
        let mut made = None;
        for size in [512, 1024] {
            let g = grid_maps::city(size, &mut rng);
            let p = g.long_problems(6, &mut rng)[0];
            if n == size.to_string() {
                made = Some((g.map_text(), p));
            }
        }
        return made.expect("gen-city-512 or gen-city-1024");
    }
    grid_maps::longest_scen_problem(name)
}

/// p50, p95 and max of `v` (ms).
fn spread(v: &[f64]) -> String {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let p95 = v[((n as f64 * 0.95).ceil() as usize).clamp(1, n) - 1];
    format!("p50 {:.3} p95 {p95:.3} max {:.3} ms", v[n / 2], v[n - 1])
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args
        .first()
        .expect("usage: drag_frames MAP [ROUNDS] [--frames]");
    let rounds: usize = args.get(1).and_then(|r| r.parse().ok()).unwrap_or(3);
    let every = args.iter().any(|a| a == "--frames");
    let (text, [sx, sy, gx, gy]) = case(name);
    let g = Grid::of_map_text(&text);
    let (start, goal) = (centre(sx, sy), centre(gx, gy));
    let goals = g.drag_goals([gx, gy]);
    let mut scene = map_scene_at(&text, Some((start, goal)));
    let opts = PlanOptions {
        graph: GraphMode::Mesh,
        ..Default::default()
    };

    // As the bench: the first problem planned, then the frames on the same planner.
    let mut planner = Planner::default();
    let first = planner.plan(&scene, &opts);
    println!(
        "{name}: {} frames a round, the first path {:.1} px ({} expanded)",
        goals.len(),
        first.length,
        first.expanded
    );
    for round in 0..rounds {
        let mut wall = Vec::new();
        for &to in &goals {
            scene.goal = to;
            planner.same_obstacles_next();
            let t = now();
            let p = planner.plan(&scene, &opts);
            wall.push(now() - t);
            if every {
                println!(
                    "  plan {:.3} ms, {} expanded",
                    wall[wall.len() - 1],
                    p.expanded
                );
            }
        }
        println!("planner round {round}: {}", spread(&wall));
    }

    // The tree alone on the mesh of the scene's own rings (as the planner's for a map at
    // margin 0): exteriors counter-clockwise, rooms clockwise.
    let oriented = |r: &Ring, ccw: bool| {
        let mut r = r.clone();
        if (signed_area2(&r) > 0.0) != ccw {
            r.reverse();
        }
        r
    };
    let mut rings: Vec<Ring> = (scene.obstacles.iter())
        .map(|o| oriented(&o.exterior, true))
        .collect();
    for o in &scene.obstacles {
        rings.extend(o.interiors.iter().map(|r| oriented(r, false)));
    }
    let world = Bbox {
        min_x: 0.0,
        min_y: 0.0,
        max_x: scene.width,
        max_y: scene.height,
    };
    let mesh = NavMesh::build(&rings, world).expect("the mesh");
    // A plain search (a tree's first query: no end shared with a last one), then the same
    // query grown as a tree (its end shared), for what the tree's search costs more.
    let mut tree = SearchTree::default();
    for what in ["plain search", "tree seeded"] {
        let t = now();
        tree.search(&mesh, start, goal, usize::MAX);
        let ms = now() - t;
        println!("{what}: {ms:.3} ms, {:?}", tree.last_frame());
    }
    for round in 0..rounds {
        let (mut wall, mut sum) = (Vec::new(), [0usize; 3]);
        for &to in &goals {
            let t = now();
            let found = tree.search(&mesh, start, to, usize::MAX);
            wall.push(now() - t);
            let f = tree.last_frame();
            sum[0] += f.scanned;
            sum[1] += f.expanded;
            sum[2] += f.rekeyed;
            if every {
                let length = match found {
                    Searched::Found(p) => p.length,
                    _ => f64::NAN,
                };
                println!(
                    "  tree {:.3} ms, length {length:.3}: {f:?}",
                    wall[wall.len() - 1]
                );
            }
        }
        let f = tree.last_frame();
        println!(
            "tree round {round}: {}; per frame: scanned {}, expanded {}, re-keyed {}; nodes {}, open {}",
            spread(&wall),
            sum[0] / goals.len(),
            sum[1] / goals.len(),
            sum[2] / goals.len(),
            f.nodes,
            f.open
        );
    }
}
