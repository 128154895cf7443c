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
            None => &mut scene.obstacles[self.obstacle],
            Some(j) => &mut scene.holes[self.obstacle][j],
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
/// `[bx0, bx1) × [by0, by1)` (`inner` says whether those inner cells must be blocked).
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

/// Squared distance from `p` to the nearest of `path`'s vertices.
fn near(path: &[Point], p: Point) -> f64 {
    path.iter()
        .map(|q| (q - p).norm_squared())
        .fold(f64::INFINITY, f64::min)
}

/// The furniture nearest `path`: an obstacle without rooms at most 8 × 8 cells whose
/// cells 2 round it are free and hold neither end (`ends`: cell indices).
pub fn furniture(
    g: &Grid,
    scene: &Scene,
    path: &[Point],
    ends: &[usize],
    cell_px: f64,
    frames: usize,
) -> Option<Edit> {
    let mut best: Option<(f64, usize)> = None;
    for (i, ring) in scene.obstacles.iter().enumerate() {
        if scene.holes.get(i).is_some_and(|h| !h.is_empty()) {
            continue;
        }
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in ring {
            lo = [lo[0].min(p.x), lo[1].min(p.y)];
            hi = [hi[0].max(p.x), hi[1].max(p.y)];
        }
        let cells = |v: f64| (v / cell_px).round() as isize;
        let b = [cells(lo[0]), cells(lo[1]), cells(hi[0]), cells(hi[1])];
        if b[2] - b[0] > 8 || b[3] - b[1] > 8 {
            continue;
        }
        if !window_clear(g, [b[0] - 2, b[1] - 2, b[2] + 2, b[3] + 2], b, ends) {
            continue;
        }
        let c = Point::new((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0);
        let d = near(path, c);
        if best.is_none_or(|(e, _)| d < e) {
            best = Some((d, i));
        }
    }
    let (_, i) = best?;
    let ring = scene.obstacles[i].clone();
    Some(Edit {
        kind: "furniture",
        obstacle: i,
        hole: None,
        vertices: (0..ring.len()).collect(),
        offsets: circle(frames, [1.0, 1.0]),
        ring,
    })
}

/// The wall corner nearest `path`: a vertex of any ring at a cell corner where the 2 × 2
/// cells on one diagonal side are blocked and the other 12 of the 4 × 4 round it free
/// (and hold neither end), dragged round a circle into the free side.
pub fn wall_corner(
    g: &Grid,
    scene: &Scene,
    path: &[Point],
    ends: &[usize],
    cell_px: f64,
    frames: usize,
) -> Option<Edit> {
    let mut best: Option<(f64, usize, Option<usize>, usize, [f64; 2])> = None;
    let no_holes = Vec::new();
    for (i, outer) in scene.obstacles.iter().enumerate() {
        let holes = scene.holes.get(i).unwrap_or(&no_holes);
        let rings = std::iter::once((None, outer))
            .chain(holes.iter().enumerate().map(|(j, h)| (Some(j), h)));
        for (hole, ring) in rings {
            for (v, p) in ring.iter().enumerate() {
                let (cx, cy) = (p.x / cell_px, p.y / cell_px);
                if cx.fract() != 0.0 || cy.fract() != 0.0 {
                    continue;
                }
                let (cx, cy) = (cx as isize, cy as isize);
                let d = near(path, *p);
                if best.as_ref().is_some_and(|b| d >= b.0) {
                    continue;
                }
                // The blocked quadrant: (qx, qy) = -1 or 1 of the corner; outward is -q.
                for (qx, qy) in [(-1, -1), (1, -1), (-1, 1), (1, 1)] {
                    let inner = [
                        if qx < 0 { cx - 2 } else { cx },
                        if qy < 0 { cy - 2 } else { cy },
                        if qx < 0 { cx } else { cx + 2 },
                        if qy < 0 { cy } else { cy + 2 },
                    ];
                    let all_blocked = (inner[1]..inner[3]).all(|y| {
                        (inner[0]..inner[2]).all(|x| {
                            x >= 0
                                && y >= 0
                                && (x as usize) < g.w
                                && (y as usize) < g.h
                                && g.blocked[y as usize * g.w + x as usize]
                        })
                    });
                    if all_blocked && window_clear(g, [cx - 2, cy - 2, cx + 2, cy + 2], inner, ends)
                    {
                        best = Some((d, i, hole, v, [-qx as f64, -qy as f64]));
                        break;
                    }
                }
            }
        }
    }
    let (_, i, hole, v, dir) = best?;
    let ring = match hole {
        None => scene.obstacles[i].clone(),
        Some(j) => scene.holes[i][j].clone(),
    };
    Some(Edit {
        kind: "wall corner",
        obstacle: i,
        hole,
        vertices: vec![v],
        offsets: circle(frames, dir),
        ring,
    })
}
