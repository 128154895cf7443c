use turnpath::detect::*;
fn main() {
    for path in std::env::args().skip(1) {
        let img = image::open(&path).unwrap().into_rgba8();
        let (w, h) = img.dimensions();
        let rgba = img.into_raw();
        let gray = turnpath::stages::gray::gray_from_rgba(&rgba);
        let r = classify_gray(&gray, w as usize, h as usize, &DetectOptions::default());
        println!("{path}: {}x{} map={} {}", w, h, r.map, r.reason);
    }
}
