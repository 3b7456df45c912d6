#pragma once
// Poisson-disk (blue-noise) points on a square torus: Bridson's dart throwing (SIGGRAPH 2007
// sketch) with every distance measured with wrap-around, so that the point set tiles seamlessly.
#include <cstdint>
#include <vector>

namespace percept::render::patterns {

struct Point2 {
  double x, y;
};

// Points in [0, period)² with every pair (across the wrap too) at least `min_distance` apart;
// `attempts` candidates around each active point (Bridson's k, 30 is usual).
std::vector<Point2> periodic_poisson_disk(double period, double min_distance, std::uint64_t seed,
                                          int attempts = 30);

// Shortest difference b − a on a circle of circumference `period`.
double wrapped_delta(double a, double b, double period);

}  // namespace percept::render::patterns
