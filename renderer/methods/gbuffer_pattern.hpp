#pragma once
// Writes a pattern computed on the CPU (rows top first, RGBA floats) with the G-buffer's
// surface into the bound pattern framebuffer: the last step of the CPU methods.
#include <vector>

#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "passes/gbuffer_pass.hpp"

namespace percept::render {

class GBufferPatternPass {
 public:
  GBufferPatternPass(int width, int height);  // needs a current context
  void draw(const std::vector<float>& rgba_top_first, const GBufferTargets& gbuffer);
  // The G-buffers draw() reads.
  static BufferSet needs() { return {Buffer::object_id, Buffer::albedo, Buffer::diffuse}; }

 private:
  int width_, height_;
  gl::Program program_;
  gl::Texture pattern_;
  gl::VertexArray empty_;
  std::vector<float> flipped_;
};

}  // namespace percept::render
