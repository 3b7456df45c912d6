// Numerical stability at the extremes: p-values far below 1e-300 (log10 p stays exact), 10^6
// judges, judges who tie almost everything, exact and asymptotic p-values converging.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "percept/analysis/case_v.hpp"
#include "percept/analysis/pairwise.hpp"
#include "percept/analysis/rank_tests.hpp"
#include "percept/analysis/ranking.hpp"
#include "percept/analysis/tail.hpp"

using namespace percept::analysis;

namespace {
std::vector<std::string> names(std::size_t n) {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(std::string(1, 'i').append(std::to_string(i)));
  return v;
}

// log10 P(χ²_{2k} ≥ x) = log10(e^{−x/2} Σ_{i<k} (x/2)^i / i!), summed in log space: an
// independent closed form for even degrees of freedom.
double log10_chi2_sf_even(double x, int k) {
  const double h = x / 2;
  double lmax = -INFINITY;
  std::vector<double> terms;
  for (int i = 0; i < k; ++i) {
    terms.push_back(i * std::log(h) - std::lgamma(i + 1.0));
    lmax = std::max(lmax, terms.back());
  }
  double s = 0;
  for (double t : terms) s += std::exp(t - lmax);
  return (-h + lmax + std::log(s)) / std::log(10.0);
}
}  // namespace

TEST(Stability, KendallWPValueBelowDoubleRange) {
  // 300 identical rankings of 11 items: χ² = 3000, df = 10, p ≈ 1e-640.
  RankingMatrix m(names(11));
  std::vector<double> pos(11);
  for (int i = 0; i < 11; ++i) pos[i] = i + 1;
  for (int j = 0; j < 300; ++j) m.add_positions(pos);
  const auto w = kendall_w(m);
  EXPECT_DOUBLE_EQ(w.W, 1.0);
  EXPECT_EQ(w.p, 0.0);
  EXPECT_NEAR(w.log10_p, log10_chi2_sf_even(w.chi2, 5), 1e-9 * std::fabs(w.log10_p));
  EXPECT_LT(w.log10_p, -600);
}

TEST(Stability, Chi2TailAroundTheUnderflowBoundary) {
  for (double x : {600.0, 1300.0, 1400.0, 1500.0, 5000.0}) {
    const Tail t = chi2_sf(x, 10);
    EXPECT_NEAR(t.log10_p, log10_chi2_sf_even(x, 5), 1e-9 * std::fabs(t.log10_p)) << x;
    if (t.p > 0) {
      EXPECT_NEAR(std::log10(t.p), t.log10_p, 1e-9 * std::fabs(t.log10_p)) << x;
    }
  }
  EXPECT_GT(chi2_sf(1300, 10).p, 0.0);  // ~1e-275: still a double, returned as such
}

TEST(Stability, NormalTailBelowDoubleRange) {
  // Mills-ratio asymptotics: log P(Z ≥ z) = −z²/2 − log(z√(2π)) + log(1 − 1/z² + 3/z⁴ − 15/z⁶).
  for (double z : {35.0, 38.0, 40.0, 100.0, 1000.0}) {
    const Tail t = normal_sf(z);
    const double ref = (-z * z / 2 - std::log(z * std::sqrt(2 * M_PI)) +
                        std::log1p(-1 / (z * z) + 3 / std::pow(z, 4) - 15 / std::pow(z, 6) +
                                   105 / std::pow(z, 8))) /
                       std::log(10.0);
    EXPECT_NEAR(t.log10_p, ref, 1e-10 * std::fabs(ref)) << z;
  }
  // A p of ~1e-300 comes back as itself.
  const Tail t = normal_sf(37.0);
  EXPECT_GT(t.p, 1e-301);
  EXPECT_LT(t.p, 1e-298);
}

TEST(Stability, MannWhitneySeparatedSamplesUnderflow) {
  std::vector<double> x(2000), y(2000);
  for (int i = 0; i < 2000; ++i) {
    x[i] = i;
    y[i] = 2000 + i;
  }
  const auto r = mann_whitney_u(x, y);
  EXPECT_EQ(r.statistic, 0.0);
  EXPECT_TRUE(std::isfinite(r.log10_p));
  EXPECT_LT(r.log10_p, -300);
  EXPECT_NEAR(r.log10_p, std::log10(2.0) + normal_sf(std::fabs(r.z)).log10_p, 1e-12);
}

TEST(Stability, MillionJudges) {
  const std::size_t n = 10, m = 1000000;
  RankingMatrix mat(names(n));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0, 2);
  std::vector<double> pos(n);
  for (std::size_t j = 0; j < m; ++j) {
    for (std::size_t i = 0; i < n; ++i) pos[i] = std::round(static_cast<double>(i) + noise(rng));
    mat.add_positions(pos);
  }
  const auto w = kendall_w(mat);
  // Friedman's form of the same statistic, computed from the rank sums independently.
  std::vector<double> R(n, 0.0);
  double ties = 0;
  for (std::size_t j = 0; j < m; ++j) {
    for (std::size_t i = 0; i < n; ++i) R[i] += mat.rank(j, i);
    ties += mat.tie_term(j);
  }
  double sumsq = 0;
  for (double r : R) sumsq += r * r;
  const double dn = n, dm = m;
  const double chi2 = (12 / (dm * dn * (dn + 1)) * sumsq - 3 * dm * (dn + 1)) /
                      (1 - ties / (dm * (dn * dn * dn - dn)));
  EXPECT_NEAR(w.chi2, chi2, 1e-8 * chi2);
  EXPECT_GT(w.W, 0.3);
  EXPECT_LT(w.W, 1.0);
  EXPECT_EQ(w.p, 0.0);
  EXPECT_TRUE(std::isfinite(w.log10_p));
  const auto t = thurstone_thesis(mat);
  for (std::size_t i = 1; i < n; ++i) EXPECT_GT(t.z[i - 1], t.z[i]);
  const auto c = thurstone_case_v(pair_counts(mat));
  for (std::size_t i = 1; i < n; ++i) EXPECT_GT(c.scale_z[i - 1], c.scale_z[i]);
}

TEST(Stability, JudgesTieAllButOneItem) {
  // Every judge ties all items but the last, which comes last.
  const std::size_t n = 6;
  RankingMatrix m(names(n));
  for (int j = 0; j < 50; ++j) m.add_positions(std::vector<double>{1, 1, 1, 1, 1, 2});
  const auto w = kendall_w(m);
  EXPECT_DOUBLE_EQ(w.W, 1.0);  // every judge agrees
  const auto t = thurstone_thesis(m);
  for (double z : t.z) EXPECT_TRUE(std::isfinite(z));
  const auto c = thurstone_case_v(m);
  for (double s : c.scale_z) EXPECT_TRUE(std::isfinite(s));
  EXPECT_NEAR(c.scale_z[0], c.scale_z[1], 1e-9);
  PairwiseOptions o;
  o.test = PairTest::signed_rank;
  const auto pairs = all_pairs(m, o);
  for (const auto& p : pairs) EXPECT_TRUE(std::isfinite(p.p));
  o.test = PairTest::rank_sum;
  for (const auto& p : all_pairs(m, o)) EXPECT_TRUE(std::isfinite(p.p)) << p.a << " " << p.b;
}

TEST(Stability, ExactAndAsymptoticConverge) {
  // No ties: |p_exact − p_asymptotic| shrinks as n grows (two-sided, continuity corrected).
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0, 1);
  double prev = 1;
  for (std::size_t n : {5u, 20u, 80u}) {
    double worst = 0;
    for (int rep = 0; rep < 20; ++rep) {
      std::vector<double> x(n), y(n);
      for (auto& v : x) v = g(rng);
      for (auto& v : y) v = g(rng) + 0.3;
      const auto e = mann_whitney_u(x, y, Alternative::two_sided, TestMethod::exact);
      const auto a = mann_whitney_u(x, y, Alternative::two_sided, TestMethod::asymptotic);
      worst = std::max(worst, std::fabs(e.p - a.p));
    }
    EXPECT_LT(worst, prev) << n;
    prev = worst;
  }
  EXPECT_LT(prev, 2e-3);
}

TEST(Stability, ExactWithTiesOnLargeSamples) {
  // 60 + 60 observations on a 5-point scale: exact-ties and asymptotic agree closely.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> u(1, 5);
  std::vector<double> x(60), y(60);
  for (auto& v : x) v = u(rng);
  for (auto& v : y) v = std::min(5, u(rng) + 1);
  const auto e = mann_whitney_u(x, y, Alternative::two_sided, TestMethod::exact);
  const auto a = mann_whitney_u(x, y, Alternative::two_sided, TestMethod::asymptotic, false);
  EXPECT_EQ(e.method, "exact-ties");
  EXPECT_NEAR(e.p, a.p, 0.1 * a.p + 1e-6);
}
