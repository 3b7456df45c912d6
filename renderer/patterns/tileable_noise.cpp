#include "percept/render/patterns/tileable_noise.hpp"

#include <cmath>
#include <numbers>

#include "percept/render/patterns/random.hpp"

namespace percept::render::patterns {
namespace {

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

int wrap(long long i, int n) {
  const long long m = i % n;
  return static_cast<int>(m < 0 ? m + n : m);
}

}  // namespace

PeriodicPerlin::PeriodicPerlin(int period_x, int period_y, std::uint64_t seed)
    : period_x_(period_x < 1 ? 1 : period_x), period_y_(period_y < 1 ? 1 : period_y) {
  gradient_x_.resize(static_cast<std::size_t>(period_x_) * period_y_);
  gradient_y_.resize(gradient_x_.size());
  for (int j = 0; j < period_y_; ++j) {
    for (int i = 0; i < period_x_; ++i) {
      const std::uint64_t h =
          hash_combine({seed, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j)});
      // A unit gradient with a uniformly random angle (24 bits of it).
      const double angle = static_cast<double>(h >> 40) * (2.0 * std::numbers::pi / 16777216.0);
      const std::size_t k = static_cast<std::size_t>(j) * period_x_ + i;
      gradient_x_[k] = static_cast<float>(std::cos(angle));
      gradient_y_[k] = static_cast<float>(std::sin(angle));
    }
  }
}

double PeriodicPerlin::operator()(double x, double y) const {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<long long>(fx), iy = static_cast<long long>(fy);
  const double tx = x - fx, ty = y - fy;
  const int x0 = wrap(ix, period_x_), y0 = wrap(iy, period_y_);
  const int x1 = x0 + 1 == period_x_ ? 0 : x0 + 1, y1 = y0 + 1 == period_y_ ? 0 : y0 + 1;
  auto corner = [&](int gi, int gj, double dx, double dy) {
    const std::size_t k = static_cast<std::size_t>(gj) * period_x_ + gi;
    return gradient_x_[k] * (tx - dx) + gradient_y_[k] * (ty - dy);
  };
  const double c00 = corner(x0, y0, 0, 0), c10 = corner(x1, y0, 1, 0);
  const double c01 = corner(x0, y1, 0, 1), c11 = corner(x1, y1, 1, 1);
  const double u = fade(tx), v = fade(ty);
  const double a = c00 + u * (c10 - c00);
  const double b = c01 + u * (c11 - c01);
  // sqrt(2) scales the extreme value of 2D gradient noise (sqrt(1/2)) to about 1.
  return std::numbers::sqrt2 * (a + v * (b - a));
}

PeriodicFbm::PeriodicFbm(int base_cells, int octaves, double gain, std::uint64_t seed) {
  int cells = base_cells < 1 ? 1 : base_cells;
  double amplitude = 1.0, norm = 0.0;
  for (int k = 0; k < (octaves < 1 ? 1 : octaves); ++k) {
    octaves_.emplace_back(cells, hash_combine({seed, static_cast<std::uint64_t>(k)}));
    cells_.push_back(cells);
    amplitudes_.push_back(amplitude);
    norm += amplitude;
    amplitude *= gain;
    cells *= 2;
  }
  for (double& a : amplitudes_) a /= norm;
}

double PeriodicFbm::operator()(double u, double v) const {
  double sum = 0.0;
  for (std::size_t k = 0; k < octaves_.size(); ++k)
    sum += amplitudes_[k] * octaves_[k](u * cells_[k], v * cells_[k]);
  return sum;
}

}  // namespace percept::render::patterns
