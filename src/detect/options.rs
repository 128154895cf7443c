//! Detection options: one definition of every setting, its default and its range
//! ([`DetectOptions::validate`]), shared by the JSON reader, the share link and the CLI.

use super::*;

/// How the binarization threshold is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ThresholdMode {
    #[default]
    /// Otsu's threshold from the histogram (formula 2).
    Otsu,
    /// A fixed grey level: pixels at or below it are dark.
    Manual(u8),
}

/// Whether an image is a photo (the paper's pipeline: threshold, trace, k-cosine corners,
/// noise rule Tb) or a map (exact pixel outlines, nothing dropped; see
/// [`crate::stages::outline`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ImageKind {
    /// A map or a photo by the rule of [`classify_obstacles`] (the reason is kept in
    /// [`Detection::reason`]).
    #[default]
    Auto,
    /// A map: exact pixel outlines.
    Map,
    /// A photo: the paper's pipeline.
    Photo,
}

/// Default corner simplification tolerance for maps, in px: a digital straight line's
/// steps lie up to about 1.4 px from the line through its outer corners.
pub const SIMPLIFY_PX_DEFAULT: f64 = 1.5;
/// Largest corner simplification tolerance for maps, in px.
pub const SIMPLIFY_PX_MAX: f64 = 2.0;

/// Detection parameters (the paper's k, C, r, Tb and ours).
#[derive(Debug, Clone, PartialEq)]
pub struct DetectOptions {
    /// k-cosine step (paper: 4; 4–6 recommended).
    pub k: usize,
    /// C in Tc = cos(2·atan C) (formula 5). Default 6 (Tc ≈ −0.95, corners up to about
    /// 160°): the paper's C = 1 gives Tc = 0, which admits only corners of 90° or sharper
    /// and would miss the pentagon of its own Table 1 (its garbled text reads "1 … k").
    /// On a digitised boundary k = 4 also blunts corners (a 136° corner can read
    /// g ≈ −0.92), hence the margin. Staircase and noise candidates that the loose
    /// threshold lets through are removed by the refinement step.
    pub c: f64,
    /// Non-maximum-suppression radius r along the boundary (paper: 6).
    pub radius: usize,
    /// Noise threshold Tb on edge points; `None` scales a default with image size
    /// ([`default_tb`]).
    pub tb: Option<usize>,
    /// How the binarization threshold is chosen.
    pub threshold: ThresholdMode,
    /// Which side of the threshold is obstacle.
    pub polarity: Polarity,
    /// Report the paper's raw pixel corners (pixel centres) instead of sub-pixel vertices.
    pub raw: bool,
    /// Photo or map (JSON `"kind":"auto"|"map"|"photo"`).
    pub kind: ImageKind,
    /// Maps: corner simplification tolerance in px, 0 to [`SIMPLIFY_PX_MAX`] (JSON
    /// `"simplify"`); it only ever grows the blocked region.
    pub simplify: f64,
    /// Maps: unknown pixels (between map_server's thresholds, e.g. grey 205) are free
    /// instead of blocked (JSON `"unknown_free"`).
    pub unknown_free: bool,
}

impl Default for DetectOptions {
    fn default() -> Self {
        DetectOptions {
            k: DetectOptions::DEFAULT_K,
            c: DetectOptions::DEFAULT_C,
            radius: DetectOptions::DEFAULT_RADIUS,
            tb: None,
            threshold: ThresholdMode::Otsu,
            polarity: Polarity::Dark,
            raw: false,
            kind: ImageKind::Auto,
            simplify: SIMPLIFY_PX_DEFAULT,
            unknown_free: false,
        }
    }
}

/// Default Tb: objects with fewer boundary points are noise. 35 on 1024×768 (drops
/// specks up to about 8 px across), 11 on 320×240, never below 10.
pub fn default_tb(width: u32, height: u32) -> usize {
    ((width as usize + height as usize) / 50).max(10)
}

pub(super) fn bad(name: &str, message: impl Into<String>) -> Error {
    Error::BadOption {
        name: name.to_string(),
        message: message.into(),
    }
}

impl DetectOptions {
    /// Default k (the paper's 4). The CLI's `--k` and the app's field start here.
    pub const DEFAULT_K: usize = 4;
    /// Default C (see [`DetectOptions::c`] for why 6 and not the paper's 1). The CLI's
    /// `--c` and the app's field start here, so both find the same corners by default.
    pub const DEFAULT_C: f64 = 6.0;
    /// Default suppression radius r (the paper's 6).
    pub const DEFAULT_RADIUS: usize = 6;
    /// Smallest k.
    pub const K_MIN: usize = 1;
    /// Largest k.
    pub const K_MAX: usize = 64;
    /// C must be above 0 (it is a tangent) and at most this.
    pub const C_MAX: f64 = 100.0;
    /// Smallest suppression radius (0: no suppression).
    pub const RADIUS_MIN: usize = 0;
    /// Largest suppression radius.
    pub const RADIUS_MAX: usize = 1000;
    /// Largest explicit Tb (edge points).
    pub const TB_MAX: usize = 100_000_000;

    /// The one range check of every field, used by [`DetectOptions::from_json`], the
    /// share-link decoder and the CLI (through `from_json`). The error names the field.
    pub fn validate(&self) -> Result<(), Error> {
        if !(Self::K_MIN..=Self::K_MAX).contains(&self.k) {
            return Err(bad(
                "k",
                format!(
                    "is {}; it must be a whole number from {} to {}",
                    self.k,
                    Self::K_MIN,
                    Self::K_MAX
                ),
            ));
        }
        if !(self.c.is_finite() && self.c > 0.0 && self.c <= Self::C_MAX) {
            return Err(bad(
                "c",
                format!(
                    "is {}; it must be a number above 0 and at most {}",
                    self.c,
                    Self::C_MAX
                ),
            ));
        }
        if !(Self::RADIUS_MIN..=Self::RADIUS_MAX).contains(&self.radius) {
            return Err(bad(
                "radius",
                format!(
                    "is {}; it must be a whole number from {} to {}",
                    self.radius,
                    Self::RADIUS_MIN,
                    Self::RADIUS_MAX
                ),
            ));
        }
        if let Some(tb) = self.tb {
            if tb > Self::TB_MAX {
                return Err(bad(
                    "tb",
                    format!(
                        "is {tb}; it must be a whole number from 0 to {}",
                        Self::TB_MAX
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Parse `{"k":4,"c":6,"radius":6,"tb":null,"threshold":"otsu"|N,
    /// "obstacles":"dark"|"light","raw":false}`; every field is optional, unknown fields
    /// and out-of-range values are errors (ranges: [`DetectOptions::validate`]).
    pub fn from_json(text: &str) -> Result<DetectOptions, Error> {
        let mut o = DetectOptions::default();
        if text.trim().is_empty() {
            return Ok(o);
        }
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| bad("options", format!("not valid JSON: {e}")))?;
        let map = value
            .as_object()
            .ok_or_else(|| bad("options", "must be a JSON object"))?;
        for (key, v) in map {
            // Whole numbers only; the range is validate()'s.
            let whole = || -> Result<usize, Error> {
                v.as_u64()
                    .and_then(|n| usize::try_from(n).ok())
                    .ok_or_else(|| bad(key, "must be a whole number"))
            };
            match key.as_str() {
                "k" => o.k = whole()?,
                "radius" => o.radius = whole()?,
                "c" => o.c = v.as_f64().ok_or_else(|| bad("c", "must be a number"))?,
                "tb" => o.tb = if v.is_null() { None } else { Some(whole()?) },
                "threshold" => {
                    o.threshold = match v {
                        serde_json::Value::String(s) if s == "otsu" => ThresholdMode::Otsu,
                        _ => ThresholdMode::Manual(
                            v.as_u64()
                                .and_then(|n| u8::try_from(n).ok())
                                .ok_or_else(|| {
                                    bad(
                                        "threshold",
                                        "must be \"otsu\" or a grey level from 0 to 255",
                                    )
                                })?,
                        ),
                    }
                }
                "obstacles" => {
                    o.polarity = match v.as_str() {
                        Some("dark") => Polarity::Dark,
                        Some("light") => Polarity::Light,
                        _ => return Err(bad("obstacles", "must be \"dark\" or \"light\"")),
                    }
                }
                "raw" => {
                    o.raw = v
                        .as_bool()
                        .ok_or_else(|| bad("raw", "must be true or false"))?
                }
                "kind" => {
                    o.kind = match v.as_str() {
                        Some("auto") => ImageKind::Auto,
                        Some("map") => ImageKind::Map,
                        Some("photo") => ImageKind::Photo,
                        _ => return Err(bad("kind", "must be \"auto\", \"map\" or \"photo\"")),
                    }
                }
                "simplify" => {
                    o.simplify = v
                        .as_f64()
                        .filter(|t| (0.0..=SIMPLIFY_PX_MAX).contains(t))
                        .ok_or_else(|| {
                            bad(
                                "simplify",
                                format!("must be a number of px from 0 to {SIMPLIFY_PX_MAX}"),
                            )
                        })?
                }
                "unknown_free" => {
                    o.unknown_free = v
                        .as_bool()
                        .ok_or_else(|| bad("unknown_free", "must be true or false"))?
                }
                other => {
                    return Err(bad(
                        other,
                        "unknown option (known: k, c, radius, tb, threshold, obstacles, raw, \
                         kind, simplify, unknown_free)",
                    ))
                }
            }
        }
        o.validate()?;
        Ok(o)
    }

    /// Defaults and ranges of every field as JSON, for the app to build its fields from:
    /// `{"k":{"min":1,"max":64,"default":4},"c":{"min":0,"minExclusive":true,"max":100,
    /// "default":6},"radius":{…},"tb":{"min":0,"max":…,"default":null},
    /// "threshold":{"min":0,"max":255,"default":"otsu"},"obstacles":{"default":"dark"}}`.
    pub fn limits_json() -> String {
        let d = DetectOptions::default();
        let limits = Limits {
            k: Limit::new(Self::K_MIN, Self::K_MAX, d.k),
            c: Limit {
                min_exclusive: true,
                ..Limit::new(0.0, Self::C_MAX, d.c)
            },
            radius: Limit::new(Self::RADIUS_MIN, Self::RADIUS_MAX, d.radius),
            tb: Limit::new(0, Self::TB_MAX, d.tb),
            threshold: Limit::new(0, 255, "otsu"),
            obstacles: Limit {
                min: None,
                min_exclusive: false,
                max: None,
                default: match d.polarity {
                    Polarity::Dark => "dark",
                    Polarity::Light => "light",
                },
            },
            simplify: Limit::new(0.0, SIMPLIFY_PX_MAX, d.simplify),
        };
        // Plain structs of numbers and strings: serialising cannot fail.
        serde_json::to_string(&limits).unwrap_or_default()
    }
}

/// One setting's range and default in [`DetectOptions::limits_json`].
#[derive(serde::Serialize)]
struct Limit<N, D> {
    #[serde(skip_serializing_if = "Option::is_none")]
    min: Option<N>,
    #[serde(rename = "minExclusive", skip_serializing_if = "std::ops::Not::not")]
    min_exclusive: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    max: Option<N>,
    default: D,
}

impl<N, D> Limit<N, D> {
    fn new(min: N, max: N, default: D) -> Limit<N, D> {
        Limit {
            min: Some(min),
            min_exclusive: false,
            max: Some(max),
            default,
        }
    }
}

/// [`DetectOptions::limits_json`]'s object, one [`Limit`] per setting.
#[derive(serde::Serialize)]
struct Limits {
    k: Limit<usize, usize>,
    c: Limit<f64, f64>,
    radius: Limit<usize, usize>,
    tb: Limit<usize, Option<usize>>,
    threshold: Limit<u8, &'static str>,
    obstacles: Limit<u8, &'static str>,
    simplify: Limit<f64, f64>,
}
