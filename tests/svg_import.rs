//! SVG drawings as maps (issue 15, item 7): an Inkscape file and a draw.io export open as
//! scenes, transforms applied, curves refused naming the element; the CLI reads them too.

#[cfg(not(target_arch = "wasm32"))]
#[path = "common/cli.rs"]
mod common_cli;

use turnpath::geom::{pt, Point};
use turnpath::plan::plan;
use turnpath::scene::svg::import_svg;
use turnpath::scene::Scene;
use turnpath::Error;

const INKSCAPE: &str = include_str!("data/inkscape_map.svg");

fn close(a: &[Point], b: &[Point]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(p, q)| (p.x - q.x).abs() < 1e-9 && (p.y - q.y).abs() < 1e-9)
}

fn poly(v: &[(f64, f64)]) -> Vec<Point> {
    v.iter().map(|&(x, y)| pt(x, y)).collect()
}

#[test]
fn an_inkscape_drawing_opens_as_a_map() {
    let s = import_svg(INKSCAPE).expect("imports");
    // viewBox 10 20 200 120 and the layer's translate(10,20) cancel out.
    assert_eq!((s.width, s.height), (200.0, 120.0));
    assert_eq!((s.start, s.goal), (pt(5.0, 60.0), pt(195.0, 60.0)));
    let want = [
        poly(&[(30.0, 40.0), (70.0, 40.0), (70.0, 60.0), (30.0, 60.0)]), // rect, no stroke
        poly(&[(100.0, 10.0), (130.0, 10.0), (130.0, 40.0), (100.0, 40.0)]), // relative path
        poly(&[(160.0, 80.0), (160.0, 100.0), (140.0, 100.0)]),          // rotate(90 150 90)
        poly(&[(20.0, 95.0), (60.0, 95.0), (60.0, 105.0)]),              // matrix(), subpath 1
        poly(&[(70.0, 95.0), (80.0, 95.0), (80.0, 105.0)]),              // subpath 2
        poly(&[(170.0, 10.0), (190.0, 10.0), (190.0, 30.0), (170.0, 10.0)]), // closed polyline
        // The unfilled floor line's stroke (black, SVG's initial width 1): a wall.
        poly(&[(0.0, 115.5), (200.0, 115.5), (200.0, 114.5), (0.0, 114.5)]),
    ];
    assert_eq!(s.obstacles.len(), want.len(), "{:?}", s.obstacles);
    for (i, w) in want.iter().enumerate() {
        assert!(
            close(&s.obstacles[i].exterior, w),
            "obstacle {i}: {:?}",
            s.obstacles[i].exterior
        );
    }
    // Defs, the hidden rect and the text are not obstacles.
    let p = plan(&s);
    assert!(p.reachable, "{:?}", p.reason);
    // The straight line y = 60 runs along the desk's lower edge, which a path may use.
    assert!((p.length - 190.0).abs() < 1e-9, "{}", p.length);
    // The scene survives its own JSON form.
    assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
}

#[test]
fn a_draw_io_export_opens_as_a_map() {
    let svg = r##"<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">
<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" version="1.1" width="321px" height="201px" viewBox="-0.5 -0.5 321 201" content="&lt;mxfile&gt;&lt;/mxfile&gt;"><defs/><g><rect x="0" y="0" width="120" height="60" fill="#dae8fc" stroke="#6c8ebf" pointer-events="all"/><g transform="translate(-0.5 -0.5)"><switch><foreignObject pointer-events="none" width="100%" height="100%"><div xmlns="http://www.w3.org/1999/xhtml"><div>Table</div></div></foreignObject><text x="60" y="34">Table</text></switch></g><path d="M 120 30 L 193.63 30" fill="none" stroke="#6c8ebf" stroke-miterlimit="10" pointer-events="stroke"/><path d="M 198.88 30 L 191.88 33.5 L 193.63 30 L 191.88 26.5 Z" fill="#6c8ebf" stroke="#6c8ebf"/></g></svg>"##;
    let s = import_svg(svg).expect("imports");
    assert_eq!((s.width, s.height), (321.0, 201.0));
    assert_eq!(
        s.obstacles.len(),
        3,
        "the box, the connector (a stroke 1 wide) and the arrow head: {:?}",
        s.obstacles
    );
    // The box's fill with its stroke: grown by half the stroke's width (1).
    assert!(
        close(
            &s.obstacles[0].exterior,
            &poly(&[(0.0, 0.0), (121.0, 0.0), (121.0, 61.0), (0.0, 61.0)])
        ),
        "{:?}",
        s.obstacles[0].exterior
    );
    assert!(
        close(
            &s.obstacles[1].exterior,
            &poly(&[(120.5, 30.0), (194.13, 30.0), (194.13, 31.0), (120.5, 31.0)])
        ) || close(
            &s.obstacles[1].exterior,
            &poly(&[(120.5, 31.0), (194.13, 31.0), (194.13, 30.0), (120.5, 30.0)])
        ),
        "{:?}",
        s.obstacles[1].exterior
    );
    // No start/goal elements: the map's corners.
    assert_eq!((s.start, s.goal), (pt(0.0, 0.0), pt(321.0, 201.0)));
}

#[test]
fn transforms_nest_and_compose() {
    let svg = r#"<svg viewBox="0 0 100 100">
      <g transform="translate(50,0)"><g transform="scale(2, 3)">
        <polygon points="0,0 10,0 0,10" transform="skewX(45)"/>
      </g></g>
      <polygon points="0,0 1,0 0,1" transform="matrix(0,1,-1,0,20,20) translate(1)"/>
    </svg>"#;
    let s = import_svg(svg).unwrap();
    // skewX(45): (0,10) → (10,10); scale: (20,30); translate: (70,30).
    assert!(close(
        &s.obstacles[0].exterior,
        &poly(&[(50.0, 0.0), (70.0, 0.0), (70.0, 30.0)])
    ));
    // translate(1) first, then the quarter turn (x,y) → (20 − y, 20 + x).
    assert!(close(
        &s.obstacles[1].exterior,
        &poly(&[(20.0, 21.0), (20.0, 22.0), (19.0, 21.0)])
    ));
}

fn svg_error(svg: &str) -> String {
    match import_svg(svg) {
        Err(e @ Error::BadSvg { .. }) => e.to_string(),
        other => panic!("expected an SVG error, got {other:?}"),
    }
}

#[test]
fn curves_and_clones_are_refused_naming_the_element() {
    let wrap = |body: &str| format!("<svg viewBox=\"0 0 100 100\">\n{body}\n</svg>");
    let e = svg_error(&wrap(r#"<path id="blob" d="M 0 0 C 10 0 10 10 0 10 Z"/>"#));
    assert_eq!(
        e,
        "svg: path#blob (line 2): curves (C) are not supported; use straight segments \
         (in Inkscape: Extensions → Modify Path → Flatten Beziers)"
    );
    assert!(svg_error(&wrap(r#"<path d="m 0 0 a 5 5 0 0 1 10 0 z"/>"#))
        .contains("path (line 2): curves (a)"));
    assert!(
        svg_error(&wrap(r#"<circle id="pillar" cx="5" cy="5" r="2"/>"#))
            .contains("circle#pillar (line 2): a circle is a curve")
    );
    assert!(svg_error(&wrap(r#"<ellipse cx="5" cy="5" rx="2" ry="1"/>"#)).contains("ellipse"));
    assert!(
        svg_error(&wrap(r#"<rect id="r" width="5" height="5" rx="1"/>"#))
            .contains("rect#r (line 2): has rounded corners")
    );
    assert!(svg_error(&wrap(r##"<use href="#a"/>"##)).contains("use (line 2): clones"));
    assert!(
        svg_error(&wrap(r#"<polygon id="flat" points="0,0 5,5 0,0"/>"#))
            .contains("polygon#flat (line 2): fewer than 3 distinct vertices")
    );
    assert!(svg_error(&wrap(r#"<polygon points="0,0 5"/>"#)).contains("x,y pairs"));
    assert!(svg_error(&wrap(
        r#"<rect width="5" height="5" transform="wobble(3)"/>"#
    ))
    .contains("transform \"wobble\""));
    assert!(svg_error("<html><body/></html>").contains("root is <html>"));
    assert!(
        svg_error("<svg viewBox=\"0 0 10 10\"><rect width=\"1\" height=\"2\"")
            .contains("not closed")
    );
}

#[test]
fn open_shapes_are_obstacles_when_filled_and_lines_when_not() {
    let svg = r#"<svg viewBox="0 0 50 50">
      <polyline points="0,0 10,0 10,10"/>
      <g fill="none"><polyline points="20,0 30,0 30,10"/><path d="M 0 40 H 50"/></g>
      <line x1="0" y1="0" x2="50" y2="50"/>
    </svg>"#;
    let s = import_svg(svg).unwrap();
    assert_eq!(
        s.obstacles,
        vec![poly(&[(0.0, 0.0), (10.0, 0.0), (10.0, 10.0)]).into()]
    );
}

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use super::common_cli::run;

    const MAP: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/inkscape_map.svg");

    #[test]
    fn the_cli_plans_and_converts_an_svg() {
        let (code, out, err) = run(&["plan", MAP]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["length"].as_f64(), Some(190.0));
        let (code, out, _) = run(&["scene", MAP, "--goal", "195,110"]);
        assert_eq!(code, 0);
        let s = turnpath::scene::Scene::from_json(&out).unwrap();
        assert_eq!(
            s.obstacles.len(),
            7,
            "six shapes and the floor line's stroke"
        );
        assert_eq!(s.goal, turnpath::geom::pt(195.0, 110.0));
        let dir = std::env::temp_dir().join(format!("turnpath-svg-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let curve = dir.join("curve.svg");
        std::fs::write(
            &curve,
            "<svg viewBox=\"0 0 9 9\"><path id=\"c\" d=\"M0 0Q5 5 9 0z\"/></svg>",
        )
        .unwrap();
        let (code, out, err) = run(&["plan", curve.to_str().unwrap()]);
        assert_eq!((code, out.as_str()), (2, ""));
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.starts_with("turnpath: svg: path#c (line 1): curves (Q)"),
            "{err}"
        );
        std::fs::remove_dir_all(&dir).ok();
    }
}

/// SVG number syntax in lengths (repros svg_exponent_length.svg, svg_exponent_root_size.svg):
/// `1.5e1` was refused and a root `width="2e1"` ignored.
#[test]
fn lengths_and_the_root_size_in_svg_number_syntax() {
    let s = import_svg(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="2e1" height="2e1">
  <rect x="1.5e1" y="5" width="2" height="2"/></svg>"#,
    )
    .unwrap();
    assert_eq!((s.width, s.height), (20.0, 20.0));
    assert!(close(
        &s.obstacles[0].exterior,
        &poly(&[(15.0, 5.0), (17.0, 5.0), (17.0, 7.0), (15.0, 7.0)])
    ));
    let s = import_svg(
        r#"<svg width="2e1" height="2E+1px"><rect x="1" y="1" width="2" height="2"/></svg>"#,
    )
    .unwrap();
    assert_eq!((s.width, s.height), (20.0, 20.0));
    assert!(
        svg_error(r#"<svg viewBox="0 0 9 9"><rect width="1em" height="2"/></svg>"#)
            .contains("width=\"1em\" is not a length")
    );
}

/// One paint rule (issue 27 item 7): what SVG paints darker than the page blocks — fills by
/// their fill rule, strokes as walls of their width, outlines as their stroke; a light first
/// shape covering the map is the page. Repros svg_donut_path.svg, svg_stroke_walls.svg,
/// svg_outline_rect.svg.
#[test]
fn what_svg_paints_darker_than_the_page_blocks() {
    let ends =
        r#"<circle id="start" cx="6" cy="6" r="0.5"/><circle id="goal" cx="14" cy="14" r="0.5"/>"#;
    // A donut path: the inner subpath runs the other way, so SVG leaves it unfilled.
    let donut = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 20 20">
  <path d="M2 2 H18 V18 H2 Z M4 4 V16 H16 V4 Z" fill="black"/>{ends}</svg>"#
    );
    let s = import_svg(&donut).unwrap();
    assert_eq!((s.obstacles.len(), s.obstacles[0].interiors.len()), (1, 1));
    let p = plan(&s);
    assert!(p.reachable, "{:?}", p.reason);
    assert!((p.length - 128f64.sqrt()).abs() < 1e-9, "{}", p.length);
    // The same subpaths in one direction: nonzero fills the inside, evenodd does not.
    let same = donut.replace("M4 4 V16 H16 V4 Z", "M4 4 H16 V16 H4 Z");
    assert!(!import_svg(&same).unwrap().has_holes());
    let evenodd = same.replace("fill=\"black\"", "fill=\"black\" fill-rule=\"evenodd\"");
    assert_eq!(
        import_svg(&evenodd).unwrap().obstacles[0].interiors.len(),
        1
    );

    // Walls drawn as strokes: a line and an unfilled path, 2 wide.
    let walls = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 20 20">
  <line x1="10" y1="0" x2="10" y2="20" stroke="black" stroke-width="2"/>
  <path d="M 5 0 V 20" fill="none" stroke="black" stroke-width="2"/>
  <circle id="start" cx="2" cy="10" r="0.5"/><circle id="goal" cx="18" cy="10" r="0.5"/></svg>"#;
    let s = import_svg(walls).unwrap();
    assert_eq!(s.obstacles.len(), 2, "{:?}", s.obstacles);
    for (o, x) in s.obstacles.iter().zip([9.0, 4.0]) {
        let xs: Vec<f64> = o.exterior.iter().map(|p| p.x).collect();
        let ys: Vec<f64> = o.exterior.iter().map(|p| p.y).collect();
        assert_eq!(xs.iter().cloned().fold(f64::MAX, f64::min), x, "{o:?}");
        assert_eq!(
            xs.iter().cloned().fold(f64::MIN, f64::max),
            x + 2.0,
            "{o:?}"
        );
        assert_eq!(ys.iter().cloned().fold(f64::MIN, f64::max), 20.0, "{o:?}");
    }
    let p = plan(&s);
    assert!(!p.reachable || p.length > 16.0 + 1.0, "{}", p.length);
    // An outline-only rect: its stroke is the wall, its inside free (and walled in).
    let outline = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 20 20">
  <rect x="5" y="5" width="10" height="10" fill="none" stroke="black"/>
  <circle id="start" cx="10" cy="10" r="0.5"/><circle id="goal" cx="18" cy="18" r="0.5"/></svg>"#;
    let s = import_svg(outline).unwrap();
    assert_eq!((s.obstacles.len(), s.obstacles[0].interiors.len()), (1, 1));
    let bbox = |r: &[Point]| {
        let xs = r.iter().map(|p| p.x);
        (
            xs.clone().fold(f64::MAX, f64::min),
            xs.fold(f64::MIN, f64::max),
        )
    };
    assert_eq!(bbox(&s.obstacles[0].exterior), (4.5, 15.5));
    assert_eq!(bbox(&s.obstacles[0].interiors[0]), (5.5, 14.5));
    let p = plan(&s);
    assert!(!p.reachable, "walled in");
    assert!(!p.reason.unwrap_or_default().contains("inside"));

    // A white background first (Inkscape, draw.io) is the page; a light shape on it paints
    // nothing darker; a dark full-size rect first is an obstacle.
    for (first, n) in [
        (r##"<rect width="100%" height="100%" fill="#ffffff"/>"##, 1),
        (
            r#"<rect x="-5" y="-5" width="30" height="30" style="fill:white;stroke:none"/>"#,
            1,
        ),
        (r##"<rect width="20" height="20" fill="#333"/>"##, 2),
    ] {
        let svg = format!(
            r#"<svg viewBox="0 0 20 20">{first}<rect x="1" y="1" width="2" height="2" fill="white"/>
            <rect x="8" y="8" width="2" height="2" fill="grey"/></svg>"#
        );
        let s = import_svg(&svg).unwrap();
        assert_eq!(s.obstacles.len(), n, "{first}: {:?}", s.obstacles);
    }
    // On a dark page, a darker shape blocks and a lighter one does not.
    let dark = r##"<svg viewBox="0 0 20 20"><rect width="20" height="20" fill="#999"/>
      <rect x="1" y="1" width="2" height="2" fill="#ccc"/><rect x="8" y="8" width="2" height="2"/></svg>"##;
    assert_eq!(import_svg(dark).unwrap().obstacles.len(), 1);
}

/// A scene imported from a drawing reads back equal from its own JSON: fuzz/svg_import found
/// a rotated stroke whose corner 200.47029201384254 read back one ulp off (serde_json parsed
/// numbers without float_roundtrip).
#[test]
fn an_imported_scene_reads_back_equal_from_its_json() {
    let svg = r#"<svg viewBox="0 0 200 120"><path d="M 0,669 L 200,115" transform="rotate(0.1)"
        style="fill:none;stroke:#000"/><rect x="3" y="3" width="2" height="2"
        transform="rotate(33.3 4 4)"/></svg>"#;
    let s = import_svg(svg).unwrap();
    assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
    let exact =
        r#"{"start":[0,0],"goal":[1,1],"obstacles":[[[0,0],[200.47029201384254,1],[0,2]]]}"#;
    let read = Scene::from_json(exact).unwrap();
    assert_eq!(read.obstacles[0].exterior[1].x, 200.47029201384254);
}

/// Messages stay one line whatever the attributes hold (fuzz/svg_import: a viewBox with a
/// line break in it gave a two-line message).
#[test]
fn messages_quoting_attributes_stay_one_line() {
    for svg in [
        // (A number with leading zeros, 091, reads as SVG has it: 0x91 is no number.)
        "<svg viewBox=\"10 20 200 0x91\n\"/>",
        "<svg viewBox=\"0 0 9 9\"><rect id=\"a\nb\" width=\"1\nx\" height=\"1\"/></svg>",
        "<svg viewBox=\"0 0 9 9\"><rect transform=\"tr\nanslate(1)\" width=\"1\" height=\"1\"/></svg>",
        "<svg viewBox=\"0 0 9 9\"><rect transform=\"scale\n(1 2 3)\" width=\"1\" height=\"1\"/></svg>",
        "<svg viewBox=\"0 0 9 9\"><path id=\"p\r\n\" d=\"M 0 0 C\"/></svg>",
    ] {
        let e = svg_error(svg);
        assert!(!e.contains('\n') && !e.contains('\r'), "{e:?}");
    }
}

/// SVG's number syntax allows leading zeros (`091`), and a leading `+` and `.5`.
#[test]
fn numbers_with_leading_zeros_read_as_svg_has_them() {
    let s = import_svg("<svg viewBox=\"10 20 +200.0 091\"/>").expect("imports");
    assert_eq!((s.width, s.height), (200.0, 91.0));
    let s = import_svg("<svg viewBox=\"0 0 007.50 .5e2\"/>").expect("imports");
    assert_eq!((s.width, s.height), (7.5, 50.0));
}

/// A floor plan as draw.io and Inkscape save one (issue 27, item 7): the white page
/// first, walls as strokes, a donut by its fill rule, a width in exponent syntax, a white rug
/// as light as the page; the reading says what became what.
#[test]
fn a_floor_plans_reading_says_what_was_read_how() {
    let (s, read) =
        turnpath::scene::svg::read_svg(include_str!("data/floor_plan.svg")).expect("imports");
    // The outer wall (a ring), the middle wall's two pieces, the shelf, the donut, the table.
    assert_eq!(s.obstacles.len(), 6, "{:?}", s.obstacles);
    assert_eq!((s.width, s.height), (400.0, 300.0));
    let holes: Vec<usize> = s.obstacles.iter().map(|o| o.interiors.len()).collect();
    assert_eq!(
        holes.iter().sum::<usize>(),
        2,
        "the room inside the outer wall, the donut's hole"
    );
    let table = s.obstacles.last().unwrap();
    assert!(close(
        &table.exterior,
        &poly(&[
            (270.0, 200.0),
            (285.0, 200.0),
            (285.0, 240.0),
            (270.0, 240.0)
        ])
    ));
    assert_eq!(
        read,
        turnpath::scene::svg::Reading {
            filled: 2,
            stroked: 3,
            filled_and_stroked: 0,
            holes: 2,
            light: 1,
            page: Some("rect#page (line 3)".into()),
        }
    );
    assert_eq!(
        read.note(),
        "Read: 2 filled shapes, 3 strokes as walls of their width, 2 free insides (holes), \
         rect#page (line 3) as the page, not an obstacle, 1 shape no darker than the page left out."
    );
    assert!(plan(&s).reachable);
    // Nothing that blocks: said so.
    let blank = r#"<svg viewBox="0 0 10 10"><rect width="10" height="10" fill="white"/></svg>"#;
    assert_eq!(
        turnpath::scene::svg::read_svg(blank).unwrap().1.note(),
        "Read: rect (line 1) as the page, not an obstacle."
    );
}
