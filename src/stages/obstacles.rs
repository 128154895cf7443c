//! Obstacle polygons: clean, merge touching ones, convexify (paper, "Convex model of obstacle distribution").
