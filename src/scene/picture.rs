//! Pictures → scenes: the one path from a picture's pixels (RGBA, as the CLI and the app
//! decode them, transparency composited on white) to the planner's scene, beside the other
//! map importers. Pure: pixels in, scene out.
//!
//! A picture is read as a **map** or a **photo** ([`crate::detect::classify_obstacles`]
//! chooses, with its reason; [`DetectOptions::kind`] overrides):
//!
//! * **Map**: every pixel's grey is the average of its channels (map_server's conversion)
//!   and is classified by map_server's rule ([`crate::scene::ros::ros_map`]: the default
//!   thresholds without a YAML, the YAML's `negate`, `mode` and thresholds with one), so a
//!   picture gives exactly the scene a PGM of the same grey values gives
//!   ([`crate::scene::occupancy::OccupancyMap::scene`]): version 3, `map: true`, rooms as
//!   holes, `bounded`, `convexify: false`, nothing dropped, the ends on free floor far apart
//!   in the largest free region.
//! * **Photo**: the paper's pipeline ([`crate::detect`]): each object's turning points
//!   (rounded to 0.01 px, below the detector's accuracy) are an obstacle, `convexify` on,
//!   the ends near the top-left and bottom-right corners (3 % and 97 % of the size).
//!
//! ```
//! use turnpath::detect::DetectOptions;
//! use turnpath::scene::picture::read_picture;
//! // A 12×8 room: a 1-px wall all round (black), free floor (white) inside.
//! let (w, h) = (12usize, 8usize);
//! let rgba: Vec<u8> = (0..w * h)
//!     .flat_map(|i| {
//!         let (x, y) = (i % w, i / w);
//!         let g = if x == 0 || y == 0 || x == w - 1 || y == h - 1 { 0 } else { 255 };
//!         [g, g, g, 255]
//!     })
//!     .collect();
//! let read = read_picture(&rgba, w as u32, h as u32, &DetectOptions::default(), None).unwrap();
//! assert!(read.reading.map && read.scene.is_map() && read.scene.has_holes());
//! assert!(read.scene.solid_at(read.scene.start).is_none());
//! ```

use crate::detect::{map_pixel_blocked, DetectOptions, Detection, Detector, Polarity, Reading};
use crate::geom::pt;
use crate::scene::occupancy::{Cell, OccupancyMap};
use crate::scene::ros::{ros_map, MapMode, MapYaml, Pgm};
use crate::scene::Scene;
use crate::Error;

/// A picture read: its scene, how it was read and why, and for a map its cells (to show
/// under the scene).
#[derive(Debug, Clone, PartialEq)]
pub struct PictureScene {
    /// The planner's scene.
    pub scene: Scene,
    /// Map or photo, and why.
    pub reading: Reading,
    /// The classified cells of a map reading (`None` for a photo).
    pub map: Option<OccupancyMap>,
}

impl PictureScene {
    /// `{"scene":<scene JSON>,"kind":"map"|"photo","reason":"…"}`, for the app.
    pub fn to_json(&self) -> String {
        format!(
            r#"{{"scene":{},"kind":"{}","reason":{}}}"#,
            self.scene.to_json(),
            if self.reading.map { "map" } else { "photo" },
            serde_json::Value::from(self.reading.reason.as_str())
        )
    }
}

/// The grey values map_server reads from a picture, as a [`Pgm`] for
/// [`crate::scene::ros::ros_map`]: each pixel's grey is the average of red, green and
/// blue. A grey picture (r = g = b everywhere) gives its grey levels with maxval 255, as
/// the same picture saved as a PGM; a coloured one gives the channel sums with maxval 765
/// (so the occupancy (765 − sum)/765 is exactly (255 − average)/255, no rounding), except
/// in `raw` mode, whose values are percentages: there the average rounded. Alpha is
/// composited on white first (it is a no-op on the opaque pixels the CLI and the app hand
/// over).
pub fn picture_grey(rgba: &[u8], width: u32, height: u32, mode: MapMode) -> Result<Pgm, Error> {
    crate::detect::check_image(rgba.len(), width, height)?;
    let on_white = |c: u8, a: u8| -> u32 {
        let (c, a) = (c as u32, a as u32);
        (c * a + 255 * (255 - a) + 127) / 255
    };
    let rgb = |px: &[u8]| [0, 1, 2].map(|k| on_white(px[k], px[3]));
    let grey = rgba.chunks_exact(4).all(|px| {
        let [r, g, b] = rgb(px);
        r == g && g == b
    });
    let (maxval, values): (u16, Vec<u16>) = if grey {
        (
            255,
            rgba.chunks_exact(4).map(|px| rgb(px)[0] as u16).collect(),
        )
    } else if mode == MapMode::Raw {
        let avg = |px: &[u8]| (rgb(px).iter().sum::<u32>() + 1) / 3;
        (255, rgba.chunks_exact(4).map(|px| avg(px) as u16).collect())
    } else {
        let sum = |px: &[u8]| rgb(px).iter().sum::<u32>() as u16;
        (765, rgba.chunks_exact(4).map(sum).collect())
    };
    Ok(Pgm {
        width: width as usize,
        height: height as usize,
        maxval,
        values,
    })
}

/// A picture's cells by map_server's rule ([`picture_grey`], then
/// [`crate::scene::ros::ros_map`] with `yaml`'s thresholds, or the defaults without one).
/// Without a YAML, light obstacles (`Polarity::Light`) read as map_server's `negate`.
pub fn picture_map(
    rgba: &[u8],
    width: u32,
    height: u32,
    yaml: Option<&MapYaml>,
    polarity: Polarity,
) -> Result<OccupancyMap, Error> {
    let mode = yaml.map_or(MapMode::Trinary, |y| y.mode);
    let mut pgm = picture_grey(rgba, width, height, mode)?;
    if yaml.is_none() && polarity == Polarity::Light {
        // (M − v)'s occupancy (M − (M − v))/M is v/M: negate's, exactly.
        for v in &mut pgm.values {
            *v = pgm.maxval - *v;
        }
    }
    ros_map(&pgm, yaml)
}

/// A picture as a scene (module doc): a map by map_server's rule (with `yaml`'s thresholds
/// when given: a YAML makes the picture a map whatever the rule says), or a photo by the
/// paper's pipeline, as [`DetectOptions::kind`] or the rule chooses. `opts.simplify` and
/// `opts.unknown_free` apply to maps.
pub fn read_picture(
    rgba: &[u8],
    width: u32,
    height: u32,
    opts: &DetectOptions,
    yaml: Option<&MapYaml>,
) -> Result<PictureScene, Error> {
    opts.validate()?;
    if yaml.is_some() {
        let map = picture_map(rgba, width, height, yaml, opts.polarity)?;
        return Ok(PictureScene {
            scene: map.scene(opts.unknown_free, opts.simplify),
            reading: Reading::new(true, "a map_server YAML names it"),
            map: Some(map),
        });
    }
    let mut detector = Detector::new();
    let found = detector.detect(rgba, width, height, opts)?;
    Ok(detected_scene(&found, &detector, opts))
}

/// The scene of a picture already detected: `found` from [`Detector::detect`] with `opts`,
/// and the `detector` that holds its grey and binary images (the app's engine keeps both).
/// A map's blocked mask is the detector's binary image (map_server's rule,
/// [`crate::detect::map_blocked_into`]), so this is [`read_picture`]'s scene without
/// detecting again.
pub fn detected_scene(
    found: &Detection,
    detector: &Detector,
    opts: &DetectOptions,
) -> PictureScene {
    let reading = Reading::new(found.map, found.reason.clone());
    let (w, h) = (found.width as usize, found.height as usize);
    if found.map {
        // Blocked pixels that are map_server's unknown stay unknown (blocked all the same),
        // so the scene's known box (Fit) is the PGM importer's for the same greys.
        let unknown = |g: u8| {
            let sum = 3 * g as u16;
            map_pixel_blocked(sum, opts.polarity, false)
                && !map_pixel_blocked(sum, opts.polarity, true)
        };
        let cells = (detector.binary().iter().zip(detector.gray()))
            .map(|(&b, &g)| match (b != 0, unknown(g)) {
                (false, _) => Cell::Free,
                (true, true) => Cell::Unknown,
                (true, false) => Cell::Occupied,
            })
            .collect();
        // The detector checked the size, and the binary image is w × h.
        if let Ok(map) = OccupancyMap::new(w, h, cells) {
            return PictureScene {
                scene: map.scene(false, opts.simplify),
                reading,
                map: Some(map),
            };
        }
    }
    let round = |v: f64| (v * 100.0).round() / 100.0;
    let obstacles: Vec<crate::geom::Ring> = found
        .polygons()
        .iter()
        .map(|poly| poly.iter().map(|p| pt(round(p.x), round(p.y))).collect())
        .collect();
    let (w, h) = (w as f64, h as f64);
    let start = pt((w * 0.03).round(), (h * 0.03).round());
    let goal = pt((w * 0.97).round(), (h * 0.97).round());
    let mut scene = Scene::new(start, goal, obstacles);
    scene.width = w;
    scene.height = h;
    PictureScene {
        scene,
        reading,
        map: None,
    }
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;
    use crate::detect::{DetectOptions, Detector, ImageKind, Polarity};

    #[test]
    fn a_map_read_by_the_detector_blocks_what_the_picture_importer_blocks() {
        // Colours and greys around map_server's thresholds, the same rule in both places.
        let (w, h) = (37u32, 23u32);
        let mut s = 0x9e37_79b9u32;
        let rgba: Vec<u8> = (0..w * h)
            .flat_map(|_| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                let base = [0u8, 89, 90, 166, 204, 205, 206, 207, 255][(s % 9) as usize];
                let tint = |k: u32| base.saturating_add(((s >> k) % 3) as u8);
                [tint(4), tint(8), base, 255]
            })
            .collect();
        for (polarity, unknown_free) in [
            (Polarity::Dark, false),
            (Polarity::Dark, true),
            (Polarity::Light, false),
        ] {
            let opts = DetectOptions {
                kind: ImageKind::Map,
                polarity,
                unknown_free,
                ..DetectOptions::default()
            };
            let mut d = Detector::new();
            d.detect(&rgba, w, h, &opts).unwrap();
            let map = picture_map(&rgba, w, h, None, polarity).unwrap();
            assert_eq!(
                d.binary(),
                &map.blocked(unknown_free)[..],
                "{polarity:?} {unknown_free}"
            );
        }
    }
}
