//! Criterion benchmarks (filled by the plan work).
fn main() {}
