//! Polyanya (vleue/polyanya 0.18; Cui, Harabor & Grastien, IJCAI 2017) on turnpath's bench
//! scenes, for `make bench` (benches/polyanya_plan.mjs runs it natively and as
//! wasm32-wasip1 under Node's `node:wasi`).
//!
//! Usage: polyanya-bench SCENE.json… — one JSON line per scene on stdout: the navmesh bake
//! (triangulation, merge, bake) plus one query, the query alone, a query with the goal
//! moved, and the path lengths. Scenes are turnpath scene JSON, version 1 or 2 (an obstacle
//! is a ring or `{"outer": ring, "holes": [ring, …]}`; pixel-area frame, y down).
//! The mesh is the free region that holds the start: where the start is in no obstacle,
//! the scene's box enlarged by `PAD` with every obstacle as a hole, which does not change
//! a shortest path between points in the box (it stays in their hull); where the start is
//! in a room (a hole of an obstacle, as on a map whose walls enclose the free space), that
//! room's ring with the obstacles inside it as holes.
//!
//! A scene may list more problems on the same mesh, `"queries": [[sx, sy, gx, gy], …]`
//! (benches/big_maps.rs writes them for the real maps), the first `"problems"` of them the
//! map's problems and the rest a drag's frames: each one's length is in the line's
//! `"queries"` array (`length`; `ms`, the median wall ms of a few runs of it alone, for the
//! log), and each group is timed as one batch, its queries in turn round after round (at
//! least two) until the batch has used `BATCH_MS` of CPU (`"problems_query"`,
//! `"drag_query"`: the mean CPU ms per query, the calls and the batch's CPU ms), as
//! benches/big_maps.rs times turnpath's.
//!
//! Every timed figure is such a batch (benches/common/cpu_clock.rs, the clock and the
//! batches turnpath's benches use: this thread's CPU time, natively and under node:wasi):
//! a mean per call over at least `BATCH_MS` of CPU, never one short call against a clock.

use std::collections::HashMap;
use std::time::Instant;

use polyanya::{Mesh, Triangulation};
use serde_json::Value;

#[path = "../../common/cpu_clock.rs"]
mod cpu_clock;
use cpu_clock::batch;

/// How far the outer rectangle reaches past the scene's box, so start and goal on its
/// corners are inside the mesh.
const PAD: f64 = 1.0;

type P = (f64, f64);

struct Scene {
    width: f64,
    height: f64,
    start: P,
    goal: P,
    /// Outer rings.
    obstacles: Vec<Vec<P>>,
    /// The rooms of each obstacle (empty for a plain ring).
    holes: Vec<Vec<Vec<P>>>,
    /// More problems on the same mesh (start, goal).
    queries: Vec<(P, P)>,
    /// How many of `queries` are the map's problems (the rest: a drag's frames); all of
    /// them when the scene does not say.
    problems: usize,
}

fn point(v: &Value, what: &str) -> P {
    let a = v
        .as_array()
        .unwrap_or_else(|| panic!("{what}: not a point"));
    let c = |i: usize| {
        a[i].as_f64()
            .unwrap_or_else(|| panic!("{what}: not a number"))
    };
    (c(0), c(1))
}

fn ring(v: &Value) -> Vec<P> {
    v.as_array()
        .expect("ring")
        .iter()
        .map(|p| point(p, "obstacle vertex"))
        .collect()
}

fn read_scene(path: &str) -> Scene {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let v: Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    let (mut obstacles, mut holes) = (Vec::new(), Vec::new());
    for o in v["obstacles"].as_array().expect("obstacles") {
        if o.is_object() {
            obstacles.push(ring(&o["outer"]));
            holes.push(
                o["holes"]
                    .as_array()
                    .map_or(Vec::new(), |h| h.iter().map(ring).collect()),
            );
        } else {
            obstacles.push(ring(o));
            holes.push(Vec::new());
        }
    }
    Scene {
        width: v["width"].as_f64().expect("width"),
        height: v["height"].as_f64().expect("height"),
        start: point(&v["start"], "start"),
        goal: point(&v["goal"], "goal"),
        obstacles,
        holes,
        problems: v["problems"].as_u64().map_or(usize::MAX, |n| n as usize),
        queries: v["queries"].as_array().map_or(Vec::new(), |qs| {
            qs.iter()
                .map(|q| {
                    let c = |i: usize| q[i].as_f64().expect("query: not a number");
                    ((c(0), c(1)), (c(2), c(3)))
                })
                .collect()
        }),
    }
}

/// Whether `p` is strictly inside `ring` (even-odd; a point on the ring is not).
fn inside(p: P, ring: &[P]) -> bool {
    let mut odd = false;
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        let cross = (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0);
        let on = cross == 0.0
            && p.0 >= a.0.min(b.0)
            && p.0 <= a.0.max(b.0)
            && p.1 >= a.1.min(b.1)
            && p.1 <= a.1.max(b.1);
        if on {
            return false;
        }
        if (a.1 > p.1) != (b.1 > p.1) && p.0 < a.0 + (p.1 - a.1) * (b.0 - a.0) / (b.1 - a.1) {
            odd = !odd;
        }
    }
    odd
}

/// Whether ring `r` lies inside `outer`: a vertex strictly inside it (rings of one map
/// never cross, so one such vertex settles it; vertices may touch `outer`).
fn ring_inside(r: &[P], outer: &[P]) -> bool {
    r.iter().any(|&p| inside(p, outer))
}

/// The free region that holds the start: its outer ring and its obstacles (see the
/// module doc). The room is the smallest hole ring around the start that lies in no
/// obstacle nested inside it.
fn free_region(s: &Scene) -> (Vec<P>, Vec<&Vec<P>>) {
    let room = s
        .holes
        .iter()
        .flatten()
        .filter(|h| inside(s.start, h))
        .min_by(|a, b| area(a).total_cmp(&area(b)));
    match room {
        None => {
            let (x0, y0, x1, y1) = (-PAD, -PAD, s.width + PAD, s.height + PAD);
            (
                vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1)],
                s.obstacles.iter().collect(),
            )
        }
        Some(room) => {
            let inner = s
                .obstacles
                .iter()
                .filter(|o| ring_inside(o, room))
                .collect();
            (room.clone(), inner)
        }
    }
}

fn area(r: &[P]) -> f64 {
    let mut a = 0.0;
    for i in 0..r.len() {
        let (p, q) = (r[i], r[(i + 1) % r.len()]);
        a += p.0 * q.1 - q.0 * p.1;
    }
    (a / 2.0).abs()
}

fn v2(p: P) -> glam::Vec2 {
    glam::Vec2::new(p.0 as f32, p.1 as f32)
}

/// Triangulate the free space, merge triangles into convex polygons and bake: what an
/// application does once per map.
fn bake(s: &Scene) -> Mesh {
    let (outer, obstacles) = free_region(s);
    let outer: Vec<glam::Vec2> = outer.into_iter().map(v2).collect();
    let mut t = Triangulation::from_outer_edges(&outer);
    t.add_obstacles(obstacles.iter().map(|o| o.iter().map(|&p| v2(p))));
    let mut mesh = t.as_navmesh();
    mesh.merge_polygons();
    mesh.bake();
    mesh
}

/// Polyanya works in f32; its corners are the scene's vertices cast to f32, so map them
/// back to the scene's f64 numbers to measure the path as turnpath does.
fn length_f64(s: &Scene, from: P, path: &[glam::Vec2]) -> f64 {
    let mut exact: HashMap<(u32, u32), P> = HashMap::new();
    let rings = s.obstacles.iter().chain(s.holes.iter().flatten());
    for &p in rings.flatten().chain([&s.start, &s.goal]) {
        exact.insert(((p.0 as f32).to_bits(), (p.1 as f32).to_bits()), p);
    }
    let mut prev = from;
    let mut len = 0.0;
    for q in path {
        let q = exact
            .get(&(q.x.to_bits(), q.y.to_bits()))
            .copied()
            .unwrap_or((q.x as f64, q.y as f64));
        len += (q.0 - prev.0).hypot(q.1 - prev.1);
        prev = q;
    }
    len
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1000.0
}

/// Median wall ms per call and mean CPU ms per call (None without a thread clock) of one
/// call repeated: at least `runs` times and until it has used `BATCH_MS` of CPU.
fn measure(runs: usize, mut f: impl FnMut()) -> (f64, Option<f64>) {
    let b = batch(1, runs, false, |_| f());
    (median(b.wall.clone()), b.on_cpu.then_some(b.mean))
}

/// The goal moved for the re-plan row (the same point benches/polyanya_plan.mjs gives
/// turnpath): along the far edge, off the corner.
fn moved_goal(s: &Scene) -> P {
    (s.goal.0 - 0.05 * s.width, s.goal.1)
}

fn main() {
    let files: Vec<String> = std::env::args().skip(1).collect();
    if files.is_empty() {
        eprintln!("usage: polyanya-bench SCENE.json…");
        std::process::exit(2);
    }
    for file in &files {
        let s = read_scene(file);
        let vertices: usize = s
            .obstacles
            .iter()
            .chain(s.holes.iter().flatten())
            .map(Vec::len)
            .sum();
        let runs = match vertices {
            0..=2000 => 21,
            2001..=8000 => 9,
            _ => 5,
        };
        // Warm-up, then the bake and one query together, and the bake alone.
        let mesh = bake(&s);
        let (bake_query, bake_query_cpu) = measure(runs, || {
            let m = bake(&s);
            std::hint::black_box(m.path(v2(s.start), v2(s.goal)));
        });
        let (baked, baked_cpu) = measure(runs, || {
            std::hint::black_box(bake(&s));
        });
        let goal2 = moved_goal(&s);
        let queries = 20 * runs;
        let query = |to: P| {
            measure(queries, || {
                std::hint::black_box(mesh.path(v2(s.start), v2(to)));
            })
        };
        let (q, q_cpu) = query(s.goal);
        let (mq, mq_cpu) = query(goal2);
        // The listed problems: each one's length (and, for the log, the median wall ms of
        // a few runs of it alone); the groups' batches below time them.
        let listed: Vec<Value> = s
            .queries
            .iter()
            .map(|&(from, to)| {
                let wall: Vec<f64> = (0..runs)
                    .map(|_| {
                        let t = Instant::now();
                        std::hint::black_box(mesh.path(v2(from), v2(to)));
                        ms(t)
                    })
                    .collect();
                let path = mesh.path(v2(from), v2(to));
                serde_json::json!({
                    "ms": median(wall),
                    "length": path.as_ref().map(|p| length_f64(&s, from, &p.path)),
                })
            })
            .collect();
        // Each group of listed queries as one batch (none: null).
        let group = |qs: &[(P, P)]| {
            (!qs.is_empty()).then(|| {
                let b = batch(qs.len(), 2, false, |i| {
                    let (from, to) = qs[i];
                    std::hint::black_box(mesh.path(v2(from), v2(to)));
                });
                serde_json::json!({
                    "cpu_ms": b.on_cpu.then_some(b.mean),
                    "wall_median_ms": median(b.wall.clone()),
                    "calls": b.calls(),
                    "batch_cpu_ms": b.on_cpu.then_some(b.spent),
                })
            })
        };
        let split = s.problems.min(s.queries.len());
        let problems_query = group(&s.queries[..split]);
        let drag_query = group(&s.queries[split..]);
        let path = mesh.path(v2(s.start), v2(s.goal));
        let moved = mesh.path(v2(s.start), v2(goal2));
        let out = serde_json::json!({
            "file": file,
            "vertices": vertices,
            "polygons": mesh.layers[0].polygons.len(),
            "bake_query_ms": bake_query,
            "bake_query_cpu_ms": bake_query_cpu,
            "bake_ms": baked,
            "bake_cpu_ms": baked_cpu,
            "query_ms": q,
            "query_cpu_ms": q_cpu,
            "moved_query_ms": mq,
            "moved_query_cpu_ms": mq_cpu,
            "length": path.as_ref().map(|p| length_f64(&s, s.start, &p.path)),
            "length_f32": path.as_ref().map(|p| p.length),
            "moved_length": moved.as_ref().map(|p| length_f64(&s, s.start, &p.path)),
            "runs": runs,
            "queries": listed,
            "problems_query": problems_query,
            "drag_query": drag_query,
        });
        println!("{out}");
    }
}
