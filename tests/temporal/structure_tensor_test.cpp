// Flatness statistics against analytic answers: on a sinusoid of frequency (fx, fy), the
// structure-tensor estimator gives φ = sqrt(sin²(2π fx) + sin²(2π fy)) / 2π (central
// differences; the blur attenuates J and ∇J alike), θ = the wave direction, anisotropy 1.
#include <gtest/gtest.h>

#include "percept/metrics/temporal.hpp"

namespace t = percept::metrics::temporal;

namespace {

constexpr double kPi = 3.14159265358979323846;

cv::Mat sinusoid(double f, double degrees, int size = 192) {
  const double th = degrees * kPi / 180, fx = f * std::cos(th), fy = f * std::sin(th);
  cv::Mat m(size, size, CV_32F);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      m.at<float>(y, x) = static_cast<float>(0.5 + 0.3 * std::cos(2 * kPi * (fx * x + fy * y)));
  return m;
}

TEST(TemporalStructureTensor, SinusoidFrequencyOrientationAnisotropy) {
  // The window must span a few periods (σw f ≥ 1/4): the local mean of a coarser wave moves
  // inside the window and the variance comes out low. Period 32 needs σw = 16.
  for (double f : {1.0 / 32, 1.0 / 16, 1.0 / 8})
    for (double deg : {0.0, 30.0, 45.0, 100.0, -60.0}) {
      t::Options o;
      o.sigma_w = f < 1.0 / 20 ? 16 : 8;
      const auto r = t::reference_stats(sinusoid(f, deg), o);
      const double th = deg * kPi / 180;
      const double gx = std::sin(2 * kPi * f * std::cos(th)),
                   gy = std::sin(2 * kPi * f * std::sin(th));
      const double expected = std::hypot(gx, gy) / (2 * kPi);
      EXPECT_NEAR(r.frequency / expected, 1.0, 3e-3) << f << " " << deg;
      // Central differences see the direction (sin 2πfx, sin 2πfy).
      double d = std::fmod(std::abs(r.orientation - std::atan2(gy, gx)), kPi);
      EXPECT_LT(std::min(d, kPi - d) * 180 / kPi, 0.5) << f << " " << deg;
      EXPECT_GT(r.anisotropy, 0.99) << f << " " << deg;
    }
}

TEST(TemporalStructureTensor, FlatnessOfTheReferenceItselfAndOfAScaledCopy) {
  t::Options o;
  o.sigma_w = 16;
  const auto ref = t::reference_stats(sinusoid(1.0 / 16, 30), o);
  const cv::Mat all(192, 192, CV_8U, cv::Scalar(255));
  const auto same = t::flatness(sinusoid(1.0 / 16, 30), all, ref, o);
  // 0.01: the mirrored border breaks the wave's phase in a band of ~σw, which the mean sees.
  EXPECT_LT(same.scale, 0.01) << same.scale;
  EXPECT_LT(same.orientation, 0.5);
  const auto half = t::flatness(sinusoid(1.0 / 32, 30), all, ref, o);  // one octave lower
  EXPECT_NEAR(half.scale, 1.0, 0.02);
  const auto turned = t::flatness(sinusoid(1.0 / 16, 75), all, ref, o);
  EXPECT_NEAR(turned.orientation, 45.0, 0.5);
  // A mask: only the masked half is measured, and a different pattern outside does not leak.
  cv::Mat mixed = sinusoid(1.0 / 16, 30), mask = cv::Mat::zeros(192, 192, CV_8U);
  sinusoid(1.0 / 4, 120)(cv::Rect(96, 0, 96, 192)).copyTo(mixed(cv::Rect(96, 0, 96, 192)));
  mask(cv::Rect(0, 0, 96, 192)).setTo(255);
  const auto left = t::flatness(mixed, mask, ref, o);
  EXPECT_LT(left.scale, 0.01) << left.scale;
}

}  // namespace
