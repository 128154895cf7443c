//! SVG drawings as scenes: what a teacher draws in Inkscape or draw.io becomes the map.
//!
//! Shapes: `polygon`, `polyline`, `rect`, `line` and `path` with straight segments
//! (absolute and relative `M L H V Z`), each with the `transform`s of the element and of
//! its groups (`matrix`, `translate`, `scale`, `rotate`, `skewX`, `skewY`) applied. Curves
//! (`C S Q T A`, `circle`, `ellipse`, rounded `rect`s) and clones (`use`) are refused with a
//! message naming the element, so nothing is silently lost. Hidden elements
//! (`display:none`, opacity 0) and everything in `defs`, `clipPath`, `mask`, `marker`,
//! `pattern`, `symbol`, `metadata`, `text` and editor namespaces are ignored.
//!
//! **One paint rule**: what the drawing paints darker than the page blocks (paints by
//! their grey level; gradients and unknown colours count as black).
//! * A fill (SVG's initial fill is black; an open subpath is filled closed, a `line` never)
//!   by its `fill-rule`: nested subpaths of one element give an obstacle with holes (a
//!   donut's inner subpath is free) and islands; subpaths that touch or cross are filled
//!   each whole.
//! * A stroke (`stroke`, `stroke-width`, joins, miter limit and caps; dashes are read as
//!   solid) is a wall of its width: an open line a polygon around it, a closed outline a
//!   ring around its free inside (an obstacle with a hole), and a filled shape's stroke
//!   grows its fill by half the width. A stroke that folds over itself comes as pieces.
//! * The first shape painted, when it is a rectangle covering the map in a light paint
//!   (grey level ≥ 0.5), is the page (Inkscape and draw.io put a white one first): not an
//!   obstacle, and its grey level is the page's (white otherwise). Shapes as light as the
//!   page or lighter paint nothing that blocks.
//!
//! Start and goal: the centre of the elements with `id="start"` and `id="goal"` (any
//! shape; they are not obstacles), else the map's top-left and bottom-right corners.
//!
//! Frame: the root's user coordinates, shifted so the `viewBox` begins at (0, 0); the map is
//! the `viewBox`'s size (else `width`/`height` in px, else the content's extent). SVG's y
//! points down, as the scene's pixel-area frame does.
//!
//! ```
//! let svg = r#"<svg viewBox="0 0 100 80"><g transform="translate(10,0)">
//!   <rect x="20" y="20" width="30" height="10"/></g>
//!   <circle id="start" cx="5" cy="5" r="2"/><circle id="goal" cx="95" cy="75" r="2"/></svg>"#;
//! let s = turnpath::scene::svg::import_svg(svg).unwrap();
//! assert_eq!((s.width, s.height), (100.0, 80.0));
//! assert_eq!(s.obstacles[0].exterior[0], turnpath::geom::pt(30.0, 20.0));
//! assert_eq!(s.start, turnpath::geom::pt(5.0, 5.0));
//! ```

use crate::geom::{pt, Point, Polygon, Ring};
use crate::scene::{validate_obstacle, Scene, MAX_SCENE_VERTICES};
use crate::Error;

mod fill;
mod paint;
mod rule;
mod stroke;
mod xml;
use paint::{Paint, Style};
pub use rule::Reading;
use rule::{page_paint, painted};
use xml::*;

/// A subpath (or a basic shape): its points and whether it is closed.
type Subpath = (Vec<Point>, bool);

/// Largest SVG text read (the same as a scene file).
pub const MAX_SVG_BYTES: usize = 20_000_000;

fn bad(element: impl Into<String>, message: impl Into<String>) -> Error {
    Error::BadSvg {
        element: element.into(),
        message: message.into(),
    }
}

/// An affine map `(x, y) → (a·x + c·y + e, b·x + d·y + f)`, SVG's `matrix(a b c d e f)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Affine([f64; 6]);

impl Affine {
    const ID: Affine = Affine([1.0, 0.0, 0.0, 1.0, 0.0, 0.0]);

    fn apply(&self, x: f64, y: f64) -> Point {
        let [a, b, c, d, e, f] = self.0;
        pt(a * x + c * y + e, b * x + d * y + f)
    }

    /// `self` after `then`: first `then`, then `self` (parent · child).
    fn times(&self, o: &Affine) -> Affine {
        let [a, b, c, d, e, f] = self.0;
        let [a2, b2, c2, d2, e2, f2] = o.0;
        Affine([
            a * a2 + c * b2,
            b * a2 + d * b2,
            a * c2 + c * d2,
            b * c2 + d * d2,
            a * e2 + c * f2 + e,
            b * e2 + d * f2 + f,
        ])
    }
}

/// Numbers in SVG's compact syntax (`10-5`, `.5.5`, `1e-3`), separated by spaces or commas.
fn numbers(s: &str, what: &str, el: &str) -> Result<Vec<f64>, Error> {
    let mut out = Vec::new();
    let mut rest = s;
    loop {
        rest = rest.trim_start_matches(|c: char| c.is_ascii_whitespace() || c == ',');
        if rest.is_empty() {
            return Ok(out);
        }
        let (v, n) = number_prefix(rest)
            .ok_or_else(|| bad(el, format!("{what}: \"{}\" is not a number", clip(rest))))?;
        out.push(v);
        rest = &rest[n..];
    }
}

/// "1 or 2": the counts a transform takes (no Debug formatting: it costs the wasm 10 KB).
fn counts(ok: &[usize]) -> String {
    ok.iter()
        .map(|n| n.to_string())
        .collect::<Vec<_>>()
        .join(" or ")
}

/// The first characters of an attribute's text, for a message that stays one line
/// (control characters such as line breaks shown as spaces).
fn clip(s: &str) -> String {
    s.chars()
        .take(20)
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

/// The number at the start of `s` and its length in bytes.
fn number_prefix(s: &str) -> Option<(f64, usize)> {
    let b = s.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let digits = |i: &mut usize| {
        let s = *i;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
        *i > s
    };
    let int = digits(&mut i);
    let mut frac = false;
    if i < b.len() && b[i] == b'.' {
        i += 1;
        frac = digits(&mut i);
    }
    if !int && !frac {
        return None;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        if digits(&mut j) {
            i = j;
        }
    }
    let v = crate::num::parse_f64(&s[..i])?;
    v.is_finite().then_some((v, i))
}

/// `transform="…"`: a list of `name(args)` applied right to left, as SVG does.
fn parse_transform(s: &str, el: &str) -> Result<Affine, Error> {
    let mut m = Affine::ID;
    let mut rest = s.trim();
    while !rest.is_empty() {
        let open = rest.find('(').ok_or_else(|| {
            bad(
                el,
                format!("transform \"{}\": expected name(…)", clip(rest)),
            )
        })?;
        let close = rest[open..]
            .find(')')
            .map(|k| open + k)
            .ok_or_else(|| bad(el, "transform: a ( without its )"))?;
        let name = rest[..open].trim();
        let a = numbers(&rest[open + 1..close], "transform", el)?;
        let arity = |ok: &[usize]| -> Result<(), Error> {
            if ok.contains(&a.len()) {
                Ok(())
            } else {
                Err(bad(
                    el,
                    format!(
                        "transform {}() takes {} numbers, not {}",
                        clip(name),
                        counts(ok),
                        a.len()
                    ),
                ))
            }
        };
        let t = match name {
            "matrix" => {
                arity(&[6])?;
                Affine([a[0], a[1], a[2], a[3], a[4], a[5]])
            }
            "translate" => {
                arity(&[1, 2])?;
                Affine([1.0, 0.0, 0.0, 1.0, a[0], *a.get(1).unwrap_or(&0.0)])
            }
            "scale" => {
                arity(&[1, 2])?;
                Affine([a[0], 0.0, 0.0, *a.get(1).unwrap_or(&a[0]), 0.0, 0.0])
            }
            "rotate" => {
                arity(&[1, 3])?;
                let (s, c) = a[0].to_radians().sin_cos();
                let r = Affine([c, s, -s, c, 0.0, 0.0]);
                if a.len() == 3 {
                    let to = Affine([1.0, 0.0, 0.0, 1.0, a[1], a[2]]);
                    let back = Affine([1.0, 0.0, 0.0, 1.0, -a[1], -a[2]]);
                    to.times(&r).times(&back)
                } else {
                    r
                }
            }
            "skewX" => {
                arity(&[1])?;
                Affine([1.0, 0.0, a[0].to_radians().tan(), 1.0, 0.0, 0.0])
            }
            "skewY" => {
                arity(&[1])?;
                Affine([1.0, a[0].to_radians().tan(), 0.0, 1.0, 0.0, 0.0])
            }
            other => {
                return Err(bad(
                    el,
                    format!("transform \"{}\" is not one SVG defines", clip(other)),
                ))
            }
        };
        m = m.times(&t);
        rest = rest[close + 1..].trim_start_matches(|c: char| c.is_ascii_whitespace() || c == ',');
    }
    Ok(m)
}

/// Subpaths of a path's `d`: points and whether `Z` closed them.
fn path_subpaths(d: &str, el: &str) -> Result<Vec<Subpath>, Error> {
    let mut subs: Vec<Subpath> = Vec::new();
    let (mut cur, mut start) = (pt(0.0, 0.0), pt(0.0, 0.0));
    let mut rest = d;
    let mut cmd: Option<char> = None;
    loop {
        rest = rest.trim_start_matches(|c: char| c.is_ascii_whitespace() || c == ',');
        let Some(c) = rest.chars().next() else { break };
        if c.is_ascii_alphabetic() {
            rest = &rest[1..];
            match c {
                'Z' | 'z' => {
                    if let Some(s) = subs.last_mut() {
                        s.1 = true;
                    }
                    cur = start;
                    cmd = None;
                    continue;
                }
                'M' | 'm' | 'L' | 'l' | 'H' | 'h' | 'V' | 'v' => cmd = Some(c),
                'C' | 'c' | 'S' | 's' | 'Q' | 'q' | 'T' | 't' | 'A' | 'a' => {
                    return Err(bad(
                        el,
                        format!(
                            "curves ({c}) are not supported; use straight segments \
                             (in Inkscape: Extensions → Modify Path → Flatten Beziers)"
                        ),
                    ))
                }
                other => {
                    return Err(bad(
                        el,
                        format!("path command \"{other}\" is not one SVG defines"),
                    ))
                }
            }
        }
        let Some(k) = cmd else {
            return Err(bad(
                el,
                format!("path data \"{}\" does not start with M", clip(rest)),
            ));
        };
        let take = |rest: &mut &str| -> Result<f64, Error> {
            let s = rest.trim_start_matches(|c: char| c.is_ascii_whitespace() || c == ',');
            let (v, n) = number_prefix(s)
                .ok_or_else(|| bad(el, format!("path {k}: \"{}\" is not a number", clip(s))))?;
            *rest = &s[n..];
            Ok(v)
        };
        let rel = k.is_ascii_lowercase();
        let base = if rel { cur } else { pt(0.0, 0.0) };
        cur = match k.to_ascii_uppercase() {
            'H' => pt(take(&mut rest)? + if rel { cur.x } else { 0.0 }, cur.y),
            'V' => pt(cur.x, take(&mut rest)? + if rel { cur.y } else { 0.0 }),
            _ => {
                let x = take(&mut rest)?;
                let y = take(&mut rest)?;
                pt(base.x + x, base.y + y)
            }
        };
        if k.eq_ignore_ascii_case(&'M') {
            start = cur;
            subs.push((vec![cur], false));
            // Further pairs after M are line segments.
            cmd = Some(if rel { 'l' } else { 'L' });
        } else {
            match subs.last_mut() {
                Some((pts, false)) => pts.push(cur),
                // A segment right after Z starts a new subpath at the old start.
                _ => subs.push((vec![start, cur], false)),
            }
        }
    }
    Ok(subs)
}

/// A length attribute: a number in SVG's syntax (`1.5e1`), perhaps in px, mm, cm, in, pt
/// or pc (as px at 96 dpi).
fn length(v: &str) -> Option<f64> {
    let v = v.trim();
    // The number first, so that an exponent's `e` is not taken for a unit's first letter.
    let (n, k) = number_prefix(v)?;
    let f = match v[k..].trim() {
        "" | "px" => 1.0,
        "mm" => 96.0 / 25.4,
        "cm" => 96.0 / 2.54,
        "in" => 96.0,
        "pt" => 96.0 / 72.0,
        "pc" => 16.0,
        _ => return None,
    };
    Some(n * f)
}

/// What the walk carries down the element tree.
#[derive(Clone, Copy)]
struct Frame {
    m: Affine,
    style: Style,
    /// Inside `defs`, a hidden group or an editor's own element: nothing here is drawn.
    ignored: bool,
}

const IGNORED: [&str; 13] = [
    "defs",
    "clipPath",
    "mask",
    "marker",
    "pattern",
    "symbol",
    "metadata",
    "title",
    "desc",
    "style",
    "script",
    "text",
    "foreignObject",
];

/// Read an SVG drawing as a scene (see the module documentation).
pub fn import_svg(text: &str) -> Result<Scene, Error> {
    read_svg(text).map(|(scene, _)| scene)
}

/// Read an SVG drawing as a scene, with how the paint rule read its shapes.
pub fn read_svg(text: &str) -> Result<(Scene, Reading), Error> {
    if text.len() > MAX_SVG_BYTES {
        return Err(bad(
            "",
            format!("larger than {} MB", MAX_SVG_BYTES / 1_000_000),
        ));
    }
    let tags = tags(text)?;
    let mut stack: Vec<Frame> = Vec::new();
    let mut obstacles = Painted::default();
    let (mut start, mut goal) = (None, None);
    let mut size: Option<(f64, f64)> = None;
    // The page's grey level, and whether a shape has been painted yet (the first, when
    // it covers the map in a light paint, is the page).
    let (mut page, mut painted_any) = (1.0, false);
    let mut reading = Reading::default();
    for tag in tags {
        let Some(tag) = tag else {
            stack.pop();
            continue;
        };
        let parent = stack.last().copied();
        let el = tag.label();
        let local = tag.name.rsplit(':').next().unwrap_or(tag.name);
        let mut f = parent.unwrap_or(Frame {
            m: Affine::ID,
            style: Style::INITIAL,
            ignored: false,
        });
        if parent.is_none() {
            if local != "svg" {
                return Err(bad(
                    "",
                    format!("the document's root is <{}>, not <svg>", tag.name),
                ));
            }
            let vb = match tag.get("viewBox") {
                Some(v) => {
                    let n = numbers(v, "viewBox", &el)?;
                    if n.len() != 4 || n[2] <= 0.0 || n[3] <= 0.0 {
                        return Err(bad(
                            &el,
                            "viewBox must be min-x min-y width height (positive size)",
                        ));
                    }
                    Some(n)
                }
                None => None,
            };
            if let Some(n) = &vb {
                f.m = Affine([1.0, 0.0, 0.0, 1.0, -n[0], -n[1]]);
                size = Some((n[2], n[3]));
            } else if let (Some(w), Some(h)) = (
                tag.get("width").and_then(length),
                tag.get("height").and_then(length),
            ) {
                size = Some((w, h));
            }
        }
        let is_svg_element = tag.name == local || tag.name.starts_with("svg:");
        if !is_svg_element || IGNORED.contains(&local) {
            f.ignored = true;
        }
        let display = tag.property("display");
        if display.as_deref() == Some("none")
            || tag.property("visibility").as_deref() == Some("hidden")
        {
            f.ignored = true;
        }
        f.style = f.style.of(&tag, &el)?;
        if parent.is_some() {
            if let Some(t) = tag.get("transform") {
                f.m = f.m.times(&parse_transform(t, &el)?);
            }
            if local == "svg" {
                // A nested viewport: its x, y place it (its own viewBox is not applied).
                let x = tag.get("x").and_then(length).unwrap_or(0.0);
                let y = tag.get("y").and_then(length).unwrap_or(0.0);
                f.m = f.m.times(&Affine([1.0, 0.0, 0.0, 1.0, x, y]));
            }
        }
        if !tag.self_closing {
            stack.push(f);
        }
        if f.ignored {
            continue;
        }
        let id = tag.get("id");
        let shapes = shape(&tag, local, &el, id, size)?;
        let Some(shapes) = shapes else { continue };
        if let Some(which) = id.filter(|i| *i == "start" || *i == "goal") {
            let p = centre(&shapes, &f.m).ok_or_else(|| bad(&el, "has no points"))?;
            *(if which == "start" {
                &mut start
            } else {
                &mut goal
            }) = Some(p);
            continue;
        }
        let paints = f.style.fill_blocks(2.0) || f.style.stroke_blocks(2.0);
        if paints && !std::mem::replace(&mut painted_any, true) {
            if let Some(grey) = page_paint(&shapes, local, &f, size) {
                page = grey;
                reading.page = Some(el);
                continue;
            }
        }
        let regions = painted(&shapes, local == "line", &f.style, page, &el)?;
        reading.count(&regions, local == "line", &f.style, page);
        for region in regions {
            obstacles.push(region, &f.m, &el)?;
        }
    }
    if size.is_none() && obstacles.polygons.is_empty() && (start.is_none() || goal.is_none()) {
        return Err(bad(
            "",
            "no obstacles and no size (viewBox or width/height)",
        ));
    }
    let provisional = Scene::new(
        start.unwrap_or(pt(0.0, 0.0)),
        goal.unwrap_or(pt(0.0, 0.0)),
        obstacles.polygons,
    );
    let (w, h) = size.unwrap_or_else(|| provisional.content_extent());
    let mut scene = provisional;
    scene.start = start.unwrap_or(pt(0.0, 0.0));
    scene.goal = goal.unwrap_or(pt(w, h));
    scene.width = w;
    scene.height = h;
    scene.validate()?;
    Ok((scene, reading))
}

/// The obstacles so far and their vertex count.
#[derive(Default)]
struct Painted {
    polygons: Vec<Polygon>,
    total: usize,
}

impl Painted {
    /// Add a region (in the element's coordinates) mapped by `m`, checked as the scene
    /// checks it; errors name the element.
    fn push(&mut self, region: Polygon, m: &Affine, el: &str) -> Result<(), Error> {
        let map = |r: &Ring| -> Ring { r.iter().map(|p| m.apply(p.x, p.y)).collect() };
        let poly = Polygon::new(
            map(&region.exterior),
            region.interiors.iter().map(map).collect(),
        );
        let named = |e: Error| match e {
            Error::BadScene { message, .. } => bad(el, message),
            other => other,
        };
        let i = self.polygons.len();
        validate_obstacle(&poly.exterior, i).map_err(named)?;
        crate::scene::validate_holes(&poly, i).map_err(named)?;
        self.total += poly.vertex_count();
        if self.total > MAX_SCENE_VERTICES {
            return Err(bad(
                "",
                format!("more than {MAX_SCENE_VERTICES} vertices in all"),
            ));
        }
        self.polygons.push(poly);
        Ok(())
    }
}

/// An element's outlines in its own coordinates (`None`: not a shape), `closed` each.
fn shape(
    tag: &Tag,
    local: &str,
    el: &str,
    id: Option<&str>,
    size: Option<(f64, f64)>,
) -> Result<Option<Vec<Subpath>>, Error> {
    let num = |k: &str| -> Result<f64, Error> {
        let Some(v) = tag.get(k) else { return Ok(0.0) };
        // A percentage of the map's size (draw.io's background is 100% × 100%).
        let percent = v.trim().strip_suffix('%').and_then(|p| {
            let (n, len) = number_prefix(p.trim())?;
            let (w, h) = size?;
            let full = if k.starts_with('x') || k == "width" || k == "rx" {
                w
            } else {
                h
            };
            (len == p.trim().len()).then_some(n / 100.0 * full)
        });
        percent
            .or_else(|| length(v))
            .ok_or_else(|| bad(el, format!("{k}=\"{}\" is not a length", clip(v))))
    };
    let endpoint = matches!(id, Some("start") | Some("goal"));
    Ok(Some(match local {
        "rect" => {
            let (x, y, w, h) = (num("x")?, num("y")?, num("width")?, num("height")?);
            if (num("rx")? > 0.0 || num("ry")? > 0.0) && !endpoint {
                return Err(bad(el, "has rounded corners (rx/ry), which are curves; set them to 0"));
            }
            if w <= 0.0 || h <= 0.0 {
                return Ok(None); // SVG draws nothing
            }
            vec![(vec![pt(x, y), pt(x + w, y), pt(x + w, y + h), pt(x, y + h)], true)]
        }
        "polygon" | "polyline" => {
            let n = numbers(tag.get("points").unwrap_or(""), "points", el)?;
            if n.len() % 2 == 1 {
                return Err(bad(el, "points must be x,y pairs (an odd count of numbers)"));
            }
            let pts: Vec<Point> = n.chunks_exact(2).map(|c| pt(c[0], c[1])).collect();
            let closed = local == "polygon" || (pts.len() > 2 && pts.first() == pts.last());
            vec![(pts, closed)]
        }
        "path" => path_subpaths(tag.get("d").unwrap_or(""), el)?
            .into_iter()
            .map(|(pts, z)| {
                let closed = z || (pts.len() > 2 && pts.first() == pts.last());
                (pts, closed)
            })
            .collect(),
        "circle" | "ellipse" if endpoint => {
            vec![(vec![pt(num("cx")?, num("cy")?)], true)]
        }
        "circle" | "ellipse" => {
            return Err(bad(el, format!("a {local} is a curve; draw the obstacle as a polygon")))
        }
        "use" => {
            return Err(bad(el, "clones (use) are not imported; unlink the clone first (Inkscape: Edit → Clone → Unlink Clone)"))
        }
        "line" => {
            let (x1, y1, x2, y2) = (num("x1")?, num("y1")?, num("x2")?, num("y2")?);
            vec![(vec![pt(x1, y1), pt(x2, y2)], false)]
        }
        _ => return Ok(None), // groups, images and the like
    }))
}

/// Centre of the transformed points' bounding box.
fn centre(shapes: &[Subpath], m: &Affine) -> Option<Point> {
    let pts: Vec<Point> = shapes
        .iter()
        .flat_map(|(p, _)| p.iter().map(|q| m.apply(q.x, q.y)))
        .collect();
    let first = pts.first()?;
    let (mut lo, mut hi) = (*first, *first);
    for p in &pts {
        lo = pt(lo.x.min(p.x), lo.y.min(p.y));
        hi = pt(hi.x.max(p.x), hi.y.max(p.y));
    }
    Some(pt((lo.x + hi.x) / 2.0, (lo.y + hi.y) / 2.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compact_numbers() {
        assert_eq!(
            numbers("10-5.5.5,1e2", "t", "x").unwrap(),
            vec![10.0, -5.5, 0.5, 100.0]
        );
        assert!(numbers("1 x", "t", "x").is_err());
    }

    #[test]
    fn numbers_read_correctly_rounded() {
        // Against core's parser (correctly rounded): shortest forms of many doubles, and
        // the one fuzz/svg_import found read one ulp off (serde_json without
        // float_roundtrip).
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut texts = vec![
            "200.47029201384254".to_string(),
            "1e-7".into(),
            "0.1".into(),
        ];
        for _ in 0..2000 {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let v = (x >> 11) as f64 / (1u64 << 53) as f64 * 1000.0;
            texts.push(format!("{v}"));
        }
        for t in texts {
            let want: f64 = t.parse().unwrap();
            assert_eq!(number_prefix(&t), Some((want, t.len())), "{t}");
        }
    }

    #[test]
    fn lengths_in_svg_number_syntax() {
        for (v, want) in [
            ("1.5e1", Some(15.0)),
            ("2e1", Some(20.0)),
            (" 1E-1px ", Some(0.1)),
            ("+.5e+1", Some(5.0)),
            ("1in", Some(96.0)),
            ("2.54cm", Some(96.0)),
            ("1e", None),
            ("1em", None),
            ("10%", None),
            ("e1", None),
            ("1 2", None),
        ] {
            let got = length(v);
            match (got, want) {
                (Some(g), Some(w)) => assert!((g - w).abs() < 1e-12, "{v}: {g}"),
                _ => assert_eq!(got, want, "{v}"),
            }
        }
    }

    #[test]
    fn transforms_compose_right_to_left() {
        let m = parse_transform("translate(10 0) scale(2)", "x").unwrap();
        assert_eq!(m.apply(1.0, 1.0), pt(12.0, 2.0));
        let r = parse_transform("rotate(90 5 5)", "x").unwrap();
        let p = r.apply(10.0, 5.0);
        assert!(
            (p.x - 5.0).abs() < 1e-12 && (p.y - 10.0).abs() < 1e-12,
            "{p:?}"
        );
    }

    #[test]
    fn relative_path_commands() {
        let s = path_subpaths("m 10,10 h 5 v 5 l -5,0 z M 0 0 L 1 0 1 1", "p").unwrap();
        assert_eq!(
            s[0],
            (
                vec![
                    pt(10.0, 10.0),
                    pt(15.0, 10.0),
                    pt(15.0, 15.0),
                    pt(10.0, 15.0)
                ],
                true
            )
        );
        assert_eq!(
            s[1],
            (vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0)], false)
        );
    }
}
