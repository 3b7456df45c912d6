// CPU maths of the methods: the DST octave weights (§6.2 constraints), zoom cycles far from 1,
// the NPR Gabor LOD weights (eq. 7.9) and the prefix property of the per-triangle points, the
// x-toon map and threshold.
#include <cmath>

#include <gtest/gtest.h>

#include "methods/npr_gabor_noise.hpp"
#include "methods/octave_weights.hpp"
#include "styles/style.hpp"

namespace percept::render {
namespace {

TEST(DstWeights, SumToOneAndKeepTheThreeConstraints) {
  for (int i = 0; i <= 1000; ++i) {
    const double s = i / 1000.0;
    const auto a = dst_weights(s);
    EXPECT_NEAR(a[0] + a[1] + a[2] + a[3], 1.0, 1e-15) << s;
    for (double v : a) EXPECT_GE(v, 0.0) << s;
  }
  const auto start = dst_weights(0.0), end = dst_weights(1.0);
  EXPECT_EQ(start[0], 0.0);         // the first octave appears at the start of the cycle
  EXPECT_NEAR(end[3], 0.0, 1e-16);  // the last disappears at its end
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(end[static_cast<std::size_t>(i)], start[static_cast<std::size_t>(i) + 1], 1e-16);
}

TEST(ZoomCycle, ExactAtPowersOfTwoAndFarFromOne) {
  for (int k = -60; k <= 60; ++k) {
    const auto c = zoom_cycle(std::ldexp(1.0, k));
    EXPECT_EQ(c.k, k);
    EXPECT_EQ(c.s, 0.0);
    const auto d = zoom_cycle(std::ldexp(1.5, k));  // log2(1.5) = 0.58496...
    EXPECT_EQ(d.k, k);
    EXPECT_NEAR(d.s, std::log2(1.5), 1e-15);
  }
  for (double z : {1e-6, 3.3e-4, 0.7, 1.0, 12.0, 1e6, 1e12}) {
    const auto c = zoom_cycle(z);
    EXPECT_GE(c.s, 0.0);
    EXPECT_LT(c.s, 1.0);
    EXPECT_NEAR(std::ldexp(std::exp2(c.s), c.k), z, 1e-14 * z);
  }
  // Just below a power of two: s close to 1, k below.
  const auto below = zoom_cycle(std::nextafter(8.0, 0.0));
  EXPECT_EQ(below.k, 2);
  EXPECT_GT(below.s, 0.999999);
}

TEST(VariancePreserving, FactorKeepsUnitVarianceOfIndependentLayers) {
  const auto a = dst_weights(0.3);
  const double f = variance_preserving_factor(a);
  double var = 0;
  for (double w : a) var += w * w * f * f;
  EXPECT_NEAR(var, 1.0, 1e-15);
}

TEST(NprLod, SquaredWeightsSumToNEverywhere) {
  for (double n : {1e-9, 0.01, 0.5, 0.999, 1.0, 1.5, 2.0, 3.0, 4.0, 7.9, 8.0, 8.1, 1000.0, 1024.0,
                   1e6 + 0.5}) {
    const auto lod = lod_weights(n);
    const double sum = static_cast<double>(lod.full) +
                       static_cast<double>(lod.count - lod.full) * lod.alpha * lod.alpha;
    EXPECT_NEAR(sum, n, 1e-9 * std::max(1.0, n)) << n;
    if (n >= 1) {
      // M is the power of two at or below N (eq. 7.9, not eq. 7.3's ceiling).
      EXPECT_LE(static_cast<double>(lod.full), n);
      EXPECT_GT(2.0 * static_cast<double>(lod.full), n);
      EXPECT_EQ(lod.full & (lod.full - 1), 0u);
      EXPECT_EQ(lod.count, 2 * lod.full);
    } else {
      EXPECT_EQ(lod.count, 1u);
    }
  }
  EXPECT_EQ(lod_weights(0.0).count, 0u);
}

TEST(NprLod, ContinuousAcrossPowersOfTwo) {
  // Just below 2M: 2M points, the second half at α → 1. At and just above 2M: 4M points, the
  // new half at α → 0. The effective weights of points 0..2M−1 agree within 1e-6.
  for (double m : {1.0, 2.0, 64.0, 4096.0}) {
    const double n = 2 * m;
    const auto below = lod_weights(n * (1 - 1e-12)), at = lod_weights(n);
    EXPECT_NEAR(below.alpha, 1.0, 1e-5);
    EXPECT_EQ(at.full, below.count);
    EXPECT_NEAR(at.alpha, 0.0, 1e-12);
  }
  // N → 1 from below and above: one point of weight → 1 versus 2 points (1, α → 0).
  EXPECT_NEAR(lod_weights(1 - 1e-12).alpha, 1.0, 1e-6);
  EXPECT_NEAR(lod_weights(1.0).alpha, 0.0, 1e-12);
}

TEST(NprPoints, PrefixPropertyAndUniformBarycentrics) {
  patterns::GaborParams g;
  const auto few = triangle_points(7, 2, 1234, 5, g);
  const auto many = triangle_points(7, 2, 1234, 4096, g);
  for (std::size_t k = 0; k < few.size(); ++k) {
    EXPECT_EQ(few[k].b1, many[k].b1);
    EXPECT_EQ(few[k].b2, many[k].b2);
    EXPECT_EQ(few[k].weight, many[k].weight);
  }
  // Inside the triangle, uniform: mean barycentric 1/3 each (±0.02 with 4096 points).
  double m1 = 0, m2 = 0;
  for (const auto& p : many) {
    EXPECT_GE(p.b1, 0.0);
    EXPECT_GE(p.b2, 0.0);
    EXPECT_LE(p.b1 + p.b2, 1.0);
    m1 += p.b1;
    m2 += p.b2;
  }
  EXPECT_NEAR(m1 / 4096, 1.0 / 3, 0.02);
  EXPECT_NEAR(m2 / 4096, 1.0 / 3, 0.02);
  // Another triangle draws other points.
  EXPECT_NE(triangle_points(7, 2, 1235, 1, g)[0].b1, few[0].b1);
}

TEST(Styles, ThresholdIsTheErfSigmoid) {
  EXPECT_DOUBLE_EQ(threshold(0.5, 25, 0.5), 0.5);
  EXPECT_NEAR(threshold(0.6, 25, 0.5), (std::erf(2.5) + 1) / 2, 1e-15);
  EXPECT_LT(threshold(0.4, 25, 0.5), 1e-3);
}

TEST(Styles, XtoonMapHasMoreInkInDarkerTones) {
  StyleSpec style;
  style.kind = StyleKind::xtoon;
  const int P = 64, D = 16;
  const auto map = xtoon_map(style, P, D);
  auto ink = [&](int row) {
    double sum = 0;
    for (int i = 0; i < P; ++i) sum += 1 - map[static_cast<std::size_t>(row * P + i)];
    return sum;
  };
  for (int j = 1; j < D; ++j) EXPECT_LT(ink(j), ink(j - 1)) << j;
  for (int j = 0; j < D; ++j)
    for (int i = 1; i < P; ++i)
      EXPECT_GE(map[static_cast<std::size_t>(j * P + i)],
                map[static_cast<std::size_t>(j * P + i - 1)]);
}

}  // namespace
}  // namespace percept::render
