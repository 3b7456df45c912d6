#include "percept/analysis/forced_choice.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "percept/analysis/case_v.hpp"

namespace percept::analysis {
namespace {

double log_pmf(std::int64_t k, std::int64_t n, double p) {
  return std::lgamma(static_cast<double>(n) + 1) - std::lgamma(static_cast<double>(k) + 1) -
         std::lgamma(static_cast<double>(n - k) + 1) + static_cast<double>(k) * std::log(p) +
         static_cast<double>(n - k) * std::log1p(-p);
}

}  // namespace

double binomial_two_sided_p(std::int64_t k, std::int64_t n, double p0) {
  if (n <= 0) return 1.0;
  if (p0 <= 0) return k == 0 ? 1.0 : 0.0;
  if (p0 >= 1) return k == n ? 1.0 : 0.0;
  const double d = log_pmf(k, n, p0);
  const double limit = d + std::log1p(1e-7);  // scipy's rtol on "no more likely"
  double p = 0;
  for (std::int64_t i = 0; i <= n; ++i) {
    const double li = log_pmf(i, n, p0);
    if (li <= limit) p += std::exp(li);
  }
  return std::min(1.0, p);
}

nlohmann::json forced_choice_summary(const std::vector<const Participant*>& participants) {
  struct Tally {
    std::string criterion;
    std::vector<std::string> items;  // in order of first appearance
    std::map<std::pair<std::string, std::string>, std::array<std::int64_t, 2>> pairs;  // a < b
    std::int64_t left = 0, total = 0, judges = 0;
  };
  std::vector<std::string> order;
  std::map<std::string, Tally> tasks;
  for (const auto* p : participants)
    for (const auto& t : p->trials) {
      if (t.choices.empty()) continue;
      auto [it, fresh] = tasks.try_emplace(t.task);
      if (fresh) order.push_back(t.task);
      Tally& tally = it->second;
      tally.criterion = t.criterion;
      ++tally.judges;
      for (const auto& c : t.choices) {
        for (const auto* id : {&c.left, &c.right})
          if (std::find(tally.items.begin(), tally.items.end(), *id) == tally.items.end())
            tally.items.push_back(*id);
        const bool swapped = c.right < c.left;
        auto& counts =
            tally.pairs[swapped ? std::pair(c.right, c.left) : std::pair(c.left, c.right)];
        ++counts[(c.chosen == c.left) == swapped ? 1 : 0];  // [a chosen, b chosen]
        tally.left += c.chosen == c.left;
        ++tally.total;
      }
    }
  nlohmann::json out = nlohmann::json::array();
  for (const auto& id : order) {
    const Tally& tally = tasks[id];
    nlohmann::json pairs = nlohmann::json::array();
    PairCounts counts;
    counts.items = tally.items;
    counts.wins.assign(tally.items.size(), std::vector<double>(tally.items.size(), 0));
    const auto index = [&](const std::string& item) {
      return static_cast<std::size_t>(std::find(tally.items.begin(), tally.items.end(), item) -
                                      tally.items.begin());
    };
    for (const auto& [pair, n] : tally.pairs) {
      pairs.push_back({{"a", pair.first},
                       {"b", pair.second},
                       {"n", n[0] + n[1]},
                       {"a_chosen", n[0]},
                       {"b_chosen", n[1]},
                       {"p", binomial_two_sided_p(n[0], n[0] + n[1])}});
      counts.wins[index(pair.first)][index(pair.second)] += static_cast<double>(n[0]);
      counts.wins[index(pair.second)][index(pair.first)] += static_cast<double>(n[1]);
    }
    nlohmann::json t = {{"task", id},
                        {"criterion", tally.criterion},
                        {"judges", tally.judges},
                        {"pairs", pairs},
                        {"left",
                         {{"n", tally.total},
                          {"chosen", tally.left},
                          {"p", binomial_two_sided_p(tally.left, tally.total)}}}};
    if (tally.items.size() >= 2) {
      const CaseV scale = thurstone_case_v(counts);
      t["case_v"] = {
          {"items", scale.items}, {"scale_z", scale.scale_z}, {"scale_jod", scale.scale_jod}};
    }
    out.push_back(std::move(t));
  }
  return {{"tasks", out}};
}

}  // namespace percept::analysis
