//! Stage 8, the convex pass's outward visit: the polygons around a node by rings of grid
//! cells, nearest first, stopping once every direction is shadowed by polygons wholly
//! nearer than what is left ([`visit_outward`]); what such a pass saw, for an edit
//! ([`Reach`], [`window_hidden`]).

use super::angles::{self, covered, merge as merge_intervals, Dirs};
use super::grid::Targets;
use super::index::ObstacleIndex;
use super::taut::{cover_other_side, pass_rule};
use crate::geom::{Point, Vector};

/// How far an outward pass's edges depend on the polygons: no polygon lying farther than
/// `far` from its node bears on them, nor any beyond the polygons' box it was run on when
/// `exits` (its stop counted the directions leaving that box as blocked; or it never
/// stopped: `far` infinite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Reach {
    pub(super) far: f64,
    pub(super) exits: bool,
}

impl Reach {
    pub(super) const UNBOUNDED: Reach = Reach {
        far: f64::INFINITY,
        exits: true,
    };
}

/// The shadows an outward pass knows when it scans a polygon: those in force (merged,
/// wholly nearer than anything of the polygon) and those not yet, each with the distance
/// it lies within.
#[derive(Clone, Copy, Default)]
pub(super) struct Shadows<'a> {
    pub(super) dirs: &'a Dirs,
    pub(super) pending: &'a [(f64, f64, f64)],
}

/// The directions from a corner `pu` (its polygon's neighbours `nb`) in which no
/// tangent leaves it, into `out` as merged intervals: into its own polygon (the open
/// wedge between its edges) and the opposite wedge (the same lines). Empty for the
/// start and the goal.
pub(super) fn own_wedges(pu: Point, nb: Option<(Point, Point)>, out: &mut Vec<(f64, f64)>) {
    out.clear();
    let Some((prev, next)) = nb else { return };
    let (a, b) = (prev - pu, next - pu);
    // Counter-clockwise from `from` to `to`, the arc under half a turn.
    let turn = b.x * a.y - b.y * a.x;
    let (from, to) = match turn.partial_cmp(&0.0) {
        Some(std::cmp::Ordering::Greater) => (b, a),
        Some(std::cmp::Ordering::Less) => (a, b),
        _ => return,
    };
    angles::push(out, angles::pseudo(from), angles::pseudo(to));
    angles::push(out, angles::pseudo(-from), angles::pseudo(-to));
    merge_intervals(out);
}

/// The outward visit's buffers: covered directions (the node's own wedges on entry),
/// shadows not yet in force, the covered directions with the box's exits added, and every
/// shadow met.
type OutwardScratch<'a> = (
    &'a mut Vec<(f64, f64)>,
    &'a mut Vec<(f64, f64, f64)>,
    &'a mut Vec<(f64, f64)>,
    &'a mut Vec<(f64, f64, f64)>,
);

/// Visit the polygons around `pu` by rings of grid cells, nearest first, and stop once
/// every direction is covered: by `covered_dirs` (its own wedges on entry), by the
/// shadows of visited polygons lying wholly nearer than anything not yet visited, or by
/// leaving the box of all polygons. A polygon wholly behind the covered directions
/// is passed over; the rest go to `visit`. In a dense scene a node sees only its
/// neighbourhood, so its pass costs that, not every polygon of the map.
///
/// Distances: a polygon first met in ring i (cells at Chebyshev distance i from u's)
/// lies at least (i − 1) cells from u (from u's nearest point of the grid when u is
/// outside it, which is nearer to every cell).
///
/// Returns the reach it stopped at: every ray from `pu` not covered on entry enters the
/// interior of a visited polygon lying wholly within it, or leaves the box, before that
/// distance (the farthest such polygon's when none leaves; unbounded when the rings ran
/// out first).
pub(super) fn visit_outward(
    index: &mut ObstacleIndex,
    pu: Point,
    own_poly: usize,
    (covered_dirs, pending, probe, seen): OutwardScratch,
    mut visit: impl FnMut(&ObstacleIndex, usize, Shadows) -> Option<(f64, f64, f64)>,
) -> Reach {
    if index.nx == 0 {
        return Reach::UNBOUNDED;
    }
    index.next_epoch();
    pending.clear();
    seen.clear();
    // The farthest reach of a shadow put in force (the stop's distance when they alone
    // cover every direction, no ray leaving the box needed).
    let mut in_force = 0.0f64;
    let (nx, ny, cell) = (index.nx, index.ny, index.cell);
    let (cx, cy) = index.cell_of(pu.x, pu.y);
    let last = cx.max(nx - 1 - cx).max(cy).max(ny - 1 - cy);
    let o = index.origin;
    let bounds = [
        o.x.min(pu.x),
        (o.x + nx as f64 * cell).max(pu.x),
        o.y.min(pu.y),
        (o.y + ny as f64 * cell).max(pu.y),
    ];
    for ring in 0..=last {
        let reach = (ring as f64 - 1.0 - 1e-6).max(0.0) * cell;
        if ring >= 2 {
            let before = covered_dirs.len();
            let mut i = 0;
            while i < pending.len() {
                if pending[i].0 <= reach {
                    let (key, a, b) = pending.swap_remove(i);
                    in_force = in_force.max(key);
                    covered_dirs.push((a, b));
                } else {
                    i += 1;
                }
            }
            if covered_dirs.len() > before {
                merge_intervals(covered_dirs);
            }
            probe.clear();
            probe.extend_from_slice(covered_dirs);
            exit_directions(pu, bounds, reach, probe);
            merge_intervals(probe);
            if angles::full_circle(probe) {
                return if angles::full_circle(covered_dirs) {
                    Reach {
                        far: in_force,
                        exits: false,
                    }
                } else {
                    Reach {
                        far: reach,
                        exits: true,
                    }
                };
            }
        }
        let (x0, x1) = (cx.saturating_sub(ring), (cx + ring).min(nx - 1));
        let (y0, y1) = (cy.saturating_sub(ring), (cy + ring).min(ny - 1));
        for y in y0..=y1 {
            // The ring's top and bottom rows whole; between them its two side cells (as
            // first, stride, last: plain loops, which the wasm built for size runs faster
            // than chained iterators).
            let whole = y + ring == cy || y == cy + ring;
            let (first, stride, last) = if whole {
                (x0, 1, x1)
            } else {
                match (cx.checked_sub(ring), Some(cx + ring).filter(|&x| x < nx)) {
                    (Some(l), Some(r)) => (l, r - l, r),
                    (Some(x), None) | (None, Some(x)) => (x, 1, x),
                    (None, None) => continue,
                }
            };
            let mut next_x = first;
            while next_x <= last {
                let x = next_x;
                next_x += stride;
                let c = y * nx + x;
                // A cell wholly in covered directions holds nothing visible: a polygon
                // in it is visited from another of its cells, or lies wholly behind.
                if ring >= 2 && cell_hidden(covered_dirs, pu, o, cell, x, y) {
                    index.work += 1;
                    continue;
                }
                let (s, e) = (
                    index.cell_start[c] as usize,
                    index.cell_start[c + 1] as usize,
                );
                index.work += 1 + (e - s) as u64;
                for k in s..e {
                    let qi = index.cell_items[k] as usize;
                    if index.stamp[qi] == index.epoch || qi == own_poly {
                        continue;
                    }
                    index.stamp[qi] = index.epoch;
                    let (c, r) = index.circles[qi];
                    let dc = c - pu;
                    let d = dc.norm();
                    if d > r {
                        let (lo, hi) = angles::disk_span(dc, d, r);
                        // Behind the shadows in force, or behind one not yet in force
                        // but wholly nearer than this polygon.
                        if covered(covered_dirs, lo, hi)
                            || pending.iter().any(|&(key, a, b)| {
                                key <= d - r && angles::covered_by(a, b, lo, hi)
                            })
                        {
                            continue;
                        }
                    }
                    let known = Shadows {
                        dirs: covered_dirs,
                        pending,
                    };
                    if let Some((key, a, b)) = visit(index, qi, known) {
                        let (pieces, n) = angles::pieces(a, b);
                        pending.extend(pieces[..n].iter().map(|&(a, b)| (key, a, b)));
                        seen.extend(pieces[..n].iter().map(|&(a, b)| (key, a, b)));
                    }
                }
            }
        }
    }
    Reach::UNBOUNDED
}

/// Whether every segment from corner `pu` (its polygon's neighbours `nb`; reached from
/// `from` for a one-way pass) in the directions `window` (pieces within (−2, 2]) is
/// settled without a pass: not a tangent at `pu` (its own wedges), on the taut rule's
/// other side, or strictly inside one of the `shadows` (a pass's, see
/// [`NodeScratch::seen`]) lying within `near`, so it enters that polygon before going
/// farther. `dirs` is scratch.
pub(super) fn window_hidden(
    (pu, nb, from): (Point, Option<(Point, Point)>, Option<Point>),
    shadows: &[(f64, f64, f64)],
    near: f64,
    window: &[(f64, f64)],
    dirs: &mut Vec<(f64, f64)>,
) -> bool {
    own_wedges(pu, nb, dirs);
    if let Some(rule) = pass_rule(from.map_or(Targets::All, Targets::From), pu, nb) {
        cover_other_side(dirs, pu, rule);
    }
    dirs.extend(shadows.iter().filter(|s| s.0 < near).map(|s| (s.1, s.2)));
    merge_intervals(dirs);
    window.iter().all(|&(lo, hi)| covered(dirs, lo, hi))
}

/// Whether grid cell (x, y) (origin `o`, side `cell`), which does not hold `pu`, lies
/// in directions from `pu` strictly inside `covered`.
fn cell_hidden(dirs: &[(f64, f64)], pu: Point, o: Point, cell: f64, x: usize, y: usize) -> bool {
    let (x0, y0) = (o.x + x as f64 * cell - pu.x, o.y + y as f64 * cell - pu.y);
    let (x1, y1) = (x0 + cell, y0 + cell);
    // The cell's clockwise-most and counter-clockwise-most corners, by which side of `pu`
    // it lies (it is hot: this picks what comparing the four corners' cross products
    // would). A cell straddling the −x axis spans ±2 and is never called covered.
    let (lo, hi) = if x0 > 0.0 {
        if y0 > 0.0 {
            ((x1, y0), (x0, y1))
        } else if y1 < 0.0 {
            ((x0, y0), (x1, y1))
        } else {
            ((x0, y0), (x0, y1))
        }
    } else if x1 < 0.0 {
        if y0 > 0.0 {
            ((x1, y1), (x0, y0))
        } else if y1 < 0.0 {
            ((x0, y1), (x1, y0))
        } else {
            return false;
        }
    } else if y0 > 0.0 {
        ((x1, y0), (x0, y0))
    } else if y1 < 0.0 {
        ((x0, y1), (x1, y1))
    } else {
        return false; // holds pu
    };
    covered(
        dirs,
        angles::pseudo(Vector::new(lo.0, lo.1)),
        angles::pseudo(Vector::new(hi.0, hi.1)),
    )
}

/// Add to `out` the directions from `pu` whose ray leaves the box `[x0, x1, y0, y1]`
/// (holding `pu`) within distance `reach`, shrunk by a guard: beyond the box lies no
/// polygon.
fn exit_directions(pu: Point, [x0, x1, y0, y1]: [f64; 4], reach: f64, out: &mut Vec<(f64, f64)>) {
    if reach <= 0.0 {
        return;
    }
    // Per side: its distance and the rotation taking +x to its outward normal.
    type Turn = fn(f64, f64) -> Vector;
    let sides: [(f64, Turn); 4] = [
        (x1 - pu.x, |x, y| Vector::new(x, y)),
        (pu.x - x0, |x, y| Vector::new(-x, -y)),
        (y1 - pu.y, |x, y| Vector::new(-y, x)),
        (pu.y - y0, |x, y| Vector::new(y, -x)),
    ];
    for (gap, turn) in sides {
        if gap < reach {
            let g = gap.max(0.0);
            let h = (reach * reach - g * g).sqrt();
            let (lo, hi) = (angles::pseudo(turn(g, -h)), angles::pseudo(turn(g, h)));
            let shrink = 1e-6;
            let width = if lo <= hi {
                hi - lo
            } else {
                hi - lo + 2.0 * angles::HALF_TURN
            };
            if width > 2.0 * shrink {
                angles::push(out, angles::wrap(lo + shrink), angles::wrap(hi - shrink));
            }
        }
    }
}
