//! The scene model: what the planner plans on, its JSON form (versions 1 to 3) and the
//! share-link codec ([`link`]).
//!
//! JSON (pixel-area frame: pixel i covers [i, i+1], y down unless `y_up`); only `start`, `goal` and
//! `obstacles` are required:
//! `{"version":2,"width":W,"height":H,"start":[x,y],"goal":[x,y],
//!   "obstacles":[[[x,y],…], {"outer":[[x,y],…],"holes":[[[x,y],…],…]}, …],
//!   "bounded":true,"convexify":true,"margin":px,"vehicle":{…},"scale_m_per_px":s,
//!   "visibility":"exact"|"paper","search":"dijkstra"|"modified","smooth":false,
//!   "units":"px"|"m"|"paper"|"cell"|label,"y_up":false,"map":true,"px_per_unit":n,
//!   "known":[x0,y0,x1,y1]}`
//!
//! `units` and `y_up` are for people and the view only (what a coordinate unit is, which
//! way y points; the paper's figures use `"units":"paper","y_up":true`); both are
//! optional and written back only when set, so older scenes read and write unchanged.
//!
//! **Version 2** adds two things to version 1, which is read unchanged:
//!
//! * **Obstacles with holes.** An entry of `obstacles` is either a simple polygon
//!   `[[x,y],…]` (as in v1) or `{"outer":[[x,y],…],"holes":[ring,…]}`: a wall whose holes
//!   are free rooms. A hole ring lies strictly inside its outer ring (no contact, not even
//!   at a point), the holes of one obstacle do not touch or overlap each other, and an
//!   obstacle standing inside a room is a separate entry of `obstacles` (rooms in walls in
//!   rooms nest to any depth this way). Rings may have either orientation. The object form
//!   needs `"version":2`.
//! * **`bounded`**: whether the world box [0, width] × [0, height] is a wall (no path
//!   leaves it). Default `true` in version 2, `false` in version 1 (old scenes keep their
//!   old answers).
//!
//! **Version 3** adds two fields to version 2 (which is read unchanged; both need
//! `"version":3`):
//!
//! * **`"map":true`**: the scene is a map (an occupancy grid, a map picture, a Moving AI
//!   grid), as every map importer writes it. The nudge (an end in a wall moves to the
//!   nearest free floor) and the why-rules read this marker ([`Scene::is_map`]); a v1/v2
//!   scene reads as `map: false`, whatever its `bounded` and `convexify`.
//! * **`"px_per_unit":n`**: pixels per unit of `units`, so a page can show lengths in the
//!   map's own unit: a Moving AI map at 2 px per cell is `"units":"cell","px_per_unit":2`,
//!   a ROS map with a frame `"units":"m","px_per_unit":1/resolution`. Coordinates stay in
//!   pixels.
//! * **`"known":[x0,y0,x1,y1]`**: the box of a map's known pixels (not unknown), which the
//!   page's Fit frames; `x0 ≤ x1`, `y0 ≤ y1`, coordinates in range.
//!
//! [`Scene::to_json`] writes version 3 only when one of them is set, so older scenes write
//! as before; the share link carries both ([`link`], format v3).
//!
//! Strict: unknown fields, repeated keys, wrong types, NaN/∞ (which JSON cannot even
//! spell), rings with fewer than 3 distinct vertices or with no area (all vertices on one
//! line) and numbers outside the ranges of [`crate::limits`] are errors naming the field
//! (a leading UTF-8 byte-order mark is skipped), e.g.
//! `scene: obstacles[3]: fewer than 3 distinct vertices` or
//! `scene: obstacles[2].holes[0]: not strictly inside the outer ring`. `width`/`height`
//! default to the content's extent, `margin` to L_min/scale when `vehicle` and
//! `scale_m_per_px` are given, else 0. [`Scene::to_json`] (numbers as the shortest text that reads back equal) writes version 1 exactly as
//! before when no obstacle has holes and the scene is not bounded (so older readers and
//! saved files stay as they were), else version 2 with `bounded` spelled out; either way
//! [`Scene::from_json`] reads it back equal.
//!
//! ```
//! use turnpath::scene::Scene;
//! let s = Scene::from_json(r#"{"start":[0,0],"goal":[9,9],"obstacles":[[[1,1],[4,1],[4,4]]]}"#).unwrap();
//! assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
//! ```

use crate::geom::{Point, Polygon, Ring};
use crate::stages::margin::Vehicle;
use crate::Error;

pub mod link;
pub mod movingai;
pub mod occupancy;
pub mod picture;
pub mod ros;
pub mod svg;
pub mod units;
pub(crate) mod json; // crate-visible: [`json::Num`] prints numbers for every JSON writer
mod strict;
mod validate;

use json::*;
pub use validate::{validate_holes, validate_obstacle, validate_units};

pub use crate::stages::path::SearchMethod;
pub use crate::stages::visibility::VisibilityMethod;

/// A planning problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Map width in pixels (pixel-area frame).
    pub width: f64,
    /// Map height in pixels.
    pub height: f64,
    /// Start point D1 (pixel-area frame).
    pub start: Point,
    /// Goal point Dk (pixel-area frame).
    pub goal: Point,
    /// Obstacles as given (either orientation; cleaned by the obstacles stage): each one's
    /// exterior ring and its holes, the free rooms inside it. Each hole lies strictly
    /// inside its obstacle's exterior, and the rings of one obstacle do not touch (see the
    /// module doc); an obstacle inside a room is a separate obstacle.
    pub obstacles: Vec<Polygon>,
    /// The world box [0, width] × [0, height] is a wall: no path leaves it, and a start or
    /// goal outside it is refused (`true` by default for version-2 scenes and scenes made
    /// from pictures; `false` for version 1 and [`Scene::new`]).
    pub bounded: bool,
    /// Replace each merged obstacle by its convex hull (the paper's model).
    pub convexify: bool,
    /// Safety band width in pixels, when given explicitly.
    pub margin: Option<f64>,
    /// The vehicle, for the band width and smoothing.
    pub vehicle: Option<Vehicle>,
    /// Metres per pixel, to turn the vehicle's metres into pixels.
    pub scale_m_per_px: Option<f64>,
    /// The forbidden-path test: exact, or the paper's detection points.
    pub visibility: VisibilityMethod,
    /// The search: Dijkstra, or the paper's modified Dijkstra.
    pub search: SearchMethod,
    /// Round corners with arcs of radius ≥ R_min (car-like smoothing, beyond the paper).
    pub smooth: bool,
    /// The map frame of a ROS map (JSON `"frame":{"origin":[x,y,θ],"resolution":r,
    /// "height_px":H}`): pixel ↔ metres with y up, for waypoints and the cursor.
    pub frame: Option<occupancy::MapFrame>,
    /// The scene is a map (JSON `"map":true`, version 3): an occupancy grid, a map picture,
    /// a Moving AI grid. The map importers set it; the nudge and the why-rules read it
    /// ([`Scene::is_map`]) instead of guessing from `bounded` and `convexify`.
    pub map: bool,
    /// Pixels per unit of `units` (JSON `"px_per_unit"`, version 3): 2 for a Moving AI map
    /// of 2 px per cell (`units: "cell"`), 1/resolution for a ROS map with a frame
    /// (`units: "m"`), so the page can show the map's own unit.
    pub px_per_unit: Option<f64>,
    /// The known part of a map (JSON `"known":[x0,y0,x1,y1]`, version 3): the box of the
    /// pixels that are not unknown, from the occupancy grid when the map is opened. The
    /// page's Fit frames it rather than the whole picture (a ROS map is mostly unknown
    /// border); the planner does not read it.
    pub known: Option<[f64; 4]>,
    // -- presentation: words and orientation only; the planner reads neither ------------
    /// What one coordinate unit is, for people: `"px"` (the meaning when absent), `"m"`,
    /// `"paper"` (the paper's own unnamed units) or another short label.
    pub units: Option<String>,
    /// Whether y points up (the paper's figures) rather than down (pictures).
    pub y_up: bool,
}

/// Smallest `px_per_unit` (a unit of 1000 px: 1/the largest scale in m/px).
pub const MIN_PX_PER_UNIT: f64 = 1e-3;
/// Largest `px_per_unit` (1/the smallest scale in m/px).
pub const MAX_PX_PER_UNIT: f64 = 1e6;

/// Longest `units` label a scene may carry.
pub const MAX_UNITS_LABEL: usize = 16;

/// Largest number of obstacle vertices a scene may have: a bound on what a reader holds
/// (16 bytes a vertex, some 30 MB of JSON), not on what plans. Whether a scene is too
/// large to plan is the planner's work cap's to say ("too large to plan exactly", see
/// [`crate::stages::visibility::MAX_WORK`]): a 700 × 700 noisy map (some 350,000) reads.
pub const MAX_SCENE_VERTICES: usize = 2_000_000;

impl Scene {
    /// A scene with defaults for everything but the geometry (obstacles as polygons, or
    /// as rings for obstacles without holes).
    pub fn new<P: Into<Polygon>>(start: Point, goal: Point, obstacles: Vec<P>) -> Scene {
        let mut s = Scene {
            width: 0.0,
            height: 0.0,
            start,
            goal,
            obstacles: obstacles.into_iter().map(Into::into).collect(),
            bounded: false,
            convexify: true,
            margin: None,
            vehicle: None,
            scale_m_per_px: None,
            visibility: VisibilityMethod::Exact,
            search: SearchMethod::Dijkstra,
            smooth: false,
            frame: None,
            map: false,
            px_per_unit: None,
            known: None,
            units: None,
            y_up: false,
        };
        (s.width, s.height) = s.content_extent();
        s
    }

    /// The obstacle whose solid part holds `p` strictly inside (outside its holes), by the
    /// nonzero rule; `None` on free floor or on an outline.
    pub fn solid_at(&self, p: Point) -> Option<usize> {
        self.obstacles.iter().position(|o| o.contains(p))
    }

    /// Whether the scene is a map's: the explicit marker `map` that every map importer
    /// sets (a v1/v2 scene is never a map). The nudge and the why-rules ask this.
    pub fn is_map(&self) -> bool {
        self.map
    }

    /// Whether some obstacle has a hole.
    pub fn has_holes(&self) -> bool {
        self.obstacles.iter().any(Polygon::has_holes)
    }

    /// Width and height that hold the start, the goal and every obstacle.
    pub fn content_extent(&self) -> (f64, f64) {
        let mut w = self.start.x.max(self.goal.x);
        let mut h = self.start.y.max(self.goal.y);
        for p in self.obstacles.iter().flat_map(|o| &o.exterior) {
            w = w.max(p.x);
            h = h.max(p.y);
        }
        (w.max(0.0), h.max(0.0))
    }

    /// The margin the planner uses: `margin` if given, else L_min from the vehicle and
    /// scale when both are given, else 0.
    pub fn effective_margin(&self) -> f64 {
        if let Some(m) = self.margin {
            return m;
        }
        match (self.vehicle, self.scale_m_per_px) {
            (Some(v), Some(s)) if s > 0.0 => (v.l_min_m() / s).max(0.0),
            _ => 0.0,
        }
    }

    /// R_min in pixels (0 without a vehicle and scale).
    pub fn r_min_px(&self) -> f64 {
        match (self.vehicle, self.scale_m_per_px) {
            (Some(v), Some(s)) if s > 0.0 => (v.r_min_m() / s).max(0.0),
            _ => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    const FULL: &str = r#"{"version":1,"width":100,"height":80,"start":[0,0],"goal":[25.5,25],
      "obstacles":[[[5,5],[3,9],[5,13]],[[14,15],[13,16],[17,23.25]]],"convexify":false,"margin":1.5,
      "vehicle":{"wheelbase_m":1.5,"tread_m":0.75,"max_steer_deg":25,"length_m":2,"width_m":1,"turn_angle_deg":90},
      "scale_m_per_px":0.1,"visibility":"paper","search":"modified","smooth":true}"#;

    #[test]
    fn round_trips() {
        let s = Scene::from_json(FULL).unwrap();
        assert_eq!(s.goal, pt(25.5, 25.0));
        assert!(!s.convexify && s.smooth && s.visibility == VisibilityMethod::Paper);
        assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
        let m =
            Scene::from_json(r#"{"start":[0,0],"goal":[9,9],"obstacles":[[[1,1],[2,1],[2,3]]]}"#)
                .unwrap();
        assert_eq!((m.width, m.height), (9.0, 9.0));
        assert!(m.convexify && m.margin.is_none());
        assert_eq!(Scene::from_json(&m.to_json()).unwrap(), m);
    }

    #[test]
    fn errors_name_the_field() {
        let e = |t: &str| Scene::from_json(t).unwrap_err().to_string();
        let base = r#""start":[0,0],"goal":[1,1]"#;
        assert_eq!(
            e(&format!(
                r#"{{{base},"obstacles":[[[0,0],[1,0],[1,1]],[[1,1],[1,1],[2,2]]]}}"#
            )),
            "scene: obstacles[1]: fewer than 3 distinct vertices"
        );
        assert!(e(&format!(r#"{{{base},"obstacles":[],"colour":1}}"#))
            .starts_with("scene: colour: unknown field"));
        assert!(e(&format!(
            r#"{{{base},"obstacles":[[[0,0],[1,"a"],[1,1]]]}}"#
        ))
        .starts_with("scene: obstacles[0][1][1]: must be a number"));
        assert!(e(&format!(
            r#"{{{base},"obstacles":[[[0,0],[1e999,0],[1,1]]]}}"#
        ))
        .starts_with("scene:"));
        assert!(e(r#"{"goal":[1,1],"obstacles":[]}"#).starts_with("scene: start: missing"));
        assert!(
            e(&format!(r#"{{{base},"obstacles":[],"margin":-1}}"#)).starts_with("scene: margin:")
        );
        assert!(e(&format!(r#"{{{base},"obstacles":[],"search":"astar"}}"#))
            .starts_with("scene: search:"));
        assert!(
            e(&format!(r#"{{{base},"obstacles":[],"version":4}}"#)).starts_with("scene: version:")
        );
        assert!(e("[1,2]").starts_with("scene: must be a JSON object"));
    }

    #[test]
    fn margin_from_vehicle() {
        let mut s = Scene::from_json(FULL).unwrap();
        assert_eq!(s.effective_margin(), 1.5);
        s.margin = None;
        let v = s.vehicle.unwrap();
        assert!((s.effective_margin() - v.l_min_m() / 0.1).abs() < 1e-12);
        assert!((s.r_min_px() - v.r_min_m() / 0.1).abs() < 1e-12);
    }

    #[test]
    fn units_and_y_up_read_validate_and_write_back() {
        let s = Scene::from_json(
            r#"{"start":[0,0],"goal":[25,25],"obstacles":[],"units":"paper","y_up":true}"#,
        )
        .unwrap();
        assert_eq!((s.units.as_deref(), s.y_up), (Some("paper"), true));
        assert!(
            s.to_json().ends_with(r#","units":"paper","y_up":true}"#),
            "{}",
            s.to_json()
        );
        assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
        // Absent: read as before, and not written.
        let old = Scene::from_json(r#"{"start":[0,0],"goal":[9,9],"obstacles":[]}"#).unwrap();
        assert_eq!((old.units.as_deref(), old.y_up), (None, false));
        assert!(!old.to_json().contains("units") && !old.to_json().contains("y_up"));
        for (bad_json, want) in [
            (
                r#""units":"""#,
                "scene: units: must be 1 to 16 printable characters",
            ),
            (r#""units":3"#, "scene: units: must be a string"),
            (r#""y_up":"yes""#, "scene: y_up: must be true or false"),
        ] {
            let text = format!(r#"{{"start":[0,0],"goal":[9,9],"obstacles":[],{bad_json}}}"#);
            let e = Scene::from_json(&text).unwrap_err().to_string();
            assert!(e.starts_with(want), "{e}");
        }
    }

    #[test]
    fn extreme_numbers_are_refused_naming_the_field() {
        let e = |t: &str| Scene::from_json(t).unwrap_err().to_string();
        let tri = r#""obstacles":[[[40,40],[60,40],[50,60]]]"#;
        let base = format!(r#""start":[0,0],"goal":[100,100],{tri}"#);
        // The issue's examples: each made an obstacle vanish or walled everything in.
        assert!(e(&format!(r#"{{{base},"margin":5e154}}"#)).starts_with("scene: margin: 5e154 px"));
        let veh = r#""vehicle":{"wheelbase_m":1.5,"tread_m":0.75,"max_steer_deg":1e-300,"length_m":2,"width_m":1,"turn_angle_deg":90}"#;
        assert!(e(&format!(r#"{{{base},{veh},"scale_m_per_px":0.05}}"#))
            .starts_with("scene: vehicle.max_steer_deg: 1e-300 °"));
        let veh = veh.replace("1e-300", "25");
        assert!(e(&format!(r#"{{{base},{veh},"scale_m_per_px":1e-300}}"#))
            .starts_with("scene: scale_m_per_px: 1e-300 m/px"));
        // A scale that makes the derived band too wide is named too.
        assert!(e(&format!(r#"{{{base},{veh},"scale_m_per_px":1e-6}}"#))
            .starts_with("scene: scale_m_per_px: with this vehicle"));
        assert!(e(r#"{"start":[0,0],"goal":[1e154,1e154],"obstacles":[]}"#)
            .starts_with("scene: goal[0]: 1e154 is beyond ±1000000 px"));
        assert!(e(
            r#"{"start":[0,0],"goal":[1,1],"obstacles":[[[1e-163,0],[2e-163,0],[1e-163,1e-163]]]}"#
        )
        // (Read correctly rounded since serde_json's float_roundtrip: 1e-163, not
        // 1.0000000000000001e-163.)
        .starts_with("scene: obstacles[0][0][0]: 1e-163 is nearer zero"));
        // At the edges of the ranges a scene is accepted.
        let ok = r#"{"start":[-1e6,0],"goal":[1e6,1e-6],"obstacles":[[[0,0],[1,0],[0,1]]],"margin":1e6}"#;
        assert!(Scene::from_json(ok).is_ok());
        // A scene built in code is held to the same contract.
        let mut s = Scene::from_json(ok).unwrap();
        s.margin = Some(1e-300);
        assert!(s
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("scene: margin:"));
    }

    #[test]
    fn zero_area_obstacles_are_refused() {
        let e = Scene::from_json(
            r#"{"start":[0,0],"goal":[9,9],"obstacles":[[[0,5],[5,5],[9,5],[2,5]]]}"#,
        )
        .unwrap_err()
        .to_string();
        assert_eq!(
            e,
            "scene: obstacles[0]: has no area (every vertex is on one line): draw a wall as a thin polygon"
        );
    }

    #[test]
    fn repeated_keys_refused_bom_skipped_numbers_short() {
        let e = Scene::from_json(
            r#"{"start":[0,0],"goal":[1,1],"obstacles":[],"margin":1,"margin":9}"#,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.starts_with("scene: not valid JSON: the key \"margin\" appears twice"),
            "{e}"
        );
        let s =
            Scene::from_json("\u{feff}{\"start\":[0,0],\"goal\":[1,1],\"obstacles\":[]}").unwrap();
        assert_eq!(s.goal, crate::geom::pt(1.0, 1.0));
    }

    #[test]
    fn the_writer_gives_valid_json_for_every_number() {
        // A scene built by hand may hold what no reader accepts: it is written as null (not
        // the invalid text `NaN`), and reading it back names the field.
        let mut s = Scene::from_json(r#"{"start":[0,0],"goal":[9,9],"obstacles":[]}"#).unwrap();
        s.width = f64::NAN;
        s.margin = Some(f64::INFINITY);
        let text = s.to_json();
        let v: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
        assert!(v["width"].is_null() && v["margin"].is_null(), "{text}");
        let e = Scene::from_json(&text).unwrap_err().to_string();
        assert!(e.contains("width"), "{e}");
        // Finite numbers print as json_num does: the exponent form at the extremes…
        s.width = 1e21;
        s.margin = Some(1e-7);
        let text = s.to_json();
        assert!(
            text.contains(r#""width":1e21"#) && text.contains(r#""margin":1e-7"#),
            "{text}"
        );
        // …plain decimals between, and a scene in range reads back equal.
        s.width = 1e6;
        s.margin = Some(0.5);
        s.start = crate::geom::pt(0.1 + 0.2, -0.0);
        let text = s.to_json();
        assert!(
            text.contains(r#""width":1000000,"#)
                && text.contains(r#""start":[0.30000000000000004,0]"#),
            "{text}"
        );
        assert_eq!(Scene::from_json(&text).unwrap(), s);
    }

    const ROOMS: &str = r#"{"version":2,"start":[2,2],"goal":[15,15],"obstacles":[
      {"outer":[[0,0],[20,0],[20,20],[0,20]],"holes":[[[1,1],[9,1],[9,9],[1,9]],[[11,11],[19,11],[19,19],[11,19]]]},
      [[4,4],[6,4],[6,6]]]}"#;

    #[test]
    fn version_2_reads_holes_and_bounded() {
        let s = Scene::from_json(ROOMS).unwrap();
        assert_eq!(s.obstacles.len(), 2);
        assert_eq!(s.obstacles[0].interiors.len(), 2);
        assert!(s.obstacles[1].interiors.is_empty());
        assert!(s.bounded && s.has_holes());
        let text = s.to_json();
        assert!(text.starts_with("{\"version\":2,") && text.contains("\"bounded\":true"));
        assert_eq!(Scene::from_json(&text).unwrap(), s);
        // Unbounded with holes stays v2; bounded without holes is v2 too.
        let mut t = s.clone();
        t.bounded = false;
        assert_eq!(Scene::from_json(&t.to_json()).unwrap(), t);
        let mut u = Scene::from_json(FULL).unwrap();
        assert!(!u.bounded && !u.has_holes());
        assert!(u.to_json().starts_with("{\"version\":1,"));
        assert!(!u.to_json().contains("bounded"));
        u.bounded = true;
        assert!(u.to_json().starts_with("{\"version\":2,"));
        assert_eq!(Scene::from_json(&u.to_json()).unwrap(), u);
        // A v2 scene may spell its obstacles the v1 way and still be bounded by default.
        let v =
            Scene::from_json(r#"{"version":2,"start":[0,0],"goal":[1,1],"obstacles":[]}"#).unwrap();
        assert!(v.bounded && !v.has_holes());
        // A polygon without holes equals its ring as a plain obstacle.
        let ring = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(0.0, 1.0)];
        let w = Scene::new(
            pt(0.0, 0.0),
            pt(1.0, 1.0),
            vec![Polygon::new(ring.clone(), vec![])],
        );
        assert_eq!(w, Scene::new(pt(0.0, 0.0), pt(1.0, 1.0), vec![ring]));
    }

    #[test]
    fn version_3_reads_the_map_marker_and_px_per_unit() {
        let text = r#"{"version":3,"start":[1,1],"goal":[5,5],"obstacles":[],"map":true,
          "units":"cell","px_per_unit":2}"#;
        let s = Scene::from_json(text).unwrap();
        assert!(s.map && s.is_map() && s.bounded);
        assert_eq!(s.px_per_unit, Some(2.0));
        let out = s.to_json();
        assert!(out.starts_with("{\"version\":3,"), "{out}");
        assert!(out.contains(r#""map":true"#) && out.contains(r#""px_per_unit":2"#));
        assert_eq!(Scene::from_json(&out).unwrap(), s);
        // Either field alone makes it v3.
        let mut t = s.clone();
        t.map = false;
        assert!(t.to_json().starts_with("{\"version\":3,") && !t.to_json().contains("\"map\""));
        assert_eq!(Scene::from_json(&t.to_json()).unwrap(), t);
        // A v2 scene that looks like a map (bounded, not convexified) is not one.
        let v2 = Scene::from_json(
            r#"{"version":2,"start":[1,1],"goal":[5,5],"obstacles":[],"convexify":false}"#,
        )
        .unwrap();
        assert!(v2.bounded && !v2.convexify && !v2.is_map());
        assert!(v2.to_json().starts_with("{\"version\":2,"));
        let e = |t: &str| Scene::from_json(t).unwrap_err().to_string();
        assert!(
            e(r#"{"version":2,"start":[0,0],"goal":[1,1],"obstacles":[],"map":true}"#)
                .starts_with("scene: map: needs \"version\":3")
        );
        assert!(
            e(r#"{"start":[0,0],"goal":[1,1],"obstacles":[],"px_per_unit":2}"#)
                .starts_with("scene: px_per_unit: needs")
        );
        assert!(
            e(r#"{"version":3,"start":[0,0],"goal":[1,1],"obstacles":[],"map":1}"#)
                .starts_with("scene: map: must be true or false")
        );
        assert!(
            e(r#"{"version":3,"start":[0,0],"goal":[1,1],"obstacles":[],"px_per_unit":0}"#)
                .starts_with("scene: px_per_unit: 0 px per unit is outside")
        );
        assert!(
            e(r#"{"version":4,"start":[0,0],"goal":[1,1],"obstacles":[]}"#)
                .starts_with("scene: version: this turnpath reads versions 1 to 3")
        );
    }

    #[test]
    fn the_known_box_reads_writes_and_is_checked() {
        let text = r#"{"version":3,"start":[1,1],"goal":[5,5],"obstacles":[],"map":true,
          "known":[1,2,30,40]}"#;
        let s = Scene::from_json(text).unwrap();
        assert_eq!(s.known, Some([1.0, 2.0, 30.0, 40.0]));
        assert!(s.to_json().contains(r#""known":[1,2,30,40]"#));
        assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
        let e = |t: &str| Scene::from_json(t).unwrap_err().to_string();
        let base = r#""start":[0,0],"goal":[1,1],"obstacles":[]"#;
        assert!(e(&format!(r#"{{{base},"known":[0,0,1,1]}}"#))
            .starts_with("scene: known: needs \"version\":3"));
        assert!(e(&format!(r#"{{"version":3,{base},"known":[0,0,1]}}"#))
            .starts_with("scene: known: must be a box"));
        assert!(e(&format!(r#"{{"version":3,{base},"known":[5,0,1,1]}}"#))
            .starts_with("scene: known: the box's corners are swapped"));
        assert!(e(&format!(r#"{{"version":3,{base},"known":[0,0,1,"a"]}}"#))
            .starts_with("scene: known[3]: must be a"));
        // A ROS map with an unknown border gets the box of its known cells.
        use occupancy::{Cell, OccupancyMap};
        let (w, h) = (10, 8);
        let cells = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, i / w);
                if (2..7).contains(&x) && (1..5).contains(&y) {
                    if x == 2 {
                        Cell::Occupied
                    } else {
                        Cell::Free
                    }
                } else {
                    Cell::Unknown
                }
            })
            .collect();
        let map = OccupancyMap::new(w, h, cells).unwrap();
        assert_eq!(map.known_box(), Some([2.0, 1.0, 7.0, 5.0]));
        assert_eq!(map.scene(false, 0.0).known, Some([2.0, 1.0, 7.0, 5.0]));
        let all_known = OccupancyMap::new(2, 2, vec![Cell::Free; 4]).unwrap();
        assert_eq!(all_known.known_box(), None);
    }

    #[test]
    fn bad_holes_name_the_field() {
        let e = |obs: &str| {
            Scene::from_json(&format!(
                r#"{{"version":2,"start":[0,0],"goal":[1,1],"obstacles":[[[30,30],[31,30],[31,31]],{obs}]}}"#
            ))
            .unwrap_err()
            .to_string()
        };
        let sq = r#"[[0,0],[20,0],[20,20],[0,20]]"#;
        assert_eq!(
            e(&format!(
                r#"{{"outer":{sq},"holes":[[[1,1],[2,2],[1,1]]]}}"#
            )),
            "scene: obstacles[1].holes[0]: fewer than 3 distinct vertices"
        );
        assert!(e(&format!(
            r#"{{"outer":{sq},"holes":[[[30,1],[32,1],[32,3]]]}}"#
        ))
        .starts_with("scene: obstacles[1].holes[0]: not strictly inside"));
        assert!(e(&format!(
            r#"{{"outer":{sq},"holes":[[[0,1],[5,1],[5,5]]]}}"#
        ))
        .starts_with("scene: obstacles[1].holes[0]: touches or crosses the outer ring"));
        // A bow-tie outer ring with a hole in one lobe.
        assert!(
            e(r#"{"outer":[[0,0],[20,20],[20,0],[0,20]],"holes":[[[1,5],[2,5],[2,6]]]}"#)
                .starts_with("scene: obstacles[1]: crosses itself")
        );
        assert!(e(&format!(
            r#"{{"outer":{sq},"holes":[[[1,1],[9,1],[9,9]],[[5,2],[12,2],[12,8]]]}}"#
        ))
        .starts_with("scene: obstacles[1].holes[1]: touches or crosses holes[0]"));
        assert!(e(&format!(
            r#"{{"outer":{sq},"holes":[[[1,1],[9,1],[9,9],[1,9]],[[3,4],[4,4],[4,5]]]}}"#
        ))
        .starts_with("scene: obstacles[1].holes[1]: lies inside holes[0]"));
        assert!(e(&format!(
            r#"{{"outer":{sq},"holes":[[[1,1],[2,"x"],[1,2]]]}}"#
        ))
        .starts_with("scene: obstacles[1].holes[0][1][1]: must be a number"));
        assert!(e(r#"{"holes":[]}"#).starts_with("scene: obstacles[1].outer: missing"));
        assert!(e(&format!(r#"{{"outer":{sq},"rooms":[]}}"#))
            .starts_with("scene: obstacles[1].rooms: unknown field"));
        let v1 = Scene::from_json(&format!(
            r#"{{"start":[0,0],"goal":[1,1],"obstacles":[{{"outer":{sq}}}]}}"#
        ))
        .unwrap_err()
        .to_string();
        assert!(
            v1.starts_with("scene: obstacles[0]: an obstacle with holes"),
            "{v1}"
        );
        // Scenes built in code are held to the same rules.
        let mut s = Scene::from_json(ROOMS).unwrap();
        s.obstacles[0].interiors[1][0] = pt(30.0, 30.0);
        assert!(s
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("scene: obstacles[0].holes[1]:"));
    }
}
