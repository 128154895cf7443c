//! A deterministic SLAM-like occupancy map for the map benchmarks (benches/map.rs writes it
//! to target/bench-scenes/slam_600x500.pgm for benches/wasm_map.mjs): map_server grey levels
//! (free 254, unknown 205, occupied 0), pixel-area frame, y down. It has the features of
//! real maps: unknown space around a building, rooms joined by doors with 2-px walls, 1-px
//! and dotted walls, a staircase diagonal wall, furniture, pillars, 1–4 px specks, laser
//! spikes (free rays into the unknown, occupied rays into rooms).

pub const SLAM_W: usize = 600;
pub const SLAM_H: usize = 500;
/// Start and goal in opposite rooms (pixel centres).
pub const SLAM_START: [f64; 2] = [60.5, 60.5];
pub const SLAM_GOAL: [f64; 2] = [530.5, 430.5];

pub fn slam_map() -> Vec<u8> {
    let (w, h) = (SLAM_W, SLAM_H);
    let mut s: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = move |n: u64| {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s % n.max(1)
    };
    let mut m = vec![205u8; w * h];
    let fill = |m: &mut Vec<u8>, x0: usize, y0: usize, x1: usize, y1: usize, v: u8| {
        for y in y0.min(h)..y1.min(h) {
            for x in x0.min(w)..x1.min(w) {
                m[y * w + x] = v;
            }
        }
    };
    // The building: free inside a 2-px outer wall; unknown around it.
    let (bx0, by0, bx1, by1) = (20, 20, 580, 480);
    fill(&mut m, bx0, by0, bx1, by1, 0);
    fill(&mut m, bx0 + 2, by0 + 2, bx1 - 2, by1 - 2, 254);
    // Rooms: 4 × 3, 2-px walls, a 14-px door in each wall between neighbours.
    let (cols, rows) = (4, 3);
    let (cw, ch) = ((bx1 - bx0) / cols, (by1 - by0) / rows);
    for i in 1..cols {
        let x = bx0 + i * cw;
        fill(&mut m, x, by0, x + 2, by1, 0);
        for j in 0..rows {
            let y = by0 + j * ch + 20 + next(ch as u64 - 50) as usize;
            fill(&mut m, x, y, x + 2, y + 14, 254);
        }
    }
    for j in 1..rows {
        let y = by0 + j * ch;
        fill(&mut m, bx0, y, bx1, y + 2, 0);
        for i in 0..cols {
            let x = bx0 + i * cw + 20 + next(cw as u64 - 50) as usize;
            fill(&mut m, x, y, x + 14, y + 2, 254);
        }
    }
    // A 1-px wall with a door, and a dotted wall (1-px gaps), in the first room row.
    fill(&mut m, bx0 + 70, by0 + 2, bx0 + 71, by0 + 100, 0);
    for x in (bx0 + cw + 10..bx0 + 2 * cw - 10).step_by(2) {
        m[(by0 + 60) * w + x] = 0;
    }
    // A staircase diagonal wall, 2 px thick, slope 2/3.
    for k in 0..90 {
        let (x, y) = (bx0 + 2 * cw + 20 + k, by0 + ch + 20 + k * 2 / 3);
        fill(&mut m, x, y, x + 1, y + 2, 0);
    }
    // Furniture, pillars and specks in every room.
    for i in 0..cols {
        for j in 0..rows {
            let (x0, y0) = (bx0 + i * cw + 8, by0 + j * ch + 8);
            for _ in 0..3 {
                let (x, y) = (
                    x0 + next(cw as u64 - 40) as usize,
                    y0 + next(ch as u64 - 40) as usize,
                );
                let (fw, fh) = (6 + next(20) as usize, 4 + next(14) as usize);
                fill(&mut m, x, y, x + fw, y + fh, 0);
            }
            for _ in 0..2 {
                let (x, y) = (
                    x0 + next(cw as u64 - 20) as usize,
                    y0 + next(ch as u64 - 20) as usize,
                );
                fill(&mut m, x, y, x + 3, y + 3, 0);
            }
            for _ in 0..6 {
                let (x, y) = (
                    x0 + next(cw as u64 - 16) as usize,
                    y0 + next(ch as u64 - 16) as usize,
                );
                let (sw, sh) = (1 + next(4) as usize, 1 + next(4) as usize);
                fill(&mut m, x, y, x + sw, y + sh, 0);
            }
        }
    }
    // Laser spikes: free rays out through the outer wall's gaps into the unknown, and
    // occupied 1-px rays into rooms.
    for _ in 0..12 {
        let y = by0 + 10 + next((by1 - by0 - 20) as u64) as usize;
        let len = 5 + next(12) as usize;
        fill(&mut m, bx1 - 2, y, bx1 + len, y + 1 + next(2) as usize, 254);
        let x = bx0 + 10 + next((bx1 - bx0 - 20) as u64) as usize;
        fill(&mut m, x, by0 + 2, x + 1, by0 + 2 + len, 0);
    }
    // The start stays free, and the goal's drag row (benches/map.rs moves it ±30 px).
    let (x, y) = (SLAM_START[0] as usize, SLAM_START[1] as usize);
    fill(&mut m, x - 3, y - 3, x + 4, y + 4, 254);
    let (x, y) = (SLAM_GOAL[0] as usize, SLAM_GOAL[1] as usize);
    fill(&mut m, x - 33, y - 3, x + 34, y + 4, 254);
    m
}

/// The map as an 8-bit P5 PGM.
pub fn slam_pgm() -> Vec<u8> {
    let mut bytes = format!("P5\n{SLAM_W} {SLAM_H}\n255\n").into_bytes();
    bytes.extend_from_slice(&slam_map());
    bytes
}
