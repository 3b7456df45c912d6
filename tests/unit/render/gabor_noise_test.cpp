// Gabor noise against its analytic properties (Lagae et al. 2009): exact periodicity, the
// splatted tile equal to the point evaluation, the variance of eq. 10 (with the phase term),
// the autocorrelation of an anisotropic noise, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "percept/render/patterns/gabor_noise.hpp"

namespace pt = percept::render::patterns;
constexpr double pi = std::numbers::pi;

namespace {

pt::GaborParams params(double f0, double a, double omega, double spread, double phase = 0.0) {
  pt::GaborParams p;
  p.frequency = f0;
  p.bandwidth = a;
  p.orientation = omega;
  p.orientation_spread = spread;
  p.phase = phase;
  return p;
}

double sample_variance(const std::vector<double>& v) {
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return s / static_cast<double>(v.size());
}

}  // namespace

TEST(GaborNoise, IsExactlyPeriodic) {
  const pt::GaborNoise2D noise(params(0.07, 0.03, 0.4, 0.2), 42, 96.0);
  for (double x : {0.3, 17.9, 50.0, 95.2}) {
    for (double y : {1.1, 33.3, 80.8}) {
      const double v = noise(x, y);
      EXPECT_NEAR(noise(x + 96.0, y), v, 1e-12);
      EXPECT_NEAR(noise(x, y - 96.0), v, 1e-12);
      EXPECT_NEAR(noise(x + 192.0, y + 96.0), v, 1e-12);
    }
  }
}

TEST(GaborNoise, TileEqualsPointEvaluation) {
  // A kernel radius larger than half the period exercises the wrap-around of the splats.
  const pt::GaborNoise2D noise(params(0.1, 0.045, 1.0, 0.5), 7, 40.0);
  ASSERT_GT(noise.radius(), 20.0);
  const int size = 40;
  const std::vector<double> tile = noise.render_tile(size);
  const double sigma = std::sqrt(noise.variance());
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      ASSERT_NEAR(tile[y * size + x], noise(x + 0.5, y + 0.5), 1e-9 * sigma) << x << "," << y;
}

TEST(GaborNoise, VarianceMatchesLagaeEquation10WithPhase) {
  // F0/a = 0.3: the phase term exp(-2π F0²/a²) = 0.57 changes the variance by a factor 3.6
  // between the cosine and the sine kernels, so both branches are tested. Four seeds of 512²
  // pixels with a correlation length of 1/a = 10 px: sampling error about 2 %.
  for (double phase : {0.0, -pi / 2}) {
    double measured = 0.0, expected = 0.0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const pt::GaborNoise2D noise(params(0.03, 0.1, 0.3, pi, phase), seed, 512.0);
      measured += sample_variance(noise.render_tile(512)) / 4;
      expected = noise.variance();
    }
    EXPECT_NEAR(measured / expected, 1.0, 0.06) << "phase " << phase;
  }
}

TEST(GaborNoise, AnisotropicAutocorrelationIsTheKernelHarmonic) {
  // For an anisotropic noise, the autocorrelation along ω0 at lag d is
  // exp(-π a² d²/2) cos(2π F0 d) (the kernel's autocorrelation): negative at half a period.
  const double f0 = 1.0 / 16, a = 1.0 / 64;
  const int size = 512;
  double rho_half = 0.0, rho_full = 0.0;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const pt::GaborNoise2D noise(params(f0, a, 0.0, 0.0), seed, size);
    const std::vector<double> t = noise.render_tile(size);
    double c0 = 0.0, c8 = 0.0, c16 = 0.0;
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const double v = t[y * size + x];
        c0 += v * v;
        c8 += v * t[y * size + (x + 8) % size];
        c16 += v * t[y * size + (x + 16) % size];
      }
    }
    rho_half += c8 / c0 / 2;
    rho_full += c16 / c0 / 2;
  }
  EXPECT_NEAR(rho_half, -std::exp(-pi * a * a * 64 / 2), 0.08);
  EXPECT_NEAR(rho_full, std::exp(-pi * a * a * 256 / 2), 0.08);
}

TEST(GaborNoise, SameSeedSameNoiseOtherSeedOther) {
  const pt::GaborNoise2D a(params(0.1, 0.04, 0.0, pi), 5, 64.0),
      b(params(0.1, 0.04, 0.0, pi), 5, 64.0), c(params(0.1, 0.04, 0.0, pi), 6, 64.0);
  EXPECT_EQ(a.render_tile(64), b.render_tile(64));
  EXPECT_NE(a.render_tile(64), c.render_tile(64));
}

TEST(GaborNoise, NonPeriodicNoiseHasNoRepeat) {
  const pt::GaborNoise2D noise(params(0.1, 0.04, 0.0, pi), 3);
  EXPECT_NE(noise(5.0, 5.0), noise(5.0 + 64.0, 5.0));
  EXPECT_THROW(noise.render_tile(16), std::logic_error);
}

TEST(GaborNoise, RefusesBadParameters) {
  EXPECT_THROW(pt::GaborNoise2D(params(0.1, 0.0, 0.0, 0.0), 1), std::invalid_argument);
  EXPECT_THROW(pt::GaborNoise2D(params(-0.1, 0.1, 0.0, 0.0), 1), std::invalid_argument);
}
