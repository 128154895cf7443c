//! Map masks for the map tests (tests/maps.rs, tests/realmap_oracle.rs): hand-drawn grids
//! and random room maps, made here (no real map is read). Masks are row-major, one byte a
//! pixel (1 blocked, 0 free); pixel (x, y) covers [x, x+1]×[y, y+1] (pixel-area frame, y
//! down).

#![allow(dead_code)] // each test file uses its part

/// `#` blocked, `?` unknown (blocked by default, as map_server's trinary mode), else free.
pub fn grid(rows: &[&str]) -> (Vec<u8>, usize, usize) {
    let w = rows[0].len();
    assert!(rows.iter().all(|r| r.len() == w), "ragged map");
    let b = rows
        .iter()
        .flat_map(|r| r.bytes().map(|c| (c == b'#' || c == b'?') as u8))
        .collect();
    (b, w, rows.len())
}

/// How [`room_map`] draws: the two suites test different things (exact outlines; plans
/// against the oracle), so their maps differ in these knobs. Each style draws the same map
/// for a seed as it always has, so the proptest regression seeds stay meaningful.
#[derive(Debug, Clone, Copy)]
pub struct RoomStyle {
    /// Rooms are `min_cell + 0..8` px apart.
    pub min_cell: usize,
    /// At least this many doors (plus 0..12 more).
    pub min_doors: u64,
    /// Each door pixel picks its wall (vertical or horizontal) on its own, cutting ragged
    /// openings; otherwise each door is one straight opening in one wall.
    pub ragged_doors: bool,
    /// Furniture blocks are 1..=`furniture` px a side.
    pub furniture: u64,
    /// One furniture pixel in this many is left free (specks and holes).
    pub speck_one_in: u64,
    /// Maybe (one seed in two) an unknown band with spikes down the right side.
    pub unknown_band: bool,
}

/// tests/maps.rs's rooms: walls 1–2 px thick, ragged doors, furniture, specks, a staircase.
pub const OUTLINE_ROOMS: RoomStyle = RoomStyle {
    min_cell: 6,
    min_doors: 0,
    ragged_doors: true,
    furniture: 3,
    speck_one_in: 5,
    unknown_band: false,
};

/// tests/realmap_oracle.rs's rooms: wider rooms, at least four straight doors 1–3 px, larger
/// furniture, a 1-px staircase, and an unknown band with spikes in half the maps.
pub const ORACLE_ROOMS: RoomStyle = RoomStyle {
    min_cell: 7,
    min_doors: 4,
    ragged_doors: false,
    furniture: 4,
    speck_one_in: 6,
    unknown_band: true,
};

/// A `w × h` map of rooms on a grid, drawn from `seed` in `style`.
pub fn room_map(w: usize, h: usize, seed: u64, style: RoomStyle) -> Vec<u8> {
    let mut s = seed | 1;
    let mut next = move |n: u64| {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s % n.max(1)
    };
    let mut b = vec![0u8; w * h];
    let set = |b: &mut Vec<u8>, x: usize, y: usize, v: u8| {
        if x < w && y < h {
            b[y * w + x] = v;
        }
    };
    let cell = style.min_cell + next(8) as usize;
    let thick = 1 + next(2) as usize;
    for y in 0..h {
        for x in 0..w {
            if x % cell < thick || y % cell < thick {
                set(&mut b, x, y, 1);
            }
        }
    }
    for _ in 0..style.min_doors + next(12) {
        // Doors: 1–3 px openings.
        let (x, y) = (next(w as u64) as usize, next(h as u64) as usize);
        let len = 1 + next(3) as usize;
        let vertical = !style.ragged_doors && next(2) == 0;
        for k in 0..len {
            for t in 0..thick {
                let vertical = if style.ragged_doors {
                    next(2) != 0
                } else {
                    vertical
                };
                if vertical {
                    set(&mut b, x - x % cell + t, y + k, 0);
                } else {
                    set(&mut b, x + k, y - y % cell + t, 0);
                }
            }
        }
    }
    for _ in 0..next(10) {
        let (x, y) = (next(w as u64) as usize, next(h as u64) as usize);
        let (bw, bh) = (
            1 + next(style.furniture) as usize,
            1 + next(style.furniture) as usize,
        );
        for yy in y..y + bh {
            for xx in x..x + bw {
                set(&mut b, xx, yy, (next(style.speck_one_in) != 0) as u8);
            }
        }
    }
    let x0 = next(w as u64) as usize;
    for k in 0..h.min(w) / 2 {
        set(&mut b, x0 + k, k * 2 / 3, 1);
    }
    if style.unknown_band && next(2) == 0 {
        let band = w - w / 6;
        for y in 0..h {
            for x in band..w {
                set(&mut b, x, y, (y % 5 != 2 || x > band + 3) as u8);
            }
        }
    }
    b
}

/// A convex polygon: `k` corners at the angles `turns` (fractions of a turn, any order) on
/// the ellipse of radii `rx`, `ry` about (`cx`, `cy`), turned by `tilt` radians. Its sides
/// drawn on pixels are digital straight segments of any slope.
pub fn convex_polygon(
    (cx, cy): (f64, f64),
    (rx, ry): (f64, f64),
    tilt: f64,
    turns: &[f64],
) -> Vec<turnpath::geom::Point> {
    let mut t: Vec<f64> = turns.to_vec();
    t.sort_by(f64::total_cmp);
    let (c, s) = (tilt.cos(), tilt.sin());
    t.iter()
        .map(|u| {
            let a = u * std::f64::consts::TAU;
            let (x, y) = (rx * a.cos(), ry * a.sin());
            turnpath::geom::pt(cx + c * x - s * y, cy + s * x + c * y)
        })
        .collect()
}

/// The mask of `polygons` drawn hard by `turnpath::raster` (a pixel whose centre is inside
/// is blocked), or with `rooms` the polygons are the free floor and the rest is blocked.
pub fn polygon_mask(
    polygons: &[Vec<turnpath::geom::Point>],
    w: usize,
    h: usize,
    rooms: bool,
) -> Vec<u8> {
    turnpath::raster::coverage(polygons, w, h, 1)
        .iter()
        .map(|&c| ((c > 0.5) != rooms) as u8)
        .collect()
}
