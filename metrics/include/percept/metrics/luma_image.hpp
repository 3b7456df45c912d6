#pragma once
// The one image type of the metric maths: a plain luma raster of doubles, decoded elsewhere
// (image_io.hpp), so the renderer and analysis tests can build one directly.
#include <cstddef>
#include <vector>

namespace percept::metrics {

struct LumaImage {
  int width = 0;
  int height = 0;
  std::vector<double> pixels;  // row-major: pixels[y * width + x], x = column, y = row (down)
  // Integer images: bits = 8 or 16, values 0 .. 2^bits - 1. Float images (EXR): bits = 0,
  // values nominally in [0, 1].
  int bits = 8;

  double at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  std::size_t size() const { return pixels.size(); }
  // GLCM quantisation divisor: q = floor(v * G / range()), range = 2^bits (1 for float).
  double range() const;
  // Peak value L of PSNR and SSIM: 2^bits - 1 (1 for float).
  double peak() const;
};

// Builds an image, checking that pixels.size() == width * height, both > 0, bits in {0, 8, 16},
// and every value finite (a UsageError otherwise).
LumaImage make_luma(int width, int height, std::vector<double> pixels, int bits = 8);

}  // namespace percept::metrics
