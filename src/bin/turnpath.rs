//! `turnpath`: the command-line interface over the same core the browser uses.
//!
//! ```text
//! turnpath detect IMAGE [options]      turning points as JSON
//! turnpath scene IMAGE --start x,y --goal x,y [detect options]   a scene JSON
//! turnpath plan SCENE.json|- [options] the shortest path as JSON
//! ```
//! Errors: one line on stderr, exit status 2.

use std::process::ExitCode;

use turnpath::detect::{DetectOptions, Detection, Detector, Polarity, ThresholdMode};

fn usage() -> &'static str {
    "usage: turnpath detect IMAGE [options] | turnpath scene IMAGE --start x,y --goal x,y | turnpath plan SCENE.json|- [options]"
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result: Result<String, String> = match args.first().map(String::as_str) {
        Some("--help") | Some("-h") | None => Ok(usage().to_string()),
        Some("detect") => cmd_detect(&args[1..]),
        Some("scene") => cmd_scene(&args[1..]),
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

// ---- vision: detect and scene ---------------------------------------------------------

/// Decoded image: RGBA bytes and size. The size is checked before decoding, so an
/// oversized file is refused without allocating its pixels.
fn load_rgba(path: &str) -> Result<(Vec<u8>, u32, u32), String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {path}: {e}"))?;
    let decode_err = |e: image::ImageError| turnpath::Error::ImageDecode(e.to_string()).to_string();
    let reader = || {
        image::ImageReader::new(std::io::Cursor::new(&bytes))
            .with_guessed_format()
            .map_err(|e| turnpath::Error::ImageDecode(e.to_string()).to_string())
    };
    let (w, h) = reader()?.into_dimensions().map_err(decode_err)?;
    turnpath::detect::check_image(w as usize * h as usize * 4, w, h).map_err(|e| e.to_string())?;
    let img = reader()?.decode().map_err(decode_err)?;
    Ok((img.to_rgba8().into_raw(), w, h))
}

/// Detection options from `--k N --c X --radius N --tb N --threshold otsu|N
/// --obstacles dark|light --raw`; other arguments are returned in order.
fn parse_detect_options(args: &[String]) -> Result<(DetectOptions, Vec<String>), String> {
    let mut o = DetectOptions::default();
    let mut rest = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{name} needs a value"))
        };
        let num = |name: &str, v: String| -> Result<u64, String> {
            v.parse::<u64>()
                .map_err(|_| format!("{name} must be a whole number, not {v:?}"))
        };
        match a.as_str() {
            "--k" => o.k = num("--k", value("--k")?)? as usize,
            "--radius" => o.radius = num("--radius", value("--radius")?)? as usize,
            "--tb" => o.tb = Some(num("--tb", value("--tb")?)? as usize),
            "--c" => {
                let v = value("--c")?;
                o.c = v
                    .parse()
                    .map_err(|_| format!("--c must be a number, not {v:?}"))?;
            }
            "--threshold" => {
                let v = value("--threshold")?;
                o.threshold =
                    if v == "otsu" {
                        ThresholdMode::Otsu
                    } else {
                        ThresholdMode::Manual(v.parse().map_err(|_| {
                            format!("--threshold must be otsu or 0..255, not {v:?}")
                        })?)
                    };
            }
            "--obstacles" => {
                o.polarity = match value("--obstacles")?.as_str() {
                    "dark" => Polarity::Dark,
                    "light" => Polarity::Light,
                    v => return Err(format!("--obstacles must be dark or light, not {v:?}")),
                }
            }
            "--raw" => o.raw = true,
            _ => rest.push(a.clone()),
        }
    }
    // The same range checks as the JSON options.
    let json = serde_json::json!({
        "k": o.k, "c": o.c, "radius": o.radius, "tb": o.tb, "raw": o.raw,
    });
    DetectOptions::from_json(&json.to_string()).map_err(|e| e.to_string())?;
    Ok((o, rest))
}

fn cmd_detect(args: &[String]) -> Result<String, String> {
    let (opts, rest) = parse_detect_options(args)?;
    let (mut image, mut bench, mut stage, mut out) = (None, None, None, None);
    let mut it = rest.into_iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--bench" => {
                let v = it.next().ok_or("--bench needs a count")?;
                let n: usize = v
                    .parse()
                    .map_err(|_| format!("--bench must be a count, not {v:?}"))?;
                if n == 0 || n > 100_000 {
                    return Err("--bench must be from 1 to 100000".into());
                }
                bench = Some(n);
            }
            "--stage" => stage = Some(it.next().ok_or("--stage needs a name")?),
            "--out" => out = Some(it.next().ok_or("--out needs a file name")?),
            s if s.starts_with("--") => return Err(format!("unknown option {s}")),
            _ if image.is_none() => image = Some(a),
            _ => return Err(format!("unexpected argument {a:?}")),
        }
    }
    let image = image.ok_or("detect needs an IMAGE file")?;
    if stage.is_some() != out.is_some() {
        return Err("--stage and --out go together".into());
    }
    let (rgba, w, h) = load_rgba(&image)?;
    let mut detector = Detector::new();
    let origin = std::time::Instant::now();
    let clock = move || origin.elapsed().as_secs_f64() * 1000.0;
    let found = detector
        .detect_with_clock(&rgba, w, h, &opts, &clock)
        .map_err(|e| e.to_string())?;
    if let (Some(stage), Some(out)) = (stage, out) {
        write_stage_png(&detector, &found, &rgba, &stage, &out)?;
    }
    let Some(n) = bench else {
        return Ok(found.to_json());
    };
    let mut runs = Vec::with_capacity(n);
    for _ in 0..n {
        let r = detector
            .detect_with_clock(&rgba, w, h, &opts, &clock)
            .map_err(|e| e.to_string())?;
        runs.push(r.timings);
    }
    let median = |f: &dyn Fn(&turnpath::detect::DetectTimings) -> f64| {
        let mut v: Vec<f64> = runs.iter().map(f).collect();
        v.sort_by(|a, b| a.total_cmp(b));
        v[v.len() / 2]
    };
    let t = turnpath::detect::DetectTimings {
        gray: median(&|t| t.gray),
        threshold: median(&|t| t.threshold),
        edges: median(&|t| t.edges),
        boundaries: median(&|t| t.boundaries),
        corners: median(&|t| t.corners),
        total: median(&|t| t.total),
    };
    Ok(found.to_json_with_timings(&t))
}

/// Write one stage's picture: gray, binary (obstacles black), edges (white on black),
/// boundaries (each object's trace in a colour on white) or corners (the image with
/// traces, candidates and turning points).
fn write_stage_png(
    d: &Detector,
    found: &Detection,
    rgba: &[u8],
    stage: &str,
    path: &str,
) -> Result<(), String> {
    let (w, h) = d.size();
    let luma = |v: &[u8], f: &dyn Fn(u8) -> u8| -> Vec<u8> {
        v.iter().flat_map(|&g| [f(g), f(g), f(g), 255]).collect()
    };
    let palette: [[u8; 3]; 6] = [
        [220, 40, 40],
        [30, 120, 220],
        [30, 160, 60],
        [200, 120, 0],
        [150, 50, 180],
        [0, 150, 150],
    ];
    let mut px = match stage {
        "gray" => luma(d.gray(), &|g| g),
        "binary" => luma(d.binary(), &|b| if b == 1 { 0 } else { 255 }),
        "edges" => luma(d.edges(), &|e| if e == 1 { 255 } else { 0 }),
        "boundaries" => vec![255u8; w as usize * h as usize * 4],
        "corners" => rgba
            .iter()
            .enumerate()
            .map(|(i, &v)| if i % 4 == 3 { 255 } else { 128 + v / 2 })
            .collect(),
        other => {
            return Err(format!(
                "--stage must be gray, binary, edges, boundaries or corners, not {other:?}"
            ))
        }
    };
    let mut put = |x: i64, y: i64, c: [u8; 3]| {
        if x >= 0 && y >= 0 && x < w as i64 && y < h as i64 {
            let i = (y as usize * w as usize + x as usize) * 4;
            px[i..i + 3].copy_from_slice(&c);
        }
    };
    if stage == "boundaries" || stage == "corners" {
        for (j, o) in found.objects.iter().enumerate() {
            let c = palette[j % palette.len()];
            for p in &o.boundary {
                put(p[0] as i64, p[1] as i64, c);
            }
            if stage == "corners" {
                for &i in &o.candidates {
                    let p = o.boundary[i as usize];
                    put(p[0] as i64, p[1] as i64, [250, 200, 0]);
                }
                for v in &o.turning_points {
                    let (x, y) = (v.x.floor() as i64, v.y.floor() as i64);
                    for d in -3..=3 {
                        put(x + d, y, [0, 0, 0]);
                        put(x, y + d, [0, 0, 0]);
                    }
                }
            }
        }
    }
    image::save_buffer_with_format(
        path,
        &px,
        w,
        h,
        image::ExtendedColorType::Rgba8,
        image::ImageFormat::Png,
    )
    .map_err(|e| format!("cannot write {path}: {e}"))
}

/// `x,y` as two finite numbers.
fn parse_point(name: &str, v: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = v.split(',').collect();
    let nums: Vec<f64> = parts
        .iter()
        .filter_map(|p| p.trim().parse::<f64>().ok())
        .filter(|n| n.is_finite())
        .collect();
    match nums[..] {
        [x, y] if parts.len() == 2 => Ok([x, y]),
        _ => Err(format!("{name} must be x,y (two numbers), not {v:?}")),
    }
}

fn cmd_scene(args: &[String]) -> Result<String, String> {
    let (opts, rest) = parse_detect_options(args)?;
    let (mut image, mut start, mut goal) = (None, None, None);
    let mut it = rest.into_iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--start" => {
                start = Some(parse_point(
                    "--start",
                    &it.next().ok_or("--start needs x,y")?,
                )?)
            }
            "--goal" => {
                goal = Some(parse_point(
                    "--goal",
                    &it.next().ok_or("--goal needs x,y")?,
                )?)
            }
            s if s.starts_with("--") => return Err(format!("unknown option {s}")),
            _ if image.is_none() => image = Some(a),
            _ => return Err(format!("unexpected argument {a:?}")),
        }
    }
    let image = image.ok_or("scene needs an IMAGE file")?;
    let start = start.ok_or("scene needs --start x,y")?;
    let goal = goal.ok_or("scene needs --goal x,y")?;
    let (rgba, w, h) = load_rgba(&image)?;
    for (name, p) in [("--start", start), ("--goal", goal)] {
        if p[0] < 0.0 || p[1] < 0.0 || p[0] > w as f64 || p[1] > h as f64 {
            return Err(format!(
                "{name} {},{} is outside the {w}×{h} image",
                p[0], p[1]
            ));
        }
    }
    let found = Detector::new()
        .detect(&rgba, w, h, &opts)
        .map_err(|e| e.to_string())?;
    Ok(scene_json(&found, start, goal))
}

/// The planner's scene JSON (version 1), fields in the documented order.
fn scene_json(found: &Detection, start: [f64; 2], goal: [f64; 2]) -> String {
    let num = |v: f64| {
        serde_json::to_string(&((v * 100.0).round() / 100.0)).unwrap_or_else(|_| "0".into())
    };
    let pair = |p: [f64; 2]| format!("[{},{}]", num(p[0]), num(p[1]));
    let obstacles: Vec<String> = found
        .polygons()
        .iter()
        .map(|poly| {
            format!(
                "[{}]",
                poly.iter()
                    .map(|p| pair([p.x, p.y]))
                    .collect::<Vec<_>>()
                    .join(",")
            )
        })
        .collect();
    format!(
        r#"{{"version":1,"width":{},"height":{},"start":{},"goal":{},"obstacles":[{}]}}"#,
        found.width,
        found.height,
        pair(start),
        pair(goal),
        obstacles.join(",")
    )
}

// ---- planner: plan ------------------------------------------------------------------

/// `turnpath plan SCENE.json|- [--visibility exact|paper] [--search dijkstra|modified]
/// [--bench N] [--svg OUT.svg]`: the plan as JSON (`Plan::to_json`); `--bench N` plans N
/// times after parsing and adds the median stage timings; `--svg` draws the plan.
fn cmd_plan(args: &[String]) -> Result<String, String> {
    use turnpath::plan::{plan_with, GraphMode, PlanOptions, PlanTimings};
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
    // The SVG draws the whole graph; the JSON needs only the query's.
    let graph = if svg.is_some() {
        GraphMode::Full
    } else {
        GraphMode::Query
    };
    let p = plan_with(
        &scene,
        &PlanOptions {
            graph,
            ..Default::default()
        },
    );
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
                .map(|_| {
                    let options = PlanOptions {
                        graph,
                        clock: Some(&clock),
                        ..Default::default()
                    };
                    plan_with(&scene, &options).timings
                })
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
