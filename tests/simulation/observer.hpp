#pragma once
// Simulated Thurstonian observers, for validating the study pipeline only (tests/ and bench/,
// never the code that handles real data). An observer holds a latent value μ_i per item and a
// noise σ; for each ranking task it draws x_i = μ_i + σ ε_i (ε standard normal) and ranks the
// items by decreasing x: the highest x takes position 1 (the thesis's "first", e.g. least
// distorted). Where the task allows ties (column ranking, at most k per column), an item joins
// the current group when its x is within `tie_threshold` of the group's first (highest) x and the
// group holds fewer than k items; strict tasks (k = 1) never tie.
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace percept::sim {

struct ObserverModel {
  std::map<std::string, double> latent;  // item id → μ (missing items: 0)
  double sigma = 1.0;
  double tie_threshold = 0.0;  // in the units of x; 0 = never tie
};

using Ranking = std::vector<std::vector<std::string>>;  // groups, first = position 1

// Draws one observer's ranking of `items` (any order; x is drawn in sorted-id order, so the
// result does not depend on the order the server showed the items in).
Ranking rank_items(std::vector<std::string> items, const ObserverModel& model,
                   std::size_t max_per_group, std::mt19937_64& rng);

// A reproducible random stream per (seed, observer label), independent of thread timing.
std::mt19937_64 observer_rng(std::uint64_t seed, const std::string& label);

// Exact expectation of Kendall's W for m independent observers of this model on a strict task
// (no ties): with no ties W = ((m − 1) ρ̄ + 1)/m exactly, ρ̄ the mean Spearman correlation over
// pairs of judges, and for two independent judges E ρ = 12 Σ_i (E r_i − (n+1)/2)² / (n(n² − 1)),
// E r_i = 1 + Σ_{j≠i} Φ((μ_j − μ_i)/(σ√2)).
double expected_kendall_w_strict(const std::vector<double>& mu, double sigma, std::size_t m);

// Monte Carlo expectation (and standard deviation) of the tie-corrected Kendall's W of m
// observers of this model, with ties as `rank_items` makes them (`panels` independent panels).
struct WDistribution {
  double mean = 0, sd = 0;
  std::size_t panels = 0;
};
WDistribution monte_carlo_kendall_w(const std::vector<std::string>& items,
                                    const ObserverModel& model, std::size_t max_per_group,
                                    std::size_t m, std::size_t panels, std::uint64_t seed);

}  // namespace percept::sim
