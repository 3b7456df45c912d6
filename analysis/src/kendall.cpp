#include <cmath>
#include <numeric>

#include "percept/analysis/ranking.hpp"
#include "percept/analysis/tail.hpp"
#include "percept/core/errors.hpp"

namespace percept::analysis {

KendallW kendall_w(const RankingMatrix& matrix, bool tie_correction) {
  const std::size_t n = matrix.item_count(), m = matrix.judges();
  if (n < 2) throw RuntimeError("Kendall's W needs at least 2 items");
  if (m == 0) throw RuntimeError("Kendall's W needs at least 1 judge");
  const double dn = static_cast<double>(n), dm = static_cast<double>(m);
  // Rank sums, accumulated per item; S is computed from deviations around their exact mean
  // m(n+1)/2 (mid-ranks keep each row's sum at n(n+1)/2).
  std::vector<double> sums(n, 0.0);
  double ties = 0;
  for (std::size_t j = 0; j < m; ++j) {
    auto r = matrix.row(j);
    for (std::size_t i = 0; i < n; ++i) sums[i] += r[i];
    ties += matrix.tie_term(j);
  }
  const double mean = dm * (dn + 1) / 2;
  double S = 0;
  for (double s : sums) S += (s - mean) * (s - mean);
  double denom = dm * dm * (dn * dn * dn - dn);
  if (tie_correction) denom -= dm * ties;
  if (denom <= 0) throw RuntimeError("Kendall's W is undefined: every judge tied every item");
  KendallW w;
  w.m = m;
  w.n = n;
  w.tie_corrected = tie_correction;
  w.W = 12 * S / denom;
  w.df = dn - 1;
  w.chi2 = dm * (dn - 1) * w.W;
  const Tail t = chi2_sf(w.chi2, w.df);
  w.p = t.p;
  w.log10_p = t.log10_p;
  return w;
}

Friedman friedman(const RankingMatrix& matrix) {
  const KendallW w = kendall_w(matrix, true);
  return {w.chi2, w.df, w.p, w.log10_p};
}

ThurstoneThesis thurstone_thesis(std::vector<std::string> items,
                                 std::span<const double> mean_ranks) {
  const std::size_t n = mean_ranks.size();
  if (n < 2) throw RuntimeError("thesis z-scores need at least 2 items");
  if (items.size() != n) throw RuntimeError("thesis z-scores: one name per mean rank");
  ThurstoneThesis out;
  out.items = std::move(items);
  out.mean_rank.assign(mean_ranks.begin(), mean_ranks.end());
  const double dn = static_cast<double>(n);
  out.p.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.p[i] = (dn - mean_ranks[i]) / (dn - 1);
  const double mu = std::accumulate(out.p.begin(), out.p.end(), 0.0) / dn;
  double ss = 0;
  for (double p : out.p) ss += (p - mu) * (p - mu);
  const double sd = std::sqrt(ss / (dn - 1));
  out.z.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.z[i] = sd > 0 ? (out.p[i] - mu) / sd : std::nan("");
  if (!(sd > 0)) out.warning = "every item has the same mean rank: z-scores are undefined";
  return out;
}

ThurstoneThesis thurstone_thesis(const RankingMatrix& matrix) {
  if (matrix.judges() == 0) throw RuntimeError("thesis z-scores need at least 1 judge");
  const std::size_t n = matrix.item_count();
  std::vector<double> sums(n, 0.0);
  for (std::size_t j = 0; j < matrix.judges(); ++j) {
    auto r = matrix.row(j);
    for (std::size_t i = 0; i < n; ++i) sums[i] += r[i];
  }
  for (double& s : sums) s /= static_cast<double>(matrix.judges());
  return thurstone_thesis(matrix.items(), sums);
}

}  // namespace percept::analysis
