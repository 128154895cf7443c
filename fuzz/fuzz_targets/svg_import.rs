//! Fuzz the SVG reader: any text is refused with one line naming the element (`BadSvg`, or
//! `BadScene` from the scene's own checks) or read into a scene that validates and reads
//! back equal from its JSON. Inputs are also wrapped in an `<svg>` root with a viewBox, so
//! that the fuzzer reaches the shapes, the paint rule and the strokes from the start.
#![no_main]

use libfuzzer_sys::fuzz_target;
use turnpath::scene::svg::import_svg;
use turnpath::scene::Scene;
use turnpath::Error;

fn check(text: &str) {
    match import_svg(text) {
        Err(Error::BadSvg { message, element }) => {
            assert!(!message.contains('\n') && !element.contains('\n'), "{message:?}")
        }
        Err(Error::BadScene { message, .. }) => assert!(!message.contains('\n')),
        Err(e) => panic!("not an SVG error: {e:?}"),
        Ok(scene) => {
            scene.validate().expect("an imported scene is valid");
            let again = Scene::from_json(&scene.to_json()).expect("its own JSON reads back");
            assert_eq!(again, scene);
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    check(text);
    check(&format!("<svg viewBox=\"0 0 64 64\">{text}</svg>"));
});
