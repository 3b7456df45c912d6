#include "percept/analysis/case_v.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include <Eigen/Dense>
#include <boost/math/special_functions/erf.hpp>

#include "percept/core/errors.hpp"

namespace percept::analysis {
namespace {

// log Φ(d), λ(d) = φ(d)/Φ(d) = d/dd log Φ(d), stable for d ≪ 0.
struct Probit {
  double log_cdf, lambda;
};
Probit probit(double d) {
  const double e = boost::math::erfc(-d / M_SQRT2);  // 2 Φ(d)
  if (d > -30) {
    const double phi = std::exp(-0.5 * d * d) / std::sqrt(2 * M_PI);
    return {std::log(0.5 * e), phi / (0.5 * e)};
  }
  // Mills ratio continued fraction for the far tail.
  const double z = -d;
  double f = z;
  for (int k = 60; k >= 1; --k) f = z + k / f;
  return {-0.5 * z * z - 0.5 * std::log(2 * M_PI) - std::log(f), f};
}

double log_likelihood(const Eigen::VectorXd& q, const Eigen::MatrixXd& w) {
  double L = 0;
  const auto n = q.size();
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      if (i != j && w(i, j) > 0) L += w(i, j) * probit(q(i) - q(j)).log_cdf;
  return L;
}

// Newton's method on the concave log-likelihood, with the mean fixed at 0.
Eigen::VectorXd fit(const Eigen::MatrixXd& w, int& iterations,
                    const Eigen::VectorXd* start = nullptr) {
  const auto n = w.rows();
  Eigen::VectorXd q = start ? *start : Eigen::VectorXd::Zero(n);
  double L = log_likelihood(q, w);
  for (iterations = 0; iterations < 200; ++iterations) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);  // −Hessian
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        if (i == j || w(i, j) <= 0) continue;
        const double d = q(i) - q(j);
        const Probit p = probit(d);
        const double g1 = w(i, j) * p.lambda, h = w(i, j) * p.lambda * (d + p.lambda);
        g(i) += g1;
        g(j) -= g1;
        H(i, i) += h;
        H(j, j) += h;
        H(i, j) -= h;
        H(j, i) -= h;
      }
    if (g.lpNorm<Eigen::Infinity>() < 1e-11 * std::max(1.0, w.sum() / static_cast<double>(n)))
      break;
    H.array() += 1.0 / static_cast<double>(n);  // pins the mean (null space of the Hessian)
    Eigen::VectorXd step = H.ldlt().solve(g);
    double t = 1;
    for (int k = 0; k < 40; ++k, t *= 0.5) {
      Eigen::VectorXd next = q + t * step;
      next.array() -= next.mean();
      const double Ln = log_likelihood(next, w);
      if (Ln >= L - 1e-12 * std::fabs(L)) {
        q = next;
        L = Ln;
        break;
      }
    }
    if (t * step.lpNorm<Eigen::Infinity>() < 1e-13) break;
  }
  return q;
}

Eigen::MatrixXd weights(const std::vector<std::vector<double>>& wins, double prior) {
  const auto n = static_cast<Eigen::Index>(wins.size());
  Eigen::MatrixXd w(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      w(i, j) =
          i == j ? 0.0 : wins[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] + prior / 2;
  return w;
}

// Win counts of a weighted set of judges (weight = multiplicity in a bootstrap sample).
void accumulate_wins(const RankingMatrix& m, const std::vector<std::uint32_t>& mult,
                     std::vector<std::vector<double>>& wins) {
  const std::size_t n = m.item_count();
  for (auto& r : wins) std::fill(r.begin(), r.end(), 0.0);
  std::vector<double> upper(n * n, 0.0);  // i < j: wins of i, ties counted ½
  std::vector<double> ties(n * n, 0.0);
  double total = 0;
  for (std::size_t j = 0; j < m.judges(); ++j) {
    if (mult[j] == 0) continue;
    const double c = mult[j];
    total += c;
    auto r = m.row(j);
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) {
        if (r[a] < r[b])
          upper[a * n + b] += c;
        else if (r[a] == r[b])
          ties[a * n + b] += c;
      }
  }
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const double t = ties[a * n + b], wa = upper[a * n + b] + t / 2;
      wins[a][b] = wa;
      wins[b][a] = total - wa;
    }
}

CaseV from_fit(std::vector<std::string> items, const Eigen::VectorXd& q, int iterations) {
  CaseV out;
  out.items = std::move(items);
  out.iterations = iterations;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    out.scale_z.push_back(q(i));
    out.scale_jod.push_back(q(i) / z_per_jod);
  }
  return out;
}

}  // namespace

PairCounts pair_counts(const RankingMatrix& matrix) {
  PairCounts pc;
  pc.items = matrix.items();
  const std::size_t n = matrix.item_count();
  pc.wins.assign(n, std::vector<double>(n, 0.0));
  accumulate_wins(matrix, std::vector<std::uint32_t>(matrix.judges(), 1), pc.wins);
  return pc;
}

CaseV thurstone_case_v(const PairCounts& counts, double prior_weight) {
  const std::size_t n = counts.items.size();
  if (n < 2) throw RuntimeError("Thurstone Case V needs at least 2 items");
  if (!(prior_weight >= 0)) throw RuntimeError("the Case V prior weight must be ≥ 0");
  int it = 0;
  const Eigen::VectorXd q = fit(weights(counts.wins, prior_weight), it);
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!std::isfinite(q(i)))
      throw RuntimeError("Thurstone Case V did not converge (a unanimous pair needs a prior > 0)");
  return from_fit(counts.items, q, it);
}

CaseV thurstone_case_v(const RankingMatrix& matrix, const CaseVOptions& options) {
  if (matrix.judges() == 0) throw RuntimeError("Thurstone Case V needs at least 1 judge");
  CaseV out = thurstone_case_v(pair_counts(matrix), options.prior_weight);
  out.seed = options.seed;
  out.bootstrap = options.bootstrap;
  if (options.bootstrap == 0) return out;
  if (!(options.confidence > 0 && options.confidence < 1))
    throw RuntimeError("the confidence level must be between 0 and 1");
  const std::size_t n = matrix.item_count(), m = matrix.judges(), B = options.bootstrap;
  // Resample b draws from its own generator, seeded from (seed, b), so the result does not depend
  // on the thread count or the chunking below.
  auto resample = [&](std::size_t b, std::uint32_t* mult) {
    std::mt19937_64 rng(options.seed + 0x9E3779B97F4A7C15ULL * (b + 1));
    std::fill(mult, mult + m, 0u);
    for (std::size_t k = 0; k < m; ++k) ++mult[rng() % m];
  };
  // The win counts of a resample are multiplicities · T, T (judges × pairs) holding each judge's
  // outcome of each pair (1, ½ or 0): one matrix product per chunk of resamples. In float the
  // products and sums of these integers and halves are exact (totals < 2^23), so the order of
  // summation does not matter.
  const std::size_t P = n * (n - 1) / 2;
  const std::size_t judge_chunk = std::min<std::size_t>(m, 1u << 16);
  const bool cache_T = m * P <= (std::size_t{1} << 25);
  auto fill_T = [&](std::size_t j0, std::size_t rows, Eigen::MatrixXf& T) {
    T.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(P));
    for (std::size_t j = 0; j < rows; ++j) {
      auto r = matrix.row(j0 + j);
      std::size_t k = 0;
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b, ++k)
          T(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) = r[a] < r[b]    ? 1.0f
                                                                          : r[a] == r[b] ? 0.5f
                                                                                         : 0.0f;
    }
  };
  Eigen::MatrixXf T_all;
  if (cache_T) fill_T(0, m, T_all);
  const Eigen::VectorXd start = [&] {
    Eigen::VectorXd v(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) v(static_cast<Eigen::Index>(i)) = out.scale_z[i];
    return v;
  }();
  const std::size_t resample_chunk = 16;
  std::vector<std::vector<double>> samples(B);
  auto work = [&](std::size_t first_chunk, std::size_t step) {
    std::vector<std::uint32_t> mult(resample_chunk * m);
    Eigen::MatrixXf M, T, W;
    std::vector<std::vector<double>> wins(n, std::vector<double>(n, 0.0));
    for (std::size_t c = first_chunk; c * resample_chunk < B; c += step) {
      const std::size_t b0 = c * resample_chunk, nb = std::min(resample_chunk, B - b0);
      for (std::size_t k = 0; k < nb; ++k) resample(b0 + k, mult.data() + k * m);
      W = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(nb), static_cast<Eigen::Index>(P));
      for (std::size_t j0 = 0; j0 < m; j0 += judge_chunk) {
        const std::size_t rows = std::min(judge_chunk, m - j0);
        M.resize(static_cast<Eigen::Index>(nb), static_cast<Eigen::Index>(rows));
        for (std::size_t k = 0; k < nb; ++k)
          for (std::size_t j = 0; j < rows; ++j)
            M(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) =
                static_cast<float>(mult[k * m + j0 + j]);
        if (cache_T) {
          W.noalias() +=
              M * T_all.middleRows(static_cast<Eigen::Index>(j0), static_cast<Eigen::Index>(rows));
        } else {
          fill_T(j0, rows, T);
          W.noalias() += M * T;
        }
      }
      for (std::size_t k = 0; k < nb; ++k) {
        std::size_t idx = 0;
        for (std::size_t a = 0; a < n; ++a)
          for (std::size_t b = a + 1; b < n; ++b, ++idx) {
            const double wa = W(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(idx));
            wins[a][b] = wa;
            wins[b][a] = static_cast<double>(m) - wa;
          }
        int it = 0;
        const Eigen::VectorXd q = fit(weights(wins, options.prior_weight), it, &start);
        samples[b0 + k].assign(q.data(), q.data() + q.size());
      }
    }
  };
  const std::size_t chunks = (B + resample_chunk - 1) / resample_chunk;
  const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1,
                                                      std::min<std::size_t>(chunks, 8));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
  work(0, threads);
  for (auto& t : pool) t.join();
  const double alpha = (1 - options.confidence) / 2;
  std::vector<double> col(B);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t b = 0; b < B; ++b) col[b] = samples[b][i];
    const double lo = quantile_type7(col, alpha), hi = quantile_type7(col, 1 - alpha);
    out.ci_low_z.push_back(lo);
    out.ci_high_z.push_back(hi);
    out.ci_low_jod.push_back(lo / z_per_jod);
    out.ci_high_jod.push_back(hi / z_per_jod);
  }
  return out;
}

}  // namespace percept::analysis
