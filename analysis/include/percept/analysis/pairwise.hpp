#pragma once
// All-pairs comparisons of the items of a ranking (n(n−1)/2 tests), Holm's step-down correction,
// and the similarity groups drawn in Fig. 10.2 / 11.4.
#include <span>
#include <string>
#include <vector>

#include "percept/analysis/rank_tests.hpp"
#include "percept/analysis/ranking.hpp"

namespace percept::analysis {

// rank_sum: Mann–Whitney on the two items' rank columns (what the thesis used);
// signed_rank: Wilcoxon on the per-judge differences (the judges are the same for every item,
// which makes the paired test the better choice).
enum class PairTest { rank_sum, signed_rank };

struct PairComparison {
  std::size_t a = 0, b = 0;  // item indices, a < b
  double statistic = 0, p = 1, log10_p = 0;
  double p_adjusted = 1;  // Holm-adjusted when requested, else = p
  std::string method;
  bool significant = false;  // p_adjusted < alpha
};

struct PairwiseOptions {
  PairTest test = PairTest::rank_sum;
  TestMethod method = TestMethod::automatic;
  bool continuity = true;  // Mann–Whitney's default (scipy); Wilcoxon uses scipy's false
  bool holm = false;
  double alpha = 0.05;
};

std::vector<PairComparison> all_pairs(const RankingMatrix& matrix,
                                      const PairwiseOptions& options = {});

// Holm's step-down adjusted p-values (as R's p.adjust(method = "holm")).
std::vector<double> holm_adjust(std::span<const double> p);

// Similarity groups: with the items in `order` (the order of the scale), the maximal runs of
// consecutive items whose every pair is not significantly different. Groups are lists of item
// indices in scale order; an item may belong to several groups; an item different from both
// neighbours is a group of its own.
std::vector<std::vector<std::size_t>> similarity_groups(
    std::span<const std::size_t> order, const std::vector<PairComparison>& comparisons,
    std::size_t item_count);

}  // namespace percept::analysis
