//! Boundary sequence tracing by 8-neighbour search, counter-clockwise (paper formula 3, Figures 1–2).
