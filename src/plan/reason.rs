//! Words for "no path" ([`Plan::reason`]): a blocked start or goal (both named when both
//! are), or which end is walled in. The structured diagnosis is [`crate::why`]. Also why
//! a smoothed path's corner stays sharp ([`Plan::smooth_reasons`]).

use super::Plan;
use crate::geom::Point;
use crate::scene::units::Units;
use crate::scene::VisibilityMethod;
use crate::stages::smooth::{InfeasibleCorner, SharpCorner};
use crate::stages::visibility::{corner_off_world, outside_world, ObstacleIndex, VisibilityGraph};

/// Words for a blocked start or goal (`what`) at `pt`: off the map, or in which obstacle
/// (one pass over the bands' rings, [`ObstacleIndex::containing_once`]: building their
/// index for one point would cost a big map's drag frame far more than its plan).
fn blocked_end_reason(p: &Plan, what: &str, pt: Point) -> String {
    if outside_world(&p.world, pt) {
        let band = if p.margin > 0.0 {
            " or within the safety margin of it"
        } else {
            ""
        };
        return format!("{what} is off the map{band} (the map's edge is a wall)");
    }
    if let Some(pi) = ObstacleIndex::containing_once(&p.inflated, &p.inflated_holes, p.convex, pt) {
        // (Without a band the obstacles are their bands: no second pass.)
        let in_core = || {
            ObstacleIndex::containing_once(&p.obstacles, &p.obstacle_holes, p.convex, pt)
                .and_then(|c| p.obstacle_band.get(c).copied())
                == Some(pi)
        };
        let band = if p.margin == 0.0 || in_core() {
            ""
        } else {
            " (with its safety margin)"
        };
        return format!("{what} is inside {}{band}", p.obstacle_name(pi));
    }
    if corner_off_world(&p.world, pt) {
        // On a bounded scene's edge where an obstacle touches it: the edge is a wall, so
        // the end is inside the two of them (not "an obstacle").
        let by = (0..p.inflated.len())
            .find(|&i| crate::geom::on_boundary(pt, &p.inflated[i]))
            .map_or_else(String::new, |i| {
                // (A room's rim names the band around it.)
                let band = p.inflated_holes.polygon(i, p.inflated.len());
                format!(" where {} touches it", p.obstacle_name(band))
            });
        return format!(
            "{what} is inside the map's edge{by} (the edge of a bounded scene is a wall)"
        );
    }
    format!("{what} is inside an obstacle")
}

/// Words for why the goal cannot be reached. `areas`: the free areas of the start's and the
/// goal's regions when the planner knows them (its mesh did the search), else made here
/// when a bounded scene needs them ([`walled_in_start`]).
pub(super) fn unreachable_reason(p: &Plan, g: &VisibilityGraph, areas: Option<[f64; 2]>) -> String {
    let k = g.nodes.len();
    // Both ends when both are blocked, so fixing one does not reveal the other.
    let ends: Vec<String> = [("start", 0usize), ("goal", k.saturating_sub(1))]
        .into_iter()
        .filter(|&(_, node)| g.blocked.get(node) == Some(&true))
        .map(|(what, node)| blocked_end_reason(p, what, g.nodes[node]))
        .collect();
    if !ends.is_empty() {
        return ends.join("; ");
    }
    let method = if p.visibility == VisibilityMethod::Paper {
        " (by the paper's detection-point test)"
    } else {
        ""
    };
    let end = if walled_in_start(p, g, areas) {
        "start"
    } else {
        "goal"
    };
    format!("{end} is walled in by obstacles{method}")
}

/// Which end of a plan without a path (neither end blocked) is walled in: the start when
/// true. In an open world the end that cannot reach the outside (the start when neither
/// can); a bounded scene has no outside (its box is a wall, and its leftmost corners lie
/// on it, where they are blocked), so there it is the end in the smaller free region
/// (issue 25: a pocket at the map's edge is walled in, not the rest of the map), the goal
/// when the two are as large (to 1e-9, as the mesh's and the full graph's rings differ by
/// the union's rounding). The areas are `areas`, or a mesh's made here.
fn walled_in_start(p: &Plan, g: &VisibilityGraph, areas: Option<[f64; 2]>) -> bool {
    let k = g.nodes.len();
    if let Some(world) = p.world {
        let ends = [g.nodes[0], g.nodes[k - 1]];
        let areas =
            areas.or_else(|| super::mesh::free_areas(&p.inflated, &p.inflated_holes, world, ends));
        if let Some([a, b]) = areas {
            return a < b && b - a > 1e-9 * b;
        }
    }
    // The outermost node (the leftmost one, which no enclosure can contain).
    let mut adj = vec![Vec::new(); k];
    for &[a, b] in &g.edges {
        adj[a as usize].push(b as usize);
        adj[b as usize].push(a as usize);
    }
    let mut seen = vec![false; k];
    let mut stack = vec![0usize];
    seen[0] = true;
    while let Some(u) = stack.pop() {
        for &v in &adj[u] {
            if !seen[v] {
                seen[v] = true;
                stack.push(v);
            }
        }
    }
    let outer = (0..k).min_by(|&a, &b| {
        g.nodes[a]
            .x
            .total_cmp(&g.nodes[b].x)
            .then(g.nodes[a].y.total_cmp(&g.nodes[b].y))
    });
    matches!(outer, Some(o) if !seen[o])
}

/// Words for why corner `c` of the smoothed path stays sharp: lengths in the scene's unit
/// (`units`), the obstacle by the scene's 1-based numbering ([`Plan::obstacle_name`]).
pub(super) fn corner_reason(p: &Plan, units: &Units, c: &InfeasibleCorner) -> String {
    let radius = units.length_at(p.r_min_px, 2);
    let at = format!("corner at D{}: an arc of radius {radius}", c.node + 1);
    match c.why {
        SharpCorner::ShortLegs { needed, free } => format!(
            "{at} needs {} of straight path on each side, only {} is free",
            units.length_at(needed, 2),
            units.length_at(free, 2)
        ),
        SharpCorner::CutsInto { obstacle } => {
            let what = obstacle.map_or_else(|| "an obstacle".to_string(), |i| p.obstacle_name(i));
            format!("{at} would cut into {what}")
        }
    }
}
