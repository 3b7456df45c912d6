#pragma once
// A small 8-bit gray PNG with a deterministic ramp, for the tests and benchmarks that start
// `percept metric` on images (startup_libraries_test, bench/startup). Needs libpng (PNG::PNG).
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace percept::test {

// Pixel (x, y) is (7x + 13y + seed) mod 256. Throws std::runtime_error when `file` cannot be
// written.
inline void write_gray_png(const std::filesystem::path& file, int w, int h, int seed) {
  std::FILE* fp = std::fopen(file.c_str(), "wb");
  if (!fp) throw std::runtime_error("cannot write " + file.string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, fp);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<png_byte> row(static_cast<std::size_t>(w));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) row[x] = static_cast<png_byte>((x * 7 + y * 13 + seed) % 256);
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(fp);
}

}  // namespace percept::test
