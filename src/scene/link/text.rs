//! Share links: the text layer (version prefix, percent-decoding, base64url).

use super::*;

/// The link's format version (1 ..= [`LINK_VERSION`]) and its payload.
pub(super) fn strip_version(text: &str) -> Result<(u32, &str), Error> {
    let not_ours = || {
        Error::BadLink(format!(
            "it is not a turnpath map link (those start with #{LINK_PREFIX})"
        ))
    };
    let rest = text.strip_prefix('v').ok_or_else(not_ours)?;
    let (digits, payload) = rest.split_once('.').ok_or_else(not_ours)?;
    if digits.is_empty() || digits.len() > 9 || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return Err(not_ours());
    }
    let version: u32 = digits.parse().map_err(|_| not_ours())?;
    if (1..=LINK_VERSION).contains(&version) {
        Ok((version, payload))
    } else if version > LINK_VERSION {
        Err(Error::BadLink(format!(
            "it was made by a newer turnpath (link format v{version}); this page reads formats \
             v1 to v{LINK_VERSION} — reload the page to get the latest version"
        )))
    } else {
        Err(Error::BadLink(format!(
            "link format v{version} is unknown; this page reads formats v1 to v{LINK_VERSION}"
        )))
    }
}

pub(super) fn percent_decode(text: &str) -> Result<String, Error> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = |j: usize| bytes.get(j).and_then(|&c| (c as char).to_digit(16));
            match (hex(i + 1), hex(i + 2)) {
                (Some(hi), Some(lo)) => {
                    out.push((hi * 16 + lo) as u8);
                    i += 3;
                }
                _ => {
                    return Err(Error::BadLink(format!(
                        "its percent-encoding is invalid at character {} (a % must be followed by two hex digits)",
                        i + 1
                    )))
                }
            }
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out)
        .map_err(|_| Error::BadLink("its percent-encoded text is not valid UTF-8 (unicode)".into()))
}

pub(super) const BASE64URL: &[u8; 64] =
    b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

pub(super) fn base64url_encode(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        let chars = chunk.len() + 1;
        for i in 0..chars {
            out.push(BASE64URL[(n >> (18 - 6 * i) & 63) as usize] as char);
        }
    }
    out
}

pub(super) fn base64url_decode(text: &str) -> Result<Vec<u8>, Error> {
    // Tolerate padding that some tools add.
    let text = text.trim_end_matches('=');
    let mut out = Vec::with_capacity(text.len() / 4 * 3 + 2);
    let mut acc = 0u32;
    let mut n = 0u32;
    for (i, c) in text.chars().enumerate() {
        let v = match c {
            'A'..='Z' => c as u32 - 'A' as u32,
            'a'..='z' => c as u32 - 'a' as u32 + 26,
            '0'..='9' => c as u32 - '0' as u32 + 52,
            '-' => 62,
            '_' => 63,
            _ => {
                let shown: String = if c.is_control() || c.is_whitespace() {
                    c.escape_default().collect()
                } else {
                    c.into()
                };
                return Err(Error::BadLink(format!(
                    "character {} ('{shown}') cannot appear in a turnpath link",
                    i + 1 + LINK_PREFIX.len()
                )));
            }
        };
        acc = (acc << 6) | v;
        n += 6;
        if n >= 8 {
            n -= 8;
            out.push((acc >> n) as u8);
            acc &= (1 << n) - 1;
        }
    }
    if n >= 6 {
        // One stray character: a base64 text never has length 1 mod 4.
        return Err(damaged());
    }
    Ok(out)
}
