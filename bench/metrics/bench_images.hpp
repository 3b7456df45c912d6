#pragma once
// Test textures for the metric benchmarks: the images named by PERCEPT_BENCH_A / _B (written by
// compare_skimage.py, so both tools time the same pixels), or deterministic smooth noise.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "percept/metrics/image_io.hpp"
#include "percept/metrics/luma_image.hpp"

namespace percept::bench {

// Smooth random texture: white noise blurred by a box of radius r (three passes ≈ Gaussian),
// contrast-stretched to 0..255 and rounded.
inline metrics::LumaImage smooth_noise(int w, int h, unsigned seed, int r = 2) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  std::vector<double> v(static_cast<std::size_t>(w) * h), t(v.size());
  for (auto& p : v) p = n(rng);
  for (int pass = 0; pass < 3; ++pass) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double s = 0;
        for (int k = -r; k <= r; ++k) s += v[y * w + std::clamp(x + k, 0, w - 1)];
        t[y * w + x] = s / (2 * r + 1);
      }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double s = 0;
        for (int k = -r; k <= r; ++k) s += t[std::clamp(y + k, 0, h - 1) * w + x];
        v[y * w + x] = s / (2 * r + 1);
      }
  }
  double sd = 0;
  for (double p : v) sd += p * p;
  sd = std::sqrt(sd / v.size());
  for (auto& p : v) p = std::clamp(std::round(128 + 50 * p / sd), 0.0, 255.0);
  return metrics::make_luma(w, h, std::move(v));
}

inline metrics::LumaImage bench_image(const char* env, unsigned seed, int size = 2048) {
  if (const char* path = std::getenv(env)) return metrics::read_luma(path);
  return smooth_noise(size, size, seed);
}

}  // namespace percept::bench
