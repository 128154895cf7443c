//! Where a Moving AI map's open goes (`cargo run --release --example open_profile -- MAP...`):
//! each step of the native open timed on its own (the least of a few runs, this thread's CPU ms).
#[path = "../benches/common/cpu_clock.rs"]
mod cpu_clock;
use turnpath::plan::{PlanOptions, Planner};
use turnpath::scene::movingai::{open_movingai, parse_movingai};
use turnpath::scene::Scene;

fn ms<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut t = Vec::new();
    let mut out = None;
    for _ in 0..runs {
        let t0 = cpu_clock::cpu_ms().unwrap();
        out = Some(f());
        t.push(cpu_clock::cpu_ms().unwrap() - t0);
    }
    t.sort_by(f64::total_cmp);
    (t[0], out.unwrap())
}

fn main() {
    let runs = 5;
    for path in std::env::args().skip(1) {
        let text = std::fs::read_to_string(&path).expect("map");
        // OPEN_LOOP=N: only the open with its ends given, N times (for a profiler).
        if let Some(n) = std::env::var("OPEN_LOOP").ok().and_then(|v| v.parse().ok()) {
            let given = Some((turnpath::geom::pt(1.0, 1.0), turnpath::geom::pt(3.0, 1.0)));
            let (t, _) = ms(n, || open_movingai(&text, 2, 0.0, given).unwrap().1);
            println!("{path}: open with ends given, least of {n}: {t:.3} ms");
            continue;
        }
        // OPEN_PLAN=N: the whole native open (text → scene → first path on a fresh
        // planner, the ends given: the map's own), N times (for a profiler: the mesh build's share).
        if let Some(n) = std::env::var("OPEN_PLAN").ok().and_then(|v| v.parse().ok()) {
            let own = open_movingai(&text, 2, 0.0, None).unwrap().1;
            let given = Some((own.start, own.goal));
            let (t, len) = ms(n, || {
                let scene = open_movingai(&text, 2, 0.0, given).unwrap().1;
                Planner::default()
                    .plan(&scene, &PlanOptions::default())
                    .length
            });
            println!("{path}: open + first path, least of {n}: {t:.3} ms (len {len:.3})");
            continue;
        }
        let (parse, map) = ms(runs, || parse_movingai(&text, 2).unwrap());
        let (blocked, mask) = ms(runs, || map.blocked(false));
        let (ends, _) = ms(runs, || map.free_ends(false));
        let (trace, obs) = ms(runs, || {
            turnpath::scene::occupancy::mask_obstacles(&mask, map.width, map.height, 0.0)
        });
        let (scene_ms, scene) = ms(runs, || map.scene(false, 0.0));
        let (json, text_json) = ms(runs, || scene.to_json());
        let (read, back) = ms(runs, || Scene::from_json(&text_json).unwrap());
        let (validate, _) = ms(runs, || scene.validate().unwrap());
        let (plan, p) = ms(runs, || {
            Planner::default()
                .plan(&back, &PlanOptions::default())
                .length
        });
        let given = (scene.start, scene.goal);
        let (cells_free, a) = ms(runs, || open_movingai(&text, 2, 0.0, None).unwrap().1);
        let (cells_given, b) = ms(runs, || {
            open_movingai(&text, 2, 0.0, Some(given)).unwrap().1
        });
        assert!(a == scene && b == scene);
        let (check, _) = ms(runs, || scene.check_ranges().unwrap());
        println!(
            "{path}: {}x{} px, {} obstacles, {} vertices; pixels: parse+upscale {parse:.2} blocked {blocked:.2} ends {ends:.2} trace {trace:.2} scene {scene_ms:.2}; cells: open {cells_free:.2}, ends given {cells_given:.2}; to_json {json:.2} from_json {read:.2} validate {validate:.2} check_ranges {check:.2} plan {plan:.2} (len {p:.1})",
            map.width, map.height, obs.obstacles.len(), obs.vertex_count()
        );
    }
}
