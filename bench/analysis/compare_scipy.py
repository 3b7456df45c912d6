#!/usr/bin/python3
"""Side-by-side benchmark of one task's full analysis: percept (C++) against scipy 1.10 + numpy,
on the same machine in the same run, with the same data.

Task: 10,000 judges x 20 items (ties allowed), Kendall's W, thesis z-scores, Thurstone Case V with
200 bootstrap samples, the 190 pairwise rank-sum tests and Shapiro-Wilk of the proportions.
The scipy side is written as a careful user would (vectorised numpy; Case V by trust-region
Newton with the analytic gradient and Hessian). Results are cross-checked before timing counts.

    /usr/bin/python3 bench/analysis/compare_scipy.py build/release/bench/analysis/analysis_bench_task
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy
from scipy import stats

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests",
                                "fixtures", "analysis"))
from generate import case_v_fit as fixture_case_v_fit  # noqa: E402

JUDGES, ITEMS, B, SEED = 10000, 20, 200, 7
PRIOR = 0.5


def make_positions(rng):
    latent = np.linspace(0, 3, ITEMS)
    seen = latent[None, :] + rng.normal(0, 1, (JUDGES, ITEMS))
    # columns of tied items: quantise what each judge sees
    return np.floor(-seen * 2.5)


def case_v_fit(wins):
    # The same scipy fit that made the Case V fixtures, at the bench's looser tolerance.
    return fixture_case_v_fit(wins, PRIOR, gtol=1e-10)


def scipy_task(P):
    t = {}
    t0 = time.perf_counter()
    R = stats.rankdata(P, axis=1)
    t["ranks"] = time.perf_counter() - t0
    s = time.perf_counter()
    m, n = R.shape
    chi2, p_w = stats.friedmanchisquare(*R.T)
    W = chi2 / (m * (n - 1))
    t["kendall_w"] = time.perf_counter() - s
    s = time.perf_counter()
    mean_rank = R.mean(0)
    p = (n - mean_rank) / (n - 1)
    z = (p - p.mean()) / p.std(ddof=1)
    t["thesis"] = time.perf_counter() - s
    s = time.perf_counter()
    # per-judge outcome of every pair (1 win, 0.5 tie), flattened: wins = multiplicities @ T
    T = ((R[:, :, None] < R[:, None, :]) + 0.5 * (R[:, :, None] == R[:, None, :])).reshape(m, -1)
    T = T.astype(np.float64)
    wins = T.sum(0).reshape(n, n)
    np.fill_diagonal(wins, 0)
    q = case_v_fit(wins)
    rng = np.random.default_rng(SEED)
    boot = []
    for _ in range(B):
        mult = np.bincount(rng.integers(0, m, m), minlength=m).astype(np.float64)
        wb = (mult @ T).reshape(n, n)
        np.fill_diagonal(wb, 0)
        boot.append(case_v_fit(wb))
    boot = np.array(boot)
    lo, hi = np.percentile(boot, [2.5, 97.5], axis=0)
    t["case_v"] = time.perf_counter() - s
    s = time.perf_counter()
    pair_p = [stats.mannwhitneyu(R[:, a], R[:, b]).pvalue
              for a in range(n) for b in range(a + 1, n)]
    t["pairwise"] = time.perf_counter() - s
    s = time.perf_counter()
    sw = stats.shapiro(p)
    t["shapiro"] = time.perf_counter() - s
    t["total"] = time.perf_counter() - t0
    return t, {"W": W, "p_W": p_w, "z": z, "case_v_z": q, "ci_low_z": lo, "ci_high_z": hi,
               "pair_p": np.array(pair_p), "shapiro_W": sw.statistic}


def main():
    exe = sys.argv[1] if len(sys.argv) > 1 else "build/release/bench/analysis/analysis_bench_task"
    rng = np.random.default_rng(SEED)
    P = make_positions(rng)
    with tempfile.TemporaryDirectory() as tmp:
        csv = os.path.join(tmp, "ranks.csv")
        with open(csv, "w") as f:
            f.write(",".join("item%02d" % i for i in range(ITEMS)) + "\n")
            for row in P:
                f.write(",".join("%d" % v for v in row) + "\n")
        ours = json.loads(subprocess.run([exe, csv, "--bootstrap", str(B), "--repeat", "3"],
                                         check=True, capture_output=True, text=True).stdout)
    best = None
    for _ in range(2):  # best of 2 for scipy
        t, res = scipy_task(P)
        if best is None or t["total"] < best[0]["total"]:
            best = (t, res)
    t, res = best

    # Cross-check: same numbers (bootstrap intervals differ by resampling noise only).
    def rel(a, b):
        a, b = np.asarray(a, float), np.asarray(b, float)
        return float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300)))
    checks = {
        "W": rel(ours["W"], res["W"]),
        "p_W": rel(ours["p_W"], res["p_W"]),
        "z": float(np.max(np.abs(np.array(ours["z"]) - res["z"]))),
        "case_v_z": float(np.max(np.abs(np.array(ours["case_v_z"]) - res["case_v_z"]))),
        "pair_p": rel(ours["pair_p"], res["pair_p"]),
        "ci_width_ratio": float(np.median((np.array(ours["ci_high_z"]) - ours["ci_low_z"]) /
                                          (res["ci_high_z"] - res["ci_low_z"]))),
    }
    print("task: %d judges x %d items, Case V bootstrap B = %d (scipy %s, numpy %s)" %
          (JUDGES, ITEMS, B, scipy.__version__, np.__version__))
    print("%-10s %12s %12s %8s" % ("step", "percept s", "scipy s", "ratio"))
    for k in ["ranks", "kendall_w", "thesis", "case_v", "pairwise", "shapiro", "total"]:
        a, b = ours["seconds"][k], t[k]
        print("%-10s %12.6f %12.6f %8.1f" % (k, a, b, b / a if a > 0 else float("inf")))
    print("agreement:", json.dumps(checks))
    ok = (checks["W"] < 1e-12 and checks["z"] < 1e-12 and checks["case_v_z"] < 1e-6 and
          checks["pair_p"] < 1e-9)
    print("results agree" if ok else "RESULTS DIFFER")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
