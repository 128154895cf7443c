//! The engine's maps (part of [`crate::wasm`], the one `#[wasm_bindgen]` place; converting
//! only): a detected picture's scene, ROS map_server maps (PGM with or without its YAML),
//! Moving AI grids, the map frame and waypoints.

use wasm_bindgen::prelude::*;

use super::{js_error, Engine};
use crate::wasm_convert as flat;

#[wasm_bindgen]
impl Engine {
    /// The scene of the last detected picture, read as [`Engine::detect`] read it (a map:
    /// rooms as holes, map_server's free rule, ends on free floor far apart; a photo: the
    /// turning points), as `{"scene":<scene JSON>,"kind":"map"|"photo","reason":"…"}`
    /// ([`crate::scene::picture::detected_scene`]); `options_json` is the detection's
    /// options (`simplify` applies). Throws before any detection.
    pub fn picture_scene(&self, options_json: &str) -> Result<String, JsError> {
        let opts = crate::detect::DetectOptions::from_json(options_json).map_err(js_error)?;
        let found = self
            .detection
            .as_ref()
            .ok_or_else(|| JsError::new("there is no detected picture"))?;
        Ok(crate::scene::picture::detected_scene(found, &self.detector, &opts).to_json())
    }

    /// Open a ROS map whose YAML names a picture (PNG, JPEG, BMP…): its RGBA pixels as the
    /// page decoded them (transparency on white) and the YAML's text, read as the PGM is
    /// ([`crate::scene::picture::picture_map`]: map_server's grey, the YAML's `negate`,
    /// `mode` and thresholds). `start_goal` as [`Engine::open_pgm`] takes it. Returns the
    /// scene JSON as [`Engine::open_pgm`] does, and stores that scene as
    /// [`Engine::set_scene`] would; on error the map opened before stays.
    pub fn open_picture_map(
        &mut self,
        rgba: &[u8],
        width: u32,
        height: u32,
        yaml: &str,
        options_json: &str,
        start_goal: &[f64],
    ) -> Result<String, JsError> {
        let opts = crate::detect::DetectOptions::from_json(options_json).map_err(js_error)?;
        let yaml = crate::scene::ros::parse_yaml(yaml).map_err(js_error)?;
        let map =
            crate::scene::picture::picture_map(rgba, width, height, Some(&yaml), opts.polarity)
                .map_err(js_error)?;
        self.open_map(map, &opts, start_goal)
    }

    /// Open a ROS map: the PGM's bytes and, when the user gave it, the YAML's text ("" for
    /// none: map_server's default thresholds, no scale, no frame). `options_json` is the
    /// detection options (`simplify`, `unknown_free` apply). `start_goal`: the scene's
    /// `[sx, sy, gx, gy]` (pixel-area frame, on the map) when the caller has them (a share
    /// link, an opened problem, a re-open), which spares the importer choosing them
    /// ([`crate::scene::occupancy::OccupancyMap::free_ends`]); empty to have them chosen.
    /// Returns the scene JSON (version 2: rooms as holes, `bounded`, `scale_m_per_px` and
    /// `frame` from the YAML) and stores that scene as [`Engine::set_scene`] would (the
    /// worker that opened it plans it without writing and reading its JSON again); on error
    /// (a bad `start_goal` too, its field named) the map opened before stays.
    pub fn open_pgm(
        &mut self,
        pgm: &[u8],
        yaml: &str,
        options_json: &str,
        start_goal: &[f64],
    ) -> Result<String, JsError> {
        use crate::scene::ros;
        let opts = crate::detect::DetectOptions::from_json(options_json).map_err(js_error)?;
        let yaml = if yaml.trim().is_empty() {
            None
        } else {
            Some(ros::parse_yaml(yaml).map_err(js_error)?)
        };
        let map = ros::ros_map(&ros::parse_pgm(pgm).map_err(js_error)?, yaml.as_ref())
            .map_err(js_error)?;
        self.open_map(map, &opts, start_goal)
    }

    /// Open a Moving AI `.map` text with each cell `cell_px` pixels (0: the default, 2);
    /// `start_goal` as [`Engine::open_pgm`] takes it (in pixels: a `.scen` problem's cells
    /// times `cell_px`). Returns and stores the scene as [`Engine::open_pgm`] does; on error
    /// the map stays. The scene is found on the cells
    /// ([`crate::scene::movingai::open_movingai`]): the map's pixels are never made unless
    /// `simplify` asks for them.
    pub fn open_movingai(
        &mut self,
        text: &str,
        cell_px: u32,
        options_json: &str,
        start_goal: &[f64],
    ) -> Result<String, JsError> {
        use crate::scene::movingai;
        let opts = crate::detect::DetectOptions::from_json(options_json).map_err(js_error)?;
        let n = if cell_px == 0 {
            movingai::CELL_PX_DEFAULT
        } else {
            cell_px as usize
        };
        let ends = flat::given_ends(start_goal).map_err(js_error)?;
        let (map, scene) =
            movingai::open_movingai(text, n, opts.simplify, ends).map_err(js_error)?;
        self.opened(map, n, scene, opts.simplify)
    }

    /// The "image" field of the YAML text (the PGM it names), to find the file that goes
    /// with a dropped YAML.
    pub fn yaml_image(yaml: &str) -> Result<String, JsError> {
        Ok(crate::scene::ros::parse_yaml(yaml).map_err(js_error)?.image)
    }

    /// The opened map as RGBA (free 254, unknown 205, occupied 0), a pixel of the scene
    /// each; empty when none.
    pub fn map_rgba(&self) -> Vec<u8> {
        self.map.as_ref().map_or(Vec::new(), |(m, n)| {
            m.upscaled(*n).map(|m| m.rgba()).unwrap_or_default()
        })
    }

    /// The opened map's width in pixels of the scene (0 when none).
    pub fn map_width(&self) -> u32 {
        self.map.as_ref().map_or(0, |(m, n)| (m.width * n) as u32)
    }

    /// The opened map's height in pixels of the scene (0 when none).
    pub fn map_height(&self) -> u32 {
        self.map.as_ref().map_or(0, |(m, n)| (m.height * n) as u32)
    }

    /// The stored scene's map frame as `[origin_x, origin_y, yaw, resolution, height_px]`
    /// (a picture with only a scale gets its bottom-left corner as origin); empty when the
    /// scene has neither.
    pub fn map_frame(&self) -> Vec<f64> {
        flat::frame(self.scene.as_ref()).map_or(Vec::new(), |f| flat::map_frame(&f).to_vec())
    }

    /// Pixel point → map point in metres `[x, y]` (empty without a frame), for the cursor.
    pub fn to_map(&self, x: f64, y: f64) -> Vec<f64> {
        flat::frame(self.scene.as_ref()).map_or(Vec::new(), |f| {
            let m = f.to_map(crate::geom::pt(x, y));
            vec![m.x, m.y]
        })
    }

    /// The last plan's path as waypoints in metres with headings: CSV (`x,y,yaw`) when
    /// `yaml` is false, a YAML list of poses when true; "" without a frame or a path.
    pub fn waypoints(&self, yaml: bool) -> String {
        match (flat::frame(self.scene.as_ref()), self.plan.as_ref()) {
            (Some(f), Some(plan)) => flat::waypoints_text(plan, &f, yaml),
            _ => String::new(),
        }
    }
}

impl Engine {
    /// Open `map` (each cell one pixel of the scene) with the ends `start_goal` names,
    /// else chosen ([`crate::scene::occupancy::OccupancyMap::scene_scaled`]), kept as
    /// [`Engine::opened`] keeps it.
    fn open_map(
        &mut self,
        map: crate::scene::occupancy::OccupancyMap,
        opts: &crate::detect::DetectOptions,
        start_goal: &[f64],
    ) -> Result<String, JsError> {
        let ends = flat::given_ends(start_goal).map_err(js_error)?;
        let scene = map.scene_scaled(1, opts.unknown_free, opts.simplify, ends);
        self.opened(map, 1, scene, opts.simplify)
    }

    /// Keep `map` (each cell `cell_px` pixels of the scene) as the map opened and `scene`,
    /// its scene, as the stored one, so the caller plans it without sending it back;
    /// returns the scene JSON. The scene is checked as [`Engine::set_scene`] checks one,
    /// but for what holds by construction: the exact crack rings (`simplify` 0) are valid
    /// rings and holes (a blocked region's outer ring and its rooms' rings, each room
    /// strictly inside and meeting no other ring, since free pixels touching at a corner
    /// are one free region and so one ring; tests/maps.rs reads such scenes back through
    /// every check), so only the numeric ranges are checked; a simplified scene is checked
    /// whole; the ends, given or chosen, must be on the map. On error nothing changes.
    fn opened(
        &mut self,
        map: crate::scene::occupancy::OccupancyMap,
        cell_px: usize,
        scene: crate::scene::Scene,
        simplify: f64,
    ) -> Result<String, JsError> {
        if simplify > 0.0 {
            scene.validate()
        } else {
            scene.check_ranges()
        }
        .and_then(|()| flat::ends_on_map(scene.start, scene.goal, scene.width, scene.height))
        .map_err(js_error)?;
        let json = scene.to_json();
        self.scene = Some(scene);
        self.only_ends = false;
        // (The same construction spares the first plan's tangle check.)
        self.simple_rings = simplify <= 0.0;
        self.map = Some((map, cell_px));
        Ok(json)
    }
}
