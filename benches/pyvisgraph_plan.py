#!/usr/bin/env python3
"""turnpath vs pyvisgraph (PyPI) on the same scene, in the same run.

Creates a venv at target/bench-venv with pyvisgraph if missing, writes the benchmark
scene(s) to target/bench-scenes/ (benches/scene_gen.py, the generator benches/plan.rs
also uses), times pyvisgraph's visibility-graph build + shortest path, times
`turnpath plan --bench N` (release build) on the same file, and prints a Markdown section.
Usage: python3 benches/pyvisgraph_plan.py [N_VERTICES ...]   (default: 1000)
"""
import json, os, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VENV = os.path.join(ROOT, "target", "bench-venv")
PY = os.path.join(VENV, "bin", "python")


def ensure_venv():
    if not os.path.exists(PY):
        subprocess.run([sys.executable, "-m", "venv", VENV], check=True)
    if subprocess.run([PY, "-c", "import pyvisgraph"], capture_output=True).returncode != 0:
        # pyvisgraph imports tqdm without declaring it.
        subprocess.run([PY, "-m", "pip", "install", "--quiet", "pyvisgraph", "tqdm"], check=True)


def time_pyvisgraph(path):
    code = r'''
import json, sys, time
import pyvisgraph as vg
s = json.load(open(sys.argv[1]))
polys = [[vg.Point(x, y) for x, y in o] for o in s["obstacles"]]
t0 = time.perf_counter()
g = vg.VisGraph()
g.build(polys, workers=1, status=False)
t1 = time.perf_counter()
path = g.shortest_path(vg.Point(*s["start"]), vg.Point(*s["goal"]))
t2 = time.perf_counter()
length = sum(((a.x - b.x) ** 2 + (a.y - b.y) ** 2) ** 0.5 for a, b in zip(path, path[1:]))
print(json.dumps({"build_ms": (t1 - t0) * 1e3, "path_ms": (t2 - t1) * 1e3, "length": length}))
'''
    out = subprocess.run([PY, "-c", code, path], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def turnpath_binary():
    exe = os.path.join(ROOT, "target", "release", "turnpath")
    if not os.path.exists(exe):
        subprocess.run(["cargo", "build", "--release", "--bin", "turnpath"], cwd=ROOT, check=True)
    return exe


def main():
    sizes = [int(a) for a in sys.argv[1:]] or [1000]
    sys.path.insert(0, os.path.join(ROOT, "benches"))
    from scene_gen import write_scene
    ensure_venv()
    exe = turnpath_binary()
    rows = []
    for n in sizes:
        path = write_scene(n, os.path.join(ROOT, "target", "bench-scenes"))
        ours = json.loads(subprocess.run([exe, "plan", path, "--bench", "31"], check=True, capture_output=True, text=True).stdout)
        theirs = time_pyvisgraph(path)
        py_total = theirs["build_ms"] + theirs["path_ms"]
        rows.append((n, ours, theirs, py_total))
    print("\n### Planner vs pyvisgraph (same scene, same run)\n")
    print("| vertices | turnpath plan ms (median of 31) | pyvisgraph build + path ms | ratio | turnpath length | pyvisgraph length |")
    print("|---:|---:|---:|---:|---:|---:|")
    for n, ours, theirs, py_total in rows:
        t = ours["timing_ms"]["total"]
        print(f"| {n} | {t:.2f} | {py_total:.0f} | {py_total / t:.0f}× | {ours['length']:.4f} | {theirs['length']:.4f} |")


if __name__ == "__main__":
    main()
