//! Turning points by Rosenfeld–Johnston k-cosine (paper formulas 4–5) with non-maximum suppression.
