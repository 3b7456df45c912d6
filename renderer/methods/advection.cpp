// "advection" (Adv, after Bousseau et al. 2007): bidirectional texture advection along the
// exact motion vectors. It needs the whole animation, so prepare() runs an offline pass over
// the sequence (its own G-buffer renders of every frame's motion) and keeps each frame's
// pattern (layers × 4 bytes per pixel per frame); render() only styles the stored frame.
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
    SceneGpu gpu(scene);
    GBufferPass gbuffer;
    const BufferSet wanted = {Buffer::motion_prev, Buffer::motion_next, Buffer::object_id};
    auto motion = [&](int frame) {
      return gbuffer.render(scene, gpu, scene.frame_time(frame), wanted).read(wanted);
    };
    frames_ = advect_sequence(frames, scene.width, scene.height, tile, layer_params,
                              style().isotropic(), settings_, motion);
  }
  void render_pattern(const MethodFrame& frame) override {
    const int f = std::clamp(frame.frame, 0, static_cast<int>(frames_.size()) - 1);
    const auto& values = frames_[static_cast<std::size_t>(f)];
    const auto L = static_cast<std::size_t>(layers());
    const std::size_t n = values.size() / L;
    rgba_.assign(4 * n, 0.0f);
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t l = 0; l < L; ++l) rgba_[4 * k + l] = values[k * L + l];
    pass_->draw(rgba_, frame.gbuffer);
  }

 private:
  AdvectionSettings settings_;
  std::vector<std::vector<float>> frames_;
  std::vector<float> rgba_;
  std::optional<GBufferPatternPass> pass_;
};

}  // namespace

std::unique_ptr<Method> make_advection_method(config::Node& params, const Scene& scene) {
  return std::make_unique<Advection>(params, scene);
}

}  // namespace percept::render
