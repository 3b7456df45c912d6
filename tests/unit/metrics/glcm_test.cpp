// GLCM, displacement set and ACE: contracts and properties that the fixtures do not cover.
#include <gtest/gtest.h>

#include <mutex>
#include <random>
#include <set>
#include <thread>

#include "common/parallel.hpp"
#include "glcm/pass_plan.hpp"
#include "percept/core/errors.hpp"
#include "percept/metrics/ace.hpp"
#include "percept/metrics/glcm.hpp"
#include "percept/metrics/haralick.hpp"

using namespace percept::metrics;

namespace {
LumaImage random_image(int w, int h, unsigned seed, int bits = 8) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> v(0, bits == 16 ? 65535 : 255);
  std::vector<double> px(static_cast<std::size_t>(w) * h);
  for (auto& p : px) p = v(rng);
  return make_luma(w, h, std::move(px), bits);
}
}  // namespace

TEST(Displacements, ThesisSetHasTngclVectors) {
  for (int tnx = 0; tnx <= 5; ++tnx)
    for (int tny = 0; tny <= 5; ++tny) {
      if (tnx + tny == 0) continue;
      const auto d = thesis_displacements(tnx, tny);
      EXPECT_EQ(d.size(), static_cast<std::size_t>(2 * tnx * tny + tnx + tny));
      for (std::size_t i = 0; i < d.size(); ++i)
        for (std::size_t j = i + 1; j < d.size(); ++j) EXPECT_FALSE(d[i] == d[j]);
      for (const auto& v : d) {
        EXPECT_TRUE(v.dy > 0 || (v.dy == 0 && v.dx > 0));  // one of each ± pair
        EXPECT_LE(std::abs(v.dx), tnx);
        EXPECT_LE(v.dy, tny);
      }
    }
  EXPECT_EQ(thesis_displacements(4, 4).size(), 40u);
  EXPECT_THROW(thesis_displacements(0, 0), percept::UsageError);
  EXPECT_THROW(thesis_displacements(-1, 2), percept::UsageError);
}

TEST(Glcm, HandComputedExample) {
  // The 4×4 example of Haralick et al. 1973 (levels 0..3, displacement (1, 0)).
  const auto img = make_luma(4, 4, {0, 0, 1, 1, 0, 0, 1, 1, 0, 2, 2, 2, 2, 2, 3, 3}, 8);
  LumaImage q = img;
  q.bits = 8;
  // With G = 256 the levels are the values themselves.
  const auto g = glcm(q, 256, {1, 0});
  EXPECT_EQ(g.pairs, 12u);
  EXPECT_EQ(g.counts[0 * 256 + 0], 2u);
  EXPECT_EQ(g.counts[0 * 256 + 1], 2u);
  EXPECT_EQ(g.counts[0 * 256 + 2], 1u);
  EXPECT_EQ(g.counts[1 * 256 + 1], 2u);
  EXPECT_EQ(g.counts[2 * 256 + 2], 3u);
  EXPECT_EQ(g.counts[2 * 256 + 3], 1u);
  EXPECT_EQ(g.counts[3 * 256 + 3], 1u);
  const auto s = glcm(q, 256, {1, 0}, true);
  EXPECT_EQ(s.pairs, 24u);
  EXPECT_EQ(s.counts[0], 4u);
  EXPECT_EQ(s.counts[1], 2u);
  EXPECT_EQ(s.counts[256], 2u);
}

TEST(Glcm, NegativeDisplacementIsTheTranspose) {
  const auto img = random_image(37, 23, 3);
  const auto a = glcm(img, 16, {3, 2});
  const auto b = glcm(img, 16, {-3, -2});
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) EXPECT_EQ(a.counts[i * 16 + j], b.counts[j * 16 + i]);
}

TEST(Glcm, QuantisationOf16BitAndFloatImages) {
  const auto img16 = make_luma(4, 1, {0, 4095, 4096, 65535}, 16);
  EXPECT_EQ(quantise(img16, 16), (GrayLevels{0, 0, 1, 15}));
  // Float images: q = floor(v·G), values outside [0, 1) clamp to the end levels.
  const auto f = make_luma(5, 1, {-0.5, 0.0, 0.49, 0.999, 1.0}, 0);
  EXPECT_EQ(quantise(f, 4), (GrayLevels{0, 0, 1, 3, 3}));
  EXPECT_THROW(quantise(f, 1), percept::UsageError);
  EXPECT_THROW(quantise(f, 65537), percept::UsageError);
}

TEST(Glcm, MatricesTooLargeForMemoryAreRefused) {
  const auto img = random_image(20, 20, 1, 16);
  EXPECT_NO_THROW(glcm(img, 1024, {1, 0}));  // 8 MiB
  EXPECT_THROW(glcm(img, 65536, {1, 0}), percept::UsageError);
  AceOptions o;
  o.levels = 8192;  // 80 matrices of 512 MiB
  EXPECT_THROW(ace(img, img, o), percept::UsageError);
}

TEST(Glcm, DisplacementLargerThanImageIsRefused) {
  const auto img = random_image(5, 4, 1);
  EXPECT_THROW(glcm(img, 8, {5, 0}), percept::UsageError);
  EXPECT_THROW(glcm(img, 8, {0, -4}), percept::UsageError);
  EXPECT_NO_THROW(glcm(img, 8, {4, 3}));
}

// Each displacement in exactly one pass; a triangle's `between` is second − first.
TEST(Glcm, PassPlanCoversEachDisplacementOnce) {
  using percept::metrics::detail::Pass;
  const std::vector<std::pair<int, int>> sets = {{4, 4}, {1, 1}, {2, 2}, {3, 3},
                                                 {6, 6}, {8, 8}, {4, 0}, {0, 3}};
  for (auto [tnx, tny] : sets) {
    const auto set = thesis_displacements(tnx, tny);
    const auto plan = percept::metrics::detail::plan_passes(set);
    std::vector<int> seen(set.size(), 0);
    std::size_t triangles = 0;
    for (const auto& p : plan) {
      for (std::size_t k : {p.first, p.second, p.between})
        if (k != Pass::none) ++seen.at(k);
      if (p.between == Pass::none) continue;
      ++triangles;
      EXPECT_EQ(set[p.between].dx, set[p.second].dx - set[p.first].dx);
      EXPECT_EQ(set[p.between].dy, set[p.second].dy - set[p.first].dy);
    }
    EXPECT_EQ(seen, std::vector<int>(set.size(), 1)) << tnx << ", " << tny;
    if (tnx == 4 && tny == 4) {
      EXPECT_EQ(triangles, 13u);  // the most possible: ⌊40 / 3⌋
      EXPECT_EQ(plan.size(), 14u);
    }
  }
}

// Batch mode runs pairs in parallel and each metric has its own parallel loops: a loop inside
// another runs on its caller's thread, so the cores are not oversubscribed; a loop after the
// outer one has finished uses threads again.
TEST(ParallelFor, NestedLoopsRunOnTheCallingThread) {
  using percept::metrics::detail::parallel_for;
  std::mutex m;
  std::set<std::thread::id> outer;
  bool nested_elsewhere = false;
  parallel_for(8, 2, [&](std::size_t) {
    const auto self = std::this_thread::get_id();
    parallel_for(4, 2, [&](std::size_t) {
      std::lock_guard lock(m);
      nested_elsewhere = nested_elsewhere || std::this_thread::get_id() != self;
    });
    std::lock_guard lock(m);
    outer.insert(self);
  });
  EXPECT_FALSE(nested_elsewhere);
  EXPECT_FALSE(percept::metrics::detail::inside_parallel_for());
  std::set<std::thread::id> after;
  parallel_for(64, 2, [&](std::size_t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::lock_guard lock(m);
    after.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(after.size(), 2u);
}

TEST(Glcm, SetMatchesSingleMatricesForAnyThreadCount) {
  const auto img = random_image(61, 47, 9);
  const auto d = thesis_displacements(3, 2);
  const auto q = quantise(img, 32);
  const auto one = glcm_set(q, 61, 47, 32, d, false, 1);
  const auto many = glcm_set(q, 61, 47, 32, d, false, 3);
  for (std::size_t k = 0; k < d.size(); ++k) {
    EXPECT_EQ(one[k].counts, many[k].counts);
    EXPECT_EQ(one[k].counts, glcm(img, 32, d[k]).counts);
  }
}

// Straight from the definition: every reference pixel whose neighbour is inside.
std::vector<std::uint64_t> naive_counts(const GrayLevels& q, int w, int h, int g, Displacement d) {
  std::vector<std::uint64_t> c(static_cast<std::size_t>(g) * g, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int u = x + d.dx, v = y + d.dy;
      if (u < 0 || u >= w || v < 0 || v >= h) continue;
      ++c[static_cast<std::size_t>(q[y * w + x]) * g + q[v * w + u]];
    }
  return c;
}

// Every counting path must equal the definition for any set (duplicates, odd counts,
// displacements as large as the image) and thread count: the triple passes (G ≤ 32 on large
// enough images: triangles, pairs and the odd one out, their border pixels counted one by
// one), the fused kernels (G = 64 with runs of consecutive dx), the generic loop and the
// 32-bit counters (G > 64).
TEST(Glcm, EveryKernelMatchesTheDefinition) {
  // Triangles among them: (1, 0) + (2, −3) = (3, −3) (upwards), (3, 3) + (3, 3) = (6, 6)
  // (equal values), (1, 0) + (−1, 4) = (0, 4) is not, as (0, 4) is missing.
  std::vector<Displacement> odd = {{1, 0}, {0, 1}, {-5, 2}, {3, 3},  {3, 3},  {-1, 4},
                                   {6, 0}, {0, 9}, {-7, 1}, {2, -3}, {3, -3}, {6, 6}};
  // The last two are large enough for triple passes up to G = 32 (≥ 65536 pixels).
  const std::vector<std::pair<int, int>> sizes = {{61, 47},  {9, 10},    {300, 12},
                                                  {13, 250}, {301, 223}, {40, 1700}};
  for (auto [w, h] : sizes)
    for (int g : {2, 8, 16, 31, 32, 33, 64, 65})
      for (const auto& set : {thesis_displacements(4, 4), odd}) {
        const auto img = random_image(w, h, static_cast<unsigned>(w * 131 + g));
        const auto q = quantise(img, g);
        for (unsigned threads : {1u, 2u}) {
          const auto got = glcm_set(q, w, h, g, set, false, threads);
          for (std::size_t k = 0; k < set.size(); ++k)
            ASSERT_EQ(got[k].counts, naive_counts(q, w, h, g, set[k]))
                << w << "×" << h << " G " << g << " d (" << set[k].dx << ", " << set[k].dy
                << ") threads " << threads;
        }
      }
}

// A flat image puts every pair in one cell: the 8-bit triple counters wrap (G ≤ 32, decoded
// from bit fields also when G is not a power of two) and the 16-bit counters of G = 64 flush
// every ⌊65535 / width⌋ rows.
TEST(Glcm, CountersDoNotOverflowOnFlatImages) {
  const int w = 700, h = 400;
  const auto flat = make_luma(w, h, std::vector<double>(static_cast<std::size_t>(w) * h, 77.0));
  for (int g : {2, 20, 32, 64}) {
    const std::size_t level = static_cast<std::size_t>(77 * g / 256);
    const auto set = glcm_set(quantise(flat, g), w, h, g, thesis_displacements(4, 4), false, 2);
    for (const auto& m : set) {
      EXPECT_EQ(m.counts[level * g + level], m.pairs) << "G " << g;
    }
  }
}

TEST(Haralick, ConstantMatrixConventions) {
  std::vector<double> p(9, 0.0);
  p[4] = 1.0;  // all pairs (1, 1)
  const auto f = haralick(p, 3);
  EXPECT_EQ(f.contrast, 0.0);
  EXPECT_EQ(f.homogeneity, 1.0);
  EXPECT_EQ(f.asm_, 1.0);
  EXPECT_EQ(f.correlation, 1.0);  // skimage: σ < 1e-15 gives 1
  EXPECT_EQ(f.entropy, 0.0);
  EXPECT_THROW(haralick(std::vector<double>(8, 0.1), 3), percept::UsageError);
  EXPECT_THROW(haralick(std::vector<double>(9, 0.0), 3), percept::UsageError);
}

TEST(Ace, PropertiesOfTheDistance) {
  const auto a = random_image(64, 48, 1), b = random_image(50, 70, 2);
  EXPECT_EQ(ace(a, a), 0.0);
  const double ab = ace(a, b);
  EXPECT_DOUBLE_EQ(ab, ace(b, a));
  EXPECT_GT(ab, 0.0);
  EXPECT_LE(ab, 2.0);
  // Normalised matrices: a tiled copy has almost the same co-occurrence statistics.
  std::vector<double> tiled;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 128; ++x) tiled.push_back(a.at(x % 64, y % 48));
  EXPECT_LT(ace(a, make_luma(128, 96, tiled)), 0.25 * ab);
}

TEST(Ace, RawCountsScaleWithAreaAndNeedSameSize) {
  const auto a = random_image(40, 30, 5), b = random_image(40, 30, 6);
  AceOptions raw;
  raw.raw_counts = true;
  const double r = ace(a, b, raw);
  const double n = ace(a, b);
  // Every displacement of (4, 4) on 40×30 has between 36·26 and 40·30 pairs.
  EXPECT_GT(r, n * 36 * 26);
  EXPECT_LT(r, n * 40 * 30);
  EXPECT_THROW(ace(a, random_image(41, 30, 7), raw), percept::UsageError);
}

TEST(Ace, TooSmallImageIsRefused) {
  EXPECT_THROW(ace(random_image(4, 4, 1), random_image(40, 40, 2)), percept::UsageError);
}

TEST(LumaImage, BadConstructionIsRefused) {
  EXPECT_THROW(make_luma(2, 2, {1, 2, 3}), percept::UsageError);
  EXPECT_THROW(make_luma(0, 2, {}), percept::UsageError);
  EXPECT_THROW(make_luma(1, 1, {NAN}), percept::UsageError);
  EXPECT_THROW(make_luma(1, 1, {1}, 12), percept::UsageError);
  EXPECT_EQ(make_luma(1, 1, {1}, 16).peak(), 65535.0);
  EXPECT_EQ(make_luma(1, 1, {1}, 0).range(), 1.0);
}
