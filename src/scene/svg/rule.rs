//! The one paint rule applied to an element (what it paints darker than the page, as
//! regions; whether it is the page itself), and the account of how the rule read a
//! drawing's shapes, which the page shows as the map's note (so a teacher sees what
//! became a wall and what did not).

use super::*;

/// How the paint rule read a drawing's shapes, counted by element.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Reading {
    /// Shapes whose fill blocks (their stroke, if any, does not).
    pub filled: usize,
    /// Shapes whose stroke alone blocks: walls of the stroke's width.
    pub stroked: usize,
    /// Shapes whose fill and stroke both block (the fill grown by half the stroke).
    pub filled_and_stroked: usize,
    /// Free insides among the obstacles read: a fill rule's holes and the inside of a
    /// closed outline drawn as a stroke.
    pub holes: usize,
    /// Shapes that paint nothing darker than the page (not obstacles).
    pub light: usize,
    /// The element read as the page (the first shape, covering the map in a light paint).
    pub page: Option<String>,
}

impl Reading {
    /// Count one element the rule read as `regions` with style `s` on a page of grey `page`.
    pub(super) fn count(&mut self, regions: &[Polygon], is_line: bool, s: &Style, page: f64) {
        let (fills, strokes) = (s.fill_blocks(page) && !is_line, s.stroke_blocks(page));
        *match (fills, strokes) {
            (true, false) => &mut self.filled,
            (false, true) => &mut self.stroked,
            (true, true) => &mut self.filled_and_stroked,
            (false, false) => &mut self.light,
        } += 1;
        self.holes += regions.iter().map(|r| r.interiors.len()).sum::<usize>();
    }

    /// One sentence saying what was read how, e.g. "Read: 2 filled shapes, 4 strokes as
    /// walls of their width, 1 free inside (a hole), rect (line 2) as the page."
    pub fn note(&self) -> String {
        let n =
            |k: usize, one: &str, many: &str| format!("{k} {}", if k == 1 { one } else { many });
        let mut parts = Vec::new();
        if self.filled > 0 {
            parts.push(n(self.filled, "filled shape", "filled shapes"));
        }
        if self.stroked > 0 {
            parts.push(n(self.stroked, "stroke", "strokes") + " as walls of their width");
        }
        if self.filled_and_stroked > 0 {
            parts.push(
                n(self.filled_and_stroked, "shape", "shapes")
                    + " filled and stroked (fill and stroke as one)",
            );
        }
        if self.holes > 0 {
            parts.push(n(
                self.holes,
                "free inside (a hole)",
                "free insides (holes)",
            ));
        }
        if let Some(p) = &self.page {
            parts.push(format!("{p} as the page, not an obstacle"));
        }
        if self.light > 0 {
            parts.push(n(self.light, "shape", "shapes") + " no darker than the page left out");
        }
        if parts.is_empty() {
            return "Read: nothing painted darker than the page.".into();
        }
        format!("Read: {}.", parts.join(", "))
    }
}

/// The paint rule: what an element paints darker than the page (grey level `page`), as
/// regions in its own coordinates. The fill (of every outline, an open one closed as SVG
/// fills it; never of a `line`) by the fill rule; the stroke as walls of its width; both
/// together as the fill grown by half the stroke. An outline with no area is refused
/// when only its fill would paint it (it would block nothing), as before.
pub(super) fn painted(
    shapes: &[Subpath],
    is_line: bool,
    s: &Style,
    page: f64,
    el: &str,
) -> Result<Vec<Polygon>, Error> {
    let (fills, strokes) = (s.fill_blocks(page) && !is_line, s.stroke_blocks(page));
    let mut out = Vec::new();
    if fills {
        let rings: Vec<Ring> = shapes
            .iter()
            .filter(|(pts, _)| !(strokes && crate::scene::validate::all_on_one_line(pts)))
            .map(|(pts, _)| pts.clone())
            .collect();
        if let Some(r) = rings
            .iter()
            .find(|r| crate::scene::validate::all_on_one_line(r))
        {
            validate_obstacle(r, 0).map_err(|e| match e {
                Error::BadScene { message, .. } => bad(el, message),
                other => other,
            })?;
        }
        let regions = fill::fill_regions(rings, s.evenodd);
        if !strokes {
            return Ok(regions);
        }
        // Fill and stroke as one region each: the fill's outline grown by half the width.
        let grown: Option<Vec<Polygon>> = regions.iter().map(|r| stroke::grown(r, s)).collect();
        if let Some(g) = grown {
            return Ok(g);
        }
        out = regions;
    }
    if strokes {
        for (pts, closed) in shapes {
            out.extend(stroke::stroke_regions(pts, *closed, false, s));
        }
    }
    Ok(out)
}

/// The grey level of the page when the first painted shape is it: a rectangle covering
/// the map (`size`) filled in a light paint (Inkscape and draw.io put one first).
pub(super) fn page_paint(
    shapes: &[Subpath],
    local: &str,
    f: &Frame,
    size: Option<(f64, f64)>,
) -> Option<f64> {
    let (w, h) = size?;
    let [_, b, c, ..] = f.m.0;
    let Paint::Grey(grey) = f.style.fill else {
        return None;
    };
    if local != "rect"
        || b != 0.0
        || c != 0.0
        || grey < 0.5
        || f.style.fill_opacity * f.style.opacity < 1.0
    {
        return None;
    }
    let pts: Vec<Point> = shapes[0].0.iter().map(|p| f.m.apply(p.x, p.y)).collect();
    let bb = crate::geom::Bbox::of(&pts);
    (bb.min_x <= 0.0 && bb.min_y <= 0.0 && bb.max_x >= w && bb.max_y >= h).then_some(grey)
}
