// Case V scaling, all-pairs tests, Holm and similarity groups: properties and hand cases.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "percept/analysis/case_v.hpp"
#include "percept/analysis/correlation.hpp"
#include "percept/analysis/pairwise.hpp"

using namespace percept::analysis;

namespace {
std::vector<std::string> names(std::size_t n) {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(std::string(1, 'a').append(std::to_string(i)));
  return v;
}

// Thurstonian judges: each sees latent + N(0, 1/√2) per item (so a pair's difference has unit
// variance, the z unit of Case V) and ranks from the largest (position 1) down.
RankingMatrix simulate(const std::vector<double>& latent, std::size_t judges, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, std::sqrt(0.5));
  RankingMatrix m(names(latent.size()));
  std::vector<double> pos(latent.size());
  for (std::size_t j = 0; j < judges; ++j) {
    for (std::size_t i = 0; i < latent.size(); ++i) pos[i] = -(latent[i] + noise(rng));
    m.add_positions(pos);
  }
  return m;
}
}  // namespace

TEST(CaseV, RecoversALatentScale) {
  const std::vector<double> latent{0.0, 0.3, 0.5, 0.9, 1.0, 1.4, 1.8, 2.1, 2.2, 2.9};
  const auto m = simulate(latent, 200, 7);
  const auto fit = thurstone_case_v(m);
  const auto r = pearson(latent, fit.scale_z);
  EXPECT_GE(r.r, 0.99);
  // Units: z differences match the latent differences (slope ≈ 1).
  EXPECT_NEAR(r.slope, 1.0, 0.1);
  for (std::size_t i = 0; i < latent.size(); ++i)
    EXPECT_NEAR(fit.scale_jod[i] * z_per_jod, fit.scale_z[i], 1e-12);
  double mean = 0;
  for (double v : fit.scale_z) mean += v;
  EXPECT_NEAR(mean, 0.0, 1e-9);
}

TEST(CaseV, OneJodIsSeventyFivePercent) {
  // A single pair with 75 % preference and no prior: 1 JOD apart.
  PairCounts pc{{"a", "b"}, {{0, 75}, {25, 0}}};
  const auto fit = thurstone_case_v(pc, 0.0);
  EXPECT_NEAR(fit.scale_jod[0] - fit.scale_jod[1], 1.0, 1e-9);
}

TEST(CaseV, UnanimousPairStaysFinite) {
  RankingMatrix m(names(3));
  for (int j = 0; j < 100; ++j) m.add_positions(std::vector<double>{1, 2, 3});
  const auto fit = thurstone_case_v(m);
  for (double v : fit.scale_z) EXPECT_TRUE(std::isfinite(v));
  EXPECT_GT(fit.scale_z[0], fit.scale_z[1]);
  EXPECT_GT(fit.scale_z[1], fit.scale_z[2]);
}

TEST(CaseV, BootstrapIsDeterministicAndBracketsTheFit) {
  const auto m = simulate({0.0, 0.5, 1.0, 1.5}, 60, 3);
  CaseVOptions o;
  o.bootstrap = 100;
  o.seed = 42;
  const auto a = thurstone_case_v(m, o), b = thurstone_case_v(m, o);
  EXPECT_EQ(a.ci_low_jod, b.ci_low_jod);
  EXPECT_EQ(a.ci_high_jod, b.ci_high_jod);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(a.ci_low_jod[i], a.scale_jod[i]);
    EXPECT_GT(a.ci_high_jod[i], a.scale_jod[i]);
  }
  o.seed = 43;
  EXPECT_NE(thurstone_case_v(m, o).ci_low_jod, a.ci_low_jod);
}

TEST(Holm, MatchesRPAdjust) {
  // R: p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") = 0.03 0.06 0.06 0.02
  const std::vector<double> p{0.01, 0.04, 0.03, 0.005};
  const auto h = holm_adjust(p);
  EXPECT_NEAR(h[0], 0.03, 1e-15);
  EXPECT_NEAR(h[1], 0.06, 1e-15);
  EXPECT_NEAR(h[2], 0.06, 1e-15);
  EXPECT_NEAR(h[3], 0.02, 1e-15);
}

TEST(SimilarityGroups, MaximalRunsMayOverlap) {
  // 4 items in scale order 0 1 2 3: only (0,2), (0,3), (1,3) differ → groups {0,1}, {1,2}, {2,3}.
  std::vector<PairComparison> c;
  for (std::size_t a = 0; a < 4; ++a)
    for (std::size_t b = a + 1; b < 4; ++b) {
      PairComparison pc;
      pc.a = a;
      pc.b = b;
      pc.significant = (a == 0 && b >= 2) || (a == 1 && b == 3);
      c.push_back(pc);
    }
  const std::vector<std::size_t> order{0, 1, 2, 3};
  const auto g = similarity_groups(order, c, 4);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0], (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(g[1], (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(g[2], (std::vector<std::size_t>{2, 3}));
  for (auto& pc : c) pc.significant = true;
  EXPECT_EQ(similarity_groups(order, c, 4).size(), 4u);  // all singletons
  for (auto& pc : c) pc.significant = false;
  EXPECT_EQ(similarity_groups(order, c, 4).size(), 1u);
}

TEST(AllPairs, CountsAndSeparatesDistantItems) {
  const auto m = simulate({0.0, 0.05, 3.0}, 80, 11);
  PairwiseOptions o;
  o.holm = true;
  const auto pairs = all_pairs(m, o);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_FALSE(pairs[0].significant);  // (0, 1) nearly equal
  EXPECT_TRUE(pairs[1].significant);
  EXPECT_TRUE(pairs[2].significant);
  EXPECT_GE(pairs[1].p_adjusted, pairs[1].p);
  o.test = PairTest::signed_rank;
  const auto paired = all_pairs(m, o);
  EXPECT_TRUE(paired[2].significant);
}

TEST(AllPairs, HistogramPathEqualsTheDirectTest) {
  RankingMatrix m = simulate({0.0, 0.2, 0.4, 1.0, 1.1}, 300, 21);
  // Add ties: a judge in three ties the first two items.
  RankingMatrix tied(m.items());
  for (std::size_t j = 0; j < m.judges(); ++j) {
    std::vector<double> r(m.row(j).begin(), m.row(j).end());
    if (j % 3 == 0) r[1] = r[0];
    tied.add_positions(r);
  }
  for (bool cc : {true, false}) {
    PairwiseOptions o;
    o.continuity = cc;
    const auto pairs = all_pairs(tied, o);
    for (const auto& p : pairs) {
      const auto direct = mann_whitney_u(tied.column(p.a), tied.column(p.b), Alternative::two_sided,
                                         TestMethod::automatic, cc);
      EXPECT_EQ(p.statistic, direct.statistic);
      EXPECT_NEAR(p.p, direct.p, 1e-15 + 1e-13 * direct.p);
      EXPECT_EQ(p.method, direct.method);
    }
  }
}
