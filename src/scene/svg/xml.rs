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
            Some(id) => format!("{}#{id} (line {})", self.name, self.line),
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
        let end = rest.find(';').filter(|&e| e <= 10);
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
    let mut out = Vec::new();
    let b = text.as_bytes();
    let mut i = 0;
    let line_at = |i: usize| 1 + b[..i].iter().filter(|&&c| c == b'\n').count();
    let skip_to = |i: usize, end: &str, what: &str| -> Result<usize, Error> {
        text[i..]
            .find(end)
            .map(|k| i + k + end.len())
            .ok_or_else(|| bad("", format!("{what} at line {} is not closed", line_at(i))))
    };
    while let Some(k) = text[i..].find('<') {
        i += k;
        let rest = &text[i..];
        if rest.starts_with("<!--") {
            i = skip_to(i, "-->", "a comment")?;
        } else if rest.starts_with("<![CDATA[") {
            i = skip_to(i, "]]>", "a CDATA section")?;
        } else if rest.starts_with("<?") {
            i = skip_to(i, "?>", "a processing instruction")?;
        } else if rest.starts_with("<!") {
            // A doctype, with an internal subset in brackets perhaps.
            let mut depth = 0i32;
            let mut j = i + 2;
            while j < b.len() && !(b[j] == b'>' && depth == 0) {
                depth += (b[j] == b'[') as i32 - (b[j] == b']') as i32;
                j += 1;
            }
            i = j + 1;
        } else if rest.starts_with("</") {
            i = skip_to(i, ">", "a closing tag")?;
            out.push(None);
        } else {
            let (tag, next) = open_tag(text, i, line_at(i))?;
            i = next;
            out.push(Some(tag));
        }
    }
    Ok(out)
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
