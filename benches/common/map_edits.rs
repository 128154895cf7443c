//! Obstacle edits on a grid map's scene for the big-map benchmark (benches/big_maps.rs,
//! issue 25 item 3), chosen on the map's cells so that every frame is a valid scene with
//! the same topology: a piece of furniture (a small blocked island with free cells round
//! it) moved round a small circle, and a wall corner (a convex corner of a blocked region
//! with free cells outside it) dragged round one. Both are the ones nearest the first
//! problem's path, away from its ends, so the edit matters to the answer.

use turnpath::geom::Point;
use turnpath::scene::Scene;

use crate::grid_maps::Grid;

/// Radius of the circles the edits move along (px): 1.5 px, so an edit stays inside the
/// free cells checked round it (2 px a cell).
const RADIUS: f64 = 1.5;
/// Frames per circle: 6, so each frame moves 1.5 px.
const PER_TURN: usize = 6;

/// One edit: the vertices of one ring of one scene obstacle, offset per frame.
pub struct Edit {
    /// "furniture" or "wall corner".
    pub kind: &'static str,
    /// The scene obstacle.
    pub obstacle: usize,
    /// `None`: its outer ring; `Some(j)`: its hole j (a room's wall).
    pub hole: Option<usize>,
    /// The ring's vertices that move (all of them for furniture).
    pub vertices: Vec<usize>,
    /// Each frame's offset of those vertices from where the map has them (px).
    pub offsets: Vec<[f64; 2]>,
    /// The ring as the map has it.
    pub ring: Vec<Point>,
}

impl Edit {
    /// Put frame `k`'s ring into `scene` (frame `None`: the map's own ring).
    pub fn apply(&self, scene: &mut Scene, k: Option<usize>) {
        let [dx, dy] = k.map_or([0.0; 2], |k| self.offsets[k]);
        let ring = match self.hole {
            None => &mut scene.obstacles[self.obstacle].exterior,
            Some(j) => &mut scene.obstacles[self.obstacle].interiors[j],
        };
        for &v in &self.vertices {
            ring[v].x = self.ring[v].x + dx;
            ring[v].y = self.ring[v].y + dy;
        }
    }

    /// As JSON for the wasm side (benches/wasm_big_maps.mjs), with the native lengths.
    pub fn to_json(&self, lengths: &[f64]) -> serde_json::Value {
        serde_json::json!({
            "kind": self.kind,
            "obstacle": self.obstacle,
            "hole": self.hole,
            "vertices": self.vertices,
            "offsets": self.offsets,
            "first": [self.ring[self.vertices[0]].x, self.ring[self.vertices[0]].y],
            "lengths": lengths,
        })
    }
}

/// `frames` offsets round a circle of [`RADIUS`] through (0, 0), its centre `dir` × RADIUS
/// away (dir: a unit step of x and y, the way into the free cells).
fn circle(frames: usize, dir: [f64; 2]) -> Vec<[f64; 2]> {
    (1..=frames)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / PER_TURN as f64;
            let (u, v) = (RADIUS * (1.0 - a.cos()), RADIUS * a.sin());
            [dir[0] * u, dir[1] * v]
        })
        .collect()
}

/// Whether every cell of `[x0, x1) × [y0, y1)` is in the grid and blocked only inside
/// `[bx0, bx1) × [by0, by1)` (`inner`; those may be either), and none of them an end.
fn window_clear(g: &Grid, outer: [isize; 4], inner: [isize; 4], ends: &[usize]) -> bool {
    let [x0, y0, x1, y1] = outer;
    if x0 < 0 || y0 < 0 || x1 > g.w as isize || y1 > g.h as isize {
        return false;
    }
    let [bx0, by0, bx1, by1] = inner;
    (y0..y1).all(|y| {
        (x0..x1).all(|x| {
            let c = y as usize * g.w + x as usize;
            let inside = (bx0..bx1).contains(&x) && (by0..by1).contains(&y);
            (inside || !g.blocked[c]) && !ends.contains(&c)
        })
    })
}

/// Where the edits are chosen: the map's cells, its scene, the first path, the cells of
/// the ends (kept clear of every edit), the cell size (px) and the frames of an edit.
#[derive(Clone, Copy)]
pub struct Site<'a> {
    pub g: &'a Grid,
    pub scene: &'a Scene,
    pub path: &'a [Point],
    pub ends: &'a [usize],
    pub cell_px: f64,
    pub frames: usize,
}

/// Squared distance from `p` to the nearest of `path`'s vertices.
fn near(path: &[Point], p: Point) -> f64 {
    path.iter()
        .map(|q| (q - p).norm_squared())
        .fold(f64::INFINITY, f64::min)
}

/// The furniture nearest `path`: an obstacle without rooms at most 8 × 8 cells whose
/// cells 2 round it are free and hold neither end (`ends`: cell indices).
pub fn furniture(site: &Site) -> Option<Edit> {
    let mut best: Option<(f64, usize)> = None;
    for (i, obstacle) in site.scene.obstacles.iter().enumerate() {
        if obstacle.has_holes() {
            continue;
        }
        let ring = &obstacle.exterior;
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in ring {
            lo = [lo[0].min(p.x), lo[1].min(p.y)];
            hi = [hi[0].max(p.x), hi[1].max(p.y)];
        }
        let cells = |v: f64| (v / site.cell_px).round() as isize;
        let b = [cells(lo[0]), cells(lo[1]), cells(hi[0]), cells(hi[1])];
        if b[2] - b[0] > 8 || b[3] - b[1] > 8 {
            continue;
        }
        if !window_clear(
            site.g,
            [b[0] - 2, b[1] - 2, b[2] + 2, b[3] + 2],
            b,
            site.ends,
        ) {
            continue;
        }
        let c = Point::new((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0);
        let d = near(site.path, c);
        if best.is_none_or(|(e, _)| d < e) {
            best = Some((d, i));
        }
    }
    let (_, i) = best?;
    let ring = site.scene.obstacles[i].exterior.clone();
    Some(Edit {
        kind: "furniture",
        obstacle: i,
        hole: None,
        vertices: (0..ring.len()).collect(),
        offsets: circle(site.frames, [1.0, 1.0]),
        ring,
    })
}

/// The way into the free cells from a cell corner (cx, cy) where the cell on one diagonal
/// side is blocked and the 12 cells of the 4 × 4 round the corner outside that side's
/// 2 × 2 are free and hold neither end (a wall one cell thick counts: the dragged corner
/// stays within 1.5 px of its free side); `None` at any other corner.
fn corner_dir(g: &Grid, cx: isize, cy: isize, ends: &[usize]) -> Option<[f64; 2]> {
    let blocked = |x: isize, y: isize| {
        x >= 0
            && y >= 0
            && (x as usize) < g.w
            && (y as usize) < g.h
            && g.blocked[y as usize * g.w + x as usize]
    };
    // The blocked side: (qx, qy) = -1 or 1 of the corner; outward is -q.
    [(-1, -1), (1, -1), (-1, 1), (1, 1)]
        .into_iter()
        .find_map(|(qx, qy)| {
            let (x0, y0) = (
                if qx < 0 { cx - 2 } else { cx },
                if qy < 0 { cy - 2 } else { cy },
            );
            let inner = [x0, y0, x0 + 2, y0 + 2];
            let next = blocked(
                if qx < 0 { cx - 1 } else { cx },
                if qy < 0 { cy - 1 } else { cy },
            );
            (next && window_clear(g, [cx - 2, cy - 2, cx + 2, cy + 2], inner, ends))
                .then_some([-qx as f64, -qy as f64])
        })
}

/// A wall corner found by [`wall_corner`].
struct Corner {
    d: f64,
    obstacle: usize,
    hole: Option<usize>,
    vertex: usize,
    dir: [f64; 2],
}

/// The wall corner nearest `path`: a vertex of any ring at a cell corner where
/// [`corner_dir`] finds a way into free cells, dragged round a circle that way.
pub fn wall_corner(site: &Site) -> Option<Edit> {
    let mut best: Option<Corner> = None;
    for (obstacle, polygon) in site.scene.obstacles.iter().enumerate() {
        let rings = std::iter::once((None, &polygon.exterior)).chain(
            polygon
                .interiors
                .iter()
                .enumerate()
                .map(|(j, h)| (Some(j), h)),
        );
        for (hole, ring) in rings {
            for (vertex, p) in ring.iter().enumerate() {
                let (cx, cy) = (p.x / site.cell_px, p.y / site.cell_px);
                let d = near(site.path, *p);
                if cx.fract() != 0.0 || cy.fract() != 0.0 || best.as_ref().is_some_and(|b| d >= b.d)
                {
                    continue;
                }
                if let Some(dir) = corner_dir(site.g, cx as isize, cy as isize, site.ends) {
                    best = Some(Corner {
                        d,
                        obstacle,
                        hole,
                        vertex,
                        dir,
                    });
                }
            }
        }
    }
    let c = best?;
    let ring = match c.hole {
        None => site.scene.obstacles[c.obstacle].exterior.clone(),
        Some(j) => site.scene.obstacles[c.obstacle].interiors[j].clone(),
    };
    Some(Edit {
        kind: "wall corner",
        obstacle: c.obstacle,
        hole: c.hole,
        vertices: vec![c.vertex],
        offsets: circle(site.frames, c.dir),
        ring,
    })
}
