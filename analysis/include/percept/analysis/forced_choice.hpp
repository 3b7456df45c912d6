#pragma once
// The analysis of two-alternative forced choices (the study server's forced_choice kind): per
// task, per pair how often each item was chosen with an exact two-sided binomial test against
// chance, the share of left choices (a side bias) with the same test, and a Thurstone Case V
// scale of the items from the pair counts (case_v.hpp).
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/analysis/responses.hpp"

namespace percept::analysis {

// The exact two-sided binomial test of k successes in n trials against probability p0, as
// scipy.stats.binomtest: the sum of the probabilities of every outcome no more likely than k
// (relative tolerance 1e-7 on that comparison, as scipy), at most 1.
double binomial_two_sided_p(std::int64_t k, std::int64_t n, double p0 = 0.5);

// {"tasks": [{"task", "criterion", "judges", "pairs": [{"a", "b", "n", "a_chosen", "b_chosen",
// "p"}], "left": {"n", "chosen", "p"}, "case_v": {"items", "scale_z", "scale_jod"}}]} over the
// forced-choice trials of `participants` (tasks in order of first appearance); empty "tasks"
// when there are none.
nlohmann::json forced_choice_summary(const std::vector<const Participant*>& participants);

}  // namespace percept::analysis
