//! The command line as its users expect it (issue 15, item 1; issue 16's --bench cap and
//! incomplete images): help per subcommand, --version, `--k=4`, `--`, `-` for standard
//! input and output, completions, exit status 0 / 1 / 2 and one-line errors.
#![cfg(not(target_arch = "wasm32"))]

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

use turnpath::geom::pt;
use turnpath::raster::{render_polygons, DARK, WHITE};

const FIGURE9: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/figure9.json");
const FIGURE9_LENGTH: f64 = 37.43459725897824;

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("turnpath-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Run the CLI with `stdin` bytes; (status, stdout, stderr).
fn run_in(args: &[&str], stdin: &[u8]) -> (i32, Vec<u8>, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_turnpath"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    let bytes = stdin.to_vec();
    let writer = std::thread::spawn(move || {
        let _ = input.write_all(&bytes);
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    (
        out.status.code().unwrap_or(-1),
        out.stdout,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn run(args: &[&str]) -> (i32, String, String) {
    let (c, o, e) = run_in(args, b"");
    (c, String::from_utf8_lossy(&o).into_owned(), e)
}

fn one_line_error(err: &str) -> bool {
    err.starts_with("turnpath: ") && err.trim_end().lines().count() == 1
}

/// A dark square on white, as RGBA.
fn square_rgba() -> Vec<u8> {
    let sq = vec![pt(10.0, 8.0), pt(10.0, 30.0), pt(40.0, 30.0), pt(40.0, 8.0)];
    render_polygons(&[sq], 64, 48, DARK, WHITE, true)
}

fn png_bytes(rgba: &[u8], w: u32, h: u32) -> Vec<u8> {
    let mut out = Vec::new();
    image::ImageEncoder::write_image(
        image::codecs::png::PngEncoder::new(&mut out),
        rgba,
        w,
        h,
        image::ExtendedColorType::Rgba8,
    )
    .unwrap();
    out
}

fn jpeg_bytes(rgba: &[u8], w: u32, h: u32) -> Vec<u8> {
    let rgb: Vec<u8> = rgba
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    let mut out = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut out, 90)
        .encode(&rgb, w, h, image::ExtendedColorType::Rgb8)
        .unwrap();
    out
}

fn write(name: &str, bytes: &[u8]) -> String {
    let p = dir().join(name);
    std::fs::write(&p, bytes).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn help_for_every_subcommand_with_examples_and_exit_status() {
    for sub in ["detect", "scene", "plan", "completions"] {
        let (code, out, err) = run(&[sub, "--help"]);
        assert_eq!(code, 0, "{sub}: {err}");
        assert!(out.contains("Usage: turnpath "), "{sub}: {out}");
        assert!(out.contains("Examples:"), "{sub}: {out}");
    }
    let (code, out, _) = run(&["--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("Exit status: 0 an answer"), "{out}");
    let (code, out, _) = run(&["help", "plan"]);
    assert_eq!(code, 0);
    assert!(out.contains("--visibility"));
    // Bare `turnpath` is a usage error: the help on stderr, status 2.
    let (code, out, err) = run(&[]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(err.contains("Usage:"));
}

#[test]
fn version_is_the_crates() {
    let (code, out, _) = run(&["--version"]);
    assert_eq!(code, 0);
    assert_eq!(
        out.trim(),
        format!("turnpath {}", env!("CARGO_PKG_VERSION"))
    );
    let (code, short, _) = run(&["-V"]);
    assert_eq!((code, short), (0, out));
}

#[test]
fn equals_form_and_double_dash() {
    // A photo-like picture (anti-aliased edges: more than three grey levels), so the
    // threshold applies; a two-level picture is a map, which needs none.
    let sq = vec![pt(10.3, 8.6), pt(10.7, 30.2), pt(40.4, 29.7), pt(39.8, 8.2)];
    let rgba = render_polygons(&[sq], 64, 48, DARK, WHITE, true);
    let png = write("eq.png", &png_bytes(&rgba, 64, 48));
    let (c1, a, _) = run(&["detect", &png, "--k", "6", "--threshold", "100"]);
    let (c2, b, _) = run(&["detect", "--k=6", "--threshold=100", "--", &png]);
    assert_eq!((c1, c2), (0, 0));
    assert_eq!(a, b);
    let (_, default, _) = run(&["detect", &png]);
    assert!(a.contains("\"threshold\":100") && !default.contains("\"threshold\":100"));
}

#[test]
fn dash_reads_standard_input_and_writes_standard_output() {
    let png = png_bytes(&square_rgba(), 64, 48);
    let file = write("stdin.png", &png);
    let (_, from_file, _) = run(&["detect", &file]);
    let (code, from_stdin, err) = run_in(&["detect", "-"], &png);
    assert_eq!(code, 0, "{err}");
    assert_eq!(String::from_utf8(from_stdin).unwrap(), from_file);
    assert!(
        from_file.contains("[10.0,8.0],[10.0,30.0],[40.0,30.0],[40.0,8.0]"),
        "{from_file}"
    );

    let (code, scene, _) = run_in(&["scene", "-", "--start", "1,1", "--goal", "60,40"], &png);
    assert_eq!(code, 0);
    let (code, planned, _) = run_in(&["plan", "-"], &scene);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_slice(&planned).unwrap();
    assert_eq!(v["reachable"], true);

    // --out - and --svg -: the picture replaces the JSON on standard output.
    let (code, stage, _) = run_in(&["detect", "-", "--stage", "binary", "--out", "-"], &png);
    assert_eq!(code, 0);
    let img = image::load_from_memory(&stage).unwrap().to_luma8();
    assert_eq!((img.width(), img.height()), (64, 48));
    assert_eq!(img.get_pixel(20, 20).0[0], 0);
    let (code, svg, _) = run(&["plan", FIGURE9, "--svg", "-"]);
    assert_eq!(code, 0);
    assert!(
        svg.starts_with("<svg ") && svg.contains("<polyline"),
        "{svg}"
    );
    let (code, out, _) = run_in(
        &["plan", "-", "--svg", "-"],
        std::fs::read(FIGURE9).unwrap().as_slice(),
    );
    assert_eq!(code, 0);
    assert!(String::from_utf8(out).unwrap().starts_with("<svg "));
}

#[test]
fn completions_for_three_shells() {
    for (shell, mark) in [
        ("bash", "complete -F"),
        ("zsh", "#compdef turnpath"),
        ("fish", "complete -c turnpath"),
    ] {
        let (code, out, err) = run(&["completions", shell]);
        assert_eq!(code, 0, "{shell}: {err}");
        assert!(
            out.contains(mark),
            "{shell}: {}",
            &out[..out.len().min(200)]
        );
        assert!(
            out.contains("visibility"),
            "{shell} completes plan's options"
        );
    }
    let (code, _, err) = run(&["completions", "tcsh"]);
    assert_eq!(code, 2);
    assert!(one_line_error(&err), "{err}");
}

#[test]
fn exit_status_zero_for_an_answer_even_without_a_path() {
    let (code, out, _) = run(&["plan", FIGURE9]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!((v["length"].as_f64().unwrap() - FIGURE9_LENGTH).abs() < 1e-9);
    // The goal walled in by a ring: no path, which is an answer.
    let walled = r#"{"start":[0,0],"goal":[50,50],"obstacles":[[[40,40],[60,40],[60,45],[40,45]],[[40,55],[60,55],[60,60],[40,60]],[[40,40],[45,40],[45,60],[40,60]],[[55,40],[60,40],[60,60],[55,60]]]}"#;
    let (code, out, err) = run_in(&["plan", "-"], walled.as_bytes());
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["reachable"], false);
}

#[test]
fn exit_status_one_when_the_output_cannot_be_written() {
    if std::path::Path::new("/dev/full").exists() {
        let out = Command::new(env!("CARGO_BIN_EXE_turnpath"))
            .args(["plan", FIGURE9])
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            one_line_error(&err) && err.contains("standard output"),
            "{err}"
        );
    }
    let nowhere = dir().join("no-such-dir").join("plan.svg");
    let (code, out, err) = run(&["plan", FIGURE9, "--svg", nowhere.to_str().unwrap()]);
    assert_eq!((code, out.as_str()), (1, ""));
    assert!(
        one_line_error(&err) && err.contains("cannot write"),
        "{err}"
    );
}

#[test]
fn bad_usage_and_bad_input_are_status_two_and_one_line() {
    let png = write("bad.png", &png_bytes(&square_rgba(), 64, 48));
    let bad_json = write("bad.json", b"{\"start\":[0,0]}");
    for args in [
        vec!["plan"],
        vec!["plan", "--frobnicate", FIGURE9],
        vec!["plan", FIGURE9, "--visibility", "fuzzy"],
        vec!["plan", "/no/such/scene.json"],
        vec!["plan", &bad_json],
        vec!["plan", FIGURE9, FIGURE9],
        vec!["detect", &png, "--k=0"],
        vec!["detect", &png, "--k=x"],
        vec!["detect", &png, "--c=nan"],
        vec!["detect", &png, "--threshold", "256"],
        vec!["detect", &png, "--out", "x.png"],
        vec!["scene", &png, "--kind", "blurry"],
        vec!["scene", &png, "--start", "-5,1", "--goal", "2,2"],
        vec!["scene", &png, "--start", "1,1,1", "--goal", "2,2"],
        vec!["frobnicate"],
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
        assert!(one_line_error(&err), "{args:?}: {err}");
    }
    let (_, _, err) = run(&["plan", &bad_json]);
    assert_eq!(
        err.trim(),
        "turnpath: scene: goal: missing (the goal point [x, y])"
    );
}

#[test]
fn bench_counts_are_capped_without_a_panic() {
    let png = write("bench.png", &png_bytes(&square_rgba(), 64, 48));
    for sub in [vec!["plan", FIGURE9], vec!["detect", &png]] {
        for n in [
            "18446744073709551615",
            "18446744073709551616",
            "100001",
            "0",
            "-1",
        ] {
            let args: Vec<&str> = sub.iter().copied().chain(["--bench", n]).collect();
            let (code, out, err) = run(&args);
            assert_eq!(code, 2, "{args:?}: {err}");
            assert!(out.is_empty());
            assert!(
                one_line_error(&err) && err.contains("--bench"),
                "{args:?}: {err}"
            );
        }
        let args: Vec<&str> = sub.iter().copied().chain(["--bench", "2"]).collect();
        let (code, out, _) = run(&args);
        assert_eq!(code, 0);
        assert!(out.contains("\"timing_ms\""), "{out}");
    }
}

#[test]
fn incomplete_images_are_refused() {
    let rgba = square_rgba();
    let jpeg = jpeg_bytes(&rgba, 64, 48);
    let png = png_bytes(&rgba, 64, 48);
    // The complete files read.
    assert_eq!(run_in(&["detect", "-"], &jpeg).0, 0);
    assert_eq!(run_in(&["detect", "-"], &png).0, 0);
    for (name, bytes) in [
        ("jpeg cut in the scan", &jpeg[..jpeg.len() * 2 / 3]),
        ("jpeg without its end marker", &jpeg[..jpeg.len() - 2]),
        ("png cut in the pixels", &png[..png.len() / 2]),
        ("png header only", &png[..40]),
    ] {
        let (code, out, err) = run_in(&["detect", "-"], bytes);
        assert_eq!(code, 2, "{name}: {err}");
        assert!(out.is_empty(), "{name}");
        assert!(
            one_line_error(&err) && err.contains("not an image turnpath can read"),
            "{name}: {err}"
        );
    }
    let (_, _, err) = run_in(&["detect", "-"], &jpeg[..jpeg.len() * 2 / 3]);
    assert!(err.contains("incomplete"), "{err}");
    // Padding after the end marker is not truncation.
    let mut padded = jpeg.clone();
    padded.extend_from_slice(&[0; 16]);
    assert_eq!(run_in(&["detect", "-"], &padded).0, 0);
}

#[test]
fn a_transparent_background_reads_as_white() {
    // The square opaque dark, everything else fully transparent black: unless composited
    // on white (as the app does) the whole picture would be one dark obstacle.
    let mut rgba = square_rgba();
    for px in rgba.chunks_exact_mut(4) {
        if px[0] > 128 {
            px.copy_from_slice(&[0, 0, 0, 0]);
        }
    }
    let (code, out, err) = run_in(&["detect", "-"], &png_bytes(&rgba, 64, 48));
    assert_eq!(code, 0, "{err}");
    let (_, opaque, _) = run_in(&["detect", "-"], &png_bytes(&square_rgba(), 64, 48));
    let corners = |s: &[u8]| {
        let v: serde_json::Value = serde_json::from_slice(s).unwrap();
        v["objects"].clone()
    };
    assert_eq!(corners(&out), corners(&opaque));
}

/// The README's `console` examples run as written and print what they show (issue 26 item
/// 8): each `$ turnpath ARGS` line (a `# comment` after it is dropped) is run from the
/// repository root and its stdout compared with the lines that follow it, `…` standing for
/// any text. Anything but plain arguments (pipes, redirection) fails here, so an example
/// the test cannot run is never left untested.
#[test]
fn the_readmes_console_examples_print_what_they_show() {
    let root = env!("CARGO_MANIFEST_DIR");
    let readme = std::fs::read_to_string(format!("{root}/README.md")).unwrap();
    let mut examples: Vec<(String, Vec<String>)> = Vec::new();
    let mut in_block = false;
    for line in readme.lines() {
        if line.trim_start().starts_with("```") {
            in_block = line.trim() == "```console";
            continue;
        }
        if !in_block {
            continue;
        }
        if let Some(cmd) = line.strip_prefix("$ ") {
            let cmd = cmd.split("  #").next().unwrap().trim();
            examples.push((cmd.to_string(), Vec::new()));
        } else if let Some(last) = examples.last_mut() {
            last.1.push(line.to_string());
        } else {
            panic!("a console block starts with output, not a `$` line: {line}");
        }
    }
    assert!(examples.len() >= 2, "the README shows console examples");
    for (cmd, expected) in &examples {
        assert!(
            !cmd.contains(['|', '<', '>', '$', '`']),
            "README example `{cmd}`: only plain arguments can be run here"
        );
        let args: Vec<&str> = cmd.split_whitespace().collect();
        assert_eq!(args[0], "turnpath", "README example `{cmd}`");
        let out = Command::new(env!("CARGO_BIN_EXE_turnpath"))
            .args(&args[1..])
            .current_dir(root)
            .output()
            .unwrap();
        let got = String::from_utf8_lossy(&out.stdout);
        let want = expected.join("\n");
        // `…` matches any text: the pieces between must appear in order, the first at the
        // start and the last at the end.
        let pieces: Vec<&str> = want.split('…').collect();
        let got = got.trim_end();
        let mut at = 0;
        for (k, piece) in pieces.iter().enumerate() {
            let found = if k == 0 {
                got.starts_with(piece).then_some(0)
            } else if k == pieces.len() - 1 {
                (got.len() >= at + piece.len() && got.ends_with(piece))
                    .then(|| got.len() - piece.len())
            } else {
                got[at..].find(piece).map(|i| at + i)
            };
            let i = found
                .unwrap_or_else(|| panic!("README example `{cmd}` printed\n{got}\nnot\n{want}"));
            at = i + piece.len();
        }
    }
}

/// The README's scene file examples (its `json` blocks) are scenes the CLI reads and plans
/// as shown: `turnpath plan -` answers each with a path (the console test above covers
/// the `console` blocks; these have no command to run).
#[test]
fn the_readmes_scene_files_read_and_plan() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let mut blocks: Vec<String> = Vec::new();
    let mut open: Option<String> = None;
    for line in readme.lines() {
        match (&mut open, line.trim()) {
            (None, "```json") => open = Some(String::new()),
            (Some(b), "```") => blocks.push(std::mem::take(b)),
            (Some(b), _) => b.push_str(line),
            _ => {}
        }
        if line.trim() == "```" {
            open = None;
        }
    }
    assert!(!blocks.is_empty(), "the README shows a scene file");
    for block in &blocks {
        let (code, out, err) = run_in(&["plan", "-"], block.as_bytes());
        assert_eq!(code, 0, "README scene {block}: {err}");
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(v["reachable"], true, "README scene {block}: {v}");
    }
}

/// Headers that claim impossible sizes and SVGs that end inside a declaration are refused
/// with one line naming the line or field (they panicked: exit 101, or 134 out of memory).
#[test]
fn hostile_headers_are_refused_in_one_line_not_a_panic() {
    let svg_end = r#"<svg viewBox="0 0 10 10"><rect x="1" y="1" width="2" height="2"/>"#;
    for (name, text, needle) in [
        (
            "mai_width_overflow.map",
            "type octile\nheight 1\nwidth 9223372036854775858\nmap\n..\n".to_string(),
            "turnpath: map: width (line 3): 9223372036854775858 cells; the largest",
        ),
        (
            "mai_width_oom.map",
            "type octile\nheight 1\nwidth 4611686018427387929\nmap\n..\n".to_string(),
            "turnpath: map: width (line 3): 4611686018427387929 cells; the largest",
        ),
        (
            "svg_bang_at_end.svg",
            format!("{svg_end}<!"),
            "turnpath: svg: a declaration (<!…) at line 1 is not closed",
        ),
        (
            "svg_doctype_unclosed.svg",
            format!("{svg_end}<!DOCTYPE x ["),
            "turnpath: svg: a declaration (<!…) at line 1 is not closed",
        ),
        (
            "huge.pgm",
            "P5 99999999999999999999 2 255\n".to_string(),
            "turnpath: map: pgm: width 99999999999999999999 is above the largest",
        ),
    ] {
        let file = write(name, text.as_bytes());
        let (code, out, err) = run(&["scene", &file]);
        assert_eq!((code, out.as_str()), (2, ""), "{name}: {err}");
        assert!(one_line_error(&err), "{name}: {err}");
        assert!(err.starts_with(needle), "{name}: {err}");
        assert!(!err.contains("map: map:"), "{err}");
    }
}

/// Maps open by their content from standard input or a file without an extension, and
/// their YAML as map_server reads it: a byte-order mark, a block-style `origin:` list, a
/// `#` inside a file name (issue 28 item 5).
#[test]
fn maps_open_by_content_from_stdin_and_without_an_extension() {
    // A 4×3 room: walls around one free row of two pixels.
    let mut pgm = b"P5 4 3 255\n".to_vec();
    pgm.extend([0, 0, 0, 0, 0, 254, 254, 0, 0, 0, 0, 0]);
    let d = dir().join("maps-by-content");
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(d.join("map#1.pgm"), &pgm).unwrap();
    let file = |name: &str, bytes: &[u8]| {
        let p = d.join(name);
        std::fs::write(&p, bytes).unwrap();
        p.to_string_lossy().into_owned()
    };
    let yaml = "image: map#1.pgm # the room\nresolution: 0.05\norigin: [1.0, 2.0, 0.0]\n\
                negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    let (code, by_name, err) = run(&["scene", &file("room.yaml", yaml.as_bytes())]);
    assert_eq!(code, 0, "{err}");
    assert!(by_name.contains("\"origin\":[1.0,2.0,0.0]"), "{by_name}");
    let block = yaml.replace("[1.0, 2.0, 0.0]", "\n- 1.0\n- 2.0\n- 0.0");
    let bom = format!("\u{feff}{block}");
    for f in [
        file("block.yaml", block.as_bytes()),
        file("bom.yaml", bom.as_bytes()),
        file("yaml-no-extension", bom.as_bytes()),
    ] {
        let (code, out, err) = run(&["scene", &f]);
        assert_eq!((code, &out), (0, &by_name), "{f}: {err}");
    }
    let (code, out, err) = run(&["scene", &file("pgm-no-extension", &pgm)]);
    assert_eq!(code, 0, "{err}");
    let (code, stdin, _) = run_in(&["scene", "-"], &pgm);
    assert_eq!((code, String::from_utf8(stdin).unwrap()), (0, out.clone()));
    assert!(
        out.contains("\"bounded\":true") && !out.contains("origin"),
        "{out}"
    );

    let grid = b"type octile\nheight 2\nwidth 3\nmap\n...\n.@.\n";
    let (code, by_name, _) = run(&["scene", &file("g.map", grid)]);
    assert_eq!(code, 0);
    let (code, stdin, err) = run_in(&["scene", "-"], grid);
    assert_eq!(
        (code, String::from_utf8(stdin).unwrap()),
        (0, by_name.clone()),
        "{err}"
    );
    let (code, _, err) = run(&["plan", &file("grid", grid)]);
    assert_eq!(code, 2);
    assert!(
        one_line_error(&err) && err.contains("is a Moving AI map, not a scene"),
        "{err}"
    );

    // A comment right after maxval (repro pgm_comment_after_maxval.pgm): all free.
    let (code, out, err) = run_in(
        &["scene", "-"],
        b"P5 2 2 255#made by hand\n\xfe\xfe\xfe\xfe",
    );
    assert_eq!(code, 0, "{err}");
    assert!(String::from_utf8(out).unwrap().contains("\"obstacles\":[]"));
    let (code, _, err) = run_in(&["scene", "-"], b"P52 2 255\n\xfe\xfe\xfe\xfe");
    assert_eq!(code, 2);
    assert!(one_line_error(&err), "{err}");
    // A scene JSON passes through `scene` with new ends.
    let (code, out, err) = run(&["scene", FIGURE9, "--start", "1,1"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\"start\":[1,1]"), "{out}");
}

/// `-` is standard output for every output flag, `--waypoints -` included (it wrote a file
/// named `-`); two flags cannot both have it (issue 28 item 6).
#[test]
fn every_output_flag_takes_dash_for_standard_output() {
    let scene = r#"{"start":[0,0],"goal":[20,0],"scale_m_per_px":0.5,
                    "obstacles":[[[5,-5],[15,-5],[10,5]]]}"#;
    let (code, out, err) = run_in(&["plan", "-", "--waypoints", "-"], scene.as_bytes());
    assert_eq!(code, 0, "{err}");
    let csv = String::from_utf8(out).unwrap();
    assert!(csv.starts_with("x,y,yaw\n0.0000,"), "{csv}");
    assert_eq!(csv.lines().count(), 4, "{csv}");
    assert!(
        !std::path::Path::new("-").exists(),
        "a file named - was written"
    );
    let svg = dir().join("waypoints-and.svg");
    let svg = svg.to_str().unwrap();
    let (code, out, _) = run_in(
        &["plan", "-", "--waypoints", "-", "--svg", svg],
        scene.as_bytes(),
    );
    assert_eq!(code, 0);
    assert!(String::from_utf8(out).unwrap().starts_with("x,y,yaw"));
    assert!(std::fs::read_to_string(svg).unwrap().starts_with("<svg "));
    let (code, out, err) = run_in(
        &["plan", "-", "--waypoints", "-", "--svg", "-"],
        scene.as_bytes(),
    );
    assert_eq!((code, out.len()), (2, 0));
    assert!(
        one_line_error(&err) && err.contains("--svg - and --waypoints -"),
        "{err}"
    );
}
