//! Fuzz the scene reader: any text must either be refused with a `BadScene` error (one
//! line, naming the field) or read into a scene that writes back to JSON that reads back
//! equal; a small accepted scene must also plan without panicking.
#![no_main]

use libfuzzer_sys::fuzz_target;
use turnpath::scene::Scene;
use turnpath::Error;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match Scene::from_json(text) {
        Err(Error::BadScene { message, .. }) => assert!(!message.contains('\n')),
        Err(e) => panic!("not a scene error: {e:?}"),
        Ok(scene) => {
            let again = Scene::from_json(&scene.to_json()).expect("its own JSON reads back");
            assert_eq!(again, scene);
            if scene.obstacles.iter().map(|o| o.vertex_count()).sum::<usize>() <= 64 {
                let p = turnpath::plan::plan(&scene);
                assert_eq!(p.reachable, p.length.is_finite());
            }
        }
    }
});
