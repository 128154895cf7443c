use crate::geom::f;
pub fn a() { f(); super::b::b(); }

#[cfg(test)]
mod tests {
    // A unit test may check a stage against the whole planner: not a library dependency.
    use crate::plan::Planner;
    #[test]
    fn t() { let _ = Planner; }
}
