// "texture_mapping" (TM): the 2D pattern mapped through the mesh uvs with trilinear
// mipmapping: it moves with the surface, and its screen size follows perspective.
#include "methods/pattern_method.hpp"
#include "methods/registry.hpp"

namespace percept::render {
namespace {

class TextureMapping final : public PatternMethod {
 public:
  explicit TextureMapping(config::Node& params)
      : PatternMethod(params), uv_scale_(params.number_in("uv_scale", 1e-3, 1e4, 2.0)) {}
  std::string name() const override { return "texture_mapping"; }
  BufferSet buffers() const override { return {}; }

 protected:
  void prepare_pattern(const Scene& scene) override {
    tile_ = make_tile_texture(scene.seed);
    program_.emplace(mesh_program("method_texture_mapping_frag"));
  }
  void render_pattern(const MethodFrame& frame) override {
    program_->use();
    glBindTextureUnit(0, tile_.id());
    program_->set("u_tile", 0);
    program_->set("u_uv_scale", static_cast<float>(uv_scale_));
    draw_meshes(frame, *program_);
  }

 private:
  double uv_scale_;  // tiles per uv unit
  gl::Texture tile_;
  std::optional<gl::Program> program_;
};

}  // namespace

std::unique_ptr<Method> make_texture_mapping_method(config::Node& params, const Scene&) {
  return std::make_unique<TextureMapping>(params);
}

}  // namespace percept::render
