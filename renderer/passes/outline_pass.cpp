#include "passes/outline_pass.hpp"

#include <cmath>
#include <numbers>

#include "shaders/shaders.hpp"

namespace percept::render {

void OutlinePass::draw(const Outlines& outlines, const GBufferTargets& gbuffer, GLuint target) {
  const int w = gbuffer.width(), h = gbuffer.height();
  if (!edges_program_) {
    edges_program_.emplace("outline_edges", shader_source("fullscreen_vert"),
                           shader_source("outline_edges_frag"));
    ink_program_.emplace("outline_ink", shader_source("fullscreen_vert"),
                         shader_source("outline_ink_frag"));
    empty_ = gl::make_empty_vertex_array();
  }
  if (w != width_ || h != height_) {
    edges_ = gl::make_texture(GL_R8UI, w, h);
    edges_framebuffer_ = gl::make_framebuffer({edges_.id()}, 0);
    width_ = w;
    height_ = h;
  }
  glDisable(GL_DEPTH_TEST);
  glViewport(0, 0, w, h);
  glBindVertexArray(empty_.id());

  glBindFramebuffer(GL_FRAMEBUFFER, edges_framebuffer_.id());
  glDisable(GL_BLEND);
  edges_program_->use();
  edges_program_->set("u_depth", 0);
  edges_program_->set("u_normal", 1);
  edges_program_->set("u_ids", 2);
  edges_program_->set("u_depth_threshold", static_cast<float>(outlines.depth_threshold));
  edges_program_->set("u_cos_angle",
                      static_cast<float>(std::cos(outlines.normal_angle * std::numbers::pi / 180)));
  glBindTextureUnit(0, gbuffer.texture(Buffer::depth));
  glBindTextureUnit(1, gbuffer.texture(Buffer::normal));
  glBindTextureUnit(2, gbuffer.texture(Buffer::object_id));
  glDrawArrays(GL_TRIANGLES, 0, 3);

  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  ink_program_->use();
  ink_program_->set("u_edges", 0);
  ink_program_->set("u_width", static_cast<float>(outlines.width));
  glBindTextureUnit(0, edges_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  for (GLuint unit = 0; unit < 3; ++unit) glBindTextureUnit(unit, 0);
  gl::check_error("drawing outlines");
}

}  // namespace percept::render
