#pragma once
// The exact binomial test (the forced-choice kind's tests of each pair and of the side bias).
#include <cstdint>

namespace percept::analysis {

// The exact two-sided binomial test of k successes in n trials against probability p0, as
// scipy.stats.binomtest: the sum of the probabilities of every outcome no more likely than k
// (relative tolerance 1e-7 on that comparison, as scipy), at most 1.
double binomial_two_sided_p(std::int64_t k, std::int64_t n, double p0 = 0.5);

}  // namespace percept::analysis
