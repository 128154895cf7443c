//! Share links: the view settings a link carries beside the scene (layers, detection
//! parameters) and their JSON form at the wasm boundary.

use super::*;

/// Number of layer bits in the format.
pub const LAYER_COUNT: u32 = 11;

/// Which layers are drawn: a bitmask, bit order as the constants (bit 0 = image).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Layers(pub u16);

impl Layers {
    /// The uploaded image.
    pub const IMAGE: u16 = 1 << 0;
    /// The binary image (stage 2).
    pub const BINARY: u16 = 1 << 1;
    /// The Sobel edges (stage 3).
    pub const EDGES: u16 = 1 << 2;
    /// The traced boundaries (stage 4).
    pub const BOUNDARIES: u16 = 1 << 3;
    /// The turning points (stage 5).
    pub const TURNING_POINTS: u16 = 1 << 4;
    /// The obstacles (stage 6).
    pub const OBSTACLES: u16 = 1 << 5;
    /// The safety band (stage 7).
    pub const MARGIN: u16 = 1 << 6;
    /// The visibility graph (stage 8).
    pub const VISIBILITY: u16 = 1 << 7;
    /// The forbidden segments.
    pub const FORBIDDEN: u16 = 1 << 8;
    /// The shortest path (stage 9).
    pub const PATH: u16 = 1 << 9;
    /// The node labels.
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
    /// Which layers are drawn.
    pub layers: Layers,
    /// Detection parameters (used again when the user re-detects from an image).
    pub detect: DetectOptions,
    /// The obstacles were detected from an uploaded image (the link carries the polygons only).
    pub from_image: bool,
}

// ---- ViewSettings JSON (the wasm boundary) ----------------------------------------------

#[derive(Serialize, Deserialize)]
#[serde(default, rename_all = "camelCase")]
pub(super) struct LayersJson {
    pub(super) image: bool,
    pub(super) binary: bool,
    pub(super) edges: bool,
    pub(super) boundaries: bool,
    pub(super) turning_points: bool,
    pub(super) obstacles: bool,
    pub(super) margin: bool,
    pub(super) visibility: bool,
    pub(super) forbidden: bool,
    pub(super) path: bool,
    pub(super) labels: bool,
}

/// (JSON key, bit), in bit order.
pub(super) const LAYER_KEYS: [(&str, u16); LAYER_COUNT as usize] = [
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
pub(super) enum ThresholdJson {
    Manual(u8),
    Named(String),
}

#[derive(Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(super) enum PolarityJson {
    Dark,
    Light,
}

#[derive(Serialize, Deserialize)]
#[serde(default)]
pub(super) struct DetectJson {
    pub(super) k: usize,
    pub(super) c: f64,
    pub(super) radius: usize,
    pub(super) tb: Option<usize>,
    pub(super) threshold: ThresholdJson,
    pub(super) obstacles: PolarityJson,
    pub(super) raw: bool,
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
pub(super) struct ViewJson {
    pub(super) layers: LayersJson,
    pub(super) detect: DetectJson,
    pub(super) from_image: bool,
}

pub(super) fn bad_option(name: &str, message: impl Into<String>) -> Error {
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
            ..DetectOptions::default()
        };
        check_detect(&detect)
            .map_err(|(name, message)| bad_option(&format!("detect.{name}"), message))?;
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

/// The view's detection options checked by [`DetectOptions::validate`], the one set of
/// limits that scene JSON, links and the CLI share: (field, message).
pub(super) fn check_detect(d: &DetectOptions) -> Result<(), (String, String)> {
    d.validate().map_err(|e| match e {
        Error::BadOption { name, message } => (name, message),
        other => ("detect".to_string(), other.to_string()),
    })
}
