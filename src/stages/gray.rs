//! Grayscale, Y = 0.299 R + 0.587 G + 0.114 B (paper formula 1).
