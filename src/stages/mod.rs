//! The pipeline's stages, in order. Each is a pure function from the previous stage's
//! type to the next: no I/O, no printing, no wasm-bindgen.

pub mod gray;
pub mod threshold;
pub mod edges;
pub mod boundaries;
pub mod outline;
pub mod corners;
pub mod obstacles;
pub mod nonzero;
pub mod margin;
pub mod union;
pub mod visibility;
pub mod mesh;
pub mod path;
pub mod smooth;
