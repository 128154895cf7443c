"""Deterministic benchmark scenes: n/10 disjoint convex 10-gons on a jittered grid.
The same generator is in benches/plan.rs and benches/wasm_plan.mjs (coordinates rounded
to 1e-3 so every language writes the same numbers)."""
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

def write_scene(n, directory="target/bench-scenes"):
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, f"disjoint_{n}.json")
    with open(path, "w") as f:
        json.dump(disjoint_scene(n), f, separators=(",", ":"))
    return path

if __name__ == "__main__":
    for n in (1000, 5000):
        print(write_scene(n))
