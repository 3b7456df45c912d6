#pragma once
// Periodic gradient (Perlin) noise and its fractal sum: tileable by construction, because the
// lattice gradients are looked up with indices taken modulo the period.
#include <cstdint>
#include <vector>

namespace percept::render::patterns {

class PeriodicPerlin {
 public:
  // `period`: lattice cells per tile (>= 1); the noise repeats every `period` units (x and y
  // may have different periods, for stretched noise).
  PeriodicPerlin(int period, std::uint64_t seed) : PeriodicPerlin(period, period, seed) {}
  PeriodicPerlin(int period_x, int period_y, std::uint64_t seed);
  // Gradient noise at (x, y) in lattice units, about in [-1, 1], 0 at lattice points.
  double operator()(double x, double y) const;

 private:
  int period_x_;
  int period_y_;
  std::vector<float> gradient_x_, gradient_y_;  // one unit gradient per lattice point
};

// Fractal sum of `octaves` periodic Perlin noises on the unit tile: octave k has 2^k * base_cells
// lattice cells per tile and amplitude gain^k. Evaluated at (u, v) in tile units ([0,1) is one
// tile); result normalised by the sum of amplitudes, so about in [-1, 1].
class PeriodicFbm {
 public:
  PeriodicFbm(int base_cells, int octaves, double gain, std::uint64_t seed);
  double operator()(double u, double v) const;

 private:
  std::vector<PeriodicPerlin> octaves_;
  std::vector<double> amplitudes_;  // normalised to sum 1
  std::vector<int> cells_;
};

}  // namespace percept::render::patterns
