#include "percept/metrics/ace.hpp"

#include <cmath>
#include <string>

#include "percept/core/errors.hpp"
#include "percept/metrics/glcm.hpp"

namespace percept::metrics {

double ace(const LumaImage& a, const LumaImage& b, const AceOptions& options) {
  if (options.raw_counts && (a.width != b.width || a.height != b.height))
    throw UsageError(
        "the raw-count ACE compares pair counts, so both images must have the same "
        "size (got " +
        std::to_string(a.width) + "×" + std::to_string(a.height) + " and " +
        std::to_string(b.width) + "×" + std::to_string(b.height) + ")");
  const auto set = thesis_displacements(options.tnx, options.tny);
  const int g = options.levels;
  // Both images in one call: their 2 × |D| matrices share the threads (no idle core while the
  // last matrices of the first image are counted).
  const auto qa = quantise(a, g), qb = quantise(b, g);
  const auto sets = glcm_sets({{&qa, a.width, a.height}, {&qb, b.width, b.height}}, g, set,
                              options.symmetric, options.threads);
  const auto& ga = sets[0];
  const auto& gb = sets[1];
  double total = 0;
  for (std::size_t k = 0; k < set.size(); ++k) {
    double sum = 0;
    const auto& ca = ga[k].counts;
    const auto& cb = gb[k].counts;
    if (options.raw_counts) {
      for (std::size_t c = 0; c < ca.size(); ++c)
        sum += static_cast<double>(ca[c] > cb[c] ? ca[c] - cb[c] : cb[c] - ca[c]);
    } else {
      const double na = static_cast<double>(ga[k].pairs);
      const double nb = static_cast<double>(gb[k].pairs);
      for (std::size_t c = 0; c < ca.size(); ++c)
        sum += std::abs(static_cast<double>(ca[c]) / na - static_cast<double>(cb[c]) / nb);
    }
    total += sum;
  }
  return total / static_cast<double>(set.size());
}

}  // namespace percept::metrics
