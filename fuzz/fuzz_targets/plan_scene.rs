//! Fuzz the planner: any scene that validates must plan without panicking, in every mode
//! (convex or concave bands, exact or paper test, Dijkstra or modified), and a plan that
//! reuses the previous one's visibility work (a drag) must equal a fresh plan.
//!
//! Bytes → scene: byte 0 picks the modes and the margin; then each obstacle is a count
//! byte and that many (x, y) byte pairs on a 0.5 px grid (so vertices repeat, edges run
//! collinear and obstacles touch often); the last two pairs are the start and the goal.
#![no_main]

use libfuzzer_sys::fuzz_target;
use turnpath::geom::{pt, Ring};
use turnpath::plan::{plan, plan_with, GraphMode, PlanOptions, Planner};
use turnpath::scene::{Scene, SearchMethod, VisibilityMethod};

fn scene_of(data: &[u8]) -> Option<Scene> {
    let (&flags, mut rest) = data.split_first()?;
    let at = |b: &[u8]| pt(b[0] as f64 * 0.5, b[1] as f64 * 0.5);
    let mut obstacles: Vec<Ring> = Vec::new();
    while rest.len() > 4 && obstacles.len() < 12 {
        let n = 3 + (rest[0] % 6) as usize;
        if rest.len() < 1 + 2 * n + 4 {
            break;
        }
        obstacles.push(rest[1..1 + 2 * n].chunks(2).map(at).collect());
        rest = &rest[1 + 2 * n..];
    }
    if rest.len() < 4 {
        return None;
    }
    let mut s = Scene::new(at(&rest[0..2]), at(&rest[2..4]), obstacles);
    s.convexify = flags & 1 == 0;
    s.visibility = if flags & 2 == 0 { VisibilityMethod::Exact } else { VisibilityMethod::Paper };
    s.search = if flags & 4 == 0 { SearchMethod::Dijkstra } else { SearchMethod::Modified };
    s.margin = Some(((flags >> 3) % 8) as f64 * 0.75);
    s.validate().ok()?;
    Some(s)
}

fuzz_target!(|data: &[u8]| {
    let Some(scene) = scene_of(data) else { return };
    let full = PlanOptions {
        graph: GraphMode::Full,
        ..Default::default()
    };
    let fresh = plan_with(&scene, &full);
    assert_eq!(fresh.reachable, fresh.length.is_finite());
    // The query graph (A* on demand) finds the full graph's length.
    let query = plan(&scene);
    assert_eq!(query.reachable, fresh.reachable);
    if fresh.reachable {
        assert!((query.length - fresh.length).abs() <= 1e-9 * fresh.length.max(1.0));
    }
    // A drag: the same scene with its first obstacle (or the goal) moved half a pixel.
    let mut planner = Planner::default();
    let _ = planner.plan(&scene, &full);
    let mut moved = scene.clone();
    match moved.obstacles.first_mut() {
        Some(o) => o.exterior.iter_mut().for_each(|p| p.x += 0.5),
        None => moved.goal.x += 0.5,
    }
    if moved.validate().is_err() {
        return;
    }
    let cached = planner.plan(&moved, &full);
    let again = plan_with(&moved, &full);
    assert_eq!(cached.length.to_bits(), again.length.to_bits());
    assert_eq!(cached.visible, again.visible);
    // The same drag on the query graph (kept, and edited in place when it can be) plans
    // the full graph's length.
    let mut kept = Planner::default();
    let _ = kept.plan(&scene, &PlanOptions::default());
    let edited = kept.plan(&moved, &PlanOptions::default());
    assert_eq!(edited.reachable, again.reachable);
    if again.reachable {
        assert!((edited.length - again.length).abs() <= 1e-9 * again.length.max(1.0));
    }
});
