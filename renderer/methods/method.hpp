#pragma once
// The stylization method interface (pbrt-v4 style: plain interface, one registry that creates
// each implementation by name from its parameters). A method declares the G-buffers it reads;
// the pipeline computes only the union of what the scene's methods (and outlines, EXR output)
// need, once per frame, and hands every method the same buffers.
#include <cstdint>
#include <memory>
#include <string>

#include "gl/gl.hpp"
#include "percept/render/gbuffer.hpp"
#include "percept/render/scene.hpp"

namespace percept::render {

class SceneGpu;
class GBufferTargets;

struct MethodFrame {
  const Scene& scene;
  const SceneGpu& gpu;            // the scene's meshes on the GPU (a method may draw them again)
  const GBufferTargets& gbuffer;  // textures of the requested buffers at this frame
  int frame = 0;
  double time = 0;
  int width = 0, height = 0;
  std::uint64_t seed = 1;
  GLuint target = 0;  // framebuffer to draw the colour image into (bound, viewport set)
};

class Method {
 public:
  virtual ~Method() = default;
  virtual std::string name() const = 0;
  // The G-buffers this method reads at every frame.
  virtual BufferSet buffers() const = 0;
  // Creates GL resources; called once with a current context, before the first frame.
  virtual void prepare(const Scene& scene) = 0;
  // Draws the frame's colour image into frame.target (the pipeline adds outlines after).
  virtual void render(const MethodFrame& frame) = 0;
};

}  // namespace percept::render
