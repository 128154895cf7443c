//! The obstacle stage as a plan keeps it, made when first read: a map planned on its mesh
//! at margin 0 reads only the scene's own rings (`mesh_rings`), so the union of touching
//! obstacles, their groups and their bands wait until the page, the reasons or the query
//! graph ask for them (on a 512-cell map they were a third of the first plan). Made or
//! not, a plan's obstacle fields read the same: [`Staged`] makes them on first read.

use crate::geom::{Holes, Polygon, Ring};
use crate::stages::obstacles::{
    build_obstacles_kept, first_tangled, walls_rooms, KeptPieces, Obstacles,
};
use std::sync::{Arc, OnceLock};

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
    /// The stage of `input` (a scene's obstacles), nothing built yet but the tangle check.
    pub(super) fn new(input: Arc<Vec<Polygon>>, convexify: bool, margin: f64) -> Stage {
        // (Walls round rooms take the concave model, whose polygons may not be convex.)
        let convex = convexify && !input.iter().any(walls_rooms);
        // The convex model never refuses an outline (it takes hulls).
        let tangled = if convexify {
            None
        } else {
            first_tangled(&input)
        };
        Stage {
            cell: Arc::new(StageCell {
                input,
                convexify,
                margin,
                products: OnceLock::new(),
                mesh_rings: OnceLock::new(),
            }),
            convex,
            tangled,
        }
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
            let own = c.margin == 0.0 && !c.convexify;
            Arc::new(make((!own).then(|| self.made(kept))))
        })
    }

    /// A plan's view of one product.
    pub(super) fn part<T: 'static>(&self, part: fn(&Products) -> &Arc<T>) -> Staged<T> {
        Staged(Inner::Lazy(Arc::clone(&self.cell), part))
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
