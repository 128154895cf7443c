use crate::geom::f;
pub fn a() { f(); super::b::b(); }
