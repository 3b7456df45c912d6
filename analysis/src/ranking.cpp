#include <algorithm>
#include <cmath>
#include <numeric>

#include "percept/analysis/ranking.hpp"
#include "percept/core/errors.hpp"

namespace percept::analysis {
namespace {

// Mid-ranks and Σ(t³ − t) over the tie groups of one row.
double mid_ranks_into(std::span<const double> values, std::vector<double>& ranks) {
  const std::size_t n = values.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  ranks.assign(n, 0.0);
  double ties = 0;
  for (std::size_t start = 0; start < n;) {
    std::size_t end = start + 1;
    while (end < n && values[order[end]] == values[order[start]]) ++end;
    const double mid = 0.5 * static_cast<double>(start + 1 + end);  // mean of start+1 .. end
    for (std::size_t k = start; k < end; ++k) ranks[order[k]] = mid;
    const double t = static_cast<double>(end - start);
    ties += t * t * t - t;
    start = end;
  }
  return ties;
}

void require_finite(std::span<const double> values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw RuntimeError(std::string(what) + " value " + std::to_string(i + 1) +
                         " is not a finite number");
}

}  // namespace

std::vector<double> mid_ranks(std::span<const double> values) {
  require_finite(values, "rank input");
  std::vector<double> ranks;
  mid_ranks_into(values, ranks);
  return ranks;
}

RankingMatrix::RankingMatrix(std::vector<std::string> items) : items_(std::move(items)) {}

void RankingMatrix::append_mid_ranks(const std::vector<double>& ranks) {
  ranks_.insert(ranks_.end(), ranks.begin(), ranks.end());
  ++judges_;
}

void RankingMatrix::add_positions(std::span<const double> positions) {
  if (positions.size() != items_.size())
    throw RuntimeError("judge " + std::to_string(judges_ + 1) + " ranks " +
                       std::to_string(positions.size()) + " items, expected " +
                       std::to_string(items_.size()));
  require_finite(positions, "position");
  std::vector<double> ranks;
  tie_terms_.push_back(mid_ranks_into(positions, ranks));
  append_mid_ranks(ranks);
}

void RankingMatrix::add_groups(const std::vector<std::vector<std::size_t>>& groups) {
  std::vector<double> positions(items_.size(), -1.0);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t item : groups[g]) {
      if (item >= items_.size())
        throw RuntimeError("judge " + std::to_string(judges_ + 1) + " ranks an unknown item");
      if (positions[item] >= 0)
        throw RuntimeError("judge " + std::to_string(judges_ + 1) + " ranks item '" + items_[item] +
                           "' twice");
      positions[item] = static_cast<double>(g + 1);
    }
  for (std::size_t i = 0; i < items_.size(); ++i)
    if (positions[i] < 0)
      throw RuntimeError("judge " + std::to_string(judges_ + 1) + " does not rank item '" +
                         items_[i] + "'");
  add_positions(positions);
}

std::vector<double> RankingMatrix::column(std::size_t item) const {
  std::vector<double> out(judges_);
  for (std::size_t j = 0; j < judges_; ++j) out[j] = rank(j, item);
  return out;
}

RankingMatrix RankingMatrix::select_judges(std::span<const std::size_t> judges) const {
  RankingMatrix out(items_);
  out.ranks_.reserve(judges.size() * items_.size());
  for (std::size_t j : judges) {
    auto r = row(j);
    out.ranks_.insert(out.ranks_.end(), r.begin(), r.end());
    out.tie_terms_.push_back(tie_terms_[j]);
    ++out.judges_;
  }
  return out;
}

double quantile_type7(std::span<const double> values, double p) {
  if (values.empty()) throw RuntimeError("a quantile of no values is undefined");
  std::vector<double> x(values.begin(), values.end());
  std::sort(x.begin(), x.end());
  const double h = (static_cast<double>(x.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= x.size()) return x.back();
  return x[lo] + (h - static_cast<double>(lo)) * (x[lo + 1] - x[lo]);
}

FiveNumber five_number(std::span<const double> values) {
  if (values.empty()) throw RuntimeError("a five-number summary of no values is undefined");
  auto [mn, mx] = std::minmax_element(values.begin(), values.end());
  return {*mn, quantile_type7(values, 0.25), quantile_type7(values, 0.5),
          quantile_type7(values, 0.75), *mx};
}

std::vector<ItemSummary> summarize_items(const RankingMatrix& matrix) {
  const std::size_t n = matrix.item_count(), m = matrix.judges();
  if (m == 0) throw RuntimeError("the ranking has no judge");
  std::vector<ItemSummary> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto col = matrix.column(i);
    out[i].item = matrix.items()[i];
    out[i].mean_rank = std::accumulate(col.begin(), col.end(), 0.0) / static_cast<double>(m);
    out[i].ranks = five_number(col);
    out[i].frequency.assign(n, 0.0);
  }
  // A mid-rank r of a tie group of size t spans ranks r − (t−1)/2 .. r + (t−1)/2.
  for (std::size_t j = 0; j < m; ++j) {
    auto r = matrix.row(j);
    for (std::size_t i = 0; i < n; ++i) {
      const double t = static_cast<double>(std::count(r.begin(), r.end(), r[i]));
      const auto first = static_cast<std::size_t>(std::lround(r[i] - (t - 1) / 2));
      for (std::size_t k = 0; k < static_cast<std::size_t>(t); ++k)
        out[i].frequency[first - 1 + k] += 1.0 / t;
    }
  }
  return out;
}

}  // namespace percept::analysis
