// The gallery: every class in both exemplars is a real texture (values in [0, 1], contrast),
// tileable (the wrap-around seam no rougher than the interior, and a negative control that
// the measure catches a seam), deterministic, and S1 is not S2.
#include <gtest/gtest.h>

#include <cmath>

#include "percept/render/patterns/gallery.hpp"
#include "percept/render/patterns/tileability.hpp"

namespace pt = percept::render::patterns;

namespace {

struct Case {
  pt::MediumClass medium;
  int variant;
};

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (pt::MediumClass m : pt::all_classes())
    for (int v : {1, 2}) cases.push_back({m, v});
  return cases;
}

std::string name(const Case& c) {
  return pt::class_name(c.medium) + " S" + std::to_string(c.variant);
}

pt::Image crop(const pt::Image& image, int size) {
  pt::Image out(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) out.at(x, y) = image.at(x, y);
  return out;
}

}  // namespace

TEST(Gallery, TenClassesWithNames) {
  ASSERT_EQ(pt::all_classes().size(), 10u);
  for (pt::MediumClass m : pt::all_classes()) {
    EXPECT_EQ(pt::class_from_name(pt::class_name(m)), m);
    EXPECT_FALSE(pt::class_label(m).empty());
  }
  EXPECT_THROW(pt::class_from_name("charcoal"), std::invalid_argument);
  EXPECT_THROW(pt::make_medium({pt::MediumClass::grid, 3, 64, 1}), std::invalid_argument);
}

TEST(Gallery, EveryTextureHasContrastWithinUnitRange) {
  for (const Case& c : all_cases()) {
    const pt::Image t = pt::make_medium({c.medium, c.variant, 256, 1});
    ASSERT_EQ(t.width, 256);
    ASSERT_EQ(t.height, 256);
    const pt::Moments m = pt::moments(t);
    EXPECT_GT(m.stddev, 0.02) << name(c);
    EXPECT_GT(m.mean, 0.1) << name(c);
    EXPECT_LT(m.mean, 0.95) << name(c);
    for (float v : t.pixels) ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << name(c);
  }
}

TEST(Gallery, SeamIsNoRougherThanTheInterior) {
  // The bound: the mean squared difference across the wrap-around seam is at most the largest
  // over the 255 interior neighbour pairs, in both directions, and at most 4 times their median
  // plus the 99th percentile (a seam on a line edge of the grid is legitimately in the tail).
  for (const Case& c : all_cases()) {
    const pt::Image t = pt::make_medium({c.medium, c.variant, 256, 3});
    for (bool columns : {true, false}) {
      const pt::SeamStatistics s = pt::seam_statistics(t, columns);
      EXPECT_LE(s.seam, s.interior_max) << name(c) << (columns ? " columns" : " rows");
      EXPECT_LE(s.seam, 4 * s.interior_median + s.interior_p99) << name(c);
    }
    EXPECT_TRUE(pt::looks_tileable(t)) << name(c);
  }
}

TEST(Gallery, SeamMeasureCatchesANonTileableCrop) {
  // Negative control: a 3/4 crop of a tile does not wrap; the measure must see it. (On the
  // smooth classes: for textures made of sharp marks, two unrelated columns are no rougher
  // than the sharpest interior edge, so only the median-based bound can tell.)
  for (pt::MediumClass m :
       {pt::MediumClass::noise, pt::MediumClass::paint, pt::MediumClass::irregular}) {
    for (int variant : {1, 2}) {
      const pt::Image t = crop(pt::make_medium({m, variant, 256, 3}), 192);
      EXPECT_FALSE(pt::looks_tileable(t)) << pt::class_name(m) << variant;
    }
  }
}

TEST(Gallery, SameSeedSamePixelsOtherSeedOtherTexture) {
  for (const Case& c : all_cases()) {
    const pt::Image a = pt::make_medium({c.medium, c.variant, 96, 77});
    const pt::Image b = pt::make_medium({c.medium, c.variant, 96, 77});
    EXPECT_EQ(a.pixels, b.pixels) << name(c);
    if (c.medium == pt::MediumClass::grid) continue;  // a grid's lines do not move with the seed
    const pt::Image other = pt::make_medium({c.medium, c.variant, 96, 78});
    EXPECT_NE(a.pixels, other.pixels) << name(c);
  }
}

TEST(Gallery, SetTwoIsAnotherExemplarNotACopy) {
  for (pt::MediumClass m : pt::all_classes()) {
    const pt::Image s1 = pt::make_medium({m, 1, 128, 5});
    const pt::Image s2 = pt::make_medium({m, 2, 128, 5});
    double diff = 0.0;
    for (std::size_t i = 0; i < s1.pixels.size(); ++i)
      diff += std::abs(s1.pixels[i] - s2.pixels[i]);
    EXPECT_GT(diff / static_cast<double>(s1.pixels.size()), 0.02) << pt::class_name(m);
  }
}

TEST(Gallery, ClassSeedsAreDistinctPerClass) {
  std::vector<std::uint64_t> seeds;
  for (pt::MediumClass m : pt::all_classes()) seeds.push_back(pt::class_seed(1, m));
  std::sort(seeds.begin(), seeds.end());
  EXPECT_EQ(std::adjacent_find(seeds.begin(), seeds.end()), seeds.end());
}
