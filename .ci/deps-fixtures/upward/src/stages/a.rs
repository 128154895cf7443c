use crate::geom::f;
pub fn a() { f(); super::b::b(); }

#[cfg(test)]
fn helper_not_a_module() { crate::plan::p(); }
