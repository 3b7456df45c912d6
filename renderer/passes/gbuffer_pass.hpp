#pragma once
// The G-buffer pass: renders the requested buffers of one frame into textures, with one
// attachment per group of buffers; nothing that was not requested is computed. Motion buffers
// add a visibility pre-pass (depth + object id) of the previous/next frame for the masks.
#include <array>
#include <optional>

#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "passes/scene_gpu.hpp"
#include "percept/render/gbuffer.hpp"

namespace percept::render {

// Attachments and their layouts (GL orientation: row 0 at the bottom).
enum class Attachment {
  depth,        // R32F: linear depth
  normal,       // RGBA16F: world normal xyz
  ids,          // RG32UI: object id, triangle id
  position,     // RGBA32F: object-space position xyz
  uv,           // RG32F
  shading,      // RGBA16F: albedo rgb, diffuse a
  motion_prev,  // RGBA32F: dx, dy (image pixels, y down), visible, 0
  motion_next,
  count
};
Attachment attachment_of(Buffer buffer);

class GBufferTargets {
 public:
  int width() const { return width_; }
  int height() const { return height_; }
  BufferSet computed() const { return computed_; }
  // The texture that holds `buffer` (see Attachment for the channel layout); 0 if not computed.
  GLuint texture(Buffer buffer) const;
  // Copies the requested (computed) buffers to the CPU, rows top first.
  GBufferImages read(BufferSet buffers) const;

 private:
  friend class GBufferPass;
  int width_ = 0, height_ = 0;
  BufferSet computed_;
  std::array<gl::Texture, static_cast<std::size_t>(Attachment::count)> textures_;
  gl::Texture depth_test_;
  gl::Framebuffer framebuffer_;
};

class GBufferPass {
 public:
  // Renders `wanted` at time t (motion to t − 1/fps and t + 1/fps). Refuses motion for stills.
  const GBufferTargets& render(const Scene& scene, const SceneGpu& gpu, double t, BufferSet wanted);

 private:
  struct Visibility {
    gl::Texture color, depth;
    gl::Framebuffer framebuffer;
  };
  void allocate(int width, int height, BufferSet wanted);
  void render_visibility(const Scene& scene, const SceneGpu& gpu, double t, Visibility& target);
  const gl::Program& program_for(std::uint32_t attachments);

  GBufferTargets targets_;
  std::uint32_t attachments_ = 0;
  Visibility prev_, next_;
  std::optional<gl::Program> visibility_program_;
  std::vector<std::pair<std::uint32_t, gl::Program>> programs_;
};

}  // namespace percept::render
