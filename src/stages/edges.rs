//! Sobel edge detection (paper, "Edge detection").
