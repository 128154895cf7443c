//! Fuzz the share-link decoder: it must never panic, on any text. Three shapes of input
//! from the same bytes: the raw text, the bytes as a `v1.` payload (past the base64 step),
//! and the bytes deflated into a valid zlib stream (past the checksum, into the body parser).
#![no_main]

use libfuzzer_sys::fuzz_target;
use turnpath::scene::link::{decode_link, encode_link};

const BASE64URL: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

fn base64url(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len() * 4 / 3 + 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        for i in 0..=chunk.len() {
            out.push(BASE64URL[(n >> (18 - 6 * i) & 63) as usize] as char);
        }
    }
    out
}

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = decode_link(&text);
    let _ = decode_link(&format!("#v1.{}", base64url(data)));
    let packed = miniz_oxide_zlib(data);
    if let Ok((scene, view)) = decode_link(&format!("v1.{}", base64url(&packed))) {
        // Whatever decodes must encode and decode again to the same map.
        let again = decode_link(&encode_link(&scene, &view)).expect("re-encoded link decodes");
        assert_eq!(again.0, scene);
        assert_eq!(again.1, view);
    }
});

fn miniz_oxide_zlib(data: &[u8]) -> Vec<u8> {
    miniz_oxide::deflate::compress_to_vec_zlib(data, 1)
}
