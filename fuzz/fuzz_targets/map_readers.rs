//! Fuzz the map readers — PGM (P5/P2), map_server YAML and Moving AI `.map` — on the same
//! bytes: each must refuse with one line naming the field (`BadMap`, `EmptyImage`,
//! `ImageTooLarge`, `BadOption`) or read a map whose scene JSON reads back. The first byte
//! picks a header to put in front, so that the fuzzer reaches the pixel data and the rows
//! past the magic numbers; the rest is read as it is, too.
#![no_main]

use libfuzzer_sys::fuzz_target;
use turnpath::scene::occupancy::OccupancyMap;
use turnpath::scene::{movingai, ros, Scene};
use turnpath::Error;

fn refused(e: Error) {
    match e {
        Error::BadMap { what, message } => assert!(!what.contains('\n') && !message.contains('\n')),
        Error::EmptyImage | Error::ImageTooLarge { .. } | Error::BadOption { .. } => {}
        e => panic!("not a map error: {e:?}"),
    }
}

/// A small map's scene must be a scene (the importers' output is read back strictly).
fn scene_of(map: OccupancyMap) {
    if map.width * map.height <= 4096 {
        let json = map.scene_json(false, 1.0);
        Scene::from_json(&json).expect("a map's scene reads back");
    }
}

fn read_all(bytes: &[u8]) {
    match ros::parse_pgm(bytes) {
        Ok(pgm) => match ros::ros_map(&pgm, None) {
            Ok(map) => scene_of(map),
            Err(e) => refused(e),
        },
        Err(e) => refused(e),
    }
    let text = String::from_utf8_lossy(bytes);
    match ros::parse_yaml(&text) {
        Ok(y) => assert!(y.resolution > 0.0 && y.free_thresh <= y.occupied_thresh),
        Err(e) => refused(e),
    }
    for cell_px in [1, 2] {
        match movingai::parse_movingai(&text, cell_px) {
            Ok(map) => scene_of(map),
            Err(e) => refused(e),
        }
    }
}

fuzz_target!(|data: &[u8]| {
    read_all(data);
    let Some((&pick, rest)) = data.split_first() else { return };
    let head: &[u8] = match pick % 4 {
        0 => b"P5 8 8 255\n",
        1 => b"P2 4 4 15\n",
        2 => b"type octile\nheight 4\nwidth 4\nmap\n",
        _ => b"image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
    };
    read_all(&[head, rest].concat());
});
