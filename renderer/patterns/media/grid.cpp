// Grid: ruled lines on paper. S1 a square grid of even lines; S2 graph paper (faint minor
// lines, dark major lines every four). Line counts are integers, so the tile wraps exactly.
#include "media/media_common.hpp"
#include "percept/render/patterns/tileable_noise.hpp"

namespace percept::render::patterns::media {
namespace {

// Fraction of a pixel centred at c covered by lines of width w every `spacing` pixels.
double line_coverage(double c, double spacing, double width) {
  const double t = c / spacing;
  const double d = std::abs(t - std::round(t)) * spacing;  // to the nearest line centre
  return std::clamp(width / 2 + 0.5 - d, 0.0, 1.0) * std::min(1.0, width);
}

}  // namespace

Image make_grid(int size, int variant, std::uint64_t seed) {
  const double s = size / 512.0;
  const PeriodicFbm paper(8, 4, 0.5, seed);
  const PeriodicFbm wobble(4, 2, 0.5, hash_combine({seed, 1}));
  Image image(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;
      // Printing irregularity: ink density varies slowly over the sheet.
      const double density = 0.9 + 0.1 * wobble(u, v);
      double ink;
      if (variant == 1) {
        const double spacing = size / 16.0, width = 2.2 * s;
        ink = std::max(line_coverage(x + 0.5, spacing, width),
                       line_coverage(y + 0.5, spacing, width));
        ink *= 0.85;
      } else {
        const double minor = size / 32.0, major = size / 8.0;
        const double thin = 0.45 * std::max(line_coverage(x + 0.5, minor, 1.0 * s),
                                            line_coverage(y + 0.5, minor, 1.0 * s));
        const double thick = 0.9 * std::max(line_coverage(x + 0.5, major, 3.0 * s),
                                            line_coverage(y + 0.5, major, 3.0 * s));
        ink = std::max(thin, thick);
      }
      image.at(x, y) = static_cast<float>((0.95 + 0.02 * paper(u, v)) * (1.0 - density * ink));
    }
  }
  return image;
}

}  // namespace percept::render::patterns::media
