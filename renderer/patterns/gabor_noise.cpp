#include "percept/render/patterns/gabor_noise.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "percept/render/patterns/random.hpp"

namespace percept::render::patterns {
namespace {

constexpr double pi = std::numbers::pi;

long long wrap(long long i, long long n) {
  const long long m = i % n;
  return m < 0 ? m + n : m;
}

}  // namespace

GaborNoise2D::GaborNoise2D(const GaborParams& params, std::uint64_t seed, double period)
    : params_(params), seed_(seed), period_(period > 0.0 ? period : 0.0) {
  if (!(params.bandwidth > 0.0) || !(params.frequency >= 0.0) ||
      !(params.impulses_per_kernel > 0.0) || !(params.truncation > 0.0 && params.truncation < 1.0))
    throw std::invalid_argument(
        "Gabor noise needs a > 0, F0 >= 0, impulses_per_kernel > 0 and 0 < truncation < 1");
  radius_ = std::sqrt(-std::log(params.truncation) / pi) / params.bandwidth;
  density_ = params.impulses_per_kernel / (pi * radius_ * radius_);
  if (period_ > 0.0) {
    cells_ = static_cast<long long>(std::floor(period_ / radius_));
    if (cells_ < 1) cells_ = 1;
    cell_size_ = period_ / static_cast<double>(cells_);
  } else {
    cells_ = 0;
    cell_size_ = radius_;
  }
  reach_ = static_cast<int>(std::ceil(radius_ / cell_size_));
}

std::vector<GaborImpulse> GaborNoise2D::cell_impulses(long long cx, long long cy) const {
  const long long wx = cells_ > 0 ? wrap(cx, cells_) : cx;
  const long long wy = cells_ > 0 ? wrap(cy, cells_) : cy;
  Rng rng(hash_combine({seed_, static_cast<std::uint64_t>(wx), static_cast<std::uint64_t>(wy)}));
  const int count = rng.poisson(density_ * cell_size_ * cell_size_);
  std::vector<GaborImpulse> impulses;
  impulses.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    GaborImpulse p;
    p.x = (static_cast<double>(wx) + rng.uniform()) * cell_size_;
    p.y = (static_cast<double>(wy) + rng.uniform()) * cell_size_;
    p.weight = rng.uniform(-1.0, 1.0);
    const double omega = params_.orientation + params_.orientation_spread * rng.uniform(-1.0, 1.0);
    p.cos_omega = std::cos(omega);
    p.sin_omega = std::sin(omega);
    impulses.push_back(p);
  }
  return impulses;
}

double GaborNoise2D::kernel(const GaborImpulse& p, double dx, double dy) const {
  const double r2 = dx * dx + dy * dy;
  if (r2 >= radius_ * radius_) return 0.0;
  const double a = params_.bandwidth;
  return params_.magnitude * std::exp(-pi * a * a * r2) *
         std::cos(2.0 * pi * params_.frequency * (dx * p.cos_omega + dy * p.sin_omega) +
                  params_.phase);
}

double GaborNoise2D::operator()(double x, double y) const {
  const auto cx = static_cast<long long>(std::floor(x / cell_size_));
  const auto cy = static_cast<long long>(std::floor(y / cell_size_));
  double sum = 0.0;
  for (long long j = cy - reach_; j <= cy + reach_; ++j) {
    for (long long i = cx - reach_; i <= cx + reach_; ++i) {
      // The impulses of a wrapped cell, moved to the copy of the tile that holds cell (i, j).
      double shift_x = 0.0, shift_y = 0.0;
      if (cells_ > 0) {
        shift_x = static_cast<double>(i - wrap(i, cells_)) * cell_size_;
        shift_y = static_cast<double>(j - wrap(j, cells_)) * cell_size_;
      }
      for (const GaborImpulse& p : cell_impulses(i, j))
        sum += p.weight * kernel(p, x - (p.x + shift_x), y - (p.y + shift_y));
    }
  }
  return sum;
}

std::vector<double> GaborNoise2D::render_tile(int size) const {
  if (cells_ == 0) throw std::logic_error("GaborNoise2D::render_tile needs a periodic noise");
  if (size < 1) throw std::invalid_argument("GaborNoise2D::render_tile needs size >= 1");
  std::vector<double> out(static_cast<std::size_t>(size) * size, 0.0);
  const double pixel = period_ / size;
  const int span = static_cast<int>(std::ceil(radius_ / pixel)) + 1;
  const int n = 2 * span + 1;
  const double a2pi = pi * params_.bandwidth * params_.bandwidth;
  const double w0 = 2.0 * pi * params_.frequency;
  std::vector<double> ex(n), cxv(n), sxv(n), ey(n), cyv(n), syv(n), dxv(n), dyv(n);
  const double r2max = radius_ * radius_;
  for (long long j = 0; j < cells_; ++j) {
    for (long long i = 0; i < cells_; ++i) {
      for (const GaborImpulse& p : cell_impulses(i, j)) {
        // Separable factors: exp(-πa²(dx²+dy²)) = e(dx) e(dy) and
        // cos(u dx + φ + v dy) = cos(u dx + φ) cos(v dy) − sin(u dx + φ) sin(v dy).
        const int px0 = static_cast<int>(std::floor(p.x / pixel)) - span;
        const int py0 = static_cast<int>(std::floor(p.y / pixel)) - span;
        const double u = w0 * p.cos_omega, v = w0 * p.sin_omega;
        for (int k = 0; k < n; ++k) {
          const double dx = (px0 + k + 0.5) * pixel - p.x;
          const double dy = (py0 + k + 0.5) * pixel - p.y;
          dxv[k] = dx;
          dyv[k] = dy;
          ex[k] = std::exp(-a2pi * dx * dx);
          ey[k] = std::exp(-a2pi * dy * dy);
          cxv[k] = std::cos(u * dx + params_.phase);
          sxv[k] = std::sin(u * dx + params_.phase);
          cyv[k] = std::cos(v * dy);
          syv[k] = std::sin(v * dy);
        }
        const double wk = p.weight * params_.magnitude;
        for (int kj = 0; kj < n; ++kj) {
          const double dy2 = dyv[kj] * dyv[kj];
          if (dy2 >= r2max) continue;
          int row = (py0 + kj) % size;
          if (row < 0) row += size;
          double* out_row = out.data() + static_cast<std::size_t>(row) * size;
          const double wy = wk * ey[kj];
          for (int ki = 0; ki < n; ++ki) {
            if (dxv[ki] * dxv[ki] + dy2 >= r2max) continue;
            int col = (px0 + ki) % size;
            if (col < 0) col += size;
            out_row[col] += wy * ex[ki] * (cxv[ki] * cyv[kj] - sxv[ki] * syv[kj]);
          }
        }
      }
    }
  }
  return out;
}

double GaborNoise2D::variance() const {
  const double a = params_.bandwidth, f = params_.frequency, k = params_.magnitude;
  return density_ * (1.0 / 3.0) * k * k *
         (1.0 + std::cos(2.0 * params_.phase) * std::exp(-2.0 * pi * f * f / (a * a))) /
         (4.0 * a * a);
}

}  // namespace percept::render::patterns
