#include "calibration.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <boost/math/distributions/beta.hpp>

#include "percept/analysis/pairwise.hpp"
#include "percept/analysis/study.hpp"

namespace percept::sim {
namespace {

std::size_t rejections(const std::vector<formats::results::PairTest>& pairs, double alpha,
                       bool holm) {
  std::vector<double> p;
  for (const auto& c : pairs) p.push_back(c.p);
  if (holm) p = analysis::holm_adjust(p);
  return static_cast<std::size_t>(
      std::count_if(p.begin(), p.end(), [&](double v) { return v < alpha; }));
}

std::size_t pick(const PairCounts& c, Count which) {
  switch (which) {
    case Count::signed_rank:
      return c.signed_rank;
    case Count::rank_sum:
      return c.rank_sum;
    case Count::signed_rank_holm:
      return c.signed_rank_holm;
    case Count::rank_sum_holm:
      return c.rank_sum_holm;
  }
  return 0;
}

}  // namespace

std::vector<PanelResult> analyse_panels(
    const std::vector<analysis::Participant>& participants,
    const std::map<std::string, analysis::ManifestItem>& manifest, std::size_t panel_size,
    double alpha) {
  std::vector<PanelResult> out;
  analysis::StudyOptions options;
  options.alpha = alpha;
  options.bootstrap = 0;  // the Case V intervals play no part here
  for (std::size_t start = 0; start + panel_size <= participants.size(); start += panel_size) {
    const std::vector<analysis::Participant> panel(
        participants.begin() + static_cast<std::ptrdiff_t>(start),
        participants.begin() + static_cast<std::ptrdiff_t>(start + panel_size));
    const auto results = analysis::analyze_study(panel, manifest, {}, options);
    PanelResult r;
    for (const auto& t : results.tasks) {
      const std::string& task = t.task;
      const auto& sr = t.scale.value().pairwise.signed_rank;
      const auto& rs = t.scale.value().pairwise.rank_sum;
      PairCounts c;
      c.pairs = sr.size();
      c.signed_rank = rejections(sr, alpha, false);
      c.rank_sum = rejections(rs, alpha, false);
      c.signed_rank_holm = rejections(sr, alpha, true);
      c.rank_sum_holm = rejections(rs, alpha, true);
      r.tasks[task] = c;
      r.W[task] = t.kendall_w.error ? std::nan("") : t.kendall_w.W;
    }
    out.push_back(std::move(r));
  }
  return out;
}

Rate rejection_rate(const std::vector<PanelResult>& panels, Count which,
                    const std::vector<std::string>& tasks) {
  Rate r;
  std::vector<double> per_panel;
  std::size_t panel_tasks = 0, split = 0;
  for (const auto& p : panels) {
    std::size_t k = 0, n = 0;
    for (const auto& [task, c] : p.tasks) {
      if (!tasks.empty() && std::find(tasks.begin(), tasks.end(), task) == tasks.end()) continue;
      k += pick(c, which);
      n += c.pairs;
      ++panel_tasks;
      split += pick(c, which) > 0;
    }
    if (n == 0) continue;
    r.k += k;
    r.n += n;
    per_panel.push_back(static_cast<double>(k) / static_cast<double>(n));
  }
  r.panels = per_panel.size();
  if (r.n == 0) return r;
  r.rate = static_cast<double>(r.k) / static_cast<double>(r.n);
  const double k = static_cast<double>(r.k), n = static_cast<double>(r.n);
  r.ci_low =
      r.k == 0 ? 0.0 : boost::math::quantile(boost::math::beta_distribution<>(k, n - k + 1), 0.025);
  r.ci_high = r.k == r.n
                  ? 1.0
                  : boost::math::quantile(boost::math::beta_distribution<>(k + 1, n - k), 0.975);
  const double mean = std::accumulate(per_panel.begin(), per_panel.end(), 0.0) /
                      static_cast<double>(per_panel.size());
  double ss = 0;
  for (double v : per_panel) ss += (v - mean) * (v - mean);
  if (per_panel.size() > 1)
    r.panel_se = std::sqrt(ss / static_cast<double>(per_panel.size() - 1) /
                           static_cast<double>(per_panel.size()));
  r.any_rejection = panel_tasks ? static_cast<double>(split) / static_cast<double>(panel_tasks) : 0;
  return r;
}

}  // namespace percept::sim
