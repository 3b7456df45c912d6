#!/usr/bin/python3
"""Side by side, in one run: Percept's GLCM + ACE and SSIM against scikit-image 0.19 on the
same two 2048×2048 textures (run with Debian's /usr/bin/python3).

  bench/metrics/compare_skimage.py [BUILD_DIR]   (default build/release)

scikit-image builds the same 2 × 40 matrices with graycomatrix, one call per explicit offset
(distance = |d|, angle = atan2(dy, dx), which its rounding maps back to (dx, dy) exactly), on
the image quantised as floor(v·32/256). SSIM: structural_similarity(gaussian_weights=True,
sigma=1.5, use_sample_covariance=False, data_range=255). Each side reports the best of five
runs (the least disturbed by other load on the machine); Percept uses all cores.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy.ndimage as ndi
from skimage.feature import graycomatrix
from skimage.metrics import structural_similarity

REPEATS = 5


def texture(seed, size=2048):
    rng = np.random.default_rng(seed)
    v = ndi.gaussian_filter(rng.normal(0, 1, (size, size)), 2.0)
    return np.clip(np.round(128 + 50 * v / v.std()), 0, 255).astype(np.uint8)


def write_pgm(path, img):
    with open(path, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (img.shape[1], img.shape[0]))
        f.write(img.tobytes())


def displacements(tnx=4, tny=4):
    return [(dx, 0) for dx in range(1, tnx + 1)] + [
        (dx, dy) for dy in range(1, tny + 1) for dx in range(-tnx, tnx + 1)]


def skimage_matrices(a, b):
    out = []
    for img in (a, b):
        q = (img.astype(np.uint16) * 32 >> 8).astype(np.uint8)
        for dx, dy in displacements():
            out.append(graycomatrix(q, [math.hypot(dx, dy)], [math.atan2(dy, dx)], levels=32))
    return out


def best(f):
    times = []
    for _ in range(REPEATS):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def percept_times(build, pa, pb):
    env = dict(os.environ, PERCEPT_BENCH_A=pa, PERCEPT_BENCH_B=pb)
    out = subprocess.run(
        [os.path.join(build, "bench/metrics/metrics_bench"),
         "--benchmark_filter=BM_Ace/32/4/4/|BM_Ssim/", "--benchmark_format=json",
         f"--benchmark_repetitions={REPEATS}", "--benchmark_min_time=0"],
        env=env, check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    pick = lambda name: min(b["real_time"] for b in runs if b["name"].startswith(name)) / 1e3
    return pick("BM_Ace/32/4/4"), pick("BM_Ssim")


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build/release"
    a, b = texture(1), texture(2)
    with tempfile.TemporaryDirectory() as tmp:
        pa, pb = os.path.join(tmp, "a.pgm"), os.path.join(tmp, "b.pgm")
        write_pgm(pa, a)
        write_pgm(pb, b)
        ours_ace, ours_ssim = percept_times(build, pa, pb)
    sk_glcm = best(lambda: skimage_matrices(a, b))
    fa, fb = a.astype(np.float64), b.astype(np.float64)
    sk_ssim = best(lambda: structural_similarity(
        fa, fb, gaussian_weights=True, sigma=1.5, use_sample_covariance=False, data_range=255))
    print(f"cores: {os.cpu_count()}, load average: {os.getloadavg()[0]:.1f}")
    print(f"GLCM+ACE 2048² pair, G=32, 40 displacements: percept {ours_ace * 1e3:.0f} ms, "
          f"skimage graycomatrix {sk_glcm * 1e3:.0f} ms, ratio {sk_glcm / ours_ace:.1f}x")
    print(f"SSIM 2048²: percept {ours_ssim * 1e3:.0f} ms, skimage {sk_ssim * 1e3:.0f} ms, "
          f"ratio {sk_ssim / ours_ssim:.1f}x")


if __name__ == "__main__":
    main()
