#include "percept/metrics/haralick.hpp"

#include <cmath>
#include <string>

#include "percept/core/errors.hpp"

namespace percept::metrics {

HaralickFeatures haralick(const std::vector<double>& matrix, int levels) {
  const std::size_t n = static_cast<std::size_t>(levels);
  if (levels < 1 || matrix.size() != n * n)
    throw UsageError("a GLCM of " + std::to_string(levels) + " levels needs " +
                     std::to_string(n * n) + " entries, got " + std::to_string(matrix.size()));
  double total = 0;
  for (double v : matrix) total += v;
  if (!(total > 0)) throw UsageError("a GLCM must have a positive sum to compute its features");

  HaralickFeatures f;
  double mean_i = 0, mean_j = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double p = matrix[i * n + j] / total;
      const double d = static_cast<double>(i) - static_cast<double>(j);
      f.contrast += p * d * d;
      f.dissimilarity += p * std::abs(d);
      f.homogeneity += p / (1.0 + d * d);
      f.asm_ += p * p;
      if (p > 0) f.entropy -= p * std::log(p);
      mean_i += static_cast<double>(i) * p;
      mean_j += static_cast<double>(j) * p;
    }
  f.energy = std::sqrt(f.asm_);
  double var_i = 0, var_j = 0, cov = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double p = matrix[i * n + j] / total;
      const double di = static_cast<double>(i) - mean_i;
      const double dj = static_cast<double>(j) - mean_j;
      var_i += p * di * di;
      var_j += p * dj * dj;
      cov += p * di * dj;
    }
  const double sd_i = std::sqrt(var_i), sd_j = std::sqrt(var_j);
  f.correlation = (sd_i < 1e-15 || sd_j < 1e-15) ? 1.0 : cov / (sd_i * sd_j);
  return f;
}

}  // namespace percept::metrics
