//! Obstacles with holes (free rooms in walls): the planner against an independent oracle on
//! the exact free region (margin 0), doors that a band closes, rooms nested in walls in
//! rooms, 1-px walls, and random rows of rooms with random doors and pillars.
//!
//! The oracle is deliberately naive and shares no code with the planner: nodes are every
//! ring vertex, start and goal; a segment is free when no piece of it between two
//! crossings with ring edges has its midpoint inside an obstacle's region (inside the
//! outer ring, outside every hole, more than 1e-9 px from every ring); O(n³) in all,
//! then Dijkstra by scanning.

// Native only: proptest does not run under the wasm test runner (the planner and map
// code these exercise is covered in wasm by the planner and link suites).
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use turnpath::geom::{pt, Point, Polygon, Ring};
use turnpath::plan::{plan, plan_with, GraphMode, PlanOptions};
use turnpath::scene::Scene;

/// An obstacle: outer ring and hole rings.
type Holed = (Ring, Vec<Ring>);

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Ring {
    vec![pt(x0, y0), pt(x1, y0), pt(x1, y1), pt(x0, y1)]
}

fn scene_of(start: Point, goal: Point, obstacles: &[Holed], margin: f64) -> Scene {
    let polygons = obstacles
        .iter()
        .map(|o| Polygon::new(o.0.clone(), o.1.clone()));
    let mut s = Scene::new(start, goal, polygons.collect());
    s.convexify = true; // holed obstacles are never convexified; the rest are
    s.margin = Some(margin);
    s.validate().expect("test scene is valid");
    s
}

// ---- the oracle ---------------------------------------------------------------------------

fn winding(p: Point, ring: &[Point]) -> i32 {
    let n = ring.len();
    let mut w = 0;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        let c = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
        if a.y <= p.y && b.y > p.y && c > 0.0 {
            w += 1;
        } else if a.y > p.y && b.y <= p.y && c < 0.0 {
            w -= 1;
        }
    }
    w
}

fn dist_seg(p: Point, a: Point, b: Point) -> f64 {
    let d = b - a;
    let t = ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
    (p - (a + d * t)).norm()
}

fn near_ring(p: Point, ring: &[Point], eps: f64) -> bool {
    let n = ring.len();
    (0..n).any(|i| dist_seg(p, ring[i], ring[(i + 1) % n]) <= eps)
}

/// Whether `p` is strictly inside some obstacle's region by more than `eps`.
fn blocked_point(p: Point, obs: &[Holed], eps: f64) -> bool {
    obs.iter().any(|(o, hs)| {
        winding(p, o) != 0
            && !near_ring(p, o, eps)
            && hs
                .iter()
                .all(|h| winding(p, h) == 0 && !near_ring(p, h, eps))
    })
}

fn segment_free(u: Point, v: Point, obs: &[Holed]) -> bool {
    let d = v - u;
    let mut ts = vec![0.0, 1.0];
    for (o, hs) in obs {
        for ring in std::iter::once(o).chain(hs) {
            let n = ring.len();
            for i in 0..n {
                let (a, b) = (ring[i], ring[(i + 1) % n]);
                let e = b - a;
                let den = d.x * e.y - d.y * e.x;
                if den == 0.0 {
                    continue;
                }
                let w = a - u;
                let t = (w.x * e.y - w.y * e.x) / den;
                let s = (w.x * d.y - w.y * d.x) / den;
                if (0.0..=1.0).contains(&t) && (-1e-12..=1.0 + 1e-12).contains(&s) {
                    ts.push(t);
                }
            }
        }
    }
    ts.sort_by(f64::total_cmp);
    ts.windows(2)
        .all(|w| w[1] - w[0] < 1e-12 || !blocked_point(u + d * ((w[0] + w[1]) / 2.0), obs, 1e-9))
}

/// Shortest path length through the free region (∞ when none), O(n³).
fn oracle(start: Point, goal: Point, obs: &[Holed]) -> f64 {
    if blocked_point(start, obs, 0.0) || blocked_point(goal, obs, 0.0) {
        return f64::INFINITY;
    }
    let mut nodes = vec![start];
    for (o, hs) in obs {
        nodes.extend(o.iter().copied());
        nodes.extend(hs.iter().flatten().copied());
    }
    nodes.push(goal);
    let k = nodes.len();
    let mut dist = vec![f64::INFINITY; k];
    let mut done = vec![false; k];
    dist[0] = 0.0;
    for _ in 0..k {
        let Some(u) = (0..k)
            .filter(|&i| !done[i] && dist[i].is_finite())
            .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))
        else {
            break;
        };
        done[u] = true;
        if u == k - 1 {
            break;
        }
        for v in 0..k {
            if !done[v] && segment_free(nodes[u], nodes[v], obs) {
                let nd = dist[u] + (nodes[v] - nodes[u]).norm();
                if nd < dist[v] {
                    dist[v] = nd;
                }
            }
        }
    }
    dist[k - 1]
}

/// Plan, compare with the oracle (margin 0), and check no sample of the path is blocked;
/// the mesh's plan too (rooms are holes of its rings), at the same length.
fn check(start: Point, goal: Point, obs: &[Holed]) -> turnpath::plan::Plan {
    let scene = scene_of(start, goal, obs, 0.0);
    let p = plan(&scene);
    let want = oracle(start, goal, obs);
    let m = turnpath::plan::plan_with(&scene, &meshed());
    assert_eq!(m.reachable, want.is_finite(), "mesh: {:?}", m.reason);
    assert_eq!(m.graph, GraphMode::Mesh);
    if want.is_finite() {
        assert!(
            (m.length - want).abs() <= 1e-9 * want.max(1.0),
            "mesh {} vs {want}",
            m.length
        );
    } else {
        // No path: the mesh's plan says why in the query graph's words, and `why` finds
        // the same.
        assert_eq!(m.reason, p.reason);
        let why = |q: &turnpath::plan::Plan| turnpath::why::diagnose(&scene, q).map(|w| w.message);
        assert_eq!(why(&m), why(&p));
    }
    assert_eq!(
        p.reachable,
        want.is_finite(),
        "reachability: plan {} oracle {want}",
        p.length
    );
    if want.is_finite() {
        assert!(
            (p.length - want).abs() <= 1e-9 * want.max(1.0),
            "length {} vs oracle {want}",
            p.length
        );
        for w in p.path.windows(2) {
            for s in 0..=64 {
                let q = w[0] + (w[1] - w[0]) * (s as f64 / 64.0);
                assert!(!blocked_point(q, obs, 1e-7), "path crosses a wall at {q:?}");
            }
        }
    }
    p
}

/// The mesh query's options.
fn meshed() -> PlanOptions<'static> {
    PlanOptions {
        graph: GraphMode::Mesh,
        ..Default::default()
    }
}

// ---- maps -------------------------------------------------------------------------------

/// A row of `widths.len()` rooms inside a wall of thickness 2 (outer 0..W × 0..60); door
/// `doors[i]` (bottom y, width) joins room i and i + 1 through the wall between them,
/// `None` closes it. Returns the obstacle (rooms joined by doors form one hole ring each)
/// and each room's x range.
fn room_row(widths: &[f64], doors: &[Option<(f64, f64)>]) -> (Holed, Vec<(f64, f64)>) {
    let (h, t) = (60.0, 2.0);
    let mut xs = vec![(t, t + widths[0])];
    for w in &widths[1..] {
        let x0 = xs.last().unwrap().1 + t;
        xs.push((x0, x0 + w));
    }
    let width = xs.last().unwrap().1 + t;
    let mut holes = Vec::new();
    let mut i = 0;
    while i < xs.len() {
        let mut j = i;
        while j + 1 < xs.len() && doors[j].is_some() {
            j += 1;
        }
        // Rooms i ..= j: bottom side left to right, top side right to left.
        let mut ring = vec![pt(xs[i].0, t)];
        for r in i..j {
            let (y, _) = doors[r].unwrap();
            ring.extend([
                pt(xs[r].1, t),
                pt(xs[r].1, y),
                pt(xs[r + 1].0, y),
                pt(xs[r + 1].0, t),
            ]);
        }
        ring.push(pt(xs[j].1, t));
        ring.push(pt(xs[j].1, h - t));
        for r in (i..j).rev() {
            let (y, w) = doors[r].unwrap();
            ring.extend([
                pt(xs[r + 1].0, h - t),
                pt(xs[r + 1].0, y + w),
                pt(xs[r].1, y + w),
                pt(xs[r].1, h - t),
            ]);
        }
        ring.push(pt(xs[i].0, h - t));
        holes.push(ring);
        i = j + 1;
    }
    ((rect(0.0, 0.0, width, h), holes), xs)
}

#[test]
fn rooms_joined_by_doors_match_the_oracle() {
    let (wall, xs) = room_row(&[40.0, 30.0, 40.0], &[Some((10.0, 6.0)), Some((44.0, 8.0))]);
    let start = pt(10.0, 50.0);
    let goal = pt(xs[2].0 + 30.0, 8.0);
    let p = check(start, goal, std::slice::from_ref(&wall));
    assert!(p.reachable);
    // The path bends at door corners: hole corners that stick into rooms are nodes.
    assert!(p.path.len() >= 4, "{:?}", p.path);
    // Straight through the walls is far shorter: the rooms are really walled.
    assert!(p.length > (goal - start).norm() + 5.0);
    // Start in one room, goal in a room behind a closed wall: no path, and it says why.
    let (closed, xs) = room_row(&[40.0, 30.0], &[None]);
    let q = check(pt(10.0, 10.0), pt(xs[1].0 + 5.0, 10.0), &[closed]);
    assert!(!q.reachable);
    assert!(
        q.reason.as_deref().unwrap_or("").contains("walled in"),
        "{:?}",
        q.reason
    );
}

#[test]
fn a_door_narrower_than_the_band_closes() {
    let margin = 3.0;
    for (door, open) in [(5.9, false), (8.0, true)] {
        let (wall, xs) = room_row(&[30.0, 30.0], &[Some((27.0, door))]);
        let (start, goal) = (pt(10.0, 30.0), pt(xs[1].0 + 20.0, 50.0));
        let p = plan(&scene_of(start, goal, std::slice::from_ref(&wall), margin));
        assert_eq!(
            p.reachable, open,
            "door {door}: {:?} {:?}",
            p.reason, p.path
        );
        if !open {
            assert!(
                p.reason.as_deref().unwrap_or("").contains("walled in"),
                "{:?}",
                p.reason
            );
            continue;
        }
        // Clearance ≥ margin: every point of the path is at least the margin from the wall.
        let obs = [wall];
        for w in p.path.windows(2) {
            for s in 0..=64 {
                let q = w[0] + (w[1] - w[0]) * (s as f64 / 64.0);
                assert!(!blocked_point(q, &obs, 0.0));
                let clear = std::iter::once(&obs[0].0)
                    .chain(&obs[0].1)
                    .map(|r| {
                        (0..r.len())
                            .map(|i| dist_seg(q, r[i], r[(i + 1) % r.len()]))
                            .fold(f64::INFINITY, f64::min)
                    })
                    .fold(f64::INFINITY, f64::min);
                assert!(clear >= margin - 1e-9, "clearance {clear} at {q:?}");
            }
        }
        // Walls grow into rooms: the banded path is longer than the unbanded one.
        let bare = plan(&scene_of(start, goal, &obs, 0.0));
        assert!(p.length > bare.length);
    }
}

#[test]
fn islands_in_rooms_in_walls() {
    // Depth 2: a wall with a room; in it an island (a separate obstacle) with its own room;
    // in that room a pillar.
    let wall: Holed = (
        rect(0.0, 0.0, 100.0, 100.0),
        vec![rect(5.0, 5.0, 95.0, 95.0)],
    );
    let island: Holed = (
        rect(25.0, 25.0, 75.0, 75.0),
        vec![rect(30.0, 30.0, 70.0, 70.0)],
    );
    let pillar: Holed = (rect(45.0, 45.0, 55.0, 55.0), vec![]);
    let obs = [wall, island, pillar];
    // Around the island inside the outer room.
    let p = check(pt(10.0, 50.0), pt(90.0, 50.0), &obs);
    assert!(p.reachable && p.length > 80.0);
    // Around the pillar inside the island's room.
    let p = check(pt(35.0, 50.0), pt(65.0, 50.0), &obs);
    assert!(p.reachable && p.length > 30.0);
    // From the island's room out: closed.
    let p = check(pt(35.0, 50.0), pt(90.0, 50.0), &obs);
    assert!(!p.reachable);
    // Start in the island's wall: refused as inside that obstacle.
    let p = plan(&scene_of(pt(27.0, 50.0), pt(90.0, 50.0), &obs, 0.0));
    assert!(
        p.reason
            .as_deref()
            .unwrap_or("")
            .contains("start is inside obstacle 2"),
        "{:?}",
        p.reason
    );
    // The same with a band: still the right rooms, now with the band in the way.
    let p = plan(&scene_of(pt(35.0, 50.0), pt(65.0, 50.0), &obs, 2.0));
    assert!(p.reachable);
}

#[test]
fn one_pixel_walls_are_not_crossed() {
    // Rooms separated by 1-px walls; the door is 1 px wide too.
    let outer = rect(0.0, 0.0, 41.0, 20.0);
    let hole = vec![
        pt(1.0, 1.0),
        pt(20.0, 1.0),
        pt(20.0, 10.0),
        pt(21.0, 10.0),
        pt(21.0, 1.0),
        pt(40.0, 1.0),
        pt(40.0, 19.0),
        pt(21.0, 19.0),
        pt(21.0, 11.0),
        pt(20.0, 11.0),
        pt(20.0, 19.0),
        pt(1.0, 19.0),
    ];
    let obs = [(outer, vec![hole])];
    let p = check(pt(5.0, 17.0), pt(36.0, 17.0), &obs);
    assert!(p.reachable);
    assert!(
        p.path.iter().any(|q| (q.y - 11.0).abs() < 1e-12),
        "{:?}",
        p.path
    );
}

// ---- properties ---------------------------------------------------------------------------

prop_compose! {
    /// A row of 2–4 rooms with random doors (some closed) and pillars inside rooms.
    fn room_map()(
        widths in prop::collection::vec(12u32..30, 2..5),
        doors in prop::collection::vec(prop::option::of((4u32..40, 2u32..10)), 4),
        pillars in prop::collection::vec((0usize..4, 0u32..100, 6u32..50, 1u32..4), 0..4),
        ends in (0usize..4, 0u32..100, 4u32..56, 0usize..4, 0u32..100, 4u32..56),
    ) -> (Vec<Holed>, Point, Point) {
        let widths: Vec<f64> = widths.iter().map(|&w| w as f64).collect();
        let doors: Vec<Option<(f64, f64)>> = doors.iter().map(|d| d.map(|(y, w)| (y as f64 + 2.0, w as f64))).collect();
        let (wall, xs) = room_row(&widths, &doors[..widths.len() - 1]);
        let mut obs = vec![wall];
        let at = |room: usize, fx: u32, y: u32| {
            let (x0, x1) = xs[room % xs.len()];
            pt(x0 + 1.0 + (x1 - x0 - 2.0) * fx as f64 / 100.0, y as f64)
        };
        for &(room, fx, y, s) in &pillars {
            let c = at(room, fx, y);
            let (x0, x1) = xs[room % xs.len()];
            let s = s as f64;
            if c.x - s > x0 + 0.5 && c.x + s < x1 - 0.5 {
                obs.push((rect(c.x - s, c.y - s, c.x + s, c.y + s), vec![]));
            }
        }
        let start = at(ends.0, ends.1, ends.2);
        let goal = at(ends.3, ends.4, ends.5);
        (obs, start, goal)
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(crate::oracle::cases(48)))]

    #[test]
    fn random_room_maps_match_the_oracle((obs, start, goal) in room_map()) {
        // Pillars may overlap each other: the oracle's region test is per obstacle, so it
        // is exact only for disjoint pillars; skip overlapping draws.
        let boxes: Vec<&Ring> = obs[1..].iter().map(|o| &o.0).collect();
        for (i, a) in boxes.iter().enumerate() {
            for b in &boxes[i + 1..] {
                prop_assume!(a[1].x < b[0].x || b[1].x < a[0].x || a[2].y < b[0].y || b[2].y < a[0].y);
            }
        }
        check(start, goal, &obs);
    }

    #[test]
    fn random_room_maps_with_a_band_mesh_at_the_full_graphs_length(
        (obs, start, goal) in room_map(),
        margin in 0.25..3.0f64,
    ) {
        // The wall's band is a ring with holes (the rooms shrunk by the band), pillars'
        // bands are islands in them or merged into the wall's: the mesh triangulates every
        // ring and finds the full exact graph's length, doors the band closes closed.
        let s = scene_of(start, goal, &obs, margin);
        let m = plan_with(&s, &meshed());
        let full = plan_with(&s, &PlanOptions { graph: GraphMode::Full, ..Default::default() });
        prop_assert_eq!(m.reachable, full.reachable, "{:?} / {:?}", m.reason, full.reason);
        if full.reachable {
            prop_assert_eq!(m.graph, GraphMode::Mesh);
            let tol = 1e-9 * full.length.max(1.0);
            prop_assert!((m.length - full.length).abs() <= tol, "mesh {} vs full {}", m.length, full.length);
        }
    }
}

#[test]
fn a_bounded_world_keeps_the_path_on_the_map() {
    // Over the wall's top the path would leave the map (y < 0); bounded, it goes round
    // the bottom, inside the box.
    let text = |bounded: bool| {
        format!(
            r#"{{"version":2,"width":100,"height":50,"bounded":{bounded},"start":[10,10],"goal":[90,10],
            "obstacles":[[[50,-5],[60,-5],[60,48],[50,48]]]}}"#
        )
    };
    let over = 40f64.hypot(15.0) + 10.0 + 30f64.hypot(15.0);
    let under = 40f64.hypot(38.0) + 10.0 + 30f64.hypot(38.0);
    for graph in [
        turnpath::plan::GraphMode::Query,
        turnpath::plan::GraphMode::Full,
    ] {
        let options = turnpath::plan::PlanOptions {
            graph,
            ..Default::default()
        };
        let open = turnpath::plan::plan_with(&Scene::from_json(&text(false)).unwrap(), &options);
        assert!((open.length - over).abs() < 1e-9, "{}", open.length);
        let walled = turnpath::plan::plan_with(&Scene::from_json(&text(true)).unwrap(), &options);
        assert!((walled.length - under).abs() < 1e-9, "{:?}", walled.reason);
        assert!(walled
            .path
            .iter()
            .all(|p| (0.0..=100.0).contains(&p.x) && (0.0..=50.0).contains(&p.y)));
        // A start off the map is refused, and the reason says so.
        let mut s = Scene::from_json(&text(true)).unwrap();
        s.start = pt(-3.0, 10.0);
        let p = turnpath::plan::plan_with(&s, &options);
        assert!(!p.reachable);
        assert_eq!(
            p.reason.as_deref(),
            Some("start is off the map (the map's edge is a wall)")
        );
        // With a band the edge grows inward: a goal 2 px from the edge is within it.
        let mut s = Scene::from_json(&text(true)).unwrap();
        s.margin = Some(3.0);
        s.goal = pt(98.0, 10.0);
        let p = turnpath::plan::plan_with(&s, &options);
        assert!(!p.reachable);
        assert!(p
            .reason
            .as_deref()
            .unwrap_or("")
            .contains("off the map or within"));
    }
}

#[test]
fn furniture_clear_inside_a_room_is_its_own_obstacle_and_furniture_the_walls_band_reaches_is_not() {
    // An L-shaped room in a wall: its corner at (50, 50) sticks into the room, and there the
    // wall's band is circumscribed steps reaching margin / cos 15° along the diagonal. A
    // 2-px square set diagonally off that corner, at a band-to-ring gap d: clear when d
    // is past that reach (its own obstacle, out of the walls' union), merged with the wall
    // when d is between the margin and the reach (the bands overlap there).
    use turnpath::stages::obstacles::build_obstacles_with_holes;
    let wall = rect(0.0, 0.0, 100.0, 100.0);
    let room = [
        10.0, 10.0, 90.0, 10.0, 90.0, 50.0, 50.0, 50.0, 50.0, 90.0, 10.0, 90.0,
    ];
    let room: Ring = room.chunks(2).map(|c| pt(c[0], c[1])).collect();
    let reach = |m: f64| m / (std::f64::consts::PI / 12.0).cos();
    for (margin, gap, alone) in [
        (0.0, 0.5, true),
        (0.0, 0.0, false),
        (2.0, 2.04, false),
        (2.0, 2.2, true),
    ] {
        // The square's corner at (50 − t, 50 − t); its own band's step vertex on the
        // diagonal lies reach(margin) nearer the wall's corner.
        let t = (gap + reach(margin)) / 2f64.sqrt();
        let c = 50.0 - t;
        let input = vec![
            Polygon::from(rect(c - 2.0, c - 2.0, c, c)),
            Polygon::new(wall.clone(), vec![room.clone()]),
        ];
        let obs = build_obstacles_with_holes(&input, false, margin);
        let slot = obs.band_of[0];
        assert_eq!(
            obs.sources[slot] == [0],
            alone,
            "margin {margin}, gap {gap}: {:?}",
            obs.sources
        );
    }
}

/// Whether two closed segments share a point (exact enough for the integer-ish maps here:
/// orientation signs of the band's rounded vertices).
fn segments_meet(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o = |p: Point, q: Point, r: Point| (q - p).perp(&(r - p));
    let (d1, d2, d3, d4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
    let within = |p: Point, q: Point, r: Point| {
        r.x >= p.x.min(q.x) && r.x <= p.x.max(q.x) && r.y >= p.y.min(q.y) && r.y <= p.y.max(q.y)
    };
    (d1 * d2 < 0.0 && d3 * d4 < 0.0)
        || (d1 == 0.0 && within(a, b, c))
        || (d2 == 0.0 && within(a, b, d))
        || (d3 == 0.0 && within(c, d, a))
        || (d4 == 0.0 && within(c, d, b))
}

#[test]
fn a_walls_band_is_rings_with_holes_and_no_bridge() {
    use turnpath::stages::obstacles::build_obstacles_with_holes;
    // A wall around three rooms (one door between the first two), banded by 1.5: one band
    // whose interiors are what is left of the two walled-in spaces.
    let (wall, xs) = room_row(&[40.0, 30.0, 40.0], &[Some((10.0, 6.0)), None]);
    let input = [Polygon::new(wall.0.clone(), wall.1.clone())];
    let obs = build_obstacles_with_holes(&input, false, 1.5);
    assert_eq!(obs.inflated.len(), 1);
    let band = &obs.inflated[0];
    assert_eq!(band.interiors.len(), 2, "{band:?}");
    // Every ring is closed on itself: no edge of one ring meets an edge of another (a
    // bridge would join the exterior to a room), and no ring touches itself but at
    // neighbouring edges.
    let rings: Vec<&Ring> = band.rings().collect();
    let edges = |r: &Ring| -> Vec<(Point, Point)> {
        (0..r.len()).map(|i| (r[i], r[(i + 1) % r.len()])).collect()
    };
    for (i, a) in rings.iter().enumerate() {
        assert!(turnpath::geom::is_simple(a), "ring {i} is not simple");
        for b in &rings[i + 1..] {
            for (p, q) in edges(a) {
                for (r, s) in edges(b) {
                    assert!(!segments_meet(p, q, r, s), "rings {i} and another meet");
                }
            }
        }
    }
    // The rooms stay free, the wall between them is solid.
    assert!(!band.contains(pt(20.0, 30.0)) && !band.contains(pt(xs[2].0 + 20.0, 30.0)));
    assert!(band.contains(pt(xs[2].0 - 1.0, 30.0)));
    // The plan reads the same rings, exterior first, then the rooms (nothing else: no
    // bridge edge can be drawn), and a path from the open floor into a closed room is
    // none, with no slit or region rule to keep it out.
    let s = scene_of(
        pt(-10.0, 30.0),
        pt(xs[2].0 + 20.0, 30.0),
        std::slice::from_ref(&wall),
        1.5,
    );
    let p = plan(&s);
    let flat: Vec<Ring> = band.rings().cloned().collect();
    assert_eq!(*p.inflated, flat);
    assert_eq!(p.inflated_holes.of, vec![0, 0]);
    assert!(!p.reachable);
    // Within the first two rooms (joined by the door) a path goes round the wall.
    let (a, b) = (pt(10.0, 50.0), pt(xs[1].0 + 15.0, 50.0));
    let q = plan(&scene_of(a, b, &[wall], 1.5));
    assert!(q.reachable);
    // Down to the door (y 10 … 16) and up again.
    assert!(q.length > (b - a).norm() + 30.0, "{}", q.length);
}
