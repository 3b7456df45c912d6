#include "percept/metrics/luma_image.hpp"

#include <cmath>
#include <string>

#include "percept/core/errors.hpp"

namespace percept::metrics {

double LumaImage::range() const { return bits == 0 ? 1.0 : std::ldexp(1.0, bits); }
double LumaImage::peak() const { return bits == 0 ? 1.0 : std::ldexp(1.0, bits) - 1.0; }

LumaImage make_luma(int width, int height, std::vector<double> pixels, int bits) {
  if (width <= 0 || height <= 0)
    throw UsageError("an image must have a positive size, got " + std::to_string(width) + "×" +
                     std::to_string(height));
  if (pixels.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw UsageError("an image of " + std::to_string(width) + "×" + std::to_string(height) +
                     " needs " + std::to_string(static_cast<long long>(width) * height) +
                     " pixels, got " + std::to_string(pixels.size()));
  if (bits != 0 && bits != 8 && bits != 16)
    throw UsageError("image bit depth must be 8, 16 or 0 (float), got " + std::to_string(bits));
  std::size_t bad = 0;
  for (double v : pixels) bad += !std::isfinite(v);
  if (bad)
    throw UsageError("the image holds " + std::to_string(bad) +
                     " non-finite pixel values (NaN or Inf); metrics need finite values");
  LumaImage image;
  image.width = width;
  image.height = height;
  image.pixels = std::move(pixels);
  image.bits = bits;
  return image;
}

}  // namespace percept::metrics
