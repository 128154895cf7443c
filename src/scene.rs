//! The scene model: what the planner plans on, its JSON form (version 1) and the
//! share-link codec ([`link`]).
//!
//! JSON (pixel coordinates, y down); only `start`, `goal` and `obstacles` are required:
//! `{"version":1,"width":W,"height":H,"start":[x,y],"goal":[x,y],"obstacles":[[[x,y],…],…],
//!   "convexify":true,"margin":px,"vehicle":{…},"scale_m_per_px":s,
//!   "visibility":"exact"|"paper","search":"dijkstra"|"modified","smooth":false}`
//!
//! Strict: unknown fields, wrong types, NaN/∞ (which JSON cannot even spell) and polygons
//! with fewer than 3 distinct vertices are errors naming the field, e.g.
//! `scene: obstacles[3]: fewer than 3 distinct vertices`. `width`/`height` default to the
//! content's extent, `margin` to L_min/scale when `vehicle` and `scale_m_per_px` are given,
//! else 0. [`Scene::to_json`] writes every field, and [`Scene::from_json`] reads it back
//! equal.
//!
//! ```
//! use turnpath::scene::Scene;
//! let s = Scene::from_json(r#"{"start":[0,0],"goal":[9,9],"obstacles":[[[1,1],[4,1],[4,4]]]}"#).unwrap();
//! assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
//! ```

use crate::geom::{Point, Polygon};
use crate::stages::margin::Vehicle;
use crate::Error;
use serde_json::Value;

pub mod link;
pub mod movingai;
pub mod occupancy;
pub mod ros;

pub use crate::stages::path::SearchMethod;
pub use crate::stages::visibility::VisibilityMethod;

/// A planning problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub width: f64,
    pub height: f64,
    pub start: Point,
    pub goal: Point,
    /// Obstacles as given (either orientation; cleaned by the obstacles stage).
    pub obstacles: Vec<Polygon>,
    /// Replace each merged obstacle by its convex hull (the paper's model).
    pub convexify: bool,
    /// Safety band width in pixels, when given explicitly.
    pub margin: Option<f64>,
    pub vehicle: Option<Vehicle>,
    pub scale_m_per_px: Option<f64>,
    pub visibility: VisibilityMethod,
    pub search: SearchMethod,
    /// Round corners with arcs of radius ≥ R_min (car-like smoothing, beyond the paper).
    pub smooth: bool,
    /// The map frame of a ROS map (JSON `"frame":{"origin":[x,y,θ],"resolution":r,
    /// "height_px":H}`): pixel ↔ metres with y up, for waypoints and the cursor.
    pub frame: Option<occupancy::MapFrame>,
}

/// Largest number of obstacle vertices a scene may have (keeps every input plannable).
pub const MAX_SCENE_VERTICES: usize = 200_000;

fn bad(field: impl Into<String>, message: impl Into<String>) -> Error {
    Error::BadScene {
        field: field.into(),
        message: message.into(),
    }
}

fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

fn number(v: &Value, field: &str) -> Result<f64, Error> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        Some(_) => Err(bad(field, "must be a finite number")),
        None => Err(bad(
            field,
            format!("must be a number, not {}", type_name(v)),
        )),
    }
}

fn point(v: &Value, field: &str) -> Result<Point, Error> {
    match v.as_array() {
        Some(a) if a.len() == 2 => Ok(Point::new(
            number(&a[0], &format!("{field}[0]"))?,
            number(&a[1], &format!("{field}[1]"))?,
        )),
        _ => Err(bad(
            field,
            format!("must be a point [x, y], not {}", describe(v)),
        )),
    }
}

fn describe(v: &Value) -> String {
    match v.as_array() {
        Some(a) => format!("an array of {} items", a.len()),
        None => type_name(v).to_string(),
    }
}

fn boolean(v: &Value, field: &str) -> Result<bool, Error> {
    v.as_bool().ok_or_else(|| {
        bad(
            field,
            format!("must be true or false, not {}", type_name(v)),
        )
    })
}

/// Distinct vertices of a polygon (consecutive repeats and a closing repeat do not count).
fn distinct_vertices(poly: &[Point]) -> usize {
    let mut pts: Vec<(u64, u64)> = poly
        .iter()
        .map(|p| ((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits()))
        .collect();
    pts.sort_unstable();
    pts.dedup();
    pts.len()
}

/// Check one obstacle polygon given as points; `index` names it in errors.
pub fn validate_obstacle(poly: &[Point], index: usize) -> Result<(), Error> {
    let field = format!("obstacles[{index}]");
    if let Some(k) = poly
        .iter()
        .position(|p| !p.x.is_finite() || !p.y.is_finite())
    {
        return Err(bad(format!("{field}[{k}]"), "must be finite numbers"));
    }
    if distinct_vertices(poly) < 3 {
        return Err(bad(field, "fewer than 3 distinct vertices"));
    }
    Ok(())
}

fn json_num(x: f64) -> String {
    // Rust's Display is the shortest text that reads back to the same f64.
    let x = if x == 0.0 { 0.0 } else { x };
    format!("{x}")
}

pub(crate) fn json_point(out: &mut String, p: Point) {
    out.push('[');
    out.push_str(&json_num(p.x));
    out.push(',');
    out.push_str(&json_num(p.y));
    out.push(']');
}

pub(crate) fn json_f64(x: f64) -> String {
    if x.is_finite() {
        json_num(x)
    } else {
        "null".into()
    }
}

impl Scene {
    /// A scene with defaults for everything but the geometry.
    pub fn new(start: Point, goal: Point, obstacles: Vec<Polygon>) -> Scene {
        let mut s = Scene {
            width: 0.0,
            height: 0.0,
            start,
            goal,
            obstacles,
            convexify: true,
            margin: None,
            vehicle: None,
            scale_m_per_px: None,
            visibility: VisibilityMethod::Exact,
            search: SearchMethod::Dijkstra,
            smooth: false,
            frame: None,
        };
        (s.width, s.height) = s.content_extent();
        s
    }

    /// Width and height that hold the start, the goal and every obstacle.
    pub fn content_extent(&self) -> (f64, f64) {
        let mut w = self.start.x.max(self.goal.x);
        let mut h = self.start.y.max(self.goal.y);
        for p in self.obstacles.iter().flatten() {
            w = w.max(p.x);
            h = h.max(p.y);
        }
        (w.max(0.0), h.max(0.0))
    }

    /// Parse and validate the JSON form. Errors name the field, e.g. `obstacles[3]`.
    pub fn from_json(text: &str) -> Result<Scene, Error> {
        let root: Value =
            serde_json::from_str(text).map_err(|e| bad("", format!("not valid JSON: {e}")))?;
        let obj = root.as_object().ok_or_else(|| {
            bad(
                "",
                format!("must be a JSON object, not {}", type_name(&root)),
            )
        })?;
        const KNOWN: [&str; 13] = [
            "version",
            "width",
            "height",
            "start",
            "goal",
            "obstacles",
            "convexify",
            "margin",
            "vehicle",
            "scale_m_per_px",
            "visibility",
            "search",
            "smooth",
        ];
        // "frame" (a map's frame) is read by its own block below.
        if let Some(k) = obj
            .keys()
            .find(|k| !KNOWN.contains(&k.as_str()) && k.as_str() != "frame")
        {
            return Err(bad(k.as_str(), "unknown field (known: version, width, height, start, goal, obstacles, convexify, margin, vehicle, scale_m_per_px, visibility, search, smooth)"));
        }
        if let Some(v) = obj.get("version") {
            if v.as_u64() != Some(1) {
                return Err(bad(
                    "version",
                    format!("this turnpath reads version 1, not {v}"),
                ));
            }
        }
        let start = point(
            obj.get("start")
                .ok_or_else(|| bad("start", "missing (the start point [x, y])"))?,
            "start",
        )?;
        let goal = point(
            obj.get("goal")
                .ok_or_else(|| bad("goal", "missing (the goal point [x, y])"))?,
            "goal",
        )?;
        let obs_v = obj
            .get("obstacles")
            .ok_or_else(|| bad("obstacles", "missing (a list of polygons; [] for none)"))?;
        let obs_a = obs_v.as_array().ok_or_else(|| {
            bad(
                "obstacles",
                format!("must be a list of polygons, not {}", type_name(obs_v)),
            )
        })?;
        let mut obstacles = Vec::with_capacity(obs_a.len());
        let mut total = 0usize;
        for (i, pv) in obs_a.iter().enumerate() {
            let field = format!("obstacles[{i}]");
            let pa = pv.as_array().ok_or_else(|| {
                bad(
                    &field,
                    format!("must be a list of points, not {}", type_name(pv)),
                )
            })?;
            let mut poly = Vec::with_capacity(pa.len());
            for (j, qv) in pa.iter().enumerate() {
                poly.push(point(qv, &format!("{field}[{j}]"))?);
            }
            total += poly.len();
            if total > MAX_SCENE_VERTICES {
                return Err(bad(
                    "obstacles",
                    format!("more than {MAX_SCENE_VERTICES} vertices in all"),
                ));
            }
            validate_obstacle(&poly, i)?;
            obstacles.push(poly);
        }
        let mut scene = Scene::new(start, goal, obstacles);
        let (w, h) = scene.content_extent();
        scene.width = match obj.get("width") {
            Some(v) => number(v, "width")?,
            None => w,
        };
        scene.height = match obj.get("height") {
            Some(v) => number(v, "height")?,
            None => h,
        };
        if scene.width < 0.0 {
            return Err(bad("width", "must not be negative"));
        }
        if scene.height < 0.0 {
            return Err(bad("height", "must not be negative"));
        }
        if let Some(v) = obj.get("convexify") {
            scene.convexify = boolean(v, "convexify")?;
        }
        if let Some(v) = obj.get("smooth") {
            scene.smooth = boolean(v, "smooth")?;
        }
        if let Some(v) = obj.get("margin") {
            let m = number(v, "margin")?;
            if m < 0.0 {
                return Err(bad("margin", "must not be negative"));
            }
            scene.margin = Some(m);
        }
        if let Some(v) = obj.get("scale_m_per_px") {
            let s = number(v, "scale_m_per_px")?;
            if s <= 0.0 {
                return Err(bad("scale_m_per_px", "must be positive (metres per pixel)"));
            }
            scene.scale_m_per_px = Some(s);
        }
        if let Some(v) = obj.get("vehicle") {
            let o = v.as_object().ok_or_else(|| {
                bad(
                    "vehicle",
                    format!("must be an object, not {}", type_name(v)),
                )
            })?;
            const VK: [&str; 6] = [
                "wheelbase_m",
                "tread_m",
                "max_steer_deg",
                "length_m",
                "width_m",
                "turn_angle_deg",
            ];
            if let Some(k) = o.keys().find(|k| !VK.contains(&k.as_str())) {
                return Err(bad(format!("vehicle.{k}"), "unknown field (known: wheelbase_m, tread_m, max_steer_deg, length_m, width_m, turn_angle_deg)"));
            }
            let get = |k: &str| -> Result<f64, Error> {
                let f = format!("vehicle.{k}");
                number(o.get(k).ok_or_else(|| bad(&f, "missing"))?, &f)
            };
            let veh = Vehicle {
                wheelbase_m: get("wheelbase_m")?,
                tread_m: get("tread_m")?,
                max_steer_deg: get("max_steer_deg")?,
                length_m: get("length_m")?,
                width_m: get("width_m")?,
                turn_angle_deg: get("turn_angle_deg")?,
            };
            veh.validate()?;
            scene.vehicle = Some(veh);
        }
        for (key, dst) in [("visibility", 0), ("search", 1)] {
            if let Some(v) = obj.get(key) {
                let s = v
                    .as_str()
                    .ok_or_else(|| bad(key, format!("must be a string, not {}", type_name(v))))?;
                if dst == 0 {
                    scene.visibility = VisibilityMethod::parse(s).ok_or_else(|| {
                        bad(key, format!("must be \"exact\" or \"paper\", not {s:?}"))
                    })?;
                } else {
                    scene.search = SearchMethod::parse(s).ok_or_else(|| {
                        bad(
                            key,
                            format!("must be \"dijkstra\" or \"modified\", not {s:?}"),
                        )
                    })?;
                }
            }
        }
        if let Some(v) = obj.get("frame") {
            scene.frame = Some(occupancy::MapFrame::from_json(v)?);
        }
        Ok(scene)
    }

    /// Check a scene built in code (e.g. from the front end's drag frames) as
    /// [`Scene::from_json`] would.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, p) in [("start", self.start), ("goal", self.goal)] {
            if !p.x.is_finite() || !p.y.is_finite() {
                return Err(bad(name, "must be finite numbers"));
            }
        }
        for (i, poly) in self.obstacles.iter().enumerate() {
            validate_obstacle(poly, i)?;
        }
        if let Some(m) = self.margin {
            if !m.is_finite() || m < 0.0 {
                return Err(bad("margin", "must be a finite number ≥ 0"));
            }
        }
        if let Some(v) = &self.vehicle {
            v.validate()?;
        }
        Ok(())
    }

    /// The JSON form (version 1), which [`Scene::from_json`] reads back equal.
    pub fn to_json(&self) -> String {
        let mut o =
            String::with_capacity(64 + self.obstacles.iter().map(|p| p.len() * 24).sum::<usize>());
        o.push_str("{\"version\":1,\"width\":");
        o.push_str(&json_num(self.width));
        o.push_str(",\"height\":");
        o.push_str(&json_num(self.height));
        o.push_str(",\"start\":");
        json_point(&mut o, self.start);
        o.push_str(",\"goal\":");
        json_point(&mut o, self.goal);
        o.push_str(",\"obstacles\":[");
        for (i, poly) in self.obstacles.iter().enumerate() {
            if i > 0 {
                o.push(',');
            }
            o.push('[');
            for (j, &p) in poly.iter().enumerate() {
                if j > 0 {
                    o.push(',');
                }
                json_point(&mut o, p);
            }
            o.push(']');
        }
        o.push_str("],\"convexify\":");
        o.push_str(if self.convexify { "true" } else { "false" });
        if let Some(m) = self.margin {
            o.push_str(",\"margin\":");
            o.push_str(&json_num(m));
        }
        if let Some(v) = &self.vehicle {
            o.push_str(&format!(
                ",\"vehicle\":{{\"wheelbase_m\":{},\"tread_m\":{},\"max_steer_deg\":{},\"length_m\":{},\"width_m\":{},\"turn_angle_deg\":{}}}",
                json_num(v.wheelbase_m),
                json_num(v.tread_m),
                json_num(v.max_steer_deg),
                json_num(v.length_m),
                json_num(v.width_m),
                json_num(v.turn_angle_deg)
            ));
        }
        if let Some(s) = self.scale_m_per_px {
            o.push_str(",\"scale_m_per_px\":");
            o.push_str(&json_num(s));
        }
        if let Some(f) = &self.frame {
            o.push_str(",\"frame\":");
            o.push_str(&f.to_json());
        }
        o.push_str(&format!(
            ",\"visibility\":\"{}\",\"search\":\"{}\",\"smooth\":{}}}",
            self.visibility.name(),
            self.search.name(),
            self.smooth
        ));
        o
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
            e(&format!(r#"{{{base},"obstacles":[],"version":2}}"#)).starts_with("scene: version:")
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
}
