#include "methods/gbuffer_pattern.hpp"

#include <algorithm>

#include "shaders/shaders.hpp"

namespace percept::render {

GBufferPatternPass::GBufferPatternPass(int width, int height)
    : width_(width),
      height_(height),
      program_("gbuffer_pattern", shader_source("fullscreen_vert"),
               shader_source("method_gbuffer_pattern_frag")),
      pattern_(gl::make_texture(GL_RGBA32F, width, height)),
      empty_(gl::make_empty_vertex_array()) {}

void GBufferPatternPass::draw(const std::vector<float>& rgba, const GBufferTargets& gbuffer) {
  const auto row = static_cast<std::size_t>(width_) * 4;
  flipped_.resize(rgba.size());
  for (int y = 0; y < height_; ++y)
    std::copy_n(rgba.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row), row,
                flipped_.begin() +
                    static_cast<std::ptrdiff_t>(static_cast<std::size_t>(height_ - 1 - y) * row));
  glTextureSubImage2D(pattern_.id(), 0, 0, 0, width_, height_, GL_RGBA, GL_FLOAT, flipped_.data());
  glDisable(GL_DEPTH_TEST);
  program_.use();
  glBindTextureUnit(0, pattern_.id());
  glBindTextureUnit(1, gbuffer.texture(Buffer::albedo));
  glBindTextureUnit(2, gbuffer.texture(Buffer::object_id));
  program_.set("u_cpu_pattern", 0);
  program_.set("u_shading", 1);
  program_.set("u_ids", 2);
  glBindVertexArray(empty_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

}  // namespace percept::render
