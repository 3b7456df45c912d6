#!/usr/bin/env python3
"""Reference for bench/study/null_calibration: the same null observer model (every μ equal,
σ = 1; ties within 0.2 of a column's first value, at most 3 per column; the six-item row task
strict), simulated in numpy and tested with scipy 1.10's own functions, without the server.
Prints the pairwise rejection rates at α = 0.05 per task type and test.

scipy.stats.wilcoxon: zero_method 'wilcox', two-sided, mode 'auto' as scipy 1.10 (exact for
n ≤ 50 without zeros, ignoring tied |d| in the exact distribution; normal approximation with the
tie-corrected variance otherwise). mannwhitneyu: 'auto' (asymptotic with ties), continuity on.

  /usr/bin/python3 bench/study/null_rates_scipy.py [--panels 300] [--observers 50] [--seed 1]
"""
import argparse
import itertools

import numpy as np
from scipy import stats


def rank_items(x, k, tie):
    """Mid-ranks of one observer's ranking: decreasing x, greedy ties as observer.cpp."""
    order = np.argsort(-x, kind="stable")
    positions = np.empty(len(x))
    group, top, pos = 0, None, 0
    for idx in order:
        if top is not None and group < k and top - x[idx] < tie:
            group += 1
        else:
            pos, group, top = pos + 1, 1, x[idx]
        positions[idx] = pos
    return stats.rankdata(positions)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--panels", type=int, default=300)
    ap.add_argument("--observers", type=int, default=50)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    rng = np.random.default_rng(a.seed)
    tasks = {"column_ranking": (10, 3, 0.2, 2), "row_ranking": (6, 1, 0.0, 1)}
    for name, (n, k, tie, per_panel) in tasks.items():
        sr = rs = pairs = 0
        for _ in range(a.panels * per_panel):
            r = np.array([rank_items(rng.standard_normal(n), k, tie) for _ in range(a.observers)])
            for i, j in itertools.combinations(range(n), 2):
                d = r[:, i] - r[:, j]
                pairs += 1
                if np.any(d != 0) and stats.wilcoxon(r[:, i], r[:, j]).pvalue < 0.05:
                    sr += 1
                if stats.mannwhitneyu(r[:, i], r[:, j]).pvalue < 0.05:
                    rs += 1
        print(f"{name}: {pairs} pairs, signed-rank {sr / pairs:.4f}, rank-sum {rs / pairs:.4f}")


if __name__ == "__main__":
    main()
