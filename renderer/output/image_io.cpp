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

void write_exr(const std::filesystem::path& file, int width, int height,
               const std::vector<std::string>& channels, const std::vector<float>& pixels) {
  OIIO::ImageSpec spec(width, height, static_cast<int>(channels.size()), OIIO::TypeDesc::FLOAT);
  spec.channelnames = channels;
  spec.attribute("compression", "zip");
  // OpenEXR stamps the current time otherwise: a fixed stamp keeps the bytes deterministic.
  spec.attribute("DateTime", "2000:01:01 00:00:00");
  write(file, spec, pixels.data());
}

void write_exr(const std::filesystem::path& file, int width, int height,
               const std::vector<std::string>& channels, const std::vector<std::uint32_t>& pixels) {
  OIIO::ImageSpec spec(width, height, static_cast<int>(channels.size()), OIIO::TypeDesc::UINT32);
  spec.channelnames = channels;
  spec.attribute("compression", "zip");
  // OpenEXR stamps the current time otherwise: a fixed stamp keeps the bytes deterministic.
  spec.attribute("DateTime", "2000:01:01 00:00:00");
  write(file, spec, pixels.data());
}

}  // namespace percept::render
