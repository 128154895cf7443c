//! Moving AI Lab grid maps (`.map`, Sturtevant's benchmark format): four header lines
//! `type octile`, `height H`, `width W`, `map`, then H rows of W characters. `.` `G` (ground)
//! and `S` (swamp) are free; `@` `O` (out of bounds), `T` (trees) and `W` (water) are
//! blocked. Each cell becomes `n × n` pixels ([`CELL_PX_DEFAULT`]); row 0 is at the top.
//!
//! ```
//! use turnpath::scene::movingai::parse_movingai;
//! let map = parse_movingai("type octile\nheight 2\nwidth 3\nmap\n.@.\n..T\n", 2).unwrap();
//! assert_eq!((map.width, map.height), (6, 4));
//! assert_eq!(map.blocked(false).iter().filter(|&&b| b == 1).count(), 8);
//! ```

use crate::geom::Point;
use crate::scene::occupancy::{Cell, OccupancyMap};
use crate::scene::Scene;
use crate::Error;

/// Pixels per cell side when a `.map` opens (a 1-cell corridor is 2 px wide).
pub const CELL_PX_DEFAULT: usize = 2;
/// Largest pixels per cell side.
pub const CELL_PX_MAX: usize = 16;

fn bad(what: impl Into<String>, message: impl Into<String>) -> Error {
    Error::BadMap {
        what: what.into(),
        message: message.into(),
    }
}

/// A header line `key value`: its index and its value.
fn header<'a>(
    lines: &mut impl Iterator<Item = (usize, &'a str)>,
    key: &str,
) -> Result<(usize, &'a str), Error> {
    let (n, line) = lines
        .next()
        .ok_or_else(|| bad(key, "missing (the file ends in its header)"))?;
    let mut parts = line.split_whitespace();
    if parts.next() != Some(key) {
        return Err(bad(
            format!("line {}", n + 1),
            format!("expected `{key}`, not {:?}", clip(line)),
        ));
    }
    Ok((n, parts.next().unwrap_or("")))
}

/// The first characters of a line, for a message that stays one short line.
fn clip(line: &str) -> String {
    line.chars().take(40).collect()
}

/// Parse a `.map` with each cell as `cell_px × cell_px` pixels.
pub fn parse_movingai(text: &str, cell_px: usize) -> Result<OccupancyMap, Error> {
    parse_cells(text, cell_px)?.upscaled(cell_px)
}

/// A `.map` opened as the app opens it: its cells (one pixel each, as [`parse_movingai`]
/// with `cell_px` 1 reads them) and the scene of the map at `cell_px` per cell, which is
/// [`OccupancyMap::scene`] of [`parse_movingai`]`(text, cell_px)`, found on the cells
/// ([`OccupancyMap::scene_scaled`]: no pixels are made unless `tolerance` simplifies), with
/// `ends` as its start and goal when given (else the map's [`OccupancyMap::free_ends`]).
pub fn open_movingai(
    text: &str,
    cell_px: usize,
    tolerance: f64,
    ends: Option<(Point, Point)>,
) -> Result<(OccupancyMap, Scene), Error> {
    let map = parse_cells(text, cell_px)?;
    let scene = map.scene_scaled(cell_px, false, tolerance, ends);
    Ok((map, scene))
}

/// The cells of a `.map` (one pixel each), its sides checked for `cell_px` per cell.
fn parse_cells(text: &str, cell_px: usize) -> Result<OccupancyMap, Error> {
    if !(1..=CELL_PX_MAX).contains(&cell_px) {
        return Err(Error::BadOption {
            name: "cell_px".into(),
            message: format!("must be a whole number from 1 to {CELL_PX_MAX}"),
        });
    }
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, kind) = header(&mut lines, "type")?;
    if kind != "octile" {
        return Err(bad("type", format!("must be octile, not {:?}", clip(kind))));
    }
    // The side in cells, checked against the largest map before anything is multiplied
    // or allocated: a header may claim any number.
    let max_cells = crate::error::MAX_IMAGE_SIDE as usize / cell_px;
    let mut size = |key: &str| -> Result<usize, Error> {
        let (n, v) = header(&mut lines, key)?;
        let what = || format!("{key} (line {})", n + 1);
        let cells = v.parse::<u64>().ok().filter(|&c| c > 0).ok_or_else(|| {
            bad(
                what(),
                format!("must be a whole number above 0, not {:?}", clip(v)),
            )
        })?;
        if cells > max_cells as u64 {
            return Err(bad(
                what(),
                format!(
                    "{cells} cells; the largest map is {max_cells} cells a side at {cell_px} px \
                     per cell ({} px)",
                    crate::error::MAX_IMAGE_SIDE
                ),
            ));
        }
        Ok(cells as usize)
    };
    let height = size("height")?;
    let width = size("width")?;
    header(&mut lines, "map")?;
    let mut cells = Vec::with_capacity(width * height);
    for row in 0..height {
        let (_, line) = lines.next().ok_or_else(|| {
            bad(
                "rows",
                format!("{row} rows, the header says height {height}"),
            )
        })?;
        let line = line.trim_end();
        // The common case, one byte a cell, read by a table; anything else (a row of
        // another length, a character that is not a terrain) is named below.
        // (One pass: the row's cells pushed while checking them, taken back if one fails.)
        if line.len() == width {
            let at = cells.len();
            let mut known = true;
            cells.extend(line.bytes().map(|b| {
                let c = TERRAIN[b as usize];
                known &= c.is_some();
                c.unwrap_or(Cell::Free)
            }));
            if known {
                continue;
            }
            cells.truncate(at);
        }
        if line.chars().count() != width {
            return Err(bad(
                format!("row {row}"),
                format!(
                    "{} cells, the header says width {width}",
                    line.chars().count()
                ),
            ));
        }
        for (col, c) in line.chars().enumerate() {
            cells.push(match c {
                '.' | 'G' | 'S' => Cell::Free,
                '@' | 'O' | 'T' | 'W' => Cell::Occupied,
                other => {
                    return Err(bad(
                        format!("row {row}, column {col}"),
                        format!("{other:?} is not a terrain (. G S free; @ O T W blocked)"),
                    ))
                }
            });
        }
    }
    if let Some((n, _)) = lines.next() {
        return Err(bad(
            format!("line {}", n + 1),
            format!("more rows than the header's height {height}"),
        ));
    }
    let mut map = OccupancyMap::new(width, height, cells)?;
    map.units = Some(("cell".into(), 1.0));
    Ok(map)
}

/// Each byte's terrain: `None` for a byte that is none (the slow path names it).
const TERRAIN: [Option<Cell>; 256] = {
    let mut t = [None; 256];
    t[b'.' as usize] = Some(Cell::Free);
    t[b'G' as usize] = Some(Cell::Free);
    t[b'S' as usize] = Some(Cell::Free);
    t[b'@' as usize] = Some(Cell::Occupied);
    t[b'O' as usize] = Some(Cell::Occupied);
    t[b'T' as usize] = Some(Cell::Occupied);
    t[b'W' as usize] = Some(Cell::Occupied);
    t
};

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;

    #[test]
    fn broken_maps_name_the_problem() {
        let good = "type octile\nheight 2\nwidth 2\nmap\n..\n@T\n";
        assert_eq!(parse_movingai(good, 1).unwrap().cells[2], Cell::Occupied);
        for (text, what) in [
            ("", "type"),
            ("type grid\nheight 2\nwidth 2\nmap\n..\n..\n", "type"),
            ("type octile\nwidth 2\nheight 2\nmap\n..\n..\n", "line 2"),
            (
                "type octile\nheight x\nwidth 2\nmap\n..\n..\n",
                "height (line 2)",
            ),
            ("type octile\nheight 2\nwidth 2\nmap\n..\n", "rows"),
            ("type octile\nheight 2\nwidth 2\nmap\n..\n...\n", "row 1"),
            (
                "type octile\nheight 2\nwidth 2\nmap\n..\n.x\n",
                "row 1, column 1",
            ),
            ("type octile\nheight 1\nwidth 2\nmap\n..\n..\n", "line 6"),
        ] {
            match parse_movingai(text, 2) {
                Err(Error::BadMap { what: w, .. }) => assert_eq!(w, what, "{text:?}"),
                other => panic!("{text:?}: {other:?}"),
            }
        }
        // Sizes past the largest map are refused before anything is multiplied or allocated.
        for (w, cell_px) in [
            ("9223372036854775858", 2),
            ("4611686018427387929", 2),
            ("18446744073709551616", 1),
            ("2049", 2),
            ("257", 16),
        ] {
            let text = format!("type octile\nheight 1\nwidth {w}\nmap\n..\n");
            let e = parse_movingai(&text, cell_px).unwrap_err();
            assert!(
                matches!(&e, Error::BadMap { what, .. } if what == "width (line 3)"),
                "{e}"
            );
            assert!(!e.to_string().starts_with("map: map:"), "{e}");
        }
        let tall = parse_movingai("type octile\nheight 2048\nwidth 1\nmap\n.\n", 2);
        assert!(matches!(tall, Err(Error::BadMap { what, .. }) if what == "rows"));
        assert!(matches!(
            parse_movingai(good, 0),
            Err(Error::BadOption { .. })
        ));
    }
}
