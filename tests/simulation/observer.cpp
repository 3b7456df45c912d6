#include "observer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <boost/math/distributions/normal.hpp>

#include "percept/analysis/ranking.hpp"

namespace percept::sim {

Ranking rank_items(std::vector<std::string> items, const ObserverModel& model,
                   std::size_t max_per_group, std::mt19937_64& rng) {
  std::sort(items.begin(), items.end());
  std::normal_distribution<double> eps(0.0, 1.0);
  std::vector<std::pair<double, std::string>> x;
  for (const auto& id : items) {
    const auto it = model.latent.find(id);
    const double mu = it == model.latent.end() ? 0.0 : it->second;
    x.emplace_back(mu + model.sigma * eps(rng), id);
  }
  std::sort(x.begin(), x.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  Ranking out;
  double group_top = 0;
  for (const auto& [v, id] : x) {
    if (!out.empty() && out.back().size() < max_per_group && group_top - v < model.tie_threshold) {
      out.back().push_back(id);
      continue;
    }
    out.push_back({id});
    group_top = v;
  }
  return out;
}

std::mt19937_64 observer_rng(std::uint64_t seed, const std::string& label) {
  std::vector<std::uint32_t> words = {static_cast<std::uint32_t>(seed),
                                      static_cast<std::uint32_t>(seed >> 32)};
  for (unsigned char ch : label) words.push_back(ch);
  std::seed_seq seq(words.begin(), words.end());
  return std::mt19937_64(seq);
}

double expected_kendall_w_strict(const std::vector<double>& mu, double sigma, std::size_t m) {
  const boost::math::normal phi;
  const double n = static_cast<double>(mu.size()), c = (n + 1) / 2;
  double sum = 0;
  for (std::size_t i = 0; i < mu.size(); ++i) {
    double er = 1;
    for (std::size_t j = 0; j < mu.size(); ++j)
      if (j != i) er += boost::math::cdf(phi, (mu[j] - mu[i]) / (sigma * std::sqrt(2.0)));
    sum += (er - c) * (er - c);
  }
  const double rho = 12 * sum / (n * (n * n - 1));
  const double md = static_cast<double>(m);
  return ((md - 1) * rho + 1) / md;
}

WDistribution monte_carlo_kendall_w(const std::vector<std::string>& items,
                                    const ObserverModel& model, std::size_t max_per_group,
                                    std::size_t m, std::size_t panels, std::uint64_t seed) {
  std::vector<std::string> sorted = items;
  std::sort(sorted.begin(), sorted.end());
  std::mt19937_64 rng(seed);
  std::vector<double> w;
  for (std::size_t p = 0; p < panels; ++p) {
    analysis::RankingMatrix matrix(sorted);
    for (std::size_t j = 0; j < m; ++j) {
      std::vector<std::vector<std::size_t>> groups;
      for (const auto& g : rank_items(sorted, model, max_per_group, rng)) {
        groups.emplace_back();
        for (const auto& id : g)
          groups.back().push_back(static_cast<std::size_t>(
              std::lower_bound(sorted.begin(), sorted.end(), id) - sorted.begin()));
      }
      matrix.add_groups(groups);
    }
    w.push_back(analysis::kendall_w(matrix, true).W);
  }
  WDistribution d;
  d.panels = panels;
  d.mean = std::accumulate(w.begin(), w.end(), 0.0) / static_cast<double>(w.size());
  double ss = 0;
  for (double v : w) ss += (v - d.mean) * (v - d.mean);
  d.sd = w.size() > 1 ? std::sqrt(ss / static_cast<double>(w.size() - 1)) : 0;
  return d;
}

}  // namespace percept::sim
