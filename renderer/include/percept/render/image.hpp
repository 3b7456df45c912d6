#pragma once
// An image in memory, rows top first, interleaved channels, 8 or 16 bits per channel.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace percept::render {

struct Image {
  int width = 0, height = 0, channels = 4, bits = 8;
  std::vector<std::uint8_t> data8;    // bits == 8
  std::vector<std::uint16_t> data16;  // bits == 16
};

// PNG through OpenImageIO (opaque RGBA is written as RGB); throws RuntimeError on failure. The
// renderer reads no PNG back: the one PNG reader is the metrics' (percept/metrics/image_io.hpp).
void write_png(const std::filesystem::path& file, const Image& image);

// Float EXR with the given channel names (one per channel), and a 32-bit unsigned one (ids:
// exact integers).
void write_exr(const std::filesystem::path& file, int width, int height,
               const std::vector<std::string>& channels, const std::vector<float>& pixels);
void write_exr(const std::filesystem::path& file, int width, int height,
               const std::vector<std::string>& channels, const std::vector<std::uint32_t>& pixels);

}  // namespace percept::render
