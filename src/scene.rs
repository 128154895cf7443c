//! The scene model: what the planner plans on, its JSON form (versions 1 and 2) and the
//! share-link codec ([`link`]).
//!
//! JSON (pixel-area frame: pixel i covers [i, i+1], y down); only `start`, `goal` and
//! `obstacles` are required:
//! `{"version":2,"width":W,"height":H,"start":[x,y],"goal":[x,y],
//!   "obstacles":[[[x,y],…], {"outer":[[x,y],…],"holes":[[[x,y],…],…]}, …],
//!   "bounded":true,"convexify":true,"margin":px,"vehicle":{…},"scale_m_per_px":s,
//!   "visibility":"exact"|"paper","search":"dijkstra"|"modified","smooth":false}`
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
//! Strict: unknown fields, wrong types, NaN/∞ (which JSON cannot even spell) and rings
//! with fewer than 3 distinct vertices are errors naming the field, e.g.
//! `scene: obstacles[3]: fewer than 3 distinct vertices` or
//! `scene: obstacles[2].holes[0]: not strictly inside the outer ring`. `width`/`height`
//! default to the content's extent, `margin` to L_min/scale when `vehicle` and
//! `scale_m_per_px` are given, else 0. [`Scene::to_json`] writes version 1 exactly as
//! before when no obstacle has holes and the scene is not bounded (so older readers and
//! saved files stay as they were), else version 2 with `bounded` spelled out; either way
//! [`Scene::from_json`] reads it back equal.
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

pub use crate::stages::path::SearchMethod;
pub use crate::stages::visibility::VisibilityMethod;

/// A planning problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub width: f64,
    pub height: f64,
    pub start: Point,
    pub goal: Point,
    /// Obstacles as given (either orientation; cleaned by the obstacles stage): each one's
    /// outer ring.
    pub obstacles: Vec<Polygon>,
    /// Free rooms inside obstacles: `holes[i]` are the hole rings of `obstacles[i]`.
    /// Either empty (no obstacle has holes) or exactly one entry per obstacle (most of
    /// them empty); [`Scene::with_holes`] keeps it that way. Each ring lies strictly
    /// inside its obstacle's outer ring, and the rings of one obstacle do not touch (see
    /// the module doc); an obstacle inside a room is a separate obstacle.
    pub holes: Vec<Vec<Polygon>>,
    /// The world box [0, width] × [0, height] is a wall: no path leaves it, and a start or
    /// goal outside it is refused (`true` by default for version-2 scenes and scenes made
    /// from pictures; `false` for version 1 and [`Scene::new`]).
    pub bounded: bool,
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

/// A list of points (a ring); `field` names it in errors.
fn ring(v: &Value, field: &str) -> Result<Polygon, Error> {
    let pa = v.as_array().ok_or_else(|| {
        bad(
            field,
            format!("must be a list of points, not {}", type_name(v)),
        )
    })?;
    pa.iter()
        .enumerate()
        .map(|(j, qv)| point(qv, &format!("{field}[{j}]")))
        .collect()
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
    validate_ring(poly, &format!("obstacles[{index}]"))
}

/// Check one ring given as points; `field` names it in errors.
fn validate_ring(poly: &[Point], field: &str) -> Result<(), Error> {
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

/// Check the holes of obstacle `index` (its outer ring already checked): each ring valid,
/// strictly inside the outer ring, and no two rings touching (exact predicates; a sweep
/// over the edges' boxes, so only nearby edge pairs are tested).
pub fn validate_holes(outer: &[Point], holes: &[Polygon], index: usize) -> Result<(), Error> {
    use crate::geom::{on_boundary, segments_intersect, winding_number, Bbox};
    let field = |j: usize| format!("obstacles[{index}].holes[{j}]");
    for (j, h) in holes.iter().enumerate() {
        validate_ring(h, &field(j))?;
    }
    // Every edge of every ring, tagged with its ring (0 = outer, j + 1 = hole j).
    let rings: Vec<&[Point]> = std::iter::once(outer)
        .chain(holes.iter().map(|h| h.as_slice()))
        .collect();
    let mut edges: Vec<(usize, Point, Point, Bbox)> = Vec::new();
    for (r, ring) in rings.iter().enumerate() {
        let n = ring.len();
        for i in 0..n {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            edges.push((r, a, b, Bbox::of(&[a, b])));
        }
    }
    edges.sort_by(|x, y| x.3.min_x.total_cmp(&y.3.min_x));
    let mut active: Vec<usize> = Vec::new();
    for i in 0..edges.len() {
        let (ri, a, b, bi) = edges[i];
        active.retain(|&j| edges[j].3.max_x >= bi.min_x);
        for &j in &active {
            let (rj, c, d, bj) = edges[j];
            if ri != rj && bi.overlaps(&bj) && segments_intersect(a, b, c, d) {
                let (lo, hi) = (ri.min(rj), ri.max(rj));
                return Err(if lo == 0 {
                    bad(
                        field(hi - 1),
                        "touches or crosses the outer ring (a hole lies strictly inside it)",
                    )
                } else {
                    bad(
                        field(hi - 1),
                        format!(
                            "touches or crosses holes[{}] (holes of one obstacle do not meet)",
                            lo - 1
                        ),
                    )
                });
            }
        }
        active.push(i);
    }
    // No contacts: each ring is wholly inside or outside each other ring.
    let boxes: Vec<Bbox> = holes.iter().map(|h| Bbox::of(h)).collect();
    for (j, h) in holes.iter().enumerate() {
        let p = h[0];
        if on_boundary(p, outer) || winding_number(p, outer) == 0 {
            return Err(bad(field(j), "not strictly inside the outer ring"));
        }
        for (k, o) in holes.iter().enumerate() {
            if k != j && boxes[k].overlaps(&boxes[j]) && winding_number(p, o) != 0 {
                return Err(bad(
                    field(j),
                    format!("lies inside holes[{k}] (an island in a room is a separate obstacle)"),
                ));
            }
        }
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

fn json_ring(out: &mut String, ring: &[Point]) {
    out.push('[');
    for (j, &p) in ring.iter().enumerate() {
        if j > 0 {
            out.push(',');
        }
        json_point(out, p);
    }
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
            holes: Vec::new(),
            bounded: false,
            convexify: true,
            margin: None,
            vehicle: None,
            scale_m_per_px: None,
            visibility: VisibilityMethod::Exact,
            search: SearchMethod::Dijkstra,
            smooth: false,
        };
        (s.width, s.height) = s.content_extent();
        s
    }

    /// The same scene with `holes[i]` the hole rings of `obstacles[i]` (missing entries
    /// are no holes, extra ones are dropped); stored empty when no obstacle has holes, so
    /// equal scenes compare equal.
    pub fn with_holes(mut self, mut holes: Vec<Vec<Polygon>>) -> Scene {
        holes.resize(self.obstacles.len(), Vec::new());
        if holes.iter().all(|h| h.is_empty()) {
            holes.clear();
        }
        self.holes = holes;
        self
    }

    /// The hole rings of obstacle `i` (none when the scene has no holes).
    pub fn holes_of(&self, i: usize) -> &[Polygon] {
        self.holes.get(i).map_or(&[], |h| h.as_slice())
    }

    /// Whether some obstacle has a hole.
    pub fn has_holes(&self) -> bool {
        self.holes.iter().any(|h| !h.is_empty())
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
        const KNOWN: [&str; 14] = [
            "version",
            "width",
            "height",
            "start",
            "goal",
            "obstacles",
            "bounded",
            "convexify",
            "margin",
            "vehicle",
            "scale_m_per_px",
            "visibility",
            "search",
            "smooth",
        ];
        if let Some(k) = obj.keys().find(|k| !KNOWN.contains(&k.as_str())) {
            return Err(bad(k.as_str(), "unknown field (known: version, width, height, start, goal, obstacles, bounded, convexify, margin, vehicle, scale_m_per_px, visibility, search, smooth)"));
        }
        let version = match obj.get("version") {
            None => 1,
            Some(v) => match v.as_u64() {
                Some(n @ (1 | 2)) => n,
                _ => {
                    return Err(bad(
                        "version",
                        format!("this turnpath reads versions 1 and 2, not {v}"),
                    ))
                }
            },
        };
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
        let mut holes: Vec<Vec<Polygon>> = Vec::with_capacity(obs_a.len());
        let mut total = 0usize;
        for (i, pv) in obs_a.iter().enumerate() {
            let field = format!("obstacles[{i}]");
            let (outer, rings) = match pv.as_object() {
                Some(o) => {
                    if version < 2 {
                        return Err(bad(&field, "an obstacle with holes ({\"outer\":…,\"holes\":…}) needs \"version\":2"));
                    }
                    if let Some(k) = o.keys().find(|k| *k != "outer" && *k != "holes") {
                        return Err(bad(
                            format!("{field}.{k}"),
                            "unknown field (known: outer, holes)",
                        ));
                    }
                    let outer = ring(
                        o.get("outer").ok_or_else(|| {
                            bad(
                                format!("{field}.outer"),
                                "missing (the outer ring [[x, y], …])",
                            )
                        })?,
                        &format!("{field}.outer"),
                    )?;
                    let mut rings = Vec::new();
                    if let Some(hv) = o.get("holes") {
                        let hf = format!("{field}.holes");
                        let ha = hv.as_array().ok_or_else(|| {
                            bad(
                                &hf,
                                format!("must be a list of rings, not {}", type_name(hv)),
                            )
                        })?;
                        for (j, rv) in ha.iter().enumerate() {
                            rings.push(ring(rv, &format!("{hf}[{j}]"))?);
                        }
                    }
                    (outer, rings)
                }
                None => (ring(pv, &field)?, Vec::new()),
            };
            total += outer.len() + rings.iter().map(Vec::len).sum::<usize>();
            if total > MAX_SCENE_VERTICES {
                return Err(bad(
                    "obstacles",
                    format!("more than {MAX_SCENE_VERTICES} vertices in all"),
                ));
            }
            validate_obstacle(&outer, i)?;
            validate_holes(&outer, &rings, i)?;
            obstacles.push(outer);
            holes.push(rings);
        }
        let mut scene = Scene::new(start, goal, obstacles).with_holes(holes);
        scene.bounded = match obj.get("bounded") {
            Some(v) => boolean(v, "bounded")?,
            None => version >= 2,
        };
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
        if !self.holes.is_empty() {
            if self.holes.len() != self.obstacles.len() {
                return Err(bad(
                    "holes",
                    format!(
                        "{} lists of holes for {} obstacles (one per obstacle, or none)",
                        self.holes.len(),
                        self.obstacles.len()
                    ),
                ));
            }
            for (i, (poly, hs)) in self.obstacles.iter().zip(&self.holes).enumerate() {
                validate_holes(poly, hs, i)?;
            }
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

    /// The JSON form, which [`Scene::from_json`] reads back equal: version 1 when no
    /// obstacle has holes and the scene is not bounded, else version 2 (module doc).
    pub fn to_json(&self) -> String {
        let mut o =
            String::with_capacity(64 + self.obstacles.iter().map(|p| p.len() * 24).sum::<usize>());
        let v2 = self.has_holes() || self.bounded;
        o.push_str(if v2 {
            "{\"version\":2,\"width\":"
        } else {
            "{\"version\":1,\"width\":"
        });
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
            let hs = self.holes_of(i);
            if hs.is_empty() {
                json_ring(&mut o, poly);
                continue;
            }
            o.push_str("{\"outer\":");
            json_ring(&mut o, poly);
            o.push_str(",\"holes\":[");
            for (j, h) in hs.iter().enumerate() {
                if j > 0 {
                    o.push(',');
                }
                json_ring(&mut o, h);
            }
            o.push_str("]}");
        }
        o.push(']');
        if v2 {
            o.push_str(if self.bounded {
                ",\"bounded\":true"
            } else {
                ",\"bounded\":false"
            });
        }
        o.push_str(",\"convexify\":");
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
            e(&format!(r#"{{{base},"obstacles":[],"version":3}}"#)).starts_with("scene: version:")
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

    const ROOMS: &str = r#"{"version":2,"start":[2,2],"goal":[15,15],"obstacles":[
      {"outer":[[0,0],[20,0],[20,20],[0,20]],"holes":[[[1,1],[9,1],[9,9],[1,9]],[[11,11],[19,11],[19,19],[11,19]]]},
      [[4,4],[6,4],[6,6]]]}"#;

    #[test]
    fn version_2_reads_holes_and_bounded() {
        let s = Scene::from_json(ROOMS).unwrap();
        assert_eq!(s.holes.len(), 2);
        assert_eq!(s.holes_of(0).len(), 2);
        assert!(s.holes_of(1).is_empty() && s.holes_of(7).is_empty());
        assert!(s.bounded && s.has_holes());
        let text = s.to_json();
        assert!(text.starts_with("{\"version\":2,") && text.contains("\"bounded\":true"));
        assert_eq!(Scene::from_json(&text).unwrap(), s);
        // Unbounded with holes stays v2; bounded without holes is v2 too.
        let mut t = s.clone();
        t.bounded = false;
        assert_eq!(Scene::from_json(&t.to_json()).unwrap(), t);
        let mut u = Scene::from_json(FULL).unwrap();
        assert!(!u.bounded && u.holes.is_empty());
        assert!(u.to_json().starts_with("{\"version\":1,"));
        assert!(!u.to_json().contains("bounded"));
        u.bounded = true;
        assert!(u.to_json().starts_with("{\"version\":2,"));
        assert_eq!(Scene::from_json(&u.to_json()).unwrap(), u);
        // A v2 scene may spell its obstacles the v1 way and still be bounded by default.
        let v =
            Scene::from_json(r#"{"version":2,"start":[0,0],"goal":[1,1],"obstacles":[]}"#).unwrap();
        assert!(v.bounded && v.holes.is_empty());
        // with_holes normalises: all-empty is stored as none.
        let w = Scene::new(pt(0.0, 0.0), pt(1.0, 1.0), vec![vec![pt(0.0, 0.0)]])
            .with_holes(vec![vec![]]);
        assert!(w.holes.is_empty());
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
        s.holes.pop();
        assert!(s
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("scene: holes:"));
    }
}
