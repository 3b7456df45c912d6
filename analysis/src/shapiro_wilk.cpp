// AS R94 (Royston, Applied Statistics 44(4), 1995): coefficients a_i from Royston's polynomial
// approximations, W as the squared correlation of a and the ordered sample, and the p-value from
// Royston's normalising transformations of 1 − W.
#include <algorithm>
#include <cmath>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "percept/analysis/normality.hpp"
#include "percept/analysis/ranking.hpp"
#include "percept/core/errors.hpp"

namespace percept::analysis {
namespace {

// c[0] + c[1] x + ... + c[n−1] x^(n−1)
double poly(const double* c, int n, double x) {
  double r = c[0];
  if (n > 1) {
    double p = x * c[n - 1];
    for (int j = n - 2; j > 0; --j) p = (p + c[j]) * x;
    r += p;
  }
  return r;
}

double qnorm(double p) { return boost::math::quantile(boost::math::normal(), p); }

}  // namespace

ShapiroWilk shapiro_wilk(std::span<const double> input) {
  for (std::size_t i = 0; i < input.size(); ++i)
    if (!std::isfinite(input[i]))
      throw RuntimeError("Shapiro-Wilk: value " + std::to_string(i + 1) +
                         " is not a finite number");
  const std::size_t n = input.size();
  if (n < 3 || n > 5000)
    throw RuntimeError("Shapiro-Wilk needs between 3 and 5000 values, got " + std::to_string(n));
  std::vector<double> x(input.begin(), input.end());
  std::sort(x.begin(), x.end());
  double range = x[n - 1] - x[0];
  if (range == 0) throw RuntimeError("Shapiro-Wilk is undefined: all values are identical");
  if (range < 1e-10) {  // as R: rescale tiny ranges first
    for (double& v : x) v /= range;
    range = x[n - 1] - x[0];
  }

  static const double g[] = {-2.273, .459};
  static const double c1[] = {0., .221157, -.147981, -2.07119, 4.434685, -2.706056};
  static const double c2[] = {0., .042981, -.293762, -1.752461, 5.682633, -3.582633};
  static const double c3[] = {.544, -.39978, .025054, -6.714e-4};
  static const double c4[] = {1.3822, -.77857, .062767, -.0020322};
  static const double c5[] = {-1.5861, -.31082, -.083751, .0038915};
  static const double c6[] = {-.4803, -.082676, .0030302};

  const std::size_t nn2 = n / 2;
  const double an = static_cast<double>(n);
  std::vector<double> a(nn2 + 1, 0.0);  // 1-based a[1..nn2]
  if (n == 3) {
    a[1] = std::sqrt(0.5);
  } else {
    const double an25 = an + .25;
    std::vector<double> m(nn2 + 1);
    double summ2 = 0;
    for (std::size_t i = 1; i <= nn2; ++i) {
      m[i] = qnorm((static_cast<double>(i) - .375) / an25);
      summ2 += m[i] * m[i];
    }
    summ2 *= 2;
    const double ssumm2 = std::sqrt(summ2), rsn = 1 / std::sqrt(an);
    const double a1 = poly(c1, 6, rsn) - m[1] / ssumm2;
    std::size_t i1;
    double fac;
    if (n > 5) {
      i1 = 3;
      const double a2 = -m[2] / ssumm2 + poly(c2, 6, rsn);
      fac = std::sqrt((summ2 - 2 * (m[1] * m[1]) - 2 * (m[2] * m[2])) /
                      (1 - 2 * (a1 * a1) - 2 * (a2 * a2)));
      a[2] = a2;
    } else {
      i1 = 2;
      fac = std::sqrt((summ2 - 2 * (m[1] * m[1])) / (1 - 2 * (a1 * a1)));
    }
    a[1] = a1;
    for (std::size_t i = i1; i <= nn2; ++i) a[i] = -m[i] / fac;
  }

  // W = squared correlation between the antisymmetric coefficient vector and the sample, with
  // both centred (the sample scaled by its range), computed as 1 − w1 for precision near 1.
  double sa = 0, sx = 0;
  auto coef = [&](std::size_t i) -> double {  // full coefficient of x[i], 0-based
    const std::size_t j = n - 1 - i;
    if (i == j) return 0.0;
    return i < j ? -a[i + 1] : a[j + 1];
  };
  for (std::size_t i = 0; i < n; ++i) {
    sa += coef(i);
    sx += x[i] / range;
  }
  sa /= an;
  sx /= an;
  double ssa = 0, ssx = 0, sax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double asa = coef(i) - sa, xsx = x[i] / range - sx;
    ssa += asa * asa;
    ssx += xsx * xsx;
    sax += asa * xsx;
  }
  const double ssassx = std::sqrt(ssa * ssx);
  const double w1 = (ssassx - sax) * (ssassx + sax) / (ssa * ssx);
  ShapiroWilk out;
  out.W = 1 - w1;

  if (n == 3) {
    const double pi6 = 1.90985931710274, stqr = 1.04719755119660;  // 6/π, π/3
    out.p = std::max(0.0, pi6 * (std::asin(std::sqrt(out.W)) - stqr));
    return out;
  }
  double y = std::log(w1);
  const double xx = std::log(an);
  double mean, sd;
  if (n <= 11) {
    const double gamma = poly(g, 2, an);
    if (y >= gamma) {
      out.p = 1e-99;  // as AS R94: W this small is off Royston's scale
      return out;
    }
    y = -std::log(gamma - y);
    mean = poly(c3, 4, an);
    sd = std::exp(poly(c4, 4, an));
  } else {
    mean = poly(c5, 4, xx);
    sd = std::exp(poly(c6, 3, xx));
  }
  out.p = boost::math::cdf(boost::math::complement(boost::math::normal(mean, sd), y));
  return out;
}

QQPlot normal_qq(std::span<const double> input) {
  const std::size_t n = input.size();
  if (n < 2) throw RuntimeError("a Q-Q plot needs at least 2 values");
  QQPlot q;
  q.sample.assign(input.begin(), input.end());
  std::sort(q.sample.begin(), q.sample.end());
  const double a = n <= 10 ? 3.0 / 8 : 0.5, dn = static_cast<double>(n);
  for (std::size_t i = 1; i <= n; ++i)
    q.theoretical.push_back(qnorm((static_cast<double>(i) - a) / (dn + 1 - 2 * a)));
  const double x1 = qnorm(0.25), x2 = qnorm(0.75);
  const double y1 = quantile_type7(q.sample, 0.25), y2 = quantile_type7(q.sample, 0.75);
  q.line_slope = (y2 - y1) / (x2 - x1);
  q.line_intercept = y1 - q.line_slope * x1;
  return q;
}

}  // namespace percept::analysis
