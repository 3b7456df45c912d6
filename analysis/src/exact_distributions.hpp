#pragma once
// Exact null distributions of rank sums on integer scores (doubled mid-ranks), as probabilities
// computed by convex-combination recurrences: no overflow of counts, no cancellation.
#include <cstdint>
#include <span>
#include <vector>

namespace percept::analysis::exact {

struct Distribution {
  std::int64_t offset = 0;  // pmf[k] is P(S = offset + k)
  std::vector<double> pmf;
};

// Sum of the scores of a uniformly random k-subset of `scores` (two-sample permutation test).
Distribution subset_sum_distribution(std::span<const std::int64_t> scores, std::size_t k);

// Sum of the scores with an independent fair sign each (one-sample sign-flip test): the sum of
// the scores that come out positive.
Distribution sign_flip_distribution(std::span<const std::int64_t> scores);

}  // namespace percept::analysis::exact
