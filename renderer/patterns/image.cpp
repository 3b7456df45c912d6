#include "percept/render/patterns/image.hpp"

#include <cmath>

namespace percept::render::patterns {

Moments moments(const Image& image) {
  Moments m;
  if (image.pixels.empty()) return m;
  double sum = 0.0;
  for (float v : image.pixels) sum += v;
  const double n = static_cast<double>(image.pixels.size());
  m.mean = sum / n;
  double sq = 0.0;  // two-pass: no cancellation
  for (float v : image.pixels) sq += (v - m.mean) * (v - m.mean);
  m.stddev = std::sqrt(sq / n);
  return m;
}

std::size_t clamp_unit(Image& image) {
  std::size_t outside = 0;
  for (float& v : image.pixels) {
    if (v < 0.0f) {
      v = 0.0f;
      ++outside;
    } else if (v > 1.0f) {
      v = 1.0f;
      ++outside;
    } else if (std::isnan(v)) {
      v = 0.0f;
      ++outside;
    }
  }
  return outside;
}

}  // namespace percept::render::patterns
