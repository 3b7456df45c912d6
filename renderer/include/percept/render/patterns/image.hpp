#pragma once
// A grayscale float image, the one pixel format of the pattern sources: values in [0, 1]
// (0 black ink, 1 white paper), row-major, pixel (x, y) covers [x, x+1) × [y, y+1).
#include <cstddef>
#include <vector>

namespace percept::render::patterns {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;

  Image() = default;
  Image(int w, int h, float fill = 0.0f)
      : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}

  float& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  float at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  // Periodic lookup: the image seen as one tile of an infinite periodic plane.
  float wrapped(int x, int y) const {
    x %= width;
    y %= height;
    return at(x < 0 ? x + width : x, y < 0 ? y + height : y);
  }
  bool empty() const { return pixels.empty(); }
};

// Mean and (population) standard deviation of all pixels, in double precision.
struct Moments {
  double mean = 0.0;
  double stddev = 0.0;
};
Moments moments(const Image& image);

// Clamps every pixel to [0, 1]; returns how many were outside.
std::size_t clamp_unit(Image& image);

}  // namespace percept::render::patterns
