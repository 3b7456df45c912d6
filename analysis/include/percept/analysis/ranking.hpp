#pragma once
// Rankings as judges × items matrices of mid-ranks, and the statistics of thesis chapter 10 that
// read them directly: per-item summaries, Kendall's W (eq. 10.1, tie-corrected), the Friedman
// statistic it equals, and the thesis z-scores (eq. 10.2–10.3).
//
// Stable API (the study server's live dashboard uses it): RankingMatrix, kendall_w,
// thurstone_thesis. Errors are percept::RuntimeError with one clear sentence.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace percept::analysis {

// Mid-ranks (scipy.stats.rankdata 'average'): rank 1 is the smallest value; tied values share the
// mean of the ranks they span. Values must be finite.
std::vector<double> mid_ranks(std::span<const double> values);

// Judges × items, each row the mid-ranks 1..n of one judge's ranking (rank 1 = first position).
class RankingMatrix {
 public:
  RankingMatrix() = default;
  explicit RankingMatrix(std::vector<std::string> items);

  // Adds one judge from ordinal positions (1 = first; equal positions are ties; any increasing
  // numbering works, e.g. 1 2 2 3 or 1 2 2 4): converted to mid-ranks.
  void add_positions(std::span<const double> positions);
  // Adds one judge from an ordered list of groups of item indices (first group = position 1;
  // items in one group are tied). Every item must appear exactly once.
  void add_groups(const std::vector<std::vector<std::size_t>>& groups);

  const std::vector<std::string>& items() const { return items_; }
  std::size_t judges() const { return judges_; }
  std::size_t item_count() const { return items_.size(); }
  // Mid-rank of item i for judge j.
  double rank(std::size_t judge, std::size_t item) const {
    return ranks_[judge * items_.size() + item];
  }
  std::span<const double> row(std::size_t judge) const {
    return {ranks_.data() + judge * items_.size(), items_.size()};
  }
  // Column of one item over all judges.
  std::vector<double> column(std::size_t item) const;
  // Σ over ties of (t³ − t) for one judge (0 without ties).
  double tie_term(std::size_t judge) const { return tie_terms_[judge]; }

  // Keeps only the listed judges (in that order; repeats allowed, e.g. a bootstrap sample).
  RankingMatrix select_judges(std::span<const std::size_t> judges) const;

 private:
  void append_mid_ranks(const std::vector<double>& ranks);
  std::vector<std::string> items_;
  std::size_t judges_ = 0;
  std::vector<double> ranks_;
  std::vector<double> tie_terms_;
};

// Five-number summary for box plots. Quartiles are R's type 7 (= numpy's default 'linear'):
// q(p) = x[floor(h)] + (h − floor(h))(x[floor(h)+1] − x[floor(h)]), h = (N − 1)p, 0-based.
struct FiveNumber {
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
};
FiveNumber five_number(std::span<const double> values);
// Type 7 quantile of `values` (need not be sorted), 0 ≤ p ≤ 1.
double quantile_type7(std::span<const double> values, double p);

struct ItemSummary {
  std::string item;
  double mean_rank = 0;
  FiveNumber ranks;
  // frequency[k] = how often the item was placed at rank k+1; an item tied over ranks a..b
  // counts 1/(b − a + 1) at each of them, so every row and column sums to the number of judges.
  std::vector<double> frequency;
};
std::vector<ItemSummary> summarize_items(const RankingMatrix& matrix);

// Kendall's coefficient of concordance. Tie-corrected (default):
// W = 12 S / (m²(n³ − n) − m ΣT), T = Σ(t³ − t) per judge; uncorrected: W = 12 S / (m²(n³ − n)).
// χ² = m(n − 1)W, df = n − 1, p = P(χ²_df ≥ χ²). log10_p stays finite where p underflows.
// m = 1 gives W = 1 (a judge agrees with itself); n = 2 is defined (df = 1). Fewer than 2 items
// or no judge is an error, and so is a tie-corrected W when every judge tied every item (0/0).
struct KendallW {
  double W = 0, chi2 = 0, df = 0, p = 1, log10_p = 0;
  std::size_t m = 0, n = 0;
  bool tie_corrected = true;
};
KendallW kendall_w(const RankingMatrix& matrix, bool tie_correction = true);

// Friedman's test on the same matrix (scipy.stats.friedmanchisquare): equals the tie-corrected χ².
struct Friedman {
  double statistic = 0, df = 0, p = 1, log10_p = 0;
};
Friedman friedman(const RankingMatrix& matrix);

// Thesis eq. 10.2–10.3: p_i = (n − mean rank_i)/(n − 1), z_i = (p_i − mean p)/sd(p) with the
// sample standard deviation (n − 1). z is NaN (and `warning` says why) when every item has the
// same mean rank.
struct ThurstoneThesis {
  std::vector<std::string> items;
  std::vector<double> mean_rank, p, z;
  std::string warning;
};
ThurstoneThesis thurstone_thesis(const RankingMatrix& matrix);
// The same from mean ranks directly (n = number of items).
ThurstoneThesis thurstone_thesis(std::vector<std::string> items,
                                 std::span<const double> mean_ranks);

}  // namespace percept::analysis
