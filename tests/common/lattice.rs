//! An exact oracle for scenes on a lattice where obstacles, the world box and the ends
//! touch (issue 28), written without `turnpath::stages`: it builds the blocked region
//! itself, in integer arithmetic.
//!
//! The rule it checks (README, "Touching"): the blocked region is the closure of every
//! obstacle's inside (nonzero winding of its outer ring, less its holes), and in a bounded
//! scene of everything outside the world box. A path is a limit of paths through the free
//! (open) rest: it may run along the region's outline and touch it, never pass through
//! the region's inside (an edge two obstacles share is inside) nor through a pinch point
//! from one free sector into another. An end is refused when every direction from it is
//! blocked (on a shared edge, say); one on the outline is on it.
//!
//! Locally the region is decided by symbolic perturbation: "just off `x` in direction `w`"
//! is `x + εw + ε²w⊥`, whose winding numbers and box sides are exact signs of integers.
//! A segment is a path when, at each point where it meets an edge and at the middle of
//! each piece between such points, one of its two sides is free (the open half-disk on
//! that side holds no edge and is off the region). The shortest length is Dijkstra over
//! the segments between the ends, the obstacles' vertices and their edges' crossings. An
//! end at a pinch point stands in one free sector there, by the planner's rule (the
//! widest; see `pinch_sector`).

#![allow(dead_code)]

use std::cmp::Ordering;

/// A rational point (x / d, y / d), d > 0.
#[derive(Debug, Clone, Copy)]
pub struct Q {
    pub x: i128,
    pub y: i128,
    pub d: i128,
}

impl Q {
    pub fn int(x: i64, y: i64) -> Q {
        Q {
            x: x as i128,
            y: y as i128,
            d: 1,
        }
    }
    fn f(self) -> (f64, f64) {
        (self.x as f64 / self.d as f64, self.y as f64 / self.d as f64)
    }
}

impl PartialEq for Q {
    fn eq(&self, o: &Q) -> bool {
        self.x * o.d == o.x * self.d && self.y * o.d == o.y * self.d
    }
}

/// `b − a` as an integer vector (scaled by a positive factor: only directions matter).
fn dir(a: Q, b: Q) -> (i128, i128) {
    (b.x * a.d - a.x * b.d, b.y * a.d - a.y * b.d)
}

fn cross(u: (i128, i128), v: (i128, i128)) -> i128 {
    u.0 * v.1 - u.1 * v.0
}

fn orient(a: Q, b: Q, c: Q) -> i128 {
    cross(dir(a, b), dir(a, c)).signum()
}

fn on_closed_segment(p: Q, a: Q, b: Q) -> bool {
    orient(a, b, p) == 0 && {
        let (u, v) = (dir(p, a), dir(p, b));
        u.0 * v.0 + u.1 * v.1 <= 0
    }
}

fn reduce(x: i128, y: i128, d: i128) -> Q {
    fn gcd(a: i128, b: i128) -> i128 {
        if b == 0 {
            a.abs()
        } else {
            gcd(b, a % b)
        }
    }
    let g = gcd(gcd(x, y), d).max(1) * d.signum();
    Q {
        x: x / g,
        y: y / g,
        d: d / g,
    }
}

/// The crossing point of segments' lines, computed plainly over a common denominator.
fn crossing(a: Q, b: Q, c: Q, d: Q) -> Q {
    let m = a.d * b.d * c.d * d.d;
    let p = |q: Q| (q.x * (m / q.d), q.y * (m / q.d)); // all over m
    let (a, b, c, d) = (p(a), p(b), p(c), p(d));
    let r = (b.0 - a.0, b.1 - a.1);
    let s = (d.0 - c.0, d.1 - c.1);
    let den = cross(r, s);
    let t = cross((c.0 - a.0, c.1 - a.1), s);
    // a + r·t/den, over m.
    reduce(a.0 * den + r.0 * t, a.1 * den + r.1 * t, m * den)
}

/// An obstacle: its outer ring and its holes (free rooms), lattice points.
#[derive(Debug, Clone)]
pub struct Obstacle {
    pub outer: Vec<Q>,
    pub holes: Vec<Vec<Q>>,
}

/// A scene for the oracle: obstacles, and for a bounded scene the box [0, w] × [0, h].
#[derive(Debug, Clone)]
pub struct World {
    pub obstacles: Vec<Obstacle>,
    pub bounded: Option<(i64, i64)>,
}

/// Directions by angle from the positive x axis, counter-clockwise.
fn angle_cmp(a: &(i128, i128), b: &(i128, i128)) -> Ordering {
    let half = |r: &(i128, i128)| r.1 < 0 || (r.1 == 0 && r.0 < 0);
    match (half(a), half(b)) {
        (false, true) => Ordering::Less,
        (true, false) => Ordering::Greater,
        _ => 0.cmp(&cross(*a, *b)),
    }
}

/// First non-zero sign of a lexicographic sequence.
fn lex(s: [i128; 3]) -> i128 {
    s.into_iter()
        .map(i128::signum)
        .find(|&v| v != 0)
        .unwrap_or(0)
}

/// Winding number of `ring` around x + εw + ε²w⊥.
fn winding_off(ring: &[Q], x: Q, w: (i128, i128)) -> i32 {
    let wp = (-w.1, w.0);
    let n = ring.len();
    let mut wn = 0;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        // sign(q.y − p.y) for a vertex p.
        let above = |p: Q| lex([dir(p, x).1, w.1, wp.1]);
        let e = dir(a, b);
        let side = lex([cross(e, dir(a, x)), cross(e, w), cross(e, wp)]);
        if above(a) >= 0 {
            if above(b) < 0 && side > 0 {
                wn += 1;
            }
        } else if above(b) >= 0 && side < 0 {
            wn -= 1;
        }
    }
    wn
}

impl World {
    fn edges(&self) -> impl Iterator<Item = (Q, Q)> + '_ {
        self.obstacles
            .iter()
            .flat_map(|o| std::iter::once(&o.outer).chain(&o.holes))
            .flat_map(|r| (0..r.len()).map(move |i| (r[i], r[(i + 1) % r.len()])))
    }

    /// Whether x + εw (+ε²w⊥) is in the blocked region.
    fn blocked_off(&self, x: Q, w: (i128, i128)) -> bool {
        if let Some((bw, bh)) = self.bounded {
            let wp = (-w.1, w.0);
            let (bw, bh) = (bw as i128, bh as i128);
            if lex([x.x, w.0, wp.0]) < 0
                || lex([x.y, w.1, wp.1]) < 0
                || lex([bw * x.d - x.x, -w.0, -wp.0]) < 0
                || lex([bh * x.d - x.y, -w.1, -wp.1]) < 0
            {
                return true;
            }
        }
        self.obstacles.iter().any(|o| {
            winding_off(&o.outer, x, w) != 0 && !o.holes.iter().any(|h| winding_off(h, x, w) != 0)
        })
    }

    /// The directions of the edges (and box sides) leaving `x`.
    fn rays(&self, x: Q) -> Vec<(i128, i128)> {
        let mut out = Vec::new();
        let mut add = |a: Q, b: Q| {
            if on_closed_segment(x, a, b) {
                for e in [a, b] {
                    if e != x {
                        out.push(dir(x, e));
                    }
                }
            }
        };
        for (a, b) in self.edges() {
            add(a, b);
        }
        if let Some((w, h)) = self.bounded {
            let c = [Q::int(0, 0), Q::int(w, 0), Q::int(w, h), Q::int(0, h)];
            for i in 0..4 {
                add(c[i], c[(i + 1) % 4]);
            }
        }
        out
    }

    /// Whether the open half-disk at `x` left (`side` 1) or right (−1) of direction `d` is
    /// free: no edge leaves `x` into it and its middle direction is off the region.
    fn half_free(&self, x: Q, d: (i128, i128), side: i128) -> bool {
        let n = if side > 0 { (-d.1, d.0) } else { (d.1, -d.0) };
        !self.rays(x).iter().any(|&r| cross(d, r).signum() == side) && !self.blocked_off(x, n)
    }

    /// The rays leaving `x`, by angle, each direction once.
    fn sorted_rays(&self, x: Q) -> Vec<(i128, i128)> {
        let mut rays = self.rays(x);
        rays.sort_by(angle_cmp);
        rays.dedup_by(|a, b| cross(*a, *b) == 0 && a.0 * b.0 + a.1 * b.1 > 0);
        rays
    }

    /// Whether the sector from ray i to ray i + 1 (counter-clockwise) at `x` is free.
    fn gap_free(&self, x: Q, rays: &[(i128, i128)], i: usize) -> bool {
        let k = rays.len();
        if k == 0 {
            return !self.blocked_off(x, (1, 0));
        }
        let (r1, r2) = (rays[i], rays[(i + 1) % k]);
        let w = if k > 1 && cross(r1, r2) > 0 {
            (r1.0 + r2.0, r1.1 + r2.1)
        } else {
            (-r1.1, r1.0)
        };
        !self.blocked_off(x, w)
    }

    /// The free sector at `x` that direction `w` leaves into (a segment that is a path
    /// leaves into one; along a ray, the free one beside it).
    fn sector_of(&self, x: Q, rays: &[(i128, i128)], w: (i128, i128)) -> usize {
        let k = rays.len();
        if k == 0 {
            return 0;
        }
        // The last ray at or before w by angle (cyclically).
        let i = (0..k)
            .rev()
            .find(|&i| angle_cmp(&rays[i], &w) != Ordering::Greater)
            .unwrap_or(k - 1);
        let along = cross(rays[i], w) == 0 && rays[i].0 * w.0 + rays[i].1 * w.1 > 0;
        if along && !self.gap_free(x, rays, i) {
            (i + k - 1) % k
        } else {
            i
        }
    }

    /// Whether an end at `x` is refused: every direction from it is blocked. `None` when
    /// it stands where the free directions form more than one sector (a pinch point: see
    /// [`Self::pinch_sector`]).
    pub fn end_inside(&self, x: Q) -> Option<bool> {
        let rays = self.sorted_rays(x);
        let free = (0..rays.len().max(1))
            .filter(|&i| self.gap_free(x, &rays, i))
            .count();
        match free {
            0 => Some(true),
            1 => Some(false),
            _ => None,
        }
    }

    /// The free sector an end at `x` stands in when the free directions there form more
    /// than one (a pinch point), as an index into [`Self::sorted_rays`]'s gaps: the planner's
    /// rule (README, "Touching"), the widest, of equal ones the one whose first ray comes
    /// first counter-clockwise from +x (the rays' own order). `None`: at most one sector.
    fn pinch_sector(&self, x: Q) -> Option<usize> {
        let rays = self.sorted_rays(x);
        let k = rays.len();
        let free: Vec<usize> = (0..k).filter(|&i| self.gap_free(x, &rays, i)).collect();
        if free.len() < 2 {
            return None;
        }
        // A gap's width class ((0, π), π, (π, 2π), a full turn) and its dot and cross.
        let width = |i: usize| {
            let (u, v) = (rays[i], rays[(i + 1) % k]);
            let (d, c) = (u.0 * v.0 + u.1 * v.1, cross(u, v));
            let class = match c.signum() {
                1 => 0,
                -1 => 2,
                _ if d > 0 => 3,
                _ => 1,
            };
            (class, d, c)
        };
        // Within a class the cotangent d / c falls as the width grows.
        let wider = |i: usize, j: usize| {
            let ((ki, di, ci), (kj, dj, cj)) = (width(i), width(j));
            if ki != kj || ki % 2 == 1 {
                ki > kj
            } else {
                dj * ci - di * cj > 0
            }
        };
        free.into_iter()
            .reduce(|best, i| if wider(i, best) { i } else { best })
    }

    /// Whether `x` is on a bounded scene's box or outside it.
    fn off_box_inside(&self, x: Q) -> bool {
        self.bounded.is_some_and(|(w, h)| {
            let (w, h) = (w as i128 * x.d, h as i128 * x.d);
            !(0 < x.x && x.x < w && 0 < x.y && x.y < h)
        })
    }

    /// Whether the segment u v is a path (module doc).
    pub fn segment_free(&self, u: Q, v: Q) -> bool {
        if u == v {
            return true;
        }
        let d = dir(u, v);
        let mut pts: Vec<Q> = vec![u, v];
        for (a, b) in self.edges() {
            let (oa, ob) = (orient(u, v, a), orient(u, v, b));
            let (oc, od) = (orient(a, b, u), orient(a, b, v));
            if oa * ob < 0 && oc * od < 0 {
                pts.push(crossing(u, v, a, b));
            }
            for e in [a, b] {
                if on_closed_segment(e, u, v) {
                    pts.push(e);
                }
            }
        }
        // Along u v: by the projection onto d.
        let key = |p: &Q| {
            let r = dir(u, *p); // scaled by u.d·p.d
            (r.0 * d.0 + r.1 * d.1, u.d * p.d)
        };
        pts.sort_by(|p, q| {
            let ((a, da), (b, db)) = (key(p), key(q));
            (a * db).cmp(&(b * da))
        });
        pts.dedup();
        let ok = |x: Q| self.half_free(x, d, 1) || self.half_free(x, d, -1);
        let inner = pts.len() - 1;
        (1..inner).all(|i| ok(pts[i]))
            && pts.windows(2).all(|w| {
                let (p, q) = (w[0], w[1]);
                ok(reduce(
                    p.x * q.d + q.x * p.d,
                    p.y * q.d + q.y * p.d,
                    2 * p.d * q.d,
                ))
            })
    }

    /// The shortest path length from `s` to `g`, `None` when there is none; `Err(())` when
    /// an end stands at a pinch point that the box makes or meets (not modelled).
    pub fn shortest(&self, s: Q, g: Q) -> Result<Option<f64>, ()> {
        // (The planner picks a pinch end's sector among the obstacles' own, the box aside:
        // strictly inside the box, where no box side passes, the rays are the same.)
        let unboxed = World {
            obstacles: self.obstacles.clone(),
            bounded: None,
        };
        let mut sector = [None, None];
        for (e, at) in [s, g].into_iter().zip(&mut sector) {
            if unboxed.end_inside(e).is_none() {
                if self.off_box_inside(e) {
                    return Err(());
                }
                *at = self.pinch_sector(e);
                continue;
            }
            match self.end_inside(e) {
                None => return Err(()),
                Some(true) => return Ok(None),
                Some(false) => {}
            }
        }
        if s == g {
            return Ok(Some(0.0));
        }
        let mut nodes: Vec<Q> = vec![s];
        let edges: Vec<(Q, Q)> = self.edges().collect();
        for &(a, _) in &edges {
            nodes.push(a);
        }
        for i in 0..edges.len() {
            for j in i + 1..edges.len() {
                let ((a, b), (c, d)) = (edges[i], edges[j]);
                let (oa, ob) = (orient(a, b, c), orient(a, b, d));
                let (oc, od) = (orient(c, d, a), orient(c, d, b));
                if oa * ob < 0 && oc * od < 0 {
                    nodes.push(crossing(a, b, c, d));
                }
            }
        }
        nodes.push(g);
        let mut uniq: Vec<Q> = Vec::new();
        for q in nodes {
            if !uniq.contains(&q) || q == g {
                uniq.push(q);
            }
        }
        let nodes = uniq;
        let k = nodes.len();
        let len = |a: Q, b: Q| {
            let ((ax, ay), (bx, by)) = (a.f(), b.f());
            (bx - ax).hypot(by - ay)
        };
        // A path that bends at a node stays in one free sector there (no passing through
        // a pinch point at a corner either): Dijkstra over (node, sector).
        let rays: Vec<Vec<(i128, i128)>> = nodes.iter().map(|&x| self.sorted_rays(x)).collect();
        let slots: Vec<usize> = rays.iter().map(|r| r.len().max(1)).collect();
        let base: Vec<usize> = slots
            .iter()
            .scan(0, |acc, &n| {
                let b = *acc;
                *acc += n;
                Some(b)
            })
            .collect();
        let total = base[k - 1] + slots[k - 1];
        let mut free: std::collections::HashMap<(usize, usize), bool> = Default::default();
        let mut dist = vec![f64::INFINITY; total];
        let mut done = vec![false; total];
        // The start's one free sector (at a pinch, the rule's).
        let s0 = sector[0].unwrap_or_else(|| {
            (0..slots[0])
                .find(|&i| self.gap_free(s, &rays[0], i))
                .unwrap_or(0)
        });
        dist[base[0] + s0] = 0.0;
        let node_of = |st: usize| (0..k).rev().find(|&n| base[n] <= st).unwrap_or(0);
        loop {
            let Some(st) = (0..total)
                .filter(|&i| !done[i] && dist[i].is_finite())
                .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))
            else {
                return Ok(None);
            };
            let u = node_of(st);
            // (At a pinch the goal is reached in the rule's sector only.)
            if u == k - 1 && sector[1].is_none_or(|g0| st - base[u] == g0) {
                return Ok(Some(dist[st]));
            }
            done[st] = true;
            for v in 0..k {
                if v == u || nodes[u] == nodes[v] {
                    continue;
                }
                let ok = *free
                    .entry((u.min(v), u.max(v)))
                    .or_insert_with(|| self.segment_free(nodes[u], nodes[v]));
                if !ok
                    || self.sector_of(nodes[u], &rays[u], dir(nodes[u], nodes[v])) != st - base[u]
                {
                    continue;
                }
                let sv = base[v] + self.sector_of(nodes[v], &rays[v], dir(nodes[v], nodes[u]));
                let dv = dist[st] + len(nodes[u], nodes[v]);
                if !done[sv] && dv < dist[sv] {
                    dist[sv] = dv;
                }
            }
        }
    }
}
