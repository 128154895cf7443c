//! Generated Moving AI grid maps for the big-map benchmark (benches/big_maps.rs), of the
//! kinds of the shared real maps (a city of blocks, a maze, random 10 % blocked, rooms with
//! doors), so that every clone measures the same kinds without ../shared. Written as `.map`
//! text, so they take the importer's path like the real ones. Deterministic (MINSTD).

/// A grid map: `true` = blocked, row-major, `w × h` cells.
pub struct Grid {
    pub w: usize,
    pub h: usize,
    pub blocked: Vec<bool>,
}

/// MINSTD numbers (as benches/common/scene_gen.rs), here as whole numbers below `n`.
pub struct Rng(pub u64);
impl Rng {
    pub fn below(&mut self, n: usize) -> usize {
        self.0 = (self.0 * 48271) % 2147483647;
        (self.0 as usize) % n.max(1)
    }
}

/// Pixels per cell of the scenes made from `.map` text here (the benchmark's and the tests').
pub const CELL_PX: usize = 2;

/// The scene the importer makes of Moving AI `.map` text: [`CELL_PX`] px per cell, corner
/// simplification 0 (the map's edge a wall, concave walls kept), the importer's ends (its
/// JSON reads back to the same scene: tests/maps.rs).
pub fn map_scene(text: &str) -> turnpath::scene::Scene {
    map_scene_at(text, None)
}

/// [`map_scene`] with `ends` as its start and goal when given (the importer then does not
/// choose its own).
pub fn map_scene_at(
    text: &str,
    ends: Option<(turnpath::geom::Point, turnpath::geom::Point)>,
) -> turnpath::scene::Scene {
    turnpath::scene::movingai::open_movingai(text, CELL_PX, 0.0, ends)
        .expect("map")
        .1
}

/// Cell `(x, y)`'s centre in the pixels of a [`map_scene`].
pub fn cell_centre(x: usize, y: usize) -> turnpath::geom::Point {
    let c = CELL_PX as f64;
    turnpath::geom::pt((x as f64 + 0.5) * c, (y as f64 + 0.5) * c)
}

impl Grid {
    /// The grid of row-major cells `blocked`, `w` to a row.
    pub fn of_cells(w: usize, blocked: Vec<bool>) -> Grid {
        Grid {
            w,
            h: blocked.len() / w.max(1),
            blocked,
        }
    }

    /// The cells of Moving AI `.map` text (the importer's reading: all but free blocked).
    pub fn of_map_text(text: &str) -> Grid {
        let m = turnpath::scene::movingai::parse_movingai(text, 1).expect("map");
        let free = turnpath::scene::occupancy::Cell::Free;
        Grid::of_cells(m.width, m.cells.iter().map(|&c| c != free).collect())
    }

    /// Its [`map_scene`], through its `.map` text (the importer's path).
    pub fn scene(&self) -> turnpath::scene::Scene {
        map_scene(&self.map_text())
    }

    /// Cell `i`'s (row-major) [`cell_centre`].
    pub fn centre(&self, i: usize) -> turnpath::geom::Point {
        cell_centre(i % self.w, i / self.w)
    }

    fn new(w: usize, h: usize, blocked: bool) -> Grid {
        Grid {
            w,
            h,
            blocked: vec![blocked; w * h],
        }
    }

    fn fill(&mut self, x0: usize, y0: usize, x1: usize, y1: usize, b: bool) {
        for y in y0..y1.min(self.h) {
            for x in x0..x1.min(self.w) {
                self.blocked[y * self.w + x] = b;
            }
        }
    }

    /// The Moving AI `.map` text (`@` blocked, `.` free).
    pub fn map_text(&self) -> String {
        let mut s = format!("type octile\nheight {}\nwidth {}\nmap\n", self.h, self.w);
        for row in self.blocked.chunks(self.w) {
            s.extend(row.iter().map(|&b| if b { '@' } else { '.' }));
            s.push('\n');
        }
        s
    }

    /// Each cell's 4-connected free component (u32::MAX where blocked).
    pub fn components(&self) -> Vec<u32> {
        let mut id = vec![u32::MAX; self.blocked.len()];
        let mut next = 0;
        for s in 0..id.len() {
            if self.blocked[s] || id[s] != u32::MAX {
                continue;
            }
            let mut stack = vec![s];
            id[s] = next;
            while let Some(c) = stack.pop() {
                let (x, y) = (c % self.w, c / self.w);
                let mut go = |n: usize| {
                    if !self.blocked[n] && id[n] == u32::MAX {
                        id[n] = next;
                        stack.push(n);
                    }
                };
                if x > 0 {
                    go(c - 1);
                }
                if x + 1 < self.w {
                    go(c + 1);
                }
                if y > 0 {
                    go(c - self.w);
                }
                if y + 1 < self.h {
                    go(c + self.w);
                }
            }
            next += 1;
        }
        id
    }

    /// `count` long problems (start and goal cells, [sx, sy, gx, gy]) in the largest free
    /// component: of 400 random pairs in it, the farthest apart.
    pub fn long_problems(&self, count: usize, rng: &mut Rng) -> Vec<[usize; 4]> {
        let id = self.components();
        let mut size = std::collections::HashMap::new();
        for &c in id.iter().filter(|&&c| c != u32::MAX) {
            *size.entry(c).or_insert(0usize) += 1;
        }
        let Some((&big, _)) = size.iter().max_by_key(|(&c, &n)| (n, std::cmp::Reverse(c))) else {
            return Vec::new();
        };
        let cells: Vec<usize> = (0..id.len()).filter(|&c| id[c] == big).collect();
        let mut pairs: Vec<(usize, [usize; 4])> = (0..400)
            .map(|_| {
                let (a, b) = (cells[rng.below(cells.len())], cells[rng.below(cells.len())]);
                let p = [a % self.w, a / self.w, b % self.w, b / self.w];
                let d = p[0].abs_diff(p[2]).pow(2) + p[1].abs_diff(p[3]).pow(2);
                (d, p)
            })
            .collect();
        pairs.sort_by_key(|&(d, p)| (std::cmp::Reverse(d), p));
        pairs.into_iter().take(count).map(|(_, p)| p).collect()
    }

    /// The bench's drag: goals round a circle of 3 cells about cell `goal`, in free cells
    /// of its component (benches/big_maps.rs, examples/drag_frames.rs).
    pub fn drag_goals(&self, goal: [usize; 2]) -> Vec<turnpath::geom::Point> {
        let id = self.components();
        let home = id[goal[1] * self.w + goal[0]];
        (0..24)
            .filter_map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 24.0;
                let x = goal[0] as f64 + (3.0 * a.cos()).round();
                let y = goal[1] as f64 + (3.0 * a.sin()).round();
                let (x, y) = (x as usize, y as usize);
                (x < self.w && y < self.h && id[y * self.w + x] == home).then(|| cell_centre(x, y))
            })
            .collect()
    }
}

/// A city: blocks of 6–20 cells between streets 2–4 wide, each block split into one to
/// four buildings by one-cell alleys, some buildings L-shaped (a corner cut out).
pub fn city(n: usize, rng: &mut Rng) -> Grid {
    let mut g = Grid::new(n, n, false);
    let mut y = 1 + rng.below(3);
    while y < n {
        let bh = 6 + rng.below(15);
        let mut x = 1 + rng.below(3);
        while x < n {
            let bw = 6 + rng.below(15);
            let (sx, sy) = (1 + rng.below(2), 1 + rng.below(2));
            let cut_x = if bw > 8 && sx == 2 { bw / 2 } else { bw };
            let cut_y = if bh > 8 && sy == 2 { bh / 2 } else { bh };
            for (x0, x1) in [(0, cut_x), (cut_x + 1, bw)] {
                for (y0, y1) in [(0, cut_y), (cut_y + 1, bh)] {
                    if x0 >= x1 || y0 >= y1 {
                        continue;
                    }
                    g.fill(x + x0, y + y0, x + x1, y + y1, true);
                    if rng.below(4) == 0 && x1 - x0 > 4 && y1 - y0 > 4 {
                        let (cw, ch) = (1 + rng.below((x1 - x0) / 2), 1 + rng.below((y1 - y0) / 2));
                        g.fill(x + x1 - cw, y + y0, x + x1, y + y0 + ch, false);
                    }
                }
            }
            x += bw + 2 + rng.below(3);
        }
        y += bh + 2 + rng.below(3);
    }
    g
}

/// A maze of corridors `corridor` cells wide between one-cell walls (depth-first
/// backtracker over the maze's rooms).
pub fn maze(n: usize, corridor: usize, rng: &mut Rng) -> Grid {
    let pitch = corridor + 1;
    let m = (n - 1) / pitch;
    let mut g = Grid::new(n, n, true);
    let mut seen = vec![false; m * m];
    let mut stack = vec![0usize];
    seen[0] = true;
    let open = |g: &mut Grid, c: usize| {
        let (x, y) = (1 + (c % m) * pitch, 1 + (c / m) * pitch);
        g.fill(x, y, x + corridor, y + corridor, false);
    };
    open(&mut g, 0);
    while let Some(&c) = stack.last() {
        let (cx, cy) = (c % m, c / m);
        let mut next = Vec::new();
        if cx > 0 {
            next.push(c - 1);
        }
        if cx + 1 < m {
            next.push(c + 1);
        }
        if cy > 0 {
            next.push(c - m);
        }
        if cy + 1 < m {
            next.push(c + m);
        }
        next.retain(|&d| !seen[d]);
        if next.is_empty() {
            stack.pop();
            continue;
        }
        let d = next[rng.below(next.len())];
        seen[d] = true;
        open(&mut g, d);
        // The wall between c and d opens along the corridor.
        let (a, b) = (c.min(d), c.max(d));
        let (x, y) = (1 + (a % m) * pitch, 1 + (a / m) * pitch);
        if b == a + 1 {
            g.fill(x + corridor, y, x + pitch, y + corridor, false);
        } else {
            g.fill(x, y + corridor, x + corridor, y + pitch, false);
        }
        stack.push(d);
    }
    g
}

/// Each cell blocked with probability `percent` %.
pub fn random(n: usize, percent: usize, rng: &mut Rng) -> Grid {
    let mut g = Grid::new(n, n, false);
    for b in g.blocked.iter_mut() {
        *b = rng.below(100) < percent;
    }
    g
}

/// Rooms `room` cells square behind one-cell walls, each wall with a door 2–5 cells wide
/// (most walls; some closed), and a few blocks of furniture in each room.
pub fn rooms(n: usize, room: usize, rng: &mut Rng) -> Grid {
    let mut g = Grid::new(n, n, false);
    let pitch = room + 1;
    for k in (0..n).step_by(pitch) {
        g.fill(k, 0, k + 1, n, true);
        g.fill(0, k, n, k + 1, true);
    }
    let m = n.div_ceil(pitch);
    for ry in 0..m {
        for rx in 0..m {
            let (x, y) = (rx * pitch, ry * pitch);
            for vertical in [true, false] {
                if rng.below(5) == 0 {
                    continue;
                }
                let (w, at) = (
                    2 + rng.below(4),
                    1 + rng.below(room.saturating_sub(6).max(1)),
                );
                if vertical {
                    g.fill(x, y + at, x + 1, y + at + w, false);
                } else {
                    g.fill(x + at, y, x + at + w, y + 1, false);
                }
            }
            for _ in 0..rng.below(4) {
                let (fx, fy) = (x + 3 + rng.below(room - 6), y + 3 + rng.below(room - 6));
                let (fw, fh) = (1 + rng.below(3), 1 + rng.below(3));
                g.fill(fx, fy, fx + fw, fy + fh, true);
            }
        }
    }
    g
}

/// A Moving AI map file's text and the longest problem of its `.scen` beside it
/// (`NAME.scen`; [sx, sy, gx, gy]), for the profiling examples (examples/).
pub fn longest_scen_problem(name: &str) -> (String, [usize; 4]) {
    let text = std::fs::read_to_string(name).expect("the .map file");
    let scen = std::fs::read_to_string(format!("{name}.scen")).expect("its .map.scen");
    let mut rows: Vec<(f64, [usize; 4])> = (scen.lines().skip(1))
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            let c = |i: usize| f.get(i)?.parse::<usize>().ok();
            Some((f.get(8)?.parse().ok()?, [c(4)?, c(5)?, c(6)?, c(7)?]))
        })
        .collect();
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    (text, rows[0].1)
}
