#pragma once
// Helpers shared by the medium generators: everything here keeps a texture periodic on its
// tile (wrap-around splatting, lattices taken modulo the tile).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "percept/render/patterns/gabor_noise.hpp"
#include "percept/render/patterns/gallery.hpp"
#include "percept/render/patterns/image.hpp"
#include "percept/render/patterns/random.hpp"

namespace percept::render::patterns::media {

constexpr double pi = std::numbers::pi;

inline double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
inline double mix(double a, double b, double t) { return a + (b - a) * t; }
inline int wrap_index(long long i, int n) {
  const long long m = i % n;
  return static_cast<int>(m < 0 ? m + n : m);
}

// Visits every pixel whose centre lies in [x0, x1) × [y0, y1) (unwrapped pixel coordinates,
// may exceed the tile) with f(pixel, cx, cy): `pixel` is the wrapped pixel, (cx, cy) the
// unwrapped centre, so shapes near an edge continue on the opposite side.
template <class F>
void for_box(Image& image, double x0, double y0, double x1, double y1, F&& f) {
  const int ix0 = static_cast<int>(std::floor(x0 - 0.5)), ix1 = static_cast<int>(std::ceil(x1));
  const int iy0 = static_cast<int>(std::floor(y0 - 0.5)), iy1 = static_cast<int>(std::ceil(y1));
  for (int y = iy0; y <= iy1; ++y) {
    const double cy = y + 0.5;
    if (cy < y0 || cy >= y1) continue;
    const int wy = wrap_index(y, image.height);
    for (int x = ix0; x <= ix1; ++x) {
      const double cx = x + 0.5;
      if (cx < x0 || cx >= x1) continue;
      f(image.at(wrap_index(x, image.width), wy), cx, cy);
    }
  }
}

// Periodic Gabor noise on a size×size tile, divided by its analytic standard deviation.
// cycles: F0 in cycles per tile; relative_bandwidth: a / F0.
std::vector<double> gabor_tile(int size, double cycles, double relative_bandwidth,
                               double orientation, double spread, std::uint64_t seed,
                               double impulses_per_kernel = 40, double phase = 0.0);

// Periodic Worley (cellular) distances on the unit tile: one jittered feature point per cell
// of an n×n lattice (modulo n). f1, f2: distances (tile units) to the nearest two, id of the
// nearest cell.
struct WorleySample {
  double f1, f2;
  std::uint64_t id;
};
class PeriodicWorley {
 public:
  PeriodicWorley(int cells, std::uint64_t seed, double jitter = 1.0);
  WorleySample operator()(double u, double v) const;

 private:
  int cells_;
  std::vector<double> px_, py_;  // feature point of each cell, in cell units within the cell
};

// A random walk fibre / stroke centre line: points every `step` pixels, unwrapped.
std::vector<std::array<double, 2>> random_curve(Rng& rng, double x, double y, double angle,
                                                double length, double step, double curl);

// One generator per class (media/<class>.cpp).
Image make_pigments(int size, int variant, std::uint64_t seed);
Image make_paint(int size, int variant, std::uint64_t seed);
Image make_paper(int size, int variant, std::uint64_t seed);
Image make_hatching(int size, int variant, std::uint64_t seed);
Image make_cross_hatching(int size, int variant, std::uint64_t seed);
Image make_dots(int size, int variant, std::uint64_t seed);
Image make_near_regular(int size, int variant, std::uint64_t seed);
Image make_irregular(int size, int variant, std::uint64_t seed);
Image make_noise(int size, int variant, std::uint64_t seed);
Image make_grid(int size, int variant, std::uint64_t seed);

}  // namespace percept::render::patterns::media
