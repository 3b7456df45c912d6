#pragma once
// Renders the frames of a scene on the current GL context: the G-buffer once per frame (the
// union of what the methods, outlines and EXR outputs read), then every method's colour image
// with outlines. The steps are public so that benchmarks can time each pass.
#include <cstddef>
#include <memory>
#include <string>

#include "percept/render/gbuffer.hpp"
#include "percept/render/image.hpp"
#include "percept/render/scene.hpp"

namespace percept::render {

class FrameRenderer {
 public:
  // A GL context must be current. `extra` adds buffers to compute (e.g. for tests or EXR).
  // Throws RuntimeError when the resolution exceeds the GL's limits or memory budget.
  FrameRenderer(const Scene& scene, BufferSet extra = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  const Scene& scene() const;
  std::size_t method_count() const;
  std::string method_name(std::size_t method) const;
  // The G-buffers computed at every frame.
  BufferSet buffers() const;

  // All of a frame: G-buffer, every method, outlines.
  void render(double t);
  // The steps of render(): G-buffer pass; one method's colour; its outlines.
  void render_gbuffer(double t);
  void render_method(std::size_t method, double t);
  void render_outlines(std::size_t method);

  GBufferImages read_gbuffer(BufferSet buffers) const;
  Image read_color(std::size_t method) const;        // 8 or 16 bit (scene.output.png_bits), RGBA
  unsigned color_texture(std::size_t method) const;  // GL name, for the preview
  // Waits until the GL has finished (timings).
  static void finish_gl();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace percept::render
