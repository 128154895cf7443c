//! The share-link codec: a scene and its view settings in a compact, versioned URL hash
//! (`#v1.` + base64url of a zlib-deflated binary form). The decoder never panics on any input.
//!
//! The binary form (format v1) is a bit stream, most significant bit first:
//!
//! * flags: convexify, smooth, visibility = paper, search = modified, has margin, has vehicle,
//!   has scale, from image (1 bit each);
//! * the layer bitmask ([`Layers`], [`LAYER_COUNT`] bits, bit 0 first);
//! * detection parameters: k, C, r, Tb (presence bit + value), threshold (manual bit + 8 bits),
//!   polarity bit, raw bit;
//! * margin, the vehicle's six numbers, the scale: each as an exact decimal (exponent + integer
//!   mantissa, or the raw `f64` bits when no short decimal is exact), so 1.5 m stays 1.5 m;
//! * coordinates, quantised to [`QUANTUM_PX`] (0.01 px): first the coordinate unit (the greatest
//!   common divisor of all quantised values, so a map of whole pixels costs no hundredths), then
//!   width, height, start, goal, and the obstacles: count, then per obstacle its vertex count, two
//!   Exp-Golomb orders (x, y; chosen per obstacle to minimise its size) and the zigzag deltas of
//!   its vertices from the previous vertex in the stream;
//! * only when the scene has `y_up` or `units`: a 1 bit, the tag 010, y_up, has-units, and the units as a
//!   2-bit code (px, m, paper) or 0 and a UTF-8 label (Exp-Golomb length − 1, bytes). Links
//!   without it end in zero padding, which reads as neither.
//!
//! Format v2 (`#v2.`) is v1 followed by: a `bounded` bit, a has-holes bit and, when set, per
//! obstacle its hole count (Exp-Golomb order 0) and each hole ring coded as an obstacle is
//! (vertex count, orders, deltas continuing the same stream). The coordinate unit counts
//! the holes' coordinates too. The encoder writes v1 exactly as before when no obstacle has
//! holes and the scene is not bounded (so such links stay as they were), else v2; both
//! decode.
//!
//! Format v3 (`#v3.`) is v2 followed, before the presentation extension, by: a `map` bit
//! (the scene is a map, [`Scene::map`]), a has-`px_per_unit` bit and, when set, the number
//! as an exact decimal. The encoder writes v3 only when one of them is set, so every other
//! link stays v1 or v2 as before. A v3 link may end in the map extension (after the
//! presentation one): a ROS map's frame and the box of its known pixels (`frame.rs`);
//! links without it decode as before.
//!
//! Exp-Golomb codes (rather than byte varints) make every delta cost about twice its bit length
//! only in the worst case and its bit length plus a few bits typically; with deflate on top this
//! keeps 1,000 random vertices at 0.01 px under 6,000 characters.
//!
//! ```
//! use turnpath::geom::pt;
//! use turnpath::scene::link::{decode_link, encode_link, ViewSettings};
//! use turnpath::scene::Scene;
//!
//! let scene = Scene {
//!     width: 320.0, height: 240.0, start: pt(10.0, 10.0), goal: pt(300.0, 220.0),
//!     obstacles: vec![vec![pt(100.0, 100.0), pt(150.0, 100.25), pt(125.0, 160.0)].into()],
//!     bounded: false, convexify: true, margin: Some(4.5), vehicle: None, scale_m_per_px: None,
//!     visibility: Default::default(), search: Default::default(), smooth: false,
//!     frame: None, map: false, px_per_unit: None, known: None, units: None, y_up: false,
//! };
//! let link = encode_link(&scene, &ViewSettings::default());
//! assert!(link.starts_with("v1."));
//! let (back, view) = decode_link(&format!("#{link}")).unwrap();
//! assert_eq!(back, scene);
//! assert_eq!(view, ViewSettings::default());
//! assert!(decode_link("#v1.garbage").is_err());
//! ```

use serde::{Deserialize, Serialize};

use crate::detect::{DetectOptions, Polarity, ThresholdMode};
use crate::geom::{pt, Point, Polygon};
use crate::scene::{Scene, SearchMethod, VisibilityMethod};
use crate::stages::margin::Vehicle;
use crate::Error;

mod bits;
mod frame;
mod text;
mod view;
#[cfg(test)]
mod tests;

use bits::*;
use frame::*;
use text::*;
use view::*;
pub use view::{Layers, ViewSettings, LAYER_COUNT};

/// The text every format-v1 link starts with (after an optional `#`).
pub const LINK_PREFIX: &str = "v1.";
/// The text a format-v2 link (one that carries holes or `bounded`) starts with.
pub const LINK_PREFIX_V2: &str = "v2.";
/// The text a format-v3 link (a map, or one with `px_per_unit`) starts with.
pub const LINK_PREFIX_V3: &str = "v3.";
/// The newest format version this build writes and reads (it reads every older one).
pub const LINK_VERSION: u32 = 3;
/// Longest link text accepted (bytes, before percent-decoding).
pub const MAX_LINK_BYTES: usize = 100_000;
/// Largest inflated binary form accepted: caps deflate bombs. A map at every limit below
/// needs well under this.
pub const MAX_INFLATED_BYTES: usize = 1 << 20;
/// Most obstacles a shared map may have.
pub const MAX_OBSTACLES: usize = 2_000;
/// Most vertices a shared map may have, over all obstacles.
pub const MAX_VERTICES: usize = 10_000;
/// Most vertices one obstacle may have.
pub const MAX_VERTICES_PER_OBSTACLE: usize = 10_000;
/// Largest coordinate magnitude a link may carry (pixels): the planner's own range.
pub use crate::limits::MAX_COORDINATE_PX;
/// Coordinates are quantised to this many pixels.
pub const QUANTUM_PX: f64 = 0.01;
/// 1 / [`QUANTUM_PX`]: dividing by an exact 100 makes 12345 quanta read back as the `f64`
/// nearest 123.45.
const QUANTA_PER_PX: f64 = 100.0;
// ---- limits -----------------------------------------------------------------------------

/// Whether `scene` fits the limits every decoded link is held to (counts and coordinate
/// range); the wasm encoder checks this so that no one shares a link that will not open.
pub fn check_limits(scene: &Scene) -> Result<(), Error> {
    check_counts(scene.obstacles.iter().map(Polygon::vertex_count))?;
    let coords = [
        scene.width,
        scene.height,
        scene.start.x,
        scene.start.y,
        scene.goal.x,
        scene.goal.y,
    ];
    let all = coords.into_iter().chain(
        (scene.obstacles.iter().flat_map(Polygon::rings))
            .flatten()
            .flat_map(|p| [p.x, p.y]),
    );
    for v in all {
        if !v.is_finite() || v.abs() > MAX_COORDINATE_PX {
            return Err(coordinate_out_of_range());
        }
    }
    Ok(())
}

/// Whether obstacles of these vertex counts (each obstacle's, its holes included) fit the
/// link's count limits: [`check_limits`]' first checks, which the page asks before it
/// writes a big map's JSON only to have the encoder refuse it.
pub fn check_counts(vertex_counts: impl ExactSizeIterator<Item = usize>) -> Result<(), Error> {
    if vertex_counts.len() > MAX_OBSTACLES {
        return Err(too_many_obstacles(vertex_counts.len()));
    }
    let mut total = 0usize;
    for rings in vertex_counts {
        if rings > MAX_VERTICES_PER_OBSTACLE {
            return Err(too_many_in_one(rings));
        }
        total += rings;
    }
    if total > MAX_VERTICES {
        return Err(too_many_vertices(total));
    }
    Ok(())
}

fn too_many_obstacles(n: usize) -> Error {
    Error::BadLink(format!(
        "the map has {n} obstacles; a shared map may have at most {MAX_OBSTACLES}"
    ))
}

fn too_many_in_one(n: usize) -> Error {
    Error::BadLink(format!(
        "one obstacle has {n} vertices; a shared map allows at most {MAX_VERTICES_PER_OBSTACLE} per obstacle"
    ))
}

fn too_many_vertices(n: usize) -> Error {
    Error::BadLink(format!(
        "the map has {n} vertices or more; a shared map may have at most {MAX_VERTICES} in all"
    ))
}

fn coordinate_out_of_range() -> Error {
    Error::BadLink(format!(
        "a coordinate is not a number or beyond ±{MAX_COORDINATE_PX} px"
    ))
}

fn damaged() -> Error {
    Error::BadLink("the link is damaged or incomplete (was it cut off when it was copied?)".into())
}

// ---- encode -------------------------------------------------------------------------------

fn quantise(x: f64) -> i64 {
    // Saturating cast (NaN → 0); scenes over the limits are refused by check_limits.
    (x * QUANTA_PER_PX).round() as i64
}

fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// The scene as a share link (`v1.…`, without the `#`), carrying `view` too. Coordinates
/// are quantised to [`QUANTUM_PX`]; every other number is kept exactly. A scene beyond
/// [`check_limits`] still encodes, but [`decode_link`] will refuse the link.
pub fn encode_link(scene: &Scene, view: &ViewSettings) -> String {
    let mut w = BitWriter::default();
    let flags = [
        scene.convexify,
        scene.smooth,
        scene.visibility == VisibilityMethod::Paper,
        scene.search == SearchMethod::Modified,
        scene.margin.is_some(),
        scene.vehicle.is_some(),
        scene.scale_m_per_px.is_some(),
        view.from_image,
    ];
    for f in flags {
        w.bit(f);
    }
    w.bits((view.layers.0 & Layers::ALL) as u128, LAYER_COUNT);

    let d = &view.detect;
    w.exp_golomb(d.k as u64, 2);
    w.decimal(d.c);
    w.exp_golomb(d.radius as u64, 2);
    w.bit(d.tb.is_some());
    if let Some(tb) = d.tb {
        w.exp_golomb(tb as u64, 6);
    }
    match d.threshold {
        ThresholdMode::Otsu => w.bit(false),
        ThresholdMode::Manual(t) => {
            w.bit(true);
            w.bits(t as u128, 8);
        }
    }
    w.bit(d.polarity == Polarity::Light);
    w.bit(d.raw);

    if let Some(m) = scene.margin {
        w.decimal(m);
    }
    if let Some(v) = &scene.vehicle {
        for x in [
            v.wheelbase_m,
            v.tread_m,
            v.max_steer_deg,
            v.length_m,
            v.width_m,
            v.turn_angle_deg,
        ] {
            w.decimal(x);
        }
    }
    if let Some(s) = scene.scale_m_per_px {
        w.decimal(s);
    }

    let head = [
        scene.width,
        scene.height,
        scene.start.x,
        scene.start.y,
        scene.goal.x,
        scene.goal.y,
    ];
    let head: Vec<i64> = head.iter().map(|&x| quantise(x)).collect();
    let q = |p: &Vec<Point>| -> Vec<[i64; 2]> {
        p.iter().map(|v| [quantise(v.x), quantise(v.y)]).collect()
    };
    // Each obstacle's rings quantised, exterior first.
    let polys: Vec<Vec<Vec<[i64; 2]>>> = (scene.obstacles.iter())
        .map(|o| o.rings().map(q).collect())
        .collect();
    let v3 = scene.map || scene.px_per_unit.is_some() || has_map_extension(scene);
    let v2 = v3 || scene.has_holes() || scene.bounded;
    let unit = head
        .iter()
        .chain(polys.iter().flatten().flatten().flatten())
        .fold(0u64, |g, &v| gcd(g, v.unsigned_abs()))
        .max(1);
    let unit_i = i64::try_from(unit).unwrap_or(1);
    w.exp_golomb(unit - 1, 0);
    for &v in &head {
        w.signed(v / unit_i, 10);
    }

    w.exp_golomb(polys.len() as u64, 2);
    let mut prev = [0i64; 2];
    // The format: every exterior, then (v2) each obstacle's holes.
    for rings in &polys {
        write_ring(&mut w, &rings[0], unit_i, &mut prev);
    }
    if v2 {
        w.bit(scene.bounded);
        w.bit(scene.has_holes());
        if scene.has_holes() {
            for rings in &polys {
                w.exp_golomb(rings.len() as u64 - 1, 0);
                for h in &rings[1..] {
                    write_ring(&mut w, h, unit_i, &mut prev);
                }
            }
        }
    }
    if v3 {
        w.bit(scene.map);
        w.bit(scene.px_per_unit.is_some());
        if let Some(k) = scene.px_per_unit {
            w.decimal(k);
        }
    }

    // Presentation extension: written only when set, so links of other maps stay as they
    // were; old links end in zero padding, which reads as "none".
    let presentation = scene.y_up || scene.units.is_some();
    if !presentation && has_map_extension(scene) {
        w.bit(false); // no presentation extension; the map extension follows
    }
    if presentation {
        w.bit(true);
        w.bits(PRESENTATION_TAG as u128, 3);
        w.bit(scene.y_up);
        w.bit(scene.units.is_some());
        if let Some(u) = &scene.units {
            match UNIT_CODES.iter().position(|c| *c == u.as_str()) {
                Some(i) => w.bits(i as u128 + 1, 2),
                None => {
                    w.bits(0, 2);
                    w.exp_golomb(u.len() as u64 - 1, 2);
                    for &b in u.as_bytes() {
                        w.bits(b as u128, 8);
                    }
                }
            }
        }
    }

    if has_map_extension(scene) {
        write_map_extension(&mut w, scene);
    }

    let packed = miniz_oxide::deflate::compress_to_vec_zlib(&w.bytes, 10);
    let prefix = if v3 {
        LINK_PREFIX_V3
    } else if v2 {
        LINK_PREFIX_V2
    } else {
        LINK_PREFIX
    };
    format!("{prefix}{}", base64url_encode(&packed))
}

/// One ring: vertex count, the two Exp-Golomb orders, the zigzag deltas from `prev`.
fn write_ring(w: &mut BitWriter, poly: &[[i64; 2]], unit_i: i64, prev: &mut [i64; 2]) {
    w.exp_golomb(poly.len() as u64, 2);
    let mut deltas = Vec::with_capacity(poly.len());
    for v in poly {
        let here = [v[0] / unit_i, v[1] / unit_i];
        deltas.push([
            zigzag(here[0].wrapping_sub(prev[0])),
            zigzag(here[1].wrapping_sub(prev[1])),
        ]);
        *prev = here;
    }
    let kx = best_order(deltas.iter().map(|d| d[0]));
    let ky = best_order(deltas.iter().map(|d| d[1]));
    w.bits(kx as u128, 6);
    w.bits(ky as u128, 6);
    for d in &deltas {
        w.exp_golomb(d[0], kx);
        w.exp_golomb(d[1], ky);
    }
}

/// The 3 bits after the extension's 1 bit: anything else after the map is extra data.
const PRESENTATION_TAG: u8 = 0b010;

/// Units with a 2-bit code in links (code = index + 1; 0 = a label follows).
const UNIT_CODES: [&str; 3] = ["px", "m", "paper"];

/// The optional presentation extension after the obstacles: `units` and `y_up`.
fn read_presentation(r: &mut BitReader) -> Result<(Option<String>, bool), Error> {
    if r.pos >= r.bytes.len() * 8 || !r.bit()? {
        return Ok((None, false));
    }
    if r.bits(3).ok() != Some(PRESENTATION_TAG as u128) {
        return Err(Error::BadLink(
            "the link has extra data after the map".into(),
        ));
    }
    let y_up = r.bit()?;
    if !r.bit()? {
        return Ok((None, y_up));
    }
    let code = r.bits(2)? as usize;
    let units = match code.checked_sub(1) {
        Some(i) => UNIT_CODES[i.min(UNIT_CODES.len() - 1)].to_string(),
        None => {
            let n = r.exp_golomb(2)? + 1;
            if n > 4 * crate::scene::MAX_UNITS_LABEL as u64 {
                return Err(damaged());
            }
            let bytes = (0..n)
                .map(|_| r.bits(8).map(|b| b as u8))
                .collect::<Result<Vec<u8>, Error>>()?;
            let s = String::from_utf8(bytes).map_err(|_| damaged())?;
            crate::scene::validate_units(&s).map_err(|_| damaged())?;
            s
        }
    };
    Ok((Some(units), y_up))
}

// ---- decode -------------------------------------------------------------------------------

/// Read a share link: `v1.…`, `v2.…` or `v3.…`, with or without a leading `#`, percent-encoded or not.
/// Anything else — a wrong or future version, truncation, garbage, more than
/// [`MAX_LINK_BYTES`], bad percent-encoding or UTF-8, an inflate bomb, counts over the
/// limits, a map that [`Scene::validate`] refuses — is an [`Error::BadLink`] whose message
/// says what is wrong.
pub fn decode_link(text: &str) -> Result<(Scene, ViewSettings), Error> {
    if text.len() > MAX_LINK_BYTES {
        return Err(Error::BadLink(format!(
            "it is {} KB long; links longer than {} KB are refused",
            text.len().div_ceil(1000),
            MAX_LINK_BYTES / 1000
        )));
    }
    let text = text.trim();
    let text = text.strip_prefix('#').unwrap_or(text);
    let decoded;
    let text = if text.contains('%') {
        decoded = percent_decode(text)?;
        decoded.as_str()
    } else {
        text
    };
    if text.is_empty() {
        return Err(Error::BadLink(
            "the link has no map in it (nothing after #)".into(),
        ));
    }
    let (version, payload) = strip_version(text)?;
    let packed = base64url_decode(payload)?;
    let body = miniz_oxide::inflate::decompress_to_vec_zlib_with_limit(&packed, MAX_INFLATED_BYTES)
        .map_err(|e| match e.status {
            miniz_oxide::inflate::TINFLStatus::HasMoreOutput => Error::BadLink(format!(
                "it expands to more than {} KB, more than any map turnpath makes",
                MAX_INFLATED_BYTES / 1024
            )),
            _ => damaged(),
        })?;
    let (scene, view) = read_body(&body, version)?;
    // The same checks as a scene read from JSON (finite, ≥ 3 distinct vertices, vehicle).
    scene
        .validate()
        .map_err(|e| Error::BadLink(format!("the map in it is not valid ({e})")))?;
    Ok((scene, view))
}

fn read_body(body: &[u8], version: u32) -> Result<(Scene, ViewSettings), Error> {
    let mut r = BitReader {
        bytes: body,
        pos: 0,
    };
    let convexify = r.flag()?;
    let smooth = r.flag()?;
    let visibility = if r.flag()? {
        VisibilityMethod::Paper
    } else {
        VisibilityMethod::Exact
    };
    let search = if r.flag()? {
        SearchMethod::Modified
    } else {
        SearchMethod::Dijkstra
    };
    let has_margin = r.flag()?;
    let has_vehicle = r.flag()?;
    let has_scale = r.flag()?;
    let from_image = r.flag()?;
    let layers = Layers(r.bits(LAYER_COUNT)? as u16);

    let k = r.usize(2, usize::MAX, "the k-cosine step k")?;
    let c = r.decimal()?;
    let radius = r.usize(2, usize::MAX, "the suppression radius")?;
    let tb = if r.flag()? {
        Some(r.usize(6, u32::MAX as usize, "the noise threshold Tb")?)
    } else {
        None
    };
    let threshold = if r.flag()? {
        ThresholdMode::Manual(r.bits(8)? as u8)
    } else {
        ThresholdMode::Otsu
    };
    let polarity = if r.flag()? {
        Polarity::Light
    } else {
        Polarity::Dark
    };
    let raw = r.flag()?;
    let detect = DetectOptions {
        k,
        c,
        radius,
        tb,
        threshold,
        polarity,
        raw,
        ..DetectOptions::default()
    };
    // The ranges are DetectOptions::validate's, as for scene JSON and the CLI.
    check_detect(&detect).map_err(|(name, m)| Error::BadLink(format!("{name} {m}")))?;

    let margin = if has_margin { Some(r.decimal()?) } else { None };
    let vehicle = if has_vehicle {
        Some(Vehicle {
            wheelbase_m: r.decimal()?,
            tread_m: r.decimal()?,
            max_steer_deg: r.decimal()?,
            length_m: r.decimal()?,
            width_m: r.decimal()?,
            turn_angle_deg: r.decimal()?,
        })
    } else {
        None
    };
    let scale_m_per_px = if has_scale { Some(r.decimal()?) } else { None };

    let max_q = (MAX_COORDINATE_PX * QUANTA_PER_PX) as i64;
    let unit = r.exp_golomb(0)?;
    let unit = i64::try_from(unit)
        .ok()
        .and_then(|u| u.checked_add(1))
        .filter(|&u| u <= max_q);
    let unit = unit.ok_or_else(coordinate_out_of_range)?;
    // A quantised coordinate in units → pixels, refusing anything beyond the range.
    let coord = |units: i64| -> Result<f64, Error> {
        match units.checked_mul(unit) {
            Some(q) if q.unsigned_abs() <= max_q as u64 => Ok(q as f64 / QUANTA_PER_PX),
            _ => Err(coordinate_out_of_range()),
        }
    };
    let mut head = [0.0; 6];
    for h in &mut head {
        *h = coord(r.signed(10)?)?;
    }
    let [width, height, sx, sy, gx, gy] = head;

    let count = r.exp_golomb(2)?;
    if count > MAX_OBSTACLES as u64 {
        return Err(too_many_obstacles(count.try_into().unwrap_or(usize::MAX)));
    }
    let mut obstacles: Vec<Polygon> = Vec::with_capacity(count as usize);
    let mut total = 0usize;
    let mut prev = [0i64; 2];
    for _ in 0..count {
        obstacles.push(read_ring(&mut r, &coord, &mut total, &mut prev)?.into());
    }
    let bounded = read_v2_tail(
        &mut r,
        version,
        &mut obstacles,
        &coord,
        &mut total,
        &mut prev,
    )?;
    let (mut map, mut px_per_unit) = (false, None);
    if version >= 3 {
        map = r.flag()?;
        if r.flag()? {
            px_per_unit = Some(r.decimal()?);
        }
    }
    let (units, y_up) = read_presentation(&mut r)?;
    let (frame, known) = read_map_extension(&mut r)?;
    r.finish()?;

    let scene = Scene {
        width,
        height,
        start: pt(sx, sy),
        goal: pt(gx, gy),
        obstacles,
        bounded,
        convexify,
        margin,
        vehicle,
        scale_m_per_px,
        visibility,
        search,
        smooth,
        frame,
        map,
        px_per_unit,
        known,
        units,
        y_up,
    };
    Ok((
        scene,
        ViewSettings {
            layers,
            detect,
            from_image,
        },
    ))
}

/// Format v2's part after the obstacles: the `bounded` bit and each obstacle's holes
/// (none before v2), read into `obstacles`.
fn read_v2_tail(
    r: &mut BitReader,
    version: u32,
    obstacles: &mut [Polygon],
    coord: &dyn Fn(i64) -> Result<f64, Error>,
    total: &mut usize,
    prev: &mut [i64; 2],
) -> Result<bool, Error> {
    if version < 2 {
        return Ok(false);
    }
    let bounded = r.flag()?;
    if r.flag()? {
        for o in obstacles {
            // Each hole has ≥ 3 vertices, so the vertex limit bounds the count.
            let h = r.usize(0, MAX_VERTICES / 3, "the holes of one obstacle")?;
            o.interiors.reserve_exact(h);
            for _ in 0..h {
                o.interiors.push(read_ring(r, coord, total, prev)?);
            }
        }
    }
    Ok(bounded)
}

/// One ring as [`write_ring`] wrote it, counting its vertices into `total`.
fn read_ring(
    r: &mut BitReader,
    coord: &dyn Fn(i64) -> Result<f64, Error>,
    total: &mut usize,
    prev: &mut [i64; 2],
) -> Result<Vec<Point>, Error> {
    let n = r.exp_golomb(2)?;
    if n > MAX_VERTICES_PER_OBSTACLE as u64 {
        return Err(too_many_in_one(n.try_into().unwrap_or(usize::MAX)));
    }
    let n = n as usize;
    *total += n;
    if *total > MAX_VERTICES {
        return Err(too_many_vertices(*total));
    }
    let kx = r.bits(6)? as u32;
    let ky = r.bits(6)? as u32;
    if kx > 63 || ky > 63 {
        return Err(damaged());
    }
    let mut poly: Vec<Point> = Vec::with_capacity(n);
    for _ in 0..n {
        let dx = unzigzag(r.exp_golomb(kx)?);
        let dy = unzigzag(r.exp_golomb(ky)?);
        // Wrapping, as the encoder: out-of-range results are refused by `coord`.
        *prev = [prev[0].wrapping_add(dx), prev[1].wrapping_add(dy)];
        poly.push(pt(coord(prev[0])?, coord(prev[1])?));
    }
    Ok(poly)
}
