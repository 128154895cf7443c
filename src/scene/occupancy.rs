//! Occupancy grids (ROS map_server maps, Moving AI grids, map pictures) → exact obstacles,
//! and the map frame: pixel (pixel-area frame, y down, pixel (i, j) covers [i, i+1]×[j, j+1])
//! ↔ map (metres, y up), with nalgebra's `Isometry2` for the map origin's pose.
//!
//! ```
//! use turnpath::scene::occupancy::{Cell, OccupancyMap};
//! // A 4×3 room: walls all round, one free row inside.
//! let cells = ["####", "#..#", "####"]
//!     .concat()
//!     .bytes()
//!     .map(|c| if c == b'#' { Cell::Occupied } else { Cell::Free })
//!     .collect();
//! let map = OccupancyMap::new(4, 3, cells).unwrap();
//! let found = map.obstacles(false, 1.0);
//! assert_eq!(found.obstacles.len(), 1);
//! assert_eq!(found.obstacles[0].interiors.len(), 1, "the room is a hole in the wall");
//! ```

use crate::geom::{Point, Polygon};
use crate::stages::outline::{simplify_outlines, trace_outlines, Lattice};
use crate::Error;
use nalgebra::{Isometry2, Point2, Vector2};
use serde::Serialize;

mod ends;

/// One map cell's class.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Cell {
    /// Free space.
    Free = 0,
    /// Blocked.
    Occupied = 1,
    /// Not mapped (blocked unless `unknown_free`).
    Unknown = 2,
}

/// The map frame: `origin` = [x, y, θ] (metres, radians) of the map's bottom-left corner,
/// `resolution` metres per pixel, `height_px` the image height (rows are flipped: y up).
/// Its JSON form (the scene's `frame`) is the derived one, numbers as serde_json prints
/// them: `{"origin":[x,y,θ],"resolution":r,"height_px":H}`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MapFrame {
    /// [x, y, θ] of the bottom-left corner (metres, radians).
    pub origin: [f64; 3],
    /// Metres per pixel.
    pub resolution: f64,
    /// Image height in pixels (to flip rows: y up).
    pub height_px: f64,
}

impl MapFrame {
    /// A frame with its origin at the image's bottom-left corner (a picture with a scale).
    pub fn from_scale(resolution: f64, height_px: f64) -> MapFrame {
        MapFrame {
            origin: [0.0, 0.0, 0.0],
            resolution,
            height_px,
        }
    }

    /// The origin's pose in the map.
    pub fn isometry(&self) -> Isometry2<f64> {
        Isometry2::new(Vector2::new(self.origin[0], self.origin[1]), self.origin[2])
    }

    /// Pixel-area point (y down) → map point (metres, y up).
    pub fn to_map(&self, p: Point) -> Point2<f64> {
        let local = Point2::new(
            p.x * self.resolution,
            (self.height_px - p.y) * self.resolution,
        );
        self.isometry() * local
    }

    /// Map point (metres, y up) → pixel-area point (y down).
    pub fn to_pixel(&self, m: Point2<f64>) -> Point {
        let local = self.isometry().inverse() * m;
        Point::new(
            local.x / self.resolution,
            self.height_px - local.y / self.resolution,
        )
    }

    /// `{"origin":[x,y,θ],"resolution":r,"height_px":H}` (a non-finite number as null).
    pub fn to_json(&self) -> String {
        // Numbers and a fixed array: serialising cannot fail.
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Read [`MapFrame::to_json`]'s form (the scene's `frame` field).
    pub fn from_json(v: &serde_json::Value) -> Result<MapFrame, Error> {
        let bad = |f: &str, m: &str| Error::BadScene {
            field: format!("frame{f}"),
            message: m.into(),
        };
        let o = v
            .as_object()
            .ok_or_else(|| bad("", "must be an object {origin, resolution, height_px}"))?;
        if let Some(k) = o
            .keys()
            .find(|k| !["origin", "resolution", "height_px"].contains(&k.as_str()))
        {
            return Err(bad(
                &format!(".{k}"),
                "unknown field (known: origin, resolution, height_px)",
            ));
        }
        let num = |k: &str| -> Result<f64, Error> {
            o.get(k)
                .ok_or_else(|| bad(&format!(".{k}"), "missing"))?
                .as_f64()
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad(&format!(".{k}"), "must be a finite number"))
        };
        let origin = o
            .get("origin")
            .and_then(|a| a.as_array())
            .filter(|a| a.len() == 3)
            .ok_or_else(|| bad(".origin", "must be [x, y, yaw]"))?;
        let mut xyz = [0.0; 3];
        for (k, a) in origin.iter().enumerate() {
            xyz[k] = a
                .as_f64()
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad(&format!(".origin[{k}]"), "must be a finite number"))?;
        }
        let resolution = num("resolution")?;
        if resolution <= 0.0 {
            return Err(bad(".resolution", "must be above 0 (metres per pixel)"));
        }
        let height_px = num("height_px")?;
        if height_px < 0.0 {
            return Err(bad(".height_px", "must not be negative"));
        }
        Ok(MapFrame {
            origin: xyz,
            resolution,
            height_px,
        })
    }

    /// The map yaw (radians, counter-clockwise from the map's x axis) of a pixel direction.
    pub fn yaw(&self, dx_px: f64, dy_px: f64) -> f64 {
        let yaw = (-dy_px).atan2(dx_px) + self.origin[2];
        (yaw + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
    }
}

/// The frame waypoints use for a scene: its map frame, else (a picture with a scale) one
/// with the origin at the picture's bottom-left corner; `None` without either.
pub fn scene_frame(scene: &crate::scene::Scene) -> Option<MapFrame> {
    scene.frame.or_else(|| {
        scene
            .scale_m_per_px
            .map(|r| MapFrame::from_scale(r, scene.height))
    })
}

/// One pose on a path in the map frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waypoint {
    /// x in metres (map frame).
    pub x: f64,
    /// y in metres (map frame, y up).
    pub y: f64,
    /// Heading in radians, counter-clockwise from +x.
    pub yaw: f64,
}

/// Path (pixel-area frame) → poses in metres: each point heads to the next, the last keeps
/// the heading it arrived with. Repeated points are dropped.
pub fn waypoints(path_px: &[Point], frame: &MapFrame) -> Vec<Waypoint> {
    let mut pts: Vec<Point> = Vec::with_capacity(path_px.len());
    for &p in path_px {
        if pts.last() != Some(&p) {
            pts.push(p);
        }
    }
    let n = pts.len();
    (0..n)
        .map(|i| {
            let (a, b) = if i + 1 < n {
                (pts[i], pts[i + 1])
            } else if n >= 2 {
                (pts[n - 2], pts[n - 1])
            } else {
                (pts[i], pts[i] + Vector2::new(1.0, 0.0))
            };
            let m = frame.to_map(pts[i]);
            Waypoint {
                x: m.x,
                y: m.y,
                yaw: frame.yaw(b.x - a.x, b.y - a.y),
            }
        })
        .collect()
}

/// `x,y,yaw` (metres, metres, radians), one pose a line after a header.
pub fn waypoints_csv(poses: &[Waypoint]) -> String {
    let mut s = String::from("x,y,yaw\n");
    for p in poses {
        s.push_str(&format!("{:.4},{:.4},{:.5}\n", p.x, p.y, p.yaw));
    }
    s
}

/// A YAML list of `geometry_msgs/PoseStamped`-shaped poses in `frame_id: map`, as a nav2
/// waypoint follower or `NavigateThroughPoses` client reads them.
pub fn waypoints_yaml(poses: &[Waypoint]) -> String {
    let mut s = String::from("frame_id: map\nposes:\n");
    for p in poses {
        let (qz, qw) = ((p.yaw / 2.0).sin(), (p.yaw / 2.0).cos());
        s.push_str(&format!(
            "  - header: {{frame_id: map}}\n    pose:\n      position: {{x: {:.4}, y: {:.4}, z: 0.0}}\n      orientation: {{x: 0.0, y: 0.0, z: {:.6}, w: {:.6}}}\n",
            p.x, p.y, qz, qw
        ));
    }
    s
}

/// A classified grid, row 0 at the top (as in the image).
#[derive(Debug, Clone, PartialEq)]
pub struct OccupancyMap {
    /// Width in cells.
    pub width: usize,
    /// Height in cells.
    pub height: usize,
    /// The cells row by row from the top.
    pub cells: Vec<Cell>,
    /// Metres per pixel, when the map says.
    pub resolution: Option<f64>,
    /// The map frame, when the map has one.
    pub frame: Option<MapFrame>,
    /// The map's own unit and pixels per unit, when it has one: `("m", 1/resolution)` for
    /// a ROS map with its YAML, `("cell", n)` for a Moving AI grid of n px per cell.
    pub units: Option<(String, f64)>,
}

/// A map's obstacles: exact pixel outlines, simplified, each blocked region with the free
/// rooms inside it as its holes (pixel-area frame, y down).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MapObstacles {
    /// The blocked regions.
    pub obstacles: Vec<Polygon>,
}

impl MapObstacles {
    /// Number of vertices over every ring.
    pub fn vertex_count(&self) -> usize {
        self.obstacles.iter().map(Polygon::vertex_count).sum()
    }
}

impl MapObstacles {
    /// The scene of a map with these obstacles: an obstacle with rooms has them as its
    /// holes, `bounded` (the map's edge is a wall), `convexify: false` (a wall around a
    /// room is never its hull), `map: true`, `scale_m_per_px` and `frame` when known.
    /// Pixel-area frame, y down. Its JSON is version 3.
    pub fn scene(
        &self,
        width: usize,
        height: usize,
        start: Point,
        goal: Point,
        scale_m_per_px: Option<f64>,
        frame: Option<&MapFrame>,
    ) -> crate::scene::Scene {
        let mut scene = crate::scene::Scene::new(start, goal, self.obstacles.clone());
        scene.width = width as f64;
        scene.height = height as f64;
        scene.bounded = true;
        scene.convexify = false;
        scene.map = true;
        scene.scale_m_per_px = scale_m_per_px;
        scene.frame = frame.copied();
        scene
    }
}

/// Exact obstacles of a blocked mask (`width × height`, non-zero = blocked), simplified
/// with `tolerance` px (see [`crate::stages::outline`]).
///
/// The map's edge is a wall: every blocked pixel on the image edge is extended one pixel
/// out of the image (the mask is traced with a one-pixel margin copying the nearest edge
/// pixel). Without it a path could slide along the image edge past blocked edge pixels:
/// the scene's world box is closed, so with no band its boundary line is free, and a wall
/// touching the edge left a zero-width corridor outside it. The extensions lie outside
/// the world box, where the planner blocks every node. (A whole blocked frame would do
/// too, but it makes every room a hole of one obstacle, which the planner's hole bridges
/// handle worse.)
pub fn mask_obstacles(blocked: &[u8], width: usize, height: usize, tolerance: f64) -> MapObstacles {
    mask_obstacles_scaled(blocked, width, height, 1, tolerance)
}

/// [`mask_obstacles`] of the mask with each cell of `blocked` (`width × height` cells)
/// drawn `n × n` px, traced on the cells: n² times fewer pixels, the same rings vertex for
/// vertex (the tests compare them). A crack ring turns only where cells meet, and the scan
/// meets the rings in the order of their cells, so each ring of the pixels is the cells'
/// ring with its lattice points scaled; the margin copying the map's edge is one cell wide
/// here and one pixel wide in the pixels, so its lattice points map to the pixel margin's.
/// Only the corner simplification looks at pixels: their mask is made when it runs.
pub fn mask_obstacles_scaled(
    blocked: &[u8],
    width: usize,
    height: usize,
    n: usize,
    tolerance: f64,
) -> MapObstacles {
    assert_eq!(blocked.len(), width * height, "blocked map size");
    assert!(n >= 1, "pixels per cell");
    let padded = edge_padded(blocked, width, height);
    let mut outlines = trace_outlines(&padded, width + 2, height + 2);
    if n > 1 {
        // The padded cells' lattice → the padded pixels': the margin is a pixel wide.
        let k = n as i32;
        let px = |c: i32, side: i32| match c {
            0 => 0,
            c if c > side + 1 => side * k + 2,
            c => (c - 1) * k + 1,
        };
        let (w, h) = (width as i32, height as i32);
        for o in &mut outlines {
            for ring in std::iter::once(&mut o.exterior).chain(o.interiors.iter_mut()) {
                for p in ring.iter_mut() {
                    *p = [px(p[0], w), px(p[1], h)];
                }
            }
        }
    }
    if tolerance > 0.0 && tolerance.is_finite() {
        let (w, h) = (width * n, height * n);
        let pixels = if n == 1 {
            padded
        } else {
            edge_padded(&upscale(blocked, width, n), w, h)
        };
        simplify_outlines(&mut outlines, &pixels, w + 2, h + 2, tolerance);
    }
    // (Back from the padded lattice: one pixel up and left.)
    let point = |p: &Lattice| Point::new(p[0] as f64 - 1.0, p[1] as f64 - 1.0);
    MapObstacles {
        obstacles: outlines.iter().map(|o| o.map(point)).collect(),
    }
}

/// The mask with a margin one pixel wide copying the nearest edge pixel (see
/// [`mask_obstacles`]).
fn edge_padded(blocked: &[u8], width: usize, height: usize) -> Vec<u8> {
    let (w, h) = (width + 2, height + 2);
    let mut padded = vec![0u8; w * h];
    for (y, row) in padded.chunks_exact_mut(w).enumerate() {
        let sy = y.saturating_sub(1).min(height - 1);
        let src = &blocked[sy * width..(sy + 1) * width];
        row[1..=width].copy_from_slice(src);
        (row[0], row[w - 1]) = (src[0], src[width - 1]);
    }
    padded
}

/// Each cell of `cells` (`width` a row) as `n × n`: each row widened once, then repeated.
fn upscale<T: Copy>(cells: &[T], width: usize, n: usize) -> Vec<T> {
    let w = width * n;
    let mut out = Vec::with_capacity(cells.len() * n * n);
    for row in cells.chunks_exact(width) {
        let start = out.len();
        out.extend(row.iter().flat_map(|&c| std::iter::repeat_n(c, n)));
        for _ in 1..n {
            out.extend_from_within(start..start + w);
        }
    }
    out
}

impl OccupancyMap {
    /// A map of `width` × `height` cells, row 0 at the top; the cell count and size are checked.
    pub fn new(width: usize, height: usize, cells: Vec<Cell>) -> Result<OccupancyMap, Error> {
        check_size(width, height)?;
        if cells.len() != width * height {
            return Err(Error::BadMap {
                what: "cells".into(),
                message: format!("{} cells for a {width}×{height} map", cells.len()),
            });
        }
        Ok(OccupancyMap {
            width,
            height,
            cells,
            resolution: None,
            frame: None,
            units: None,
        })
    }

    /// 1 where a path may not go: occupied cells, and unknown ones unless `unknown_free`.
    pub fn blocked(&self, unknown_free: bool) -> Vec<u8> {
        self.cells
            .iter()
            .map(|&c| (c == Cell::Occupied || (c == Cell::Unknown && !unknown_free)) as u8)
            .collect()
    }

    /// The map's exact obstacles (nothing blocked is dropped).
    pub fn obstacles(&self, unknown_free: bool, tolerance: f64) -> MapObstacles {
        mask_obstacles(
            &self.blocked(unknown_free),
            self.width,
            self.height,
            tolerance,
        )
    }

    /// A start and a goal for a map just opened, chosen once for every importer: pixel
    /// centres on free floor in the largest free region (4-connected: the planner closes
    /// a diagonal pinch), far apart along the floor (each end is the farthest pixel of a
    /// breadth-first sweep from the other, the second sweep started from the farthest
    /// pixel of a first), preferring pixels whose neighbours within 3 px are free too (the
    /// corner simplification gives up free pixels only beside walls, by at most
    /// [`crate::detect::SIMPLIFY_PX_MAX`], so these stay free). The end earlier in scan
    /// order is the start. The image's corners when nothing is free.
    pub fn free_ends(&self, unknown_free: bool) -> (Point, Point) {
        self.ends_of(&self.blocked(unknown_free), 1)
    }

    /// [`Self::free_ends`] of this map's blocked mask with each cell drawn `n × n` px.
    fn ends_of(&self, blocked: &[u8], n: usize) -> (Point, Point) {
        let (w, h) = (self.width * n, self.height * n);
        let centre = |i: usize| Point::new((i % w) as f64 + 0.5, (i / w) as f64 + 0.5);
        match ends::free_ends(blocked, self.width, self.height, n) {
            Some((s, g)) => (centre(s), centre(g)),
            None => (Point::new(0.0, 0.0), Point::new(w as f64, h as f64)),
        }
    }

    /// This map's scene (see [`MapObstacles::scene`]): exact obstacles simplified by
    /// `tolerance` px, start and goal from [`Self::free_ends`], the map's unit.
    pub fn scene(&self, unknown_free: bool, tolerance: f64) -> crate::scene::Scene {
        self.scene_scaled(1, unknown_free, tolerance, None)
    }

    /// The scene of this map with each cell drawn `n × n` px: [`Self::scene`] of
    /// [`Self::upscaled`]`(n)`, bit for bit, found on the cells (see
    /// [`mask_obstacles_scaled`]; the pixels are made only for a simplification). With
    /// `ends`, those are its start and goal and [`Self::free_ends`]' sweeps (most of an
    /// open's time without them) are not run. The caller has checked the upscaled size
    /// (as [`Self::upscaled`] does).
    pub fn scene_scaled(
        &self,
        n: usize,
        unknown_free: bool,
        tolerance: f64,
        ends: Option<(Point, Point)>,
    ) -> crate::scene::Scene {
        // One mask for both (a 2048² map's is 4 MB).
        let blocked = self.blocked(unknown_free);
        let (start, goal) = ends.unwrap_or_else(|| self.ends_of(&blocked, n));
        let obstacles = mask_obstacles_scaled(&blocked, self.width, self.height, n, tolerance);
        drop(blocked);
        let (resolution, frame, units) = self.scaled_frame(n);
        let mut scene = obstacles.scene(
            self.width * n,
            self.height * n,
            start,
            goal,
            resolution,
            frame.as_ref(),
        );
        if let Some((name, px)) = units {
            scene.units = Some(name);
            scene.px_per_unit = Some(px);
        }
        scene.known = self.known_box().map(|b| b.map(|v| v * n as f64));
        scene
    }

    /// The box `[x0, y0, x1, y1]` (pixel-area frame) of the cells that are not unknown,
    /// for Fit; `None` when no cell is unknown (the whole map is known) or every one is.
    pub fn known_box(&self) -> Option<[f64; 4]> {
        if !self.cells.contains(&Cell::Unknown) {
            return None;
        }
        let mut b = [usize::MAX, usize::MAX, 0, 0];
        for (i, _) in self
            .cells
            .iter()
            .enumerate()
            .filter(|(_, c)| **c != Cell::Unknown)
        {
            let (x, y) = (i % self.width, i / self.width);
            b = [b[0].min(x), b[1].min(y), b[2].max(x + 1), b[3].max(y + 1)];
        }
        (b[0] != usize::MAX).then(|| b.map(|v| v as f64))
    }

    /// The scene JSON (version 3, see [`MapObstacles::scene`]) of [`Self::scene`].
    pub fn scene_json(&self, unknown_free: bool, tolerance: f64) -> String {
        self.scene(unknown_free, tolerance).to_json()
    }

    /// The map as an RGBA picture in map_server's grey levels (free 254, unknown 205,
    /// occupied 0), for showing it under the scene.
    pub fn rgba(&self) -> Vec<u8> {
        self.cells
            .iter()
            .flat_map(|c| {
                let g = match c {
                    Cell::Free => 254,
                    Cell::Unknown => 205,
                    Cell::Occupied => 0,
                };
                [g, g, g, 255]
            })
            .collect()
    }

    /// Each cell as `n × n` pixels (a Moving AI cell is 2 px by default); the resolution
    /// and frame, if any, are divided accordingly.
    pub fn upscaled(&self, n: usize) -> Result<OccupancyMap, Error> {
        check_size(self.width * n, self.height * n)?;
        let (resolution, frame, units) = self.scaled_frame(n);
        Ok(OccupancyMap {
            width: self.width * n,
            height: self.height * n,
            cells: upscale(&self.cells, self.width, n),
            resolution,
            frame,
            units,
        })
    }

    /// The resolution, frame and unit of this map with each cell drawn `n × n` px.
    #[allow(clippy::type_complexity)]
    fn scaled_frame(&self, n: usize) -> (Option<f64>, Option<MapFrame>, Option<(String, f64)>) {
        (
            self.resolution.map(|r| r / n as f64),
            self.frame.map(|f| MapFrame {
                resolution: f.resolution / n as f64,
                height_px: f.height_px * n as f64,
                ..f
            }),
            self.units.clone().map(|(u, px)| (u, px * n as f64)),
        )
    }
}

/// Maps must fit the vision stages' size limit.
pub fn check_size(width: usize, height: usize) -> Result<(), Error> {
    let max = crate::error::MAX_IMAGE_SIDE as usize;
    if width == 0 || height == 0 {
        return Err(Error::EmptyImage);
    }
    if width > max || height > max {
        return Err(Error::ImageTooLarge {
            width: width as u32,
            height: height as u32,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;
    use crate::geom::pt;

    #[test]
    fn frame_round_trips_and_matches_map_server() {
        let f = MapFrame {
            origin: [-10.0, -10.0, 0.0],
            resolution: 0.05,
            height_px: 384.0,
        };
        // map_server: pixel (col,row) centre at x = ox + (col+½)r, y = oy + (H−row−½)r.
        let m = f.to_map(pt(10.5, 20.5));
        assert!((m.x - (-10.0 + 10.5 * 0.05)).abs() < 1e-12);
        assert!((m.y - (-10.0 + (384.0 - 20.5) * 0.05)).abs() < 1e-12);
        let turned = MapFrame {
            origin: [1.0, 2.0, 0.7],
            ..f
        };
        let p = pt(33.25, 101.5);
        let back = turned.to_pixel(turned.to_map(p));
        assert!((back - p).norm() < 1e-9);
        // Right on screen is yaw 0, up on screen is +90°, plus the origin's θ.
        assert!(f.yaw(1.0, 0.0).abs() < 1e-12);
        assert!((f.yaw(0.0, -1.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((turned.yaw(1.0, 0.0) - 0.7).abs() < 1e-12);
    }

    #[test]
    fn waypoints_head_to_the_next_point() {
        let f = MapFrame::from_scale(0.5, 10.0);
        let w = waypoints(
            &[pt(0.0, 10.0), pt(4.0, 10.0), pt(4.0, 10.0), pt(4.0, 6.0)],
            &f,
        );
        assert_eq!(w.len(), 3);
        assert_eq!((w[0].x, w[0].y), (0.0, 0.0));
        assert!(w[0].yaw.abs() < 1e-12);
        assert!((w[1].yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((w[2].y - 2.0).abs() < 1e-12 && (w[2].yaw - w[1].yaw).abs() < 1e-12);
        let csv = waypoints_csv(&w);
        assert_eq!(csv.lines().next(), Some("x,y,yaw"));
        assert_eq!(csv.lines().nth(2), Some("2.0000,0.0000,1.57080"));
        let yaml = waypoints_yaml(&w);
        assert_eq!(yaml.matches("position:").count(), 3);
        assert!(yaml.contains("z: 0.707107, w: 0.707107"), "{yaml}");
    }

    #[test]
    fn scene_json_has_rooms_as_holes() {
        use crate::scene::ros::{parse_pgm, ros_map};
        // A walled room with a pillar, 8-bit P5, no YAML: no scale, no frame.
        let mut px = vec![254u8; 6 * 5];
        for (i, v) in px.iter_mut().enumerate() {
            let (x, y) = (i % 6, i / 6);
            if x == 0 || y == 0 || x == 5 || y == 4 || (x, y) == (2, 2) {
                *v = 0;
            }
        }
        let mut bytes = b"P5 6 5 255\n".to_vec();
        bytes.extend_from_slice(&px);
        let map = ros_map(&parse_pgm(&bytes).unwrap(), None).unwrap();
        let v: serde_json::Value = serde_json::from_str(&map.scene_json(false, 1.0)).unwrap();
        assert_eq!(v["version"], 3);
        assert_eq!(
            (&v["bounded"], &v["map"], &v["convexify"]),
            (&true.into(), &true.into(), &false.into())
        );
        assert_eq!(v["start"], serde_json::json!([1.5, 1.5]));
        assert_eq!(v["goal"], serde_json::json!([4.5, 3.5]));
        let obs = v["obstacles"].as_array().unwrap();
        assert_eq!(obs.len(), 2);
        assert_eq!(obs[0]["holes"].as_array().unwrap().len(), 1);
        assert_eq!(
            obs[1].as_array().unwrap().len(),
            4,
            "the pillar is a plain ring"
        );
        assert!(v.get("frame").is_none() && v.get("scale_m_per_px").is_none());
        assert_eq!(map.rgba().len(), 6 * 5 * 4);
    }

    #[test]
    fn free_ends_lie_far_apart_in_the_largest_free_region() {
        // A hall with a pillar on top, a smaller room below: both have pixels with 3 px of
        // free floor all round, the room's last in scan order (the old rule's goal).
        let rows = [
            "##########################",
            "#........................#",
            "#........................#",
            "#........##..............#",
            "#........##..............#",
            "#........................#",
            "#........................#",
            "#........................#",
            "##########################",
            "#.......##################",
            "#.......##################",
            "#.......##################",
            "#.......##################",
            "#.......##################",
            "#.......##################",
            "#.......##################",
            "##########################",
        ];
        let (w, h) = (rows[0].len(), rows.len());
        let cells = rows
            .concat()
            .bytes()
            .map(|c| {
                if c == b'#' {
                    Cell::Occupied
                } else {
                    Cell::Free
                }
            })
            .collect();
        let map = OccupancyMap::new(w, h, cells).unwrap();
        let (s, g) = map.free_ends(false);
        // Both in the hall, on its one row of clear pixels (y = 4).
        assert!(s.y == 4.5 && g.y == 4.5, "{s:?} {g:?}");
        assert!((g.x - s.x).abs() >= 15.0, "far apart: {s:?} {g:?}");
        // Nothing free: the image corners.
        let full = OccupancyMap::new(3, 2, vec![Cell::Occupied; 6]).unwrap();
        assert_eq!(full.free_ends(false), (pt(0.0, 0.0), pt(3.0, 2.0)));
    }

    #[test]
    fn bad_cell_counts_are_refused() {
        assert!(matches!(
            OccupancyMap::new(3, 3, vec![Cell::Free; 8]),
            Err(Error::BadMap { .. })
        ));
        assert_eq!(OccupancyMap::new(0, 3, vec![]), Err(Error::EmptyImage));
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod properties {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]
        /// A scene found on the cells is the scene of the upscaled map (traced, simplified
        /// and swept for its ends on the pixels), to the bit: random maps sparse to dense,
        /// unknown cells read either way, a frame and a unit to scale, 1 to 4 px a cell,
        /// unsimplified and simplified; the exact one passes every scene check.
        #[test]
        fn scenes_of_cells_are_the_scenes_of_their_pixels(
            (w, h, bits, density, n) in (1usize..24, 1usize..24, 0u8..16, 1usize..5)
                .prop_flat_map(|(w, h, d, n)| {
                    (Just(w), Just(h), proptest::collection::vec(0u8..32, w * h), Just(d), Just(n))
                }),
            unknown_free in any::<bool>(),
            simplify in any::<bool>(),
        ) {
            let cells = bits
                .iter()
                .map(|&b| match b {
                    b if b < density => Cell::Occupied,
                    b if b >= 30 => Cell::Unknown,
                    _ => Cell::Free,
                })
                .collect();
            let mut map = OccupancyMap::new(w, h, cells).unwrap();
            map.resolution = Some(0.05);
            map.frame = Some(MapFrame { origin: [1.0, -2.0, 0.3], resolution: 0.05, height_px: h as f64 });
            map.units = Some(("m".into(), 20.0));
            let tolerance = if simplify { 1.5 } else { 0.0 };
            let want = map.upscaled(n).unwrap().scene(unknown_free, tolerance);
            let got = map.scene_scaled(n, unknown_free, tolerance, None);
            prop_assert_eq!(&got, &want);
            if !simplify {
                prop_assert!(got.validate().is_ok(), "{:?}", got.validate());
            }
            let ends = (Point::new(0.5, 0.5), Point::new(1.5, 0.5));
            let given = map.scene_scaled(n, unknown_free, tolerance, Some(ends));
            prop_assert_eq!((given.start, given.goal), ends);
            prop_assert_eq!(&given.obstacles, &want.obstacles);
        }
    }
}
