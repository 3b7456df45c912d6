#pragma once
// Correlation of metric columns with the z-scores (Table 10.3, Fig. 10.8) and of scales with
// each other (§11, Kendall's τ), as scipy.stats 1.10: pearsonr, linregress, kendalltau (τ-b),
// spearmanr. Undefined results (a constant input) are NaN with `warning` set, never a throw.
#include <span>
#include <string>

#include "percept/analysis/rank_tests.hpp"

namespace percept::analysis {

struct Pearson {
  double r = 0, p = 1;                      // r and its two-sided p (beta distribution)
  double slope = 0, intercept = 0, r2 = 0;  // least-squares line y = slope·x + intercept
  double slope_p = 1;                       // linregress' p (t test of the slope, n − 2 df)
  double slope_stderr = 0, intercept_stderr = 0;
  std::size_t n = 0;
  std::string warning;
};
Pearson pearson(std::span<const double> x, std::span<const double> y,
                Alternative alternative = Alternative::two_sided);

struct KendallTau {
  double tau = 0, p = 1;
  std::string method;  // exact | asymptotic
  std::string warning;
};
// τ-b. automatic: exact when there is no tie and (n ≤ 33 or min(dis, tot − dis) ≤ 1), as scipy;
// exact with ties is refused as scipy does.
KendallTau kendall_tau(std::span<const double> x, std::span<const double> y,
                       TestMethod method = TestMethod::automatic,
                       Alternative alternative = Alternative::two_sided);

struct Spearman {
  double rho = 0, p = 1;  // p from the t distribution with n − 2 df, as scipy
  std::string warning;
};
Spearman spearman(std::span<const double> x, std::span<const double> y,
                  Alternative alternative = Alternative::two_sided);

}  // namespace percept::analysis
