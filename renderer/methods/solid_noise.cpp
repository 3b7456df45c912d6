#include "methods/solid_noise.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "percept/render/patterns/random.hpp"

namespace percept::render {

std::vector<float> solid_noise(const PatternSpec& spec, int size, int layers, bool isotropic,
                               std::uint64_t seed) {
  const auto n = static_cast<std::size_t>(size);
  const std::size_t voxels = n * n * n;
  std::vector<float> rgba(4 * voxels, 0.0f);
  // One tile of the 2D pattern (spec.tile pixels) spans the cube of `size` voxels.
  const double to_voxels = static_cast<double>(spec.tile) / size;
  const double pi = std::numbers::pi;
  std::vector<double> layer(voxels);
  for (int l = 0; l < layers && l < 4; ++l) {
    const auto g = spec.layer(l, isotropic);
    const double f = g.frequency * to_voxels, a = g.bandwidth * to_voxels;
    const double radius = std::sqrt(-std::log(g.truncation) / pi) / a;
    const double volume = 4.0 / 3.0 * pi * radius * radius * radius;
    patterns::Rng rng(
        patterns::hash_combine({seed, 0x736f6c6964ull, static_cast<std::uint64_t>(l)}));
    const int count = rng.poisson(g.impulses_per_kernel * static_cast<double>(voxels) / volume);
    const int reach = static_cast<int>(std::ceil(radius));
    std::fill(layer.begin(), layer.end(), 0.0);
    std::vector<std::complex<double>> fx(2 * reach + 2), fy(fx.size()), fz(fx.size());
    for (int i = 0; i < count; ++i) {
      const double px = rng.uniform() * size, py = rng.uniform() * size, pz = rng.uniform() * size;
      const double w = rng.uniform(-1.0, 1.0);
      double dx, dy, dz;
      if (isotropic) {
        dz = rng.uniform(-1.0, 1.0);
        const double phi = rng.uniform(0.0, 2 * pi), r = std::sqrt(1 - dz * dz);
        dx = r * std::cos(phi);
        dy = r * std::sin(phi);
      } else {
        const double omega = g.orientation + g.orientation_spread * rng.uniform(-1.0, 1.0);
        dx = std::cos(omega);
        dy = std::sin(omega);
        dz = 0;
      }
      const int x0 = static_cast<int>(std::floor(px)) - reach;
      const int y0 = static_cast<int>(std::floor(py)) - reach;
      const int z0 = static_cast<int>(std::floor(pz)) - reach;
      const int span = 2 * reach + 2;
      auto factor = [&](std::vector<std::complex<double>>& out, int start, double p, double d) {
        for (int k = 0; k < span; ++k) {
          const double t = start + k + 0.5 - p;
          out[static_cast<std::size_t>(k)] =
              std::exp(-pi * a * a * t * t) * std::polar(1.0, 2 * pi * f * d * t);
        }
      };
      factor(fx, x0, px, dx);
      factor(fy, y0, py, dy);
      factor(fz, z0, pz, dz);
      const double r2max = (radius + 1) * (radius + 1);
      for (int k = 0; k < span; ++k) {
        const std::size_t z = static_cast<std::size_t>(((z0 + k) % size + size) % size);
        const double tz = z0 + k + 0.5 - pz;
        for (int j = 0; j < span; ++j) {
          const std::size_t y = static_cast<std::size_t>(((y0 + j) % size + size) % size);
          const double ty = y0 + j + 0.5 - py;
          if (tz * tz + ty * ty > r2max) continue;
          const auto yz = w * fy[static_cast<std::size_t>(j)] * fz[static_cast<std::size_t>(k)];
          double* row = &layer[(z * n + y) * n];
          for (int m = 0; m < span; ++m) {
            const std::size_t x = static_cast<std::size_t>(((x0 + m) % size + size) % size);
            row[x] += (fx[static_cast<std::size_t>(m)] * yz).real();
          }
        }
      }
    }
    double mean = 0, squares = 0;
    for (double v : layer) mean += v;
    mean /= static_cast<double>(voxels);
    for (double v : layer) squares += (v - mean) * (v - mean);
    const double sd = std::sqrt(squares / static_cast<double>(voxels));
    for (std::size_t i = 0; i < voxels; ++i)
      rgba[4 * i + static_cast<std::size_t>(l)] =
          static_cast<float>(sd > 0 ? (layer[i] - mean) / sd : 0.0);
  }
  return rgba;
}

}  // namespace percept::render
