// "dynamic_2d" (D2D, after Breslav et al. 2007): per object, the 2D similarity that best fits
// the screen motion of sample points of its surface, accumulated from frame 0 and applied to
// the 2D pattern, with the scale folded into one octave. Samples: triangle centroids, weighted
// by their projected area when front-facing and in front of the camera (no occlusion test: the
// samples are computed on the CPU from the exact poses, so stills and single frames need no
// motion buffers).
#include <cmath>
#include <map>

#include "methods/pattern_method.hpp"
#include "methods/registry.hpp"
#include "methods/similarity_fit.hpp"
#include "passes/scene_gpu.hpp"

namespace percept::render {
namespace {

class Dynamic2D final : public PatternMethod {
 public:
  explicit Dynamic2D(config::Node& params)
      : PatternMethod(params),
        samples_(static_cast<int>(params.integer("samples", 1000))),
        variance_preserving_(params.boolean("variance_preserving", true)) {
    if (samples_ < 3) params.fail_at("samples", "expected at least 3 samples per object");
  }
  std::string name() const override { return "dynamic_2d"; }
  BufferSet buffers() const override { return {}; }

 protected:
  void prepare_pattern(const Scene& scene) override {
    tile_ = make_tile_texture(scene.seed);
    program_.emplace(mesh_program("method_dynamic_2d_frag"));
    scene_ = &scene;
    transforms_.assign(scene.objects.size(), {Similarity{}});
  }
  void render_pattern(const MethodFrame& frame) override {
    const auto& p = *program_;
    p.use();
    glBindTextureUnit(0, tile_.id());
    p.set("u_tile", 0);
    p.set("u_tile_size", static_cast<float>(pattern().tile));
    p.set("u_variance_preserving", variance_preserving_ ? 1 : 0);
    const FramePose pose = pose_at(frame.scene, frame.time);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    p.set("u_projection", to_float(pose.projection));
    p.set("u_light_direction", frame.scene.light.direction.cast<float>().eval());
    p.set("u_light_intensity", static_cast<float>(frame.scene.light.intensity));
    p.set("u_ambient", static_cast<float>(frame.scene.light.ambient));
    p.set("u_lighting", frame.scene.light.enabled ? 1 : 0);
    for (std::size_t i = 0; i < frame.gpu.size(); ++i) {
      const Similarity t = transform(i, frame.frame);
      const auto fold = fold_scale(t.scale);
      p.set("u_inverse", t.matrix().inverse().cast<float>().eval());
      p.set("u_k", fold.k);
      p.set("u_f", static_cast<float>(fold.f));
      p.set("u_model_view", to_float(pose.view * pose.models[i]));
      p.set("u_normal_matrix", normal_matrix(pose.models[i]));
      p.set("u_color", frame.scene.objects[i].color.cast<float>().eval());
      frame.gpu.draw(i);
    }
  }

 private:
  // Window coordinates (GL, y up) of the samples of `object` at frame f, with weights.
  void project(std::size_t object, int f, std::vector<Eigen::Vector2d>& points,
               std::vector<double>& weights) const {
    const Scene& scene = *scene_;
    const double t = scene.frame_time(f);
    const Mat4 mvp = scene.camera.projection(t, scene.aspect()) * scene.camera.view(t) *
                     scene.objects[object].model(t);
    const Mesh& mesh = *scene.objects[object].mesh;
    const std::size_t triangles = mesh.indices.size() / 3;
    const std::size_t step =
        std::max<std::size_t>(1, triangles / static_cast<std::size_t>(samples_));
    points.clear();
    weights.clear();
    for (std::size_t tri = 0; tri < triangles; tri += step) {
      Eigen::Vector2d w[3];
      bool behind = false;
      for (int v = 0; v < 3; ++v) {
        const auto& q = mesh.positions[mesh.indices[3 * tri + static_cast<std::size_t>(v)]];
        const Vec4 clip = mvp * Vec4(q[0], q[1], q[2], 1.0);
        if (clip.w() <= 0) behind = true;
        w[v] = Eigen::Vector2d((clip.x() / clip.w() * 0.5 + 0.5) * scene.width,
                               (clip.y() / clip.w() * 0.5 + 0.5) * scene.height);
      }
      const double area =
          0.5 * ((w[1] - w[0]).x() * (w[2] - w[0]).y() - (w[1] - w[0]).y() * (w[2] - w[0]).x());
      points.push_back((w[0] + w[1] + w[2]) / 3.0);
      weights.push_back(!behind && area > 0 ? area : 0.0);  // front-facing (CCW)
    }
  }
  // Similarity of the frame pair (f − 1 → f), weighted by the earlier frame's samples.
  Similarity step(std::size_t object, int f) const {
    std::vector<Eigen::Vector2d> a, b;
    std::vector<double> wa, wb;
    project(object, f - 1, a, wa);
    project(object, f, b, wb);
    for (std::size_t i = 0; i < wa.size(); ++i) wa[i] = std::min(wa[i], wb[i]) > 0 ? wa[i] : 0.0;
    try {
      return fit_similarity(a, b, wa);
    } catch (const std::invalid_argument&) {
      return Similarity{};  // object not visible: the pattern stays where it is
    }
  }
  Similarity transform(std::size_t object, int frame) {
    auto& cache = transforms_[object];
    while (static_cast<int>(cache.size()) <= frame)
      cache.push_back(step(object, static_cast<int>(cache.size())).after(cache.back()));
    return cache[static_cast<std::size_t>(std::max(frame, 0))];
  }

  int samples_;
  bool variance_preserving_;
  const Scene* scene_ = nullptr;
  std::vector<std::vector<Similarity>> transforms_;  // per object, per frame from 0
  gl::Texture tile_;
  std::optional<gl::Program> program_;
};

}  // namespace

std::unique_ptr<Method> make_dynamic_2d_method(config::Node& params, const Scene&) {
  return std::make_unique<Dynamic2D>(params);
}

}  // namespace percept::render
