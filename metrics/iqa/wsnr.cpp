// CSF-weighted SNR with the contrast sensitivity function of Damera-Venkata's halftoning
// toolbox (used by MeTriX MuX): Mannos-Sakrison, flattened below its peak, with the 3 dB
// diagonal dip of w = 0.7, on a grid of nfreq = 60 cycles/degree at the vertical Nyquist limit.
#include <cmath>
#include <complex>
#include <limits>

#include <opencv2/core.hpp>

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

// Σ |CSF · FFT(plane)|² with the CSF laid out as fftshift places it.
double weighted_power(const cv::Mat& plane) {
  cv::Mat spectrum;
  cv::dft(plane, spectrum, cv::DFT_COMPLEX_OUTPUT);
  const int w = plane.cols, h = plane.rows;
  double sum = 0;
  for (int r = 0; r < h; ++r) {
    const auto* row = spectrum.ptr<cv::Vec2d>(r);
    const int sr = (r + h / 2) % h;
    for (int c = 0; c < w; ++c) {
      const int sc = (c + w / 2) % w;
      const double k = csf(sc, sr, w, h);
      sum += k * k * (row[c][0] * row[c][0] + row[c][1] * row[c][1]);
    }
  }
  return sum;
}

}  // namespace

double wsnr(const LumaImage& ref, const LumaImage& dist) {
  detail::check_pair(ref, dist, 8, "WSNR");
  cv::Mat r(ref.height, ref.width, CV_64F), e(ref.height, ref.width, CV_64F);
  bool identical = true;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      r.at<double>(y, x) = ref.at(x, y);
      e.at<double>(y, x) = ref.at(x, y) - dist.at(x, y);
      identical = identical && ref.at(x, y) == dist.at(x, y);
    }
  if (identical) return std::numeric_limits<double>::infinity();
  return 10 * std::log10(weighted_power(r) / weighted_power(e));
}

}  // namespace percept::metrics
