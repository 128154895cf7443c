//! Binarization with Otsu's threshold (paper formula 2) or a manual one.
