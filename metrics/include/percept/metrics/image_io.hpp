#pragma once
// Decoding image files into luma: PNG (libpng), EXR (OpenEXR), any other format through
// OpenImageIO, loaded only for such a file (docs/metrics.md, "Input images").
// Colour becomes Y = 0.299 R + 0.587 G + 0.114 B, computed as (299 R + 587 G + 114 B) / 1000
// so that a gray RGB image gives exactly its gray values. Alpha is ignored (read unassociated).
#include <filesystem>

#include "percept/metrics/luma_image.hpp"

namespace percept::metrics {

// Throws RuntimeError with one sentence naming the file when it cannot be read, is not an
// image, or holds NaN/Inf values.
LumaImage read_luma(const std::filesystem::path& file);

}  // namespace percept::metrics
