//! What an input file is: by its extension for the map formats that have one
//! (`.yaml`/`.yml`, `.pgm`, `.map`), else by its first bytes, so that maps read from
//! standard input (`-`) or from a file without an extension open as they would by name.

/// The kinds of file `scene` and `plan` read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A map_server YAML naming its image.
    Yaml,
    /// A PGM (`P5` or `P2`).
    Pgm,
    /// A Moving AI grid (`type octile`).
    MovingAi,
    /// An SVG drawing (`<svg`, `<?xml`, or a comment or doctype first).
    Svg,
    /// A scene JSON (`{`).
    Json,
    /// A picture by its signature (PNG, JPEG, GIF, BMP, WebP).
    Picture,
    /// None of these: `scene` hands it to the picture decoder, `plan` to the JSON reader,
    /// whose messages say what is wrong.
    Unknown,
}

impl Kind {
    /// How a message names the kind.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Yaml => "a ROS map (YAML)",
            Kind::Pgm => "a ROS map (PGM)",
            Kind::MovingAi => "a Moving AI map",
            Kind::Svg => "an SVG drawing",
            Kind::Json => "a scene",
            Kind::Picture | Kind::Unknown => "a picture",
        }
    }
}

/// The kind of `path`'s `bytes`.
pub fn kind_of(path: &str, bytes: &[u8]) -> Kind {
    let lower = path.to_ascii_lowercase();
    if lower.ends_with(".yaml") || lower.ends_with(".yml") {
        return Kind::Yaml;
    }
    if lower.ends_with(".pgm") {
        return Kind::Pgm;
    }
    if lower.ends_with(".map") {
        return Kind::MovingAi;
    }
    sniff(bytes)
}

/// The kind by content alone: the formats' magic numbers, and for the text formats their
/// first character or line (after a byte-order mark and white space).
pub fn sniff(bytes: &[u8]) -> Kind {
    let delimited = |c: Option<&u8>| c.is_none_or(|&c| c.is_ascii_whitespace() || c == b'#');
    if (bytes.starts_with(b"P5") || bytes.starts_with(b"P2")) && delimited(bytes.get(2)) {
        return Kind::Pgm;
    }
    let webp = bytes.len() >= 12 && bytes.starts_with(b"RIFF") && &bytes[8..12] == b"WEBP";
    if webp || PICTURE_MAGIC.iter().any(|m| bytes.starts_with(m)) {
        return Kind::Picture;
    }
    let text = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let start = text.iter().position(|c| !c.is_ascii_whitespace());
    let text = &text[start.unwrap_or(text.len())..];
    match text.first() {
        Some(b'<') => return Kind::Svg,
        Some(b'{') => return Kind::Json,
        _ => {}
    }
    // A text format's first line: the Moving AI header, or a map_server key.
    let first = text.split(|&c| c == b'\n').next().unwrap_or(&[]);
    let first = String::from_utf8_lossy(&first[..first.len().min(200)]).into_owned();
    let mut words = first.split_whitespace();
    if words.next() == Some("type") && words.next().is_some() && words.next().is_none() {
        return Kind::MovingAi;
    }
    let yaml_key = |l: &str| {
        let key = l.split(':').next().unwrap_or("").trim();
        l.contains(':') && MAP_SERVER_KEYS.contains(&key)
    };
    let head = &text[..text.len().min(4096)];
    if std::str::from_utf8(head).is_ok_and(|t| t.lines().any(yaml_key)) {
        return Kind::Yaml;
    }
    Kind::Unknown
}

/// The first bytes of PNG, JPEG, GIF and BMP files.
const PICTURE_MAGIC: [&[u8]; 4] = [b"\x89PNG\r\n\x1a\n", b"\xFF\xD8\xFF", b"GIF8", b"BM"];

/// map_server's YAML keys: a text whose first lines hold one is a map's YAML.
const MAP_SERVER_KEYS: [&str; 3] = ["image", "resolution", "origin"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magic_numbers_and_first_lines() {
        for (bytes, kind) in [
            (&b"P5 2 2 255\n\xfe\xfe\xfe\xfe"[..], Kind::Pgm),
            (b"P2#c\n1 1 9 3", Kind::Pgm),
            (b"P52 2 255", Kind::Unknown),
            (b"type octile\nheight 1\nwidth 1\nmap\n.\n", Kind::MovingAi),
            (b"\n type grid\n", Kind::MovingAi),
            (b"\xEF\xBB\xBF <svg/>", Kind::Svg),
            (b"<?xml version=\"1.0\"?><svg/>", Kind::Svg),
            (b" {\"start\":[0,0]}", Kind::Json),
            (
                b"\xEF\xBB\xBFimage: room.pgm\nresolution: 0.05\n",
                Kind::Yaml,
            ),
            (b"# a map\nresolution: 0.05\n", Kind::Yaml),
            (b"\x89PNG\r\n\x1a\n", Kind::Picture),
            (b"\xFF\xD8\xFF\xE0", Kind::Picture),
            (b"RIFF\0\0\0\0WEBPVP8 ", Kind::Picture),
            (b"GIF89a", Kind::Picture),
            (b"", Kind::Unknown),
            (b"not json", Kind::Unknown),
        ] {
            assert_eq!(sniff(bytes), kind, "{:?}", String::from_utf8_lossy(bytes));
        }
        assert_eq!(kind_of("maps/ROOM.YML", b"{"), Kind::Yaml);
        assert_eq!(kind_of("x.map", b"<svg/>"), Kind::MovingAi);
        assert_eq!(kind_of("-", b"type octile\n"), Kind::MovingAi);
    }
}
