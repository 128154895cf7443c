//! Car-like smoothing: corner arcs of radius at least R_min (paper formula 9; beyond the paper).
