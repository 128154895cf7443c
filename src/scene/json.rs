//! Scene JSON: the strict reader and the writer (the form is in the [`crate::scene`]
//! module doc; coordinates in the pixel-area frame).

use super::*;
use crate::num::Num;
use serde::Serialize;
use serde_json::Value;

impl Scene {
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
        const KNOWN: [&str; 19] = [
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
            "map",
            "px_per_unit",
            "known",
        ];
        // "frame" (a map's frame) is read by its own block below.
        if let Some(k) = obj
            .keys()
            .find(|k| !KNOWN.contains(&k.as_str()) && k.as_str() != "frame")
        {
            return Err(bad(k.as_str(), "unknown field (known: version, width, height, start, goal, obstacles, bounded, convexify, margin, vehicle, scale_m_per_px, visibility, search, smooth, units, y_up, frame, map, px_per_unit, known)"));
        }
        let version = match obj.get("version") {
            None => 1,
            Some(v) => match v.as_u64() {
                Some(n @ (1..=3)) => n,
                _ => {
                    return Err(bad(
                        "version",
                        format!("this turnpath reads versions 1 to 3, not {v}"),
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
        let obstacles = read_obstacles(obs_v, version)?;
        let mut scene = Scene::new(start, goal, obstacles);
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
            scene.vehicle = Some(read_vehicle(v)?);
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
        read_v3_fields(obj, version, &mut scene)?;
        scene.check_ranges()?;
        Ok(scene)
    }

    /// The JSON form, which [`Scene::from_json`] reads back equal: version 3 when `map` or
    /// `px_per_unit` is set, else version 1 when no obstacle has holes and the scene is
    /// not bounded, else version 2 (module doc).
    /// Numbers as the shortest text that reads back equal; a non-finite one (which no
    /// reader accepts, so only a scene built by hand can hold it) as `null`.
    pub fn to_json(&self) -> String {
        let v3 = self.map || self.px_per_unit.is_some() || self.known.is_some();
        let v2 = v3 || self.has_holes() || self.bounded;
        let view = SceneJson {
            version: if v3 {
                3
            } else if v2 {
                2
            } else {
                1
            },
            width: Num(self.width),
            height: Num(self.height),
            start: Xy(self.start),
            goal: Xy(self.goal),
            obstacles: self.obstacles.iter().map(ObstacleJson::new).collect(),
            // Version 1 has no `bounded` (always false there).
            bounded: v2.then_some(self.bounded),
            convexify: self.convexify,
            margin: self.margin.map(Num),
            vehicle: self.vehicle.as_ref().map(VehicleJson::from),
            scale_m_per_px: self.scale_m_per_px.map(Num),
            frame: self.frame.as_ref(),
            visibility: self.visibility.name(),
            search: self.search.name(),
            smooth: self.smooth,
            units: self.units.as_deref(),
            y_up: self.y_up,
            map: self.map,
            px_per_unit: self.px_per_unit.map(Num),
            known: self.known.map(|b| b.map(Num)),
        };
        // Plain structs of numbers, strings and bools: serialising cannot fail.
        serde_json::to_string(&view).unwrap_or_default()
    }
}

/// [`Scene::to_json`]'s form, field by field in the order written. `units` and `y_up` are
/// written only when set, so a version-1 scene without them reads and writes as before.
#[derive(Serialize)]
struct SceneJson<'a> {
    version: u8,
    width: Num,
    height: Num,
    start: Xy,
    goal: Xy,
    obstacles: Vec<ObstacleJson<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    bounded: Option<bool>,
    convexify: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    margin: Option<Num>,
    #[serde(skip_serializing_if = "Option::is_none")]
    vehicle: Option<VehicleJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    scale_m_per_px: Option<Num>,
    #[serde(skip_serializing_if = "Option::is_none")]
    frame: Option<&'a occupancy::MapFrame>,
    visibility: &'static str,
    search: &'static str,
    smooth: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    units: Option<&'a str>,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    y_up: bool,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    map: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    px_per_unit: Option<Num>,
    #[serde(skip_serializing_if = "Option::is_none")]
    known: Option<[Num; 4]>,
}

/// Version 3's fields, `map`, `px_per_unit` and `known`: refused in older versions (as holes are in
/// version 1), so a file's version says what it holds.
fn read_v3_fields(
    obj: &serde_json::Map<String, Value>,
    version: u64,
    scene: &mut Scene,
) -> Result<(), Error> {
    for key in ["map", "px_per_unit", "known"] {
        if obj.contains_key(key) && version < 3 {
            return Err(bad(key, "needs \"version\":3"));
        }
    }
    if let Some(v) = obj.get("map") {
        scene.map = boolean(v, "map")?;
    }
    if let Some(v) = obj.get("px_per_unit") {
        scene.px_per_unit = Some(number(v, "px_per_unit")?);
    }
    if let Some(v) = obj.get("known") {
        let b = match v.as_array() {
            Some(a) if a.len() == 4 => [
                number(&a[0], "known[0]")?,
                number(&a[1], "known[1]")?,
                number(&a[2], "known[2]")?,
                number(&a[3], "known[3]")?,
            ],
            _ => return Err(bad("known", "must be a box [x0, y0, x1, y1]")),
        };
        scene.known = Some(b);
    }
    Ok(())
}

/// An entry of `obstacles`: a ring `[[x,y],…]`, or `{"outer":…,"holes":[…]}` with holes.
#[derive(Serialize)]
#[serde(untagged)]
enum ObstacleJson<'a> {
    Ring(RingJson<'a>),
    Holed {
        outer: RingJson<'a>,
        holes: Vec<RingJson<'a>>,
    },
}

impl<'a> ObstacleJson<'a> {
    fn new(p: &'a Polygon) -> Self {
        if p.interiors.is_empty() {
            ObstacleJson::Ring(RingJson(&p.exterior))
        } else {
            ObstacleJson::Holed {
                outer: RingJson(&p.exterior),
                holes: p.interiors.iter().map(|h| RingJson(h)).collect(),
            }
        }
    }
}

/// The `vehicle` object, every field as [`read_vehicle`] reads it.
#[derive(Serialize)]
struct VehicleJson {
    wheelbase_m: Num,
    tread_m: Num,
    max_steer_deg: Num,
    length_m: Num,
    width_m: Num,
    turn_angle_deg: Num,
}

impl From<&Vehicle> for VehicleJson {
    fn from(v: &Vehicle) -> Self {
        VehicleJson {
            wheelbase_m: Num(v.wheelbase_m),
            tread_m: Num(v.tread_m),
            max_steer_deg: Num(v.max_steer_deg),
            length_m: Num(v.length_m),
            width_m: Num(v.width_m),
            turn_angle_deg: Num(v.turn_angle_deg),
        }
    }
}

/// The `obstacles` list: each obstacle's outer ring and holes, every ring checked.
pub(super) fn read_obstacles(obs_v: &Value, version: u64) -> Result<Vec<Polygon>, Error> {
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
        let (outer, rings) = match pv.as_object() {
            Some(o) => {
                if version < 2 {
                    return Err(bad(
                        &field,
                        "an obstacle with holes ({\"outer\":…,\"holes\":…}) needs \"version\":2",
                    ));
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
        let poly = Polygon::new(outer, rings);
        validate_holes(&poly, i)?;
        obstacles.push(poly);
    }
    Ok(obstacles)
}

/// The `vehicle` object: every field required, the vehicle checked.
pub(super) fn read_vehicle(v: &Value) -> Result<Vehicle, Error> {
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
    Ok(veh)
}

pub(super) fn bad(field: impl Into<String>, message: impl Into<String>) -> Error {
    Error::BadScene {
        field: field.into(),
        message: message.into(),
    }
}

pub(super) fn units_label(v: &Value) -> Result<String, Error> {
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

pub(super) fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

pub(super) fn number(v: &Value, field: &str) -> Result<f64, Error> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        Some(_) => Err(bad(field, "must be a finite number")),
        None => Err(bad(
            field,
            format!("must be a number, not {}", type_name(v)),
        )),
    }
}

/// A point `[x, y]` of two finite numbers, else `None` (then [`point`] says what is wrong):
/// a ring's points are read without writing their field names, which cost more than the
/// reading (a 1024-cell map's scene has 22,000 points, three names each).
fn finite_xy(v: &Value) -> Option<Point> {
    match v.as_array()?.as_slice() {
        [x, y] => {
            let (x, y) = (x.as_f64()?, y.as_f64()?);
            (x.is_finite() && y.is_finite()).then(|| Point::new(x, y))
        }
        _ => None,
    }
}

pub(super) fn point(v: &Value, field: &str) -> Result<Point, Error> {
    if let Some(p) = finite_xy(v) {
        return Ok(p);
    }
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
pub(super) fn ring(v: &Value, field: &str) -> Result<Ring, Error> {
    let pa = v.as_array().ok_or_else(|| {
        bad(
            field,
            format!("must be a list of points, not {}", type_name(v)),
        )
    })?;
    pa.iter()
        .enumerate()
        .map(|(j, qv)| finite_xy(qv).map_or_else(|| point(qv, &format!("{field}[{j}]")), Ok))
        .collect()
}

pub(super) fn describe(v: &Value) -> String {
    match v.as_array() {
        Some(a) => format!("an array of {} items", a.len()),
        None => type_name(v).to_string(),
    }
}

pub(super) fn boolean(v: &Value, field: &str) -> Result<bool, Error> {
    v.as_bool().ok_or_else(|| {
        bad(
            field,
            format!("must be true or false, not {}", type_name(v)),
        )
    })
}

/// A point as `[x, y]`, numbers as [`Num`].
struct Xy(Point);

impl Serialize for Xy {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        [Num(self.0.x), Num(self.0.y)].serialize(s)
    }
}

/// A ring as `[[x, y], …]`.
struct RingJson<'a>(&'a [Point]);

impl Serialize for RingJson<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.iter().map(|&p| Xy(p)))
    }
}
