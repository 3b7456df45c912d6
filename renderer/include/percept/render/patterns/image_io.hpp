#pragma once
// PNG in and out through OpenImageIO. Reading accepts 8- or 16-bit gray or colour (colour
// becomes luma Y = 0.299 R + 0.587 G + 0.114 B, alpha is ignored), like `percept metric`.
#include <filesystem>

#include "percept/render/patterns/image.hpp"

namespace percept::render::patterns {

// Throws percept::RuntimeError naming the file when it cannot be read.
Image read_gray(const std::filesystem::path& file);

// Writes a one-channel PNG, 8 or 16 bits, values clamped to [0, 1] and rounded.
void write_gray_png(const std::filesystem::path& file, const Image& image, int bits = 8);

// The image as it reads back after write_gray_png (quantised), without the file.
Image quantized(const Image& image, int bits = 8);

}  // namespace percept::render::patterns
