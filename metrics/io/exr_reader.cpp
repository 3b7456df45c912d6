// EXR through OpenEXR (the first part, its data window): half and float channels as their
// values, R, G, B (colour) or one channel (gray), as OpenImageIO gave them. Any other layout
// (uint channels, layers, subsampling) is left to OpenImageIO.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include <exception>
#include <set>

#include "raw_image.hpp"

namespace percept::metrics::io {
namespace {

std::string first_line(std::string text) {
  const auto newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  return text;
}

// The channels to read, in order, or none when OpenImageIO should read the file.
std::vector<std::string> luma_channels(const Imf::ChannelList& list) {
  std::set<std::string> names;
  for (auto it = list.begin(); it != list.end(); ++it) {
    const Imf::Channel& c = it.channel();
    if (c.type == Imf::UINT || c.xSampling != 1 || c.ySampling != 1) return {};
    names.insert(it.name());
  }
  if (names == std::set<std::string>{"R", "G", "B"} ||
      names == std::set<std::string>{"R", "G", "B", "A"})
    return {"R", "G", "B"};
  if (names.size() == 1) return {*names.begin()};
  if (names == std::set<std::string>{"Y", "A"}) return {"Y"};
  return {};
}

}  // namespace

bool read_exr(const std::string& file, RawImage& out, std::string& error) {
  try {
    Imf::InputFile input(file.c_str());
    const Imf::Header& header = input.header();
    const auto channels = luma_channels(header.channels());
    if (channels.empty()) return false;  // error stays empty: OpenImageIO reads it
    const Imath::Box2i window = header.dataWindow();
    const int w = window.max.x - window.min.x + 1, h = window.max.y - window.min.y + 1;
    const int n = static_cast<int>(channels.size());
    std::vector<float> pixels(static_cast<std::size_t>(w) * h * n);
    Imf::FrameBuffer frame;
    const std::size_t x_stride = sizeof(float) * n, y_stride = x_stride * w;
    // OpenEXR addresses pixels from (0, 0): the base sits before the data window's corner.
    char* base = reinterpret_cast<char*>(pixels.data()) -
                 static_cast<std::ptrdiff_t>(window.min.x) * x_stride -
                 static_cast<std::ptrdiff_t>(window.min.y) * y_stride;
    for (int c = 0; c < n; ++c)
      frame.insert(channels[c],
                   Imf::Slice(Imf::FLOAT, base + sizeof(float) * c, x_stride, y_stride));
    input.setFrameBuffer(frame);
    input.readPixels(window.min.y, window.max.y);
    out.width = w;
    out.height = h;
    out.channels = n;
    out.bits = 0;
    out.values.assign(pixels.begin(), pixels.end());
    return true;
  } catch (const std::exception& e) {
    error = first_line(e.what());
    if (error.empty()) error = "not a valid EXR file";
    return false;
  }
}

}  // namespace percept::metrics::io
