#!/usr/bin/env python3
"""OpenCV's pipeline on the same images as benches/detect.rs, in the same run.

cvtColor(BGRA→GRAY) + Otsu threshold + findContours(RETR_EXTERNAL, CHAIN_APPROX_SIMPLE)
+ approxPolyDP(ε = 1 % of the perimeter), after decoding, median ms. Also OpenCV's vertex
error on the 1024×768 Table 2 image, and the ratio of turnpath's medians (read from
target/bench-detect-native.json and target/bench-detect-wasm.json, written earlier in the
same `make bench`) to OpenCV's. Prints one Markdown section.

Runs itself inside target/bench-venv (created with opencv-python-headless and numpy when
missing).
"""
import json
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
VENV = os.path.join(ROOT, "target", "bench-venv")
VPY = os.path.join(VENV, "bin", "python")
IMAGES = os.path.join(ROOT, "target", "bench-images")
SIZES = [(1024, 768), (2048, 1536), (4096, 3072)]


def ensure_venv():
    if os.path.realpath(sys.prefix) == os.path.realpath(VENV):
        return
    if not os.path.exists(VPY):
        print("creating", VENV, "(opencv-python-headless, numpy)", file=sys.stderr)
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
        subprocess.check_call([VPY, "-m", "pip", "install", "-q", "opencv-python-headless", "numpy"],
                              stdout=sys.stderr)
    os.execv(VPY, [VPY, os.path.abspath(__file__)] + sys.argv[1:])


def pipeline(cv2, bgra):
    gray = cv2.cvtColor(bgra, cv2.COLOR_BGRA2GRAY)
    t, binary = cv2.threshold(gray, 0, 255, cv2.THRESH_BINARY_INV + cv2.THRESH_OTSU)
    contours, _ = cv2.findContours(binary, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    return [cv2.approxPolyDP(c, 0.01 * cv2.arcLength(c, True), True) for c in contours]


def vertex_errors(polys, truth):
    """Each true vertex to the nearest vertex of the polygon nearest its centroid.
    OpenCV's contour points are pixel indices; +0.5 puts them in turnpath's frame."""
    errors, counts_ok = [], True
    found = [[(p[0][0] + 0.5, p[0][1] + 0.5) for p in poly] for poly in polys if len(poly) >= 3]
    for t in truth:
        cx = sum(p[0] for p in t) / len(t)
        cy = sum(p[1] for p in t) / len(t)
        best = min(found, key=lambda f: (sum(p[0] for p in f) / len(f) - cx) ** 2
                   + (sum(p[1] for p in f) / len(f) - cy) ** 2)
        counts_ok &= len(best) == len(t)
        for v in t:
            errors.append(min(((v[0] - p[0]) ** 2 + (v[1] - p[1]) ** 2) ** 0.5 for p in best))
    return errors, counts_ok


def main():
    ensure_venv()
    import cv2  # noqa: E402

    def load(name):
        path = os.path.join(ROOT, "target", name)
        try:
            with open(path) as f:
                return json.load(f)
        except (OSError, ValueError):
            return {}

    native, wasm = load("bench-detect-native.json"), load("bench-detect-wasm.json")
    cli = os.path.join(ROOT, "target", "release", "turnpath")
    have_cli = os.path.exists(cli)
    print(f"### OpenCV {cv2.__version__} (cvtColor + Otsu + findContours + approxPolyDP) beside turnpath, same images\n")
    print(f"OpenCV with {cv2.getNumThreads()} threads and with 1; the ratios use the faster OpenCV figure "
          "(below 1: turnpath faster). 'interleaved' runs `turnpath detect --bench` (release build) in "
          "alternating rounds with OpenCV, so both see the same machine load; the other turnpath columns "
          "come from the criterion and wasm pieces earlier in this run.\n")
    print("| image | OpenCV ms | OpenCV 1 thread | turnpath interleaved | ratio | turnpath native | ratio | turnpath wasm | ratio |")
    print("|---|---|---|---|---|---|---|---|---|")

    def time_opencv(img, runs, threads):
        cv2.setNumThreads(threads)
        for _ in range(3):
            pipeline(cv2, img)
        times = []
        for _ in range(runs):
            t0 = time.perf_counter()
            pipeline(cv2, img)
            times.append((time.perf_counter() - t0) * 1000)
        return statistics.median(times)

    def time_turnpath(path, runs):
        out = subprocess.run([cli, "detect", path, "--bench", str(runs)], capture_output=True, text=True)
        if out.returncode != 0:
            return None
        return json.loads(out.stdout)["timing_ms"]["total"]

    default_threads = cv2.getNumThreads()
    for w, h in SIZES:
        path = os.path.join(IMAGES, f"stars-{w}x{h}.png")
        img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
        if img is None:
            print(f"| {w}×{h} | missing {path} (run cargo bench --bench detect) | | | | | | | |")
            continue
        runs = 100 if w <= 1024 else (30 if w <= 2048 else 10)
        multi, single, ours = [], [], []
        for _ in range(3):  # alternating rounds
            multi.append(time_opencv(img, runs, default_threads))
            single.append(time_opencv(img, runs, 1))
            if have_cli:
                t = time_turnpath(path, runs)
                if t is not None:
                    ours.append(t)
        cv2.setNumThreads(default_threads)
        m, s1 = statistics.median(multi), statistics.median(single)
        ocv = min(m, s1)
        key = f"{w}x{h}"
        inter = statistics.median(ours) if ours else None
        n, wm = native.get(key), wasm.get(key)
        fmt = lambda v: f"{v:.3f}" if v is not None else "—"
        ratio = lambda v: f"{v / ocv:.2f}" if v is not None else "—"
        print(f"| {w}×{h} | {m:.3f} | {s1:.3f} | {fmt(inter)} | {ratio(inter)} | {fmt(n)} | {ratio(n)} | {fmt(wm)} | {ratio(wm)} |")
    print()
    path = os.path.join(IMAGES, "stars-1024x768.png")
    img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if img is not None:
        with open(os.path.join(ROOT, "tests", "data", "table2.json")) as f:
            truth = json.load(f)["objects"]
        errors, ok = vertex_errors(pipeline(cv2, img), truth)
        print(f"OpenCV vertex error on the 1024×768 Table 2 image: mean {statistics.mean(errors):.3f} px, "
              f"max {max(errors):.3f} px, vertex counts {'all right' if ok else 'WRONG for some objects'}.\n")


if __name__ == "__main__":
    main()
