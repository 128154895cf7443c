//! # turnpath
//!
//! Image → obstacles → turning points → safety band → visibility graph → shortest path,
//! after Wu, Tsai, Hu & Chen, "Combining turning point detection and Dijkstra's algorithm
//! to search the shortest path" (Advances in Mechanical Engineering 9(2), 2017), with an
//! exact method beside each of the paper's brittle steps.
//!
//! | # | stage                         | module                         | main type                     | paper            |
//! |---|-------------------------------|--------------------------------|-------------------------------|------------------|
//! | 1 | grayscale                     | [`stages::gray`]               | `Vec<u8>` (one byte a pixel)  | formula 1        |
//! | 2 | binarize (Otsu), polarity     | [`stages::threshold`]          | [`stages::threshold::Binary`] | formula 2        |
//! | 3 | Sobel edges                   | [`stages::edges`]              | [`stages::edges::EdgeMap`]    | "Edge detection" |
//! | 4 | boundary sequence tracing     | [`stages::boundaries`]         | [`stages::boundaries::Boundary`] | formula 3, Fig. 1–2 |
//! | 5 | k-cosine turning points       | [`stages::corners`]            | [`stages::corners::TurningPoints`] | formulas 4–5 |
//! | 6 | polygons, convexify, merge    | [`stages::obstacles`]          | [`stages::obstacles::Obstacles`] | "Convex model" |
//! | 7 | vehicle geometry, safety band | [`stages::margin`]             | [`stages::margin::Vehicle`]   | formulas 6–10    |
//! | 8 | forbidden paths, graph        | [`stages::visibility`] (folder: grid, sweep, concave, cache, lazy, reference, explain) | [`stages::visibility::VisibilityGraph`] | formulas 11–15 |
//! | 9 | Dijkstra, modified Dijkstra   | [`stages::path`]               | [`stages::path::SearchResult`] | Fig. 9          |
//!
//! Maps (pictures [`detect::classify_obstacles`] reads as maps, ROS and Moving AI grids) take [`stages::outline`] instead of
//! stages 4–5: exact pixel outlines with holes, simplified only outward.
//!
//! Beside them: [`stages::union`] (exact union of concave bands that touch or overlap,
//! used by stage 6 without `convexify`), [`stages::nonzero`] (an outline that crosses
//! itself read as the region it winds around, likewise), [`stages::smooth`] (car-like arcs on the path,
//! after stage 9), [`stages::visibility::VisibilityCache`] (stage 8 reused while the
//! user drags one thing) and [`stages::mesh`] (a navigation mesh of the free region and
//! Polyanya's interval search, Cui, Harabor & Grastien 2017, instead of stages 8–9 for big
//! maps: [`plan::GraphMode::Mesh`], a map's default, natively and in the page).
//!
//! Around the stages: [`geom`] is the one predicates kernel; [`limits`] the numeric
//! contract (the ranges every number must lie in); [`detect`] runs stages 1–5
//! with reusable buffers; [`plan`] runs stages 6–9 on a [`scene::Scene`]; [`scene`] holds
//! the scene model, its JSON form and the share-link codec, and the map importers beside it;
//! [`why`] says why there is no path; [`teach`] explains a plan for
//! the app's teaching panel (why a segment is forbidden, the trace); `wasm` (wasm32 only) is the
//! browser boundary; `src/bin/turnpath.rs` is the CLI. Nothing here does I/O.
//!
//! ## Dependency order
//!
//! Dependencies run one way, each layer using only the ones before it:
//!
//! ```text
//! geom, error, num, raster → limits → stages → detect → scene → scene importers
//!   (ros, movingai, occupancy, svg) → plan → why → teach → wasm, bin
//! ```
//!
//! The modules of one layer (each stage, each importer) form no cycle. `make lint` checks
//! both (`.ci/check-deps.mjs`, which lists the few known exceptions with their reasons).

#![warn(missing_docs)]

pub mod detect;
pub mod error;
pub mod geom;
pub mod limits;
pub mod num;
pub mod plan;
pub mod raster;
pub mod scene;
pub mod stages;
pub mod teach;
pub mod why;

#[cfg(target_arch = "wasm32")]
pub mod wasm;
mod wasm_convert;

pub use error::Error;
