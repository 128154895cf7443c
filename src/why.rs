//! Why there is no path, as data the app can draw and act on: which obstacle (or which
//! closed door) blocks the way, a point to mark on the map, and the setting that would
//! change the answer. [`crate::plan::Plan::reason`] stays the plain sentence; this is its
//! structured form (the plan JSON's `why`, present only when there is no path).
//!
//! Coordinates are the scene's (pixel-area frame: pixel i covers [i, i+1], y down unless
//! the scene says `y_up`); `obstacles` holds scene indices (0-based, the JSON's own
//! index), while the words name obstacles 1-based ([`obstacle_name`]) and give lengths in
//! the scene's unit ([`Units`]: cells on a Moving AI map, metres on a framed ROS map).
//!
//! ```
//! use turnpath::scene::Scene;
//! // Two walls 6 px apart with a 4-px band on each: the band closes the door.
//! let scene = Scene::from_json(r#"{"start":[5,20],"goal":[35,20],"margin":4,
//!     "obstacles":[[[18,0],[22,0],[22,17],[18,17]],[[18,23],[22,23],[22,40],[18,40]]],
//!     "width":40,"height":40,"version":2,"bounded":true}"#).unwrap();
//! let p = turnpath::plan::plan(&scene);
//! let why = turnpath::why::diagnose(&scene, &p).expect("no path, so a diagnosis");
//! assert_eq!(why.kind, turnpath::why::WhyKind::DoorClosed);
//! assert_eq!(why.obstacles, vec![0, 1]);
//! assert!((why.gap.unwrap() - 6.0).abs() < 1e-9);
//! ```

use crate::geom::{dist, nearest_on_segment, point_strictly_inside_nonzero, pt, Bbox, Point};
use crate::plan::{Plan, PlanJsonExtras, PlanTimings};
use crate::scene::units::{obstacle_name, Units};
use crate::scene::Scene;
use crate::stages::visibility::outside_world;
use serde::{Serialize, Serializer};

/// What blocks the way.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WhyKind {
    /// The start or the goal lies inside an obstacle or inside its safety band.
    Inside,
    /// The start or the goal lies off the map, or within the band of the map's edge.
    OffMap,
    /// Start and goal would connect without the band: the band closes a gap (a door).
    DoorClosed,
    /// Start and goal are in separate areas even without the band.
    WalledIn,
}

impl WhyKind {
    /// The JSON name: `"inside"`, `"off_map"`, `"door_closed"` or `"walled_in"`.
    pub fn name(self) -> &'static str {
        match self {
            WhyKind::Inside => "inside",
            WhyKind::OffMap => "off_map",
            WhyKind::DoorClosed => "door_closed",
            WhyKind::WalledIn => "walled_in",
        }
    }
}

impl Serialize for WhyKind {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// The diagnosis of a plan with no path; its JSON form is the derived one (see
/// [`Why::to_json`]), fields in name order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Why {
    /// The end the diagnosis is about (`"start"` or `"goal"`); `None` for a closed door.
    pub end: Option<&'static str>,
    /// The closed door's width in pixels (door_closed only).
    pub gap: Option<f64>,
    /// The end lies in the band only, not in the obstacle itself (inside, off_map).
    pub in_band: bool,
    /// What blocks the way.
    pub kind: WhyKind,
    /// Whether the map's edge is one side of the closed door (or the wall an end is near).
    pub map_edge: bool,
    /// Every place to ring on the map: `point`, then the goal when both ends are blocked
    /// (`[[x, y], …]` in JSON).
    #[serde(serialize_with = "xys")]
    pub marks: Vec<Point>,
    /// One line naming what blocks the way.
    pub message: String,
    /// Scene obstacles to highlight: the one an end is in (or nearest to, in its band),
    /// the ones either side of a closed door, the wall around an end's room.
    pub obstacles: Vec<usize>,
    /// The point to mark: the end, or the middle of the closed door (`[x, y]` in JSON).
    #[serde(serialize_with = "xy")]
    pub point: Point,
    /// The change that would make a path, in words.
    pub suggestion: String,
}

impl Why {
    /// `{"end":…,"gap":w|null,"in_band":…,"kind":…,"map_edge":…,"marks":[[x,y],…],"message":…,
    /// "obstacles":[…],"point":[x,y],"suggestion":…}`: the fields above, keys sorted.
    pub fn to_json(&self) -> String {
        // Numbers, strings and lists: serialising cannot fail (a non-finite gap is null).
        // The plan's JSON embeds the same derived form.
        serde_json::to_string(self).unwrap_or_default()
    }
}

fn xy<S: Serializer>(p: &Point, s: S) -> Result<S::Ok, S::Error> {
    [p.x, p.y].serialize(s)
}

fn xys<S: Serializer>(ps: &[Point], s: S) -> Result<S::Ok, S::Error> {
    let xy: Vec<[f64; 2]> = ps.iter().map(|p| [p.x, p.y]).collect();
    xy.serialize(s)
}

/// Path samples the door search looks at, at most (the path is sampled evenly).
const MAX_SAMPLES: usize = 2000;

/// How far (px) a path sample on the geometry is moved off it, to its free side: the
/// band-less path touches corners and runs along edges, where "the other side" of a gap
/// is not defined. Far below any gap a pixel map has.
const OFF_GEOMETRY: f64 = 1e-4;

/// One edge of the scene's geometry and its obstacle (`None`: the map's edge).
type Edge = (Point, Point, Option<usize>);

/// The plan JSON as the CLI prints it and `plan_json` returns it: [`Plan::to_json`] with
/// the diagnosis (`"why"`) when there is no path, and the timings when given. Planning
/// does not diagnose itself (a diagnosis may plan again, without the band), so the
/// callers that answer a user ask here.
pub fn plan_json(scene: &Scene, plan: &Plan, timings: Option<&PlanTimings>) -> String {
    let why = diagnose(scene, plan)
        .and_then(|w| serde_json::value::RawValue::from_string(w.to_json()).ok());
    plan.to_json_with(PlanJsonExtras {
        timings,
        why: why.as_deref(),
    })
}

/// Diagnose a plan of `scene` that found no path (`None` when it found one, or when the
/// planner stopped at its work cap: then no path is known, which is not none). A closed
/// door costs one more plan, without the band; everything else is tests on the scene.
pub fn diagnose(scene: &Scene, plan: &Plan) -> Option<Why> {
    if plan.reachable || plan.truncated {
        return None;
    }
    let mut why = what_blocks(scene, plan);
    why.marks.insert(0, why.point);
    Some(why)
}

/// The diagnosis, `marks` holding only what `point` does not (a second blocked end).
fn what_blocks(scene: &Scene, plan: &Plan) -> Why {
    let edges = scene_edges(scene);
    let last = plan.nodes.len().saturating_sub(1);
    let mut ends = [("start", 0, scene.start), ("goal", last, scene.goal)]
        .into_iter()
        .filter(|&(_, node, _)| plan.blocked.get(node) == Some(&true))
        .map(|(end, _, p)| blocked_end(scene, plan, &edges, end, p));
    if let Some(mut why) = ends.next() {
        // Both ends blocked: both are named, so fixing one does not reveal the other.
        if let Some(goal) = ends.next() {
            why.message = format!("{}, and {}", why.message, goal.message);
            why.suggestion = format!("{}; and {}", why.suggestion, goal.suggestion);
            for o in goal.obstacles {
                if !why.obstacles.contains(&o) {
                    why.obstacles.push(o);
                }
            }
            why.map_edge |= goal.map_edge;
            why.marks.push(goal.point);
        }
        return why;
    }
    if plan.margin > 0.0 {
        let mut open = scene.clone();
        open.margin = Some(0.0);
        let wide = crate::plan::plan(&open);
        if wide.reachable {
            return door(scene, plan.margin, &edges, &wide.path);
        }
    }
    walled_in(scene)
}

/// Every ring edge of the scene's obstacles (outer rings and holes), and the map's edge
/// when the scene is bounded.
fn scene_edges(scene: &Scene) -> Vec<Edge> {
    let mut out = Vec::new();
    for (i, poly) in scene.obstacles.iter().enumerate() {
        for ring in poly.rings() {
            let n = ring.len();
            out.extend((0..n).map(|j| (ring[j], ring[(j + 1) % n], Some(i))));
        }
    }
    if scene.bounded {
        let c = [
            pt(0.0, 0.0),
            pt(scene.width, 0.0),
            pt(scene.width, scene.height),
            pt(0.0, scene.height),
        ];
        out.extend((0..4).map(|j| (c[j], c[(j + 1) % 4], None)));
    }
    out
}

/// Whether `p` is blocked: in an obstacle's solid part or, in a bounded scene, off the map.
fn blocked_at(scene: &Scene, p: Point) -> bool {
    let off = p.x < 0.0 || p.y < 0.0 || p.x > scene.width || p.y > scene.height;
    (scene.bounded && off) || scene.solid_at(p).is_some()
}

/// The setting that brings the band below `target` px: the band field, or the vehicle
/// (its L_min sets the band when the scene gives none).
fn band_setting(scene: &Scene, margin: f64, target: f64) -> String {
    let u = Units::of(scene);
    // The way stays closed at `target` itself: "below" rounds down to stay true.
    let (margin, target) = (u.length(margin), u.below(target));
    if scene.margin.is_some() {
        format!("lower the band from {margin} to below {target}")
    } else {
        format!(
            "choose a smaller vehicle or a larger steering angle (its band, L_min, is {margin}; below {target} opens the way)"
        )
    }
}

fn name(o: Option<usize>) -> String {
    o.map_or_else(|| "the map's edge".into(), obstacle_name)
}

/// The start or goal is a blocked node: off the map, inside an obstacle, or in a band.
fn blocked_end(scene: &Scene, plan: &Plan, edges: &[Edge], end: &'static str, p: Point) -> Why {
    let margin = plan.margin;
    let on_map = p.x >= 0.0 && p.y >= 0.0 && p.x <= scene.width && p.y <= scene.height;
    let mut why = Why {
        kind: WhyKind::Inside,
        end: Some(end),
        obstacles: Vec::new(),
        map_edge: false,
        marks: Vec::new(),
        point: p,
        gap: None,
        in_band: false,
        message: String::new(),
        suggestion: String::new(),
    };
    if outside_world(&plan.world, p) && !(on_map && scene.solid_at(p).is_some()) {
        why.kind = WhyKind::OffMap;
        why.map_edge = true;
        why.in_band = on_map;
        if on_map {
            why.message = format!("the {end} is within the band of the map's edge");
            let d = p.x.min(p.y).min(scene.width - p.x).min(scene.height - p.y);
            why.suggestion = format!(
                "move the {end} at least {} from the edge, or {}",
                Units::of(scene).at_least(margin),
                band_setting(scene, margin, d)
            );
        } else {
            why.message = format!("the {end} is off the map");
            why.suggestion = format!("move the {end} onto the map");
        }
        return why;
    }
    if let Some(i) = scene.solid_at(p) {
        why.obstacles = vec![i];
        why.message = format!("the {end} is inside {}", obstacle_name(i));
        why.suggestion = format!("move the {end} off {}", obstacle_name(i));
        // (On a map, an end on free floor that the corner simplification covered is
        // planned from the wall's edge instead: `plan/nudge.rs`. Only blocked pixels and
        // drawn obstacles get here.)
        return why;
    }
    // In a band only: the obstacles within the band of the end, nearest first.
    why.in_band = true;
    let mut near: Vec<(f64, Option<usize>)> = Vec::new();
    for &(a, b, o) in edges {
        let d = dist(p, nearest_on_segment(p, a, b));
        if d <= margin {
            match near.iter_mut().find(|(_, q)| *q == o) {
                Some(e) => e.0 = e.0.min(d),
                None => near.push((d, o)),
            }
        }
    }
    crate::geom::sort_by_f64_key(&mut near, |x| x.0);
    why.map_edge = near.iter().any(|(_, o)| o.is_none());
    why.obstacles = near.iter().filter_map(|(_, o)| *o).collect();
    if margin == 0.0 {
        // No band: the end is on edges the obstacles around it share (they touch there,
        // and touching obstacles are one blocked region).
        why.in_band = false;
        let names: Vec<String> = near.iter().map(|n| name(n.1)).collect();
        let names = match names.len() {
            0 => "an obstacle".to_string(),
            _ => names.join(" and "),
        };
        why.message = format!("the {end} is inside {names}: it lies where they touch, and touching obstacles are one wall");
        why.suggestion = format!("move the {end} off {names}");
        return why;
    }
    let closest = near.first().map_or(0.0, |n| n.0);
    let what = near
        .first()
        .map_or_else(|| "an obstacle".into(), |n| name(n.1));
    why.message = format!("the {end} is within the safety band of {what}");
    why.suggestion = format!(
        "move the {end} at least {} from {what}, or {}",
        Units::of(scene).at_least(margin),
        band_setting(scene, margin, closest)
    );
    why
}

/// The narrowest gap the band-less path `path` passes that the band closes: sampled
/// along the path, the nearest geometry on one side and the nearest on the other.
fn door(scene: &Scene, margin: f64, edges: &[Edge], path: &[Point]) -> Why {
    let total: f64 = path.windows(2).map(|w| dist(w[0], w[1])).sum();
    let step = (total / MAX_SAMPLES as f64).max(0.25);
    // (width, middle, sides) of the narrowest closed gap so far.
    let mut best: Option<(f64, Point, [Option<usize>; 2])> = None;
    let reach = 2.0 * margin;
    for w in path.windows(2) {
        let (a, b) = (w[0], w[1]);
        let mut bb = Bbox::of(&[a, b]);
        bb.min_x -= reach;
        bb.min_y -= reach;
        bb.max_x += reach;
        bb.max_y += reach;
        let local: Vec<&Edge> = edges
            .iter()
            .filter(|(p, q, _)| bb.overlaps(&Bbox::of(&[*p, *q])))
            .collect();
        let n = (dist(a, b) / step).ceil().max(1.0) as usize;
        let normal = {
            let d = b - a;
            let len = d.norm();
            if len > 0.0 {
                crate::geom::Vector::new(-d.y / len, d.x / len)
            } else {
                crate::geom::Vector::new(0.0, 1.0)
            }
        };
        let nearest = |p: Point| {
            local
                .iter()
                .map(|&&(u, v, o)| (nearest_on_segment(p, u, v), o))
                .min_by(|x, y| dist(p, x.0).total_cmp(&dist(p, y.0)))
        };
        for s in 0..=n {
            let mut p = a + (b - a) * (s as f64 / n as f64);
            let Some((mut q1, mut o1)) = nearest(p) else {
                continue;
            };
            if dist(p, q1) < OFF_GEOMETRY / 2.0 {
                // On the geometry: step off it, across the path, to the free side.
                let Some(off) = [1.0, -1.0]
                    .iter()
                    .map(|k| p + normal * (k * OFF_GEOMETRY))
                    .find(|&q| !blocked_at(scene, q))
                else {
                    continue;
                };
                p = off;
                (q1, o1) = nearest(p).unwrap_or((q1, o1));
            }
            if dist(p, q1) >= margin {
                continue; // outside the band here: not in a closed gap
            }
            let toward = q1 - p;
            let opposite = local
                .iter()
                .map(|&&(u, v, o)| (nearest_on_segment(p, u, v), o))
                .filter(|(q, _)| (q - p).dot(&toward) < 0.0)
                .min_by(|x, y| dist(p, x.0).total_cmp(&dist(p, y.0)));
            if let Some((q2, o2)) = opposite {
                let width = dist(q1, q2);
                if width <= reach && best.as_ref().is_none_or(|b| width < b.0) {
                    best = Some((
                        width,
                        pt((q1.x + q2.x) / 2.0, (q1.y + q2.y) / 2.0),
                        [o1, o2],
                    ));
                }
            }
        }
    }
    let mut why = Why {
        kind: WhyKind::DoorClosed,
        end: None,
        obstacles: Vec::new(),
        map_edge: false,
        marks: Vec::new(),
        point: path.first().copied().unwrap_or(scene.start),
        gap: None,
        in_band: false,
        message: "the safety band closes a gap the path needs".into(),
        suggestion: format!(
            "a narrower band (now {}) opens it",
            Units::of(scene).length(margin)
        ),
    };
    if let Some((width, mid, sides)) = best {
        why.point = mid;
        why.gap = Some(width);
        why.map_edge = sides.contains(&None);
        for o in sides.into_iter().flatten() {
            if !why.obstacles.contains(&o) {
                why.obstacles.push(o);
            }
        }
        let between = if sides[0] == sides[1] {
            format!("in {}", name(sides[0]))
        } else {
            let mut n = [name(sides[0]), name(sides[1])];
            if sides[0].is_none() || (sides[1].is_some() && sides[0] > sides[1]) {
                n.swap(0, 1); // lower obstacle numbers first, the map's edge last
            }
            format!("between {} and {}", n[0], n[1])
        };
        why.message = format!(
            "the safety band closes the {} gap {between}",
            Units::of(scene).length(width)
        );
        why.suggestion = format!(
            "{} (half the gap)",
            band_setting(scene, margin, width / 2.0)
        );
    }
    why
}

/// No path even without the band: name the obstacle whose room holds an end, if any.
fn walled_in(scene: &Scene) -> Why {
    let room_of = |p: Point| {
        (scene.obstacles.iter()).position(|o| point_strictly_inside_nonzero(p, &o.exterior))
    };
    let (end, p, other, wall) = match (room_of(scene.start), room_of(scene.goal)) {
        (Some(i), g) if g != Some(i) => ("start", scene.start, "goal", Some(i)),
        (_, Some(i)) => ("goal", scene.goal, "start", Some(i)),
        _ => ("start", scene.start, "goal", None),
    };
    let (message, suggestion) = match wall {
        Some(i) => (
            format!("the {end} is in a closed room of {}", obstacle_name(i)),
            format!(
                "move the {end} into the {other}'s area, or open a door in {}",
                obstacle_name(i)
            ),
        ),
        None => (
            "the start and the goal are in separate areas: obstacles wall one of them in".into(),
            "move the start or the goal so both are in the same area, or open a gap between the obstacles".into(),
        ),
    };
    Why {
        kind: WhyKind::WalledIn,
        end: wall.map(|_| end),
        obstacles: wall.into_iter().collect(),
        map_edge: false,
        marks: Vec::new(),
        point: p,
        gap: None,
        in_band: false,
        message,
        suggestion,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::plan;

    fn scene(json: &str) -> Scene {
        Scene::from_json(json).expect("test scene")
    }

    /// The diagnosis of the scene's plan, as the CLI and the app ask for it.
    fn why_of(s: &Scene) -> Option<Why> {
        diagnose(s, &plan(s))
    }

    /// Two walls with a door between them at y in [17, 23] (6 px), a band of `m` px.
    fn door_scene(m: f64) -> Scene {
        scene(&format!(
            r#"{{"start":[5,20],"goal":[35,20],"margin":{m},"width":40,"height":40,
            "version":2,"bounded":true,"convexify":false,
            "obstacles":[[[18,0],[22,0],[22,17],[18,17]],[[18,23],[22,23],[22,40],[18,40]]]}}"#
        ))
    }

    #[test]
    fn a_reachable_plan_has_no_diagnosis() {
        let s = door_scene(2.0);
        let p = plan(&s);
        assert!(p.reachable);
        assert_eq!(diagnose(&s, &p), None);
        assert!(!plan_json(&s, &p, None).contains("\"why\""));
    }

    #[test]
    fn a_band_wider_than_a_door_names_both_sides_and_the_band() {
        let s = door_scene(4.0);
        let p = plan(&s);
        assert!(!p.reachable);
        let why = diagnose(&s, &p).expect("diagnosis");
        assert_eq!(why.kind, WhyKind::DoorClosed);
        assert_eq!(why.obstacles, vec![0, 1]);
        assert!(!why.map_edge);
        assert!((why.gap.unwrap() - 6.0).abs() < 1e-9, "{:?}", why.gap);
        // The door's middle: between x 18 and 22, y 20.
        assert!((why.point.y - 20.0).abs() < 1e-9 && (18.0..=22.0).contains(&why.point.x));
        assert!(
            why.message.contains("between obstacle 1 and obstacle 2"),
            "{}",
            why.message
        );
        assert_eq!(
            why.suggestion,
            "lower the band from 4.0 px to below 3.0 px (half the gap)"
        );
        // The plan JSON carries it; the plan's own JSON, without the diagnosis, does not.
        assert!(!p.to_json().contains("\"why\""));
        let v: serde_json::Value = serde_json::from_str(&plan_json(&s, &p, None)).unwrap();
        assert_eq!(v["why"]["kind"], "door_closed");
        assert_eq!(v["why"]["obstacles"], serde_json::json!([0, 1]));
        assert_eq!(v["why"]["gap"], 6.0);
    }

    #[test]
    fn a_vehicle_band_suggests_the_vehicle() {
        let mut s = door_scene(4.0);
        s.margin = None;
        s.vehicle = Some(crate::stages::margin::Vehicle {
            wheelbase_m: 1.5,
            tread_m: 0.75,
            max_steer_deg: 25.0,
            length_m: 2.0,
            width_m: 1.0,
            turn_angle_deg: 90.0,
        });
        // A band of 4 px: wider than half the 6-px door, narrower than the ends' clearance.
        s.scale_m_per_px = Some(s.vehicle.unwrap().l_min_m() / 4.0);
        let p = plan(&s);
        assert!(!p.reachable, "band {}", p.margin);
        let why = diagnose(&s, &p).unwrap();
        assert_eq!(why.kind, WhyKind::DoorClosed);
        assert!(
            why.suggestion.contains("smaller vehicle"),
            "{}",
            why.suggestion
        );
    }

    #[test]
    fn a_start_inside_an_obstacle_is_named() {
        let mut s = door_scene(1.0);
        s.start = pt(20.0, 5.0);
        let why = why_of(&s).unwrap();
        assert_eq!(why.kind, WhyKind::Inside);
        assert_eq!(why.end, Some("start"));
        assert_eq!(why.obstacles, vec![0]);
        assert!(!why.in_band);
        assert!(why.suggestion.contains("move the start off obstacle 1"));
    }

    #[test]
    fn on_a_map_a_start_in_a_blocked_pixel_is_named_and_one_on_free_floor_plans() {
        use crate::scene::occupancy::mask_obstacles;
        // A 12 × 9 room with 2-px walls and a 2 × 1 bump under the top wall: the default
        // simplification takes chords past the bump's lower corners, which cut most of the
        // free pixels (4, 2) and (7, 2) beside it off, their centres included.
        let (w, h) = (12, 9);
        let mut blocked = vec![0u8; w * h];
        for y in 0..h {
            for x in 0..w {
                let wall = x < 2 || y < 2 || x >= w - 2 || y >= h - 2;
                blocked[y * w + x] = (wall || (y == 2 && (x == 5 || x == 6))) as u8;
            }
        }
        let tol = crate::detect::SIMPLIFY_PX_DEFAULT;
        let map = |start: Point| {
            let json = mask_obstacles(&blocked, w, h, tol)
                .scene(w, h, start, pt(6.5, 4.5), None, None)
                .to_json();
            Scene::from_json(&json).unwrap()
        };
        // On free floor under the chord: planned from the wall's edge in its pixel.
        let free = map(pt(4.5, 2.5));
        assert!(free.solid_at(free.start).is_some());
        let p = plan(&free);
        assert!(
            p.reachable && diagnose(&free, &p).is_none(),
            "{:?}",
            p.reason
        );
        let q = p.nudged[0].expect("moved to the wall's edge");
        assert!(
            (4.0..=5.0).contains(&q.x) && (2.0..=3.0).contains(&q.y),
            "{q:?}"
        );
        // In the bump's blocked pixel: refused, and the bump is named.
        let wall = map(pt(5.5, 2.5));
        let why = why_of(&wall).expect("no path: the start is in a wall");
        assert_eq!(why.kind, WhyKind::Inside);
        assert_eq!(why.end, Some("start"));
        assert_eq!(
            why.suggestion,
            format!("move the start off {}", obstacle_name(why.obstacles[0]))
        );
        // A drawn scene whose obstacles become hulls (not a map) gets the same suggestion.
        let mut drawn = door_scene(1.0);
        drawn.convexify = true;
        drawn.start = pt(20.0, 5.0);
        let why = why_of(&drawn).unwrap();
        assert_eq!(why.suggestion, "move the start off obstacle 1");
    }

    #[test]
    fn a_goal_in_the_band_suggests_moving_it_or_a_lower_band() {
        let mut s = door_scene(2.0);
        s.goal = pt(23.0, 10.0); // 1 px right of obstacle 0
        let why = why_of(&s).unwrap();
        assert_eq!(why.kind, WhyKind::Inside);
        assert_eq!(why.end, Some("goal"));
        assert!(why.in_band);
        assert_eq!(why.obstacles, vec![0]);
        assert_eq!(
            why.suggestion,
            "move the goal at least 2.0 px from obstacle 1, or lower the band from 2.0 px to below 1.0 px"
        );
    }

    #[test]
    fn an_end_near_the_map_edge_is_off_the_band() {
        let mut s = door_scene(2.0);
        s.start = pt(1.0, 20.0);
        let why = why_of(&s).unwrap();
        assert_eq!(why.kind, WhyKind::OffMap);
        assert!(why.in_band && why.map_edge);
        s.start = pt(-5.0, 20.0);
        let why = why_of(&s).unwrap();
        assert_eq!(why.kind, WhyKind::OffMap);
        assert!(!why.in_band);
        assert_eq!(why.suggestion, "move the start onto the map");
    }

    #[test]
    fn a_closed_room_names_its_wall() {
        // A wall with one room; the start in the room, the goal outside.
        let s = scene(
            r#"{"version":2,"start":[20,20],"goal":[50,50],"width":60,"height":60,
            "obstacles":[{"outer":[[10,10],[30,10],[30,30],[10,30]],
                          "holes":[[[12,12],[28,12],[28,28],[12,28]]]}]}"#,
        );
        let why = why_of(&s).unwrap();
        assert_eq!(why.kind, WhyKind::WalledIn);
        assert_eq!(why.end, Some("start"));
        assert_eq!(why.obstacles, vec![0]);
        assert!(why.message.contains("closed room of obstacle 1"));
    }

    #[test]
    fn a_door_against_the_map_edge_names_the_edge() {
        // A wall from the top down to 5 px above the bottom edge; a 3-px band closes it.
        let s = scene(
            r#"{"version":2,"start":[5,20],"goal":[35,20],"margin":3,"width":40,"height":40,
            "obstacles":[[[18,0],[22,0],[22,35],[18,35]]]}"#,
        );
        let why = why_of(&s).unwrap();
        assert_eq!(why.kind, WhyKind::DoorClosed);
        assert!(why.map_edge);
        assert_eq!(why.obstacles, vec![0]);
        assert!((why.gap.unwrap() - 5.0).abs() < 1e-9);
        assert!(
            why.message.contains("obstacle 1 and the map's edge"),
            "{}",
            why.message
        );
    }

    #[test]
    fn a_moving_ai_map_speaks_cells_and_a_framed_map_metres() {
        // The door scene as a map of 2 px a cell: the 6-px door is 3 cells, the band 2.
        let mut cells = door_scene(4.0);
        (cells.map, cells.units, cells.px_per_unit) = (true, Some("cell".into()), Some(2.0));
        let why = why_of(&cells).unwrap();
        assert_eq!(
            why.message,
            "the safety band closes the 3.0 cells gap between obstacle 1 and obstacle 2"
        );
        assert_eq!(
            why.suggestion,
            "lower the band from 2.0 cells to below 1.5 cells (half the gap)"
        );
        // The same as a ROS map of 5 cm a pixel with its frame: metres, no px.
        let mut ros = door_scene(4.0);
        (ros.map, ros.units, ros.px_per_unit) = (true, Some("m".into()), Some(20.0));
        ros.frame = Some(crate::scene::occupancy::MapFrame::from_scale(0.05, 40.0));
        let why = why_of(&ros).unwrap();
        assert!(why.message.contains("0.30 m gap"), "{}", why.message);
        assert_eq!(
            why.suggestion,
            "lower the band from 0.20 m to below 0.15 m (half the gap)"
        );
        assert!(!why.suggestion.contains("px"));
        // A goal in the band: the advice to move it is in the unit too.
        ros.goal = pt(23.0, 10.0);
        ros.margin = Some(2.0);
        let why = why_of(&ros).unwrap();
        assert_eq!(
            why.suggestion,
            "move the goal at least 0.10 m from obstacle 1, or lower the band from 0.10 m to below 0.05 m"
        );
    }

    #[test]
    fn both_blocked_ends_are_named() {
        let mut s = door_scene(1.0);
        s.start = pt(20.0, 5.0); // in obstacle 1
        s.goal = pt(20.0, 35.0); // in obstacle 2
        let why = why_of(&s).unwrap();
        assert_eq!(
            why.message,
            "the start is inside obstacle 1, and the goal is inside obstacle 2"
        );
        assert_eq!(
            why.suggestion,
            "move the start off obstacle 1; and move the goal off obstacle 2"
        );
        assert_eq!(why.obstacles, vec![0, 1]);
        // Both ends are ringed on the map, the start first.
        assert_eq!(why.marks, vec![s.start, s.goal]);
        assert!(why
            .to_json()
            .contains(r#""marks":[[20.0,5.0],[20.0,35.0]]"#));
        let reason = plan(&s).reason.unwrap();
        assert!(
            reason.contains("start is inside obstacle 1")
                && reason.contains("goal is inside obstacle 2"),
            "{reason}"
        );
    }

    #[test]
    fn advice_limits_round_the_way_that_keeps_the_advice_true() {
        // A 7-px door on a map of 2 px a cell: 3.5 cells, so a band below 1.75 cells opens
        // it. "below 1.8 cells" would be false advice (1.77 keeps it shut): 1.7.
        let mut s = scene(
            r#"{"start":[5,20],"goal":[35,20],"margin":4,"width":40,"height":40,
            "version":2,"bounded":true,"convexify":false,
            "obstacles":[[[18,0],[22,0],[22,17],[18,17]],[[18,24],[22,24],[22,40],[18,40]]]}"#,
        );
        (s.map, s.units, s.px_per_unit) = (true, Some("cell".into()), Some(2.0));
        let why = why_of(&s).unwrap();
        assert_eq!(why.kind, WhyKind::DoorClosed);
        assert_eq!(
            why.suggestion,
            "lower the band from 2.0 cells to below 1.7 cells (half the gap)"
        );
        assert_eq!(why.marks, vec![why.point]);
        // A goal 1.5 px (0.75 cells) from obstacle 1 with a band of 3.5 px (1.75 cells):
        // "at least" rounds up (1.8 cells), "below" down (0.7 cells).
        s.goal = pt(23.5, 10.0);
        s.margin = Some(3.5);
        let why = why_of(&s).unwrap();
        assert_eq!(
            why.suggestion,
            "move the goal at least 1.8 cells from obstacle 1, or lower the band from 1.8 cells to below 0.7 cells"
        );
    }
}
