//! `turnpath`: the command-line interface over the same core the browser uses.
//!
//! ```text
//! turnpath detect IMAGE [options]      turning points as JSON
//! turnpath scene IMAGE --start x,y --goal x,y [detect options]   a scene JSON
//! turnpath plan SCENE.json|- [options] the shortest path as JSON
//! ```
//! Errors: one line on stderr, exit status 2.

use std::process::ExitCode;

fn usage() -> &'static str {
    "usage: turnpath detect IMAGE [options] | turnpath scene IMAGE --start x,y --goal x,y | turnpath plan SCENE.json|- [options]"
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result: Result<String, String> = match args.first().map(String::as_str) {
        Some("--help") | Some("-h") | None => Ok(usage().to_string()),
        Some("plan") => cmd_plan(&args[1..]),
        Some(other) => Err(format!("unknown command {other:?}; {}", usage())),
    };
    match result {
        Ok(out) => {
            println!("{out}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("turnpath: {message}");
            ExitCode::from(2)
        }
    }
}

/// `turnpath plan SCENE.json|- [--visibility exact|paper] [--search dijkstra|modified]
/// [--bench N] [--svg OUT.svg]`: the plan as JSON (`Plan::to_json`); `--bench N` plans N
/// times after parsing and adds the median stage timings; `--svg` draws the plan.
fn cmd_plan(args: &[String]) -> Result<String, String> {
    use turnpath::plan::{plan, plan_with_clock, PlanTimings};
    use turnpath::scene::{Scene, SearchMethod, VisibilityMethod};
    let mut input: Option<&str> = None;
    let mut visibility = None;
    let mut search = None;
    let mut bench: Option<usize> = None;
    let mut svg: Option<&str> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| {
            it.next()
                .map(String::as_str)
                .ok_or_else(|| format!("{name} needs a value"))
        };
        match a.as_str() {
            "--visibility" => {
                let v = value("--visibility")?;
                visibility =
                    Some(VisibilityMethod::parse(v).ok_or_else(|| {
                        format!("--visibility must be exact or paper, not {v:?}")
                    })?);
            }
            "--search" => {
                let v = value("--search")?;
                search =
                    Some(SearchMethod::parse(v).ok_or_else(|| {
                        format!("--search must be dijkstra or modified, not {v:?}")
                    })?);
            }
            "--bench" => {
                let v = value("--bench")?;
                bench = Some(
                    v.parse::<usize>()
                        .ok()
                        .filter(|&n| n > 0)
                        .ok_or_else(|| format!("--bench needs a positive count, not {v:?}"))?,
                );
            }
            "--svg" => svg = Some(value("--svg")?),
            other if other.starts_with("--") => {
                return Err(format!("plan: unknown option {other}"))
            }
            other => {
                if input.is_some() {
                    return Err(format!("plan: one scene only (got {other:?} too)"));
                }
                input = Some(other);
            }
        }
    }
    let input = input.ok_or("plan needs a scene file (or - for standard input)")?;
    let text = if input == "-" {
        let mut t = String::new();
        std::io::Read::read_to_string(&mut std::io::stdin(), &mut t)
            .map_err(|e| format!("cannot read standard input: {e}"))?;
        t
    } else {
        std::fs::read_to_string(input).map_err(|e| format!("cannot read {input}: {e}"))?
    };
    let mut scene = Scene::from_json(&text).map_err(|e| e.to_string())?;
    if let Some(v) = visibility {
        scene.visibility = v;
    }
    if let Some(s) = search {
        scene.search = s;
    }
    let p = plan(&scene);
    if let Some(path) = svg {
        std::fs::write(path, plan_svg(&scene, &p))
            .map_err(|e| format!("cannot write {path}: {e}"))?;
    }
    match bench {
        None => Ok(p.to_json()),
        Some(n) => {
            let origin = std::time::Instant::now();
            let clock = move || origin.elapsed().as_secs_f64() * 1000.0;
            let runs: Vec<PlanTimings> = (0..n)
                .map(|_| plan_with_clock(&scene, &clock).timings)
                .collect();
            let median = |f: &dyn Fn(&PlanTimings) -> f64| {
                let mut v: Vec<f64> = runs.iter().map(f).collect();
                v.sort_by(f64::total_cmp);
                v[v.len() / 2]
            };
            let t = PlanTimings {
                obstacles: median(&|t| t.obstacles),
                visibility: median(&|t| t.visibility),
                search: median(&|t| t.search),
                total: median(&|t| t.total),
            };
            Ok(p.to_json_with_timings(&t))
        }
    }
}

/// An SVG of the plan: obstacles, safety bands, the visibility graph, forbidden
/// segments (small scenes), the path and the smoothed path.
fn plan_svg(scene: &turnpath::scene::Scene, p: &turnpath::plan::Plan) -> String {
    use std::fmt::Write;
    let mut b = turnpath::geom::Bbox::of(&[
        scene.start,
        scene.goal,
        turnpath::geom::pt(0.0, 0.0),
        turnpath::geom::pt(scene.width, scene.height),
    ]);
    for q in p.inflated.iter().flatten() {
        b.min_x = b.min_x.min(q.x);
        b.min_y = b.min_y.min(q.y);
        b.max_x = b.max_x.max(q.x);
        b.max_y = b.max_y.max(q.y);
    }
    let pad = ((b.max_x - b.min_x).max(b.max_y - b.min_y) * 0.03).max(1.0);
    let stroke = ((b.max_x - b.min_x).max(b.max_y - b.min_y) / 600.0).max(0.02);
    let mut o = String::new();
    let _ = write!(
        o,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{} {} {} {}\">\n<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\"/>\n",
        b.min_x - pad,
        b.min_y - pad,
        b.max_x - b.min_x + 2.0 * pad,
        b.max_y - b.min_y + 2.0 * pad,
        b.min_x - pad,
        b.min_y - pad,
        b.max_x - b.min_x + 2.0 * pad,
        b.max_y - b.min_y + 2.0 * pad
    );
    let poly = |o: &mut String, pts: &[turnpath::geom::Point], style: &str| {
        let d: Vec<String> = pts.iter().map(|q| format!("{},{}", q.x, q.y)).collect();
        let _ = writeln!(o, "<polygon points=\"{}\" {style}/>", d.join(" "));
    };
    for q in &p.inflated {
        poly(
            &mut o,
            q,
            &format!("fill=\"#fde7c8\" stroke=\"#e0a050\" stroke-width=\"{stroke}\""),
        );
    }
    for q in &p.obstacles {
        poly(&mut o, q, "fill=\"#555\"");
    }
    let line = |o: &mut String, a: turnpath::geom::Point, c: turnpath::geom::Point, style: &str| {
        let _ = writeln!(
            o,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {style}/>",
            a.x, a.y, c.x, c.y
        );
    };
    for [a, c] in p.forbidden_pairs(300) {
        line(
            &mut o,
            p.nodes[a as usize],
            p.nodes[c as usize],
            &format!(
                "stroke=\"#e33\" stroke-opacity=\"0.25\" stroke-width=\"{}\"",
                stroke * 0.5
            ),
        );
    }
    for [a, c] in &p.visible {
        line(
            &mut o,
            p.nodes[*a as usize],
            p.nodes[*c as usize],
            &format!("stroke=\"#7a7\" stroke-width=\"{}\"", stroke * 0.7),
        );
    }
    let polyline = |o: &mut String, pts: &[turnpath::geom::Point], style: &str| {
        let d: Vec<String> = pts.iter().map(|q| format!("{},{}", q.x, q.y)).collect();
        let _ = writeln!(
            o,
            "<polyline points=\"{}\" fill=\"none\" {style}/>",
            d.join(" ")
        );
    };
    polyline(
        &mut o,
        &p.path,
        &format!("stroke=\"#1560d0\" stroke-width=\"{}\"", stroke * 3.0),
    );
    if let Some(sm) = &p.smoothed {
        polyline(
            &mut o,
            &sm.points,
            &format!("stroke=\"#a020c0\" stroke-width=\"{}\"", stroke * 2.0),
        );
    }
    for (q, c) in [(scene.start, "#1a1"), (scene.goal, "#d11")] {
        let _ = writeln!(
            o,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{c}\"/>",
            q.x,
            q.y,
            stroke * 5.0
        );
    }
    o.push_str("</svg>\n");
    o
}
