//! What an element paints: its fill and stroke (colour as a grey level, opacity), the
//! stroke's width, joins and caps, and the fill rule — SVG's presentation properties,
//! inherited down the tree. Only the grey level matters: what is painted darker than the
//! page blocks.

use super::*;

/// A paint's grey level (0 black … 1 white), or nothing painted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Paint {
    None,
    Grey(f64),
}

/// How a stroke's segments meet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Join {
    Miter,
    Round,
    Bevel,
}

/// How an open stroke ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Cap {
    Butt,
    Round,
    Square,
}

/// The inherited presentation properties the paint rule reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Style {
    pub(super) fill: Paint,
    pub(super) stroke: Paint,
    pub(super) stroke_width: f64,
    pub(super) evenodd: bool,
    pub(super) join: Join,
    pub(super) cap: Cap,
    pub(super) miter_limit: f64,
    pub(super) fill_opacity: f64,
    pub(super) stroke_opacity: f64,
    /// The product of the `opacity` of the element and its groups (not inherited in
    /// SVG, but a group at opacity 0 hides what is in it).
    pub(super) opacity: f64,
}

impl Style {
    /// SVG's initial values: a black fill, no stroke (1 wide, miter joins, butt caps).
    pub(super) const INITIAL: Style = Style {
        fill: Paint::Grey(0.0),
        stroke: Paint::None,
        stroke_width: 1.0,
        evenodd: false,
        join: Join::Miter,
        cap: Cap::Butt,
        miter_limit: 4.0,
        fill_opacity: 1.0,
        stroke_opacity: 1.0,
        opacity: 1.0,
    };

    /// The style of `tag`, inheriting the rest from `self` (its parent's).
    pub(super) fn of(&self, tag: &Tag, el: &str) -> Result<Style, Error> {
        let mut s = *self;
        let prop = |k: &str| tag.property(k).filter(|v| v != "inherit");
        if let Some(v) = prop("fill") {
            s.fill = paint(&v);
        }
        if let Some(v) = prop("stroke") {
            s.stroke = paint(&v);
        }
        if let Some(v) = prop("stroke-width") {
            s.stroke_width = length(&v)
                .filter(|w| *w >= 0.0)
                .ok_or_else(|| bad(el, format!("stroke-width \"{}\" is not a length", clip(&v))))?;
        }
        if let Some(v) = prop("fill-rule") {
            s.evenodd = v == "evenodd";
        }
        if let Some(v) = prop("stroke-linejoin") {
            s.join = match v.as_str() {
                "round" => Join::Round,
                "bevel" => Join::Bevel,
                _ => Join::Miter, // miter, miter-clip and arcs: at least the miter's corner
            };
        }
        if let Some(v) = prop("stroke-linecap") {
            s.cap = match v.as_str() {
                "round" => Cap::Round,
                "square" => Cap::Square,
                _ => Cap::Butt,
            };
        }
        if let Some(v) = prop("stroke-miterlimit") {
            s.miter_limit = number_prefix(&v).map_or(4.0, |(n, _)| n.max(1.0));
        }
        let unit = |v: Option<String>, old: f64| {
            v.and_then(|v| number_prefix(v.trim()).map(|(n, k)| (n, v.trim()[k..].to_string())))
                .map_or(old, |(n, rest)| {
                    if rest == "%" { n / 100.0 } else { n }.clamp(0.0, 1.0)
                })
        };
        s.fill_opacity = unit(prop("fill-opacity"), s.fill_opacity);
        s.stroke_opacity = unit(prop("stroke-opacity"), s.stroke_opacity);
        s.opacity = self.opacity * unit(tag.property("opacity"), 1.0);
        Ok(s)
    }

    /// Whether the fill paints darker than a page of grey level `page`.
    pub(super) fn fill_blocks(&self, page: f64) -> bool {
        darker(self.fill, self.fill_opacity * self.opacity, page)
    }

    /// Whether the stroke paints darker than the page, with some width.
    pub(super) fn stroke_blocks(&self, page: f64) -> bool {
        self.stroke_width > 0.0 && darker(self.stroke, self.stroke_opacity * self.opacity, page)
    }
}

/// A paint darker than the page by more than half a grey step of 8 bits, at an opacity
/// above 0 (a translucent paint over the page is still darker than the page).
fn darker(p: Paint, opacity: f64, page: f64) -> bool {
    match p {
        Paint::None => false,
        Paint::Grey(g) => opacity > 0.0 && g < page - 0.5 / 255.0,
    }
}

/// A paint's grey level (Rec. 709 luma of its sRGB values). Paints this reader cannot
/// see through — gradients and patterns (`url(…)`), `currentColor`, colour names it does
/// not know — count as black, so that nothing drawn is lost.
pub(super) fn paint(v: &str) -> Paint {
    let v = v.trim();
    let lower = v.to_ascii_lowercase();
    if lower == "none" || lower == "transparent" {
        return Paint::None;
    }
    let rgb = hex(&lower)
        .or_else(|| functional(&lower))
        .or_else(|| named(&lower));
    match rgb {
        Some(([r, g, b], a)) if a > 0.0 => Paint::Grey(0.2126 * r + 0.7152 * g + 0.0722 * b),
        Some(_) => Paint::None,
        None => Paint::Grey(0.0),
    }
}

/// `#rgb`, `#rgba`, `#rrggbb`, `#rrggbbaa` as sRGB in 0..1 and alpha.
fn hex(v: &str) -> Option<([f64; 3], f64)> {
    let h = v.strip_prefix('#')?;
    if !h.bytes().all(|c| c.is_ascii_hexdigit()) {
        return None;
    }
    let digit = |k: usize, n: usize| u32::from_str_radix(&h[k * n..k * n + n], 16).ok();
    let (n, max) = match h.len() {
        3 | 4 => (1, 15.0),
        6 | 8 => (2, 255.0),
        _ => return None,
    };
    let c = |k| digit(k, n).map(|d| d as f64 / max);
    let alpha = if h.len() % 4 == 0 { c(3)? } else { 1.0 };
    Some(([c(0)?, c(1)?, c(2)?], alpha))
}

/// `rgb(r, g, b)` / `rgba(r g b / a)` with numbers or percentages.
fn functional(v: &str) -> Option<([f64; 3], f64)> {
    let inner = v
        .strip_prefix("rgba(")
        .or_else(|| v.strip_prefix("rgb("))?
        .strip_suffix(')')?;
    let parts: Vec<&str> = inner
        .split(|c: char| c == ',' || c == '/' || c.is_ascii_whitespace())
        .filter(|p| !p.is_empty())
        .collect();
    let value = |p: &str, full: f64| -> Option<f64> {
        let (n, k) = number_prefix(p)?;
        let n = match &p[k..] {
            "%" => n / 100.0,
            "" => n / full,
            _ => return None,
        };
        Some(n.clamp(0.0, 1.0))
    };
    match parts[..] {
        [r, g, b] => Some(([value(r, 255.0)?, value(g, 255.0)?, value(b, 255.0)?], 1.0)),
        [r, g, b, a] => Some((
            [value(r, 255.0)?, value(g, 255.0)?, value(b, 255.0)?],
            value(a, 1.0)?,
        )),
        _ => None,
    }
}

/// The colour names drawings use most; others count as black (see [`paint`]).
fn named(v: &str) -> Option<([f64; 3], f64)> {
    let rgb: [u8; 3] = match v {
        "black" => [0, 0, 0],
        "white" => [255, 255, 255],
        "gray" | "grey" => [128, 128, 128],
        "darkgray" | "darkgrey" => [169, 169, 169],
        "lightgray" | "lightgrey" => [211, 211, 211],
        "silver" => [192, 192, 192],
        "whitesmoke" => [245, 245, 245],
        "gainsboro" => [220, 220, 220],
        "red" => [255, 0, 0],
        "green" => [0, 128, 0],
        "lime" => [0, 255, 0],
        "blue" => [0, 0, 255],
        "yellow" => [255, 255, 0],
        "orange" => [255, 165, 0],
        "navy" => [0, 0, 128],
        "ivory" => [255, 255, 240],
        "snow" => [255, 250, 250],
        "beige" => [245, 245, 220],
        _ => return None,
    };
    Some((rgb.map(|c| c as f64 / 255.0), 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paints_as_grey_levels() {
        assert_eq!(paint("none"), Paint::None);
        assert_eq!(paint("#FFF"), Paint::Grey(1.0));
        assert_eq!(paint("white"), Paint::Grey(1.0));
        assert_eq!(paint("#000000"), Paint::Grey(0.0));
        assert_eq!(paint("rgb(255, 255, 255)"), Paint::Grey(1.0));
        assert_eq!(paint("rgba(0,0,0,0)"), Paint::None);
        assert_eq!(paint("#ffffff00"), Paint::None);
        assert_eq!(paint("url(#gradient)"), Paint::Grey(0.0));
        let Paint::Grey(g) = paint("#dae8fc") else {
            panic!()
        };
        assert!(g > 0.85 && g < 1.0, "{g}");
        let page = 1.0;
        let mut s = Style::INITIAL;
        assert!(s.fill_blocks(page) && !s.stroke_blocks(page));
        s.fill = paint("#fff");
        assert!(!s.fill_blocks(page));
        s.fill = paint("#eee");
        assert!(s.fill_blocks(page) && !s.fill_blocks(0.5));
        s.stroke = paint("black");
        s.opacity = 0.0;
        assert!(!s.stroke_blocks(page));
    }
}
