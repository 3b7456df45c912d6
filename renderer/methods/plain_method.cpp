// "plain": the scene's base colours with Gouraud shading (Lambert + ambient per vertex). No
// pattern, no G-buffer: the baseline the stylization methods and the benchmarks compare with.
#include <optional>

#include "gl/program.hpp"
#include "methods/registry.hpp"
#include "passes/scene_gpu.hpp"
#include "shaders/shaders.hpp"

namespace percept::render {
namespace {

class PlainMethod final : public Method {
 public:
  std::string name() const override { return "plain"; }
  BufferSet buffers() const override { return {}; }
  void prepare(const Scene&) override {
    program_.emplace("plain", shader_source("plain_vert"), shader_source("plain_frag"));
  }
  void render(const MethodFrame& frame) override {
    const Scene& scene = frame.scene;
    const float background[4] = {static_cast<float>(scene.background.x()),
                                 static_cast<float>(scene.background.y()),
                                 static_cast<float>(scene.background.z()), 1.0f};
    glClearNamedFramebufferfv(frame.target, GL_COLOR, 0, background);
    const float far = 1.0f;
    glClearNamedFramebufferfv(frame.target, GL_DEPTH, 0, &far);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    const FramePose pose = pose_at(scene, frame.time);
    const auto& p = *program_;
    p.use();
    p.set("u_light_direction", scene.light.direction.cast<float>().eval());
    p.set("u_light_intensity", static_cast<float>(scene.light.intensity));
    p.set("u_ambient", static_cast<float>(scene.light.ambient));
    p.set("u_lighting", scene.light.enabled ? 1 : 0);
    for (std::size_t i = 0; i < frame.gpu.size(); ++i) {
      p.set("u_model_view_projection", to_float(pose.projection * pose.view * pose.models[i]));
      p.set("u_normal_matrix", normal_matrix(pose.models[i]));
      p.set("u_color", scene.objects[i].color.cast<float>().eval());
      frame.gpu.draw(i);
    }
  }

 private:
  std::optional<gl::Program> program_;
};

}  // namespace

std::unique_ptr<Method> make_plain_method(config::Node&, const Scene&) {
  return std::make_unique<PlainMethod>();
}

}  // namespace percept::render
