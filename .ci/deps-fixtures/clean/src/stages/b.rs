// crate::plan::Planner in a comment does not count
pub fn b() { let _ = "crate::plan::x"; crate::geom::f(); }
