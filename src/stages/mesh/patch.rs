//! Obstacle edits patch the navigation mesh ([`EditableMesh`]) instead of building it
//! again: the triangles round the rings an edit changed (the cavity) are triangulated
//! again with the new rings, and the rest of the triangulation is kept.
//!
//! Why the patched mesh answers as a fresh one: the cavity is every triangle whose
//! bounding box meets the box B of the changed rings, old and new. Those triangles cover
//! B with B inside (every triangle holding a point of B is one of them), so every changed
//! ring's corner and side lies inside the cavity and the cavity's outline is made of
//! sides no edit touched. Triangulating the cavity's vertices that are still ring
//! corners, with its outline, the rings' sides inside it and the new rings' sides as
//! walls, gives a constrained triangulation of the same vertices and walls a fresh build
//! triangulates. It need not be the Delaunay one: the interval search is exact on any
//! triangulation whose vertices are the region's corners. The cavity's windings follow
//! from the triangles outside its outline. Edits that reach the map's edge (where the
//! box's sides and the rounded crossings are walls), and those whose cavity is a large
//! part of the map, build the mesh again.

use super::{cdt, NavMesh, Tri, NONE};
use crate::geom::{signed_area2, Bbox, Point, Ring};
use std::collections::HashMap;

/// No winding found yet (and a dead slot's).
const UNSET: i32 = i32::MIN;

/// What [`NavMesh::build`] made besides the mesh, kept by [`EditableMesh`].
pub(super) struct Built {
    pub(super) mesh: NavMesh,
    /// Each point's vertex (by its coordinates' bits).
    pub(super) index: super::VertexIndex,
    /// Each edge's winding step (see [`NavMesh::build`]).
    pub(super) delta: super::Steps,
    pub(super) cdt: cdt::Triangulation,
}

/// A navigation mesh that follows edits of its rings ([`EditableMesh::edit`]), answering
/// as [`NavMesh::build`] on the edited rings does. (After an edit, [`NavMesh::first`] is
/// [`NONE`] for the vertices the edit added.)
#[derive(Debug, Clone)]
pub struct EditableMesh {
    mesh: NavMesh,
    rings: Vec<Ring>,
    index: super::VertexIndex,
    /// Each wall's winding step, as a map an edit updates (made from `steps`, the
    /// build's sorted list, at the first edit).
    delta: HashMap<(u32, u32), i32>,
    steps: Option<super::Steps>,
    /// Per vertex, how many ring corners are at it.
    uses: Vec<u32>,
    /// The whole triangulation, free and blocked, slot by slot (a dead slot: `[NONE; 3]`),
    /// the neighbours across each edge (as [`cdt::Triangulation::across`]) and the windings.
    tris: Vec<Tri>,
    across: Vec<Tri>,
    wind: Vec<i32>,
    /// Dead slots.
    spare: Vec<u32>,
    /// Per vertex, a triangle having it ([`NONE`]: none, the vertex left the mesh).
    at: Vec<u32>,
    /// Per slot, the edit that last put it in a cavity.
    mark: Vec<u32>,
    stamp: u32,
    /// Per slot, its triangle in the mesh's free part ([`NONE`]: blocked, outside the
    /// box or dead), and per free triangle its slot: an edit renumbers only what it made.
    free: Vec<u32>,
    slot_of: Vec<u32>,
    /// Per corner of the free part, the edit that last redid its fan (`fan_stamp`).
    fan_seen: Vec<u32>,
    fan_stamp: u32,
    /// The rings the last edit took out and put in (see [`EditableMesh::last_edit_keeps`];
    /// `None`: no edit since the build).
    edited: Option<(Vec<Ring>, Vec<Ring>)>,
}

/// A cavity: its slots, and its outline's sides (a → b as the cavity's triangle has
/// them, counter-clockwise round the cavity) with the slot edge outside each.
struct Cavity {
    slots: Vec<u32>,
    outline: Vec<(u32, u32, u32)>,
}

impl EditableMesh {
    /// The mesh of `world` minus `rings` ([`NavMesh::build`]; `None` where that is).
    /// What only an edit needs (the windings, the vertices' uses) waits for the first
    /// edit, so that a first plan costs what a plain build does.
    pub fn new(rings: Vec<Ring>, world: Bbox) -> Option<EditableMesh> {
        let Built {
            mesh,
            index,
            delta,
            cdt,
        } = NavMesh::build_kept(&rings, world)?;
        Some(EditableMesh {
            mesh,
            rings,
            index,
            delta: HashMap::new(),
            steps: Some(delta),
            uses: Vec::new(),
            tris: cdt.tris,
            across: cdt.across,
            wind: Vec::new(),
            spare: Vec::new(),
            at: Vec::new(),
            mark: Vec::new(),
            stamp: 0,
            free: Vec::new(),
            slot_of: Vec::new(),
            fan_seen: Vec::new(),
            fan_stamp: 0,
            edited: None,
        })
    }

    /// The windings, uses and per-vertex triangles, once (see [`EditableMesh::new`]).
    fn prepare(&mut self) -> Option<()> {
        if !self.wind.is_empty() {
            return Some(());
        }
        if let Some(s) = self.steps.take() {
            let walls = s.edges.iter().zip(&s.step);
            self.delta = walls.map(|(&[a, b], &d)| ((a, b), d)).collect();
        }
        let (tris, across) = (&self.tris, &self.across);
        let n = tris.len();
        let mut wind = vec![UNSET; n];
        let seed = (0..n).find(|&t| across[t].contains(&NONE))?;
        wind[seed] = 0;
        if !flood(tris, across, &self.delta, &mut wind, vec![seed as u32]) {
            return None;
        }
        let mut uses = vec![0; self.mesh.points.len()];
        for p in self.rings.iter().filter(|r| counted(r)).flatten() {
            uses[*self.index.get(&key(*p))? as usize] += 1;
        }
        let mut at = vec![NONE; self.mesh.points.len()];
        for (t, tri) in tris.iter().enumerate() {
            for &v in tri {
                at[v as usize] = t as u32;
            }
        }
        // The build's free part is its free slots in order (`free_triangles`).
        let (mut free, mut slot_of) = (vec![NONE; n], Vec::new());
        for (s, f) in free.iter_mut().enumerate() {
            if self.is_free(s, &wind) {
                *f = slot_of.len() as u32;
                slot_of.push(s as u32);
            }
        }
        let same = slot_of.len() == self.mesh.tris.len()
            && (slot_of.iter().zip(&self.mesh.tris)).all(|(&s, t)| tris[s as usize] == *t);
        if !same {
            return None;
        }
        (self.wind, self.uses, self.at, self.mark) = (wind, uses, at, vec![0; n]);
        (self.free, self.slot_of) = (free, slot_of);
        Some(())
    }

    /// Whether slot `s` is in the free part (winding 0, in the box), by windings `wind`.
    fn is_free(&self, s: usize, wind: &[i32]) -> bool {
        let t = self.tris[s];
        wind[s] == 0
            && t[0] != NONE
            && (self.mesh.world).contains(centre(t.map(|v| self.mesh.points[v as usize])))
    }

    /// The mesh.
    pub fn mesh(&self) -> &NavMesh {
        &self.mesh
    }

    /// The box the mesh covers.
    pub fn world(&self) -> Bbox {
        self.mesh.world
    }

    /// Follow the rings to `rings` by patching the triangles round those that changed.
    /// `Err` gives `rings` back when the patch does not apply (an edit at the map's edge,
    /// a cavity of a large part of the map, no old ring changed, or walls that cross):
    /// then `self` is spent and the caller builds the mesh anew ([`EditableMesh::new`]),
    /// which also says whether the mesh applies at all.
    pub fn edit(&mut self, rings: Vec<Ring>) -> Result<(), Vec<Ring>> {
        let (removed, added) = changed(&self.rings, &rings);
        self.edited = Some((Vec::new(), Vec::new()));
        if removed.is_empty() && added.is_empty() {
            self.rings = rings;
            return Ok(());
        }
        // (The uses are counted on the rings before the edit.)
        if self.prepare().is_none() {
            return Err(rings);
        }
        let olds: Vec<Ring> = removed.iter().map(|&i| self.rings[i].clone()).collect();
        let news: Vec<Ring> = added.iter().map(|&i| rings[i].clone()).collect();
        self.rings = rings;
        if self.patch(&olds, &news) {
            self.edited = Some((olds, news));
            Ok(())
        } else {
            Err(std::mem::take(&mut self.rings))
        }
    }

    /// [`EditableMesh::edit`] given what changed: ring `i` is now `r` for each `(i, r)` of
    /// `changes` (the rest stay), so that an edit costs what it touches, not the ring
    /// list. False where `edit` gives `Err` (then `self` is spent), and for an index past
    /// the rings.
    pub fn edit_at(&mut self, changes: Vec<(usize, Ring)>) -> bool {
        self.edited = Some((Vec::new(), Vec::new()));
        if changes.iter().any(|(i, _)| *i >= self.rings.len()) {
            return false;
        }
        if changes.iter().all(|(i, r)| self.rings[*i] == *r) {
            return true;
        }
        // (The uses are counted on the rings before the edit.)
        if self.prepare().is_none() {
            return false;
        }
        let (mut olds, mut news) = (Vec::new(), Vec::new());
        for (i, r) in changes {
            if self.rings[i] != r {
                news.push(r.clone());
                olds.push(std::mem::replace(&mut self.rings[i], r));
            }
        }
        let patched = self.patch(&olds, &news);
        self.edited = Some((olds, news));
        patched
    }

    /// Whether the last edit ([`EditableMesh::edit`], [`EditableMesh::edit_at`]) left every
    /// way from `s` to `g` no longer than `length` as it was, so that a shortest path of
    /// that length between them before it is one still (an edit far from the path; see
    /// `leaves_ways` in patch_region.rs). False when unsure, and before any edit.
    pub fn last_edit_keeps(&self, s: Point, g: Point, length: f64) -> bool {
        (self.edited.as_ref())
            .is_some_and(|(olds, news)| region::leaves_ways([s, g], length, olds, news))
    }

    /// Patch the mesh for rings `olds` taken out and `news` put in (`self.rings` already
    /// the new list, [`EditableMesh::prepare`] done before it changed); false when the
    /// patch does not apply (see [`EditableMesh::edit`]).
    fn patch(&mut self, olds: &[Ring], news: &[Ring]) -> bool {
        if olds.is_empty() && news.is_empty() {
            return true;
        }
        let Region { moved, ends, seeds } = {
            let (o, n): (Vec<&Ring>, Vec<&Ring>) = (olds.iter().collect(), news.iter().collect());
            region(&o, &n)
        };
        let w = self.mesh.world;
        let within =
            |p: &Point| p.x >= w.min_x && p.x <= w.max_x && p.y >= w.min_y && p.y <= w.max_y;
        let inside = moved.iter().all(|&p| self.strictly_inside(p)) && ends.iter().all(within);
        // No seed: only rings added, none taken out or moved (a new obstacle in free
        // space). The cavity grows from the old rings' corners, so it would be empty and the
        // new ring's triangles would lie over free ones; build anew instead (found by the
        // drag proptest: a cell blocked under the start was planned as free floor).
        if moved.is_empty() || seeds.is_empty() || !inside || self.wind.is_empty() {
            return false;
        }
        let all: Vec<Point> = moved.into_iter().chain(ends).collect();
        let Some(cavity) = self.cavity(&seeds, Bbox::of(&all)) else {
            return false;
        };
        let done = (olds.iter().filter(|r| counted(r))).all(|r| self.count(r, -1).is_some());
        let added_ids: Option<Vec<Vec<u32>>> = (news.iter().filter(|r| counted(r)))
            .map(|r| self.count(r, 1))
            .collect();
        // The cavity's free triangles leave the free part (their numbers reused).
        let gone: Vec<u32> = (cavity.slots.iter())
            .map(|&s| std::mem::replace(&mut self.free[s as usize], NONE))
            .filter(|&f| f != NONE)
            .collect();
        let Some(ids) = added_ids.filter(|_| done) else {
            return false;
        };
        let Some(made) = self.fill(&cavity, &ids) else {
            return false;
        };
        self.refresh(gone, &made);
        true
    }

    fn strictly_inside(&self, p: Point) -> bool {
        let w = self.mesh.world;
        p.x > w.min_x && p.x < w.max_x && p.y > w.min_y && p.y < w.max_y
    }

    /// The live slots whose bounding boxes meet `b` (closed), by a flood across edges
    /// from the triangles at the `seeds` (old corners in `b`), and the cavity's outline;
    /// `None` when it is a large part of the map.
    fn cavity(&mut self, seeds: &[Point], b: Bbox) -> Option<Cavity> {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.mark.iter_mut().for_each(|m| *m = 0);
            self.stamp = 1;
        }
        let meets = |t: &Tri, points: &[Point]| {
            let c = Bbox::of(&t.map(|v| points[v as usize]));
            c.min_x <= b.max_x && c.max_x >= b.min_x && c.min_y <= b.max_y && c.max_y >= b.min_y
        };
        let mut slots = Vec::new();
        for &p in seeds {
            let t = *self
                .index
                .get(&key(p))
                .and_then(|&v| self.at.get(v as usize))?;
            if t != NONE && self.mark[t as usize] != self.stamp {
                self.mark[t as usize] = self.stamp;
                slots.push(t);
            }
        }
        let mut k = 0;
        while k < slots.len() {
            let t = slots[k] as usize;
            k += 1;
            for x in self.across[t] {
                let u = x as usize / 3;
                if x != NONE
                    && self.mark[u] != self.stamp
                    && meets(&self.tris[u], &self.mesh.points)
                {
                    self.mark[u] = self.stamp;
                    slots.push(u as u32);
                }
            }
        }
        if slots.len() > (self.tris.len() / 4).max(256) {
            return None;
        }
        let mut outline = Vec::new();
        for &t in &slots {
            let t = t as usize;
            for i in 0..3 {
                let x = self.across[t][i];
                if x == NONE || self.mark[x as usize / 3] != self.stamp {
                    // (`NONE`: the outer box's edge, outside which the winding is 0.)
                    outline.push((self.tris[t][i], self.tris[t][(i + 1) % 3], x));
                }
            }
        }
        Some(Cavity { slots, outline })
    }

    /// Take ring `r`'s corners and sides in (`sign` 1) or out (-1) of the vertices' uses
    /// and the edges' winding steps; its vertices (`None`: a corner taken out that was
    /// never in).
    fn count(&mut self, r: &Ring, sign: i32) -> Option<Vec<u32>> {
        let mut ids = Vec::with_capacity(r.len());
        for &p in r {
            let v = match self.index.get(&key(p)) {
                Some(&v) => v,
                None if sign > 0 => {
                    let v = self.mesh.points.len() as u32;
                    self.index.insert(key(p), v);
                    self.mesh.points.push(p);
                    self.mesh.first.push(NONE);
                    self.uses.push(0);
                    self.at.push(NONE);
                    v
                }
                None => return None,
            };
            let u = &mut self.uses[v as usize];
            *u = u.checked_add_signed(sign)?;
            ids.push(v);
        }
        for k in 0..ids.len() {
            let (a, b) = (ids[k], ids[(k + 1) % ids.len()]);
            if a == b {
                continue;
            }
            let e = (a.min(b), a.max(b));
            let d = self.delta.entry(e).or_insert(0);
            *d += if a < b { sign } else { -sign };
            if *d == 0 {
                self.delta.remove(&e);
            }
        }
        Some(ids)
    }

    /// Triangulate the cavity again (its vertices still in use, the new rings' corners;
    /// its outline, the walls inside it and the new rings' sides as walls), windings from
    /// outside its outline, into its slots (and spare or new ones).
    fn fill(&mut self, cavity: &Cavity, added: &[Vec<u32>]) -> Option<Vec<u32>> {
        // The local vertices: four corners of a box round them first, then the rest.
        let mut local: HashMap<u32, u32> = HashMap::new();
        let mut glob: Vec<u32> = (1..=4).map(|k| NONE - k).collect();
        let mut keep = |v: u32, glob: &mut Vec<u32>| {
            local.entry(v).or_insert_with(|| {
                glob.push(v);
                glob.len() as u32 - 1
            });
        };
        for &(a, _, _) in &cavity.outline {
            keep(a, &mut glob);
        }
        // A vertex stays while a ring has it, or on or past the box's edge (the boxes'
        // corners, the crossings: no edit moves those).
        for &t in &cavity.slots {
            for v in self.tris[t as usize] {
                if self.uses[v as usize] > 0 || !self.strictly_inside(self.mesh.points[v as usize])
                {
                    keep(v, &mut glob);
                }
            }
        }
        // (The new rings' other corners are the cavity's or lie outside it, unchanged.)
        for &v in added.iter().flatten() {
            if self.at[v as usize] == NONE {
                keep(v, &mut glob);
            }
        }
        let mut walls: Vec<[usize; 2]> = Vec::new();
        // (A side with a corner outside the cavity is an unchanged one outside it: every
        // side through the cavity is a side of its triangles or of its outline.)
        let mut wall = |a: u32, b: u32, local: &HashMap<u32, u32>| {
            if let (Some(&x), Some(&y)) = (local.get(&a), local.get(&b)) {
                let (x, y) = (x as usize, y as usize);
                walls.push([x.min(y), x.max(y)]);
            }
        };
        for &(a, b, _) in &cavity.outline {
            wall(a, b, &local);
        }
        let inner = cavity.slots.iter().flat_map(|&t| {
            let t = self.tris[t as usize];
            (0..3).map(move |i| (t[i], t[(i + 1) % 3]))
        });
        let ring_sides = added
            .iter()
            .flat_map(|ids| (0..ids.len()).map(move |k| (ids[k], ids[(k + 1) % ids.len()])));
        let w = self.mesh.world;
        let points = &self.mesh.points;
        // The box's sides (cut at every vertex on them) are walls; no edit reaches them.
        let on_side = |a: u32, b: u32| {
            let (p, q) = (points[a as usize], points[b as usize]);
            let along = |u: f64, v: f64, lo: f64, hi: f64| u >= lo && u <= hi && v >= lo && v <= hi;
            ((p.y == w.min_y && q.y == w.min_y) || (p.y == w.max_y && q.y == w.max_y))
                && along(p.x, q.x, w.min_x, w.max_x)
                || ((p.x == w.min_x && q.x == w.min_x) || (p.x == w.max_x && q.x == w.max_x))
                    && along(p.y, q.y, w.min_y, w.max_y)
        };
        for (a, b) in inner.chain(ring_sides) {
            if a != b && (self.delta.contains_key(&(a.min(b), a.max(b))) || on_side(a, b)) {
                wall(a, b, &local);
            }
        }
        crate::geom::sort_by_f64_key(&mut walls, |w| w[1] as f64);
        crate::geom::sort_by_f64_key(&mut walls, |w| w[0] as f64);
        walls.dedup();
        let inner_pts: Vec<Point> = glob[4..]
            .iter()
            .map(|&v| self.mesh.points[v as usize])
            .collect();
        let b = Bbox::of(&inner_pts);
        let pad = 1.0 + (b.max_x - b.min_x).max(b.max_y - b.min_y);
        let mut pts = super::corners(Bbox {
            min_x: b.min_x - pad,
            min_y: b.min_y - pad,
            max_x: b.max_x + pad,
            max_y: b.max_y + pad,
        })
        .to_vec();
        pts.extend(inner_pts);
        let cdt::Triangulation { tris, mut across } = cdt::triangulate(&pts, &walls)?;
        let tris: Vec<Tri> = tris.iter().map(|t| t.map(|v| glob[v as usize])).collect();
        self.place(cavity, &tris, &mut across)
    }

    /// Put the cavity's new triangles (`tris` in global vertex ids, the box's corners
    /// past every vertex; `across` local) in place: the ones inside the outline, found
    /// by a flood from it, windings from outside it; the slots they went to.
    fn place(&mut self, cavity: &Cavity, tris: &[Tri], across: &mut [Tri]) -> Option<Vec<u32>> {
        // Each edge's corner `3 t + i`, as an i32: the map's type is then the winding
        // steps' (one copy of the hash table's code in the wasm).
        let mut by_edge: HashMap<(u32, u32), i32> = HashMap::new();
        for (t, tri) in tris.iter().enumerate() {
            for i in 0..3 {
                by_edge.insert((tri[i], tri[(i + 1) % 3]), (3 * t + i) as i32);
            }
        }
        let mut wind = vec![UNSET; tris.len()];
        let mut links = Vec::with_capacity(cavity.outline.len());
        let mut seeds = Vec::new();
        for &(a, b, x) in &cavity.outline {
            let (t, i) = by_edge
                .get(&(a, b))
                .map(|&c| (c as u32 / 3, c as usize % 3))?;
            // Outside, edge x runs b → a.
            let w = match x {
                NONE => 0,
                x => self.wind[x as usize / 3] - step(&self.delta, b, a),
            };
            if wind[t as usize] == UNSET {
                wind[t as usize] = w;
                seeds.push(t);
            } else if wind[t as usize] != w {
                return None;
            }
            across[t as usize][i] = NONE;
            links.push((t, i, x));
        }
        if !flood(tris, across, &self.delta, &mut wind, seeds) {
            return None;
        }
        let kept: Vec<usize> = (0..tris.len()).filter(|&t| wind[t] != UNSET).collect();
        if kept.iter().any(|&t| tris[t].iter().any(|&v| v >= NONE - 4)) {
            return None;
        }
        // Slots: the cavity's, then spare ones, then new ones; the cavity's left over die.
        let mut slot = vec![NONE; tris.len()];
        let mut free = cavity.slots.iter().rev().copied().collect::<Vec<u32>>();
        for &t in &kept {
            slot[t] = free.pop().or_else(|| self.spare.pop()).unwrap_or_else(|| {
                self.tris.push([NONE; 3]);
                self.across.push([NONE; 3]);
                self.wind.push(UNSET);
                self.mark.push(0);
                self.free.push(NONE);
                self.tris.len() as u32 - 1
            });
        }
        for s in free {
            let s = s as usize;
            (self.tris[s], self.across[s], self.wind[s]) = ([NONE; 3], [NONE; 3], UNSET);
            self.spare.push(s as u32);
        }
        for &t in &cavity.slots {
            for v in self.tris[t as usize] {
                if v != NONE {
                    self.at[v as usize] = NONE;
                }
            }
        }
        for &t in &kept {
            let s = slot[t] as usize;
            self.tris[s] = tris[t];
            self.wind[s] = wind[t];
            self.across[s] = across[t].map(|x| {
                if x == NONE {
                    NONE
                } else {
                    3 * slot[x as usize / 3] + x % 3
                }
            });
            for v in tris[t] {
                self.at[v as usize] = s as u32;
            }
        }
        for (t, i, x) in links {
            let s = slot[t as usize];
            self.across[s as usize][i] = x;
            if x != NONE {
                self.across[x as usize / 3][x as usize % 3] = 3 * s + i as u32;
            }
        }
        Some(kept.iter().map(|&t| slot[t]).collect())
    }

    /// The mesh's free part after a patch: the cavity's free triangles (numbers `gone`)
    /// out, the free ones of the slots `made` in (in the gone numbers first, the last
    /// triangles moved down into those left over), and the adjacency, fans, locator and
    /// convex faces redone round them only.
    fn refresh(&mut self, mut gone: Vec<u32>, made: &[u32]) {
        // The faces holding a gone triangle go; their other triangles (by slot: their
        // numbers may move below) are merged again with the made ones at the end.
        let mut faces = std::mem::take(&mut self.mesh.faces);
        let held = faces.drop_holding(&self.mesh, &gone);
        for &f in &gone {
            self.slot_of[f as usize] = NONE;
        }
        let orphans: Vec<u32> = (held.iter())
            .map(|&t| self.slot_of[t as usize])
            .filter(|&s| s != NONE)
            .collect();
        // The slots whose free number is new (made free ones, moved ones).
        let mut renumbered = Vec::new();
        // Descending, so `pop` takes the least (up, then reversed: a sort closure would be
        // one more copy of the whole sort in the wasm).
        gone.sort_unstable();
        gone.reverse();
        for &s in made {
            if !self.is_free(s as usize, &self.wind) {
                continue;
            }
            let f = gone.pop().unwrap_or_else(|| {
                let m = &mut self.mesh;
                m.tris.push([NONE; 3]);
                m.adj.push([NONE; 3]);
                m.sector.extend([NONE; 3]);
                m.open.extend([false; 3]);
                faces.push_tri();
                self.slot_of.push(NONE);
                m.tris.len() as u32 - 1
            });
            self.mesh.tris[f as usize] = self.tris[s as usize];
            (self.slot_of[f as usize], self.free[s as usize]) = (s, f);
            renumbered.push(s);
        }
        // Numbers left over: the last free triangles move down into them.
        gone.reverse();
        for h in gone {
            while self.slot_of.last() == Some(&NONE) {
                self.pop_free(&mut faces);
            }
            let last = self.slot_of.len() as u32;
            if h >= last {
                continue;
            }
            let last = last - 1;
            let s = self.slot_of[last as usize];
            self.mesh.tris[h as usize] = self.mesh.tris[last as usize];
            faces.move_tri(last, h);
            (self.slot_of[h as usize], self.free[s as usize]) = (s, h);
            self.pop_free(&mut faces);
            renumbered.push(s);
        }
        while self.slot_of.last() == Some(&NONE) {
            self.pop_free(&mut faces);
        }
        // Adjacency both ways across every edge of the slots made or renumbered.
        let (free, across) = (&self.free, &self.across);
        let adj = &mut self.mesh.adj;
        let mut seeds: Vec<u32> = Vec::new();
        for &s in made.iter().chain(&renumbered) {
            let f = free[s as usize];
            for i in 0..3 {
                let x = across[s as usize][i];
                let u = if x == NONE {
                    NONE
                } else {
                    free[x as usize / 3]
                };
                if f != NONE {
                    adj[f as usize][i] = if u == NONE { NONE } else { 3 * u + x % 3 };
                    seeds.push(3 * f + i as u32);
                }
                if u != NONE {
                    let j = x % 3;
                    adj[u as usize][j as usize] = if f == NONE { NONE } else { 3 * f + i as u32 };
                    // (A fan outside the cavity may have been cut at this edge.)
                    seeds.extend([3 * u + j, 3 * u + (j + 1) % 3]);
                }
            }
        }
        // The fans through the corners whose triangle or neighbours changed, each once
        // (a corner is done when a fan before took it in: `fan_seen` holds this edit's
        // stamp); `refanned` lists every corner of them.
        seeds.sort_unstable();
        seeds.dedup();
        let m = &mut self.mesh;
        self.fan_seen.resize(m.sector.len(), 0);
        self.fan_stamp = self.fan_stamp.wrapping_add(1);
        if self.fan_stamp == 0 {
            self.fan_seen.fill(0);
            self.fan_stamp = 1;
        }
        let (mut fan, mut refanned) = (Vec::new(), Vec::new());
        for c in seeds {
            if self.fan_seen[c as usize] != self.fan_stamp {
                super::fan_of(&m.adj, c, &mut fan, &mut m.sector, &mut m.open);
                for &k in &fan {
                    self.fan_seen[k as usize] = self.fan_stamp;
                }
                refanned.extend_from_slice(&fan);
            }
        }
        for &s in &renumbered {
            let f = self.free[s as usize];
            m.grid.add(&m.points, &m.tris, f);
        }
        // The convex faces round the cavity merged again (see [`super::faces`]).
        let again: Vec<u32> = (orphans.iter().chain(made))
            .map(|&s| self.free[s as usize])
            .filter(|&f| f != NONE)
            .collect();
        faces.remerge(m, &again, &refanned);
        m.faces = faces;
    }

    /// Drop the mesh's last free triangle (its number past the rest).
    fn pop_free(&mut self, faces: &mut super::faces::Faces) {
        let m = &mut self.mesh;
        m.tris.pop();
        m.adj.pop();
        m.sector.truncate(3 * m.tris.len());
        m.open.truncate(3 * m.tris.len());
        faces.pop_tri();
        self.slot_of.pop();
    }
}

/// Whether [`NavMesh::build`] reads the ring (at least three corners, an area).
fn counted(r: &Ring) -> bool {
    let area = signed_area2(r);
    r.len() >= 3 && area != 0.0 && area.is_finite()
}

fn key(p: Point) -> (u64, u64) {
    (p.x.to_bits(), p.y.to_bits())
}

fn centre(c: [Point; 3]) -> Point {
    Point::new(
        (c[0].x + c[1].x + c[2].x) / 3.0,
        (c[0].y + c[1].y + c[2].y) / 3.0,
    )
}

/// The winding step across the side a → b of the triangle left of it (see
/// [`NavMesh::build`]'s `delta`): the right side winds less by this.
fn step(delta: &HashMap<(u32, u32), i32>, a: u32, b: u32) -> i32 {
    delta
        .get(&(a.min(b), a.max(b)))
        .map_or(0, |&d| if a < b { d } else { -d })
}

/// Windings across edges from the triangles on `stack` (theirs set) to every triangle
/// joined to them (`across`, [`NONE`] not crossed); false when two ways disagree.
fn flood(
    tris: &[Tri],
    across: &[Tri],
    delta: &HashMap<(u32, u32), i32>,
    wind: &mut [i32],
    mut stack: Vec<u32>,
) -> bool {
    while let Some(t) = stack.pop() {
        let t = t as usize;
        for i in 0..3 {
            let x = across[t][i];
            if x == NONE {
                continue;
            }
            let (u, w) = (
                x as usize / 3,
                wind[t] - step(delta, tris[t][i], tris[t][(i + 1) % 3]),
            );
            if wind[u] == UNSET {
                wind[u] = w;
                stack.push(u as u32);
            } else if wind[u] != w {
                return false;
            }
        }
    }
    true
}

#[path = "patch_region.rs"]
mod region;
use region::{changed, region, Region};

#[cfg(test)]
#[path = "patch_tests.rs"]
mod tests;
