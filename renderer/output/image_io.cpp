#include <OpenImageIO/imageio.h>

#include "percept/core/errors.hpp"
#include "percept/render/image.hpp"

namespace percept::render {
namespace {

void write(const std::filesystem::path& file, const OIIO::ImageSpec& spec, const void* pixels) {
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out) throw RuntimeError("cannot write " + file.string() + ": " + OIIO::geterror());
  if (!out->open(file.string(), spec) || !out->write_image(spec.format, pixels) || !out->close())
    throw RuntimeError("cannot write " + file.string() + ": " + out->geterror());
}

}  // namespace

void write_png(const std::filesystem::path& file, const Image& image) {
  const auto format = image.bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  // Opaque frames: drop alpha (RGB PNG), so no premultiplication question arises.
  const int channels = image.channels == 4 ? 3 : image.channels;
  OIIO::ImageSpec spec(image.width, image.height, channels, format);
  spec.attribute("png:compressionLevel", 6);
  const std::size_t n =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.bits == 16) {
    std::vector<std::uint16_t> pixels(n * static_cast<std::size_t>(channels));
    for (std::size_t p = 0; p < n; ++p)
      for (int c = 0; c < channels; ++c)
        pixels[p * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)] =
            image
                .data16[p * static_cast<std::size_t>(image.channels) + static_cast<std::size_t>(c)];
    write(file, spec, pixels.data());
  } else {
    std::vector<std::uint8_t> pixels(n * static_cast<std::size_t>(channels));
    for (std::size_t p = 0; p < n; ++p)
      for (int c = 0; c < channels; ++c)
        pixels[p * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)] =
            image.data8[p * static_cast<std::size_t>(image.channels) + static_cast<std::size_t>(c)];
    write(file, spec, pixels.data());
  }
}

Image read_png(const std::filesystem::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw RuntimeError("cannot read " + file.string() + ": " + OIIO::geterror());
  const auto& spec = in->spec();
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.bits = spec.format == OIIO::TypeDesc::UINT16 ? 16 : 8;
  const std::size_t n = static_cast<std::size_t>(spec.width) *
                        static_cast<std::size_t>(spec.height) *
                        static_cast<std::size_t>(spec.nchannels);
  bool ok = false;
  if (image.bits == 16) {
    image.data16.resize(n);
    ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT16, image.data16.data());
  } else {
    image.data8.resize(n);
    ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, image.data8.data());
  }
  if (!ok) throw RuntimeError("cannot read " + file.string() + ": " + in->geterror());
  return image;
}

void write_exr(const std::filesystem::path& file, int width, int height,
               const std::vector<std::string>& channels, const std::vector<float>& pixels) {
  OIIO::ImageSpec spec(width, height, static_cast<int>(channels.size()), OIIO::TypeDesc::FLOAT);
  spec.channelnames = channels;
  spec.attribute("compression", "zip");
  write(file, spec, pixels.data());
}

void write_exr(const std::filesystem::path& file, int width, int height,
               const std::vector<std::string>& channels, const std::vector<std::uint32_t>& pixels) {
  OIIO::ImageSpec spec(width, height, static_cast<int>(channels.size()), OIIO::TypeDesc::UINT32);
  spec.channelnames = channels;
  spec.attribute("compression", "zip");
  write(file, spec, pixels.data());
}

}  // namespace percept::render
