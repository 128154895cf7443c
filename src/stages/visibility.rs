//! Forbidden-path tests and the visibility graph (paper formulas 11–15).
