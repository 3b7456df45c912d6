// percept-metrics-oiio.so: the image formats other than PNG and EXR, through OpenImageIO,
// dlopen'ed by read_luma only when such a file comes (OpenImageIO loads ≈260 libraries).
#include <OpenImageIO/imageio.h>

#include <cmath>

#include "raw_image.hpp"

namespace {

std::string first_line(std::string text) {
  const auto newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  while (!text.empty() && (text.back() == '.' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) bool percept_read_image_oiio(
    const char* file, percept::metrics::io::RawImage* out, std::string* error) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // raw colour values, never premultiplied
  auto input = OIIO::ImageInput::open(file, &config);
  if (!input) {
    const std::string why = first_line(OIIO::geterror());
    *error = why.empty() ? std::string("not an image format Percept reads") : why;
    return false;
  }
  const OIIO::ImageSpec& spec = input->spec();
  const int w = spec.width, h = spec.height, channels = spec.nchannels;
  if (w <= 0 || h <= 0 || channels <= 0) {
    *error = "it has no pixels";
    return false;
  }
  int bits = 0;
  if (spec.format == OIIO::TypeDesc::UINT8)
    bits = 8;
  else if (spec.format == OIIO::TypeDesc::UINT16)
    bits = 16;
  std::vector<double> raw(static_cast<std::size_t>(w) * h * channels);
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::DOUBLE, raw.data())) {
    *error = first_line(input->geterror());
    return false;
  }
  input->close();
  // Integer files as their integer values (OIIO reads them scaled to [0, 1]).
  if (bits != 0) {
    const double scale = std::ldexp(1.0, bits) - 1.0;
    for (double& v : raw) v = std::round(v * scale);
  }
  out->width = w;
  out->height = h;
  out->channels = channels;
  out->bits = bits;
  out->values = std::move(raw);
  return true;
}
