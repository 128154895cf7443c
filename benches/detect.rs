//! Criterion benchmarks (filled by the detect work).
fn main() {}
