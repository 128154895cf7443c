//! Ends on obstacle corners, on obstacle edges and on a map's frame (issue 25): the mesh
//! planner gives the full visibility graph's answer (the oracle), path or reason, and a
//! pocket walled in at the map's edge is named as such. Native only (proptest).

#![cfg(not(target_arch = "wasm32"))]

use crate::grid_maps::Grid;
use crate::oracle;
use proptest::prelude::*;
use turnpath::geom::{pt, Point};
use turnpath::plan::{plan_with, GraphMode, Plan, PlanOptions, Planner};
use turnpath::scene::Scene;

/// The plan of `s` on graph `graph`.
fn plan_on(s: &Scene, graph: GraphMode) -> Plan {
    plan_with(
        s,
        &PlanOptions {
            graph,
            ..Default::default()
        },
    )
}

/// The answer a plan gives, to compare: the length when there is a path, else the reason.
fn answer(p: &Plan) -> Result<f64, String> {
    if p.reachable {
        Ok(p.length)
    } else {
        Err(p.reason.clone().unwrap_or_default())
    }
}

/// Mesh and full graph give one answer for `s` (lengths to 1e-9 relative, the same
/// reason word for word); the full graph's answer.
fn same_answer(s: &Scene, what: &str) -> Result<Result<f64, String>, TestCaseError> {
    let full = answer(&plan_on(s, GraphMode::Full));
    let mesh = answer(&plan_on(s, GraphMode::Mesh));
    match (&full, &mesh) {
        (Ok(f), Ok(m)) => {
            let tol = 1e-9 * f.max(1.0);
            prop_assert!((f - m).abs() <= tol, "{}: full {} vs mesh {}", what, f, m);
        }
        _ => prop_assert_eq!(&full, &mesh, "{}", what),
    }
    Ok(full)
}

/// Points of a `w × h` cell grid map (2 px a cell) an end is drawn from: the obstacles'
/// corners (many on the frame), points of the frame (cell corners and the middles of the
/// cells' sides along it) and free cells' centres.
fn end_points(g: &Grid, s: &Scene) -> [Vec<Point>; 3] {
    let mut corners: Vec<Point> = s
        .obstacles
        .iter()
        .flat_map(|o| o.rings().flatten().copied().collect::<Vec<_>>())
        .collect();
    corners.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    corners.dedup();
    let (w, h) = (2 * g.w, 2 * g.h);
    let mut frame = Vec::new();
    for x in 0..=w {
        frame.extend([pt(x as f64, 0.0), pt(x as f64, h as f64)]);
    }
    for y in 1..h {
        frame.extend([pt(0.0, y as f64), pt(w as f64, y as f64)]);
    }
    let free = (0..g.blocked.len())
        .filter(|&i| !g.blocked[i])
        .map(|i| g.centre(i))
        .collect();
    [corners, frame, free]
}

/// Whether `p` is a cell corner where two blocked cells of `g` touch corner to corner (the
/// other two free): a pinch. The full graph's union closes every free sector there but the
/// widest (the first of equal ones, in its own order), and an end placed at the point
/// stands in that sector only ([`turnpath::stages::union`]); the mesh, of the scene's own
/// rings, lets it stand in each. Not yet one rule: such ends are left out here.
fn at_a_pinch(g: &Grid, p: Point) -> bool {
    let (x, y) = (p.x / 2.0, p.y / 2.0);
    if x.fract() != 0.0 || y.fract() != 0.0 || x < 1.0 || y < 1.0 {
        return false;
    }
    let (x, y) = (x as usize, y as usize);
    if x >= g.w || y >= g.h {
        return false;
    }
    let b = |cx: usize, cy: usize| g.blocked[cy * g.w + cx];
    let (nw, ne, sw, se) = (b(x - 1, y - 1), b(x, y - 1), b(x - 1, y), b(x, y));
    (nw && se && !ne && !sw) || (ne && sw && !nw && !se)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(oracle::cases(200)))]

    #[test]
    fn mesh_and_full_agree_on_ends_at_corners_edges_and_the_frame(
        (w, h, cells) in (2usize..12, 2usize..12).prop_flat_map(|(w, h)| (Just(w), Just(h), prop::collection::vec(0u8..100, w * h))),
        density in 10u8..60,
        ends in prop::collection::vec(((0usize..3, any::<prop::sample::Index>()), (0usize..3, any::<prop::sample::Index>())), 1..6),
    ) {
        let g = Grid::of_cells(w, cells.iter().map(|&c| c < density).collect());
        prop_assert_eq!(g.h, h);
        let mut s = g.scene();
        let comp = g.components();
        let points = end_points(&g, &s);
        let mut planner = Planner::default();
        for (step, ((ka, a), (kb, b))) in ends.iter().enumerate() {
            let (pa, pb) = (&points[*ka], &points[*kb]);
            prop_assume!(!pa.is_empty() && !pb.is_empty());
            s.start = pa[a.index(pa.len())];
            s.goal = pb[b.index(pb.len())];
            // (Not at a pinch: see `at_a_pinch`.)
            if at_a_pinch(&g, s.start) || at_a_pinch(&g, s.goal) {
                continue;
            }
            let what = format!("step {step}: {:?} → {:?}\n{}", s.start, s.goal, g.map_text());
            let full = same_answer(&s, &what)?;
            // Ends on free cells' centres in two regions of different sizes: the smaller
            // one's end is walled in (cells joined by a side; a pinch joins none).
            let cell = |p: Point| (0..g.blocked.len()).find(|&i| !g.blocked[i] && g.centre(i) == p);
            if let (Err(reason), Some(i), Some(j)) = (&full, cell(s.start), cell(s.goal)) {
                let size = |c: u32| comp.iter().filter(|&&x| x == c).count();
                let (a, b) = (size(comp[i]), size(comp[j]));
                if comp[i] != comp[j] && a != b {
                    let end = if a < b { "start" } else { "goal" };
                    prop_assert_eq!(reason, &format!("{end} is walled in by obstacles"), "{}", what);
                }
            }
            // A planner that keeps its mesh between the ends answers the same.
            let kept = answer(&planner.plan(&s, &PlanOptions { graph: GraphMode::Mesh, ..Default::default() }));
            match (&full, &kept) {
                (Ok(f), Ok(k)) => prop_assert!((f - k).abs() <= 1e-9 * f.max(1.0), "{}: full {} vs kept mesh {}", what, f, k),
                _ => prop_assert_eq!(&full, &kept, "{}", what),
            }
        }
    }
}

/// A pocket at the map's right edge (cells (6..8, 2..4), walled by obstacles and the
/// frame), and an obstacle at the left edge whose ring reaches past the frame (its
/// corners there are the leftmost, blocked by the box): the NewYork_1_1024 case.
const POCKET: &str = "type octile\nheight 6\nwidth 8\nmap\n\
    ........\n\
    .....@@@\n\
    .....@..\n\
    .....@..\n\
    .....@@@\n\
    @.......\n";

#[test]
fn an_end_in_a_pocket_at_the_maps_edge_is_the_one_walled_in() {
    let mut s = crate::grid_maps::map_scene(POCKET);
    // (16, 4): the corner of blocked cell (7, 1) on the right frame, the pocket's top
    // right; (16, 6): the frame between the pocket's two walls; (13, 5): a pocket cell.
    for pocket in [pt(16.0, 4.0), pt(16.0, 6.0), pt(13.0, 5.0)] {
        for (start, goal, end) in [
            (pt(1.0, 1.0), pocket, "goal"),
            (pocket, pt(1.0, 1.0), "start"),
        ] {
            s.start = start;
            s.goal = goal;
            for graph in [GraphMode::Full, GraphMode::Mesh, GraphMode::Query] {
                let p = plan_on(&s, graph);
                assert!(!p.reachable, "{pocket:?} {graph:?}");
                assert_eq!(
                    p.reason.as_deref(),
                    Some(&*format!("{end} is walled in by obstacles")),
                    "{pocket:?} {graph:?}"
                );
            }
        }
    }
    // An end on an obstacle's corner on the bottom frame, outside the pocket: a path, the
    // same on both graphs, round the obstacle's top right corner (2, 10).
    s.start = pt(1.0, 1.0);
    s.goal = pt(2.0, 12.0);
    let want = (pt(2.0, 10.0) - s.start).norm() + 2.0;
    for graph in [GraphMode::Full, GraphMode::Mesh] {
        let p = plan_on(&s, graph);
        assert!(p.reachable, "{graph:?}: {:?}", p.reason);
        assert!((p.length - want).abs() < 1e-9, "{graph:?}: {}", p.length);
        assert_eq!(p.path.last(), Some(&s.goal), "{graph:?}");
    }
}
