// Decoding image files into luma. PNG (libpng) and EXR (OpenEXR) are read here; any other
// format goes to OpenImageIO in the dlopen'ed percept-metrics-oiio.so, so that the metrics
// load OpenImageIO's ≈260 libraries only for such a file (docs/architecture.md).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "percept/core/companion.hpp"
#include "percept/core/errors.hpp"
#include "percept/metrics/image_io.hpp"
#include "raw_image.hpp"

namespace percept::metrics {
namespace {

enum class Container { png, exr, other };

Container sniff(const std::filesystem::path& file) {
  unsigned char magic[8] = {};
  std::ifstream in(file, std::ios::binary);
  in.read(reinterpret_cast<char*>(magic), sizeof magic);
  static constexpr unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (in.gcount() == 8 && std::equal(magic, magic + 8, png)) return Container::png;
  if (in.gcount() >= 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 &&
      magic[3] == 0x01)
    return Container::exr;
  return Container::other;
}

bool read_with_oiio(const std::string& file, io::RawImage& out, std::string& error) {
  using Read = decltype(&percept_read_image_oiio);
  static const auto read = reinterpret_cast<Read>(
      companion_symbol("percept-metrics-oiio.so", "percept_read_image_oiio"));
  return read(file.c_str(), &out, &error);
}

}  // namespace

RawImage read_image(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw RuntimeError("cannot read image '" + name + "': no such file");
  io::RawImage image;
  std::string why;
  bool read = false;
  switch (sniff(file)) {
    case Container::png:
      read = io::read_png(name, image, why);
      break;
    case Container::exr:
      read = io::read_exr(name, image, why);
      if (!read && why.empty()) read = read_with_oiio(name, image, why);
      break;
    case Container::other:
      read = read_with_oiio(name, image, why);
      break;
  }
  if (!read) throw RuntimeError("cannot read image '" + name + "': " + why);
  return image;
}

LumaImage read_luma(const std::filesystem::path& file) {
  const std::string name = file.string();
  const RawImage image = read_image(file);
  const int w = image.width, h = image.height, channels = image.channels;
  const bool colour = channels >= 3;
  std::vector<double> luma(static_cast<std::size_t>(w) * h);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < luma.size(); ++i) {
    const double* p = image.values.data() + i * channels;
    // Integer images hold exact integers, so (299 R + 587 G + 114 B) / 1000 is exact for gray.
    const double v = colour ? (299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000 : p[0];
    bad += !std::isfinite(v);
    luma[i] = v;
  }
  if (bad)
    throw RuntimeError("image '" + name + "' holds " + std::to_string(bad) +
                       " non-finite pixels (NaN or Inf); metrics need finite values");
  return make_luma(w, h, std::move(luma), image.bits);
}

}  // namespace percept::metrics
