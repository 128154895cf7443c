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
//!   its vertices from the previous vertex in the stream.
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
//!     obstacles: vec![vec![pt(100.0, 100.0), pt(150.0, 100.25), pt(125.0, 160.0)]],
//!     convexify: true, margin: Some(4.5), vehicle: None, scale_m_per_px: None,
//!     visibility: Default::default(), search: Default::default(), smooth: false,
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
use crate::geom::{pt, Point};
use crate::scene::{Scene, SearchMethod, VisibilityMethod};
use crate::stages::margin::Vehicle;
use crate::Error;

/// The text every format-v1 link starts with (after an optional `#`).
pub const LINK_PREFIX: &str = "v1.";
/// The format version this build writes and reads.
pub const LINK_VERSION: u32 = 1;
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
/// Largest coordinate magnitude a link may carry (pixels).
pub const MAX_COORDINATE_PX: f64 = 1_000_000.0;
/// Largest k-cosine step k and suppression radius r a link may carry.
pub const MAX_DETECT_STEP: usize = 1_000;
/// Coordinates are quantised to this many pixels.
pub const QUANTUM_PX: f64 = 0.01;
/// 1 / [`QUANTUM_PX`]: dividing by an exact 100 makes 12345 quanta read back as the `f64`
/// nearest 123.45.
const QUANTA_PER_PX: f64 = 100.0;
/// Number of layer bits in the format.
pub const LAYER_COUNT: u32 = 11;

/// Which layers are drawn: a bitmask, bit order as the constants (bit 0 = image).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Layers(pub u16);

impl Layers {
    pub const IMAGE: u16 = 1 << 0;
    pub const BINARY: u16 = 1 << 1;
    pub const EDGES: u16 = 1 << 2;
    pub const BOUNDARIES: u16 = 1 << 3;
    pub const TURNING_POINTS: u16 = 1 << 4;
    pub const OBSTACLES: u16 = 1 << 5;
    pub const MARGIN: u16 = 1 << 6;
    pub const VISIBILITY: u16 = 1 << 7;
    pub const FORBIDDEN: u16 = 1 << 8;
    pub const PATH: u16 = 1 << 9;
    pub const LABELS: u16 = 1 << 10;
    /// Every defined bit.
    pub const ALL: u16 = (1 << LAYER_COUNT) - 1;

    /// Whether `bit` (one of the constants) is on.
    pub fn has(self, bit: u16) -> bool {
        self.0 & bit != 0
    }

    /// The same mask with `bit` turned on or off.
    pub fn with(self, bit: u16, on: bool) -> Layers {
        if on {
            Layers(self.0 | bit)
        } else {
            Layers(self.0 & !bit)
        }
    }
}

impl Default for Layers {
    /// Image, turning points, obstacles, safety margin, visibility graph and path.
    fn default() -> Self {
        Layers(
            Layers::IMAGE
                | Layers::TURNING_POINTS
                | Layers::OBSTACLES
                | Layers::MARGIN
                | Layers::VISIBILITY
                | Layers::PATH,
        )
    }
}

/// The UI state a link carries beside the scene.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ViewSettings {
    pub layers: Layers,
    /// Detection parameters (used again when the user re-detects from an image).
    pub detect: DetectOptions,
    /// The obstacles were detected from an uploaded image (the link carries the polygons only).
    pub from_image: bool,
}

// ---- ViewSettings JSON (the wasm boundary) ----------------------------------------------

#[derive(Serialize, Deserialize)]
#[serde(default, rename_all = "camelCase")]
struct LayersJson {
    image: bool,
    binary: bool,
    edges: bool,
    boundaries: bool,
    turning_points: bool,
    obstacles: bool,
    margin: bool,
    visibility: bool,
    forbidden: bool,
    path: bool,
    labels: bool,
}

/// (JSON key, bit), in bit order.
const LAYER_KEYS: [(&str, u16); LAYER_COUNT as usize] = [
    ("image", Layers::IMAGE),
    ("binary", Layers::BINARY),
    ("edges", Layers::EDGES),
    ("boundaries", Layers::BOUNDARIES),
    ("turningPoints", Layers::TURNING_POINTS),
    ("obstacles", Layers::OBSTACLES),
    ("margin", Layers::MARGIN),
    ("visibility", Layers::VISIBILITY),
    ("forbidden", Layers::FORBIDDEN),
    ("path", Layers::PATH),
    ("labels", Layers::LABELS),
];

impl From<Layers> for LayersJson {
    fn from(l: Layers) -> Self {
        LayersJson {
            image: l.has(Layers::IMAGE),
            binary: l.has(Layers::BINARY),
            edges: l.has(Layers::EDGES),
            boundaries: l.has(Layers::BOUNDARIES),
            turning_points: l.has(Layers::TURNING_POINTS),
            obstacles: l.has(Layers::OBSTACLES),
            margin: l.has(Layers::MARGIN),
            visibility: l.has(Layers::VISIBILITY),
            forbidden: l.has(Layers::FORBIDDEN),
            path: l.has(Layers::PATH),
            labels: l.has(Layers::LABELS),
        }
    }
}

impl From<LayersJson> for Layers {
    fn from(j: LayersJson) -> Self {
        let on = [
            j.image,
            j.binary,
            j.edges,
            j.boundaries,
            j.turning_points,
            j.obstacles,
            j.margin,
            j.visibility,
            j.forbidden,
            j.path,
            j.labels,
        ];
        LAYER_KEYS
            .iter()
            .zip(on)
            .fold(Layers(0), |acc, (&(_, bit), on)| acc.with(bit, on))
    }
}

impl Default for LayersJson {
    fn default() -> Self {
        Layers::default().into()
    }
}

#[derive(Serialize, Deserialize)]
#[serde(untagged)]
enum ThresholdJson {
    Manual(u8),
    Named(String),
}

#[derive(Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
enum PolarityJson {
    Dark,
    Light,
}

#[derive(Serialize, Deserialize)]
#[serde(default)]
struct DetectJson {
    k: usize,
    c: f64,
    radius: usize,
    tb: Option<usize>,
    threshold: ThresholdJson,
    obstacles: PolarityJson,
    raw: bool,
}

impl From<&DetectOptions> for DetectJson {
    fn from(d: &DetectOptions) -> Self {
        DetectJson {
            k: d.k,
            c: d.c,
            radius: d.radius,
            tb: d.tb,
            threshold: match d.threshold {
                ThresholdMode::Otsu => ThresholdJson::Named("otsu".into()),
                ThresholdMode::Manual(t) => ThresholdJson::Manual(t),
            },
            obstacles: match d.polarity {
                Polarity::Dark => PolarityJson::Dark,
                Polarity::Light => PolarityJson::Light,
            },
            raw: d.raw,
        }
    }
}

impl Default for DetectJson {
    fn default() -> Self {
        (&DetectOptions::default()).into()
    }
}

#[derive(Serialize, Deserialize, Default)]
#[serde(default, rename_all = "camelCase")]
struct ViewJson {
    layers: LayersJson,
    detect: DetectJson,
    from_image: bool,
}

fn bad_option(name: &str, message: impl Into<String>) -> Error {
    Error::BadOption {
        name: name.into(),
        message: message.into(),
    }
}

impl ViewSettings {
    /// Parse the UI JSON: `{"layers":{"image":true,…,"labels":false},"detect":{"k":4,"c":1,
    /// "radius":6,"tb":null,"threshold":"otsu"|N,"obstacles":"dark"|"light","raw":false},
    /// "fromImage":false}`. Missing keys take their defaults; unknown keys are ignored.
    /// Layer keys, in bit order: image, binary, edges, boundaries, turningPoints, obstacles,
    /// margin, visibility, forbidden, path, labels.
    pub fn from_json(text: &str) -> Result<ViewSettings, Error> {
        let j: ViewJson = serde_json::from_str(text)
            .map_err(|e| bad_option("ui", format!("not valid view settings JSON: {e}")))?;
        let threshold = match j.detect.threshold {
            ThresholdJson::Manual(t) => ThresholdMode::Manual(t),
            ThresholdJson::Named(s) if s == "otsu" => ThresholdMode::Otsu,
            ThresholdJson::Named(s) => {
                return Err(bad_option(
                    "detect.threshold",
                    format!("\"{s}\" is neither \"otsu\" nor a number 0–255"),
                ))
            }
        };
        let detect = DetectOptions {
            k: j.detect.k,
            c: j.detect.c,
            radius: j.detect.radius,
            tb: j.detect.tb,
            threshold,
            polarity: match j.detect.obstacles {
                PolarityJson::Dark => Polarity::Dark,
                PolarityJson::Light => Polarity::Light,
            },
            raw: j.detect.raw,
        };
        check_detect(&detect).map_err(|(name, message)| bad_option(name, message))?;
        Ok(ViewSettings {
            layers: j.layers.into(),
            detect,
            from_image: j.from_image,
        })
    }

    /// The JSON form read by [`ViewSettings::from_json`].
    pub fn to_json(&self) -> String {
        let j = ViewJson {
            layers: self.layers.into(),
            detect: (&self.detect).into(),
            from_image: self.from_image,
        };
        // Serialising plain structs of bools, numbers and strings cannot fail (serde_json
        // writes a non-finite number as null).
        serde_json::to_string(&j).unwrap_or_default()
    }
}

/// Range checks shared by the JSON reader and the link decoder: (field, message).
fn check_detect(d: &DetectOptions) -> Result<(), (&'static str, String)> {
    if d.k == 0 || d.k > MAX_DETECT_STEP {
        return Err((
            "detect.k",
            format!("k is {}; it must be 1–{MAX_DETECT_STEP}", d.k),
        ));
    }
    if d.radius > MAX_DETECT_STEP {
        return Err((
            "detect.radius",
            format!(
                "the radius is {}; it must be at most {MAX_DETECT_STEP}",
                d.radius
            ),
        ));
    }
    if !d.c.is_finite() || d.c <= 0.0 {
        return Err((
            "detect.c",
            format!("C is {}; it must be a positive number", d.c),
        ));
    }
    if let Some(tb) = d.tb {
        if tb > u32::MAX as usize {
            return Err((
                "detect.tb",
                format!("Tb is {tb}; it must be at most {}", u32::MAX),
            ));
        }
    }
    Ok(())
}

// ---- limits -----------------------------------------------------------------------------

/// Whether `scene` fits the limits every decoded link is held to (counts and coordinate
/// range); the wasm encoder checks this so that no one shares a link that will not open.
pub fn check_limits(scene: &Scene) -> Result<(), Error> {
    if scene.obstacles.len() > MAX_OBSTACLES {
        return Err(too_many_obstacles(scene.obstacles.len()));
    }
    let mut total = 0usize;
    for poly in &scene.obstacles {
        if poly.len() > MAX_VERTICES_PER_OBSTACLE {
            return Err(too_many_in_one(poly.len()));
        }
        total += poly.len();
    }
    if total > MAX_VERTICES {
        return Err(too_many_vertices(total));
    }
    let coords = [
        scene.width,
        scene.height,
        scene.start.x,
        scene.start.y,
        scene.goal.x,
        scene.goal.y,
    ];
    let all = coords
        .into_iter()
        .chain(scene.obstacles.iter().flatten().flat_map(|p| [p.x, p.y]));
    for v in all {
        if !v.is_finite() || v.abs() > MAX_COORDINATE_PX {
            return Err(coordinate_out_of_range());
        }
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

// ---- bit stream ---------------------------------------------------------------------------

#[derive(Default)]
struct BitWriter {
    bytes: Vec<u8>,
    /// Bits used in the last byte (0 = start a new byte).
    used: u32,
}

impl BitWriter {
    fn bit(&mut self, on: bool) {
        if self.used == 0 {
            self.bytes.push(0);
        }
        if on {
            if let Some(last) = self.bytes.last_mut() {
                *last |= 0x80 >> self.used;
            }
        }
        self.used = (self.used + 1) % 8;
    }

    /// The low `count` bits of `value`, most significant first.
    fn bits(&mut self, value: u128, count: u32) {
        for i in (0..count.min(128)).rev() {
            self.bit((value >> i) & 1 == 1);
        }
    }

    /// Exp-Golomb code of order `k` (k ≤ 63).
    fn exp_golomb(&mut self, value: u64, k: u32) {
        let w = value as u128 + (1u128 << k);
        let n = 128 - w.leading_zeros();
        for _ in 0..(n - 1 - k) {
            self.bit(false);
        }
        self.bits(w, n);
    }

    fn signed(&mut self, value: i64, k: u32) {
        self.exp_golomb(zigzag(value), k);
    }

    /// An `f64` exactly: a short decimal when one is exact, else its raw bits.
    fn decimal(&mut self, x: f64) {
        match short_decimal(x) {
            Some((e, m)) => {
                self.bits(e as u128, 4);
                self.signed(m, 4);
            }
            None => {
                self.bits(RAW_F64 as u128, 4);
                self.bits(x.to_bits() as u128, 64);
            }
        }
    }
}

/// The exponent code that marks a raw `f64`.
const RAW_F64: u32 = 15;
const POW10: [f64; 15] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14,
];
/// Mantissas stay exactly representable in an `f64`.
const MAX_MANTISSA: f64 = 9_007_199_254_740_992.0; // 2^53

/// (e, m) with m / 10^e == x exactly, for the smallest e ≤ 14, if any.
fn short_decimal(x: f64) -> Option<(u32, i64)> {
    if !x.is_finite() {
        return None;
    }
    for (e, p) in POW10.iter().enumerate() {
        let m = (x * p).round();
        if m.abs() < MAX_MANTISSA && m / p == x {
            return Some((e as u32, m as i64));
        }
    }
    None
}

fn zigzag(v: i64) -> u64 {
    ((v << 1) ^ (v >> 63)) as u64
}

fn unzigzag(u: u64) -> i64 {
    ((u >> 1) as i64) ^ -((u & 1) as i64)
}

/// Bits of an Exp-Golomb code of order k for `value`.
fn exp_golomb_len(value: u64, k: u32) -> u64 {
    let w = value as u128 + (1u128 << k);
    let n = (128 - w.leading_zeros()) as u64;
    2 * n - 1 - k as u64
}

/// The order in 0..=40 that codes `values` in the fewest bits.
fn best_order(values: impl Iterator<Item = u64> + Clone) -> u32 {
    (0..=40u32)
        .min_by_key(|&k| values.clone().map(|v| exp_golomb_len(v, k)).sum::<u64>())
        .unwrap_or(0)
}

struct BitReader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl BitReader<'_> {
    fn bit(&mut self) -> Result<bool, Error> {
        let byte = self.bytes.get(self.pos / 8).ok_or_else(damaged)?;
        let on = byte & (0x80 >> (self.pos % 8)) != 0;
        self.pos += 1;
        Ok(on)
    }

    fn bits(&mut self, count: u32) -> Result<u128, Error> {
        let mut v = 0u128;
        for _ in 0..count.min(128) {
            v = (v << 1) | self.bit()? as u128;
        }
        Ok(v)
    }

    fn flag(&mut self) -> Result<bool, Error> {
        self.bit()
    }

    fn exp_golomb(&mut self, k: u32) -> Result<u64, Error> {
        let mut zeros = 0u32;
        while !self.bit()? {
            zeros += 1;
            if zeros > 64 {
                return Err(damaged());
            }
        }
        // The leading 1 is read; n = zeros + 1 + k bits in all.
        let rest = zeros + k;
        let w = (1u128 << rest) | self.bits(rest)?;
        let v = w - (1u128 << k);
        u64::try_from(v).map_err(|_| damaged())
    }

    fn signed(&mut self, k: u32) -> Result<i64, Error> {
        Ok(unzigzag(self.exp_golomb(k)?))
    }

    fn usize(&mut self, k: u32, max: usize, what: &str) -> Result<usize, Error> {
        let v = self.exp_golomb(k)?;
        match usize::try_from(v) {
            Ok(v) if v <= max => Ok(v),
            _ => Err(Error::BadLink(format!(
                "{what} is {v}; it must be at most {max}"
            ))),
        }
    }

    fn decimal(&mut self) -> Result<f64, Error> {
        let e = self.bits(4)? as u32;
        let x = if e == RAW_F64 {
            f64::from_bits(self.bits(64)? as u64)
        } else {
            let m = self.signed(4)?;
            let p = POW10.get(e as usize).ok_or_else(damaged)?;
            if (m as f64).abs() >= MAX_MANTISSA {
                return Err(damaged());
            }
            m as f64 / p
        };
        if x.is_finite() {
            Ok(x)
        } else {
            Err(Error::BadLink("a number in the link is not finite".into()))
        }
    }

    /// After the last field only zero padding to the byte boundary may remain.
    fn finish(&mut self) -> Result<(), Error> {
        let total = self.bytes.len() * 8;
        if total - self.pos.min(total) >= 8 {
            return Err(Error::BadLink(
                "the link has extra data after the map".into(),
            ));
        }
        while self.pos < total {
            if self.bit()? {
                return Err(damaged());
            }
        }
        Ok(())
    }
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
    let polys: Vec<Vec<[i64; 2]>> = scene
        .obstacles
        .iter()
        .map(|p| p.iter().map(|v| [quantise(v.x), quantise(v.y)]).collect())
        .collect();
    let unit = head
        .iter()
        .chain(polys.iter().flatten().flatten())
        .fold(0u64, |g, &v| gcd(g, v.unsigned_abs()))
        .max(1);
    let unit_i = i64::try_from(unit).unwrap_or(1);
    w.exp_golomb(unit - 1, 0);
    for &v in &head {
        w.signed(v / unit_i, 10);
    }

    w.exp_golomb(polys.len() as u64, 2);
    let mut prev = [0i64; 2];
    for poly in &polys {
        w.exp_golomb(poly.len() as u64, 2);
        let mut deltas = Vec::with_capacity(poly.len());
        for v in poly {
            let here = [v[0] / unit_i, v[1] / unit_i];
            deltas.push([
                zigzag(here[0].wrapping_sub(prev[0])),
                zigzag(here[1].wrapping_sub(prev[1])),
            ]);
            prev = here;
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

    let packed = miniz_oxide::deflate::compress_to_vec_zlib(&w.bytes, 10);
    format!("{LINK_PREFIX}{}", base64url_encode(&packed))
}

// ---- decode -------------------------------------------------------------------------------

/// Read a share link: `v1.…`, with or without a leading `#`, percent-encoded or not.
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
    let payload = strip_version(text)?;
    let packed = base64url_decode(payload)?;
    let body = miniz_oxide::inflate::decompress_to_vec_zlib_with_limit(&packed, MAX_INFLATED_BYTES)
        .map_err(|e| match e.status {
            miniz_oxide::inflate::TINFLStatus::HasMoreOutput => Error::BadLink(format!(
                "it expands to more than {} KB, more than any map turnpath makes",
                MAX_INFLATED_BYTES / 1024
            )),
            _ => damaged(),
        })?;
    let (scene, view) = read_body(&body)?;
    // The same checks as a scene read from JSON (finite, ≥ 3 distinct vertices, vehicle).
    scene
        .validate()
        .map_err(|e| Error::BadLink(format!("the map in it is not valid ({e})")))?;
    Ok((scene, view))
}

fn strip_version(text: &str) -> Result<&str, Error> {
    let not_ours = || {
        Error::BadLink(format!(
            "it is not a turnpath map link (those start with #{LINK_PREFIX})"
        ))
    };
    let rest = text.strip_prefix('v').ok_or_else(not_ours)?;
    let (digits, payload) = rest.split_once('.').ok_or_else(not_ours)?;
    if digits.is_empty() || digits.len() > 9 || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return Err(not_ours());
    }
    let version: u32 = digits.parse().map_err(|_| not_ours())?;
    if version == LINK_VERSION {
        Ok(payload)
    } else if version > LINK_VERSION {
        Err(Error::BadLink(format!(
            "it was made by a newer turnpath (link format v{version}); this page reads format \
             v{LINK_VERSION} — reload the page to get the latest version"
        )))
    } else {
        Err(Error::BadLink(format!(
            "link format v{version} is unknown; this page reads format v{LINK_VERSION}"
        )))
    }
}

fn percent_decode(text: &str) -> Result<String, Error> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = |j: usize| bytes.get(j).and_then(|&c| (c as char).to_digit(16));
            match (hex(i + 1), hex(i + 2)) {
                (Some(hi), Some(lo)) => {
                    out.push((hi * 16 + lo) as u8);
                    i += 3;
                }
                _ => {
                    return Err(Error::BadLink(format!(
                        "its percent-encoding is invalid at character {} (a % must be followed by two hex digits)",
                        i + 1
                    )))
                }
            }
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out)
        .map_err(|_| Error::BadLink("its percent-encoded text is not valid UTF-8 (unicode)".into()))
}

const BASE64URL: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

fn base64url_encode(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        let chars = chunk.len() + 1;
        for i in 0..chars {
            out.push(BASE64URL[(n >> (18 - 6 * i) & 63) as usize] as char);
        }
    }
    out
}

fn base64url_decode(text: &str) -> Result<Vec<u8>, Error> {
    // Tolerate padding that some tools add.
    let text = text.trim_end_matches('=');
    let mut out = Vec::with_capacity(text.len() / 4 * 3 + 2);
    let mut acc = 0u32;
    let mut n = 0u32;
    for (i, c) in text.chars().enumerate() {
        let v = match c {
            'A'..='Z' => c as u32 - 'A' as u32,
            'a'..='z' => c as u32 - 'a' as u32 + 26,
            '0'..='9' => c as u32 - '0' as u32 + 52,
            '-' => 62,
            '_' => 63,
            _ => {
                let shown: String = if c.is_control() || c.is_whitespace() {
                    c.escape_default().collect()
                } else {
                    c.into()
                };
                return Err(Error::BadLink(format!(
                    "character {} ('{shown}') cannot appear in a turnpath link",
                    i + 1 + LINK_PREFIX.len()
                )));
            }
        };
        acc = (acc << 6) | v;
        n += 6;
        if n >= 8 {
            n -= 8;
            out.push((acc >> n) as u8);
            acc &= (1 << n) - 1;
        }
    }
    if n >= 6 {
        // One stray character: a base64 text never has length 1 mod 4.
        return Err(damaged());
    }
    Ok(out)
}

fn read_body(body: &[u8]) -> Result<(Scene, ViewSettings), Error> {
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

    let k = r.usize(2, MAX_DETECT_STEP, "the k-cosine step k")?;
    let c = r.decimal()?;
    let radius = r.usize(2, MAX_DETECT_STEP, "the suppression radius")?;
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
    };
    check_detect(&detect).map_err(|(_, m)| Error::BadLink(m))?;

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
    let mut obstacles = Vec::with_capacity(count as usize);
    let mut total = 0usize;
    let mut prev = [0i64; 2];
    for _ in 0..count {
        let n = r.exp_golomb(2)?;
        if n > MAX_VERTICES_PER_OBSTACLE as u64 {
            return Err(too_many_in_one(n.try_into().unwrap_or(usize::MAX)));
        }
        let n = n as usize;
        total += n;
        if total > MAX_VERTICES {
            return Err(too_many_vertices(total));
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
            prev = [prev[0].wrapping_add(dx), prev[1].wrapping_add(dy)];
            poly.push(pt(coord(prev[0])?, coord(prev[1])?));
        }
        obstacles.push(poly);
    }
    r.finish()?;

    let scene = Scene {
        width,
        height,
        start: pt(sx, sy),
        goal: pt(gx, gy),
        obstacles,
        convexify,
        margin,
        vehicle,
        scale_m_per_px,
        visibility,
        search,
        smooth,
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

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn zigzag_round_trips_extremes() {
        for v in [0, 1, -1, 63, -64, i64::MAX, i64::MIN] {
            assert_eq!(unzigzag(zigzag(v)), v);
        }
        assert_eq!(zigzag(-1), 1);
        assert_eq!(zigzag(1), 2);
    }

    #[test]
    fn exp_golomb_round_trips_and_has_the_predicted_length() {
        let values = [
            0u64,
            1,
            2,
            3,
            7,
            8,
            1000,
            u32::MAX as u64,
            u64::MAX - 1,
            u64::MAX,
        ];
        for k in [0u32, 1, 4, 10, 40, 63] {
            let mut w = BitWriter::default();
            let mut bits = 0;
            for &v in &values {
                w.exp_golomb(v, k);
                bits += exp_golomb_len(v, k);
            }
            assert_eq!(w.bytes.len() as u64, bits.div_ceil(8));
            let mut r = BitReader {
                bytes: &w.bytes,
                pos: 0,
            };
            for &v in &values {
                assert_eq!(r.exp_golomb(k).unwrap(), v, "k = {k}");
            }
            r.finish().unwrap();
        }
    }

    #[test]
    fn decimals_are_exact() {
        for x in [
            0.0,
            1.5,
            0.75,
            2.47,
            25.0,
            -3.25,
            1e-9,
            std::f64::consts::PI,
            123456.789,
        ] {
            let mut w = BitWriter::default();
            w.decimal(x);
            let mut r = BitReader {
                bytes: &w.bytes,
                pos: 0,
            };
            assert_eq!(r.decimal().unwrap().to_bits(), x.to_bits(), "{x}");
        }
        assert_eq!(short_decimal(1.5), Some((1, 15)));
        assert_eq!(short_decimal(std::f64::consts::PI), None);
    }

    #[test]
    fn base64url_round_trips_every_length() {
        let data: Vec<u8> = (0..=255u8).collect();
        for len in 0..20 {
            let text = base64url_encode(&data[..len]);
            assert!(!text.contains('='));
            assert_eq!(base64url_decode(&text).unwrap(), &data[..len]);
        }
        assert_eq!(base64url_encode(b"\xfb\xff"), "-_8");
    }

    #[test]
    fn percent_decoding() {
        assert_eq!(percent_decode("v1.a%2Db").unwrap(), "v1.a-b");
        assert!(percent_decode("v1.%zz").is_err());
        assert!(percent_decode("v1.%2").is_err());
        assert!(percent_decode("v1.%+1").is_err());
        assert!(percent_decode("%ff%fe").is_err());
        assert_eq!(percent_decode("%C3%A9").unwrap(), "é");
    }

    /// The body of an empty 320×240 scene with default settings, up to the obstacle count.
    fn header() -> BitWriter {
        let mut w = BitWriter::default();
        for _ in 0..8 {
            w.bit(false);
        }
        w.bits(Layers::default().0 as u128, LAYER_COUNT);
        w.exp_golomb(4, 2);
        w.decimal(1.0);
        w.exp_golomb(6, 2);
        for _ in 0..4 {
            w.bit(false);
        }
        w.exp_golomb(99, 0); // unit 1 px
        for v in [320, 240, 1, 1, 300, 200] {
            w.signed(v, 10);
        }
        w
    }

    fn read(w: &BitWriter) -> Result<(Scene, ViewSettings), Error> {
        read_body(&w.bytes)
    }

    #[test]
    fn declared_counts_are_checked_before_allocating() {
        let mut w = header();
        w.exp_golomb(0, 2);
        let (scene, _) = read(&w).unwrap();
        assert_eq!(
            (scene.width, scene.height, scene.goal),
            (320.0, 240.0, pt(300.0, 200.0))
        );

        let mut w = header();
        w.exp_golomb(1 << 60, 2);
        let e = read(&w).unwrap_err().to_string();
        assert!(e.contains("at most 2000"), "{e}");

        let mut w = header();
        w.exp_golomb(1, 2);
        w.exp_golomb(u64::MAX, 2);
        let e = read(&w).unwrap_err().to_string();
        assert!(e.contains("per obstacle"), "{e}");

        // Many obstacles each declaring many vertices: the running total is checked.
        let mut w = header();
        w.exp_golomb(3, 2);
        w.exp_golomb(6000, 2);
        let e = read(&w).unwrap_err().to_string();
        assert!(e.contains("damaged"), "{e}"); // runs out of bits long before the total
        let mut w = header();
        w.exp_golomb(2, 2);
        w.exp_golomb(6000, 2);
        w.bits(0, 12);
        for _ in 0..6000 {
            w.exp_golomb(0, 0);
            w.exp_golomb(0, 0);
        }
        w.exp_golomb(6000, 2);
        let e = read(&w).unwrap_err().to_string();
        assert!(e.contains("at most 10000 in all"), "{e}");
    }

    #[test]
    fn coordinates_beyond_the_range_and_trailing_data_are_refused() {
        let mut w = header();
        w.exp_golomb(1, 2);
        w.exp_golomb(1, 2);
        w.bits(0, 12);
        w.exp_golomb(zigzag(i64::MAX), 0);
        w.exp_golomb(0, 0);
        assert!(read(&w).unwrap_err().to_string().contains("beyond"));

        let mut w = header();
        w.exp_golomb(0, 2);
        w.bits(0xff, 8);
        assert!(read(&w).unwrap_err().to_string().contains("extra data"));
    }

    #[test]
    fn layer_json_keys_follow_the_bit_order() {
        for (i, (key, bit)) in LAYER_KEYS.iter().enumerate() {
            assert_eq!(*bit, 1 << i);
            let only = ViewSettings {
                layers: Layers(*bit),
                ..Default::default()
            };
            let json: serde_json::Value = serde_json::from_str(&only.to_json()).unwrap();
            let on: Vec<&str> = LAYER_KEYS
                .iter()
                .filter(|(k, _)| json["layers"][k] == serde_json::Value::Bool(true))
                .map(|(k, _)| *k)
                .collect();
            assert_eq!(on, [*key]);
        }
    }
}
