#include "percept/analysis/pairwise.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "percept/analysis/tail.hpp"
#include "percept/core/errors.hpp"

namespace percept::analysis {
namespace {

// A rank column as a histogram of its (few) distinct mid-ranks.
using Histogram = std::vector<std::pair<double, double>>;  // (value, count), sorted by value
Histogram histogram(const std::vector<double>& v) {
  std::map<double, double> h;
  for (double x : v) h[x] += 1;
  return {h.begin(), h.end()};
}

// Mann–Whitney's asymptotic test from two histograms: the same statistic, tie term and normal
// approximation as mann_whitney_u (all sums here are exact in double), in O(distinct values).
RankTest mwu_asymptotic(const Histogram& x, const Histogram& y, bool continuity) {
  double n1 = 0, n2 = 0;
  for (const auto& [v, c] : x) n1 += c;
  for (const auto& [v, c] : y) n2 += c;
  double R1 = 0, ties = 0, start = 0;
  std::size_t i = 0, j = 0;
  while (i < x.size() || j < y.size()) {
    const double v = i == x.size()   ? y[j].first
                     : j == y.size() ? x[i].first
                                     : std::min(x[i].first, y[j].first);
    const double cx = i < x.size() && x[i].first == v ? x[i++].second : 0;
    const double cy = j < y.size() && y[j].first == v ? y[j++].second : 0;
    const double t = cx + cy;
    R1 += cx * (start + (t + 1) / 2);
    ties += t * t * t - t;
    start += t;
  }
  const double n = n1 + n2, U1 = R1 - n1 * (n1 + 1) / 2, U2 = n1 * n2 - U1;
  const double s = std::sqrt(n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1))));
  double num = std::max(U1, U2) - n1 * n2 / 2;
  if (continuity) num -= 0.5;
  RankTest out;
  out.statistic = U1;
  out.z = num / s;
  const Tail t = doubled(normal_sf(out.z));
  out.p = t.p;
  out.log10_p = t.log10_p;
  out.method = "asymptotic";
  return out;
}

}  // namespace

std::vector<double> holm_adjust(std::span<const double> p) {
  const std::size_t k = p.size();
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return p[a] < p[b]; });
  std::vector<double> out(k);
  double running = 0;
  for (std::size_t r = 0; r < k; ++r) {
    const double v = std::min(1.0, static_cast<double>(k - r) * p[order[r]]);
    running = std::max(running, v);
    out[order[r]] = running;
  }
  return out;
}

std::vector<PairComparison> all_pairs(const RankingMatrix& matrix, const PairwiseOptions& o) {
  const std::size_t n = matrix.item_count();
  if (matrix.judges() == 0) throw RuntimeError("pairwise tests need at least 1 judge");
  std::vector<std::vector<double>> cols(n);
  for (std::size_t i = 0; i < n; ++i) cols[i] = matrix.column(i);
  // Rank columns hold few distinct values: the asymptotic rank-sum test runs on histograms.
  const bool fast = o.test == PairTest::rank_sum && matrix.judges() > 8 &&
                    (o.method == TestMethod::asymptotic || o.method == TestMethod::automatic);
  std::vector<Histogram> hist;
  if (fast)
    for (std::size_t i = 0; i < n; ++i) hist.push_back(histogram(cols[i]));
  std::vector<PairComparison> out;
  out.reserve(n * (n - 1) / 2);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      PairComparison c;
      c.a = a;
      c.b = b;
      RankTest t;
      if (fast) {
        t = mwu_asymptotic(hist[a], hist[b], o.continuity);
      } else if (o.test == PairTest::rank_sum) {
        t = mann_whitney_u(cols[a], cols[b], Alternative::two_sided, o.method, o.continuity);
      } else {
        bool all_zero = true;
        for (std::size_t j = 0; j < matrix.judges() && all_zero; ++j)
          all_zero = cols[a][j] == cols[b][j];
        if (all_zero) {  // every judge tied the pair: no evidence of a difference
          t.statistic = 0;
          t.p = 1;
          t.log10_p = 0;
          t.method = "all-tied";
        } else {
          t = wilcoxon_signed_rank(cols[a], cols[b], Alternative::two_sided, o.method, false);
        }
      }
      c.statistic = t.statistic;
      c.p = t.p;
      c.log10_p = t.log10_p;
      c.method = t.method;
      out.push_back(c);
    }
  std::vector<double> p(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) p[k] = out[k].p;
  const std::vector<double> adj = o.holm ? holm_adjust(p) : p;
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].p_adjusted = adj[k];
    out[k].significant = adj[k] < o.alpha;
  }
  return out;
}

std::vector<std::vector<std::size_t>> similarity_groups(
    std::span<const std::size_t> order, const std::vector<PairComparison>& comparisons,
    std::size_t n) {
  std::vector<char> sig(n * n, 0);
  for (const auto& c : comparisons) sig[c.a * n + c.b] = sig[c.b * n + c.a] = c.significant;
  const std::size_t k = order.size();
  // end[s]: the last position e such that every pair within order[s..e] is similar; end is
  // non-decreasing in s, so the run of s is maximal iff end[s] > end[s − 1].
  std::vector<std::vector<std::size_t>> groups;
  std::size_t prev_end = 0;
  for (std::size_t s = 0; s < k; ++s) {
    std::size_t e = s;
    while (e + 1 < k) {
      bool ok = true;
      for (std::size_t t = s; t <= e && ok; ++t) ok = !sig[order[t] * n + order[e + 1]];
      if (!ok) break;
      ++e;
    }
    if (s == 0 || e > prev_end)
      groups.emplace_back(order.begin() + static_cast<std::ptrdiff_t>(s),
                          order.begin() + static_cast<std::ptrdiff_t>(e + 1));
    prev_end = e;
  }
  return groups;
}

}  // namespace percept::analysis
