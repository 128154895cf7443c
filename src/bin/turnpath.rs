//! `turnpath`: the command-line interface over the same core the browser uses.
//!
//! ```text
//! turnpath detect IMAGE|- [options]                        turning points as JSON
//! turnpath scene IMAGE|YAML|SVG|- [--start x,y --goal x,y]   a scene JSON
//! turnpath plan SCENE|SVG|- [options]                      the shortest path as JSON
//! turnpath completions bash|zsh|fish                       a shell completion script
//! ```
//! Exit status: 0 an answer (a plan with no path included), 1 a failure while running
//! (writing the output), 2 bad usage or bad input. Every error is one line on stderr.

use std::io::{Read, Write};
use std::process::ExitCode;

use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum};
use turnpath::detect::{DetectOptions, DetectTimings, Detector};
use turnpath::plan::{plan_with, GraphMode, PlanOptions, PlanTimings};
use turnpath::scene::{Scene, SearchMethod, VisibilityMethod};

#[path = "turnpath/draw.rs"]
mod draw;
#[path = "turnpath/input.rs"]
mod input;
#[path = "turnpath/picture.rs"]
mod picture;

use draw::Stage;

const EXIT_STATUS: &str = "\
Exit status: 0 an answer (\"no path\" is an answer: reachable is false), 1 a failure while
running (the output cannot be written, or the map is too large to plan exactly), 2 bad usage
or bad input (the one-line message on stderr names what is wrong). Wherever a file goes, -
means standard input or output.";

/// Largest `--bench` count: enough for a stable median, small enough to finish.
const MAX_BENCH: u64 = 100_000;

#[derive(Parser)]
#[command(
    name = "turnpath",
    version,
    about = "Obstacles from a picture, a safety band, the visibility graph and the exact shortest path (Wu et al. 2017)",
    after_help = EXIT_STATUS,
    arg_required_else_help = true
)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Turning points of the obstacles in a picture (PNG, JPEG, BMP, GIF, WebP), as JSON.
    #[command(after_help = concat!("\
Examples:
  turnpath detect workspace.png
  turnpath detect workspace.png --k=6 --threshold 120 --obstacles light
  turnpath detect - < workspace.jpg
  turnpath detect workspace.png --stage edges --out edges.png
  turnpath detect workspace.png --bench 50        # adds median stage timings (ms)

Pixel-area frame: pixel i covers [i, i+1], y down. A transparent pixel counts as white.
", "\n", "\
Exit status: 0 an answer, 1 a failure while running, 2 bad usage or bad input."))]
    Detect(DetectCmd),
    /// A scene (the planner's input) from a picture or an SVG drawing, as JSON.
    #[command(after_help = "\
Examples:
  turnpath scene workspace.png --start 10,10 --goal 300,220 > scene.json
  turnpath scene floorplan.png > scene.json    # a map: rooms kept, ends on free floor
  turnpath scene map.png --kind photo          # override the map/photo rule
  turnpath scene map.yaml                      # ROS map_server YAML naming a PGM, PNG, JPEG…
  turnpath scene drawing.svg > scene.json      # start/goal from the elements with id start/goal
  turnpath scene - --start 0,0 --goal 60,40 < workspace.png

A picture is read as a map or a photo by a rule (the README says which; `turnpath detect`
prints its reason); a map keeps its rooms as holes and blocks every pixel that is not
clearly free (map_server's rule: grey >= 206 is free).

An SVG's polygons, closed polylines, rects and straight-segment paths become obstacles, with
their transforms applied; curves are refused, naming the element. --start/--goal override
the drawing's. Maps (map_server YAML + PGM, a PGM alone, Moving AI .map) open by extension,
or by content from - or a file without one (P5/P2, type octile, a YAML's image: line).

Exit status: 0 an answer, 1 a failure while running, 2 bad usage or bad input.")]
    Scene(SceneCmd),
    /// The shortest path through a scene (JSON or SVG), as JSON.
    #[command(after_help = "\
Examples:
  turnpath plan tests/data/figure9.json
  turnpath plan scene.json --visibility paper --search modified
  turnpath plan - < scene.json
  turnpath plan scene.json --svg plan.svg      # also draw the plan
  turnpath plan scene.json --svg - > plan.svg  # the drawing instead of the JSON
  turnpath plan drawing.svg

\"No path\" is an answer: {\"reachable\":false,\"reason\":\"…\"} with exit status 0. A map too
large to plan exactly (its visibility tests past --max-work) is not: its one-line message goes
to stderr, no JSON to stdout, exit status 1.

Exit status: 0 an answer, 1 a failure while running, 2 bad usage or bad input.")]
    Plan(PlanCmd),
    /// A shell completion script (bash, zsh, fish, elvish, powershell) on standard output.
    #[command(after_help = "\
Examples:
  turnpath completions bash > ~/.local/share/bash-completion/completions/turnpath
  turnpath completions zsh > ~/.zfunc/_turnpath
  turnpath completions fish > ~/.config/fish/completions/turnpath.fish")]
    Completions {
        /// The shell to complete in.
        shell: clap_complete::Shell,
    },
}

/// Dark or light obstacles on the other background.
#[derive(Clone, Copy, ValueEnum)]
enum Obstacles {
    Dark,
    Light,
}

/// Detection settings shared by `detect` and `scene` (ranges are checked by the engine's
/// one definition, `DetectOptions::from_json`).
#[derive(Args)]
struct DetectSettings {
    /// k-cosine step (1–64; the paper's 4).
    #[arg(long, value_name = "N")]
    k: Option<u64>,
    /// C of the turning-point threshold Tc = cos(2·atan C) (above 0, at most 100; default 6).
    #[arg(long, value_name = "X")]
    c: Option<f64>,
    /// Non-maximum-suppression radius along the boundary (0–1000; default 6).
    #[arg(long, value_name = "N")]
    radius: Option<u64>,
    /// Noise threshold Tb: objects with fewer edge points are dropped (default scales with the image).
    #[arg(long, value_name = "N")]
    tb: Option<u64>,
    /// Binarisation threshold: otsu (default) or a grey level 0–255.
    #[arg(long, value_name = "otsu|N")]
    threshold: Option<String>,
    /// Which side is obstacle.
    #[arg(long, value_enum, value_name = "dark|light")]
    obstacles: Option<Obstacles>,
    /// The paper's pixel corners (pixel centres) instead of sub-pixel vertices.
    #[arg(long)]
    raw: bool,
    /// Read the picture as a map (exact pixel outlines, map_server's free rule) or a photo
    /// (the paper's pipeline); default: the rule decides (see the README).
    #[arg(long, value_enum, value_name = "map|photo")]
    kind: Option<Kind>,
}

/// How a picture is read.
#[derive(Clone, Copy, ValueEnum)]
enum Kind {
    /// A map: exact pixel outlines, free only where clearly free.
    Map,
    /// A photo: the paper's pipeline.
    Photo,
}

#[derive(Args)]
struct DetectCmd {
    /// The picture, or - for standard input.
    image: String,
    #[command(flatten)]
    settings: DetectSettings,
    /// Detect N more times and add the median stage timings (1–100000).
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = clap::value_parser!(u64).range(1..=MAX_BENCH))]
    bench: Option<u64>,
    /// Draw one stage's picture (with --out).
    #[arg(long, value_enum, requires = "out")]
    stage: Option<Stage>,
    /// Where the stage's PNG goes; - writes it to standard output instead of the JSON.
    #[arg(long, value_name = "FILE", requires = "stage")]
    out: Option<String>,
}

#[derive(Args)]
struct SceneCmd {
    /// The picture, SVG drawing, ROS map (YAML or PGM), Moving AI map or scene JSON, or -
    /// for standard input; read by its extension, else by its first bytes.
    input: String,
    /// Start point x,y (pixels; default: a map's far-apart free ends, a photo's top-left corner).
    #[arg(long, value_name = "x,y", allow_hyphen_values = true, value_parser = parse_point)]
    start: Option<[f64; 2]>,
    /// Goal point x,y (pixels; default: as for --start, a photo's bottom-right corner).
    #[arg(long, value_name = "x,y", allow_hyphen_values = true, value_parser = parse_point)]
    goal: Option<[f64; 2]>,
    #[command(flatten)]
    settings: DetectSettings,
    /// For maps: corner simplification tolerance in px (it only grows the blocked region).
    #[arg(long, value_name = "PX")]
    simplify: Option<f64>,
    /// For maps: unknown (grey) cells are free (default: blocked).
    #[arg(long)]
    unknown_free: bool,
    /// For Moving AI `.map` grids: pixels per cell.
    #[arg(long, value_name = "N", default_value_t = turnpath::scene::movingai::CELL_PX_DEFAULT)]
    cell: usize,
}

#[derive(Clone, Copy, ValueEnum)]
enum Visibility {
    /// The exact segment test (default).
    Exact,
    /// The paper's sampled detection points.
    Paper,
}

#[derive(Clone, Copy, ValueEnum)]
enum Search {
    /// Dijkstra with a binary heap (default).
    Dijkstra,
    /// The paper's modified Dijkstra, repeated until stable.
    Modified,
}

#[derive(Args)]
struct PlanCmd {
    /// The scene (JSON, or an SVG drawing), or - for standard input.
    scene: String,
    /// Override the scene's forbidden-path test.
    #[arg(long, value_enum)]
    visibility: Option<Visibility>,
    /// Override the scene's search.
    #[arg(long, value_enum)]
    search: Option<Search>,
    /// Plan N more times and add the median stage timings (1–100000).
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = clap::value_parser!(u64).range(1..=MAX_BENCH))]
    bench: Option<u64>,
    /// Also draw the plan as SVG; - writes it to standard output instead of the JSON.
    #[arg(long, value_name = "FILE")]
    svg: Option<String>,
    /// The most work the visibility tests may spend, in work units (one per grid cell
    /// visited, polygon vertex or edge looked at, node scanned: a few ns each), before
    /// the plan stops with "too large" (the query graph and --svg's full build alike).
    #[arg(long, value_name = "W", allow_negative_numbers = true,
          default_value_t = turnpath::stages::visibility::MAX_WORK)]
    max_work: f64,
    /// Write the path as waypoints in metres with headings (a map scene with a frame or a
    /// scale): a YAML list of poses when FILE ends in .yaml or .yml, else CSV (x,y,yaw);
    /// - writes the CSV to standard output instead of the JSON.
    #[arg(long, value_name = "FILE")]
    waypoints: Option<String>,
}

/// Why a command did not answer; the variant decides the exit status.
enum Failure {
    /// Bad usage or bad input (exit 2).
    Input(String),
    /// A failure while running, e.g. writing the output (exit 1).
    Run(String),
}

fn input(message: impl Into<String>) -> Failure {
    Failure::Input(message.into())
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return clap_failure(e),
    };
    let result = match cli.command {
        Cmd::Detect(c) => cmd_detect(c),
        Cmd::Scene(c) => cmd_scene(c),
        Cmd::Plan(c) => cmd_plan(c),
        Cmd::Completions { shell } => {
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut Cli::command(), "turnpath", &mut script);
            Ok(Output::Bytes(script))
        }
    };
    match result.and_then(|out| out.write()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(m)) => {
            eprintln!("turnpath: {m}");
            ExitCode::from(2)
        }
        Err(Failure::Run(m)) => {
            eprintln!("turnpath: {m}");
            ExitCode::from(1)
        }
    }
}

/// Help and version go to stdout with status 0; a usage error becomes one line, status 2.
fn clap_failure(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            // Help asked for by name is an answer; bare `turnpath` is a usage error.
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            }
        }
        _ => {
            // clap's first paragraph, on one line: "error: …" up to the blank line.
            let text = e.render().to_string();
            let para: Vec<&str> = text
                .lines()
                .take_while(|l| !l.trim().is_empty())
                .map(str::trim)
                .collect();
            let line = para.join(" ");
            let line = line.strip_prefix("error: ").unwrap_or(&line);
            let sub = std::env::args()
                .nth(1)
                .filter(|a| Cli::command().find_subcommand(a).is_some());
            let help = match sub {
                Some(s) => format!("turnpath {s} --help"),
                None => "turnpath --help".into(),
            };
            eprintln!("turnpath: {line} (see {help})");
            ExitCode::from(2)
        }
    }
}

/// What a command prints on standard output.
enum Output {
    /// A line of text (JSON), newline added.
    Line(String),
    Bytes(Vec<u8>),
}

impl Output {
    fn write(self) -> Result<(), Failure> {
        let mut out = std::io::stdout().lock();
        let r = match self {
            Output::Line(s) => writeln!(out, "{s}"),
            Output::Bytes(b) => out.write_all(&b),
        };
        r.and_then(|_| out.flush())
            .map_err(|e| Failure::Run(format!("cannot write standard output: {e}")))
    }
}

/// The bytes of a file, or of standard input for `-`.
fn read_bytes(path: &str) -> Result<Vec<u8>, Failure> {
    if path == "-" {
        let mut b = Vec::new();
        std::io::stdin()
            .read_to_end(&mut b)
            .map_err(|e| input(format!("cannot read standard input: {e}")))?;
        Ok(b)
    } else {
        std::fs::read(path).map_err(|e| input(format!("cannot read {path}: {e}")))
    }
}

/// Write `bytes` to a file; `-` is handled by the caller (it replaces the JSON).
fn write_file(path: &str, bytes: &[u8]) -> Result<(), Failure> {
    std::fs::write(path, bytes).map_err(|e| Failure::Run(format!("cannot write {path}: {e}")))
}

fn text_of<'a>(bytes: &'a [u8], name: &str) -> Result<&'a str, Failure> {
    std::str::from_utf8(bytes).map_err(|_| input(format!("{name} is not UTF-8 text")))
}

fn display_name(path: &str) -> &str {
    if path == "-" {
        "standard input"
    } else {
        path
    }
}

// ---- vision: detect and scene ---------------------------------------------------------

impl DetectSettings {
    /// The options through the engine's own reader, so the ranges are defined once.
    fn options(&self) -> Result<DetectOptions, Failure> {
        let mut o = serde_json::Map::new();
        let mut put = |k: &str, v: serde_json::Value| {
            o.insert(k.to_string(), v);
        };
        if let Some(k) = self.k {
            put("k", k.into());
        }
        if let Some(c) = self.c {
            if !c.is_finite() {
                return Err(input("option c: must be a number above 0 and at most 100"));
            }
            put("c", c.into());
        }
        if let Some(r) = self.radius {
            put("radius", r.into());
        }
        if let Some(tb) = self.tb {
            put("tb", tb.into());
        }
        if let Some(t) = &self.threshold {
            let v = if t == "otsu" {
                t.as_str().into()
            } else {
                let n: u64 = t.parse().map_err(|_| {
                    input(format!(
                        "option threshold: must be otsu or a grey level from 0 to 255, not {t:?}"
                    ))
                })?;
                n.into()
            };
            put("threshold", v);
        }
        if let Some(p) = self.obstacles {
            let name = match p {
                Obstacles::Dark => "dark",
                Obstacles::Light => "light",
            };
            put("obstacles", name.into());
        }
        if self.raw {
            put("raw", true.into());
        }
        if let Some(k) = self.kind {
            let name = match k {
                Kind::Map => "map",
                Kind::Photo => "photo",
            };
            put("kind", name.into());
        }
        DetectOptions::from_json(&serde_json::Value::Object(o).to_string())
            .map_err(|e| input(e.to_string()))
    }
}

fn cmd_detect(c: DetectCmd) -> Result<Output, Failure> {
    let opts = c.settings.options()?;
    let bytes = read_bytes(&c.image)?;
    let (rgba, w, h) = picture::decode_rgba(&bytes).map_err(input)?;
    let mut detector = Detector::new();
    let origin = std::time::Instant::now();
    let clock = move || origin.elapsed().as_secs_f64() * 1000.0;
    let found = detector
        .detect_with_clock(&rgba, w, h, &opts, &clock)
        .map_err(|e| input(e.to_string()))?;
    if let (Some(stage), Some(out)) = (c.stage, &c.out) {
        let png = draw::stage_png(&detector, &found, &rgba, stage).map_err(Failure::Run)?;
        if out == "-" {
            return Ok(Output::Bytes(png));
        }
        write_file(out, &png)?;
    }
    let Some(n) = c.bench else {
        return Ok(Output::Line(found.to_json()));
    };
    let mut runs = Vec::with_capacity(n as usize);
    for _ in 0..n {
        let r = detector
            .detect_with_clock(&rgba, w, h, &opts, &clock)
            .map_err(|e| input(e.to_string()))?;
        runs.push(r.timings);
    }
    let median = |f: &dyn Fn(&DetectTimings) -> f64| median(runs.iter().map(f).collect());
    let t = DetectTimings {
        gray: median(&|t| t.gray),
        threshold: median(&|t| t.threshold),
        edges: median(&|t| t.edges),
        boundaries: median(&|t| t.boundaries),
        corners: median(&|t| t.corners),
        total: median(&|t| t.total),
    };
    Ok(Output::Line(found.to_json_with_timings(&t)))
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// `x,y` as two finite numbers.
fn parse_point(v: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = v.split(',').collect();
    let nums: Vec<f64> = parts
        .iter()
        .filter_map(|p| p.trim().parse::<f64>().ok())
        .filter(|n| n.is_finite())
        .collect();
    match nums[..] {
        [x, y] if parts.len() == 2 => Ok([x, y]),
        _ => Err("must be x,y (two numbers)".into()),
    }
}

/// A ROS map (a YAML naming its PGM, or a PGM alone) or a Moving AI grid (`bytes`, of
/// `kind`) as scene JSON, or `None` when it is neither.
fn map_scene(
    c: &SceneCmd,
    opts: &turnpath::detect::DetectOptions,
    bytes: &[u8],
    kind: input::Kind,
) -> Result<Option<String>, Failure> {
    use input::Kind;
    use turnpath::scene::{movingai, ros};
    let bad = |e: turnpath::Error| input(e.to_string());
    let name = display_name(&c.input);
    let map = if kind == Kind::Yaml {
        let yaml = ros::parse_yaml(text_of(bytes, name)?).map_err(bad)?;
        let dir = std::path::Path::new(&c.input)
            .parent()
            .unwrap_or(std::path::Path::new(""));
        let image = dir.join(&yaml.image);
        let image = read_bytes(&image.to_string_lossy())?;
        if image.starts_with(b"P5") || image.starts_with(b"P2") {
            ros::ros_map(&ros::parse_pgm(&image).map_err(bad)?, Some(&yaml)).map_err(bad)?
        } else {
            // Any other picture (PNG, JPEG, BMP…): its grey values read as the PGM's are.
            let (rgba, w, h) = picture::decode_rgba(&image).map_err(input)?;
            turnpath::scene::picture::picture_map(&rgba, w, h, Some(&yaml), opts.polarity)
                .map_err(bad)?
        }
    } else if kind == Kind::Pgm {
        ros::ros_map(&ros::parse_pgm(bytes).map_err(bad)?, None).map_err(bad)?
    } else if kind == Kind::MovingAi {
        let text = text_of(bytes, name)?;
        movingai::parse_movingai(text, c.cell.max(1)).map_err(bad)?
    } else {
        return Ok(None);
    };
    let tolerance = c.simplify.unwrap_or(opts.simplify);
    let mut scene = map.scene(c.unknown_free || opts.unknown_free, tolerance);
    set_ends(&mut scene, c);
    scene.validate().map_err(bad)?;
    Ok(Some(scene.to_json()))
}

/// `--start` and `--goal`, when given, replace the scene's own ends.
fn set_ends(scene: &mut Scene, c: &SceneCmd) {
    if let Some([x, y]) = c.start {
        scene.start = turnpath::geom::pt(x, y);
    }
    if let Some([x, y]) = c.goal {
        scene.goal = turnpath::geom::pt(x, y);
    }
}

fn cmd_scene(c: SceneCmd) -> Result<Output, Failure> {
    let opts = c.settings.options()?;
    let bytes = read_bytes(&c.input)?;
    let kind = input::kind_of(&c.input, &bytes);
    if let Some(json) = map_scene(&c, &opts, &bytes, kind)? {
        return Ok(Output::Line(json));
    }
    if matches!(kind, input::Kind::Svg | input::Kind::Json) {
        let text = text_of(&bytes, display_name(&c.input))?;
        let mut scene = if kind == input::Kind::Svg {
            turnpath::scene::svg::import_svg(text)
        } else {
            Scene::from_json(text)
        }
        .map_err(|e| input(e.to_string()))?;
        set_ends(&mut scene, &c);
        return Ok(Output::Line(scene.to_json()));
    }
    let (rgba, w, h) = picture::decode_rgba(&bytes).map_err(input)?;
    for (name, p) in [("--start", c.start), ("--goal", c.goal)] {
        let Some(p) = p else { continue };
        if p[0] < 0.0 || p[1] < 0.0 || p[0] > w as f64 || p[1] > h as f64 {
            return Err(input(format!(
                "{name} {},{} is outside the {w}×{h} image",
                p[0], p[1]
            )));
        }
    }
    let mut opts = opts;
    if let Some(t) = c.simplify {
        opts.simplify = t;
    }
    opts.unknown_free |= c.unknown_free;
    // One path from a picture to a scene, the app's too: a map (rooms as holes, ends on
    // free floor) or a photo (the paper's pipeline), as the rule or --kind says.
    let read = turnpath::scene::picture::read_picture(&rgba, w, h, &opts, None)
        .map_err(|e| input(e.to_string()))?;
    let mut scene = read.scene;
    set_ends(&mut scene, &c);
    Ok(Output::Line(scene.to_json()))
}

// ---- planner: plan ------------------------------------------------------------------

/// The plan as JSON (`Plan::to_json`); `--bench N` plans N more times and adds the median
/// stage timings; `--svg` draws the plan.
fn cmd_plan(c: PlanCmd) -> Result<Output, Failure> {
    let name = display_name(&c.scene).to_string();
    let bytes = read_bytes(&c.scene)?;
    let kind = input::kind_of(&c.scene, &bytes);
    if !matches!(
        kind,
        input::Kind::Svg | input::Kind::Json | input::Kind::Unknown
    ) {
        return Err(input(format!(
            "{name} is {}, not a scene: make one first (turnpath scene {} … | turnpath plan -)",
            kind.name(),
            c.scene
        )));
    }
    let text = text_of(&bytes, &name)?;
    let mut scene = if kind == input::Kind::Svg {
        turnpath::scene::svg::import_svg(text)
    } else {
        Scene::from_json(text)
    }
    .map_err(|e| input(e.to_string()))?;
    if let Some(v) = c.visibility {
        scene.visibility = match v {
            Visibility::Exact => VisibilityMethod::Exact,
            Visibility::Paper => VisibilityMethod::Paper,
        };
    }
    if let Some(s) = c.search {
        scene.search = match s {
            Search::Dijkstra => SearchMethod::Dijkstra,
            Search::Modified => SearchMethod::Modified,
        };
    }
    // The SVG draws the whole graph; the JSON needs only the query's (a map's: the mesh).
    let graph = if c.svg.is_some() {
        GraphMode::Full
    } else {
        GraphMode::Auto
    };
    if c.svg.as_deref() == Some("-") && c.waypoints.as_deref() == Some("-") {
        return Err(input(
            "--svg - and --waypoints - both write standard output: give one of them a file",
        ));
    }
    if !(c.max_work >= 0.0 && c.max_work.is_finite()) {
        return Err(input("--max-work: must be a number ≥ 0"));
    }
    let options = PlanOptions {
        graph,
        max_work: Some(c.max_work),
        ..Default::default()
    };
    let p = plan_with(&scene, &options);
    if p.truncated {
        // Not an answer: the planner stopped before it knew whether a path exists.
        return Err(Failure::Run(format!(
            "{}, or raise --max-work (now {})",
            p.reason.unwrap_or_default(),
            c.max_work
        )));
    }
    let mut to_stdout = None;
    if let Some(path) = &c.waypoints {
        use turnpath::scene::occupancy::{scene_frame, waypoints, waypoints_csv, waypoints_yaml};
        let frame = scene_frame(&scene).ok_or_else(|| {
            input("--waypoints needs a scene in metres (a map's frame or scale_m_per_px)")
        })?;
        let poses = waypoints(&p.path, &frame);
        let lower = path.to_ascii_lowercase();
        let text = if lower.ends_with(".yaml") || lower.ends_with(".yml") {
            waypoints_yaml(&poses)
        } else {
            waypoints_csv(&poses)
        };
        if path == "-" {
            to_stdout = Some(text.into_bytes());
        } else {
            write_file(path, text.as_bytes())?;
        }
    }
    if let Some(path) = &c.svg {
        let svg = draw::plan_svg(&scene, &p);
        if path == "-" {
            to_stdout = Some(svg.into_bytes());
        } else {
            write_file(path, svg.as_bytes())?;
        }
    }
    // A drawing or the waypoints asked for on standard output replace the JSON.
    if let Some(bytes) = to_stdout {
        return Ok(Output::Bytes(bytes));
    }
    let Some(n) = c.bench else {
        return Ok(Output::Line(turnpath::why::plan_json(&scene, &p, None)));
    };
    let origin = std::time::Instant::now();
    let clock = move || origin.elapsed().as_secs_f64() * 1000.0;
    let runs: Vec<PlanTimings> = (0..n)
        .map(|_| {
            let options = PlanOptions {
                clock: Some(&clock),
                ..options
            };
            plan_with(&scene, &options).timings
        })
        .collect();
    let median = |f: &dyn Fn(&PlanTimings) -> f64| median(runs.iter().map(f).collect());
    let t = PlanTimings {
        obstacles: median(&|t| t.obstacles),
        visibility: median(&|t| t.visibility),
        search: median(&|t| t.search),
        total: median(&|t| t.total),
    };
    Ok(Output::Line(turnpath::why::plan_json(&scene, &p, Some(&t))))
}
