#pragma once
// Texture → CPU with rows flipped so that row 0 is the top of the image (GL's is the bottom).
#include <cstdint>
#include <vector>

#include "gl/gl.hpp"

namespace percept::render::gl {

// Reads `channels` components of type T (float, std::uint32_t, std::uint8_t, std::uint16_t).
template <class T>
std::vector<T> read_texture(GLuint texture, int width, int height, int channels);

}  // namespace percept::render::gl
