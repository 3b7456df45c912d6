#include "percept/render/patterns/poisson_disk.hpp"

#include <cmath>
#include <numbers>

#include "percept/render/patterns/random.hpp"

namespace percept::render::patterns {

double wrapped_delta(double a, double b, double period) {
  double d = std::fmod(b - a, period);
  if (d > period / 2) d -= period;
  if (d < -period / 2) d += period;
  return d;
}

std::vector<Point2> periodic_poisson_disk(double period, double min_distance, std::uint64_t seed,
                                          int attempts) {
  std::vector<Point2> points;
  if (!(period > 0.0) || !(min_distance > 0.0) || min_distance > period / 2) return points;
  // Cells of side <= r/sqrt(2) hold at most one point.
  const int n = static_cast<int>(std::ceil(period * std::numbers::sqrt2 / min_distance));
  const double cell = period / n;
  const int reach = static_cast<int>(std::ceil(min_distance / cell));
  std::vector<int> grid(static_cast<std::size_t>(n) * n, -1);
  auto cell_of = [&](double v) {
    int c = static_cast<int>(v / cell);
    return c >= n ? n - 1 : c;
  };
  auto fits = [&](const Point2& p) {
    const int cx = cell_of(p.x), cy = cell_of(p.y);
    for (int j = -reach; j <= reach; ++j) {
      for (int i = -reach; i <= reach; ++i) {
        const int gx = ((cx + i) % n + n) % n, gy = ((cy + j) % n + n) % n;
        const int k = grid[static_cast<std::size_t>(gy) * n + gx];
        if (k < 0) continue;
        const double dx = wrapped_delta(p.x, points[k].x, period);
        const double dy = wrapped_delta(p.y, points[k].y, period);
        if (dx * dx + dy * dy < min_distance * min_distance) return false;
      }
    }
    return true;
  };
  auto add = [&](const Point2& p) {
    grid[static_cast<std::size_t>(cell_of(p.y)) * n + cell_of(p.x)] =
        static_cast<int>(points.size());
    points.push_back(p);
  };
  Rng rng(seed);
  add({rng.uniform() * period, rng.uniform() * period});
  std::vector<int> active{0};
  while (!active.empty()) {
    const int slot = rng.below(static_cast<int>(active.size()));
    const Point2 base = points[active[slot]];
    bool placed = false;
    for (int t = 0; t < attempts && !placed; ++t) {
      // Uniform in the annulus [r, 2r].
      const double radius = min_distance * std::sqrt(1.0 + 3.0 * rng.uniform());
      const double angle = 2.0 * std::numbers::pi * rng.uniform();
      Point2 p{std::fmod(base.x + radius * std::cos(angle) + period, period),
               std::fmod(base.y + radius * std::sin(angle) + period, period)};
      if (p.x >= period) p.x -= period;
      if (p.y >= period) p.y -= period;
      if (fits(p)) {
        active.push_back(static_cast<int>(points.size()));
        add(p);
        placed = true;
      }
    }
    if (!placed) {
      active[slot] = active.back();
      active.pop_back();
    }
  }
  return points;
}

}  // namespace percept::render::patterns
