// "shower_door" (SD): the 2D pattern fixed in screen space and masked by the objects: perfectly
// flat and temporally continuous, but the pattern slides over moving surfaces (Table 11.1).
#include "methods/pattern_method.hpp"
#include "methods/registry.hpp"

namespace percept::render {
namespace {

class ShowerDoor final : public PatternMethod {
 public:
  explicit ShowerDoor(config::Node& params) : PatternMethod(params) {}
  std::string name() const override { return "shower_door"; }
  BufferSet buffers() const override { return {}; }

 protected:
  void prepare_pattern(const Scene& scene) override {
    tile_ = make_tile_texture(scene.seed);
    program_.emplace(mesh_program("method_shower_door_frag"));
  }
  void render_pattern(const MethodFrame& frame) override {
    program_->use();
    glBindTextureUnit(0, tile_.id());
    program_->set("u_tile", 0);
    program_->set("u_tile_size", static_cast<float>(pattern().tile));
    draw_meshes(frame, *program_);
  }

 private:
  gl::Texture tile_;
  std::optional<gl::Program> program_;
};

}  // namespace

std::unique_ptr<Method> make_shower_door_method(config::Node& params, const Scene&) {
  return std::make_unique<ShowerDoor>(params);
}

}  // namespace percept::render
