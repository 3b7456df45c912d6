// Agreement with the committed reference fixtures (tests/fixtures/analysis/generate.py):
// scipy 1.10 and R (coin, shapiro.test). Tolerance: |ours − ref| ≤ 1e-15 + 1e-9·|ref| wherever
// the reference uses the same algorithm in double precision.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "percept/analysis/case_v.hpp"
#include "percept/analysis/correlation.hpp"
#include "percept/analysis/normality.hpp"
#include "percept/analysis/rank_tests.hpp"
#include "percept/analysis/ranking.hpp"

using namespace percept::analysis;
using nlohmann::json;

namespace {

json load(const std::string& name) {
  std::ifstream in(std::string(PERCEPT_FIXTURE_DIR) + "/analysis/" + name);
  EXPECT_TRUE(in.good()) << name;
  return json::parse(in);
}

::testing::AssertionResult close(double ours, double ref, double rel = 1e-9, double abs = 1e-15) {
  if (std::isnan(ours) && std::isnan(ref)) return ::testing::AssertionSuccess();
  if (std::fabs(ours - ref) <= abs + rel * std::fabs(ref)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "ours " << ours << " vs reference " << ref << " (rel. diff "
         << std::fabs(ours - ref) / std::fabs(ref) << ")";
}

std::vector<double> vec(const json& j) { return j.get<std::vector<double>>(); }

}  // namespace

TEST(Reference, KendallWMatchesScipyFriedman) {
  const json f = load("kendall_w.json");
  ASSERT_GE(f["cases"].size(), 200u);
  std::size_t big = 0;
  for (const auto& c : f["cases"]) {
    const auto& rows = c["rows"];
    std::vector<std::string> items(rows[0].size(), "item");
    RankingMatrix m(items);
    for (const auto& r : rows) m.add_positions(vec(r));
    if (m.judges() >= 3000) ++big;
    const auto w = kendall_w(m, true);
    EXPECT_TRUE(close(w.W, c["W"])) << "m=" << m.judges();
    EXPECT_TRUE(close(w.chi2, c["chi2"]));
    EXPECT_TRUE(close(w.p, c["p"])) << "m=" << m.judges() << " chi2=" << w.chi2;
    const auto u = kendall_w(m, false);
    EXPECT_TRUE(close(u.W, c["W_uncorrected"]));
    EXPECT_TRUE(close(u.p, c["p_uncorrected"]));
  }
  EXPECT_EQ(big, 2u);  // 10^4 × 10 and 3000 × 20
}

TEST(Reference, MannWhitneyMatchesScipy) {
  const json f = load("mann_whitney.json");
  for (const auto& c : f["cases"]) {
    const auto x = vec(c["x"]), y = vec(c["y"]);
    const auto r = mann_whitney_u(x, y, parse_alternative(c["alternative"]),
                                  parse_method(c["method"]), c["continuity"]);
    EXPECT_TRUE(close(r.statistic, c["U"]));
    EXPECT_TRUE(close(r.p, c["p"])) << c["method"] << " " << c["alternative"] << " n1=" << x.size()
                                    << " n2=" << y.size() << " -> " << r.method;
  }
}

TEST(Reference, MannWhitneyExactWithTiesMatchesCoin) {
  const json f = load("coin_exact_ties.json");
  for (const auto& c : f["mann_whitney"]) {
    const auto x = vec(c["x"]), y = vec(c["y"]);
    const auto r = mann_whitney_u(x, y, parse_alternative(c["alternative"]), TestMethod::exact);
    // coin's linear statistic is the rank sum of x: U1 + n1(n1+1)/2.
    const double n1 = static_cast<double>(x.size());
    EXPECT_TRUE(close(r.statistic + n1 * (n1 + 1) / 2, c["linear_statistic"]));
    EXPECT_TRUE(close(r.p, c["p"])) << c["alternative"] << " " << c["x"] << " " << c["y"];
  }
}

TEST(Reference, WilcoxonMatchesScipy) {
  const json f = load("wilcoxon.json");
  for (const auto& c : f["cases"]) {
    const auto x = vec(c["x"]), y = vec(c["y"]);
    const auto r = wilcoxon_signed_rank(x, y, parse_alternative(c["alternative"]),
                                        parse_method(c["method"]), c["continuity"]);
    EXPECT_TRUE(close(r.statistic, c["statistic"]));
    EXPECT_TRUE(close(r.p, c["p"])) << c["method"] << " " << c["alternative"] << " n=" << x.size();
  }
}

TEST(Reference, WilcoxonExactWithTiesMatchesCoin) {
  const json f = load("coin_exact_ties.json");
  for (const auto& c : f["wilcoxon"]) {
    const auto x = vec(c["x"]), y = vec(c["y"]);
    const auto alt = parse_alternative(c["alternative"]);
    const auto r = wilcoxon_signed_rank(x, y, alt, TestMethod::exact);
    // coin's linear statistic is r+; ours is r+ one-sided.
    if (alt != Alternative::two_sided) {
      EXPECT_TRUE(close(r.statistic, c["linear_statistic"]));
    }
    EXPECT_TRUE(close(r.p, c["p"])) << c["alternative"] << " " << c["x"] << " " << c["y"];
  }
}

TEST(Reference, ShapiroWilkMatchesR) {
  const json f = load("shapiro_wilk.json");
  double worst_scipy_p = 0;
  std::size_t n_max = 0;
  for (const auto& c : f["cases"]) {
    const auto x = vec(c["x"]);
    n_max = std::max(n_max, x.size());
    const auto r = shapiro_wilk(x);
    EXPECT_TRUE(close(r.W, c["W"])) << "n=" << x.size();
    EXPECT_TRUE(close(r.p, c["p"])) << "n=" << x.size();
    // scipy 1.10 runs AS R94 in single precision: agreement only to ~1e-4 absolute.
    EXPECT_TRUE(close(r.W, c["scipy_W"], 0, 2e-4)) << "n=" << x.size();
    worst_scipy_p = std::max(worst_scipy_p, std::fabs(r.p - c["scipy_p"].get<double>()));
  }
  EXPECT_EQ(n_max, 5000u);
  // Measured: scipy's p is off by up to 0.012 absolute on these cases (single precision).
  EXPECT_LT(worst_scipy_p, 2e-2);
}

TEST(Reference, PearsonAndRegressionMatchScipy) {
  const json f = load("pearson.json");
  for (const auto& c : f["cases"]) {
    const auto r = pearson(vec(c["x"]), vec(c["y"]));
    EXPECT_TRUE(close(r.r, c["r"]));
    EXPECT_TRUE(close(r.p, c["p"]));
    EXPECT_TRUE(close(r.slope, c["slope"]));
    EXPECT_TRUE(close(r.intercept, c["intercept"], 1e-9, 1e-13));
    EXPECT_TRUE(close(r.slope_p, c["slope_p"]));
    EXPECT_TRUE(close(r.slope_stderr, c["slope_stderr"]));
    EXPECT_TRUE(close(r.intercept_stderr, c["intercept_stderr"]));
  }
}

TEST(Reference, KendallTauMatchesScipy) {
  const json f = load("kendall_tau.json");
  for (const auto& c : f["cases"]) {
    const auto r = kendall_tau(vec(c["x"]), vec(c["y"]), parse_method(c["method"]),
                               parse_alternative(c["alternative"]));
    EXPECT_TRUE(close(r.tau, c["tau"]));
    EXPECT_TRUE(close(r.p, c["p"]))
        << c["method"] << " " << c["alternative"] << " n=" << c["x"].size() << " -> " << r.method;
  }
}

TEST(Reference, SpearmanMatchesScipy) {
  const json f = load("spearman.json");
  for (const auto& c : f["cases"]) {
    const auto r = spearman(vec(c["x"]), vec(c["y"]));
    EXPECT_TRUE(close(r.rho, c["rho"]));
    EXPECT_TRUE(close(r.p, c["p"]));
  }
}

TEST(Reference, CaseVMatchesAnIndependentScipyFit) {
  const json f = load("case_v.json");
  ASSERT_GE(f["cases"].size(), 40u);
  for (const auto& c : f["cases"]) {
    const auto& rows = c["rows"];
    RankingMatrix m(std::vector<std::string>(rows[0].size(), "item"));
    for (const auto& r : rows) m.add_positions(vec(r));
    const auto fit = thurstone_case_v(m);
    const auto ref = vec(c["scale_z"]);
    // Same model, different optimiser (trust-region Newton, gtol 1e-12): agreement to 1e-7.
    for (std::size_t i = 0; i < ref.size(); ++i)
      EXPECT_TRUE(close(fit.scale_z[i], ref[i], 0, 1e-7)) << "m=" << m.judges() << " i=" << i;
  }
}
