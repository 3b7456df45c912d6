#pragma once
// Template part of plane.hpp.
#include <algorithm>

namespace percept::metrics::detail {

template <std::size_t K, class F>
std::array<double, K> windowed_sum(const Plane& x, const Plane& y, const std::vector<double>& k,
                                   F f, unsigned threads) {
  const int n = static_cast<int>(k.size());
  const int ow = x.width - n + 1, oh = x.height - n + 1;
  constexpr int band = 32;
  const int bands = (oh + band - 1) / band;
  std::vector<std::array<double, K>> partial(static_cast<std::size_t>(bands));
  parallel_for(static_cast<std::size_t>(bands), threads, [&](std::size_t b) {
    const int r0 = static_cast<int>(b) * band;
    const int r1 = std::min(oh, r0 + band);
    const int rows = r1 - r0 + n - 1;
    // Horizontal pass of the five products over the input rows this band needs.
    std::vector<double> h(static_cast<std::size_t>(rows) * ow * 5);
    for (int r = 0; r < rows; ++r) {
      const double* px = x.row(r0 + r);
      const double* py = y.row(r0 + r);
      double* hr = h.data() + static_cast<std::size_t>(r) * ow * 5;
      for (int c = 0; c < ow; ++c) {
        double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
        for (int t = 0; t < n; ++t) {
          const double a = px[c + t], bb = py[c + t], w = k[t];
          sx += w * a;
          sy += w * bb;
          sxx += w * a * a;
          syy += w * bb * bb;
          sxy += w * a * bb;
        }
        double* o = hr + static_cast<std::size_t>(c) * 5;
        o[0] = sx, o[1] = sy, o[2] = sxx, o[3] = syy, o[4] = sxy;
      }
    }
    std::array<double, K> acc{};
    for (int r = r0; r < r1; ++r) {
      for (int c = 0; c < ow; ++c) {
        double m[5] = {0, 0, 0, 0, 0};
        for (int t = 0; t < n; ++t) {
          const double* o = h.data() + (static_cast<std::size_t>(r - r0 + t) * ow + c) * 5;
          const double w = k[t];
          for (int q = 0; q < 5; ++q) m[q] += w * o[q];
        }
        const auto v = f(Moments{m[0], m[1], m[2], m[3], m[4]});
        for (std::size_t q = 0; q < K; ++q) acc[q] += v[q];
      }
    }
    partial[b] = acc;
  });
  std::array<double, K> total{};
  for (const auto& p : partial)
    for (std::size_t q = 0; q < K; ++q) total[q] += p[q];
  return total;
}

}  // namespace percept::metrics::detail
