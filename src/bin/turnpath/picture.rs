//! Reading a picture the way the app does, so both see the same pixels: the EXIF
//! orientation applied (`imageOrientation: 'from-image'`), colour profiles ignored
//! (`colorSpaceConversion: 'none'`; this decoder never converts), transparency
//! composited on white (the app paints onto white before it reads the pixels), and an
//! incomplete file refused (the browser refuses it too).

use image::{DynamicImage, ImageDecoder, ImageFormat, ImageReader};

fn decode_error(why: impl std::fmt::Display) -> String {
    turnpath::Error::ImageDecode(why.to_string()).to_string()
}

/// RGBA bytes and size of an encoded picture. The size is checked before decoding, so an
/// oversized file is refused without allocating its pixels.
pub fn decode_rgba(bytes: &[u8]) -> Result<(Vec<u8>, u32, u32), String> {
    let reader = ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(decode_error)?;
    let Some(format) = reader.format() else {
        return Err(decode_error(
            "not a PNG, JPEG, BMP, GIF or WebP file (the first bytes match none of them)",
        ));
    };
    complete(bytes, format)?;
    let mut decoder = reader.into_decoder().map_err(decode_error)?;
    let (w, h) = decoder.dimensions();
    turnpath::detect::check_image(w as usize * h as usize * 4, w, h).map_err(|e| e.to_string())?;
    let orientation = decoder.orientation().map_err(decode_error)?;
    let mut img = DynamicImage::from_decoder(decoder).map_err(decode_error)?;
    img.apply_orientation(orientation);
    let (w, h) = (img.width(), img.height());
    let mut rgba = img.into_rgba8().into_raw();
    on_white(&mut rgba);
    Ok((rgba, w, h))
}

/// Composite every pixel over opaque white: c' = (c·a + 255·(255 − a)) / 255, rounded,
/// which is what a canvas filled white and drawn on holds.
pub fn on_white(rgba: &mut [u8]) {
    for px in rgba.chunks_exact_mut(4) {
        let a = px[3] as u32;
        if a == 255 {
            continue;
        }
        for c in &mut px[..3] {
            *c = ((*c as u32 * a + 255 * (255 - a) + 127) / 255) as u8;
        }
        px[3] = 255;
    }
}

/// Refuse a file that ends before its image does. Decoders differ: PNG and GIF readers
/// report a cut stream, but a JPEG decoder fills the missing rows with grey, which would
/// become an obstacle. A complete JPEG ends with EOI (FF D9) after its last scan.
fn complete(bytes: &[u8], format: ImageFormat) -> Result<(), String> {
    if format != ImageFormat::Jpeg {
        return Ok(());
    }
    // FF D9 cannot occur inside entropy-coded data (FF is stuffed as FF 00 there), so the
    // last scan's data must be followed by one; trailing padding after it is allowed.
    let last_scan = bytes.windows(2).rposition(|w| w == [0xFF, 0xDA]);
    let eoi = bytes.windows(2).rposition(|w| w == [0xFF, 0xD9]);
    match (last_scan, eoi) {
        (Some(s), Some(e)) if e > s => Ok(()),
        _ => Err(decode_error(
            "the JPEG file is incomplete (it ends before the end-of-image marker; was it cut off?)",
        )),
    }
}
