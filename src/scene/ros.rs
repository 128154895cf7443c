//! ROS map_server maps: the YAML file and the PGM image it names (pure: bytes in, map out).
//!
//! PGM: binary `P5` and plain `P2`, 8-bit and 16-bit (maxval up to 65535, big-endian in
//! P5), `#` comments in the header. YAML: map_server's flat form, e.g.
//! `image: map.pgm`, `resolution: 0.05`, `origin: [-10.0, -10.0, 0.0]`, `negate: 0`,
//! `occupied_thresh: 0.65`, `free_thresh: 0.196`, `mode: trinary` (or `scale`, `raw`).
//!
//! Classification (map_server's rule): a pixel value v of maxval M has occupancy
//! p = (M − v)/M, or v/M with `negate`; p > occupied_thresh is occupied, p < free_thresh
//! free, anything between unknown. In `raw` mode v itself is the occupancy in percent
//! (0–100; above 100 is unknown). `scale` classifies like `trinary` (its graded costs in
//! between are unknown to a planner that only knows free and blocked).
//!
//! ```
//! use turnpath::scene::occupancy::Cell;
//! use turnpath::scene::ros::{parse_pgm, parse_yaml, ros_map};
//! let yaml = parse_yaml("image: m.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\n\
//!                        occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n").unwrap();
//! let pgm = b"P5 3 1 255\n\x00\xcd\xfe";
//! let map = ros_map(&parse_pgm(pgm).unwrap(), Some(&yaml)).unwrap();
//! assert_eq!(map.cells, vec![Cell::Occupied, Cell::Unknown, Cell::Free]);
//! assert_eq!(map.frame.unwrap().origin, [-1.0, -2.0, 0.0]);
//! ```

use crate::scene::occupancy::{check_size, Cell, MapFrame, OccupancyMap};
use crate::Error;

fn bad(what: impl Into<String>, message: impl Into<String>) -> Error {
    Error::BadMap {
        what: what.into(),
        message: message.into(),
    }
}

/// A decoded grey image: values row by row from the top, and their maxval.
#[derive(Debug, Clone, PartialEq)]
pub struct Pgm {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Largest value (255 or up to 65535).
    pub maxval: u16,
    /// The values row by row from the top.
    pub values: Vec<u16>,
}

/// Header tokens of a PGM: skips whitespace and `#` comments; returns the token and the
/// offset just after it.
fn token(bytes: &[u8], mut i: usize) -> Option<(&[u8], usize)> {
    loop {
        while i < bytes.len() && bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        if i < bytes.len() && bytes[i] == b'#' {
            while i < bytes.len() && bytes[i] != b'\n' && bytes[i] != b'\r' {
                i += 1;
            }
            continue;
        }
        break;
    }
    let start = i;
    while i < bytes.len() && !bytes[i].is_ascii_whitespace() && bytes[i] != b'#' {
        i += 1;
    }
    (i > start).then(|| (&bytes[start..i], i))
}

/// A header number no larger than `max` (checked before anything is multiplied by it).
fn header_number(bytes: &[u8], i: usize, name: &str, max: u64) -> Result<(usize, usize), Error> {
    let (t, next) =
        token(bytes, i).ok_or_else(|| bad("pgm", format!("the header ends before its {name}")))?;
    let shown = || String::from_utf8_lossy(&t[..t.len().min(24)]).into_owned();
    let n = std::str::from_utf8(t)
        .ok()
        .filter(|s| s.bytes().all(|c| c.is_ascii_digit()))
        .and_then(|s| s.parse::<u64>().ok().or(Some(u64::MAX)))
        .ok_or_else(|| {
            bad(
                "pgm",
                format!("{name} must be a whole number, not {:?}", shown()),
            )
        })?;
    if n > max {
        return Err(bad(
            "pgm",
            format!("{name} {} is above the largest, {max}", shown()),
        ));
    }
    Ok((n as usize, next))
}

/// Read a P5 or P2 PGM (8- or 16-bit).
pub fn parse_pgm(bytes: &[u8]) -> Result<Pgm, Error> {
    let magic = bytes
        .get(..2)
        .ok_or_else(|| bad("pgm", "the file is empty"))?;
    // The magic number is exactly two bytes: `P52` is not `P5` and a width of 2.
    let ends_token = |i: usize| {
        bytes
            .get(i)
            .is_none_or(|&c| c.is_ascii_whitespace() || c == b'#')
    };
    let binary = match magic {
        b"P5" if ends_token(2) => true,
        b"P2" if ends_token(2) => false,
        _ => {
            return Err(bad(
                "pgm",
                "not a greyscale PGM (it must start with P5 or P2)",
            ))
        }
    };
    // Sides beyond u32 cannot even be named in the size error; larger ones fail check_size.
    let (width, i) = header_number(bytes, 2, "width", u32::MAX as u64)?;
    let (height, i) = header_number(bytes, i, "height", u32::MAX as u64)?;
    let (maxval, i) = header_number(bytes, i, "maxval", 65535)?;
    if maxval == 0 {
        return Err(bad("pgm", "maxval must be from 1 to 65535, not 0"));
    }
    check_size(width, height)?;
    let n = width * height;
    let mut values = Vec::with_capacity(n);
    if binary {
        // Exactly one whitespace byte ends the header; a comment right after maxval ends
        // with its newline, which is that byte (Netpbm: "#" through the next CR or LF,
        // before the whitespace that delimits the raster, is a comment).
        let mut i = i;
        if bytes.get(i) == Some(&b'#') {
            while i < bytes.len() && bytes[i] != b'\n' && bytes[i] != b'\r' {
                i += 1;
            }
        }
        let data = bytes.get(i + 1..).unwrap_or(&[]);
        let size = if maxval > 255 { 2 } else { 1 };
        if data.len() < n * size {
            return Err(bad(
                "pgm",
                format!(
                    "the pixel data is truncated: {} bytes for {width}×{height} pixels of {size} byte(s)",
                    data.len()
                ),
            ));
        }
        if size == 1 {
            values.extend(data[..n].iter().map(|&b| b as u16));
        } else {
            values.extend(
                data[..2 * n]
                    .chunks_exact(2)
                    .map(|c| u16::from_be_bytes([c[0], c[1]])),
            );
        }
    } else {
        let mut at = i;
        for k in 0..n {
            let (t, next) = token(bytes, at).ok_or_else(|| {
                bad(
                    "pgm",
                    format!("the pixel data ends after {k} of {n} values"),
                )
            })?;
            let v = std::str::from_utf8(t)
                .ok()
                .and_then(|s| s.parse::<u32>().ok())
                .ok_or_else(|| bad("pgm", format!("pixel {k} is not a number")))?;
            values.push(v.min(u16::MAX as u32) as u16);
            at = next;
        }
    }
    if let Some(k) = values.iter().position(|&v| v > maxval as u16) {
        return Err(bad(
            "pgm",
            format!("pixel {k} is {} above maxval {maxval}", values[k]),
        ));
    }
    Ok(Pgm {
        width,
        height,
        maxval: maxval as u16,
        values,
    })
}

/// map_server's `mode`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MapMode {
    #[default]
    /// Free, occupied or unknown by the thresholds (the default).
    Trinary,
    /// Occupancy scaled from the grey level; read like trinary here.
    Scale,
    /// Raw values; read like trinary here.
    Raw,
}

/// The fields of a map_server YAML file.
#[derive(Debug, Clone, PartialEq)]
pub struct MapYaml {
    /// The PGM file the YAML names.
    pub image: String,
    /// Metres per pixel.
    pub resolution: f64,
    /// [x, y, θ] of the bottom-left pixel (metres, radians).
    pub origin: [f64; 3],
    /// Whether white means occupied.
    pub negate: bool,
    /// Occupancy above this is occupied.
    pub occupied_thresh: f64,
    /// Occupancy below this is free.
    pub free_thresh: f64,
    /// How grey levels map to cells.
    pub mode: MapMode,
}

/// Defaults for a PGM opened without its YAML (map_server's usual thresholds; one
/// definition with the map pictures' rule, [`crate::detect::MAP_OCCUPIED_THRESH`]).
pub const OCCUPIED_THRESH_DEFAULT: f64 = crate::detect::MAP_OCCUPIED_THRESH;
/// Free threshold for a PGM opened without its YAML.
pub const FREE_THRESH_DEFAULT: f64 = crate::detect::MAP_FREE_THRESH;

fn yaml_number(key: &str, v: &str) -> Result<f64, Error> {
    crate::num::parse_f64(v)
        .filter(|x| x.is_finite())
        .ok_or_else(|| {
            bad(
                format!("yaml: {key}"),
                format!("must be a number, not {v:?}"),
            )
        })
}

/// A line without its comment: YAML's `#` starts one only at the line's start or after
/// white space, outside quotes (`image: map#1.pgm` names `map#1.pgm`).
fn strip_comment(line: &str) -> &str {
    let mut quote = None;
    let mut prev = ' ';
    for (k, c) in line.char_indices() {
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None if c == '"' || c == '\'' => quote = Some(c),
            None if c == '#' && prev.is_whitespace() => return &line[..k],
            None => {}
        }
        prev = c;
    }
    line
}

/// A scalar without its quotes (one matching pair, as YAML writes `"a b.pgm"`).
fn unquote(v: &str) -> &str {
    for q in ['"', '\''] {
        if let Some(inner) = v.strip_prefix(q).and_then(|v| v.strip_suffix(q)) {
            return inner;
        }
    }
    v
}

/// map_server's YAML as `(key, value)` pairs: the byte-order mark, comments and quotes
/// removed, and a block list (`origin:` then `- x` lines) given in its flow form
/// `[x, y, yaw]`, as map_server's YAML reader takes either.
fn yaml_entries(text: &str) -> Result<Vec<(&str, String)>, Error> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut out: Vec<(&str, String)> = Vec::new();
    // The items of the block list under the last key, while its `- x` lines are read.
    let mut block: Option<Vec<&str>> = None;
    let end_block = |block: Option<Vec<&str>>, out: &mut Vec<(&str, String)>| {
        if let (Some(items), Some(last)) = (block, out.last_mut()) {
            if !items.is_empty() {
                last.1 = format!("[{}]", items.join(", "));
            }
        }
    };
    for (n, raw) in text.lines().enumerate() {
        let line = strip_comment(raw).trim();
        if line.is_empty() || line == "---" || line == "..." {
            continue;
        }
        let item = line
            .strip_prefix('-')
            .filter(|r| r.is_empty() || r.starts_with(' '));
        if let (Some(items), Some(item)) = (block.as_mut(), item) {
            items.push(unquote(item.trim()));
            continue;
        }
        end_block(block.take(), &mut out);
        let (key, value) = line.split_once(':').ok_or_else(|| {
            bad(
                format!("yaml: line {}", n + 1),
                format!("expected `key: value`, not {:?}", clip(line)),
            )
        })?;
        let value = value.trim();
        if value.is_empty() {
            block = Some(Vec::new());
        }
        out.push((unquote(key.trim()), unquote(value).to_string()));
    }
    end_block(block, &mut out);
    Ok(out)
}

fn clip(s: &str) -> String {
    s.chars().take(40).collect()
}

/// Parse map_server's YAML: `key: value` lines, `origin` as `[x, y, θ]` or as a block list.
pub fn parse_yaml(text: &str) -> Result<MapYaml, Error> {
    let (mut image, mut resolution, mut origin) = (None, None, None);
    let (mut negate, mut occ, mut free, mut mode) = (false, None, None, MapMode::Trinary);
    for (key, value) in yaml_entries(text)? {
        let value = value.as_str();
        match key {
            "image" => image = Some(value.to_string()),
            "resolution" => {
                let r = yaml_number(key, value)?;
                if r <= 0.0 {
                    return Err(bad(
                        "yaml: resolution",
                        "must be above 0 (metres per pixel)",
                    ));
                }
                resolution = Some(r)
            }
            "origin" => {
                let inner = value
                    .strip_prefix('[')
                    .and_then(|v| v.strip_suffix(']'))
                    .ok_or_else(|| bad("yaml: origin", "must be a list [x, y, yaw]"))?;
                let parts: Vec<&str> = inner.split(',').map(str::trim).collect();
                if parts.len() != 3 {
                    return Err(bad(
                        "yaml: origin",
                        format!("must have 3 numbers [x, y, yaw], not {}", parts.len()),
                    ));
                }
                let mut o = [0.0; 3];
                for (k, p) in parts.iter().enumerate() {
                    o[k] = yaml_number("origin", p)?;
                }
                origin = Some(o)
            }
            "negate" => {
                negate = match value {
                    "0" | "false" | "False" => false,
                    "1" | "true" | "True" => true,
                    _ => {
                        return Err(bad(
                            "yaml: negate",
                            format!("must be 0 or 1, not {value:?}"),
                        ))
                    }
                }
            }
            "occupied_thresh" => occ = Some(yaml_number(key, value)?),
            "free_thresh" => free = Some(yaml_number(key, value)?),
            "mode" => {
                mode = match value {
                    "trinary" => MapMode::Trinary,
                    "scale" => MapMode::Scale,
                    "raw" => MapMode::Raw,
                    _ => {
                        return Err(bad(
                            "yaml: mode",
                            format!("must be trinary, scale or raw, not {value:?}"),
                        ))
                    }
                }
            }
            // Other keys (e.g. a map's comments as keys) are not map_server's and ignored.
            _ => {}
        }
    }
    let missing = |k: &str| bad(format!("yaml: {k}"), "missing");
    let y = MapYaml {
        image: image.ok_or_else(|| missing("image"))?,
        resolution: resolution.ok_or_else(|| missing("resolution"))?,
        origin: origin.ok_or_else(|| missing("origin"))?,
        negate,
        occupied_thresh: occ.ok_or_else(|| missing("occupied_thresh"))?,
        free_thresh: free.ok_or_else(|| missing("free_thresh"))?,
        mode,
    };
    for (k, v) in [
        ("occupied_thresh", y.occupied_thresh),
        ("free_thresh", y.free_thresh),
    ] {
        if !(0.0..=1.0).contains(&v) {
            return Err(bad(format!("yaml: {k}"), "must be from 0 to 1"));
        }
    }
    if y.free_thresh > y.occupied_thresh {
        return Err(bad(
            "yaml: free_thresh",
            "must not be above occupied_thresh",
        ));
    }
    Ok(y)
}

/// Classify a PGM by map_server's rule; with `yaml` the map keeps its resolution and frame,
/// without it the usual thresholds apply and there is no scale.
pub fn ros_map(pgm: &Pgm, yaml: Option<&MapYaml>) -> Result<OccupancyMap, Error> {
    let (occ_t, free_t) = yaml.map_or((OCCUPIED_THRESH_DEFAULT, FREE_THRESH_DEFAULT), |y| {
        (y.occupied_thresh, y.free_thresh)
    });
    let negate = yaml.is_some_and(|y| y.negate);
    let mode = yaml.map_or(MapMode::Trinary, |y| y.mode);
    let m = pgm.maxval as f64;
    let cells = pgm
        .values
        .iter()
        .map(|&v| {
            let p = match mode {
                MapMode::Raw if v > 100 => return Cell::Unknown,
                MapMode::Raw => v as f64 / 100.0,
                _ if negate => v as f64 / m,
                _ => (m - v as f64) / m,
            };
            if p > occ_t {
                Cell::Occupied
            } else if p < free_t {
                Cell::Free
            } else {
                Cell::Unknown
            }
        })
        .collect();
    let mut map = OccupancyMap::new(pgm.width, pgm.height, cells)?;
    if let Some(y) = yaml {
        map.resolution = Some(y.resolution);
        map.frame = Some(MapFrame {
            origin: y.origin,
            resolution: y.resolution,
            height_px: pgm.height as f64,
        });
        map.units = Some(("m".into(), 1.0 / y.resolution));
    }
    Ok(map)
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;

    const YAML: &str = "image: room.pgm\nresolution: 0.05\norigin: [-10.0, -10.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

    fn what(e: Error) -> String {
        match e {
            Error::BadMap { what, .. } => what,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn pgm_p5_p2_8_and_16_bit() {
        let p5 = parse_pgm(b"P5\n# made by hand\n2 2\n255\n\x00\x10\xcd\xfe").unwrap();
        assert_eq!((p5.width, p5.height, p5.maxval), (2, 2, 255));
        assert_eq!(p5.values, vec![0, 16, 205, 254]);
        let p2 = parse_pgm(b"P2 2 2 255\n0 16 # comment\n205 254\n").unwrap();
        assert_eq!(p2, p5);
        let p16 = parse_pgm(b"P5 2 1 65535\n\x00\x00\xff\xfe").unwrap();
        assert_eq!(p16.values, vec![0, 65534]);
        let map = ros_map(&p16, None).unwrap();
        assert_eq!(map.cells, vec![Cell::Occupied, Cell::Free]);
        let p2_16 = parse_pgm(b"P2 1 1 1000 500").unwrap();
        assert_eq!(ros_map(&p2_16, None).unwrap().cells, vec![Cell::Unknown]);
    }

    #[test]
    fn broken_pgms_say_what_is_wrong() {
        for (bytes, needle) in [
            (&b""[..], "empty"),
            (b"P6 1 1 255\n\x00\x00\x00", "P5 or P2"),
            (b"P5 2", "height"),
            (b"P5 2 x 255\n", "height must be a whole number"),
            (b"P5 2 2 0\n", "maxval"),
            (b"P5 2 2 255\n\x00", "truncated"),
            (b"P2 2 1 255\n1", "ends after 1 of 2"),
            (b"P2 2 1 100\n1 200", "above maxval"),
        ] {
            let e = parse_pgm(bytes).unwrap_err();
            assert!(e.to_string().contains(needle), "{e} should say {needle}");
            assert_eq!(what(e), "pgm");
        }
        assert_eq!(parse_pgm(b"P5 0 2 255\n"), Err(Error::EmptyImage));
    }

    #[test]
    fn netpbm_comments_anywhere_and_exact_magic() {
        // A comment right after maxval ends with the newline that ends the header.
        let all_free = parse_pgm(b"P5 2 2 255#made by hand\n\xfe\xfe\xfe\xfe").unwrap();
        assert_eq!(all_free.values, vec![254; 4]);
        let crlf = parse_pgm(b"P5#a\r2#b\n2 # c\n255#d\r\xfe\xfe\xfe\x00").unwrap();
        assert_eq!(crlf.values, vec![254, 254, 254, 0]);
        // White space after maxval is the one delimiter: the raster begins at the `#`.
        assert_eq!(
            parse_pgm(b"P5 1 1 255 #").unwrap().values,
            vec![b'#' as u16]
        );
        assert_eq!(parse_pgm(b"P2#x\n1 1 9 3").unwrap().values, vec![3]);
        for bad_magic in [
            &b"P52 2 255\n\x00\x00"[..],
            b"P5x 1 1 255\n\x00",
            b"P22 1 9 3",
        ] {
            let e = parse_pgm(bad_magic).unwrap_err();
            assert!(e.to_string().contains("not a greyscale PGM"), "{e}");
        }
        // Header numbers past any image are refused naming the field, not multiplied.
        for (bytes, needle) in [
            (&b"P5 99999999999999999999999 2 255\n"[..], "width"),
            (b"P5 2 4294967296 255\n", "height"),
            (b"P5 2 2 65536\n", "maxval"),
            (b"P5 2 +2 255\n", "height must be a whole number"),
        ] {
            let e = parse_pgm(bytes).unwrap_err();
            assert!(e.to_string().contains(needle), "{e} should say {needle}");
        }
        assert!(matches!(
            parse_pgm(b"P5 4097 4097 255\n"),
            Err(Error::ImageTooLarge {
                width: 4097,
                height: 4097
            })
        ));
    }

    #[test]
    fn yaml_as_map_server_reads_it() {
        let bom = format!("\u{feff}{YAML}");
        assert_eq!(parse_yaml(&bom).unwrap(), parse_yaml(YAML).unwrap());
        let block = YAML.replace(
            "origin: [-10.0, -10.0, 0.0]\n",
            "origin:\n- -10.0\n  - -10.0 # y\n-   0.0\n",
        );
        assert_eq!(parse_yaml(&block).unwrap(), parse_yaml(YAML).unwrap());
        let hash = YAML.replace("image: room.pgm", "image: map#1.pgm  # the map");
        assert_eq!(parse_yaml(&hash).unwrap().image, "map#1.pgm");
        let quoted = YAML.replace("image: room.pgm", "image: 'a # b.pgm' #c");
        assert_eq!(parse_yaml(&quoted).unwrap().image, "a # b.pgm");
        let short = YAML.replace("[-10.0, -10.0, 0.0]", "\n- 1\n- 2");
        assert_eq!(what(parse_yaml(&short).unwrap_err()), "yaml: origin");
        let empty = YAML.replace("origin: [-10.0, -10.0, 0.0]", "origin:");
        assert_eq!(what(parse_yaml(&empty).unwrap_err()), "yaml: origin");
    }

    #[test]
    fn yaml_fields_and_errors() {
        let y = parse_yaml(YAML).unwrap();
        assert_eq!(y.image, "room.pgm");
        assert_eq!(y.origin, [-10.0, -10.0, 0.0]);
        assert_eq!((y.negate, y.mode), (false, MapMode::Trinary));
        let quoted =
            parse_yaml(&format!("{YAML}mode: raw\nimage: \"a b.pgm\" # the map\n")).unwrap();
        assert_eq!(
            (quoted.image.as_str(), quoted.mode),
            ("a b.pgm", MapMode::Raw)
        );
        for (text, field) in [
            (
                YAML.replace("resolution: 0.05", "resolution: -1"),
                "yaml: resolution",
            ),
            (
                YAML.replace("resolution: 0.05", "resolution: fast"),
                "yaml: resolution",
            ),
            (YAML.replace("resolution: 0.05\n", ""), "yaml: resolution"),
            (
                YAML.replace("[-10.0, -10.0, 0.0]", "[1, 2]"),
                "yaml: origin",
            ),
            (
                YAML.replace("[-10.0, -10.0, 0.0]", "1, 2, 3"),
                "yaml: origin",
            ),
            (YAML.replace("negate: 0", "negate: maybe"), "yaml: negate"),
            (YAML.replace("0.196", "0.9"), "yaml: free_thresh"),
            (YAML.replace("0.65", "1.5"), "yaml: occupied_thresh"),
            (format!("{YAML}mode: fancy\n"), "yaml: mode"),
            (format!("{YAML}just text\n"), "yaml: line 7"),
        ] {
            assert_eq!(what(parse_yaml(&text).unwrap_err()), field, "{text}");
        }
    }

    #[test]
    fn classification_follows_map_server() {
        let pgm = parse_pgm(b"P5 4 1 255\n\x00\x64\xcd\xfe").unwrap();
        let y = parse_yaml(YAML).unwrap();
        let m = ros_map(&pgm, Some(&y)).unwrap();
        // 100 → p = 0.61: unknown; 205 → p = 0.196078 > 0.196: unknown too.
        assert_eq!(
            m.cells,
            vec![Cell::Occupied, Cell::Unknown, Cell::Unknown, Cell::Free]
        );
        assert_eq!(m.resolution, Some(0.05));
        let neg = MapYaml {
            negate: true,
            ..y.clone()
        };
        assert_eq!(
            ros_map(&pgm, Some(&neg)).unwrap().cells,
            vec![Cell::Free, Cell::Unknown, Cell::Occupied, Cell::Occupied]
        );
        let raw = MapYaml {
            mode: MapMode::Raw,
            ..y
        };
        let pgm = parse_pgm(b"P5 4 1 255\n\x00\x32\x64\xff").unwrap();
        assert_eq!(
            ros_map(&pgm, Some(&raw)).unwrap().cells,
            vec![Cell::Free, Cell::Unknown, Cell::Occupied, Cell::Unknown]
        );
    }
}
