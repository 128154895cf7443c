//! Which pictures are maps, and which pixels of a map are free.
//!
//! **Free pixels** (one rule for every map picture, map_server's): a pixel's grey is the
//! average of its red, green and blue (alpha is composited on white by whoever decodes the
//! picture, as the CLI and the app do), its occupancy p = (255 − grey)/255 (grey/255 for
//! light obstacles, map_server's `negate`); p < [`MAP_FREE_THRESH`] is free,
//! p > [`MAP_OCCUPIED_THRESH`] occupied, anything between unknown, and unknown blocks
//! unless `unknown_free`. So a pixel is free only when it is clearly free (grey ≥ 206): a
//! 1-px antialiased wall never vanishes, and a line drawing's grey fringe blocks.
//!
//! **Maps or photos** ([`classify_obstacles`]): the picture is binarised as a photo would be
//! (Otsu, or the manual threshold), and its obstacle pixels are split into 8-connected
//! components. Components smaller than 1/2000 of the picture (at least 16 px) are specks.
//! The paper's pictures are a few compact objects on a plain ground, so the picture is a
//! **photo** when every other component keeps off the image edge, is thick (a pixel at
//! chessboard distance ≥ [`MIN_DEPTH_PX`] from the ground) and compact (that depth at least
//! [`MIN_DEPTH_RATIO`] × √area: a disc is 0.56, the paper's stars about 0.3, a wall
//! network or a long wall below 0.1), there are at most [`MAX_PHOTO_OBJECTS`] of them and
//! specks hold less than half the obstacle pixels. Anything else is a **map**: blocked
//! space runs to the image edge (walls, unknown space), walls are thin (floor plans, line
//! drawings), most blocked pixels are specks or dashes (dotted walls, random grids), or
//! there are many obstacles. A picture with no obstacle pixels is a photo (nothing stands
//! out; either reading finds no obstacle).

use super::*;

/// map_server's default `free_thresh`: occupancy below it is free.
pub const MAP_FREE_THRESH: f64 = 0.196;
/// map_server's default `occupied_thresh`: occupancy above it is occupied.
pub const MAP_OCCUPIED_THRESH: f64 = 0.65;
/// A photo's objects have a pixel at least this deep (chessboard distance to the ground).
pub const MIN_DEPTH_PX: u32 = 4;
/// A photo's objects are at least this deep for their size (depth / √area).
pub const MIN_DEPTH_RATIO: f64 = 0.12;
/// A photo has at most this many objects (more is a map's furniture or a grid).
pub const MAX_PHOTO_OBJECTS: usize = 30;

/// How a picture is read, and why, in words for the user.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Reading {
    /// A map (exact pixel outlines, map_server's free rule) rather than a photo.
    pub map: bool,
    /// Why, e.g. "blocked space runs to the image edge".
    pub reason: String,
}

impl Reading {
    /// A reading and its reason.
    pub fn new(map: bool, reason: impl Into<String>) -> Reading {
        Reading {
            map,
            reason: reason.into(),
        }
    }
}

/// Whether a pixel of grey-sum `sum` (r + g + b, 0–765) is blocked in a map by the rule
/// of the module doc at map_server's default thresholds.
pub fn map_pixel_blocked(sum: u16, polarity: Polarity, unknown_free: bool) -> bool {
    let s = sum as f64;
    let p = match polarity {
        Polarity::Dark => (765.0 - s) / 765.0,
        Polarity::Light => s / 765.0,
    };
    p > MAP_OCCUPIED_THRESH || (!unknown_free && p >= MAP_FREE_THRESH)
}

/// The blocked mask (1 = blocked) of an RGBA picture read as a map, into `out`.
pub fn map_blocked_into(rgba: &[u8], polarity: Polarity, unknown_free: bool, out: &mut Vec<u8>) {
    out.clear();
    out.extend(rgba.chunks_exact(4).map(|px| {
        let sum = px[0] as u16 + px[1] as u16 + px[2] as u16;
        map_pixel_blocked(sum, polarity, unknown_free) as u8
    }));
}

/// The grey level that splits a map's blocked and free greys as a threshold does (dark
/// obstacles: grey ≤ t blocked; light: grey > t blocked), for the detection's `threshold`.
pub fn map_grey_threshold(polarity: Polarity, unknown_free: bool) -> u8 {
    let blocked = |g: u8| map_pixel_blocked(3 * g as u16, polarity, unknown_free);
    match polarity {
        Polarity::Dark => (0..=255u8).rev().find(|&g| blocked(g)).unwrap_or(0),
        Polarity::Light => (0..=255u8).rev().find(|&g| !blocked(g)).unwrap_or(0),
    }
}

/// How `opts` has a picture read: as `opts.kind` says, or by [`classify_gray`] when it
/// is `Auto`. `gray` is the picture's stage-1 grey levels.
pub fn choose_reading(gray: &[u8], width: usize, height: usize, opts: &DetectOptions) -> Reading {
    match opts.kind {
        ImageKind::Map => Reading::new(true, "chosen: read as a map"),
        ImageKind::Photo => Reading::new(false, "chosen: read as a photo"),
        ImageKind::Auto => classify_gray(gray, width, height, opts),
    }
}

/// Read a picture as [`classify_obstacles`] does from its grey levels (`gray`, one byte a
/// pixel, as stage 1 gives them) and the photo threshold the options choose.
pub fn classify_gray(gray: &[u8], width: usize, height: usize, opts: &DetectOptions) -> Reading {
    let hist = threshold::histogram(gray);
    let Some(otsu) = threshold::otsu_threshold(&hist) else {
        return Reading::new(false, "one grey level: nothing stands out from the ground");
    };
    let t = match opts.threshold {
        ThresholdMode::Otsu => otsu,
        ThresholdMode::Manual(t) => t,
    };
    let obstacle = threshold::binarize(gray, t, opts.polarity);
    classify_obstacles(&obstacle, width, height)
}

/// Map or photo from a binary obstacle mask (1 = obstacle), by the rule of the module doc.
pub fn classify_obstacles(obstacle: &[u8], width: usize, height: usize) -> Reading {
    let n = width * height;
    let depth = chessboard_depth(obstacle, width, height);
    let parts = components(obstacle, &depth, width, height);
    let total: usize = parts.iter().map(|c| c.area).sum();
    if total == 0 {
        return Reading::new(false, "nothing stands out from the ground");
    }
    let speck = (n / 2000).max(16);
    let objects: Vec<&Part> = parts.iter().filter(|c| c.area >= speck).collect();
    let in_specks = total - objects.iter().map(|c| c.area).sum::<usize>();
    if objects.iter().any(|c| c.edge) {
        return Reading::new(
            true,
            "blocked space runs to the image edge (walls or unknown space around the map)",
        );
    }
    if 2 * in_specks >= total {
        return Reading::new(
            true,
            format!(
                "most blocked pixels ({}%) are specks or dashes (a dotted drawing or a grid)",
                100 * in_specks / total
            ),
        );
    }
    if objects.len() > MAX_PHOTO_OBJECTS {
        return Reading::new(
            true,
            format!(
                "{} separate obstacles (a photo has at most {MAX_PHOTO_OBJECTS})",
                objects.len()
            ),
        );
    }
    if let Some(c) = objects.iter().find(|c| {
        c.depth < MIN_DEPTH_PX || (c.depth as f64) < MIN_DEPTH_RATIO * (c.area as f64).sqrt()
    }) {
        return Reading::new(
            true,
            format!(
                "thin walls: a blocked region of {} px is at most {} px thick",
                c.area,
                2 * c.depth
            ),
        );
    }
    Reading::new(
        false,
        format!(
            "{} compact object{} on a plain ground, none at the image edge",
            objects.len(),
            if objects.len() == 1 { "" } else { "s" }
        ),
    )
}

/// One 8-connected component of obstacle pixels.
struct Part {
    area: usize,
    /// Touches the image's edge.
    edge: bool,
    /// Its deepest pixel's chessboard distance to the ground (1 on its rim).
    depth: u32,
}

/// Each obstacle pixel's chessboard distance to the nearest ground pixel (outside the image
/// is ground); 0 on the ground. Two passes over the 8-neighbourhood.
fn chessboard_depth(obstacle: &[u8], w: usize, h: usize) -> Vec<u16> {
    // u16: half the memory of a 4096² picture's u32s; depths saturate past 65535.
    let mut d = vec![0u16; w * h];
    let at = |d: &[u16], x: isize, y: isize| -> u16 {
        if x < 0 || y < 0 || x >= w as isize || y >= h as isize {
            0
        } else {
            d[y as usize * w + x as usize]
        }
    };
    for y in 0..h as isize {
        for x in 0..w as isize {
            let i = y as usize * w + x as usize;
            if obstacle[i] != 0 {
                let m = [(-1, 0), (-1, -1), (0, -1), (1, -1)]
                    .iter()
                    .map(|&(dx, dy)| at(&d, x + dx, y + dy))
                    .min()
                    .unwrap_or(0);
                d[i] = m.saturating_add(1);
            }
        }
    }
    for y in (0..h as isize).rev() {
        for x in (0..w as isize).rev() {
            let i = y as usize * w + x as usize;
            if obstacle[i] != 0 {
                let m = [(1, 0), (1, 1), (0, 1), (-1, 1)]
                    .iter()
                    .map(|&(dx, dy)| at(&d, x + dx, y + dy))
                    .min()
                    .unwrap_or(0);
                d[i] = d[i].min(m.saturating_add(1));
            }
        }
    }
    d
}

/// The 8-connected components of the obstacle pixels, with their area, edge contact and depth.
fn components(obstacle: &[u8], depth: &[u16], w: usize, h: usize) -> Vec<Part> {
    let mut seen = vec![false; w * h];
    let mut parts = Vec::new();
    let mut stack = Vec::new();
    for s in 0..w * h {
        if obstacle[s] == 0 || seen[s] {
            continue;
        }
        let mut part = Part {
            area: 0,
            edge: false,
            depth: 0,
        };
        seen[s] = true;
        stack.push(s);
        while let Some(i) = stack.pop() {
            let (x, y) = (i % w, i / w);
            part.area += 1;
            part.edge |= x == 0 || y == 0 || x + 1 == w || y + 1 == h;
            part.depth = part.depth.max(depth[i] as u32);
            for ny in y.saturating_sub(1)..=(y + 1).min(h - 1) {
                for nx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
                    let j = ny * w + nx;
                    if obstacle[j] != 0 && !seen[j] {
                        seen[j] = true;
                        stack.push(j);
                    }
                }
            }
        }
        parts.push(part);
    }
    parts
}
