#include "percept/analysis/correlation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "percept/analysis/ranking.hpp"
#include "percept/analysis/tail.hpp"
#include "percept/core/errors.hpp"

namespace percept::analysis {
namespace {

void require_pairs(std::span<const double> x, std::span<const double> y, std::size_t min_n,
                   const char* what) {
  if (x.size() != y.size())
    throw RuntimeError(std::string(what) + " needs samples of the same length (" +
                       std::to_string(x.size()) + " and " + std::to_string(y.size()) + ")");
  if (x.size() < min_n)
    throw RuntimeError(std::string(what) + " needs at least " + std::to_string(min_n) + " pairs");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw RuntimeError(std::string(what) + ": pair " + std::to_string(i + 1) +
                         " is not a finite number");
}

double mean(std::span<const double> v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

bool constant(std::span<const double> v) {
  return std::all_of(v.begin(), v.end(), [&](double a) { return a == v[0]; });
}

// p of a t statistic with df degrees of freedom.
double t_p(double t, double df, Alternative alt) {
  boost::math::students_t dist(df);
  if (std::isinf(t)) {
    const bool pos = t > 0;
    if (alt == Alternative::two_sided) return 0;
    return (alt == Alternative::greater) == pos ? 0.0 : 1.0;
  }
  switch (alt) {
    case Alternative::greater:
      return boost::math::cdf(boost::math::complement(dist, t));
    case Alternative::less:
      return boost::math::cdf(dist, t);
    default:
      return 2 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
  }
}

// Strict inversions of v (merge sort), i.e. pairs i < j with v[i] > v[j].
std::int64_t inversions(std::vector<std::int64_t>& v, std::vector<std::int64_t>& tmp,
                        std::size_t lo, std::size_t hi) {
  if (hi - lo < 2) return 0;
  const std::size_t mid = (lo + hi) / 2;
  std::int64_t count = inversions(v, tmp, lo, mid) + inversions(v, tmp, mid, hi);
  std::size_t i = lo, j = mid, k = lo;
  while (i < mid && j < hi) {
    if (v[j] < v[i]) {
      count += static_cast<std::int64_t>(mid - i);
      tmp[k++] = v[j++];
    } else {
      tmp[k++] = v[i++];
    }
  }
  while (i < mid) tmp[k++] = v[i++];
  while (j < hi) tmp[k++] = v[j++];
  std::copy(tmp.begin() + static_cast<std::ptrdiff_t>(lo),
            tmp.begin() + static_cast<std::ptrdiff_t>(hi),
            v.begin() + static_cast<std::ptrdiff_t>(lo));
  return count;
}

// Dense ranks 1..k of v.
std::vector<std::int64_t> dense(std::span<const double> v) {
  std::vector<double> s(v.begin(), v.end());
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  std::vector<std::int64_t> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out[i] = std::lower_bound(s.begin(), s.end(), v[i]) - s.begin() + 1;
  return out;
}

struct TieStats {
  double pairs = 0, t0 = 0, t1 = 0;  // Σ t(t−1)/2, Σ t(t−1)(t−2), Σ t(t−1)(2t+5)
};
TieStats tie_stats(const std::vector<std::int64_t>& ranks) {
  std::vector<std::int64_t> cnt(ranks.size() + 2, 0);
  for (auto r : ranks) ++cnt[static_cast<std::size_t>(r)];
  TieStats s;
  for (auto c64 : cnt) {
    if (c64 < 2) continue;
    const double c = static_cast<double>(c64);
    s.pairs += c * (c - 1) / 2;
    s.t0 += c * (c - 1) * (c - 2);
    s.t1 += c * (c - 1) * (2 * c + 5);
  }
  return s;
}

// scipy.stats._mstats_basic._kendall_p_exact, same recurrence.
double kendall_p_exact(std::int64_t n, std::int64_t c, Alternative alt) {
  const std::int64_t half = n * (n - 1) / 2;
  const bool in_right_tail = c >= half - c;
  const bool alternative_greater = alt == Alternative::greater;
  c = std::min(c, half - c);
  double prob = 1, p_mass_at_c = 0;
  auto factorial = [](std::int64_t k) { return std::tgamma(static_cast<double>(k) + 1); };
  if (n == 1) {
    prob = 1;
    p_mass_at_c = 1;
  } else if (n == 2) {
    prob = 1;
    p_mass_at_c = 0.5;
  } else if (c == 0) {
    prob = n < 171 ? 2.0 / factorial(n) : 0.0;
    p_mass_at_c = prob / 2;
  } else if (c == 1) {
    prob = n < 172 ? 2.0 / factorial(n - 1) : 0.0;
    p_mass_at_c = static_cast<double>(n - 1) / factorial(n);
  } else if (4 * c == n * (n - 1) && alt == Alternative::two_sided) {
    prob = 1;
  } else {
    const auto C = static_cast<std::size_t>(c);
    std::vector<double> cur(C + 1, 0.0), prev;
    cur[0] = 1;
    cur[1] = 1;
    for (std::int64_t j = 3; j <= n; ++j) {
      std::partial_sum(cur.begin(), cur.end(), cur.begin());
      if (n >= 171)
        for (double& v : cur) v /= static_cast<double>(j);
      const auto uj = static_cast<std::size_t>(j);
      if (uj <= C) {
        prev = cur;
        for (std::size_t i = uj; i <= C; ++i) cur[i] -= prev[i - uj];
      }
    }
    const double total = std::accumulate(cur.begin(), cur.end(), 0.0);
    if (n < 171) {
      prob = 2.0 * total / factorial(n);
      p_mass_at_c = cur.back() / factorial(n);
    } else {
      prob = total;
      p_mass_at_c = cur.back() / 2;
    }
  }
  if (alt != Alternative::two_sided) {
    if (in_right_tail == alternative_greater)
      prob /= 2;
    else
      prob = 1 - prob / 2 + p_mass_at_c;
  }
  return std::clamp(prob, 0.0, 1.0);
}

}  // namespace

Pearson pearson(std::span<const double> x, std::span<const double> y, Alternative alternative) {
  require_pairs(x, y, 2, "Pearson's r");
  Pearson out;
  out.n = x.size();
  const double dn = static_cast<double>(x.size());
  const double xmean = mean(x), ymean = mean(y);
  if (constant(x) || constant(y)) {
    out.r = out.p = out.slope = out.intercept = out.r2 = out.slope_p = std::nan("");
    out.slope_stderr = out.intercept_stderr = std::nan("");
    out.warning = std::string("an input is constant: the correlation is undefined") +
                  (constant(x) ? "" : " (the slope is 0)");
    if (!constant(x)) {
      out.slope = 0;
      out.intercept = ymean;
    }
    return out;
  }
  std::vector<double> xm(x.size()), ym(y.size());
  double nx = 0, ny = 0, sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xm[i] = x[i] - xmean;
    ym[i] = y[i] - ymean;
    sxx += xm[i] * xm[i];
    syy += ym[i] * ym[i];
    sxy += xm[i] * ym[i];
  }
  nx = std::sqrt(sxx);
  ny = std::sqrt(syy);
  if (x.size() == 2) {
    const auto sgn = [](double v) { return static_cast<double>((v > 0) - (v < 0)); };
    out.r = sgn(x[1] - x[0]) * sgn(y[1] - y[0]);
    out.p = 1;
  } else {
    double r = 0;
    for (std::size_t i = 0; i < x.size(); ++i) r += (xm[i] / nx) * (ym[i] / ny);
    out.r = std::clamp(r, -1.0, 1.0);
    const double ab = dn / 2 - 1;
    boost::math::beta_distribution<double> dist(ab, ab);  // on [0, 1]: r = 2u − 1
    const auto sf = [&](double r0) {
      return boost::math::cdf(boost::math::complement(dist, (r0 + 1) / 2));
    };
    switch (alternative) {
      case Alternative::greater:
        out.p = sf(out.r);
        break;
      case Alternative::less:
        out.p = boost::math::cdf(dist, (out.r + 1) / 2);
        break;
      default:
        out.p = 2 * sf(std::fabs(out.r));
    }
  }
  // linregress (np.cov with bias = 1)
  const double ssxm = sxx / dn, ssym = syy / dn, ssxym = sxy / dn;
  double r = ssxym / std::sqrt(ssxm * ssym);
  r = std::clamp(r, -1.0, 1.0);
  out.slope = ssxym / ssxm;
  out.intercept = ymean - out.slope * xmean;
  out.r2 = r * r;
  if (x.size() == 2) {
    out.slope_p = y[0] == y[1] ? 1.0 : 0.0;
    out.slope_stderr = out.intercept_stderr = 0;
  } else {
    const double df = dn - 2, tiny = 1e-20;
    const double t = r * std::sqrt(df / ((1.0 - r + tiny) * (1.0 + r + tiny)));
    out.slope_p = t_p(t, df, alternative);
    out.slope_stderr = std::sqrt((1 - r * r) * ssym / ssxm / df);
    out.intercept_stderr = out.slope_stderr * std::sqrt(ssxm + xmean * xmean);
  }
  return out;
}

KendallTau kendall_tau(std::span<const double> x, std::span<const double> y, TestMethod method,
                       Alternative alternative) {
  require_pairs(x, y, 1, "Kendall's tau");
  const std::size_t n = x.size();
  KendallTau out;
  auto rx = dense(x), ry = dense(y);
  // Sort by (x, y); discordant pairs are then the strict inversions of y.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return rx[a] != rx[b] ? rx[a] < rx[b] : ry[a] < ry[b];
  });
  std::vector<std::int64_t> ys(n), tmp(n);
  std::int64_t ntie = 0;
  for (std::size_t i = 0; i < n; ++i) ys[i] = ry[order[i]];
  for (std::size_t i = 0; i < n;) {  // joint ties
    std::size_t j = i + 1;
    while (j < n && rx[order[j]] == rx[order[i]] && ry[order[j]] == ry[order[i]]) ++j;
    const auto c = static_cast<std::int64_t>(j - i);
    ntie += c * (c - 1) / 2;
    i = j;
  }
  const std::int64_t dis = inversions(ys, tmp, 0, n);
  const TieStats tx = tie_stats(rx), ty = tie_stats(ry);
  const auto size = static_cast<std::int64_t>(n);
  const std::int64_t tot = size * (size - 1) / 2;
  const auto xtie = static_cast<std::int64_t>(tx.pairs), ytie = static_cast<std::int64_t>(ty.pairs);
  if (xtie == tot || ytie == tot) {
    out.tau = out.p = std::nan("");
    out.warning = "an input is constant: Kendall's tau is undefined";
    out.method = "none";
    return out;
  }
  const double con_minus_dis = static_cast<double>(tot - xtie - ytie + ntie - 2 * dis);
  out.tau = con_minus_dis / std::sqrt(static_cast<double>(tot - xtie)) /
            std::sqrt(static_cast<double>(tot - ytie));
  out.tau = std::clamp(out.tau, -1.0, 1.0);
  if (method == TestMethod::exact && (xtie != 0 || ytie != 0))
    throw RuntimeError("Kendall's tau: the exact method cannot be used with ties");
  if (method == TestMethod::automatic)
    method = (xtie == 0 && ytie == 0) && (size <= 33 || std::min(dis, tot - dis) <= 1)
                 ? TestMethod::exact
                 : TestMethod::asymptotic;
  if (method == TestMethod::exact) {
    out.p = kendall_p_exact(size, tot - dis, alternative);
    out.method = "exact";
  } else {
    const double dn = static_cast<double>(n), m = dn * (dn - 1);
    const double var = (m * (2 * dn + 5) - tx.t1 - ty.t1) / 18 +
                       (2 * static_cast<double>(xtie) * static_cast<double>(ytie)) / m +
                       tx.t0 * ty.t0 / (9 * m * (dn - 2));
    const double z = con_minus_dis / std::sqrt(var);
    const Tail t = alternative == Alternative::two_sided ? normal_two_sided(z)
                   : alternative == Alternative::greater ? normal_sf(z)
                                                         : normal_sf(-z);
    out.p = t.p;
    out.method = "asymptotic";
  }
  return out;
}

Spearman spearman(std::span<const double> x, std::span<const double> y, Alternative alternative) {
  require_pairs(x, y, 2, "Spearman's rho");
  Spearman out;
  if (constant(x) || constant(y)) {
    out.rho = out.p = std::nan("");
    out.warning = "an input is constant: Spearman's rho is undefined";
    return out;
  }
  const auto rx = mid_ranks(x), ry = mid_ranks(y);
  const double mx = mean(rx), my = mean(ry);
  double sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
    sxy += (rx[i] - mx) * (ry[i] - my);
  }
  out.rho = std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
  const double df = static_cast<double>(x.size()) - 2;
  if (df <= 0) {
    out.p = std::nan("");
    out.warning = "Spearman's p needs at least 3 pairs";
    return out;
  }
  const double t = out.rho * std::sqrt(df / ((out.rho + 1.0) * (1.0 - out.rho)));
  out.p = t_p(t, df, alternative);
  return out;
}

}  // namespace percept::analysis
