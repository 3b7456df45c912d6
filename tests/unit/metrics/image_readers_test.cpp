// read_luma reads PNG with libpng and EXR with OpenEXR (docs/metrics.md, "Input images"): for
// every PNG colour type and depth, palettes, tRNS and interlacing, and the EXR layouts it reads
// itself, it must give exactly the luma and bit depth of the OpenImageIO reader it replaced
// (copied below as the reference), and the rarer formats must still read through OpenImageIO.
#include <OpenImageIO/imageio.h>
#include <png.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "percept/metrics/image_io.hpp"

namespace fs = std::filesystem;
using percept::metrics::LumaImage;
using percept::metrics::read_luma;

namespace {

fs::path temp_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("percept-readers-" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The OpenImageIO reading read_luma did before it read PNG and EXR itself.
LumaImage oiio_luma(const fs::path& file) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(file.string(), &config);
  EXPECT_TRUE(input) << OIIO::geterror();
  if (!input) return {};
  const OIIO::ImageSpec& spec = input->spec();
  const int w = spec.width, h = spec.height, channels = spec.nchannels;
  const int bits = spec.format == OIIO::TypeDesc::UINT8    ? 8
                   : spec.format == OIIO::TypeDesc::UINT16 ? 16
                                                           : 0;
  std::vector<double> raw(static_cast<std::size_t>(w) * h * channels);
  EXPECT_TRUE(input->read_image(0, 0, 0, channels, OIIO::TypeDesc::DOUBLE, raw.data()));
  const double scale = bits == 0 ? 1.0 : std::ldexp(1.0, bits) - 1.0;
  LumaImage out;
  out.width = w;
  out.height = h;
  out.bits = bits;
  for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i) {
    const double* p = raw.data() + i * channels;
    double v;
    if (bits != 0) {
      const double r = std::round(p[0] * scale);
      v = channels >= 3
              ? (299 * r + 587 * std::round(p[1] * scale) + 114 * std::round(p[2] * scale)) / 1000
              : r;
    } else {
      v = channels >= 3 ? (299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000 : p[0];
    }
    out.pixels.push_back(v);
  }
  return out;
}

void expect_same(const fs::path& file) {
  const LumaImage ours = read_luma(file), reference = oiio_luma(file);
  EXPECT_EQ(ours.width, reference.width) << file;
  EXPECT_EQ(ours.height, reference.height) << file;
  EXPECT_EQ(ours.bits, reference.bits) << file;
  ASSERT_EQ(ours.pixels.size(), reference.pixels.size()) << file;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < ours.pixels.size(); ++i)
    differ += ours.pixels[i] != reference.pixels[i];
  EXPECT_EQ(differ, 0u) << file << ": pixels differ from OpenImageIO's";
}

// A PNG of every sample 0 .. 2^depth − 1 in a pattern, written with libpng.
fs::path write_png(const std::string& name, int colour_type, int depth, bool interlace = false,
                   bool trns = false) {
  const fs::path file = temp_dir() / name;
  std::FILE* fp = std::fopen(file.c_str(), "wb");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, fp);
  const int w = 23, h = 17;
  png_set_IHDR(png, info, w, h, depth, colour_type,
               interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) {
    std::vector<png_color> palette(1u << depth);
    for (std::size_t i = 0; i < palette.size(); ++i)
      palette[i] = {static_cast<png_byte>(i * 37), static_cast<png_byte>(255 - i * 11),
                    static_cast<png_byte>(i * 101)};
    png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
    if (trns) {
      png_byte alpha[3] = {0, 128, 255};
      png_set_tRNS(png, info, alpha, 3, nullptr);
    }
  } else if (trns) {
    png_color_16 key{};
    key.gray = key.red = key.green = key.blue = 3;
    png_set_tRNS(png, info, nullptr, 0, &key);
  }
  png_write_info(png, info);
  if (depth == 16) png_set_swap(png);
  const int channels = png_get_channels(png, info);
  const int max = (1 << depth) - 1;
  std::vector<unsigned> samples(static_cast<std::size_t>(w) * h * channels);
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = (i * 2654435761u >> 7) % (max + 1);
  // Pack the samples into rows (depths below 8 pack several per byte, most significant first).
  const std::size_t row_bytes = (static_cast<std::size_t>(w) * channels * depth + 7) / 8;
  std::vector<std::vector<png_byte>> rows(h, std::vector<png_byte>(row_bytes));
  for (int y = 0; y < h; ++y)
    for (int s = 0; s < w * channels; ++s) {
      const unsigned v = samples[static_cast<std::size_t>(y) * w * channels + s];
      if (depth == 16) {
        rows[y][2 * s] = v & 0xff;  // png_set_swap: little-endian in memory
        rows[y][2 * s + 1] = v >> 8;
      } else if (depth == 8) {
        rows[y][s] = static_cast<png_byte>(v);
      } else {
        const int bit = s * depth;
        rows[y][bit / 8] |= static_cast<png_byte>(v << (8 - depth - bit % 8));
      }
    }
  std::vector<png_bytep> pointers;
  for (auto& row : rows) pointers.push_back(row.data());
  png_write_image(png, pointers.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(fp);
  return file;
}

fs::path write_oiio(const std::string& name, int channels, OIIO::TypeDesc type,
                    const std::vector<std::string>& names = {}) {
  const fs::path file = temp_dir() / name;
  const int w = 19, h = 13;
  std::vector<float> values(static_cast<std::size_t>(w) * h * channels);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::sin(i * 0.37f) * 1.7f + 0.4f;
  auto out = OIIO::ImageOutput::create(file.string());
  EXPECT_TRUE(out) << file;
  OIIO::ImageSpec spec(w, h, channels, type);
  if (!names.empty()) spec.channelnames = names;
  spec.x = 5;  // a data window away from the origin
  spec.y = -3;
  EXPECT_TRUE(out->open(file.string(), spec));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
  out->close();
  return file;
}

}  // namespace

TEST(ImageReaders, PngOfEveryColourTypeAndDepthReadsAsOpenImageIoReadIt) {
  for (int depth : {1, 2, 4, 8, 16})
    expect_same(write_png("gray" + std::to_string(depth) + ".png", PNG_COLOR_TYPE_GRAY, depth));
  for (int depth : {8, 16}) {
    const std::string d = std::to_string(depth);
    expect_same(write_png("ga" + d + ".png", PNG_COLOR_TYPE_GRAY_ALPHA, depth));
    expect_same(write_png("rgb" + d + ".png", PNG_COLOR_TYPE_RGB, depth));
    expect_same(write_png("rgba" + d + ".png", PNG_COLOR_TYPE_RGBA, depth));
    expect_same(write_png("rgb_trns" + d + ".png", PNG_COLOR_TYPE_RGB, depth, false, true));
  }
  for (int depth : {1, 2, 4, 8})
    expect_same(write_png("pal" + std::to_string(depth) + ".png", PNG_COLOR_TYPE_PALETTE, depth));
  expect_same(write_png("pal_trns.png", PNG_COLOR_TYPE_PALETTE, 8, false, true));
  expect_same(write_png("gray_trns.png", PNG_COLOR_TYPE_GRAY, 8, false, true));
  expect_same(write_png("interlaced.png", PNG_COLOR_TYPE_RGB, 8, true));
  expect_same(write_png("interlaced16.png", PNG_COLOR_TYPE_GRAY, 16, true));
}

TEST(ImageReaders, ExrLayoutsReadAsOpenImageIoReadThem) {
  expect_same(write_oiio("half_rgb.exr", 3, OIIO::TypeDesc::HALF));
  expect_same(write_oiio("float_rgba.exr", 4, OIIO::TypeDesc::FLOAT));
  expect_same(write_oiio("float_y.exr", 1, OIIO::TypeDesc::FLOAT, {"Y"}));
  expect_same(write_oiio("half_ya.exr", 2, OIIO::TypeDesc::HALF, {"Y", "A"}));
  // Layouts OpenEXR is not asked to read go to OpenImageIO, and still read.
  expect_same(write_oiio("layers.exr", 3, OIIO::TypeDesc::FLOAT, {"diffuse.R", "diffuse.G", "Z"}));
  expect_same(write_oiio("uint.exr", 1, OIIO::TypeDesc::UINT32, {"id"}));
}

TEST(ImageReaders, OtherFormatsStillReadThroughOpenImageIo) {
  expect_same(write_oiio("rgb8.tif", 3, OIIO::TypeDesc::UINT8));
  expect_same(write_oiio("gray16.tif", 1, OIIO::TypeDesc::UINT16));
}

TEST(ImageReaders, BrokenFilesAreOneSentenceNamingTheFile) {
  const fs::path good = write_png("good.png", PNG_COLOR_TYPE_RGB, 8);
  const fs::path cut = temp_dir() / "cut.png";
  fs::copy_file(good, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(good) / 2);
  for (const fs::path& bad : {cut, temp_dir() / "missing.png"}) {
    try {
      read_luma(bad);
      ADD_FAILURE() << bad << " read";
    } catch (const std::exception& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("cannot read image '" + bad.string() + "': ", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}
