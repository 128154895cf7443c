//! The smoothed path's sharp corners in words: the scene's unit and its 1-based obstacle
//! numbering (the stage hands out data only; `plan` words it).

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use turnpath::plan::plan;
use turnpath::scene::Scene;

#[test]
fn a_sharp_corner_is_named_in_the_scenes_unit_and_numbering() {
    // A square (scene obstacle 2; obstacle 1 is far off) the path bends round with no
    // band: every arc of R_min (the paper's vehicle at 0.1 m a px: about 25 px) would cut
    // into the square. The reasons read in cells (2 px a cell) and name "obstacle 2".
    let s = Scene::from_json(
        r#"{"version":3,"width":100,"height":100,"start":[10,50],"goal":[90,50],"margin":0,
        "units":"cell","px_per_unit":2,"scale_m_per_px":0.1,"smooth":true,
        "vehicle":{"wheelbase_m":1.5,"tread_m":0.75,"max_steer_deg":25,"length_m":2,
            "width_m":1,"turn_angle_deg":60},
        "obstacles":[[[90,90],[95,90],[95,95],[90,95]],[[40,40],[60,40],[60,60],[40,60]]]}"#,
    )
    .unwrap();
    let p = plan(&s);
    let sm = p.smoothed.as_ref().expect("smoothing requested");
    assert!(!sm.infeasible.is_empty(), "{sm:?}");
    assert_eq!(p.smooth_reasons.len(), sm.infeasible.len());
    let radius = format!("{:.2} cells", p.r_min_px / 2.0);
    for r in &p.smooth_reasons {
        assert!(r.contains(&format!("an arc of radius {radius}")), "{r}");
        assert!(r.ends_with("would cut into obstacle 2"), "{r}");
        assert!(!r.contains("px"), "{r}");
    }
    assert!(p.to_json().contains("would cut into obstacle 2"));
}
