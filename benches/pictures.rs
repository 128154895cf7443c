//! Every shared picture through the picture path, against the pixel oracle (issue 24; not
//! a test, `cargo bench --bench pictures`): each PNG of `../shared/realmaps` (and its
//! `floorplans/`), when that folder is present beside the repository (skipped when it is
//! not), is read as `turnpath scene` reads it (`scene::picture::read_picture`: the rule's
//! choice and its reason are printed), and 10 far-apart pairs of open floor pixels are
//! planned at simplification 0 and at the default, printing the oracle's length (the
//! closed-pinch oracle of tests/oracle/, on map_server's free rule written out: a pixel is
//! free when r + g + b ≥ 616) beside turnpath's, the excess at the default and whether the
//! path avoids every blocked pixel. Prints a Markdown section.

use std::path::{Path, PathBuf};

use turnpath::detect::{DetectOptions, SIMPLIFY_PX_DEFAULT};
use turnpath::geom::pt;
use turnpath::plan::plan;
use turnpath::scene::picture::read_picture;

#[path = "../tests/oracle/mod.rs"]
mod oracle;
use oracle::{Oracle, Pinch};

/// Maps with more oracle corners than this are planned by turnpath only (the oracle joins
/// every pair of corners: O(n²) segment tests).
const MAX_ORACLE_CORNERS: usize = 6000;

fn pictures(root: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut dirs = vec![root.to_path_buf()];
    while let Some(d) = dirs.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x.eq_ignore_ascii_case("png")) {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Open pixels (free with 2 px of free floor all round, [`oracle::open_pixels`]), and the 10
/// pairs among a sample of them that lie farthest apart (each pixel in at most two pairs).
fn far_pairs(mask: &[u8], w: usize, h: usize) -> Vec<([f64; 2], [f64; 2])> {
    let open = oracle::open_pixels(mask, w, h);
    if open.len() < 2 {
        return Vec::new();
    }
    let step = open.len().div_ceil(40).max(1);
    let sample: Vec<[f64; 2]> = open
        .iter()
        .step_by(step)
        .map(|&i| [(i % w) as f64 + 0.5, (i / w) as f64 + 0.5])
        .collect();
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for i in 0..sample.len() {
        for j in i + 1..sample.len() {
            let d = (sample[i][0] - sample[j][0]).hypot(sample[i][1] - sample[j][1]);
            pairs.push((d, i, j));
        }
    }
    pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut used = vec![0u8; sample.len()];
    let mut out = Vec::new();
    for (_, i, j) in pairs {
        if used[i] < 2 && used[j] < 2 {
            used[i] += 1;
            used[j] += 1;
            out.push((sample[i], sample[j]));
            if out.len() == 10 {
                break;
            }
        }
    }
    out
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/realmaps");
    let files = pictures(&root);
    println!("### Shared pictures against the pixel oracle\n");
    if files.is_empty() {
        println!("(skipped: no pictures under {})", root.display());
        return;
    }
    println!("| picture | reading | pair | oracle | turnpath (simplify 0) | turnpath (default) | excess | path free |");
    println!("|---|---|---|---|---|---|---|---|");
    let fmt = |l: Option<f64>| l.map_or("no path".to_string(), |d| format!("{d:.3}"));
    for f in files {
        let name = f.strip_prefix(&root).unwrap_or(&f).display().to_string();
        let Ok(img) = image::open(&f) else {
            println!("| {name} | (cannot decode) | | | | | | |");
            continue;
        };
        let img = img.into_rgba8();
        let (w, h) = img.dimensions();
        let mut rgba = img.into_raw();
        for px in rgba.chunks_exact_mut(4) {
            // Transparency on white, as the CLI and the app read pictures.
            let a = px[3] as u32;
            for c in &mut px[..3] {
                *c = ((*c as u32 * a + 255 * (255 - a) + 127) / 255) as u8;
            }
            px[3] = 255;
        }
        let read = |simplify: f64| {
            let opts = DetectOptions {
                simplify,
                ..DetectOptions::default()
            };
            read_picture(&rgba, w, h, &opts, None).expect("a picture reads")
        };
        let (exact, simplified) = (read(0.0), read(SIMPLIFY_PX_DEFAULT));
        let kind = if exact.reading.map { "map" } else { "photo" };
        let reading = format!("{kind}: {}", exact.reading.reason);
        if !exact.reading.map {
            println!("| {name} | {reading} | | | | | | |");
            continue;
        }
        let (w, h) = (w as usize, h as usize);
        let mask: Vec<u8> = rgba
            .chunks_exact(4)
            .map(|p| ((p[0] as u32 + p[1] as u32 + p[2] as u32) < 616) as u8)
            .collect();
        let o = Oracle::new(&mask, w, h, Pinch::Closed);
        let with_oracle = o.corner_count() <= MAX_ORACLE_CORNERS;
        for (k, (s, g)) in far_pairs(&mask, w, h).into_iter().enumerate() {
            let at = |scene: &turnpath::scene::Scene| {
                let mut scene = scene.clone();
                scene.start = pt(s[0], s[1]);
                scene.goal = pt(g[0], g[1]);
                plan(&scene)
            };
            let (p0, p1) = (at(&exact.scene), at(&simplified.scene));
            let len = |p: &turnpath::plan::Plan| p.reachable.then_some(p.length);
            let want = if with_oracle { o.shortest(s, g) } else { None };
            let excess = match (want, len(&p1)) {
                (Some(d), Some(l)) => format!("{:+.3}%", 100.0 * (l - d) / d),
                _ if !with_oracle => "-".into(),
                (None, None) => "0".into(),
                _ => "MISMATCH".into(),
            };
            let free = [&p0, &p1].iter().all(|p| {
                let path: Vec<[f64; 2]> = p.path.iter().map(|q| [q.x, q.y]).collect();
                path.len() < 2 || o.path_free(&path)
            });
            let oracle = if with_oracle {
                fmt(want)
            } else {
                format!("(skipped: {} corners)", o.corner_count())
            };
            println!(
                "| {} | {} | ({}, {}) → ({}, {}) | {oracle} | {} | {} | {excess} | {} |",
                if k == 0 { name.as_str() } else { "" },
                if k == 0 { reading.as_str() } else { "" },
                s[0],
                s[1],
                g[0],
                g[1],
                fmt(len(&p0)),
                fmt(len(&p1)),
                if free { "yes" } else { "NO" }
            );
        }
    }
}
