//! The vision pipeline (stages 1–5): RGBA pixels → objects with ordered boundaries,
//! k-cosine values and turning points. [`Detector`] owns every intermediate buffer and
//! reuses it across frames, so a live re-detect allocates nothing per pixel.
//!
//! Coordinates: pixel (x, y) covers the square [x, x+1) × [y, y+1), y down, so its centre
//! is (x + ½, y + ½). Turning points are in that continuous frame; boundary points are
//! pixel indices.
//!
//! ```
//! use turnpath::detect::{DetectOptions, Detector};
//! use turnpath::geom::pt;
//! use turnpath::raster::{render_polygons, DARK, WHITE};
//! let square = vec![pt(8.0, 8.0), pt(8.0, 40.0), pt(40.0, 40.0), pt(40.0, 8.0)];
//! let rgba = render_polygons(&[square], 48, 48, DARK, WHITE, true);
//! let found = Detector::new().detect(&rgba, 48, 48, &DetectOptions::default()).unwrap();
//! assert_eq!(found.objects.len(), 1);
//! let v = &found.objects[0].polygon.exterior;
//! assert_eq!(v.len(), 4);
//! assert!((v[0] - pt(8.0, 8.0)).norm() < 0.1);
//! ```

use crate::error::MAX_IMAGE_SIDE;
use crate::geom::{Point, Polygon};
pub use crate::stages::threshold::Polarity;
use crate::stages::{boundaries, corners, edges, gray, outline, threshold};
use crate::Error;
use serde::Serialize;

mod kind;
mod options;
pub use kind::*;
pub use options::*;

/// One traced object.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DetectedObject {
    /// Ordered boundary pixels (x, y), as traced.
    pub boundary: Vec<[u32; 2]>,
    /// k-cosine value g for each boundary point (same length as `boundary`).
    pub g: Vec<f32>,
    /// Indices into `boundary` of candidates (g > Tc).
    pub candidates: Vec<u32>,
    /// Indices into `boundary` of the turning points kept after suppression and refinement.
    pub corners: Vec<u32>,
    /// The turning points as a polygon: its exterior the object's turning points
    /// (sub-pixel refined, or the raw corner pixels with `raw`; for a map the simplified
    /// outline's corners, pixel corners, with `boundary` the exact outline's corners and
    /// `corners` the indices of those kept), its interiors the turning points of each free
    /// room inside the object (the same frame). The JSON calls them `turning_points` and
    /// `holes`.
    pub polygon: Polygon,
}

/// Stage timings in milliseconds (filled when a clock is given).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DetectTimings {
    /// Stage 1, grayscale.
    pub gray: f64,
    /// Stage 2, Otsu threshold and binarization.
    pub threshold: f64,
    /// Stage 3, Sobel edges.
    pub edges: f64,
    /// Stage 4, boundary tracing.
    pub boundaries: f64,
    /// Stage 5, k-cosine corners and refinement.
    pub corners: f64,
    /// The whole detection.
    pub total: f64,
}

/// What detection found.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Detection {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The threshold used (Otsu's or the manual one).
    pub threshold: u8,
    /// The curvature threshold Tc used (formula 5).
    pub tc: f64,
    /// Every object kept (noise dropped), in tracing order.
    pub objects: Vec<DetectedObject>,
    /// Stage timings (zero without a clock).
    pub timings: DetectTimings,
    /// The image was read as a map (exact outlines) rather than a photo.
    pub map: bool,
    /// Why it was read so, in words for the user ([`Reading::reason`]).
    pub reason: String,
}

/// Rounded to 1/100 px for printing.
fn round2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

/// A point rounded to 1/100 px, as the JSON prints it.
fn json_point(p: &Point) -> [f64; 2] {
    [round2(p.x), round2(p.y)]
}

/// The CLI's detection JSON (see [`Detection::to_json`]); fields serialise in this order,
/// numbers as serde_json prints them (`4.0`, `12.35`; null when not finite).
#[derive(Serialize)]
struct DetectionJson<'a> {
    width: u32,
    height: u32,
    threshold: u8,
    objects: Vec<ObjectJson>,
    kind: &'static str,
    reason: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    timing_ms: Option<DetectTimingJson>,
}

#[derive(Serialize)]
struct ObjectJson {
    edge_points: usize,
    turning_points: Vec<[f64; 2]>,
    holes: Vec<Vec<[f64; 2]>>,
}

/// Stage timings in ms, rounded to microseconds.
#[derive(Serialize)]
struct DetectTimingJson {
    total: f64,
    gray: f64,
    threshold: f64,
    edges: f64,
    boundaries: f64,
    corners: f64,
}

impl Detection {
    fn write_json(&self, timings: Option<&DetectTimings>) -> String {
        let ms = |v: f64| (v * 1000.0).round() / 1000.0;
        let view = DetectionJson {
            width: self.width,
            height: self.height,
            threshold: self.threshold,
            objects: self
                .objects
                .iter()
                .map(|o| ObjectJson {
                    edge_points: o.boundary.len(),
                    turning_points: o.polygon.exterior.iter().map(json_point).collect(),
                    holes: (o.polygon.interiors.iter())
                        .map(|ring| ring.iter().map(json_point).collect())
                        .collect(),
                })
                .collect(),
            kind: if self.map { "map" } else { "photo" },
            reason: &self.reason,
            timing_ms: timings.map(|t| DetectTimingJson {
                total: ms(t.total),
                gray: ms(t.gray),
                threshold: ms(t.threshold),
                edges: ms(t.edges),
                boundaries: ms(t.boundaries),
                corners: ms(t.corners),
            }),
        };
        // Plain structs of numbers and strings: serialising cannot fail.
        serde_json::to_string(&view).unwrap_or_default()
    }

    /// `{"width":W,"height":H,"threshold":T,"objects":[{"edge_points":n,
    /// "turning_points":[[x,y],…],"holes":[[[x,y],…],…]},…],"kind":"photo"|"map",
    /// "reason":"…"}`: `reason` says why the picture was read as a map or a photo; pixel-area frame (pixel (x, y) covers [x, x+1]×[y, y+1], y down); `holes` are the
    /// rings of the free rooms inside each object.
    pub fn to_json(&self) -> String {
        self.write_json(None)
    }

    /// [`Detection::to_json`] plus `"timing_ms":{"total":…,"gray":…,"threshold":…,
    /// "edges":…,"boundaries":…,"corners":…}` from `timings`.
    pub fn to_json_with_timings(&self, timings: &DetectTimings) -> String {
        self.write_json(Some(timings))
    }

    /// The turning points of every object with at least three, as polygons.
    pub fn polygons(&self) -> Vec<Vec<Point>> {
        self.objects
            .iter()
            .filter(|o| o.polygon.exterior.len() >= 3)
            .map(|o| o.polygon.exterior.clone())
            .collect()
    }

    /// [`Detection::polygons`] with each polygon's holes of at least three points, for a
    /// scene.
    pub fn obstacles_with_holes(&self) -> crate::scene::occupancy::MapObstacles {
        let kept = self
            .objects
            .iter()
            .filter(|o| o.polygon.exterior.len() >= 3);
        crate::scene::occupancy::MapObstacles {
            obstacles: kept
                .map(|o| {
                    let holes = o.polygon.interiors.iter().filter(|h| h.len() >= 3);
                    Polygon::new(o.polygon.exterior.clone(), holes.cloned().collect())
                })
                .collect(),
        }
    }
}

/// Check an image's size and buffer length before any work.
pub fn check_image(rgba_len: usize, width: u32, height: u32) -> Result<(), Error> {
    if width == 0 || height == 0 {
        return Err(Error::EmptyImage);
    }
    if width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
        return Err(Error::ImageTooLarge { width, height });
    }
    let expected = width as u64 * height as u64 * 4;
    if rgba_len as u64 != expected {
        return Err(Error::RgbaLength {
            expected,
            actual: rgba_len as u64,
        });
    }
    Ok(())
}

/// Zero `map` (`width` wide) inside the inclusive box `[x0, y0, x1, y1]`.
fn clear_box(map: &mut [u8], width: usize, b: &[u32; 4]) {
    let (x0, x1) = (b[0] as usize, (b[2] as usize).min(width - 1));
    for y in b[1] as usize..=b[3] as usize {
        if x0 <= x1 && (y + 1) * width <= map.len() {
            map[y * width + x0..=y * width + x1].fill(0);
        }
    }
}

/// Stage 5 on one traced boundary (an object's outline or a hole's rim).
fn object_corners(
    boundary: boundaries::Boundary,
    opts: &DetectOptions,
    tc: f64,
    img: &corners::Subpixel,
) -> DetectedObject {
    let mut o = DetectedObject::default();
    corners::k_cosine_into(&boundary, opts.k, &mut o.g);
    corners::candidates_into(&o.g, tc, &mut o.candidates);
    corners::suppress_non_maxima(
        &o.g,
        &o.candidates,
        opts.radius,
        boundary.len(),
        &mut o.corners,
    );
    o.polygon.exterior = corners::refine_corners(&boundary, &mut o.corners, opts.k, opts.raw, img);
    o.boundary = boundary;
    o
}

/// Reusable pipeline state: every per-pixel buffer lives here between frames.
#[derive(Debug)]
pub struct Detector {
    width: u32,
    height: u32,
    gray: Vec<u8>,
    binary: Vec<u8>,
    edges: Vec<u8>,
    histogram: [u32; 256],
    tracer: boundaries::Tracer,
    traced: Vec<boundaries::Boundary>,
    /// `binary` and `edges` are 0 outside these boxes (the last image's objects) when
    /// they are `maps_size` (width, height), so a new image clears only the boxes.
    dirty: Vec<[u32; 4]>,
    maps_size: (usize, usize),
}

impl Default for Detector {
    fn default() -> Self {
        Detector {
            width: 0,
            height: 0,
            gray: Vec::new(),
            binary: Vec::new(),
            edges: Vec::new(),
            histogram: [0; 256],
            tracer: boundaries::Tracer::new(),
            traced: Vec::new(),
            dirty: Vec::new(),
            maps_size: (0, 0),
        }
    }
}

impl Detector {
    /// A detector with empty buffers (they grow to the first image).
    pub fn new() -> Self {
        Detector::default()
    }

    /// Run stages 1–5 on `rgba` (`width × height × 4` bytes).
    pub fn detect(
        &mut self,
        rgba: &[u8],
        width: u32,
        height: u32,
        opts: &DetectOptions,
    ) -> Result<Detection, Error> {
        self.run(rgba, width, height, opts, None)
    }

    /// [`Detector::detect`] timing each stage with `clock` (milliseconds) into
    /// `Detection::timings`.
    pub fn detect_with_clock(
        &mut self,
        rgba: &[u8],
        width: u32,
        height: u32,
        opts: &DetectOptions,
        clock: &dyn Fn() -> f64,
    ) -> Result<Detection, Error> {
        self.run(rgba, width, height, opts, Some(clock))
    }

    fn run(
        &mut self,
        rgba: &[u8],
        width: u32,
        height: u32,
        opts: &DetectOptions,
        clock: Option<&dyn Fn() -> f64>,
    ) -> Result<Detection, Error> {
        check_image(rgba.len(), width, height)?;
        if opts.k == 0 {
            return Err(bad("k", "must be at least 1"));
        }
        let now = || clock.map_or(0.0, |c| c());
        let (w, h) = (width as usize, height as usize);
        let n = w * h;
        self.width = width;
        self.height = height;
        let mut timings = DetectTimings::default();
        let t0 = now();

        self.gray.resize(n, 0);
        // The histogram is built in the same pass (timed with gray).
        gray::gray_histogram_into(rgba, &mut self.gray, &mut self.histogram);
        let t1 = now();
        timings.gray = t1 - t0;

        let otsu = threshold::otsu_threshold(&self.histogram);
        let reading = choose_reading(&self.gray, w, h, opts);
        if reading.map {
            return self.run_map(rgba, reading.reason, opts, timings, &now, t0);
        }
        let t = match opts.threshold {
            ThresholdMode::Otsu => otsu.unwrap_or(self.gray[0]),
            ThresholdMode::Manual(t) => t,
        };
        // Tracing reads the grey levels against the threshold (the binary image it
        // stands for is made afterwards, only inside the objects' boxes, which hold
        // every obstacle pixel). One grey level: nothing stands out from the ground.
        let t2 = now();
        let tb = opts.tb.unwrap_or_else(|| default_tb(width, height)).max(1);
        let boxes: &[[u32; 4]] = if otsu.is_some() {
            self.tracer
                .trace_gray_into(&self.gray, w, h, t, opts.polarity, tb, &mut self.traced);
            self.tracer.boxes()
        } else {
            self.traced.clear();
            &[]
        };
        let t3 = now();
        timings.boundaries = t3 - t2;

        // The binary and edge maps are kept 0 outside the objects' boxes: clear the last
        // image's boxes (or everything, for a new size), except those inside a new box,
        // which is written whole below.
        if self.maps_size != (w, h) {
            for map in [&mut self.binary, &mut self.edges] {
                map.clear();
                map.resize(n, 0);
            }
            self.maps_size = (w, h);
        } else {
            let inside = |b: &[u32; 4], o: &[u32; 4]| {
                o[0] <= b[0] && o[1] <= b[1] && b[2] <= o[2] && b[3] <= o[3]
            };
            for b in &self.dirty {
                if !boxes.iter().any(|o| inside(b, o)) {
                    clear_box(&mut self.binary, w, b);
                    clear_box(&mut self.edges, w, b);
                }
            }
        }
        self.dirty.clear();
        self.dirty.extend_from_slice(boxes);
        threshold::binarize_boxes_into(
            &self.gray,
            w,
            t,
            opts.polarity,
            &self.dirty,
            &mut self.binary,
        );
        let t4 = now();
        timings.threshold = (t2 - t1) + (t4 - t3);

        edges::sobel_edges_in_boxes_only(&self.binary, w, h, &self.dirty, &mut self.edges);
        let t5 = now();
        timings.edges = t5 - t4;

        let tc = corners::curvature_threshold(opts.c);
        let img = corners::Subpixel {
            gray: &self.gray,
            binary: &self.binary,
            width: w,
            height: h,
            level: t as f64 + 0.5,
        };
        let mut objects = Vec::with_capacity(self.traced.len());
        let holes = if otsu.is_some() {
            self.tracer.holes()
        } else {
            &[]
        };
        for (i, boundary) in self.traced.drain(..).enumerate() {
            let mut o = object_corners(boundary, opts, tc, &img);
            // A room's rim has turning points of its own, found the same way.
            o.polygon.interiors = holes.get(i).map_or(Vec::new(), |hs| {
                hs.iter()
                    .map(|h| object_corners(h.clone(), opts, tc, &img).polygon.exterior)
                    .filter(|tp| tp.len() >= 3)
                    .collect()
            });
            objects.push(o);
        }
        let t6 = now();
        timings.corners = t6 - t5;
        timings.total = t6 - t0;

        Ok(Detection {
            width,
            height,
            threshold: t,
            tc,
            objects,
            timings,
            map: false,
            reason: reading.reason,
        })
    }

    /// Stages 4–5 for a map: the blocked pixels by map_server's rule ([`map_blocked_into`]),
    /// their exact pixel outlines and holes, corner simplification; nothing is dropped as
    /// noise.
    fn run_map(
        &mut self,
        rgba: &[u8],
        reason: String,
        opts: &DetectOptions,
        mut timings: DetectTimings,
        now: &dyn Fn() -> f64,
        t0: f64,
    ) -> Result<Detection, Error> {
        let (w, h) = (self.width as usize, self.height as usize);
        let t1 = now();
        map_blocked_into(rgba, opts.polarity, opts.unknown_free, &mut self.binary);
        self.edges.resize(w * h, 0);
        edges::sobel_edges_into(&self.binary, w, h, &mut self.edges);
        // The maps are written whole: the next image clears them whole.
        self.maps_size = (w, h);
        self.dirty.clear();
        self.dirty.push([0, 0, w as u32 - 1, h as u32 - 1]);
        let t2 = now();
        timings.threshold = t2 - t1;
        let mut outlines = outline::trace_outlines(&self.binary, w, h);
        let t3 = now();
        timings.boundaries = t3 - t2;
        let exact: Vec<Vec<outline::Lattice>> =
            outlines.iter().map(|o| o.exterior.clone()).collect();
        outline::simplify_outlines(&mut outlines, &self.binary, w, h, opts.simplify);
        let point = |p: &outline::Lattice| Point::new(p[0] as f64, p[1] as f64);
        let objects = outlines
            .iter()
            .zip(exact)
            .map(|(o, ring)| {
                // The simplified ring keeps a subsequence of the exact ring's corners.
                let mut corners = Vec::with_capacity(o.exterior.len());
                let mut k = 0;
                for v in &o.exterior {
                    while k < ring.len() && ring[k] != *v {
                        k += 1;
                    }
                    corners.push(k as u32);
                }
                DetectedObject {
                    boundary: ring.iter().map(|p| [p[0] as u32, p[1] as u32]).collect(),
                    g: vec![0.0; ring.len()],
                    candidates: Vec::new(),
                    corners,
                    polygon: o.map(point),
                }
            })
            .collect();
        let t4 = now();
        timings.corners = t4 - t3;
        timings.total = t4 - t0;
        Ok(Detection {
            width: self.width,
            height: self.height,
            threshold: map_grey_threshold(opts.polarity, opts.unknown_free),
            tc: corners::curvature_threshold(opts.c),
            objects,
            timings,
            map: true,
            reason,
        })
    }

    /// Width and height of the last image.
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// Grey levels of the last image (width × height).
    pub fn gray(&self) -> &[u8] {
        &self.gray
    }

    /// The last binary image (width × height, 1 = obstacle).
    pub fn binary(&self) -> &[u8] {
        &self.binary
    }

    /// The last Sobel edge map (width × height, 1 = edge).
    pub fn edges(&self) -> &[u8] {
        &self.edges
    }

    /// The last grey-level histogram.
    pub fn histogram(&self) -> &[u32; 256] {
        &self.histogram
    }
}

#[cfg(test)]
mod tests;

#[cfg(all(test, not(target_arch = "wasm32")))]
mod properties {
    use super::*;
    use proptest::prelude::*;

    struct Staged {
        gray: Vec<u8>,
        hist: [u32; 256],
        binary: Vec<u8>,
        edges: Vec<u8>,
        t: u8,
        objects: Vec<DetectedObject>,
    }

    /// The pipeline stage by stage through the stages' public functions, each on whole
    /// images: gray, binary, edges and objects, for checking the Detector's fused path.
    fn staged(rgba: &[u8], w: usize, h: usize, opts: &DetectOptions) -> Staged {
        let gray = gray::gray_from_rgba(rgba);
        let hist = threshold::histogram(&gray);
        let otsu = threshold::otsu_threshold(&hist);
        let t = match opts.threshold {
            ThresholdMode::Otsu => otsu.unwrap_or(gray[0]),
            ThresholdMode::Manual(t) => t,
        };
        let binary = match otsu {
            Some(_) => threshold::binarize(&gray, t, opts.polarity),
            None => vec![0; w * h],
        };
        let tb = opts
            .tb
            .unwrap_or_else(|| default_tb(w as u32, h as u32))
            .max(1);
        let mut tracer = boundaries::Tracer::new();
        let mut traced = Vec::new();
        tracer.trace_into(&binary, w, h, tb, &mut traced);
        let edges = edges::sobel_edges(&binary, w, h);
        let img = corners::Subpixel {
            gray: &gray,
            binary: &binary,
            width: w,
            height: h,
            level: t as f64 + 0.5,
        };
        let tc = corners::curvature_threshold(opts.c);
        let corners_of = |boundary: Vec<[u32; 2]>| {
            let g = corners::k_cosine(&boundary, opts.k);
            let mut candidates = Vec::new();
            corners::candidates_into(&g, tc, &mut candidates);
            let mut corners_ = Vec::new();
            corners::suppress_non_maxima(
                &g,
                &candidates,
                opts.radius,
                boundary.len(),
                &mut corners_,
            );
            let turning_points =
                corners::refine_corners(&boundary, &mut corners_, opts.k, opts.raw, &img);
            DetectedObject {
                boundary,
                g,
                candidates,
                corners: corners_,
                polygon: Polygon::from(turning_points),
            }
        };
        let objects = traced
            .into_iter()
            .zip(tracer.holes())
            .map(|(boundary, holes)| {
                let mut o = corners_of(boundary);
                o.polygon.interiors = (holes.iter())
                    .map(|h| corners_of(h.clone()).polygon.exterior)
                    .filter(|tp| tp.len() >= 3)
                    .collect();
                o
            })
            .collect();
        Staged {
            gray,
            hist,
            binary,
            edges,
            t,
            objects,
        }
    }

    /// A few dark and light rectangles, some with holes, on a ground, plus sparse specks.
    fn scene(w: usize, h: usize, seed: u64) -> Vec<u8> {
        let mut s = seed | 1;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        let ground = [250u8, 30, 128][(next() % 3) as usize];
        let mut gray = vec![ground; w * h];
        for _ in 0..next() % 6 {
            let (x0, y0) = ((next() as usize) % w, (next() as usize) % h);
            let (x1, y1) = (
                (x0 + 1 + (next() as usize) % w).min(w),
                (y0 + 1 + (next() as usize) % h).min(h),
            );
            let level = (next() % 256) as u8;
            let hole = next() % 3 == 0;
            for y in y0..y1 {
                for x in x0..x1 {
                    let inner = x > x0 + 1 && x + 2 < x1 && y > y0 + 1 && y + 2 < y1;
                    if !(hole && inner) {
                        gray[y * w + x] = level;
                    }
                }
            }
        }
        for _ in 0..next() % 20 {
            let i = (next() as usize) % (w * h);
            gray[i] = (next() % 256) as u8;
        }
        gray.iter()
            .flat_map(|&g| [g, g, g, (next() % 256) as u8])
            .collect()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(150))]
        /// The Detector's fused path (tracing grey levels, maps only inside the boxes, the
        /// last image's boxes cleared) gives exactly the stage-by-stage results, for a
        /// sequence of images through one Detector (same and different sizes).
        #[test]
        fn fused_path_equals_stage_by_stage(
            frames in proptest::collection::vec(
                (prop_oneof![Just((70usize, 30usize)), Just((130, 9)), (1usize..90, 1usize..40)],
                    any::<u64>(), any::<bool>(), proptest::option::of(0u8..=255), 1usize..12),
                1..5,
            )
        ) {
            let mut d = Detector::new();
            for ((w, h), seed, light, manual, tb) in frames {
                let rgba = scene(w, h, seed);
                let opts = DetectOptions {
                    polarity: if light { Polarity::Light } else { Polarity::Dark },
                    threshold: manual.map_or(ThresholdMode::Otsu, ThresholdMode::Manual),
                    tb: Some(tb),
                    kind: ImageKind::Photo,
                    ..DetectOptions::default()
                };
                // Twice: the second run finds its boxes already written.
                d.detect(&rgba, w as u32, h as u32, &opts).unwrap();
                let r = d.detect(&rgba, w as u32, h as u32, &opts).unwrap();
                let s = staged(&rgba, w, h, &opts);
                prop_assert_eq!(d.gray(), &s.gray[..]);
                prop_assert_eq!(d.histogram(), &s.hist);
                prop_assert_eq!(d.binary(), &s.binary[..]);
                prop_assert_eq!(d.edges(), &s.edges[..]);
                prop_assert_eq!(r.threshold, s.t);
                prop_assert_eq!(r.objects, s.objects);
            }
        }
    }
}
