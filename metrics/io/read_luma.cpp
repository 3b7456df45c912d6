#include <OpenImageIO/imageio.h>

#include <cmath>
#include <string>

#include "percept/core/errors.hpp"
#include "percept/metrics/image_io.hpp"

namespace percept::metrics {
namespace {

std::string first_line(std::string text) {
  const auto newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  while (!text.empty() && (text.back() == '.' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

LumaImage read_luma(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw RuntimeError("cannot read image '" + name + "': no such file");
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // raw colour values, never premultiplied
  auto input = OIIO::ImageInput::open(name, &config);
  if (!input) {
    const std::string why = first_line(OIIO::geterror());
    throw RuntimeError("cannot read image '" + name + "': " +
                       (why.empty() ? std::string("not an image format Percept reads") : why));
  }
  const OIIO::ImageSpec& spec = input->spec();
  const int w = spec.width, h = spec.height, channels = spec.nchannels;
  if (w <= 0 || h <= 0 || channels <= 0)
    throw RuntimeError("cannot read image '" + name + "': it has no pixels");
  int bits = 0;
  if (spec.format == OIIO::TypeDesc::UINT8)
    bits = 8;
  else if (spec.format == OIIO::TypeDesc::UINT16)
    bits = 16;
  std::vector<double> raw(static_cast<std::size_t>(w) * h * channels);
  // Integer files are read as their integer values (scaled back from OIIO's [0, 1]).
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::DOUBLE, raw.data()))
    throw RuntimeError("cannot read image '" + name + "': " + first_line(input->geterror()));
  input->close();
  const double scale = bits == 0 ? 1.0 : std::ldexp(1.0, bits) - 1.0;
  const bool colour = channels >= 3;
  std::vector<double> luma(static_cast<std::size_t>(w) * h);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < luma.size(); ++i) {
    const double* p = raw.data() + i * channels;
    double v;
    if (bits != 0) {
      // Exact integers first, so (299 R + 587 G + 114 B) / 1000 is exact for gray pixels.
      const double r = std::round(p[0] * scale);
      v = colour
              ? (299 * r + 587 * std::round(p[1] * scale) + 114 * std::round(p[2] * scale)) / 1000
              : r;
    } else {
      v = colour ? (299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000 : p[0];
    }
    bad += !std::isfinite(v);
    luma[i] = v;
  }
  if (bad)
    throw RuntimeError("image '" + name + "' holds " + std::to_string(bad) +
                       " non-finite pixels (NaN or Inf); metrics need finite values");
  return make_luma(w, h, std::move(luma), bits);
}

}  // namespace percept::metrics
