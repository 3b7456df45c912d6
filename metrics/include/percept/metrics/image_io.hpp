#pragma once
// Decoding image files into luma: PNG (libpng), EXR (OpenEXR), any other format through
// OpenImageIO, loaded only for such a file (docs/metrics.md, "Input images").
// Colour becomes Y = 0.299 R + 0.587 G + 0.114 B, computed as (299 R + 587 G + 114 B) / 1000
// so that a gray RGB image gives exactly its gray values. Alpha is ignored (read unassociated).
#include <filesystem>
#include <vector>

#include "percept/metrics/luma_image.hpp"

namespace percept::metrics {

// A decoded file before luma: its channels interleaved, rows top first, integer formats as their
// integer values (bits 8 or 16), float formats as their values (bits 0). Palettes are expanded
// to RGB(A), gray below 8 bits to 8 bits, tRNS to an alpha channel.
struct RawImage {
  int width = 0, height = 0, channels = 0;
  int bits = 0;
  std::vector<double> values;
};

// Throws RuntimeError with one sentence naming the file when it cannot be read or is not an
// image.
RawImage read_image(const std::filesystem::path& file);

// Throws RuntimeError with one sentence naming the file when it cannot be read, is not an
// image, or holds NaN/Inf values.
LumaImage read_luma(const std::filesystem::path& file);

}  // namespace percept::metrics
