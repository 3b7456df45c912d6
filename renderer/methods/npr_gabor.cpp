// "npr_gabor" (thesis ch. 7): NPR Gabor noise splatted on the CPU from the frame's G-buffer
// (object id, triangle id, depth for the visibility tests), then styled like every method.
// Layer l uses the pattern's layer-l orientation and its own seed.
#include "methods/gbuffer_pattern.hpp"
#include "methods/npr_gabor_noise.hpp"
#include "methods/pattern_method.hpp"
#include "methods/registry.hpp"
#include "percept/render/patterns/random.hpp"

namespace percept::render {
namespace {

class NprGabor final : public PatternMethod {
 public:
  explicit NprGabor(config::Node& params) : PatternMethod(params) {
    settings_.gabor = pattern().gabor;
    if (auto v = params.optional("visibility")) {
      settings_.depth_test = v->boolean("depth", settings_.depth_test);
      settings_.depth_tolerance =
          v->number_in("depth_tolerance", 0.0, 1.0, settings_.depth_tolerance);
      settings_.object_test = v->boolean("object", settings_.object_test);
      settings_.triangle_test = v->boolean("triangle", settings_.triangle_test);
      settings_.depth_blur = v->number_in("depth_blur", 0.0, 64.0, settings_.depth_blur);
      v->finish();
    }
    settings_.reference = params.one_of("mode", {"splat", "reference"}, "splat") == "reference";
    if (params.has("direction")) {
      const auto d = params.numbers("direction");
      if (d.size() != 3 || !(Vec3(d[0], d[1], d[2]).norm() > 0))
        params.fail_at("direction", "expected a non-zero object-space vector [x, y, z]");
      settings_.use_direction = true;
      settings_.direction = Vec3(d[0], d[1], d[2]).normalized();
    }
    settings_.frequency_gain = params.number_in("frequency_from_shading", -4.0, 4.0, 0.0);
  }
  std::string name() const override { return "npr_gabor"; }
  BufferSet buffers() const override {
    BufferSet b = GBufferPatternPass::needs();
    b.add({Buffer::triangle_id, Buffer::depth});
    return b;
  }

 protected:
  void prepare_pattern(const Scene& scene) override { pass_.emplace(scene.width, scene.height); }
  void render_pattern(const MethodFrame& frame) override {
    const auto gb = frame.gbuffer.read(
        {Buffer::object_id, Buffer::triangle_id, Buffer::depth, Buffer::diffuse});
    std::vector<float> rgba(
        4 * static_cast<std::size_t>(gb.width) * static_cast<std::size_t>(gb.height), 0.0f);
    for (int l = 0; l < layers(); ++l) {
      NprGaborSettings s = settings_;
      s.gabor = pattern().layer(l, style().isotropic());
      const auto points = npr_gabor_points(
          frame.scene, frame.time, s,
          patterns::hash_combine({frame.seed, 0x6e7072ull, static_cast<std::uint64_t>(l)}));
      const auto values = npr_gabor_render(points, gb, s);
      for (std::size_t i = 0; i < values.size(); ++i)
        rgba[4 * i + static_cast<std::size_t>(l)] = static_cast<float>(values[i]);
    }
    pass_->draw(rgba, frame.gbuffer);
  }

 private:
  NprGaborSettings settings_;
  std::optional<GBufferPatternPass> pass_;
};

}  // namespace

std::unique_ptr<Method> make_npr_gabor_method(config::Node& params, const Scene&) {
  return std::make_unique<NprGabor>(params);
}

}  // namespace percept::render
