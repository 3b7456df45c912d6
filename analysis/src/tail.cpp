#include "percept/analysis/tail.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/special_functions/gamma.hpp>

namespace percept::analysis {
namespace {

constexpr double ln10 = 2.302585092994045684;

// ln of Γ(a, x)/Γ(a) by the Legendre continued fraction (modified Lentz), only used where
// Boost's regularised gamma_q underflows (x far above a, where the fraction converges fast).
double log_gamma_q_cf(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1) < 1e-16) break;
  }
  return -x + a * std::log(x) - boost::math::lgamma(a) + std::log(h);
}

// ln P(Z ≥ z) for large z: ln φ(z) + ln of the Mills ratio by its continued fraction.
double log_normal_sf_large(double z) {
  double f = z;  // evaluate z + 1/(z + 2/(z + 3/(z + ...))) from the tail
  for (int k = 60; k >= 1; --k) f = z + k / f;
  return -0.5 * z * z - 0.5 * std::log(2 * M_PI) - std::log(f);
}

}  // namespace

Tail tail_from_p(double p) {
  return {p, p > 0 ? std::log10(p) : -std::numeric_limits<double>::infinity()};
}

Tail doubled(Tail t) {
  if (t.p >= 0.5) return {1.0, 0.0};
  return {2 * t.p, t.log10_p + std::log10(2.0)};
}

Tail chi2_sf(double x, double df) {
  if (std::isnan(x)) return {std::nan(""), std::nan("")};
  if (x <= 0) return {1.0, 0.0};
  if (std::isinf(x)) return {0.0, -std::numeric_limits<double>::infinity()};
  const double p = boost::math::gamma_q(df / 2, x / 2);
  if (p >= std::numeric_limits<double>::min()) return tail_from_p(p);
  return {p, log_gamma_q_cf(df / 2, x / 2) / ln10};
}

Tail normal_sf(double z) {
  if (std::isnan(z)) return {std::nan(""), std::nan("")};
  if (z == -std::numeric_limits<double>::infinity()) return {1.0, 0.0};
  if (z == std::numeric_limits<double>::infinity())
    return {0.0, -std::numeric_limits<double>::infinity()};
  const double p = boost::math::cdf(boost::math::complement(boost::math::normal(), z));
  if (p >= std::numeric_limits<double>::min() || z < 30) return tail_from_p(p);
  return {p, log_normal_sf_large(z) / ln10};
}

Tail normal_two_sided(double z) { return doubled(normal_sf(std::fabs(z))); }

}  // namespace percept::analysis
