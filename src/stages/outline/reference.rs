//! The tracer as first written (a closure with bounds tests for every pixel looked at, a
//! flood over `(x, y)` pairs), kept as the tests' oracle for [`super::trace_outlines`].

use super::{area2, Lattice, Outline};

/// Every blocked region of `blocked` (`width × height`, non-zero = blocked), in scan order
/// of its first pixel, with its holes in scan order of their lowest rows.
pub(crate) fn trace_outlines(blocked: &[u8], width: usize, height: usize) -> Vec<Outline> {
    assert_eq!(blocked.len(), width * height, "blocked map size");
    let (w, h) = (width as i32, height as i32);
    let at =
        |x: i32, y: i32| x >= 0 && y >= 0 && x < w && y < h && blocked[(y * w + x) as usize] != 0;
    // The top edge of pixel i was traced (every ring has a westward top edge).
    let mut top_done = vec![false; width * height];
    let mut label = vec![u32::MAX; width * height];
    let mut out: Vec<Outline> = Vec::new();
    let mut stack = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) as usize;
            if !at(x, y) || at(x, y - 1) || top_done[i] {
                continue;
            }
            let ring = follow(&at, width, [x + 1, y], &mut top_done);
            if area2(&ring) < 0 {
                flood(&at, width, x, y, out.len() as u32, &mut label, &mut stack);
                out.push(Outline {
                    exterior: ring,
                    interiors: Vec::new(),
                });
            } else {
                // A hole's rim: its region was met earlier in the scan (it lies above).
                out[label[i] as usize].interiors.push(ring);
            }
        }
    }
    out
}

/// Follow the crack ring through the westward top edge that starts at `start`.
fn follow(
    at: &impl Fn(i32, i32) -> bool,
    width: usize,
    start: Lattice,
    top_done: &mut [bool],
) -> Vec<Lattice> {
    let d0 = [-1, 0];
    let (mut v, mut d) = (start, d0);
    let mut ring = Vec::new();
    loop {
        if d == d0 {
            top_done[v[1] as usize * width + v[0] as usize - 1] = true;
        }
        v = [v[0] + d[0], v[1] + d[1]];
        // Left and right of d as seen on screen (y down).
        let (l, r) = ([d[1], -d[0]], [-d[1], d[0]]);
        // The pixel ahead on the given side of v: centre v + (d + side)/2.
        let ahead = |s: Lattice| {
            let px = v[0] + if d[0] + s[0] > 0 { 0 } else { -1 };
            let py = v[1] + if d[1] + s[1] > 0 { 0 } else { -1 };
            at(px, py)
        };
        // Blocked on the left: turn left when the pixel ahead-left is free (at a saddle
        // too, which keeps diagonal blocked pixels apart), straight on when only the
        // pixel ahead-right is free, else right.
        let nd = if !ahead(l) {
            l
        } else if !ahead(r) {
            d
        } else {
            r
        };
        if nd != d {
            ring.push(v);
        }
        d = nd;
        if v == start && d == d0 {
            return ring;
        }
    }
}

/// Label the 4-connected blocked region of (x, y).
fn flood(
    at: &impl Fn(i32, i32) -> bool,
    width: usize,
    x: i32,
    y: i32,
    id: u32,
    label: &mut [u32],
    stack: &mut Vec<(i32, i32)>,
) {
    stack.clear();
    stack.push((x, y));
    label[y as usize * width + x as usize] = id;
    while let Some((x, y)) = stack.pop() {
        for (nx, ny) in [(x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1)] {
            if at(nx, ny) && label[ny as usize * width + nx as usize] == u32::MAX {
                label[ny as usize * width + nx as usize] = id;
                stack.push((nx, ny));
            }
        }
    }
}
