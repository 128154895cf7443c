//! The CLI's pictures: a detection stage as PNG bytes and a plan as SVG text.

use turnpath::detect::{Detection, Detector};
use turnpath::teach::Teaching;

/// A stage the CLI can draw (`detect --stage`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Stage {
    Gray,
    Binary,
    Edges,
    Boundaries,
    Corners,
}

/// One stage's picture as PNG bytes: gray, binary (obstacles black), edges (white on
/// black), boundaries (each object's trace in a colour on white) or corners (the image
/// with traces, candidates and turning points).
pub fn stage_png(
    d: &Detector,
    found: &Detection,
    rgba: &[u8],
    stage: Stage,
) -> Result<Vec<u8>, String> {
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
        Stage::Gray => luma(d.gray(), &|g| g),
        Stage::Binary => luma(d.binary(), &|b| if b == 1 { 0 } else { 255 }),
        Stage::Edges => luma(d.edges(), &|e| if e == 1 { 255 } else { 0 }),
        Stage::Boundaries => vec![255u8; w as usize * h as usize * 4],
        Stage::Corners => rgba
            .iter()
            .enumerate()
            .map(|(i, &v)| if i % 4 == 3 { 255 } else { 128 + v / 2 })
            .collect(),
    };
    let mut put = |x: i64, y: i64, c: [u8; 3]| {
        if x >= 0 && y >= 0 && x < w as i64 && y < h as i64 {
            let i = (y as usize * w as usize + x as usize) * 4;
            px[i..i + 3].copy_from_slice(&c);
        }
    };
    if matches!(stage, Stage::Boundaries | Stage::Corners) {
        for (j, o) in found.objects.iter().enumerate() {
            let c = palette[j % palette.len()];
            for p in &o.boundary {
                put(p[0] as i64, p[1] as i64, c);
            }
            if stage == Stage::Corners {
                for &i in &o.candidates {
                    let p = o.boundary[i as usize];
                    put(p[0] as i64, p[1] as i64, [250, 200, 0]);
                }
                for v in &o.polygon.exterior {
                    let (x, y) = (v.x.floor() as i64, v.y.floor() as i64);
                    for d in -3..=3 {
                        put(x + d, y, [0, 0, 0]);
                        put(x, y + d, [0, 0, 0]);
                    }
                }
            }
        }
    }
    let mut png = Vec::new();
    image::ImageEncoder::write_image(
        image::codecs::png::PngEncoder::new(&mut png),
        &px,
        w,
        h,
        image::ExtendedColorType::Rgba8,
    )
    .map_err(|e| format!("cannot encode the {stage:?} picture: {e}"))?;
    Ok(png)
}

/// An SVG of the plan: obstacles, safety bands, the visibility graph, forbidden
/// segments (small scenes), the path and the smoothed path.
pub fn plan_svg(scene: &turnpath::scene::Scene, p: &turnpath::plan::Plan) -> String {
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
    // Every ring of the bands (rooms included) in one path, filled even-odd: a room
    // inside a band stays white, and each ring is closed on itself.
    let rings = |o: &mut String, rings: &[turnpath::geom::Ring], style: &str| {
        let d: Vec<String> = (rings.iter().filter(|r| !r.is_empty()))
            .map(|r| {
                let pts: Vec<String> = r.iter().map(|q| format!("{},{}", q.x, q.y)).collect();
                format!("M{}Z", pts.join(" L"))
            })
            .collect();
        let _ = writeln!(
            o,
            "<path d=\"{}\" fill-rule=\"evenodd\" {style}/>",
            d.join(" ")
        );
    };
    rings(
        &mut o,
        &p.inflated,
        &format!("fill=\"#fde7c8\" stroke=\"#e0a050\" stroke-width=\"{stroke}\""),
    );
    rings(&mut o, &p.obstacles, "fill=\"#555\"");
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
