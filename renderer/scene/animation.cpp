#include <algorithm>
#include <cmath>

#include "percept/render/animation.hpp"

namespace percept::render {

Curve::Curve(std::vector<double> times, std::vector<Eigen::VectorXd> values, Interpolation mode,
             bool loop, double period)
    : times_(std::move(times)),
      values_(std::move(values)),
      mode_(mode),
      loop_(loop),
      period_(period) {}

double Curve::time(long i) const {
  const long n = static_cast<long>(times_.size());
  if (!loop_) return times_[static_cast<std::size_t>(std::clamp(i, 0L, n - 1))];
  // Keys 0 and n−1 are the same instant of consecutive cycles: the cycle has n−1 keys.
  const long m = n - 1;
  const long cycle = (i >= 0 ? i / m : -((-i + m - 1) / m));
  return times_[static_cast<std::size_t>(i - cycle * m)] + static_cast<double>(cycle) * period_;
}

Eigen::VectorXd Curve::key(long i) const {
  const long n = static_cast<long>(values_.size());
  if (!loop_) return values_[static_cast<std::size_t>(std::clamp(i, 0L, n - 1))];
  const long m = n - 1;
  const long cycle = (i >= 0 ? i / m : -((-i + m - 1) / m));
  const Eigen::VectorXd drift = values_.back() - values_.front();
  return values_[static_cast<std::size_t>(i - cycle * m)] + static_cast<double>(cycle) * drift;
}

Eigen::VectorXd Curve::at(double t) const {
  const long n = static_cast<long>(values_.size());
  if (n == 1) return values_[0];
  long i = 0;  // segment [i, i+1] holding t
  if (loop_) {
    const double cycles = std::floor(t / period_);
    const double local = t - cycles * period_;
    const auto upper = std::upper_bound(times_.begin(), times_.end(), local);
    i = std::clamp(static_cast<long>(upper - times_.begin()) - 1, 0L, n - 2) +
        static_cast<long>(cycles) * (n - 1);
  } else {
    if (t <= times_.front()) return values_.front();
    if (t >= times_.back()) return values_.back();
    const auto upper = std::upper_bound(times_.begin(), times_.end(), t);
    i = std::clamp(static_cast<long>(upper - times_.begin()) - 1, 0L, n - 2);
  }
  const double t0 = time(i), t1 = time(i + 1);
  const double h = t1 - t0;
  const double s = (t - t0) / h;
  const Eigen::VectorXd p0 = key(i), p1 = key(i + 1);
  if (mode_ == Interpolation::linear) return p0 + s * (p1 - p0);
  // Tangents (per unit time) by finite differences over the neighbouring keys; at the clamped
  // ends of a non-looping curve the one-sided difference.
  auto tangent = [&](long k) -> Eigen::VectorXd {
    const bool first = !loop_ && k == 0, last = !loop_ && k == n - 1;
    const long a = first ? k : k - 1, b = last ? k : k + 1;
    return (key(b) - key(a)) / (time(b) - time(a));
  };
  const Eigen::VectorXd m0 = tangent(i) * h, m1 = tangent(i + 1) * h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 +
         (s3 - s2) * m1;
}

}  // namespace percept::render
