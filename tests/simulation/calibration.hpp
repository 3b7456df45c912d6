#pragma once
// Calibration of the analysis on simulated panels: the exported participants are cut, in
// participant order, into panels of `panel_size` (each panel a study of its own: conditions
// alternate, so an even panel is balanced), every panel goes through analysis::analyze_study,
// and the pairwise tests' rejections are counted per task.
#include <map>
#include <string>
#include <vector>

#include "percept/analysis/responses.hpp"

namespace percept::sim {

struct PairCounts {
  std::size_t pairs = 0;
  std::size_t signed_rank = 0, rank_sum = 0;            // p < α, uncorrected
  std::size_t signed_rank_holm = 0, rank_sum_holm = 0;  // Holm within the task
};

struct PanelResult {
  std::map<std::string, PairCounts> tasks;
  std::map<std::string, double> W;  // tie-corrected Kendall's W per task
};

std::vector<PanelResult> analyse_panels(
    const std::vector<analysis::Participant>& participants,
    const std::map<std::string, analysis::ManifestItem>& manifest, std::size_t panel_size,
    double alpha = 0.05);

// A rejection rate k/n with its Clopper–Pearson 95 % interval (which treats the n pairs as
// independent) and the standard error of the mean of the per-panel rates (which does not: the
// pairs of one panel share judges).
struct Rate {
  std::size_t k = 0, n = 0, panels = 0;
  double rate = 0, ci_low = 0, ci_high = 0, panel_se = 0;
  // Share of panel-tasks with at least one rejection (one similarity group would split).
  double any_rejection = 0;
};
enum class Count { signed_rank, rank_sum, signed_rank_holm, rank_sum_holm };
// Over the tasks named (all tasks if empty).
Rate rejection_rate(const std::vector<PanelResult>& panels, Count which,
                    const std::vector<std::string>& tasks = {});

}  // namespace percept::sim
