#include "percept/analysis/binomial.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace percept::analysis
