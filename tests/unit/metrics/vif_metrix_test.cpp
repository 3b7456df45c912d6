// The spatial sp5Filters steerable pyramid (buildSpyr / corrDn 'reflect1') behind
// `vif --variant metrix` and `ifc --variant metrix`: the taps' exact symmetries, corrDn's
// index conventions, the near-perfect reconstruction the sp5 design gives, and the bands, VIF
// and IFC against tests/fixtures/metrics/make_vif_metrix_fixtures.py (a NumPy reading of
// buildSpyr.m, corrDn, vifvec.m and ifcvec.m). Tolerances: bands 1e-12 relative to the band's
// largest magnitude, VIF and IFC 1e-9 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "percept/core/errors.hpp"
#include "percept/metrics/iqa.hpp"
#include "sp5_filters.hpp"
#include "spatial_steerable_pyramid.hpp"

using namespace percept::metrics;
using detail::Filter2D;
using detail::Plane;
using detail::PlaneValues;

namespace {

const nlohmann::json& reference() {
  static const nlohmann::json doc = [] {
    std::ifstream in(std::string(PERCEPT_FIXTURE_DIR) + "/metrics/vif_metrix_reference.json");
    return nlohmann::json::parse(in);
  }();
  return doc;
}

LumaImage image(const std::string& name) {
  const auto& j = reference()["images"][name];
  return make_luma(j["width"], j["height"], j["pixels"].get<std::vector<double>>(), j["bits"]);
}

Plane random_plane(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 255);
  Plane p{w, h, PlaneValues(static_cast<std::size_t>(w) * h)};
  for (double& v : p.v) v = u(rng);
  return p;
}

// A smooth texture with fine noise, as an 8-bit picture would be.
Plane texture(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 6);
  Plane p{w, h, PlaneValues(static_cast<std::size_t>(w) * h)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      p.row(y)[x] = 128 + 50 * std::sin(x * 0.21 + seed) * std::cos(y * 0.13) +
                    30 * std::sin((x + 2 * y) * 0.05) + n(rng);
  return p;
}

// g(r, c) = sign · f(map(r, c)) for every tap, exactly.
template <class Map>
bool related(const Filter2D& g, const Filter2D& f, double sign, Map map) {
  for (int r = 0; r < f.size; ++r)
    for (int c = 0; c < f.size; ++c) {
      const auto [mr, mc] = map(r, c, f.size - 1);
      if (g.at(r, c) != sign * f.at(mr, mc)) return false;
    }
  return true;
}

struct RC {
  int r, c;
};
const auto transpose = [](int r, int c, int) { return RC{c, r}; };
const auto flip_lr = [](int r, int c, int n) { return RC{r, n - c}; };
const auto flip_ud = [](int r, int c, int n) { return RC{n - r, c}; };
const auto rotate180 = [](int r, int c, int n) { return RC{n - r, n - c}; };
// numpy.rot90 (a quarter turn counter-clockwise as printed): g(r, c) = f(c, n − r).
const auto quarter_turn = [](int r, int c, int n) { return RC{c, n - r}; };

}  // namespace

TEST(VifMetrixPyramid, Sp5TapsHaveTheirExactSymmetries) {
  const auto& f = detail::sp5_filters();
  EXPECT_EQ(f.lo0.size, 5);
  EXPECT_EQ(f.hi0.size, 9);
  EXPECT_EQ(f.lo.size, 9);
  // The low-pass and high-pass filters are symmetric under both flips and transposition.
  for (const Filter2D* k : {&f.lo0, &f.hi0, &f.lo}) {
    EXPECT_TRUE(related(*k, *k, 1, transpose));
    EXPECT_TRUE(related(*k, *k, 1, flip_lr));
    EXPECT_TRUE(related(*k, *k, 1, flip_ud));
  }
  // Odd-order derivatives: every band filter is antisymmetric under a half turn.
  for (const auto& b : f.band) {
    EXPECT_EQ(b.size, 7);
    EXPECT_TRUE(related(b, b, -1, rotate180));
  }
  // Band 1 is a horizontal derivative (odd in x, even in y), band 4 = band 1 turned a quarter
  // (the vertical derivative); bands 2, 3 (30°, 60°) turn into 5, 6, and mirror into 6, 5;
  // band 3 is band 2 transposed with the sign changed.
  EXPECT_TRUE(related(f.band[0], f.band[0], -1, flip_lr));
  EXPECT_TRUE(related(f.band[0], f.band[0], 1, flip_ud));
  for (int b = 0; b < 3; ++b)
    EXPECT_TRUE(related(f.band[b + 3], f.band[b], 1, quarter_turn)) << "band " << b + 1;
  EXPECT_TRUE(related(f.band[5], f.band[1], 1, flip_lr));
  EXPECT_TRUE(related(f.band[4], f.band[2], 1, flip_lr));
  EXPECT_TRUE(related(f.band[2], f.band[1], -1, transpose));
  // Band 1's 7 values listed first in sp5Filters.m are its first *column* (column-major
  // reshape in buildSpyrLevs.m): 0.00277643 at the top left, 0.01455399 in the middle row.
  EXPECT_EQ(f.band[0].at(0, 0), 0.00277643);
  EXPECT_EQ(f.band[0].at(3, 0), 0.01455399);
  EXPECT_EQ(f.band[0].at(0, 1), -0.00986904);
  // Sums: the band filters have no DC response; lofilt (2× the printed taps) sums to 2.
  for (const auto& b : f.band) {
    double sum = 0;
    for (double t : b.taps) sum += t;
    EXPECT_NEAR(sum, 0, 1e-15);
  }
  double lo = 0;
  for (double t : f.lo.taps) lo += t;
  EXPECT_NEAR(lo, 2, 1e-6);
}

TEST(VifMetrixPyramid, CorrDnIsCorrelationWithReflect1Borders) {
  // A 3×3 filter with distinct taps on a 6×5 ramp-free random plane, computed by definition.
  Filter2D f{3, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
  const Plane in = random_plane(6, 5, 1);
  auto at = [&](int y, int x) {
    auto refl = [](int i, int n) { return i < 0 ? -i : i >= n ? 2 * (n - 1) - i : i; };
    return in.row(refl(y, in.height))[refl(x, in.width)];
  };
  for (int step : {1, 2}) {
    const Plane out = detail::corr_dn_reflect1(in, f, step);
    EXPECT_EQ(out.width, (6 + step - 1) / step);
    EXPECT_EQ(out.height, (5 + step - 1) / step);
    for (int y = 0; y < out.height; ++y)
      for (int x = 0; x < out.width; ++x) {
        double s = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) s += f.at(a, b) * at(y * step + a - 1, x * step + b - 1);
        EXPECT_NEAR(out.row(y)[x], s, 1e-12) << step << " " << x << "," << y;
      }
  }
  // Correlation, not convolution: an impulse comes out as the filter rotated by a half turn.
  Plane delta{7, 7, PlaneValues(49, 0.0)};
  delta.row(3)[3] = 1;
  const Plane r = detail::corr_dn_reflect1(delta, f, 1);
  EXPECT_EQ(r.row(2)[2], 9);
  EXPECT_EQ(r.row(4)[4], 1);
  EXPECT_EQ(r.row(2)[4], 7);
  // The same result on one thread and on several.
  const Plane big = random_plane(131, 77, 2);
  const auto& band = detail::sp5_filters().band[1];
  EXPECT_EQ(detail::corr_dn_reflect1(big, band, 2, 1).v,
            detail::corr_dn_reflect1(big, band, 2, 4).v);
}

TEST(VifMetrixPyramid, UpConvIsTheTransposeOfCorrDnAwayFromTheBorders) {
  // <A x, y> = <x, Aᵀ y> when y vanishes near the borders (no reflection involved), for the
  // decimating low-pass and for a band filter (upConv convolves where corrDn correlates).
  const auto& sp5 = detail::sp5_filters();
  for (int step : {1, 2}) {
    const Filter2D& f = step == 2 ? sp5.lo : sp5.band[2];
    const Plane x = random_plane(41, 37, 3);
    const Plane ax = detail::corr_dn_reflect1(x, f, step);
    Plane y = random_plane(ax.width, ax.height, 4);
    const int margin = 8 / step + 1;
    for (int r = 0; r < y.height; ++r)
      for (int c = 0; c < y.width; ++c)
        if (r < margin || c < margin || r >= y.height - margin || c >= y.width - margin)
          y.row(r)[c] = 0;
    const Plane aty = detail::up_conv_reflect1(y, f, step, 41, 37);
    double lhs = 0, rhs = 0;
    for (std::size_t i = 0; i < ax.v.size(); ++i) lhs += ax.v[i] * y.v[i];
    for (std::size_t i = 0; i < x.v.size(); ++i) rhs += x.v[i] * aty.v[i];
    EXPECT_NEAR(lhs, rhs, 1e-10 * std::abs(lhs)) << "step " << step;
  }
}

TEST(VifMetrixPyramid, SizesAndHeightFollowBuildSpyr) {
  EXPECT_EQ(detail::spatial_pyramid_max_levels(72, 72), 4);
  EXPECT_EQ(detail::spatial_pyramid_max_levels(71, 90), 3);
  EXPECT_EQ(detail::spatial_pyramid_max_levels(90, 71), 3);
  EXPECT_EQ(detail::spatial_pyramid_max_levels(8, 100), 0);
  EXPECT_EQ(reference()["too_small"]["max_levels"].get<int>(), 3);
  const auto p = detail::spatial_steerable_pyramid(random_plane(73, 75, 5), 4);
  EXPECT_EQ(p.highpass.width, 73);
  const int widths[] = {73, 37, 19, 10}, heights[] = {75, 38, 19, 10};
  for (int level = 0; level < 4; ++level)
    for (const auto& band : p.bands[level]) {
      EXPECT_EQ(band.width, widths[level]);
      EXPECT_EQ(band.height, heights[level]);
    }
  EXPECT_EQ(p.lowpass.width, 5);
  EXPECT_EQ(p.lowpass.height, 5);
  EXPECT_THROW(detail::spatial_steerable_pyramid(random_plane(71, 90, 6), 4),
               std::invalid_argument);
  // Selecting bands computes the same bands, and only those.
  const Plane t = random_plane(80, 81, 7);
  const auto all = detail::spatial_steerable_pyramid(t, 4);
  const auto some = detail::spatial_steerable_pyramid(t, 4, {0, 3});
  EXPECT_TRUE(some.highpass.v.empty());
  EXPECT_TRUE(some.lowpass.v.empty());
  for (int level = 0; level < 4; ++level)
    for (int b = 0; b < 6; ++b) {
      if (b == 0 || b == 3)
        EXPECT_EQ(some.bands[level][b].v, all.bands[level][b].v);
      else
        EXPECT_TRUE(some.bands[level][b].v.empty());
    }
}

TEST(VifMetrixPyramid, CollapseNearlyReconstructs) {
  // reconSpyr with upConv 'reflect1' returns the image up to the sp5 design's error, which
  // the 8-decimal taps leave at a few per cent per frequency (gains 0.99–1.07 through 4 levels
  // on periodic sinusoids, measured in NumPy). Measured here on a 257×241 texture (values
  // ≈ 0..255; odd sizes keep reflect1's parity at every level):
  //   1 level:  relative RMS 4.7e-3, max |error| 4.8 (1.75 more than 64 pixels from the edges)
  //   4 levels: relative RMS 2.9e-2, max |error| 41  (2.8 inside)
  // The interior errors are the design's (the same pyramid with periodic borders gives 1.75
  // and 2.9); the larger ones at the borders come from reflect1 itself: the odd band filters
  // turn an evenly reflected image into oddly reflected bands, which upConv reflects evenly.
  // Pinned with some headroom.
  const Plane img = texture(257, 241, 8);
  struct Bound {
    int levels;
    double rel_rms, worst, inner;
  };
  for (const Bound bound : {Bound{1, 6e-3, 6, 2.5}, Bound{4, 3.5e-2, 50, 3.5}}) {
    const auto p = detail::spatial_steerable_pyramid(img, bound.levels);
    const Plane back = detail::spatial_collapse(p);
    ASSERT_EQ(back.v.size(), img.v.size());
    double err2 = 0, sig2 = 0, worst = 0, inner = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const double e = back.row(y)[x] - img.row(y)[x];
        err2 += e * e;
        sig2 += img.row(y)[x] * img.row(y)[x];
        worst = std::max(worst, std::abs(e));
        if (x >= 64 && x < img.width - 64 && y >= 64 && y < img.height - 64)
          inner = std::max(inner, std::abs(e));
      }
    const double rel_rms = std::sqrt(err2 / sig2);
    std::printf("%d levels: relative RMS error %.3g, max |error| %.3g (interior %.3g)\n",
                bound.levels, rel_rms, worst, inner);
    EXPECT_LT(rel_rms, bound.rel_rms) << bound.levels;
    EXPECT_LT(worst, bound.worst) << bound.levels;
    EXPECT_LT(inner, bound.inner) << bound.levels;
  }
  // A constant of 100 comes back within 1.5 (measured: max error 1.32, mean −0.17; lo0filt
  // passes DC with gain 0.99918 and lofilt's four polyphase parts differ by ≈ 4 %).
  Plane flat{97, 89, PlaneValues(97 * 89, 100.0)};
  const Plane back = detail::spatial_collapse(detail::spatial_steerable_pyramid(flat, 4));
  double worst_flat = 0;
  for (double v : back.v) worst_flat = std::max(worst_flat, std::abs(v - 100));
  EXPECT_LT(worst_flat, 1.5);
  EXPECT_GT(worst_flat, 0.5);  // not exact: the design's error, not a bug hidden by luck
}

TEST(VifMetrixReference, BandsMatchTheNumPyBuildSpyr) {
  for (const auto& p : reference()["pyramids"]) {
    const auto img = image(p["image"]);
    const auto pyr = detail::spatial_steerable_pyramid(detail::to_plane(img), p["levels"]);
    for (const auto& b : p["bands"]) {
      const int index = b["index"];
      const Plane& mine = index == 0    ? pyr.highpass
                          : index == 25 ? pyr.lowpass
                                        : pyr.bands[(index - 1) / 6][(index - 1) % 6];
      const auto expected = b["values"].get<std::vector<double>>();
      ASSERT_EQ(mine.width, b["width"].get<int>()) << index;
      ASSERT_EQ(mine.height, b["height"].get<int>()) << index;
      double scale = 0, worst = 0;
      for (std::size_t i = 0; i < expected.size(); ++i) {
        scale = std::max(scale, std::abs(expected[i]));
        worst = std::max(worst, std::abs(mine.v[i] - expected[i]));
      }
      EXPECT_LE(worst, 1e-12 * scale) << p["image"] << " band " << index;
    }
  }
}

TEST(VifMetrixReference, VifAndIfcMatchTheNumPyVifvecAndIfcvec) {
  ASSERT_GE(reference()["pairs"].size(), 12u);
  for (const auto& c : reference()["pairs"]) {
    const auto ref = image(c["ref"]);
    const auto dist = c["dist"].is_null()
                          ? ref
                          : make_luma(ref.width, ref.height, c["dist"].get<std::vector<double>>());
    const std::string what = c["ref"].get<std::string>() + " " + c["kind"].get<std::string>();
    const double v = vif(ref, dist, VifVariant::metrix), i = ifc(ref, dist, VifVariant::metrix);
    EXPECT_NEAR(v, c["vif"].get<double>(), 1e-9 * std::abs(c["vif"].get<double>())) << what;
    // Identical images: vv is a rounding residue of ss_y − g·cov (≈ 1e-13) next to ifcvec.m's
    // 1e-10 guard, so IFC depends on the summation order; 1e-6 there, 1e-9 elsewhere.
    const double tol = c["kind"] == "identical" ? 1e-6 : 1e-9;
    EXPECT_NEAR(i, c["ifc"].get<double>(), tol * std::abs(c["ifc"].get<double>())) << what;
    // The default pyramid gives other values.
    if (c["kind"] != "identical") {
      EXPECT_GT(std::abs(vif(ref, dist) - v), 1e-4) << what;
    }
  }
}

TEST(VifMetrixReference, NeedsTheSizeBuildSpyrAllows) {
  const auto a = image("texture_72x72");
  EXPECT_NO_THROW(vif(a, a, VifVariant::metrix));
  const auto small = make_luma(71, 90, std::vector<double>(71 * 90, 7.0));
  EXPECT_THROW(vif(small, small, VifVariant::metrix), percept::UsageError);
  EXPECT_THROW(ifc(small, small, VifVariant::metrix), percept::UsageError);
  EXPECT_NO_THROW(vif(small, small));  // the frequency pyramid takes 65×65 and up
}
