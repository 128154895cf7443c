//! Rasterising polygons into RGBA images (antialiased or not): the test images of the
//! paper's Tables 1 and 2, the app's image examples and the benchmarks' inputs.
