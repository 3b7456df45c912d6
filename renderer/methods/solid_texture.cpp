// "solid_texture" (DST, thesis ch. 6): a solid pattern carved in object space at four octaves
// whose weights cycle with the camera distance, so that the pattern moves with the surface and
// keeps a quasi-constant screen size. Raster (size³, default 128³) or procedural solid noise.
#include <cmath>
#include <numbers>

#include "methods/pattern_method.hpp"
#include "methods/registry.hpp"
#include "methods/solid_noise.hpp"
#include "percept/render/patterns/random.hpp"

namespace percept::render {
namespace {

class SolidTexture final : public PatternMethod {
 public:
  explicit SolidTexture(config::Node& params)
      : PatternMethod(params),
        object_scale_(params.number_in("object_scale", 1e-6, 1e6, 1.0)),
        size_(static_cast<int>(params.integer("resolution", 128))),
        procedural_(params.one_of("mode", {"raster", "procedural"}, "raster") == "procedural"),
        variance_preserving_(params.boolean("variance_preserving", false)) {
    if (size_ < 8 || size_ > 512 || (size_ & (size_ - 1)) != 0)
      params.fail_at("resolution", "expected a power of two from 8 to 512 voxels per side");
  }
  std::string name() const override { return "solid_texture"; }
  BufferSet buffers() const override { return {}; }

 protected:
  void prepare_pattern(const Scene& scene) override {
    seed_ = scene.seed;
    if (!procedural_) {
      const auto voxels = solid_noise(pattern(), size_, layers(), style().isotropic(), scene.seed);
      GLuint id = 0;
      glCreateTextures(GL_TEXTURE_3D, 1, &id);
      solid_ = gl::Texture(id);
      const int levels = 1 + static_cast<int>(std::log2(size_));
      glTextureStorage3D(id, levels, GL_RGBA16F, size_, size_, size_);
      glTextureSubImage3D(id, 0, 0, 0, 0, size_, size_, size_, GL_RGBA, GL_FLOAT, voxels.data());
      glGenerateTextureMipmap(id);
      glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(id, wrap, GL_REPEAT);
      gl::check_error("uploading the solid texture");
    }
    program_.emplace(mesh_program("method_solid_texture_frag"));
  }
  void render_pattern(const MethodFrame& frame) override {
    const auto& p = *program_;
    p.use();
    if (solid_) glBindTextureUnit(0, solid_.id());
    p.set("u_solid", 0);
    p.set("u_procedural", procedural_ ? 1 : 0);
    p.set("u_variance_preserving", variance_preserving_ ? 1 : 0);
    p.set("u_object_scale", static_cast<float>(object_scale_));
    p.set("u_layers", layers());
    p.set("u_isotropic", style().isotropic() ? 1 : 0);
    p.set("u_seed", static_cast<unsigned>(patterns::mix64(seed_) & 0xffffffffu));
    // Procedural noise in tile units: the same F0 and a as the 2D pattern's tile.
    const double pi = std::numbers::pi;
    const auto& g = pattern().gabor;
    const double f = g.frequency * pattern().tile, a = g.bandwidth * pattern().tile;
    const double radius = std::sqrt(-std::log(g.truncation) / pi) / a;
    const double lambda = g.impulses_per_kernel / (4.0 / 3.0 * pi * radius * radius * radius);
    const double variance =
        lambda / 6.0 * std::pow(2 * a * a, -1.5) * (1 + std::exp(-2 * pi * f * f / (a * a)));
    p.set("u_frequency", static_cast<float>(f));
    p.set("u_bandwidth", static_cast<float>(a));
    p.set("u_radius", static_cast<float>(radius));
    p.set("u_impulses", static_cast<float>(lambda * radius * radius * radius));
    p.set("u_norm", static_cast<float>(1.0 / std::sqrt(variance)));
    for (int l = 0; l < 4; ++l) {
      const double omega = pattern().layer(l, false).orientation;
      const std::string name = "u_direction[" + std::to_string(l) + "]";
      p.set(name.c_str(), Eigen::Vector3f(static_cast<float>(std::cos(omega)),
                                          static_cast<float>(std::sin(omega)), 0.0f));
    }
    draw_meshes(frame, p);
  }

 private:
  double object_scale_;
  int size_;
  bool procedural_, variance_preserving_;
  std::uint64_t seed_ = 1;
  gl::Texture solid_;
  std::optional<gl::Program> program_;
};

}  // namespace

std::unique_ptr<Method> make_solid_texture_method(config::Node& params, const Scene&) {
  return std::make_unique<SolidTexture>(params);
}

}  // namespace percept::render
