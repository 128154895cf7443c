//! Plain conversions behind the browser boundary: flat arrays to and from points and
//! polygons, timings and frames as number arrays, the texts `src/wasm/` returns. Kept apart
//! from `src/wasm/` (the only module with `#[wasm_bindgen]`) so that they build and are tested
//! natively. Coordinates are in the pixel-area frame (pixel i covers [i, i+1], y down).
//!
//! Flat layouts: points are `[x0, y0, x1, y1, …]`; a list of polygons is that plus an
//! offsets array `[0, n0, n0+n1, …]` counted in points (length = polygons + 1).

// Only src/wasm/ calls these on wasm32; native builds use them in the tests below.
#![cfg_attr(not(target_arch = "wasm32"), allow(dead_code))]

use crate::detect::DetectTimings;
use crate::geom::{pt, Point, Ring};
use crate::plan::{Plan, PlanTimings};
use crate::scene::link::ViewSettings;
use crate::scene::occupancy::{waypoints, waypoints_csv, waypoints_yaml, MapFrame};
use crate::scene::Scene;
use crate::stages::margin::Vehicle;

/// The map frame of the engine's scene, if it has one.
pub fn frame(scene: Option<&Scene>) -> Option<MapFrame> {
    crate::scene::occupancy::scene_frame(scene?)
}

/// Points as `[x0, y0, x1, y1, …]`.
pub(crate) fn flat_points(points: &[Point]) -> Vec<f64> {
    points.iter().flat_map(|p| [p.x, p.y]).collect()
}

/// The offsets `[0, n0, n0+n1, …]` (in points) of a list of polygons.
pub(crate) fn flat_polygon_offsets(polys: &[Ring]) -> Vec<u32> {
    offsets(polys.iter().map(Vec::len))
}

/// Running totals of `lens`, starting at 0: one more entry than `lens` has.
pub(crate) fn offsets(lens: impl Iterator<Item = usize>) -> Vec<u32> {
    let mut out = vec![0u32];
    let mut total = 0usize;
    for n in lens {
        total += n;
        out.push(total as u32);
    }
    out
}

/// Node pairs as `[a0, b0, a1, b1, …]`.
pub(crate) fn flat_pairs(pairs: &[[u32; 2]]) -> Vec<u32> {
    pairs.iter().flat_map(|p| p.iter().copied()).collect()
}

/// Polygons from flat points and offsets, out-of-range offsets clamped (for drawing,
/// where a bad offset must not abort the frame).
pub(crate) fn polygons_clamped(xy: &[f64], offsets: &[u32]) -> Vec<Ring> {
    let npts = xy.len() / 2;
    offsets
        .windows(2)
        .map(|o| {
            let (a, b) = ((o[0] as usize).min(npts), (o[1] as usize).min(npts));
            (a..b.max(a))
                .map(|i| pt(xy[2 * i], xy[2 * i + 1]))
                .collect()
        })
        .collect()
}

/// Start, goal and obstacles from `[sx, sy, gx, gy]`, flat points and offsets, checked
/// strictly (a scene edit must not be guessed at): the message says what is wrong.
pub(crate) fn geometry(
    start_goal: &[f64],
    xy: &[f64],
    offsets: &[u32],
) -> Result<(Point, Point, Vec<Ring>), &'static str> {
    if start_goal.len() != 4 {
        return Err("start_goal must be [sx, sy, gx, gy]");
    }
    if !xy.len().is_multiple_of(2) {
        return Err("obstacle points must be x, y pairs");
    }
    let npts = (xy.len() / 2) as u32;
    if offsets.is_empty()
        || offsets[0] != 0
        || offsets.windows(2).any(|w| w[1] < w[0])
        || offsets.last() != Some(&npts)
    {
        return Err(
            "obstacle offsets must start at 0, never decrease and end at the number of points",
        );
    }
    let pts: Vec<Point> = xy.chunks_exact(2).map(|c| pt(c[0], c[1])).collect();
    let obstacles = offsets
        .windows(2)
        .map(|w| pts[w[0] as usize..w[1] as usize].to_vec())
        .collect();
    Ok((
        pt(start_goal[0], start_goal[1]),
        pt(start_goal[2], start_goal[3]),
        obstacles,
    ))
}

/// Start and goal from `[sx, sy, gx, gy]`, each coordinate in the numeric contract.
pub(crate) fn ends(start_goal: &[f64]) -> Result<(Point, Point), crate::Error> {
    let Ok([sx, sy, gx, gy]) = <[f64; 4]>::try_from(start_goal) else {
        return Err(crate::Error::BadScene {
            field: "start_goal".into(),
            message: "must be [sx, sy, gx, gy]".into(),
        });
    };
    let fields = ["start[0]", "start[1]", "goal[0]", "goal[1]"];
    for (v, field) in [sx, sy, gx, gy].into_iter().zip(fields) {
        crate::limits::check_coordinate(v, field)?;
    }
    Ok((pt(sx, sy), pt(gx, gy)))
}

/// The ends an importer is handed: `None` for an empty array (the importer chooses them),
/// else `[sx, sy, gx, gy]` checked as [`ends`] checks them.
pub(crate) fn given_ends(start_goal: &[f64]) -> Result<Option<(Point, Point)>, crate::Error> {
    if start_goal.is_empty() {
        return Ok(None);
    }
    ends(start_goal).map(Some)
}

/// Both ends on a map of `width × height` px: the workspace the page clamps a dragged end
/// to, its edges included (an importer's chosen ends always are: pixel centres, or the
/// corners when nothing is free).
pub(crate) fn ends_on_map(
    start: Point,
    goal: Point,
    width: f64,
    height: f64,
) -> Result<(), crate::Error> {
    for (name, p) in [("start", start), ("goal", goal)] {
        if !(0.0..=width).contains(&p.x) || !(0.0..=height).contains(&p.y) {
            let n = crate::num::json_num;
            return Err(crate::Error::BadScene {
                field: name.into(),
                message: format!(
                    "({}, {}) is off the map (0…{} × 0…{} px)",
                    n(p.x),
                    n(p.y),
                    n(width),
                    n(height)
                ),
            });
        }
    }
    Ok(())
}

/// `[gray, threshold, edges, boundaries, corners, total]` in ms.
pub(crate) fn detect_timings(t: &DetectTimings) -> [f64; 6] {
    [
        t.gray,
        t.threshold,
        t.edges,
        t.boundaries,
        t.corners,
        t.total,
    ]
}

/// `[obstacles, visibility, search, total]` in ms.
pub(crate) fn plan_timings(t: &PlanTimings) -> [f64; 4] {
    [t.obstacles, t.visibility, t.search, t.total]
}

/// `[r_min_m, l_min_m]` (formulas 7 and 10); NaNs for an invalid vehicle.
pub(crate) fn vehicle_limits(v: &Vehicle) -> [f64; 2] {
    if v.validate().is_err() {
        return [f64::NAN, f64::NAN];
    }
    [v.r_min_m(), v.l_min_m()]
}

/// `[origin_x, origin_y, yaw, resolution, height_px]`.
pub(crate) fn map_frame(f: &MapFrame) -> [f64; 5] {
    [
        f.origin[0],
        f.origin[1],
        f.origin[2],
        f.resolution,
        f.height_px,
    ]
}

/// A decoded link as `{"scene":<scene JSON>,"ui":<UI JSON>}`.
pub(crate) fn link_json(scene: &Scene, view: &ViewSettings) -> String {
    format!(
        "{{\"scene\":{},\"ui\":{}}}",
        scene.to_json(),
        view.to_json()
    )
}

/// The plan's path as waypoints in metres: YAML poses or CSV; "" when unreachable.
pub(crate) fn waypoints_text(plan: &Plan, frame: &MapFrame, yaml: bool) -> String {
    if !plan.reachable {
        return String::new();
    }
    let poses = waypoints(&plan.path, frame);
    if yaml {
        waypoints_yaml(&poses)
    } else {
        waypoints_csv(&poses)
    }
}

/// The layers a new map shows (`Layers::default`), as the share link's layer JSON.
pub(crate) fn default_layers_json() -> String {
    let ui: serde_json::Value =
        serde_json::from_str(&ViewSettings::default().to_json()).unwrap_or_default();
    ui["layers"].to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn flat_polygons_round_trip_through_geometry() {
        let polys = vec![
            vec![pt(0.0, 0.0), pt(4.0, 0.0), pt(0.0, 3.0)],
            vec![pt(5.0, 5.0), pt(6.0, 5.0), pt(6.0, 6.0), pt(5.0, 6.0)],
        ];
        let xy: Vec<f64> = polys.iter().flat_map(|p| flat_points(p)).collect();
        let off = flat_polygon_offsets(&polys);
        assert_eq!(off, vec![0, 3, 7]);
        let (s, g, back) = geometry(&[1.0, 2.0, 3.0, 4.0], &xy, &off).expect("valid");
        assert_eq!((s, g), (pt(1.0, 2.0), pt(3.0, 4.0)));
        assert_eq!(back, polys);
        assert_eq!(polygons_clamped(&xy, &off), polys);
    }

    #[test]
    fn bad_geometry_is_refused_and_drawing_clamps() {
        let xy = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0];
        assert!(geometry(&[0.0; 3], &xy, &[0, 3]).is_err());
        assert!(geometry(&[0.0; 4], &xy[..5], &[0, 3]).is_err());
        assert!(geometry(&[0.0; 4], &xy, &[0, 2])
            .unwrap_err()
            .contains("offsets"));
        assert!(geometry(&[0.0; 4], &xy, &[1, 3]).is_err());
        // An offset past the points is clamped when drawing.
        assert_eq!(polygons_clamped(&xy, &[0, 9])[0].len(), 3);
    }

    #[test]
    fn importer_ends_are_none_or_on_the_map() {
        assert_eq!(given_ends(&[]).unwrap(), None);
        let field = |e: crate::Error| e.field().unwrap_or("").to_string();
        assert_eq!(
            field(given_ends(&[1.0, 1.0, 2.0]).unwrap_err()),
            "start_goal"
        );
        let nan = given_ends(&[1.0, f64::NAN, 2.0, 1.0]).unwrap_err();
        assert_eq!(field(nan), "start[1]");
        let (s, g) = given_ends(&[0.0, 2.0, 4.0, 0.5]).unwrap().unwrap();
        assert_eq!((s, g), (pt(0.0, 2.0), pt(4.0, 0.5)));
        // The map's edges are on it (the page clamps a dragged end to them).
        assert!(ends_on_map(s, g, 4.0, 2.0).is_ok());
        let off = ends_on_map(s, pt(4.5, 1.0), 4.0, 2.0).unwrap_err();
        assert!(
            off.to_string().contains("off the map (0…4 × 0…2 px)"),
            "{off}"
        );
        assert_eq!(field(off), "goal");
        let off = ends_on_map(pt(1.0, -0.5), g, 4.0, 2.0).unwrap_err();
        assert_eq!(field(off), "start");
    }

    #[test]
    fn default_layers_are_the_link_defaults() {
        let v: serde_json::Value = serde_json::from_str(&default_layers_json()).unwrap();
        assert!(v.is_object() && !v.as_object().unwrap().is_empty(), "{v}");
    }
}
