//! Mesh query harness: the six longest problems of a map on one kept NavMesh, `search`
//! alone, repeated; per query µs (median of rounds), nodes expanded and the lengths.
//! Usage: mesh_query REPS MAP… (names: shared maps by file stem, or gen-maze-256).
//! Load-independent: `valgrind --tool=callgrind --toggle-collect='turnpath::stages::mesh::search::search_within' mesh_query 1 MAP`
//! counts the searches' instructions alone (2 × 6 searches with REPS 1).
use std::time::Instant;
use turnpath::geom::{signed_area2, Bbox, Point, Ring};
use turnpath::stages::mesh::{search, NavMesh};

#[path = "../benches/common/grid_maps.rs"]
#[allow(dead_code)]
mod grid_maps;
use grid_maps::{cell_centre, map_scene, Rng};

fn rings(scene: &turnpath::scene::Scene) -> Vec<Ring> {
    let oriented = |r: &Ring, ccw: bool| {
        let mut r = r.clone();
        if (signed_area2(&r) > 0.0) != ccw {
            r.reverse();
        }
        r
    };
    let mut out: Vec<Ring> = scene
        .obstacles
        .iter()
        .map(|o| oriented(&o.exterior, true))
        .collect();
    for o in &scene.obstacles {
        out.extend(o.interiors.iter().map(|r| oriented(r, false)));
    }
    out
}

fn case(name: &str) -> (String, Vec<[usize; 4]>) {
    if name == "gen-maze-256" {
        let mut rng = Rng(20251224);
        let _ = grid_maps::city(256, &mut rng);
        let g = grid_maps::maze(256, 6, &mut rng);
        let p = g.long_problems(6, &mut rng);
        return (g.map_text(), p);
    }
    let dir = "/work/shared/realmaps/movingai-large";
    let text = std::fs::read_to_string(format!("{dir}/{name}.map")).unwrap();
    let scen = std::fs::read_to_string(format!("{dir}/{name}.map.scen")).unwrap();
    let mut rows: Vec<(f64, [usize; 4])> = scen
        .lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            let c = |i: usize| f.get(i)?.parse::<usize>().ok();
            Some((f.get(8)?.parse().ok()?, [c(4)?, c(5)?, c(6)?, c(7)?]))
        })
        .collect();
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    (text, rows.into_iter().take(6).map(|r| r.1).collect())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let reps: usize = args[0].parse().unwrap();
    for name in &args[1..] {
        let (text, problems) = case(name);
        let scene = map_scene(&text);
        let world = Bbox {
            min_x: 0.0,
            min_y: 0.0,
            max_x: scene.width,
            max_y: scene.height,
        };
        let t = Instant::now();
        let mesh = NavMesh::build(&rings(&scene), world).unwrap();
        let build_ms = t.elapsed().as_secs_f64() * 1e3;
        let qs: Vec<[Point; 2]> = problems
            .iter()
            .map(|&[a, b, c, d]| [cell_centre(a, b), cell_centre(c, d)])
            .collect();
        let mut lengths = Vec::new();
        let mut expanded = 0;
        for q in &qs {
            let p = search(&mesh, q[0], q[1]).unwrap();
            lengths.push(p.length);
            expanded += p.expanded;
        }
        let mut per = Vec::new();
        for _ in 0..reps.max(1) {
            let t = Instant::now();
            for q in &qs {
                std::hint::black_box(search(&mesh, q[0], q[1]));
            }
            per.push(t.elapsed().as_secs_f64() * 1e6 / qs.len() as f64);
        }
        per.sort_by(f64::total_cmp);
        println!(
            "{name}: tris {} build {build_ms:.1} ms, query median {:.1} us (min {:.1}), expanded/query {:.1}, lengths {:?}",
            mesh.tris.len(),
            per[per.len() / 2],
            per[0],
            expanded as f64 / qs.len() as f64,
            lengths
        );
    }
}
