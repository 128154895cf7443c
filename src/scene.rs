//! The scene model: what the planner plans on, its JSON form (versions 1 and 2) and the
//! share-link codec ([`link`]).
//!
//! JSON (pixel-area frame: pixel i covers [i, i+1], y down unless `y_up`); only `start`, `goal` and
//! `obstacles` are required:
//! `{"version":2,"width":W,"height":H,"start":[x,y],"goal":[x,y],
//!   "obstacles":[[[x,y],…], {"outer":[[x,y],…],"holes":[[[x,y],…],…]}, …],
//!   "bounded":true,"convexify":true,"margin":px,"vehicle":{…},"scale_m_per_px":s,
//!   "visibility":"exact"|"paper","search":"dijkstra"|"modified","smooth":false,
//!   "units":"px"|"m"|"paper"|label,"y_up":false}`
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

use crate::geom::{Point, Polygon};
use crate::stages::margin::Vehicle;
use crate::Error;
use serde_json::Value;

pub mod link;
pub mod movingai;
pub mod occupancy;
pub mod ros;
pub mod svg;
mod strict;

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
    /// The map frame of a ROS map (JSON `"frame":{"origin":[x,y,θ],"resolution":r,
    /// "height_px":H}`): pixel ↔ metres with y up, for waypoints and the cursor.
    pub frame: Option<occupancy::MapFrame>,
    // -- presentation: words and orientation only; the planner reads neither ------------
    /// What one coordinate unit is, for people: `"px"` (the meaning when absent), `"m"`,
    /// `"paper"` (the paper's own unnamed units) or another short label.
    pub units: Option<String>,
    /// Whether y points up (the paper's figures) rather than down (pictures).
    pub y_up: bool,
}

/// Longest `units` label a scene may carry.
pub const MAX_UNITS_LABEL: usize = 16;

/// Check a `units` label: 1–[`MAX_UNITS_LABEL`] characters, none of them a control (the
/// JSON reader and the share-link decoder both ask this).
pub fn validate_units(s: &str) -> Result<(), Error> {
    let n = s.chars().count();
    if n == 0 || n > MAX_UNITS_LABEL || s.chars().any(char::is_control) {
        return Err(bad(
            "units",
            format!("must be 1 to {MAX_UNITS_LABEL} printable characters, not {s:?}"),
        ));
    }
    Ok(())
}

fn units_label(v: &Value) -> Result<String, Error> {
    let s = v.as_str().ok_or_else(|| {
        bad(
            "units",
            format!(
                "must be a string such as \"px\", \"m\" or \"paper\", not {}",
                type_name(v)
            ),
        )
    })?;
    validate_units(s)?;
    Ok(s.to_string())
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
    // Ranges first: the area test below is only exact inside them.
    for (j, p) in poly.iter().enumerate() {
        crate::limits::check_coordinate(p.x, &format!("{field}[{j}][0]"))?;
        crate::limits::check_coordinate(p.y, &format!("{field}[{j}][1]"))?;
    }
    if distinct_vertices(poly) < 3 {
        return Err(bad(field, "fewer than 3 distinct vertices"));
    }
    if all_on_one_line(poly) {
        return Err(bad(
            field,
            "has no area (every vertex is on one line): draw a wall as a thin polygon",
        ));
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

/// Whether every vertex lies on one line (exact): such an obstacle has no interior, so
/// nothing could block a path crossing it; it is refused rather than silently ignored.
fn all_on_one_line(poly: &[Point]) -> bool {
    use crate::geom::{orient, Orientation};
    let Some(&a) = poly.first() else { return true };
    let Some(&b) = poly.iter().find(|&&q| q != a) else {
        return true;
    };
    poly.iter()
        .all(|&q| orient(a, b, q) == Orientation::Collinear)
}

/// The shortest JSON text that reads back to the same `f64`: Rust's `Display` and
/// `LowerExp` both print the shortest round-trip digits, the first as plain decimals
/// (301 digits for 1e300), the second as `1e300`. Like JavaScript's `JSON.stringify`,
/// the exponent form is used from 10²¹ up and below 10⁻⁶, plain decimals in between.
pub(crate) fn json_num(x: f64) -> String {
    let x = if x == 0.0 { 0.0 } else { x };
    if x != 0.0 && (x.abs() >= 1e21 || x.abs() < 1e-6) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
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
            frame: None,
            units: None,
            y_up: false,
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
            strict::parse(text).map_err(|e| bad("", format!("not valid JSON: {e}")))?;
        let obj = root.as_object().ok_or_else(|| {
            bad(
                "",
                format!("must be a JSON object, not {}", type_name(&root)),
            )
        })?;
        const KNOWN: [&str; 16] = [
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
            "units",
            "y_up",
        ];
        // "frame" (a map's frame) is read by its own block below.
        if let Some(k) = obj
            .keys()
            .find(|k| !KNOWN.contains(&k.as_str()) && k.as_str() != "frame")
        {
            return Err(bad(k.as_str(), "unknown field (known: version, width, height, start, goal, obstacles, bounded, convexify, margin, vehicle, scale_m_per_px, visibility, search, smooth, units, y_up, frame)"));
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
        if let Some(v) = obj.get("units") {
            scene.units = Some(units_label(v)?);
        }
        if let Some(v) = obj.get("y_up") {
            scene.y_up = boolean(v, "y_up")?;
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
        scene.check_ranges()?;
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
        if let Some(u) = &self.units {
            validate_units(u)?;
        }
        self.check_ranges()
    }

    /// The numeric contract ([`crate::limits`]): every coordinate, the margin (given or
    /// derived from the vehicle and scale) and the scale in range; errors name the field.
    pub fn check_ranges(&self) -> Result<(), Error> {
        use crate::limits::{check_coordinate, check_margin, check_scale};
        for (name, p) in [("start", self.start), ("goal", self.goal)] {
            check_coordinate(p.x, &format!("{name}[0]"))?;
            check_coordinate(p.y, &format!("{name}[1]"))?;
        }
        check_coordinate(self.width, "width")?;
        check_coordinate(self.height, "height")?;
        for (i, poly) in self.obstacles.iter().enumerate() {
            for (j, p) in poly.iter().enumerate() {
                check_coordinate(p.x, &format!("obstacles[{i}][{j}][0]"))?;
                check_coordinate(p.y, &format!("obstacles[{i}][{j}][1]"))?;
            }
        }
        if let Some(m) = self.margin {
            check_margin(m, "margin")?;
        }
        if let Some(s) = self.scale_m_per_px {
            check_scale(s, "scale_m_per_px")?;
        }
        if self.margin.is_none() && self.vehicle.is_some() && self.scale_m_per_px.is_some() {
            // The band L_min / scale that the planner would use.
            check_margin(self.effective_margin(), "scale_m_per_px").map_err(|e| match e {
                Error::BadScene { field, message } => Error::BadScene {
                    field,
                    message: format!("with this vehicle the safety band L_min / scale: {message}"),
                },
                e => e,
            })?;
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
        if let Some(f) = &self.frame {
            o.push_str(",\"frame\":");
            o.push_str(&f.to_json());
        }
        o.push_str(&format!(
            ",\"visibility\":\"{}\",\"search\":\"{}\",\"smooth\":{}",
            self.visibility.name(),
            self.search.name(),
            self.smooth
        ));
        // Written only when set, so a version-1 scene without them reads and writes as before.
        if let Some(u) = &self.units {
            o.push_str(",\"units\":");
            o.push_str(&serde_json::to_string(u).unwrap_or_else(|_| "\"px\"".into()));
        }
        if self.y_up {
            o.push_str(",\"y_up\":true");
        }
        o.push('}');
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
        // (serde_json reads 1e-163 as 1.0000000000000001e-163: only the field is checked.)
        .starts_with("scene: obstacles[0][0][0]: 1.0000000000000001e-163 is nearer zero"));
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
        assert_eq!(json_num(1e300), "1e300");
        assert_eq!(json_num(-1.5e-300), "-1.5e-300");
        assert_eq!(json_num(123.45), "123.45");
        assert_eq!(json_num(1e6), "1000000");
        assert_eq!(json_num(-0.0), "0");
        for x in [0.1, 1.0 / 3.0, 1e21, 5e-324, f64::MAX, 1e-7, 123456789.125] {
            assert_eq!(json_num(x).parse::<f64>().unwrap(), x);
        }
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
