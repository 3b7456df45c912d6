#include "exact_distributions.hpp"

#include <algorithm>
#include <numeric>

#include "percept/core/errors.hpp"

namespace percept::analysis::exact {

Distribution subset_sum_distribution(std::span<const std::int64_t> scores, std::size_t k) {
  const std::size_t N = scores.size();
  if (k > N) throw RuntimeError("subset larger than the sample");
  std::vector<std::int64_t> sorted(scores.begin(), scores.end());
  std::sort(sorted.begin(), sorted.end());
  const std::int64_t lo = std::accumulate(sorted.begin(), sorted.begin() + k, std::int64_t{0});
  const std::int64_t hi = std::accumulate(sorted.end() - k, sorted.end(), std::int64_t{0});
  const auto width = static_cast<std::size_t>(hi + 1);  // sums 0..hi of up to k scores
  const double cost =
      static_cast<double>(N) * static_cast<double>(k + 1) * static_cast<double>(width);
  if (cost > 4e9)
    throw RuntimeError("the exact distribution is too large to compute (" + std::to_string(N) +
                       " observations); use --method asymptotic");
  // P[c][s]: probability that a random c-subset of the first j scores sums to s. Adding score j:
  // P_j(c, s) = (j − c)/j · P_{j−1}(c, s) + c/j · P_{j−1}(c − 1, s − v_j).
  std::vector<std::vector<double>> P(k + 1, std::vector<double>(width, 0.0));
  std::vector<std::int64_t> max_sum(k + 1, 0);  // highest reachable sum per c so far
  // Lowest reachable sum of c scores: the c smallest (scores are added in ascending order).
  std::vector<std::size_t> min_sum(k + 1, 0);
  for (std::size_t c = 1; c <= k; ++c)
    min_sum[c] = min_sum[c - 1] + static_cast<std::size_t>(sorted[c - 1]);
  P[0][0] = 1;
  for (std::size_t j = 1; j <= N; ++j) {
    const auto v = static_cast<std::size_t>(sorted[j - 1]);
    const double dj = static_cast<double>(j);
    for (std::size_t c = std::min(k, j); c >= 1; --c) {
      const double keep = (dj - static_cast<double>(c)) / dj, take = static_cast<double>(c) / dj;
      const auto top =
          static_cast<std::size_t>(std::max(max_sum[c], max_sum[c - 1] + sorted[j - 1]));
      auto& cur = P[c];
      const auto& prev = P[c - 1];
      for (std::size_t s = top + 1; s-- > min_sum[c];) {
        double val = keep * cur[s];
        if (s >= v) val += take * prev[s - v];
        cur[s] = val;
      }
      max_sum[c] = static_cast<std::int64_t>(top);
    }
  }
  Distribution d;
  d.offset = lo;
  d.pmf.assign(P[k].begin() + lo, P[k].begin() + hi + 1);
  return d;
}

Distribution sign_flip_distribution(std::span<const std::int64_t> scores) {
  const std::int64_t total = std::accumulate(scores.begin(), scores.end(), std::int64_t{0});
  const auto width = static_cast<std::size_t>(total + 1);
  if (static_cast<double>(scores.size()) * static_cast<double>(width) > 4e9)
    throw RuntimeError("the exact distribution is too large to compute (" +
                       std::to_string(scores.size()) + " differences); use --method asymptotic");
  std::vector<double> P(width, 0.0);
  P[0] = 1;
  std::size_t top = 0;
  for (std::int64_t v64 : scores) {
    const auto v = static_cast<std::size_t>(v64);
    top += v;
    for (std::size_t s = top + 1; s-- > 0;) P[s] = 0.5 * P[s] + (s >= v ? 0.5 * P[s - v] : 0.0);
  }
  return {0, std::move(P)};
}

}  // namespace percept::analysis::exact
