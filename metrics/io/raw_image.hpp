#pragma once
// One decoded image before luma (read_luma.cpp): its channels interleaved, integer formats as
// their integer values (bits 8 or 16), float formats as their values (bits 0). Each decoder
// keeps what OpenImageIO gave before it (docs/metrics.md, "Input images"): PNG through libpng,
// EXR through OpenEXR, any other format through OpenImageIO in a dlopen'ed module.
#include <string>
#include <vector>

namespace percept::metrics::io {

struct RawImage {
  int width = 0, height = 0, channels = 0;
  int bits = 0;  // 8 or 16 for integer images, 0 for float images
  std::vector<double> values;
};

// Each returns false with the reason (one clause, no file name) in `error`; read_exr returns
// false with an empty error for an EXR it leaves to OpenImageIO (uint or unusual channels).
bool read_png(const std::string& file, RawImage& out, std::string& error);
bool read_exr(const std::string& file, RawImage& out, std::string& error);

}  // namespace percept::metrics::io

// The module's entry point (percept-metrics-oiio.so, oiio_module.cpp).
extern "C" bool percept_read_image_oiio(const char* file, percept::metrics::io::RawImage* out,
                                        std::string* error);
