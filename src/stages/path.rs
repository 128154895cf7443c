//! Shortest path: Dijkstra and the paper's modified Dijkstra (paper Figure 9).
