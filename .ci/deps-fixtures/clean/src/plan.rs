use crate::{geom, stages::{a::a, b}};
pub struct Planner;
pub fn p() { a(); b::b(); geom::f(); }
