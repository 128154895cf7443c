//! The vision pipeline (stages 1–5): RGBA pixels → objects with ordered boundaries,
//! k-cosine values and turning points. [`Detector`] owns every intermediate buffer and
//! reuses it across frames, so a live re-detect allocates nothing per pixel.

use crate::geom::Point;
use crate::Error;

/// Which side of the threshold is obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Polarity {
    /// Dark obstacles on a light ground (the paper's figures; default).
    #[default]
    Dark,
    Light,
}

/// How the binarization threshold is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ThresholdMode {
    #[default]
    Otsu,
    Manual(u8),
}

/// Detection parameters (the paper's k, C, r, Tb and ours).
#[derive(Debug, Clone, PartialEq)]
pub struct DetectOptions {
    /// k-cosine step (paper: 4; 4–6 recommended).
    pub k: usize,
    /// C in Tc = cos(2·atan(C)) (formula 5; 1..2, default 1).
    pub c: f64,
    /// Non-maximum-suppression radius r along the boundary (paper: 6).
    pub radius: usize,
    /// Noise threshold Tb on edge points; `None` scales a default with image size.
    pub tb: Option<usize>,
    pub threshold: ThresholdMode,
    pub polarity: Polarity,
    /// Report the paper's raw pixel corners instead of sub-pixel refined vertices.
    pub raw: bool,
}

impl Default for DetectOptions {
    fn default() -> Self {
        DetectOptions {
            k: 4,
            c: 1.0,
            radius: 6,
            tb: None,
            threshold: ThresholdMode::Otsu,
            polarity: Polarity::Dark,
            raw: false,
        }
    }
}

/// One traced object.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DetectedObject {
    /// Ordered boundary pixels (x, y), as traced.
    pub boundary: Vec<[u32; 2]>,
    /// k-cosine value g for each boundary point (same length as `boundary`).
    pub g: Vec<f32>,
    /// Indices into `boundary` of candidates (g > Tc).
    pub candidates: Vec<u32>,
    /// Indices into `boundary` of the turning points kept after suppression.
    pub corners: Vec<u32>,
    /// The polygon's vertices: sub-pixel refined, or the raw corner pixels with `raw`.
    pub turning_points: Vec<Point>,
}

/// Stage timings in milliseconds (filled when a clock is given).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DetectTimings {
    pub gray: f64,
    pub threshold: f64,
    pub edges: f64,
    pub boundaries: f64,
    pub corners: f64,
    pub total: f64,
}

/// What detection found.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Detection {
    pub width: u32,
    pub height: u32,
    /// The threshold used (Otsu's or the manual one).
    pub threshold: u8,
    pub objects: Vec<DetectedObject>,
    pub timings: DetectTimings,
}

/// Reusable pipeline state.
#[derive(Debug, Default)]
pub struct Detector {}

impl Detector {
    pub fn new() -> Self {
        Detector::default()
    }
}
