//! The link's map extension (after the presentation extension, so links without it stay
//! as they were): a ROS map's frame (origin x, y, yaw, resolution, height in px) and the
//! box of a map's known pixels, so a shared map reopens in metres, with its waypoints, and
//! Fit frames what the map knows. Written as a 1 bit, the tag 011, a has-frame bit and the
//! frame's five numbers, a has-known bit and the box's four, each an exact decimal. When
//! the presentation extension is absent a 0 bit stands for it first. Older links end in
//! zero padding, which reads as neither.

use super::bits::{BitReader, BitWriter};
use super::damaged;
use crate::scene::occupancy::MapFrame;
use crate::scene::Scene;
use crate::Error;

/// The 3 bits after the extension's 1 bit.
const MAP_TAG: u8 = 0b011;

/// Whether the scene needs the extension.
pub(super) fn has_map_extension(scene: &Scene) -> bool {
    scene.frame.is_some() || scene.known.is_some()
}

/// Write the extension (the caller has written the presentation extension, or its 0 bit).
pub(super) fn write_map_extension(w: &mut BitWriter, scene: &Scene) {
    w.bit(true);
    w.bits(MAP_TAG as u128, 3);
    w.bit(scene.frame.is_some());
    if let Some(f) = &scene.frame {
        for x in [
            f.origin[0],
            f.origin[1],
            f.origin[2],
            f.resolution,
            f.height_px,
        ] {
            w.decimal(x);
        }
    }
    w.bit(scene.known.is_some());
    for x in scene.known.iter().flatten() {
        w.decimal(*x);
    }
}

/// Read the extension if the link has it: the frame (checked as the scene JSON's `frame`
/// is) and the known box (checked with the scene).
pub(super) fn read_map_extension(
    r: &mut BitReader,
) -> Result<(Option<MapFrame>, Option<[f64; 4]>), Error> {
    if r.pos >= r.bytes.len() * 8 || !r.bit()? {
        return Ok((None, None));
    }
    if r.bits(3).ok() != Some(MAP_TAG as u128) {
        return Err(Error::BadLink(
            "the link has extra data after the map".into(),
        ));
    }
    let mut frame = None;
    if r.flag()? {
        let mut v = [0.0; 5];
        for x in &mut v {
            *x = r.decimal()?;
        }
        let json = serde_json::json!({
            "origin": [v[0], v[1], v[2]], "resolution": v[3], "height_px": v[4]
        });
        frame = Some(MapFrame::from_json(&json).map_err(|_| damaged())?);
    }
    let mut known = None;
    if r.flag()? {
        let mut b = [0.0; 4];
        for x in &mut b {
            *x = r.decimal()?;
        }
        known = Some(b);
    }
    Ok((frame, known))
}
