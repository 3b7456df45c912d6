#include "media/media_common.hpp"

#include <limits>

namespace percept::render::patterns::media {

std::vector<double> gabor_tile(int size, double cycles, double relative_bandwidth,
                               double orientation, double spread, std::uint64_t seed,
                               double impulses_per_kernel, double phase) {
  GaborParams params;
  params.frequency = cycles / size;
  params.bandwidth = relative_bandwidth * params.frequency;
  params.orientation = orientation;
  params.orientation_spread = spread;
  params.impulses_per_kernel = impulses_per_kernel;
  params.phase = phase;
  const GaborNoise2D noise(params, seed, size);
  std::vector<double> values = noise.render_tile(size);
  const double inv_sigma = 1.0 / std::sqrt(noise.variance());
  for (double& v : values) v *= inv_sigma;
  return values;
}

PeriodicWorley::PeriodicWorley(int cells, std::uint64_t seed, double jitter)
    : cells_(cells < 1 ? 1 : cells) {
  px_.resize(static_cast<std::size_t>(cells_) * cells_);
  py_.resize(px_.size());
  Rng rng(seed);
  for (std::size_t i = 0; i < px_.size(); ++i) {
    px_[i] = 0.5 + jitter * (rng.uniform() - 0.5);
    py_[i] = 0.5 + jitter * (rng.uniform() - 0.5);
  }
}

WorleySample PeriodicWorley::operator()(double u, double v) const {
  const double x = u * cells_, y = v * cells_;
  const auto cx = static_cast<long long>(std::floor(x)), cy = static_cast<long long>(std::floor(y));
  WorleySample s{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), 0};
  for (long long j = cy - 2; j <= cy + 2; ++j) {
    for (long long i = cx - 2; i <= cx + 2; ++i) {
      const int wi = wrap_index(i, cells_), wj = wrap_index(j, cells_);
      const std::size_t k = static_cast<std::size_t>(wj) * cells_ + wi;
      const double dx = static_cast<double>(i) + px_[k] - x;
      const double dy = static_cast<double>(j) + py_[k] - y;
      const double d = dx * dx + dy * dy;  // squared, in cell units
      if (d < s.f1) {
        s.f2 = s.f1;
        s.f1 = d;
        s.id = k;
      } else if (d < s.f2) {
        s.f2 = d;
      }
    }
  }
  s.f1 = std::sqrt(s.f1) / cells_;
  s.f2 = std::sqrt(s.f2) / cells_;
  return s;
}

std::vector<std::array<double, 2>> random_curve(Rng& rng, double x, double y, double angle,
                                                double length, double step, double curl) {
  std::vector<std::array<double, 2>> points;
  const int count = std::max(2, static_cast<int>(length / step));
  double turn = 0.0;
  for (int i = 0; i < count; ++i) {
    points.push_back({x, y});
    turn = 0.9 * turn + curl * (rng.uniform() - 0.5);
    angle += turn;
    x += step * std::cos(angle);
    y += step * std::sin(angle);
  }
  return points;
}

}  // namespace percept::render::patterns::media
