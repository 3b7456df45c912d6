// CSF-weighted SNR with the contrast sensitivity function of Damera-Venkata's halftoning
// toolbox (used by MeTriX MuX): Mannos-Sakrison, flattened below its peak, with the 3 dB
// diagonal dip of w = 0.7, on a grid of nfreq = 60 cycles/degree at the vertical Nyquist limit.
// As in MeTriX MuX's wsnr_modified.m, only the error spectrum is weighted; the signal power
// is the plain Σ|FFT(ref)|².
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include "dft.hpp"
#include "percept/metrics/iqa.hpp"
#include "plane.hpp"

namespace percept::metrics {
namespace {

// CSF value at the fftshift-ed position (column c, row r) of a W×H spectrum (csf.m).
double csf(int c, int r, int width, int height) {
  constexpr double nfreq = 60, w = 0.7;
  const double fx = (c - width / 2.0 + 0.5) / height * 2 * nfreq;
  const double fy = (r - height / 2.0 + 0.5) / height * 2 * nfreq;
  double radial = std::hypot(fx, fy);
  const double angle = std::atan2(fy, fx);
  radial /= (1 - w) / 2 * std::cos(4 * angle) + (1 + w) / 2;
  if (radial < 7.8909) return 0.9809;
  return 2.6 * (0.0192 + 0.114 * radial) * std::exp(-std::pow(0.114 * radial, 1.1));
}

// Σ |CSF · FFT(plane)|² with the CSF laid out as fftshift places it (plane: h×w, row-major).
double weighted_power(const std::vector<double>& plane, int w, int h, bool weighted) {
  const auto spectrum = detail::dft_of_real(plane.data(), h, w);
  double sum = 0;
  for (int r = 0; r < h; ++r) {
    const detail::Complex* row = spectrum.data() + static_cast<std::size_t>(r) * w;
    const int sr = (r + h / 2) % h;
    for (int c = 0; c < w; ++c) {
      const int sc = (c + w / 2) % w;
      const double k = weighted ? csf(sc, sr, w, h) : 1.0;
      sum += k * k * (row[c].real() * row[c].real() + row[c].imag() * row[c].imag());
    }
  }
  return sum;
}

}  // namespace

double wsnr(const LumaImage& ref, const LumaImage& dist) {
  detail::check_pair(ref, dist, 8, "WSNR");
  const int w = ref.width, h = ref.height;
  std::vector<double> r(static_cast<std::size_t>(w) * h), e(r.size());
  bool identical = true;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      r[i] = ref.at(x, y);
      e[i] = ref.at(x, y) - dist.at(x, y);
      identical = identical && ref.at(x, y) == dist.at(x, y);
    }
  if (identical) return std::numeric_limits<double>::infinity();
  // As metrix_wsnr: the signal power is not weighted, only the error.
  return 10 * std::log10(weighted_power(r, w, h, false) / weighted_power(e, w, h, true));
}

}  // namespace percept::metrics
