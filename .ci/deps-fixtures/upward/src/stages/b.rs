pub use crate::plan::Planner;
pub fn b() {}
