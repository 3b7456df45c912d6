// PNG through libpng, as OpenImageIO's reader gave it: palettes expand to RGB(A), gray below
// 8 bits to 8 bits, tRNS to an alpha channel; no gamma or alpha association is applied.
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>

#include "raw_image.hpp"

namespace percept::metrics::io {
namespace {

void on_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

}  // namespace

bool read_png(const std::string& file, RawImage& out, std::string& error) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> fp(std::fopen(file.c_str(), "rb"), std::fclose);
  if (!fp) {
    error = "cannot open the file";
    return false;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    error = "out of memory";
    return false;
  }
  // Rows live outside the setjmp scope so that a longjmp leaks nothing.
  std::vector<png_bytep> rows;
  std::vector<unsigned char> pixels;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    if (error.empty()) error = "not a valid PNG file";
    return false;
  }
  png_init_io(png, fp.get());
  png_read_info(png, info);
  const int colour_type = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour_type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (depth == 16) png_set_swap(png);  // little-endian uint16 in memory
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int w = static_cast<int>(png_get_image_width(png, info));
  const int h = static_cast<int>(png_get_image_height(png, info));
  const int channels = png_get_channels(png, info);
  const int bits = png_get_bit_depth(png, info) == 16 ? 16 : 8;
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  pixels.resize(row_bytes * static_cast<std::size_t>(h));
  rows.resize(static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y) rows[y] = pixels.data() + row_bytes * y;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);

  out.width = w;
  out.height = h;
  out.channels = channels;
  out.bits = bits;
  out.values.resize(static_cast<std::size_t>(w) * h * channels);
  if (bits == 16) {
    for (std::size_t i = 0; i < out.values.size(); ++i)
      out.values[i] = pixels[2 * i] | (pixels[2 * i + 1] << 8);
  } else {
    for (std::size_t i = 0; i < out.values.size(); ++i) out.values[i] = pixels[i];
  }
  return true;
}

}  // namespace percept::metrics::io
