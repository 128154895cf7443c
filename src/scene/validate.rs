//! Scene checks: rings, holes, units and the numeric ranges, shared by the JSON reader,
//! the share-link decoder and scenes built in code. Coordinates are in the pixel-area
//! frame (pixel i covers [i, i+1]).

use super::*;

impl Scene {
    /// Check a scene built in code (e.g. from the front end's drag frames) as
    /// [`Scene::from_json`] would.
    pub fn validate(&self) -> Result<(), Error> {
        self.check_ends()?;
        for (i, poly) in self.obstacles.iter().enumerate() {
            validate_obstacle(&poly.exterior, i)?;
        }
        for (i, poly) in self.obstacles.iter().enumerate() {
            validate_holes(poly, i)?;
        }
        if let Some(m) = self.margin {
            if !m.is_finite() || m < 0.0 {
                return Err(bad("margin", "must be a finite number ≥ 0"));
            }
        }
        if let Some(v) = &self.vehicle {
            v.validate()?;
        }
        if let Some(u) = &self.units {
            validate_units(u)?;
        }
        self.check_ranges()
    }

    /// The numeric contract ([`crate::limits`]): every coordinate, the margin (given or
    /// derived from the vehicle and scale) and the scale in range; errors name the field.
    pub fn check_ranges(&self) -> Result<(), Error> {
        use crate::limits::{check_coordinate, check_margin, check_scale};
        // The ends first: a scene without a width takes it from them, and the field the
        // user wrote is the one to name.
        for (name, p) in [("start", self.start), ("goal", self.goal)] {
            check_coordinate(p.x, &format!("{name}[0]"))?;
            check_coordinate(p.y, &format!("{name}[1]"))?;
        }
        check_coordinate(self.width, "width")?;
        check_coordinate(self.height, "height")?;
        for i in 0..self.obstacles.len() {
            self.check_obstacle_range(i)?;
        }
        if let Some(m) = self.margin {
            check_margin(m, "margin")?;
        }
        if let Some(s) = self.scale_m_per_px {
            check_scale(s, "scale_m_per_px")?;
        }
        if let Some(k) = self.px_per_unit {
            crate::limits::in_range(
                k,
                MIN_PX_PER_UNIT,
                MAX_PX_PER_UNIT,
                "px per unit",
                "px_per_unit",
            )?;
        }
        if let Some(b) = self.known {
            for (j, v) in b.iter().enumerate() {
                check_coordinate(*v, &format!("known[{j}]"))?;
            }
            if b[0] > b[2] || b[1] > b[3] {
                return Err(Error::BadScene {
                    field: "known".into(),
                    message: "the box's corners are swapped (x0 ≤ x1 and y0 ≤ y1)".into(),
                });
            }
        }
        if self.margin.is_none() && self.vehicle.is_some() && self.scale_m_per_px.is_some() {
            // The band L_min / scale that the planner would use.
            check_margin(self.effective_margin(), "scale_m_per_px").map_err(|e| match e {
                Error::BadScene { field, message } => Error::BadScene {
                    field,
                    message: format!("with this vehicle the safety band L_min / scale: {message}"),
                },
                e => e,
            })?;
        }
        Ok(())
    }

    /// [`Scene::validate`] of a scene that passed it and then had its start, goal and
    /// the obstacles `changed` (indices) replaced, nothing else: only those are checked
    /// (a drag frame on a big map moves one obstacle of thousands), with the same errors.
    pub fn validate_changed(&self, changed: &[usize]) -> Result<(), Error> {
        self.check_ends()?;
        for &i in changed {
            validate_obstacle(&self.obstacles[i].exterior, i)?;
        }
        for &i in changed {
            validate_holes(&self.obstacles[i], i)?;
        }
        for &i in changed {
            self.check_obstacle_range(i)?;
        }
        Ok(())
    }

    /// The start and goal: finite and in range.
    fn check_ends(&self) -> Result<(), Error> {
        for (name, p) in [("start", self.start), ("goal", self.goal)] {
            if !p.x.is_finite() || !p.y.is_finite() {
                return Err(bad(name, "must be finite numbers"));
            }
        }
        for (name, p) in [("start", self.start), ("goal", self.goal)] {
            crate::limits::check_coordinate(p.x, &format!("{name}[0]"))?;
            crate::limits::check_coordinate(p.y, &format!("{name}[1]"))?;
        }
        Ok(())
    }

    /// Obstacle `i`'s outer ring's coordinates in range.
    fn check_obstacle_range(&self, i: usize) -> Result<(), Error> {
        for (j, p) in self.obstacles[i].exterior.iter().enumerate() {
            // The field is named only when it is out of range (a drag frame checks
            // every vertex: formatting each name cost more than the check).
            if !crate::limits::coordinate_in_range(p.x) {
                crate::limits::check_coordinate(p.x, &format!("obstacles[{i}][{j}][0]"))?;
            }
            if !crate::limits::coordinate_in_range(p.y) {
                crate::limits::check_coordinate(p.y, &format!("obstacles[{i}][{j}][1]"))?;
            }
        }
        Ok(())
    }
}

/// Check a `units` label: 1–[`MAX_UNITS_LABEL`] characters, none of them a control (the
/// JSON reader and the share-link decoder both ask this).
pub fn validate_units(s: &str) -> Result<(), Error> {
    let n = s.chars().count();
    if n == 0 || n > MAX_UNITS_LABEL || s.chars().any(char::is_control) {
        return Err(bad(
            "units",
            format!("must be 1 to {MAX_UNITS_LABEL} printable characters, not {s:?}"),
        ));
    }
    Ok(())
}

/// Distinct vertices of a polygon (consecutive repeats and a closing repeat do not count).
pub(super) fn distinct_vertices(poly: &[Point]) -> usize {
    // By x, then y (two stable passes of the one shared sort), then equal neighbours
    // dropped: -0 and 0 are one coordinate, as the obstacle stage reads them.
    let mut pts: Vec<Point> = poly.to_vec();
    crate::geom::sort_by_f64_key(&mut pts, |p| p.y + 0.0);
    crate::geom::sort_by_f64_key(&mut pts, |p| p.x + 0.0);
    pts.dedup_by(|a, b| {
        (a.x + 0.0).to_bits() == (b.x + 0.0).to_bits()
            && (a.y + 0.0).to_bits() == (b.y + 0.0).to_bits()
    });
    pts.len()
}

/// Check one obstacle polygon given as points; `index` names it in errors.
pub fn validate_obstacle(poly: &[Point], index: usize) -> Result<(), Error> {
    // The field's name is written only for an error (a drag frame checks every obstacle).
    if ring_is_fine(poly) {
        return Ok(());
    }
    validate_ring(poly, &format!("obstacles[{index}]"))
}

/// Whether [`validate_ring`] passes `poly`, found cheaply: finite coordinates in range
/// and three vertices not on one line (then three are distinct), mostly its first three.
fn ring_is_fine(poly: &[Point]) -> bool {
    use crate::limits::coordinate_in_range;
    poly.iter()
        .all(|p| coordinate_in_range(p.x) && coordinate_in_range(p.y))
        && !all_on_one_line(poly)
}

/// Check one ring given as points; `field` names it in errors.
pub(super) fn validate_ring(poly: &[Point], field: &str) -> Result<(), Error> {
    if let Some(k) = poly
        .iter()
        .position(|p| !p.x.is_finite() || !p.y.is_finite())
    {
        return Err(bad(format!("{field}[{k}]"), "must be finite numbers"));
    }
    // Ranges first: the area test below is only exact inside them.
    for (j, p) in poly.iter().enumerate() {
        if !crate::limits::coordinate_in_range(p.x) {
            crate::limits::check_coordinate(p.x, &format!("{field}[{j}][0]"))?;
        }
        if !crate::limits::coordinate_in_range(p.y) {
            crate::limits::check_coordinate(p.y, &format!("{field}[{j}][1]"))?;
        }
    }
    if !all_on_one_line(poly) {
        return Ok(()); // three vertices off one line: three distinct, and an area
    }
    if distinct_vertices(poly) < 3 {
        return Err(bad(field, "fewer than 3 distinct vertices"));
    }
    Err(bad(
        field,
        "has no area (every vertex is on one line): draw a wall as a thin polygon",
    ))
}

/// Check the holes of obstacle `index` (its exterior already checked): each ring valid,
/// strictly inside the exterior, and no two rings touching (exact predicates; a sweep
/// over the edges' boxes, so only nearby edge pairs are tested).
pub fn validate_holes(poly: &Polygon, index: usize) -> Result<(), Error> {
    use crate::geom::{on_boundary, segments_intersect, winding_number, Bbox};
    let (outer, holes) = (poly.exterior.as_slice(), poly.interiors.as_slice());
    let field = |j: usize| format!("obstacles[{index}].holes[{j}]");
    for (j, h) in holes.iter().enumerate() {
        validate_ring(h, &field(j))?;
    }
    // Every edge of every ring, tagged with its ring (0 = outer, j + 1 = hole j).
    let rings: Vec<&[Point]> = std::iter::once(outer)
        .chain(holes.iter().map(|h| h.as_slice()))
        .collect();
    let mut edges: Vec<(usize, Point, Point, Bbox)> = Vec::new();
    for (r, ring) in rings.iter().enumerate() {
        let n = ring.len();
        for i in 0..n {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            edges.push((r, a, b, Bbox::of(&[a, b])));
        }
    }
    let boxes: Vec<Bbox> = edges.iter().map(|e| e.3).collect();
    let mut found: Option<Error> = None;
    crate::geom::overlapping_pairs(&boxes, &mut |i, j| {
        let ((ri, a, b, _), (rj, c, d, _)) = (edges[i], edges[j]);
        // An outer ring that crosses itself: its rooms would be ambiguous (an obstacle
        // without holes may cross itself; it is read by the nonzero rule).
        if ri == 0
            && rj == 0
            && !holes.is_empty()
            && crate::geom::segments_cross_properly(a, b, c, d)
        {
            found = Some(bad(
                format!("obstacles[{index}]"),
                "crosses itself (the outer ring of an obstacle with holes is a simple polygon)",
            ));
        } else if ri != rj && segments_intersect(a, b, c, d) {
            let (lo, hi) = (ri.min(rj), ri.max(rj));
            found = Some(if lo == 0 {
                bad(
                    field(hi - 1),
                    "touches or crosses the outer ring (a hole lies strictly inside it)",
                )
            } else {
                bad(
                    field(hi - 1),
                    format!(
                        "touches or crosses holes[{}] (holes of one obstacle do not meet)",
                        lo - 1
                    ),
                )
            });
        }
        found.is_none()
    });
    if let Some(e) = found {
        return Err(e);
    }
    // No contacts: each ring is wholly inside or outside each other ring.
    let boxes: Vec<Bbox> = holes.iter().map(|h| Bbox::of(h)).collect();
    for (j, h) in holes.iter().enumerate() {
        let p = h[0];
        if on_boundary(p, outer) || winding_number(p, outer) == 0 {
            return Err(bad(field(j), "not strictly inside the outer ring"));
        }
        for (k, o) in holes.iter().enumerate() {
            if k != j && boxes[k].overlaps(&boxes[j]) && winding_number(p, o) != 0 {
                return Err(bad(
                    field(j),
                    format!("lies inside holes[{k}] (an island in a room is a separate obstacle)"),
                ));
            }
        }
    }
    Ok(())
}

/// Whether every vertex lies on one line (exact): such an obstacle has no interior, so
/// nothing could block a path crossing it; it is refused rather than silently ignored.
pub(super) fn all_on_one_line(poly: &[Point]) -> bool {
    use crate::geom::{orient, Orientation};
    let Some(&a) = poly.first() else { return true };
    let Some(&b) = poly.iter().find(|&&q| q != a) else {
        return true;
    };
    poly.iter()
        .all(|&q| orient(a, b, q) == Orientation::Collinear)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::pt;

    fn square(x: f64, y: f64) -> Vec<Point> {
        vec![
            pt(x, y),
            pt(x + 2.0, y),
            pt(x + 2.0, y + 2.0),
            pt(x, y + 2.0),
        ]
    }

    #[test]
    fn a_changed_obstacle_alone_is_checked_with_the_whole_checks_errors() {
        // Three obstacles, the middle one a room (a hole); each edit of it (and of the
        // ends) is refused by the narrow check exactly when, and with the error that,
        // the whole one gives.
        let mut room = Polygon::from(vec![
            pt(10.0, 0.0),
            pt(20.0, 0.0),
            pt(20.0, 10.0),
            pt(10.0, 10.0),
        ]);
        room.interiors.push(square(12.0, 2.0));
        let scene = Scene::new(
            pt(0.0, 30.0),
            pt(30.0, 30.0),
            vec![
                Polygon::from(square(0.0, 0.0)),
                room,
                Polygon::from(square(25.0, 0.0)),
            ],
        );
        assert_eq!(scene.validate_changed(&[0, 1, 2]), scene.validate());
        let far = 2.0 * crate::limits::MAX_COORDINATE_PX;
        let edits: Vec<(Vec<Point>, Option<Point>)> = vec![
            (
                vec![pt(9.0, -1.0), pt(21.0, -1.0), pt(21.0, 11.0), pt(9.0, 11.0)],
                None,
            ),
            (vec![pt(10.0, 0.0), pt(f64::NAN, 0.0), pt(20.0, 10.0)], None),
            (vec![pt(10.0, 0.0), pt(far, 0.0), pt(20.0, 10.0)], None),
            (vec![pt(10.0, 0.0), pt(15.0, 0.0), pt(20.0, 0.0)], None),
            // The room's hole now touches the outer ring.
            (
                vec![pt(12.0, 0.0), pt(20.0, 0.0), pt(20.0, 10.0), pt(12.0, 10.0)],
                None,
            ),
            (
                vec![pt(10.0, 0.0), pt(20.0, 0.0), pt(20.0, 10.0), pt(10.0, 10.0)],
                Some(pt(f64::INFINITY, 1.0)),
            ),
            (
                vec![pt(10.0, 0.0), pt(20.0, 0.0), pt(20.0, 10.0), pt(10.0, 10.0)],
                Some(pt(far, 1.0)),
            ),
        ];
        let mut refused = 0;
        for (ring, start) in edits {
            let mut s = scene.clone();
            s.obstacles[1].exterior = ring;
            if let Some(p) = start {
                s.start = p;
            }
            let whole = s.validate();
            refused += usize::from(whole.is_err());
            assert_eq!(s.validate_changed(&[1]), whole);
        }
        assert_eq!(refused, 6, "the edits meant to be bad are");
    }
}
