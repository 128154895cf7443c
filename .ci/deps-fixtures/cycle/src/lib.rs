pub mod geom;
pub mod stages;
pub mod plan;
