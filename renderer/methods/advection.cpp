// "advection" (Adv, after Bousseau et al. 2007): bidirectional texture advection along the
// exact motion vectors. It needs the animation ahead of the frame (the backward layer starts at
// the end of the regeneration cycle), so it streams an offline pass over the sequence one cycle
// at a time: the first frame of a cycle runs its own G-buffer renders of the cycle's motion and
// advects both layers; the cycle's frames are kept until the next cycle starts (memory
// O(period), not O(sequence)).
#include <cmath>

#include "methods/advection_sequence.hpp"
#include "methods/gbuffer_pattern.hpp"
#include "methods/pattern_method.hpp"
#include "methods/registry.hpp"
#include "passes/gbuffer_pass.hpp"
#include "passes/scene_gpu.hpp"

namespace percept::render {
namespace {

class Advection final : public PatternMethod {
 public:
  explicit Advection(config::Node& params, const Scene& scene) : PatternMethod(params) {
    const double seconds = params.number_in("period", 1e-3, 1e6, 1.0);
    settings_.period = std::max(1, static_cast<int>(std::lround(seconds * scene.fps)));
    settings_.distortion_weight = params.number_in("distortion_weight", 0.0, 1e3, 1.0);
  }
  std::string name() const override { return "advection"; }
  BufferSet buffers() const override { return GBufferPatternPass::needs(); }

 protected:
  void prepare_pattern(const Scene& scene) override {
    pass_.emplace(scene.width, scene.height);
    PatternTile tile{pattern().tile,
                     pattern_tile(pattern(), layers(), style().isotropic(), scene.seed)};
    std::vector<patterns::GaborParams> layer_params;
    for (int l = 0; l < layers(); ++l)
      layer_params.push_back(pattern().layer(l, style().isotropic()));
    const int frames = scene.still() ? 1 : scene.frame_count();
    gpu_.emplace(scene);
    const Scene* s = &scene;
    auto motion = [this, s](int frame) {
      const BufferSet wanted = {Buffer::motion_prev, Buffer::motion_next, Buffer::object_id};
      return gbuffer_.render(*s, *gpu_, s->frame_time(frame), wanted).read(wanted);
    };
    stream_.emplace(frames, scene.width, scene.height, std::move(tile), std::move(layer_params),
                    style().isotropic(), settings_, motion);
  }
  void render_pattern(const MethodFrame& frame) override {
    const int f = std::clamp(frame.frame, 0, stream_->frames() - 1);
    // A new cycle renders motion buffers into its own framebuffer: restore the pattern's.
    GLint framebuffer = 0, viewport[4];
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    glGetIntegerv(GL_VIEWPORT, viewport);
    const auto& values = stream_->frame(f);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebuffer));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    const auto L = static_cast<std::size_t>(layers());
    const std::size_t n = values.size() / L;
    rgba_.assign(4 * n, 0.0f);
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t l = 0; l < L; ++l) rgba_[4 * k + l] = values[k * L + l];
    pass_->draw(rgba_, frame.gbuffer);
  }

 private:
  AdvectionSettings settings_;
  std::optional<SceneGpu> gpu_;
  GBufferPass gbuffer_;
  std::optional<AdvectionStream> stream_;
  std::vector<float> rgba_;
  std::optional<GBufferPatternPass> pass_;
};

}  // namespace

std::unique_ptr<Method> make_advection_method(config::Node& params, const Scene& scene) {
  return std::make_unique<Advection>(params, scene);
}

}  // namespace percept::render
