//! The engine's vision entry points (part of [`crate::wasm`]; converting only): detection
//! and the stage arrays the page draws.

use wasm_bindgen::prelude::*;

use super::now_ms;
use super::{js_error, Engine};
use crate::detect::Detector;
use crate::wasm_convert as flat;

/// Detect obstacles and turning points: exactly the CLI's `detect` JSON (without timing).
#[wasm_bindgen]
pub fn detect_json(
    rgba: &[u8],
    width: u32,
    height: u32,
    options_json: &str,
) -> Result<String, JsError> {
    let opts = crate::detect::DetectOptions::from_json(options_json).map_err(js_error)?;
    let found = Detector::new()
        .detect(rgba, width, height, &opts)
        .map_err(js_error)?;
    Ok(found.to_json())
}

/// Dark (#202020) polygons on white as RGBA; `xy` is `[x0, y0, …]`, `offsets`
/// `[0, n0, n0+n1, …]` in points. Out-of-range offsets are clamped, sizes capped at the
/// image limit.
#[wasm_bindgen]
pub fn render_polygons_rgba(
    xy: &[f64],
    offsets: &[u32],
    width: u32,
    height: u32,
    antialias: bool,
) -> Vec<u8> {
    let side = crate::error::MAX_IMAGE_SIDE;
    let (w, h) = (width.min(side), height.min(side));
    crate::raster::render_polygons(
        &flat::polygons_clamped(xy, offsets),
        w,
        h,
        crate::raster::DARK,
        crate::raster::WHITE,
        antialias,
    )
}

impl Engine {
    fn objects(&self) -> &[crate::detect::DetectedObject] {
        self.detection
            .as_ref()
            .map_or(&[], |d| d.objects.as_slice())
    }

    /// Concatenate one per-object list with its offsets (in items).
    fn offsets_of(&self, len: impl Fn(&crate::detect::DetectedObject) -> usize) -> Vec<u32> {
        flat::offsets(self.objects().iter().map(len))
    }
}

#[wasm_bindgen]
impl Engine {
    /// Run detection on RGBA pixels, keeping the result and reusing the buffers.
    pub fn detect(
        &mut self,
        rgba: &[u8],
        width: u32,
        height: u32,
        options_json: &str,
    ) -> Result<(), JsError> {
        let opts = crate::detect::DetectOptions::from_json(options_json).map_err(js_error)?;
        self.detection = None;
        let found = self
            .detector
            .detect_with_clock(rgba, width, height, &opts, &now_ms)
            .map_err(js_error)?;
        self.detection = Some(found);
        Ok(())
    }

    /// The last detected image's width in pixels (0 before detection).
    pub fn image_width(&self) -> u32 {
        self.detection.as_ref().map_or(0, |d| d.width)
    }

    /// The last detected image's height in pixels (0 before detection).
    pub fn image_height(&self) -> u32 {
        self.detection.as_ref().map_or(0, |d| d.height)
    }

    /// The binarization threshold used.
    pub fn threshold(&self) -> u8 {
        self.detection.as_ref().map_or(0, |d| d.threshold)
    }

    /// The curvature threshold Tc used (formula 5).
    pub fn tc(&self) -> f64 {
        self.detection.as_ref().map_or(0.0, |d| d.tc)
    }

    /// Grey-level histogram (256 counts).
    pub fn histogram(&self) -> Vec<u32> {
        self.detector.histogram().to_vec()
    }

    /// Grey levels, width × height.
    pub fn gray(&self) -> Vec<u8> {
        self.detector.gray().to_vec()
    }

    /// Binary image, width × height, 1 = obstacle.
    pub fn binary(&self) -> Vec<u8> {
        self.detector.binary().to_vec()
    }

    /// Sobel edge map, width × height, 1 = edge.
    pub fn edges(&self) -> Vec<u8> {
        self.detector.edges().to_vec()
    }

    /// How many objects the last detection kept.
    pub fn object_count(&self) -> u32 {
        self.objects().len() as u32
    }

    /// Every object's ordered boundary pixels, flat `[x, y, …]` (pixel indices).
    pub fn boundary_points(&self) -> Vec<u32> {
        self.objects()
            .iter()
            .flat_map(|o| o.boundary.iter().flat_map(|p| [p[0], p[1]]))
            .collect()
    }

    /// Offsets into [`Engine::boundary_points`] in points, one per object plus one.
    pub fn boundary_offsets(&self) -> Vec<u32> {
        self.offsets_of(|o| o.boundary.len())
    }

    /// k-cosine g of every boundary point, aligned with `boundary_points`.
    pub fn boundary_g(&self) -> Vec<f32> {
        self.objects()
            .iter()
            .flat_map(|o| o.g.iter().copied())
            .collect()
    }

    /// Candidates (g > Tc) as indices into each object's boundary.
    pub fn candidate_indices(&self) -> Vec<u32> {
        self.objects()
            .iter()
            .flat_map(|o| o.candidates.iter().copied())
            .collect()
    }

    /// Offsets into [`Engine::candidate_indices`], one per object plus one.
    pub fn candidate_offsets(&self) -> Vec<u32> {
        self.offsets_of(|o| o.candidates.len())
    }

    /// Kept turning points as indices into each object's boundary.
    pub fn corner_indices(&self) -> Vec<u32> {
        self.objects()
            .iter()
            .flat_map(|o| o.corners.iter().copied())
            .collect()
    }

    /// Offsets into [`Engine::corner_indices`], one per object plus one.
    pub fn corner_offsets(&self) -> Vec<u32> {
        self.offsets_of(|o| o.corners.len())
    }

    /// Turning points (refined, or raw with `raw`), flat `[x, y, …]`.
    pub fn turning_points(&self) -> Vec<f64> {
        self.objects()
            .iter()
            .flat_map(|o| o.polygon.exterior.iter().flat_map(|p| [p.x, p.y]))
            .collect()
    }

    /// Offsets into [`Engine::turning_points`] in points, one per object plus one.
    pub fn turning_point_offsets(&self) -> Vec<u32> {
        self.offsets_of(|o| o.polygon.exterior.len())
    }

    /// `[gray, threshold, edges, boundaries, corners, total]` in ms for the last detect.
    pub fn detect_timings(&self) -> Vec<f64> {
        flat::detect_timings(
            &self
                .detection
                .as_ref()
                .map(|d| d.timings)
                .unwrap_or_default(),
        )
        .to_vec()
    }
}
