//! Detection speed (issue 3 item 4): the whole pipeline, grayscale → turning points,
//! after decoding, on the Table 2 star scene at 1024×768, 2048×1536 and 4096×3072.
//! Writes the images to target/bench-images/ (for benches/opencv_detect.py and
//! benches/wasm_detect.mjs) and the medians to target/bench-detect-native.json, then
//! prints a Markdown section.

use std::time::{Duration, Instant};

use criterion::Criterion;
use turnpath::detect::{DetectOptions, DetectTimings, Detector};
use turnpath::geom::{pt, Point};
use turnpath::raster::{render_polygons, DARK, WHITE};

pub const SIZES: [(u32, u32); 3] = [(1024, 768), (2048, 1536), (4096, 3072)];

fn stars() -> Vec<Vec<Point>> {
    let v: serde_json::Value =
        serde_json::from_str(include_str!("../tests/data/table2.json")).unwrap();
    v["objects"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| {
            o.as_array()
                .unwrap()
                .iter()
                .map(|p| pt(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                .collect()
        })
        .collect()
}

fn image_for(w: u32, h: u32) -> Vec<u8> {
    let s = w as f64 / 1024.0;
    let polys: Vec<Vec<Point>> = stars()
        .iter()
        .map(|p| p.iter().map(|q| pt(q.x * s, q.y * s)).collect())
        .collect();
    render_polygons(&polys, w, h, DARK, WHITE, true)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target");
    let dir = root.join("bench-images");
    std::fs::create_dir_all(&dir).unwrap();
    let images: Vec<(u32, u32, Vec<u8>)> = SIZES
        .iter()
        .map(|&(w, h)| (w, h, image_for(w, h)))
        .collect();
    for (w, h, rgba) in &images {
        let path = dir.join(format!("stars-{w}x{h}.png"));
        image::save_buffer(&path, rgba, *w, *h, image::ExtendedColorType::Rgba8).unwrap();
    }

    let opts = DetectOptions::default();
    let mut c = Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .configure_from_args();
    for (w, h, rgba) in &images {
        let mut d = Detector::new();
        c.bench_function(&format!("detect {w}x{h}"), |b| {
            b.iter(|| d.detect(std::hint::black_box(rgba), *w, *h, &opts).unwrap())
        });
    }
    c.final_summary();

    // Our own medians per stage, for the report and the ratio against OpenCV.
    let origin = Instant::now();
    let clock = move || origin.elapsed().as_secs_f64() * 1000.0;
    println!("### Detect, native (grayscale → turning points, after decoding)\n");
    println!("| image | total ms (median) | gray | threshold | edges | boundaries | corners | objects | vertices |");
    println!("|---|---|---|---|---|---|---|---|---|");
    let mut json = Vec::new();
    for (w, h, rgba) in &images {
        let mut d = Detector::new();
        let runs = if *w <= 1024 {
            200
        } else if *w <= 2048 {
            60
        } else {
            20
        };
        let mut all: Vec<DetectTimings> = Vec::new();
        let mut last = None;
        for _ in 0..runs {
            let r = d.detect_with_clock(rgba, *w, *h, &opts, &clock).unwrap();
            all.push(r.timings);
            last = Some(r);
        }
        let m = |f: fn(&DetectTimings) -> f64| median(all.iter().map(f).collect());
        let last = last.unwrap();
        let vertices: usize = last.objects.iter().map(|o| o.polygon.exterior.len()).sum();
        println!(
            "| {w}×{h} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {} | {} |",
            m(|t| t.total),
            m(|t| t.gray),
            m(|t| t.threshold),
            m(|t| t.edges),
            m(|t| t.boundaries),
            m(|t| t.corners),
            last.objects.len(),
            vertices
        );
        json.push(format!("\"{w}x{h}\":{:.4}", m(|t| t.total)));
    }
    println!();
    let _ = std::fs::write(
        root.join("bench-detect-native.json"),
        format!("{{{}}}\n", json.join(",")),
    );
}
