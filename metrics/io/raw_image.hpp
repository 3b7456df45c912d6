#pragma once
// The decoders of read_image (read_luma.cpp), each filling a RawImage (image_io.hpp) as
// OpenImageIO gave it before them (docs/metrics.md, "Input images"): PNG through libpng, EXR
// through OpenEXR, any other format through OpenImageIO in a dlopen'ed module.
#include <string>

#include "percept/metrics/image_io.hpp"

namespace percept::metrics::io {

using metrics::RawImage;

// Each returns false with the reason (one clause, no file name) in `error`; read_exr returns
// false with an empty error for an EXR it leaves to OpenImageIO (uint or unusual channels).
bool read_png(const std::string& file, RawImage& out, std::string& error);
bool read_exr(const std::string& file, RawImage& out, std::string& error);

}  // namespace percept::metrics::io

// The module's entry point (percept-metrics-oiio.so, oiio_module.cpp).
extern "C" bool percept_read_image_oiio(const char* file, percept::metrics::io::RawImage* out,
                                        std::string* error);
