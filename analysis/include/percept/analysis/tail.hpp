#pragma once
// Tail probabilities for p-values, from Boost.Math, with log10 of the same probability that stays
// finite where the probability itself underflows a double (below ~1e-308).
namespace percept::analysis {

struct Tail {
  double p = 1;        // the probability (0 only where it underflows)
  double log10_p = 0;  // log10 of the probability, finite whenever the statistic is
};

// P(χ²_df ≥ x).
Tail chi2_sf(double x, double df);
// P(Z ≥ z), Z standard normal.
Tail normal_sf(double z);
// min(1, 2 P(Z ≥ |z|)).
Tail normal_two_sided(double z);
// Tail from a probability computed elsewhere (log10 of it; −inf for 0).
Tail tail_from_p(double p);
// 2 × tail, clipped to 1.
Tail doubled(Tail t);

}  // namespace percept::analysis
