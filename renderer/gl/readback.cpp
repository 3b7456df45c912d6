#include "gl/readback.hpp"

#include <algorithm>

#include "gl/objects.hpp"

namespace percept::render::gl {
namespace {

template <class T>
GLenum type_of();
template <>
GLenum type_of<float>() {
  return GL_FLOAT;
}
template <>
GLenum type_of<std::uint32_t>() {
  return GL_UNSIGNED_INT;
}
template <>
GLenum type_of<std::uint16_t>() {
  return GL_UNSIGNED_SHORT;
}
template <>
GLenum type_of<std::uint8_t>() {
  return GL_UNSIGNED_BYTE;
}

GLenum format_of(int channels, bool integer) {
  switch (channels) {
    case 1:
      return integer ? GL_RED_INTEGER : GL_RED;
    case 2:
      return integer ? GL_RG_INTEGER : GL_RG;
    case 3:
      return integer ? GL_RGB_INTEGER : GL_RGB;
    default:
      return integer ? GL_RGBA_INTEGER : GL_RGBA;
  }
}

}  // namespace

template <class T>
std::vector<T> read_texture(GLuint texture, int width, int height, int channels) {
  const std::size_t row = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  std::vector<T> pixels(row * static_cast<std::size_t>(height));
  GLint internal_format = 0;
  glGetTextureLevelParameteriv(texture, 0, GL_TEXTURE_INTERNAL_FORMAT, &internal_format);
  const bool integer = internal_format == GL_R32UI || internal_format == GL_RG32UI ||
                       internal_format == GL_RGBA32UI || internal_format == GL_R8UI;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(texture, 0, format_of(channels, integer), type_of<T>(),
                    static_cast<GLsizei>(pixels.size() * sizeof(T)), pixels.data());
  check_error("reading a texture back");
  std::vector<T> swap(row);
  for (int y = 0; y < height / 2; ++y) {
    T* top = pixels.data() + static_cast<std::size_t>(y) * row;
    T* bottom = pixels.data() + static_cast<std::size_t>(height - 1 - y) * row;
    std::swap_ranges(top, top + row, bottom);
  }
  return pixels;
}

template std::vector<float> read_texture<float>(GLuint, int, int, int);
template std::vector<std::uint32_t> read_texture<std::uint32_t>(GLuint, int, int, int);
template std::vector<std::uint16_t> read_texture<std::uint16_t>(GLuint, int, int, int);
template std::vector<std::uint8_t> read_texture<std::uint8_t>(GLuint, int, int, int);

}  // namespace percept::render::gl
