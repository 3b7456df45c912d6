// Periodic Poisson-disk points: the minimum distance holds across the wrap, the set is close to
// maximal, deterministic. Reference: random sequential adsorption saturates at a disc coverage
// of 0.547 (Feder 1980), 0.603 of the hexagonal packing's count; dart throwing with k = 30
// reaches about nine tenths of that.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "percept/render/patterns/poisson_disk.hpp"

namespace pt = percept::render::patterns;

TEST(PoissonDisk, MinimumDistanceHoldsAcrossTheWrap) {
  const double period = 200.0, r = 9.0;
  const auto points = pt::periodic_poisson_disk(period, r, 3);
  ASSERT_GT(points.size(), 100u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_GE(points[i].x, 0.0);
    ASSERT_LT(points[i].x, period);
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const double dx = pt::wrapped_delta(points[i].x, points[j].x, period);
      const double dy = pt::wrapped_delta(points[i].y, points[j].y, period);
      ASSERT_GE(std::hypot(dx, dy), r * (1 - 1e-12)) << i << " " << j;
    }
  }
}

TEST(PoissonDisk, IsNearlyMaximal) {
  const double period = 300.0, r = 10.0;
  const auto points = pt::periodic_poisson_disk(period, r, 4);
  // Hexagonal packing of discs of diameter r: period² / (sqrt(3)/2 r²) points.
  const double densest = period * period / (std::sqrt(3.0) / 2 * r * r);
  EXPECT_GT(points.size() / densest, 0.5);
  EXPECT_LT(points.size() / densest, 0.603);
}

TEST(PoissonDisk, Deterministic) {
  const auto a = pt::periodic_poisson_disk(100, 7, 9), b = pt::periodic_poisson_disk(100, 7, 9);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].x, b[i].x);
  EXPECT_NE(pt::periodic_poisson_disk(100, 7, 10)[0].x, a[0].x);
}
