//! The obstacle stage as a plan keeps it, made when first read: a map planned on its mesh
//! at margin 0 reads only the scene's own rings (`mesh_rings`), so the union of touching
//! obstacles, their groups and their bands wait until the page, the reasons or the query
//! graph ask for them (on a 512-cell map they were a third of the first plan). Made or
//! not, a plan's obstacle fields read the same: [`Staged`] makes them on first read.

use crate::geom::{Holes, Polygon, Ring};
use crate::stages::obstacles::{
    build_obstacles_kept, first_tangled, walls_rooms, KeptPieces, Obstacles,
};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, OnceLock};

/// The next stage's number ([`Stage::id`]).
static NEXT_ID: AtomicU64 = AtomicU64::new(1);

/// The stage's products (what [`crate::stages::obstacles`] builds), their big parts shared
/// (a re-plan on the same obstacles hands the same ones to its [`super::Plan`]).
#[derive(Debug, Clone, Default)]
pub(super) struct Products {
    pub(super) polygons: Arc<Vec<Ring>>,
    pub(super) polygon_holes: Arc<Holes>,
    pub(super) sources: Arc<Vec<Vec<usize>>>,
    pub(super) inflated: Arc<Vec<Ring>>,
    pub(super) holes: Arc<Holes>,
    pub(super) band_of: Arc<Vec<usize>>,
}

impl Products {
    fn new(o: Obstacles) -> Products {
        // The visibility stage, smoothing and drawing read rings, holes listed.
        let (polygons, polygon_holes) = Holes::flatten(&o.polygons);
        let (inflated, holes) = Holes::flatten(&o.inflated);
        Products {
            polygons: Arc::new(polygons),
            polygon_holes: Arc::new(polygon_holes),
            sources: Arc::new(o.sources),
            inflated: Arc::new(inflated),
            holes: Arc::new(holes),
            band_of: Arc::new(o.band_of),
        }
    }
}

/// What the stage is made of, and the products once made.
#[derive(Debug)]
pub(super) struct StageCell {
    input: Arc<Vec<Polygon>>,
    convexify: bool,
    margin: f64,
    products: OnceLock<Products>,
    /// The rings the mesh avoids ([`super::mesh::mesh_rings`]), once asked for.
    mesh_rings: OnceLock<Arc<Vec<Ring>>>,
    /// This stage's number (a kept mesh says which stage it is of), and the stage it is
    /// an edit of with the obstacles changed since (see [`Stage::edited`]).
    id: u64,
    parent: Option<(u64, Arc<Vec<usize>>)>,
    /// The obstacles too tangled to read, in order (without `convexify`).
    tangles: Vec<usize>,
}

impl StageCell {
    /// The products, made by a fresh build if no plan made them yet (equal to the
    /// planner's kept build: [`build_obstacles_kept`]).
    fn products(&self) -> &Products {
        self.products.get_or_init(|| {
            let o = build_obstacles_kept(
                &self.input,
                self.convexify,
                self.margin,
                &mut KeptPieces::default(),
            );
            Products::new(o)
        })
    }
}

/// The obstacle stage of one plan: eager only in what every plan reads (whether the
/// obstacles are convex, whether an outline is too tangled), the rest in a shared cell.
#[derive(Debug, Clone)]
pub(super) struct Stage {
    cell: Arc<StageCell>,
    pub(super) convex: bool,
    pub(super) tangled: Option<usize>,
}

impl Stage {
    /// The stage of `input` (a scene's obstacles), nothing built yet but the tangle check
    /// (none without `check_tangles`: the caller's word that no ring crosses itself).
    pub(super) fn new(
        input: Arc<Vec<Polygon>>,
        convexify: bool,
        margin: f64,
        check_tangles: bool,
    ) -> Stage {
        // The convex model never refuses an outline (it takes hulls).
        let tangles = if convexify || !check_tangles {
            Vec::new()
        } else {
            tangled_in(&input, 0..input.len())
        };
        Stage::made_of(input, convexify, margin, tangles, None)
    }

    /// What [`Lineage::edited`] needs of this stage (not its obstacles, which an edit
    /// may then update in place).
    pub(super) fn lineage(&self) -> Lineage {
        let c = &self.cell;
        Lineage {
            id: c.id,
            convexify: c.convexify,
            margin: c.margin,
            tangles: c.tangles.clone(),
        }
    }

    /// The obstacles the stage is of.
    pub(super) fn input(&self) -> &Arc<Vec<Polygon>> {
        &self.cell.input
    }

    fn made_of(
        input: Arc<Vec<Polygon>>,
        convexify: bool,
        margin: f64,
        tangles: Vec<usize>,
        parent: Option<(u64, Arc<Vec<usize>>)>,
    ) -> Stage {
        // (Walls round rooms take the concave model, whose polygons may not be convex.)
        let convex = convexify && !input.iter().any(walls_rooms);
        let tangled = tangles.first().copied();
        Stage {
            cell: Arc::new(StageCell {
                input,
                convexify,
                margin,
                products: OnceLock::new(),
                mesh_rings: OnceLock::new(),
                id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
                parent,
                tangles,
            }),
            convex,
            tangled,
        }
    }

    /// This stage's number: equal for the same stage (a plan's clone), never reused.
    pub(super) fn id(&self) -> u64 {
        self.cell.id
    }

    /// The stage this one is an edit of ([`Stage::edited`]), and the obstacles changed.
    pub(super) fn parent(&self) -> Option<(u64, &[usize])> {
        (self.cell.parent.as_ref()).map(|(id, changed)| (*id, &changed[..]))
    }

    /// Whether the mesh avoids the scene's own rings here (margin 0, no hulls): then
    /// `mesh_rings` makes no union.
    pub(super) fn own_rings(&self) -> bool {
        self.cell.margin == 0.0 && !self.cell.convexify
    }

    /// The products, made with the planner's kept pieces (an edit bands only what it
    /// changed) when no one made them yet.
    pub(super) fn made(&self, kept: &mut KeptPieces) -> &Products {
        let c = &self.cell;
        c.products.get_or_init(|| {
            Products::new(build_obstacles_kept(&c.input, c.convexify, c.margin, kept))
        })
    }

    /// The products, however made (a plan's fields read these).
    pub(super) fn products(&self) -> &Products {
        self.cell.products()
    }

    /// The rings the mesh avoids, made once per stage (the same `Arc` while the obstacles
    /// stay: the mesh cache's key); `make` is given the stage's products, or `None` where
    /// the mesh reads the scene's own rings.
    pub(super) fn mesh_rings(
        &self,
        kept: &mut KeptPieces,
        make: impl FnOnce(Option<&Products>) -> Vec<Ring>,
    ) -> &Arc<Vec<Ring>> {
        let c = &self.cell;
        c.mesh_rings.get_or_init(|| {
            let own = self.own_rings();
            Arc::new(make((!own).then(|| self.made(kept))))
        })
    }

    /// A plan's view of one product.
    pub(super) fn part<T: 'static>(&self, part: fn(&Products) -> &Arc<T>) -> Staged<T> {
        Staged(Inner::Lazy(Arc::clone(&self.cell), part))
    }
}

/// A stage's number, model and tangles, for the stage of an edit of its obstacles.
pub(super) struct Lineage {
    id: u64,
    convexify: bool,
    margin: f64,
    tangles: Vec<usize>,
}

impl Lineage {
    /// The stage of `input`, an edit of this stage's obstacles (as many, the same
    /// convexify and margin) that changed those at `changed` (in order) and kept their
    /// rooms' count: only those are checked for tangles, and the stage remembers which
    /// it is an edit of (a kept mesh then patches only what changed). Without
    /// `check_tangles` (the caller's word that no changed ring crosses itself) they are not.
    pub(super) fn edited(
        self,
        input: Arc<Vec<Polygon>>,
        changed: Vec<usize>,
        check_tangles: bool,
    ) -> Stage {
        let mut tangles: Vec<usize> = (self.tangles.into_iter())
            .filter(|i| changed.binary_search(i).is_err())
            .collect();
        if !self.convexify && check_tangles {
            tangles.extend(tangled_in(&input, changed.iter().copied()));
            tangles.sort_unstable();
        }
        let parent = Some((self.id, Arc::new(changed)));
        Stage::made_of(input, self.convexify, self.margin, tangles, parent)
    }
}

/// One of a plan's obstacle-stage products (see [`super::Plan::inflated`]): reads as a
/// `T` (`&plan.inflated[0]`, `plan.inflated.len()`), made by the obstacle stage the first
/// time anything reads it, if the plan did not need it.
pub struct Staged<T: 'static>(Inner<T>);

enum Inner<T: 'static> {
    Ready(Arc<T>),
    Lazy(Arc<StageCell>, fn(&Products) -> &Arc<T>),
}

impl<T> Staged<T> {
    /// The product as a shared value (made now if it was not).
    pub fn shared(&self) -> Arc<T> {
        match &self.0 {
            Inner::Ready(a) => Arc::clone(a),
            Inner::Lazy(cell, part) => Arc::clone(part(cell.products())),
        }
    }

    /// Whether the product was made (by the plan or a read since).
    pub fn is_made(&self) -> bool {
        match &self.0 {
            Inner::Ready(_) => true,
            Inner::Lazy(cell, _) => cell.products.get().is_some(),
        }
    }
}

impl<T> std::ops::Deref for Staged<T> {
    type Target = T;
    fn deref(&self) -> &T {
        match &self.0 {
            Inner::Ready(a) => a,
            Inner::Lazy(cell, part) => part(cell.products()),
        }
    }
}

impl<T> From<Arc<T>> for Staged<T> {
    fn from(a: Arc<T>) -> Staged<T> {
        Staged(Inner::Ready(a))
    }
}

impl<T> Clone for Staged<T> {
    fn clone(&self) -> Staged<T> {
        Staged(match &self.0 {
            Inner::Ready(a) => Inner::Ready(Arc::clone(a)),
            Inner::Lazy(cell, part) => Inner::Lazy(Arc::clone(cell), *part),
        })
    }
}

impl<T: Default> Default for Staged<T> {
    fn default() -> Staged<T> {
        Staged(Inner::Ready(Arc::default()))
    }
}

impl<T: PartialEq> PartialEq for Staged<T> {
    fn eq(&self, other: &Staged<T>) -> bool {
        **self == **other
    }
}

impl<T: std::fmt::Debug> std::fmt::Debug for Staged<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        (**self).fmt(f)
    }
}

/// The obstacles of `input` at `at` too tangled to read ([`first_tangled`] of each).
fn tangled_in(input: &[Polygon], at: impl Iterator<Item = usize>) -> Vec<usize> {
    at.filter(|&i| first_tangled(std::slice::from_ref(&input[i])).is_some())
        .collect()
}
