#!/usr/bin/python3
"""CPU replica of DST's procedural solid Gabor noise (renderer/shaders/method_solid_texture_frag.glsl,
gabor3): the same cells of one kernel radius, the same hash and draw order, normalised by the
analytic variance lambda/6 (2a^2)^(-3/2) (1 + exp(-2 pi F0^2/a^2)). Prints E[n^2] of one octave at
random points with its standard error, against the truncated kernel's share of the energy,
P(chi2_3 <= -4 ln t) (scipy). Used to rule out the normalisation as the cause of session 1's
"procedural variance 0.66x the raster's" (docs/methods.md). Run: /usr/bin/python3 this file."""
import math

import numpy as np
from scipy.stats import chi2

M = 0xFFFFFFFF


def h(x):
    x &= M
    x ^= x >> 16
    x = (x * 0x7FEB352D) & M
    x ^= x >> 15
    x = (x * 0x846CA68B) & M
    x ^= x >> 16
    return x


def draw(state):
    state = h(state + 0x9E3779B9)
    return state, (state >> 8) / 16777216.0


# The GL tests' pattern: F0 = 0.125 cycles/px, a = 0.06/px on a 64-px tile, 5 % truncation.
F, a, t, ipk = 0.125 * 64, 0.06 * 64, 0.05, 32
R = math.sqrt(-math.log(t) / math.pi) / a
lam = ipk / (4 / 3 * math.pi * R**3)
variance = lam / 6 * (2 * a * a) ** -1.5 * (1 + math.exp(-2 * math.pi * F * F / (a * a)))
d = (math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0)
seed = 12345


def gabor3(x):
    cell = [math.floor(v / R) for v in x]
    total = 0.0
    for k in (-1, 0, 1):
        for j in (-1, 0, 1):
            for i in (-1, 0, 1):
                c = (cell[0] + i, cell[1] + j, cell[2] + k)
                state = h(((c[0] & M) * 73856093) ^ ((c[1] & M) * 19349663) ^ ((c[2] & M) * 83492791) ^ seed)
                state, u = draw(state)
                for _ in range(int(lam * R**3 + u)):
                    state, rx = draw(state)
                    state, ry = draw(state)
                    state, rz = draw(state)
                    state, w = draw(state)
                    r = [x[0] - (c[0] + rx) * R, x[1] - (c[1] + ry) * R, x[2] - (c[2] + rz) * R]
                    r2 = r[0] ** 2 + r[1] ** 2 + r[2] ** 2
                    if r2 < R * R:
                        total += (2 * w - 1) * math.exp(-math.pi * a * a * r2) * math.cos(
                            2 * math.pi * F * (d[0] * r[0] + d[1] * r[1] + d[2] * r[2]))
    return total / math.sqrt(variance)


rng = np.random.default_rng(1)
values = np.array([gabor3(rng.uniform(-5, 5, 3)) for _ in range(3000)])
power = np.mean(values**2)
print(f"E[n^2] = {power:.4f} +- {np.std(values**2) / math.sqrt(len(values)):.4f}; "
      f"truncated energy share P(chi2_3 <= -4 ln t) = {chi2.cdf(-4 * math.log(t), 3):.5f}")
