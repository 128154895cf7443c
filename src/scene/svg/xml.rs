//! The small XML reader the SVG importer needs: open tags with their attributes (entities
//! decoded), closing tags, comments, CDATA and processing instructions skipped; errors
//! name the line.

use super::*;

/// One element's open tag.
pub(super) struct Tag<'a> {
    pub(super) name: &'a str,
    pub(super) attrs: Vec<(&'a str, String)>,
    pub(super) self_closing: bool,
    pub(super) line: usize,
}

impl Tag<'_> {
    pub(super) fn get(&self, k: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(n, _)| *n == k)
            .map(|(_, v)| v.as_str())
    }

    /// A presentation property from the attribute or the `style` declaration.
    pub(super) fn property(&self, k: &str) -> Option<String> {
        let from_style = self.get("style").and_then(|s| {
            s.split(';').find_map(|d| {
                let (n, v) = d.split_once(':')?;
                (n.trim() == k).then(|| v.trim().to_string())
            })
        });
        from_style.or_else(|| self.get(k).map(|v| v.trim().to_string()))
    }

    /// `path#wall (line 12)`: how messages name the element.
    pub(super) fn label(&self) -> String {
        match self.get("id") {
            Some(id) => {
                // An id may hold anything, line breaks too: the label stays one line.
                let id: String = id
                    .chars()
                    .take(40)
                    .map(|c| if c.is_control() { ' ' } else { c })
                    .collect();
                format!("{}#{id} (line {})", self.name, self.line)
            }
            None => format!("{} (line {})", self.name, self.line),
        }
    }
}

pub(super) fn decode_entities(s: &str) -> String {
    if !s.contains('&') {
        return s.to_string();
    }
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    while let Some(k) = rest.find('&') {
        out.push_str(&rest[..k]);
        rest = &rest[k..];
        // An entity is short: look for its `;` in the next few bytes only, so a value
        // full of bare `&`s stays linear.
        let end = rest.bytes().take(11).position(|c| c == b';');
        let ent = end.map(|e| &rest[1..e]);
        let ch = match ent {
            Some("amp") => Some('&'),
            Some("lt") => Some('<'),
            Some("gt") => Some('>'),
            Some("quot") => Some('"'),
            Some("apos") => Some('\''),
            Some(e) if e.starts_with("#x") => u32::from_str_radix(&e[2..], 16)
                .ok()
                .and_then(char::from_u32),
            Some(e) if e.starts_with('#') => e[1..].parse().ok().and_then(char::from_u32),
            _ => None,
        };
        match (ch, end) {
            (Some(c), Some(e)) => {
                out.push(c);
                rest = &rest[e + 1..];
            }
            _ => {
                out.push('&');
                rest = &rest[1..];
            }
        }
    }
    out.push_str(rest);
    out
}

/// The tags of an XML document in order (`None` for a close tag), skipping comments,
/// processing instructions, CDATA, the doctype and text.
pub(super) fn tags(text: &str) -> Result<Vec<Option<Tag<'_>>>, Error> {
    Ok(tags_counted(text)?.0)
}

/// Where the reader is and how much it has looked at. Line numbers are asked for at
/// increasing offsets and counted on from the last one, so every byte is counted once
/// (counting from byte 0 for each tag made a 1 MB drawing take a minute).
struct Cursor<'a> {
    text: &'a str,
    /// The line of byte `line_pos` (1-based).
    line: usize,
    line_pos: usize,
    /// Bytes examined so far, by the line count and by the scans: the reader's work.
    work: usize,
}

impl Cursor<'_> {
    /// The line of byte `i`, which must not lie before the last one asked for.
    fn line_at(&mut self, i: usize) -> usize {
        let i = i.clamp(self.line_pos, self.text.len());
        let b = &self.text.as_bytes()[self.line_pos..i];
        self.line += b.iter().filter(|&&c| c == b'\n').count();
        self.work += b.len();
        self.line_pos = i;
        self.line
    }

    /// The index just after the first `end` at or after `i`.
    fn skip_to(&mut self, i: usize, end: &str, what: &str) -> Result<usize, Error> {
        match self.text[i..].find(end) {
            Some(k) => {
                self.work += k + end.len();
                Ok(i + k + end.len())
            }
            None => Err(bad(
                "",
                format!("{what} at line {} is not closed", self.line_at(i)),
            )),
        }
    }
}

/// [`tags`] and the reader's work (bytes examined), which tests hold to a few per byte.
fn tags_counted(text: &str) -> Result<(Vec<Option<Tag<'_>>>, usize), Error> {
    let mut out = Vec::new();
    let b = text.as_bytes();
    let mut c = Cursor {
        text,
        line: 1,
        line_pos: 0,
        work: 0,
    };
    let mut i = 0;
    while let Some(k) = text[i..].find('<') {
        c.work += k;
        i += k;
        let rest = &text[i..];
        if rest.starts_with("<!--") {
            i = c.skip_to(i, "-->", "a comment")?;
        } else if rest.starts_with("<![CDATA[") {
            i = c.skip_to(i, "]]>", "a CDATA section")?;
        } else if rest.starts_with("<?") {
            i = c.skip_to(i, "?>", "a processing instruction")?;
        } else if rest.starts_with("<!") {
            // A doctype, with an internal subset in brackets perhaps.
            let mut depth = 0i32;
            let mut j = i + 2;
            while j < b.len() && !(b[j] == b'>' && depth == 0) {
                depth += (b[j] == b'[') as i32 - (b[j] == b']') as i32;
                j += 1;
            }
            if j == b.len() {
                let line = c.line_at(i);
                return Err(bad(
                    "",
                    format!("a declaration (<!…) at line {line} is not closed"),
                ));
            }
            c.work += j + 1 - i;
            i = j + 1;
        } else if rest.starts_with("</") {
            i = c.skip_to(i, ">", "a closing tag")?;
            out.push(None);
        } else {
            let (tag, next) = open_tag(text, i, c.line_at(i))?;
            c.work += next - i;
            i = next;
            out.push(Some(tag));
        }
    }
    Ok((out, c.work + text.len() - i))
}

/// Parse `<name a="v" …>` at byte `i`; returns the tag and the index after it.
pub(super) fn open_tag(text: &str, i: usize, line: usize) -> Result<(Tag<'_>, usize), Error> {
    let b = text.as_bytes();
    let unclosed = || bad("", format!("the tag at line {line} is not closed"));
    let name_end = |mut j: usize| {
        while j < b.len() && !b[j].is_ascii_whitespace() && !matches!(b[j], b'/' | b'>' | b'=') {
            j += 1;
        }
        j
    };
    let mut j = name_end(i + 1);
    let name = &text[i + 1..j];
    if name.is_empty() {
        return Err(bad("", format!("a '<' without a tag name at line {line}")));
    }
    let mut attrs = Vec::new();
    loop {
        while j < b.len() && b[j].is_ascii_whitespace() {
            j += 1;
        }
        match b.get(j) {
            None => return Err(unclosed()),
            Some(b'>') => {
                return Ok((
                    Tag {
                        name,
                        attrs,
                        self_closing: false,
                        line,
                    },
                    j + 1,
                ))
            }
            Some(b'/') if b.get(j + 1) == Some(&b'>') => {
                return Ok((
                    Tag {
                        name,
                        attrs,
                        self_closing: true,
                        line,
                    },
                    j + 2,
                ))
            }
            _ => {}
        }
        let k = name_end(j);
        if k == j {
            return Err(bad(
                "",
                format!("{name} at line {line}: a malformed attribute"),
            ));
        }
        let attr = &text[j..k];
        j = k;
        while j < b.len() && b[j].is_ascii_whitespace() {
            j += 1;
        }
        if b.get(j) != Some(&b'=') {
            return Err(bad(
                "",
                format!("{name} at line {line}: attribute {attr} has no value"),
            ));
        }
        j += 1;
        while j < b.len() && b[j].is_ascii_whitespace() {
            j += 1;
        }
        let q = *b.get(j).ok_or_else(unclosed)?;
        if q != b'"' && q != b'\'' {
            return Err(bad(
                "",
                format!("{name} at line {line}: attribute {attr} is not quoted"),
            ));
        }
        let end = text[j + 1..].find(q as char).ok_or_else(unclosed)? + j + 1;
        attrs.push((attr, decode_entities(&text[j + 1..end])));
        j = end + 1;
    }
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    use super::*;

    #[test]
    fn the_work_is_linear_in_the_bytes() {
        // 1 MB of empty groups, one per line, and the same with comments and a doctype.
        for unit in ["<g></g>\n", "<g id=\"a&amp;b\"/><!-- c -->\n"] {
            let mut text = String::from("<!DOCTYPE svg [<!ENTITY x \"y\">]>\n<svg>\n");
            while text.len() < 1_000_000 {
                text.push_str(unit);
            }
            text.push_str("</svg>\n");
            let (tags, work) = tags_counted(&text).unwrap();
            assert!(tags.len() > 30_000, "{}", tags.len());
            assert!(work <= 2 * text.len(), "{work} for {} bytes", text.len());
            // The last tag's line is the number of newlines before it, plus 1.
            let last = tags.iter().rev().find_map(|t| t.as_ref()).unwrap();
            let before = text.rfind("<g").unwrap();
            assert_eq!(last.line, 1 + text[..before].matches('\n').count());
        }
        let amps = format!("<svg a=\"{}\"/>", "&".repeat(100_000));
        let (tags, _) = tags_counted(&amps).unwrap();
        assert_eq!(tags[0].as_ref().unwrap().get("a").unwrap().len(), 100_000);
    }

    #[test]
    fn unclosed_declarations_are_refused_naming_the_line() {
        for (text, needle) in [
            (
                "<svg viewBox=\"0 0 10 10\"><rect/><!",
                "declaration (<!…) at line 1",
            ),
            ("<svg>\n<rect/><!DOCTYPE x [", "declaration (<!…) at line 2"),
            ("<svg>\n\n<!-- no end", "comment at line 3"),
            ("<svg><![CDATA[", "CDATA section at line 1"),
            ("<svg></svg", "closing tag at line 1"),
            ("<svg><?xml", "processing instruction at line 1"),
            ("<svg", "tag at line 1 is not closed"),
            ("<", "without a tag name"),
        ] {
            let e = tags(text).err().unwrap_or_else(|| panic!("{text:?} read"));
            assert!(e.to_string().contains(needle), "{text:?}: {e}");
            assert!(!e.to_string().contains('\n'));
        }
    }
}
