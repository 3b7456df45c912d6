// Ranks, Kendall's W, the Friedman statistic and the thesis z-scores: properties and hand cases.
#include <cmath>

#include <gtest/gtest.h>

#include "percept/analysis/ranking.hpp"
#include "percept/core/errors.hpp"

using namespace percept::analysis;

namespace {
RankingMatrix make(std::vector<std::vector<double>> rows) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < rows.at(0).size(); ++i)
    items.push_back(std::string(1, 'i').append(std::to_string(i)));
  RankingMatrix m(items);
  for (auto& r : rows) m.add_positions(r);
  return m;
}
}  // namespace

TEST(MidRanks, AveragesTies) {
  const std::vector<double> v{10, 20, 20, 5, 20};
  EXPECT_EQ(mid_ranks(v), (std::vector<double>{2, 4, 4, 1, 4}));
}

TEST(RankingMatrix, PositionsBecomeMidRanksWithTieTerm) {
  auto m = make({{1, 2, 2, 3}});
  EXPECT_EQ(m.rank(0, 1), 2.5);
  EXPECT_EQ(m.rank(0, 3), 4.0);
  EXPECT_EQ(m.tie_term(0), 6.0);
}

TEST(RankingMatrix, GroupsMatchPositions) {
  RankingMatrix m({"a", "b", "c", "d"});
  m.add_groups({{2}, {0, 3}, {1}});
  EXPECT_EQ(m.rank(0, 2), 1.0);
  EXPECT_EQ(m.rank(0, 0), 2.5);
  EXPECT_EQ(m.rank(0, 1), 4.0);
  EXPECT_THROW(m.add_groups({{0}, {1}, {2}}), percept::RuntimeError);
  EXPECT_THROW(m.add_groups({{0, 0}, {1}, {2}, {3}}), percept::RuntimeError);
}

TEST(RankingMatrix, RefusesNonFiniteAndRagged) {
  RankingMatrix m({"a", "b"});
  const std::vector<double> bad{1, NAN}, short_row{1};
  EXPECT_THROW(m.add_positions(bad), percept::RuntimeError);
  EXPECT_THROW(m.add_positions(short_row), percept::RuntimeError);
}

TEST(KendallW, IdenticalRankingsGiveOne) {
  auto m = make({{1, 2, 3, 4}, {1, 2, 3, 4}, {1, 2, 3, 4}});
  const auto w = kendall_w(m);
  EXPECT_DOUBLE_EQ(w.W, 1.0);
  EXPECT_DOUBLE_EQ(w.chi2, 9.0);
  EXPECT_EQ(w.df, 3.0);
  EXPECT_EQ(w.m, 3u);
  EXPECT_EQ(w.n, 4u);
}

TEST(KendallW, ReversedPairGivesZero) {
  auto m = make({{1, 2, 3}, {3, 2, 1}});
  EXPECT_DOUBLE_EQ(kendall_w(m).W, 0.0);
  EXPECT_DOUBLE_EQ(kendall_w(m).p, 1.0);
}

TEST(KendallW, SingleJudgeAndTwoItemsAreDefined) {
  EXPECT_DOUBLE_EQ(kendall_w(make({{2, 1, 3, 3}})).W, 1.0);
  const auto two = kendall_w(make({{1, 2}, {1, 2}, {2, 1}}));
  EXPECT_EQ(two.df, 1.0);
  EXPECT_NEAR(two.W, 1.0 / 9.0, 1e-15);
}

TEST(KendallW, AllTiedIsAnError) {
  auto m = make({{1, 1, 1}, {2, 2, 2}});
  EXPECT_THROW(kendall_w(m), percept::RuntimeError);
  EXPECT_DOUBLE_EQ(kendall_w(m, false).W, 0.0);
}

TEST(KendallW, HandComputedWithTies) {
  // Rank sums 4, 5.5, 8.5 (m=3, n=3): S = 10.5, ΣT = 6 (one tie of two).
  auto m = make({{1, 2, 2}, {1, 2, 3}, {2, 1, 3}});
  const auto w = kendall_w(m);
  EXPECT_NEAR(w.W, 12 * 10.5 / (9 * 24 - 3 * 6), 1e-15);
  EXPECT_NEAR(kendall_w(m, false).W, 12 * 10.5 / (9 * 24), 1e-15);
  EXPECT_DOUBLE_EQ(friedman(m).statistic, w.chi2);
}

TEST(ThurstoneThesis, MatchesEquations) {
  auto m = make({{1, 2, 3}, {1, 3, 2}});
  const auto t = thurstone_thesis(m);
  // mean ranks 1, 2.5, 2.5 → p = 1, 0.25, 0.25 → mean 0.5, sd = sqrt(0.375 / 2)
  EXPECT_DOUBLE_EQ(t.p[0], 1.0);
  EXPECT_NEAR(t.z[0], 0.5 / std::sqrt(0.1875), 1e-15);
  EXPECT_NEAR(t.z[1], -0.25 / std::sqrt(0.1875), 1e-15);
}

// Table 10.2 (S1): z-scores are invariant under an affine change of p, so mean ranks built from
// the published z give back the published z exactly.
TEST(ThurstoneThesis, ReproducesTable10_2FromItsMeanRanks) {
  const std::vector<double> z{0.9936, -0.4810, -0.5487, -0.3167, -1.1725,
                              1.0903, 1.1193,  -1.4336, 1.1580,  -0.4085};
  std::vector<double> mean_rank;
  for (double v : z) mean_rank.push_back(5.5 - 2.0 * v);
  std::vector<std::string> names(10, "x");
  const auto t = thurstone_thesis(names, mean_rank);
  double mean = 0;
  for (double v : z) mean += v / 10;
  double ss = 0;
  for (double v : z) ss += (v - mean) * (v - mean);
  const double sd = std::sqrt(ss / 9);
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_NEAR(t.z[i], (z[i] - mean) / sd, 1e-12);
  // The published values are themselves standardised to 4 decimals.
  EXPECT_NEAR(mean, 0.0, 1e-3);
  EXPECT_NEAR(sd, 1.0, 1e-3);
}

TEST(ItemSummary, FrequencySplitsTies) {
  auto m = make({{1, 2, 2}, {1, 2, 3}});
  const auto s = summarize_items(m);
  EXPECT_DOUBLE_EQ(s[1].frequency[1], 1.5);
  EXPECT_DOUBLE_EQ(s[1].frequency[2], 0.5);
  EXPECT_DOUBLE_EQ(s[2].frequency[2], 1.5);
  EXPECT_DOUBLE_EQ(s[0].mean_rank, 1.0);
}

TEST(Quantile, Type7) {
  const std::vector<double> v{4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(quantile_type7(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile_type7(v, 0.5), 2.5);
  const auto f = five_number(v);
  EXPECT_DOUBLE_EQ(f.q3, 3.25);
  EXPECT_DOUBLE_EQ(f.max, 4);
}
