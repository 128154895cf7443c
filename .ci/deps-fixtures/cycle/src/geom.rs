//! A leaf.
pub fn f() {}
