#pragma once
// Template part of plane.hpp.
#include <algorithm>

namespace percept::metrics::detail {

// out[c] = Σ_t k[t] · in[c + t], c < n: written tap by tap so the compiler vectorises over c.
inline void correlate_row(const double* in, const std::vector<double>& k, int n, double* out) {
  std::fill(out, out + n, 0.0);
  for (std::size_t t = 0; t < k.size(); ++t) {
    const double w = k[t];
    const double* src = in + t;
    for (int c = 0; c < n; ++c) out[c] += w * src[c];
  }
}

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
    const std::size_t plane = static_cast<std::size_t>(rows) * ow;
    // Horizontal pass of x, y, x², y², xy over the input rows this band needs: h[q][row][c].
    std::vector<double> h(plane * 5);
    std::vector<double> product(static_cast<std::size_t>(x.width) * 3);
    double* xx = product.data();
    double* yy = xx + x.width;
    double* xy = yy + x.width;
    for (int r = 0; r < rows; ++r) {
      const double* px = x.row(r0 + r);
      const double* py = y.row(r0 + r);
      for (int c = 0; c < x.width; ++c) {
        xx[c] = px[c] * px[c];
        yy[c] = py[c] * py[c];
        xy[c] = px[c] * py[c];
      }
      const std::size_t o = static_cast<std::size_t>(r) * ow;
      correlate_row(px, k, ow, h.data() + o);
      correlate_row(py, k, ow, h.data() + plane + o);
      correlate_row(xx, k, ow, h.data() + 2 * plane + o);
      correlate_row(yy, k, ow, h.data() + 3 * plane + o);
      correlate_row(xy, k, ow, h.data() + 4 * plane + o);
    }
    std::array<double, K> acc{};
    std::vector<double> m(static_cast<std::size_t>(ow) * 5);
    for (int r = r0; r < r1; ++r) {
      std::fill(m.begin(), m.end(), 0.0);
      for (int q = 0; q < 5; ++q) {
        double* out = m.data() + static_cast<std::size_t>(q) * ow;
        for (int t = 0; t < n; ++t) {
          const double w = k[t];
          const double* src = h.data() + q * plane + static_cast<std::size_t>(r - r0 + t) * ow;
          for (int c = 0; c < ow; ++c) out[c] += w * src[c];
        }
      }
      for (int c = 0; c < ow; ++c) {
        const auto v = f(Moments{m[c], m[ow + c], m[2 * ow + c], m[3 * ow + c], m[4 * ow + c]});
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
