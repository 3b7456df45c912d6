#include "wavelet97.hpp"

#include <stdexcept>

namespace percept::metrics::detail {
namespace {

// PyWavelets' bior4.4 decomposition filters (dec_lo, dec_hi): the CDF 9/7 pair with the
// low-pass summing to √2. Ten taps, the leading (and trailing) zeros included, because the
// output phase depends on the filter length.
constexpr std::array<double, 10> kLow = {0.0,
                                         0.03782845550726404,
                                         -0.023849465019556843,
                                         -0.11062440441843718,
                                         0.37740285561283066,
                                         0.8526986790088938,
                                         0.37740285561283066,
                                         -0.11062440441843718,
                                         -0.023849465019556843,
                                         0.03782845550726404};
constexpr std::array<double, 10> kHigh = {0.0,
                                          -0.06453888262869706,
                                          0.04068941760916406,
                                          0.41809227322161724,
                                          -0.7884856164055829,
                                          0.41809227322161724,
                                          0.04068941760916406,
                                          -0.06453888262869706,
                                          0.0,
                                          0.0};
constexpr int kTaps = static_cast<int>(kLow.size());

// Half-sample symmetric extension (… x1 x0 | x0 x1 … x(n-1) | x(n-1) x(n-2) …), period 2n.
int mirror(int i, int n) {
  const int p = 2 * n;
  i %= p;
  if (i < 0) i += p;
  return i < n ? i : p - 1 - i;
}

// out[i] = Σ_j h[j] · x[2i + 1 − j] along one line of n samples with stride `step`. Outputs
// whose taps all lie inside skip the mirroring.
void analyse_line(const double* x, int n, std::ptrdiff_t step, double* lo, double* hi,
                  std::ptrdiff_t out_step) {
  const int m = (n + kTaps - 1) / 2;
  for (int i = 0; i < m; ++i) {
    const int top = 2 * i + 1;  // the sample under tap 0; tap j reads top − j
    double a = 0, d = 0;
    if (top - (kTaps - 1) >= 0 && top < n) {
      const double* p = x + static_cast<std::ptrdiff_t>(top) * step;
      for (int j = 0; j < kTaps; ++j) {
        const double v = p[-j * step];
        a += kLow[j] * v;
        d += kHigh[j] * v;
      }
    } else {
      for (int j = 0; j < kTaps; ++j) {
        const double v = x[mirror(top - j, n) * step];
        a += kLow[j] * v;
        d += kHigh[j] * v;
      }
    }
    lo[i * out_step] = a;
    hi[i * out_step] = d;
  }
}

struct Split {
  Plane ll, lh, hl, hh;
};

// One level: along rows (x) first, then along columns (y).
Split analyse(const Plane& in) {
  const int w = (in.width + kTaps - 1) / 2, h = (in.height + kTaps - 1) / 2;
  Plane lo{w, in.height, PlaneValues(static_cast<std::size_t>(w) * in.height)};
  Plane hi = lo;
  for (int y = 0; y < in.height; ++y) analyse_line(in.row(y), in.width, 1, lo.row(y), hi.row(y), 1);
  auto columns = [&](const Plane& src, Plane& l, Plane& d) {
    l = Plane{w, h, PlaneValues(static_cast<std::size_t>(w) * h)};
    d = l;
    parallel_for(static_cast<std::size_t>(w), 0, [&](std::size_t x) {
      analyse_line(src.v.data() + x, in.height, w, l.v.data() + x, d.v.data() + x, w);
    });
  };
  Split s;
  columns(lo, s.ll, s.lh);  // low along x: LL and (low x, high y)
  columns(hi, s.hl, s.hh);  // high along x
  return s;
}

}  // namespace

std::vector<std::array<Plane, 3>> dwt97_details(const Plane& image, int levels) {
  if (image.width < 2 || image.height < 2) throw std::invalid_argument("DWT needs 2×2 pixels");
  std::vector<std::array<Plane, 3>> out;
  Plane approx = image;
  for (int s = 0; s < levels; ++s) {
    Split split = analyse(approx);
    out.push_back({std::move(split.lh), std::move(split.hl), std::move(split.hh)});
    approx = std::move(split.ll);
  }
  return out;
}

}  // namespace percept::metrics::detail
