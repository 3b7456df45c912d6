#pragma once
// Black outlines from silhouettes (object changes, background), depth discontinuities and
// normal creases, drawn over a colour target with a width in output pixels.
#include <optional>

#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "passes/gbuffer_pass.hpp"

namespace percept::render {

class OutlinePass {
 public:
  // The G-buffer must hold depth, normal and object_id.
  static BufferSet needs() { return {Buffer::depth, Buffer::normal, Buffer::object_id}; }
  // Blends the ink over the framebuffer `target` (same size as the G-buffer).
  void draw(const Outlines& outlines, const GBufferTargets& gbuffer, GLuint target);

 private:
  std::optional<gl::Program> edges_program_, ink_program_;
  gl::Texture edges_;
  gl::Framebuffer edges_framebuffer_;
  gl::VertexArray empty_;
  int width_ = 0, height_ = 0;
};

}  // namespace percept::render
