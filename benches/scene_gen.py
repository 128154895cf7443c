"""Deterministic benchmark scenes: n/10 disjoint convex 10-gons on a jittered grid, and
random convex polygons disjoint by rejection. The same generators are in
benches/common/scene_gen.rs and benches/scene_gen.mjs (coordinates rounded to 1e-3 so every
language writes the same numbers; pixel-area frame, y down)."""
import json, math, os

def minstd(seed):
    x = seed
    while True:
        x = (x * 48271) % 2147483647
        yield x / 2147483647.0

def disjoint_scene(n_vertices, seed=12345):
    r = minstd(seed)
    polys = n_vertices // 10
    cols = math.ceil(math.sqrt(polys))
    rows = math.ceil(polys / cols)
    obstacles = []
    for i in range(polys):
        cx = 100.0 * (i % cols + 0.5) + (next(r) - 0.5) * 20.0
        cy = 100.0 * (i // cols + 0.5) + (next(r) - 0.5) * 20.0
        rad = 25.0 + next(r) * 15.0
        rot = next(r) * 2.0 * math.pi
        obstacles.append([[round(cx + rad * math.cos(rot + 2 * math.pi * j / 10), 3),
                           round(cy + rad * math.sin(rot + 2 * math.pi * j / 10), 3)] for j in range(10)])
    return {"version": 1, "width": cols * 100.0, "height": rows * 100.0,
            "start": [0.0, 0.0], "goal": [cols * 100.0, rows * 100.0], "obstacles": obstacles}

def round3(x):
    # Rust's f64::round and JS's Math.round (half away from zero, positive here), not
    # Python's round(), which rounds the decimal value half to even.
    y = x * 1000.0
    f = math.floor(y)
    return (f + (1 if y - f >= 0.5 else 0)) / 1000.0

def random_scene(n_vertices, seed=54321):
    """Exactly n_vertices vertices in random convex polygons (3 to 10 corners on a tilted
    ellipse of random size, aspect and position), disjoint by rejection of bounding circles
    closer than 2 px (see benches/common/scene_gen.rs)."""
    r = minstd(seed)
    side = math.ceil(math.sqrt(n_vertices / 6.5)) * 90.0
    obstacles, circles, total = [], [], 0
    while total < n_vertices:
        rest = n_vertices - total
        k = 3 + math.floor(next(r) * 8.0)
        if rest < k + 3:
            k = rest
        while True:
            rad = 10.0 + next(r) * 38.0
            cx = rad + 2.0 + next(r) * (side - 2.0 * rad - 4.0)
            cy = rad + 2.0 + next(r) * (side - 2.0 * rad - 4.0)
            if all((cx - x) * (cx - x) + (cy - y) * (cy - y) >= (rad + q + 2.0) * (rad + q + 2.0)
                   for x, y, q in circles):
                break
        circles.append((cx, cy, rad))
        aspect = 0.5 + 0.5 * next(r)
        tilt = next(r) * 2.0 * math.pi
        rot = next(r) * 2.0 * math.pi
        ct, st = math.cos(tilt), math.sin(tilt)
        poly = []
        for j in range(k):
            slot = j + 0.6 * (next(r) - 0.5)
            a = rot + 2.0 * math.pi * slot / k
            u, v = rad * math.cos(a), rad * aspect * math.sin(a)
            poly.append([round3(cx + u * ct - v * st), round3(cy + u * st + v * ct)])
        obstacles.append(poly)
        total += k
    return {"version": 1, "width": side, "height": side,
            "start": [0.0, 0.0], "goal": [side, side], "obstacles": obstacles}

GENERATORS = {"disjoint": disjoint_scene, "random": random_scene}

def write_scene(n, directory="target/bench-scenes", kind="disjoint"):
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, f"{kind}_{n}.json")
    with open(path, "w") as f:
        json.dump(GENERATORS[kind](n), f, separators=(",", ":"))
    return path

if __name__ == "__main__":
    for kind in GENERATORS:
        for n in (1000, 5000, 20000):
            print(write_scene(n, kind=kind))
