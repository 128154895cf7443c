//! Ends on obstacle corners, on obstacle edges, at pinch points and on a map's frame (issue
//! 25): the mesh planner gives the full visibility graph's answer (the oracle), path or
//! reason, an end at a pinch stands in the one sector the planner's rule gives, and a
//! pocket walled in at the map's edge is named as such. Native only (proptest).

#![cfg(not(target_arch = "wasm32"))]

use crate::grid_maps::{cell_centre, Grid};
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

/// The cell corners of `g` where two blocked cells touch corner to corner (the other two
/// free): its pinches, each with the centres of its lower and upper free cell (y down).
/// The planner's one rule stands an end placed at a pinch in its widest free sector, equal
/// ones by a fixed order ([`turnpath::geom::pinch_sector`]): of a grid's two 90° sectors,
/// the lower cell's.
fn pinches(g: &Grid) -> Vec<[Point; 3]> {
    let b = |cx: usize, cy: usize| g.blocked[cy * g.w + cx];
    let mut out = Vec::new();
    for y in 1..g.h {
        for x in 1..g.w {
            let (nw, ne, sw, se) = (b(x - 1, y - 1), b(x, y - 1), b(x - 1, y), b(x, y));
            let (lower, upper) = if nw && se && !ne && !sw {
                ((x - 1, y), (x, y - 1))
            } else if ne && sw && !nw && !se {
                ((x, y), (x - 1, y - 1))
            } else {
                continue;
            };
            let (c, p) = (cell_centre, pt(2.0 * x as f64, 2.0 * y as f64));
            out.push([p, c(lower.0, lower.1), c(upper.0, upper.1)]);
        }
    }
    out
}

/// The checks of one pair of ends on `s` (the grid `g`, its components `comp`): mesh, full
/// graph and `planner` (which keeps its mesh between the calls) give one answer, and of
/// two free cells' centres in regions of different sizes the smaller one's is walled in.
fn check_ends(
    g: &Grid,
    comp: &[u32],
    s: &Scene,
    planner: &mut Planner,
    what: &str,
) -> Result<Result<f64, String>, TestCaseError> {
    let what = format!("{what}: {:?} → {:?}\n{}", s.start, s.goal, g.map_text());
    let full = same_answer(s, &what)?;
    // Ends on free cells' centres in two regions of different sizes: the smaller one's
    // end is walled in (cells joined by a side; a pinch joins none).
    let cell = |p: Point| (0..g.blocked.len()).find(|&i| !g.blocked[i] && g.centre(i) == p);
    if let (Err(reason), Some(i), Some(j)) = (&full, cell(s.start), cell(s.goal)) {
        let size = |c: u32| comp.iter().filter(|&&x| x == c).count();
        let (a, b) = (size(comp[i]), size(comp[j]));
        if comp[i] != comp[j] && a != b {
            let end = if a < b { "start" } else { "goal" };
            prop_assert_eq!(
                reason,
                &format!("{end} is walled in by obstacles"),
                "{}",
                what
            );
        }
    }
    // A planner that keeps its mesh between the ends answers the same.
    let kept = answer(&planner.plan(
        s,
        &PlanOptions {
            graph: GraphMode::Mesh,
            ..Default::default()
        },
    ));
    match (&full, &kept) {
        (Ok(f), Ok(k)) => prop_assert!(
            (f - k).abs() <= 1e-9 * f.max(1.0),
            "{}: full {} vs kept mesh {}",
            what,
            f,
            k
        ),
        _ => prop_assert_eq!(&full, &kept, "{}", what),
    }
    Ok(full)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(oracle::cases(200)))]

    #[test]
    fn mesh_and_full_agree_on_ends_at_corners_edges_pinches_and_the_frame(
        (w, h, cells) in (2usize..12, 2usize..12).prop_flat_map(|(w, h)| (Just(w), Just(h), prop::collection::vec(0u8..100, w * h))),
        density in 10u8..60,
        ends in prop::collection::vec(((0usize..3, any::<prop::sample::Index>()), (0usize..3, any::<prop::sample::Index>())), 1..6),
    ) {
        let g = Grid::of_cells(w, cells.iter().map(|&c| c < density).collect());
        prop_assert_eq!(g.h, h);
        let mut s = g.scene();
        let comp = g.components();
        let points = end_points(&g, &s);
        let pinched = pinches(&g);
        let mut planner = Planner::default();
        for (step, ((ka, a), (kb, b))) in ends.iter().enumerate() {
            let (pa, pb) = (&points[*ka], &points[*kb]);
            prop_assume!(!pa.is_empty() && !pb.is_empty());
            let (start, goal) = (pa[a.index(pa.len())], pb[b.index(pb.len())]);
            // The ends drawn (corners include the pinches), then each in turn at a pinch.
            let mut pairs = vec![(start, goal, "drawn")];
            if !pinched.is_empty() {
                let at = |i: &prop::sample::Index| pinched[i.index(pinched.len())][0];
                pairs.extend([(at(a), goal, "start at a pinch"), (start, at(b), "goal at a pinch")]);
            }
            for (start, goal, how) in pairs {
                s.start = start;
                s.goal = goal;
                let _ = check_ends(&g, &comp, &s, &mut planner, &format!("step {step}, {how}"))?;
            }
            // An end at a pinch stands in its lower free cell: the way to that cell's
            // centre is the straight step into it; to the upper one's it is round (or none).
            if let Some(&[p, lower, upper]) = pinched.get(a.index(pinched.len().max(1))) {
                let into = (lower - p).norm();
                for (start, goal) in [(p, lower), (lower, p)] {
                    s.start = start;
                    s.goal = goal;
                    let d = check_ends(&g, &comp, &s, &mut planner, &format!("step {step}, into the lower cell"))?;
                    prop_assert!(matches!(d, Ok(d) if (d - into).abs() <= 1e-9), "{:?} → {:?}: {:?}\n{}", start, goal, d, g.map_text());
                }
                for (start, goal) in [(p, upper), (upper, p)] {
                    s.start = start;
                    s.goal = goal;
                    let d = check_ends(&g, &comp, &s, &mut planner, &format!("step {step}, into the upper cell"))?;
                    prop_assert!(!matches!(d, Ok(d) if d <= into + 1.0), "{:?} → {:?}: {:?}\n{}", start, goal, d, g.map_text());
                }
            }
        }
    }
}

/// The planner's one rule at a pinch, worked by hand on 2 × 2 checkerboards (2 px a cell,
/// so the cells touch at (2, 2)): an end at the touching point stands in the free cell
/// below it (y down): the two free sectors are 90° each, and of equal ones the rule takes
/// the one whose first ray comes first counter-clockwise from +x (in maths axes).
#[test]
fn an_end_at_a_checkerboards_touching_point_stands_in_the_cell_below_it() {
    let p = pt(2.0, 2.0);
    // "@." over ".@": free cells (1, 0), its centre (3, 1), above, and (0, 1), (1, 3),
    // below (the sectors from ray (0, −1) to (1, 0), and from (0, 1) to (−1, 0)).
    // ".@" over "@.": free (0, 0), (1, 1), above, and (1, 1), (3, 3), below (from ray
    // (−1, 0) to (0, −1), and from (1, 0) to (0, 1)).
    for (map, below, above) in [
        ("@.\n.@\n", pt(1.0, 3.0), pt(3.0, 1.0)),
        (".@\n@.\n", pt(3.0, 3.0), pt(1.0, 1.0)),
    ] {
        let mut s =
            crate::grid_maps::map_scene(&format!("type octile\nheight 2\nwidth 2\nmap\n{map}"));
        let mut kept = Planner::default();
        for graph in [GraphMode::Full, GraphMode::Query, GraphMode::Mesh] {
            let options = PlanOptions {
                graph,
                ..Default::default()
            };
            // Into the cell below: the straight step, √2, either way.
            for (start, goal) in [(p, below), (below, p)] {
                (s.start, s.goal) = (start, goal);
                for plan in [plan_with(&s, &options), kept.plan(&s, &options)] {
                    assert!(
                        plan.reachable,
                        "{map:?} {graph:?} {start:?} → {goal:?}: {:?}",
                        plan.reason
                    );
                    assert!(
                        (plan.length - 2f64.sqrt()).abs() < 1e-12,
                        "{map:?} {graph:?}: {}",
                        plan.length
                    );
                    let ends = (plan.path[0], plan.path[plan.path.len() - 1]);
                    assert_eq!(ends, (start, goal), "{map:?} {graph:?}");
                }
            }
            // Into the cell above: no path (the touching point is closed, and the two
            // cells are the map's two regions, as large as each other: the goal is named).
            for (start, goal) in [(p, above), (above, p)] {
                (s.start, s.goal) = (start, goal);
                for plan in [plan_with(&s, &options), kept.plan(&s, &options)] {
                    assert!(
                        !plan.reachable,
                        "{map:?} {graph:?} {start:?} → {goal:?}: {:?}",
                        plan.path
                    );
                    assert_eq!(
                        plan.reason.as_deref(),
                        Some("goal is walled in by obstacles"),
                        "{map:?} {graph:?} {start:?} → {goal:?}"
                    );
                }
            }
        }
    }
}

/// The same rule on a drawing (no map, an open world): two unit squares touching at (1, 1),
/// [0, 1]² and [1, 2]². The free sectors there, 90° each, run from ray (0, 1) to (−1, 0)
/// (towards x < 1, y > 1) and from (0, −1) to (1, 0); the end stands in the first. So the
/// goal (0.5, 1.5) is the straight step √½ away, and (1.5, 0.5) is round a square:
/// along its side to its corner, two more sides, then √½: 3 + √½ (either square).
#[test]
fn an_end_where_two_drawn_squares_touch_leaves_through_one_sector() {
    let mut s = Scene::from_json(
        r#"{"start":[1,1],"goal":[0.5,1.5],"obstacles":[[[0,0],[1,0],[1,1],[0,1]],[[1,1],[2,1],[2,2],[1,2]]],"convexify":false}"#,
    )
    .unwrap();
    for (goal, want) in [
        (pt(0.5, 1.5), 0.5f64.sqrt()),
        (pt(1.5, 0.5), 3.0 + 0.5f64.sqrt()),
    ] {
        for (start, goal) in [(pt(1.0, 1.0), goal), (goal, pt(1.0, 1.0))] {
            (s.start, s.goal) = (start, goal);
            for graph in [GraphMode::Full, GraphMode::Query, GraphMode::Mesh] {
                let p = plan_on(&s, graph);
                assert!(
                    p.reachable,
                    "{graph:?} {start:?} → {goal:?}: {:?}",
                    p.reason
                );
                assert!(
                    (p.length - want).abs() < 1e-9,
                    "{graph:?} {start:?} → {goal:?}: {}",
                    p.length
                );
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
