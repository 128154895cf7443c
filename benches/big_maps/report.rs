//! The big-map benchmark's Markdown tables (benches/big_maps.rs measures, this prints).

use super::*;

/// Polyanya's mean CPU ms per query over its batch of `group` ("problems_query",
/// "drag_query": its queries in turn until the batch was `BATCH_MS` of CPU, as ours).
pub fn peer_query(b: &serde_json::Value, group: &str) -> f64 {
    b[group]["cpu_ms"].as_f64().unwrap_or(f64::NAN)
}

/// The Markdown section of the obstacle edits and the memory peaks.
pub fn report_edits(rows: &[(serde_json::Value, Option<serde_json::Value>)]) {
    let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or(f64::NAN);
    println!("\n### Real maps at scale: obstacle edits and memory (native)\n");
    println!("On the first problem of each map, the planner kept from the rows above. **furniture**: the small obstacle (at most 8 × 8 cells, free cells 2 round it) nearest the first path, moved round a 1.5-px circle, 1.5 px a frame; **wall corner**: the convex wall corner nearest the path (its cell blocked on one diagonal side, the 12 cells of the 4 × 4 round the corner outside that side's 2 × 2 free), dragged the same way into the free cells; {EDIT_FRAMES} frames each (fewer where they ran past {EDIT_BUDGET_S} s of wall time: the row says how many), every frame re-planned through the live-edit path (`Planner::plan` on the edited scene: the obstacle stage's kept pieces, the query graph edited or the mesh patched; the Engine's `set_geometry` + `plan` in wasm), wall ms per frame (p50 / p95 / max) and this thread's CPU ms per frame (p50 / p95, `CLOCK_THREAD_CPUTIME_ID`, exact for one frame; the wall time counts waiting for a core on a shared machine); target p95 ≤ 16 ms at 512 cells (judged on the CPU p95); edited = frames whose query graph was edited or whose mesh was patched in place rather than made anew. **memory**: the peak resident set (VmHWM) of a child process that opens the map (text → first path), then plans its first path, the rest of its passes and its six problems on one planner; before = its resident set before the map was opened (the binary and every map's text). Target ≤ 300 MB at 1024 cells.\n");
    println!("| map (cells) | furniture: wall p50 / p95 / max ms; CPU p50 / p95 (edited) | wall corner: the same | CPU p95 ≤ 16 ms | memory peak MB (before) |");
    println!("|---|---:|---:|---|---:|");
    for (a, _) in rows {
        let edit = |kind: &str| {
            let e = a["edits"]
                .as_array()
                .and_then(|v| v.iter().find(|e| e["kind"] == kind));
            match e {
                None => ("none found".to_string(), f64::NAN),
                Some(e) if !e["invalid"].is_null() => {
                    (format!("refused: {}", e["invalid"]), f64::NAN)
                }
                Some(e) => (
                    format!(
                        "{:.2} / {:.2} / {:.2}; CPU {:.2} / {:.2} ({} of {})",
                        f(e, "p50_ms"),
                        f(e, "p95_ms"),
                        f(e, "max_ms"),
                        f(e, "cpu_p50_ms"),
                        f(e, "cpu_p95_ms"),
                        e["edited_builds"],
                        e["frames"]
                    ),
                    f(e, "cpu_p95_ms"),
                ),
            }
        };
        let ((fu, fp), (wc, wp)) = (edit("furniture"), edit("wall corner"));
        let worst = fp.max(wp);
        let met = if worst.is_nan() {
            "—"
        } else if worst <= 16.0 {
            "yes"
        } else {
            "**no**"
        };
        let m = &a["memory"];
        println!(
            "| {} ({}×{}) | {fu} | {wc} | {met} | {:.1} ({:.1}) |",
            a["map"].as_str().unwrap_or("?"),
            a["cells"][0],
            a["cells"][1],
            f(m, "peak_mb"),
            f(m, "before_mb"),
        );
    }
}

/// The Markdown section.
pub fn report(note: &str, rows: &[(serde_json::Value, Option<serde_json::Value>)]) {
    let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or(f64::NAN);
    println!("\n### Real maps at scale: turnpath vs Polyanya (native)\n");
    println!("{note} Each cell is 2 × 2 px; turnpath plans the map's scene at simplification 0 (the exact outline of the blocked cells, `convexify: false`, margin 0), Polyanya 0.18 (`default-features = false`, merged and baked mesh) the exact outline of the free cells around the start, so both see the same free region (ends at cell centres). Times: CPU ms of the measuring thread (`CLOCK_THREAD_CPUTIME_ID`, benches/common/cpu_clock.rs; the peer reads the same clock), means over batches that ran at least {BATCH_MS} ms of CPU (a call repeated, or a set of queries in turn round after round; the calls per batch in brackets). **open** = `.map` text → outlines → scene → first path, a fresh planner; **plan** = the scene in memory → first path, a fresh planner, beside Polyanya's **bake + query** (triangulate, merge, bake and one query, from its rings in memory); **then finish** = the rest of the first plan's visibility tests (`Planner::finish_passes`, idle time after the first path), before the queries; **query** = the six problems in turn on one planner, at least twice and until the batch is {BATCH_MS} ms (ends moved across the map; mean CPU ms per query) beside Polyanya's query on its baked mesh (the same problems in turn, batched the same way); **drag** = the first problem's goal moved round a 3-cell circle, round after round likewise (mean / p95 CPU ms per frame) beside Polyanya's query there (batched the same way). Release build, LTO.\n");
    println!("| map (cells) | corners | open ms | plan ms | then finish ms | Polyanya bake + query ms | plan ÷ P | query ms (calls) | Polyanya query ms | query ÷ P | drag mean / p95 ms (frames) | Polyanya drag query ms | lengths equal |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|");
    let mut flags = Vec::new();
    for (a, b) in rows {
        let name = a["map"].as_str().unwrap_or("?");
        let cells = &a["cells"];
        let lengths: Vec<f64> = a["lengths"].as_array().map_or(Vec::new(), |l| {
            l.iter()
                .map(|x| x.as_f64().unwrap_or(f64::INFINITY))
                .collect()
        });
        let (pq, pdrag, agree) = match b {
            Some(b) => {
                let qs = b["queries"].as_array().cloned().unwrap_or_default();
                let theirs: Vec<f64> = qs
                    .iter()
                    .map(|q| q["length"].as_f64().unwrap_or(f64::INFINITY))
                    .collect();
                let mut bad = 0;
                for (i, (x, y)) in lengths.iter().zip(&theirs).enumerate() {
                    let same = (x - y).abs() <= TOL * x.abs().max(y.abs()) || x == y;
                    if !same {
                        bad += 1;
                        flags.push(format!("{name}, query {i}: turnpath {x} vs Polyanya {y}"));
                    }
                }
                (
                    peer_query(b, "problems_query"),
                    peer_query(b, "drag_query"),
                    if bad == 0 {
                        format!("{} of {}", theirs.len(), theirs.len())
                    } else {
                        format!("**{bad} differ** of {}", theirs.len())
                    },
                )
            }
            None => (f64::NAN, f64::NAN, "no peer".to_string()),
        };
        let pb = b.as_ref().map_or(f64::NAN, |b| {
            b["bake_query_cpu_ms"]
                .as_f64()
                .or(b["bake_query_ms"].as_f64())
                .unwrap_or(f64::NAN)
        });
        println!(
            "| {name} ({}×{}) | {} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1}× | {:.3} ({}) | {:.3} | {:.2}× | {:.3} / {:.3} ({}) | {:.3} | {agree} |",
            cells[0], cells[1], a["corners"], f(a, "open_cpu_ms"), f(a, "plan_cpu_ms"), f(a, "finish_cpu_ms"), pb,
            f(a, "plan_cpu_ms") / pb, f(a, "query_cpu_ms"), a["query_calls"], pq, f(a, "query_cpu_ms") / pq,
            f(a, "drag_cpu_ms"), f(a, "drag_cpu_p95_ms"), a["drag_calls"], pdrag,
        );
    }
    if !flags.is_empty() {
        println!("\nLengths that differ (relative tolerance {TOL}):\n");
        flags.iter().for_each(|x| println!("- {x}"));
    }
    mesh_report(rows);
    println!("\nWhere turnpath's time goes (one fresh plan with the stage clock, this thread's CPU ms; passes = per-node visibility passes, tests = segments the exact test examined):\n");
    println!("| map | obstacles ms | visibility + A* ms | first plan passes | tests per pass | query passes | query tests per pass | drag passes |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|");
    for (a, _) in rows {
        let per = |t: f64, p: f64| if p > 0.0 { t / p } else { 0.0 };
        println!(
            "| {} | {:.1} | {:.1} | {} | {:.0} | {:.1} | {:.0} | {:.1} |",
            a["map"].as_str().unwrap_or("?"),
            f(a, "obstacles_ms"),
            f(a, "visibility_ms"),
            a["first_passes"],
            per(f(a, "first_tests"), f(a, "first_passes")),
            f(a, "query_passes"),
            per(f(a, "query_tests"), f(a, "query_passes")),
            f(a, "drag_passes"),
        );
    }
}

/// The mesh planner's table ([`GraphMode::Mesh`]): its lengths checked against the query
/// graph's and Polyanya's.
fn mesh_report(rows: &[(serde_json::Value, Option<serde_json::Value>)]) {
    let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or(f64::NAN);
    println!("\n### The mesh planner (`GraphMode::Mesh`: navigation mesh + interval search)\n");
    println!("Same maps, problems and clocks as above: **open** = `.map` text → first path, a fresh planner (mesh built); **plan** = scene in memory → first path; **query** = the six problems in turn on one planner (the mesh kept), round after round until the batch is {BATCH_MS} ms of CPU, mean CPU ms per query (calls in brackets); **drag** = mean / p95 CPU ms per frame, batched the same way. Lengths: against the query graph's (1e-9 relative) and Polyanya's ({TOL} relative).\n");
    println!("| map | mesh used | open ms | plan ms | Polyanya bake + query ms | plan ÷ P | query ms (calls) | Polyanya query ms | query ÷ P | expanded per query | drag mean / p95 ms (frames) | = query graph | = Polyanya |");
    println!("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|");
    for (a, b) in rows {
        let m = &a["mesh"];
        let nums = |v: &serde_json::Value| -> Vec<f64> {
            v.as_array().map_or(Vec::new(), |l| {
                l.iter()
                    .map(|x| x.as_f64().unwrap_or(f64::INFINITY))
                    .collect()
            })
        };
        let (mine, graph) = (nums(&m["lengths"]), nums(&a["lengths"]));
        let same = |x: &[f64], y: &[f64], tol: f64| {
            let bad = x
                .iter()
                .zip(y)
                .filter(|(p, q)| !((*p - *q).abs() <= tol * p.abs().max(q.abs()) || p == q))
                .count();
            if bad == 0 {
                format!("{} of {}", x.len().min(y.len()), x.len().min(y.len()))
            } else {
                format!("**{bad} differ**")
            }
        };
        let (pb, pq, theirs) = match b {
            Some(b) => {
                let qs = b["queries"].as_array().cloned().unwrap_or_default();
                let t: Vec<f64> = qs
                    .iter()
                    .map(|q| q["length"].as_f64().unwrap_or(f64::INFINITY))
                    .collect();
                (
                    b["bake_query_cpu_ms"]
                        .as_f64()
                        .or(b["bake_query_ms"].as_f64())
                        .unwrap_or(f64::NAN),
                    peer_query(b, "problems_query"),
                    same(&mine, &t, TOL),
                )
            }
            None => (f64::NAN, f64::NAN, "no peer".to_string()),
        };
        println!(
            "| {} | {} | {:.1} | {:.1} | {:.1} | {:.2}× | {:.3} ({}) | {:.3} | {:.2}× | {:.0} | {:.3} / {:.3} ({}) | {} | {theirs} |",
            a["map"].as_str().unwrap_or("?"), m["meshed"], f(m, "open_cpu_ms"), f(m, "plan_cpu_ms"), pb,
            f(m, "plan_cpu_ms") / pb, f(m, "query_cpu_ms"), m["query_calls"], pq, f(m, "query_cpu_ms") / pq,
            f(m, "query_expanded"), f(m, "drag_cpu_ms"), f(m, "drag_cpu_p95_ms"), m["drag_calls"], same(&mine, &graph, 1e-9),
        );
    }
}
