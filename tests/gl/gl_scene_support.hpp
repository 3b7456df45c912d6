#pragma once
// Shared helpers of the GL tests: one context per test process, scenes from JSON text, and the
// CPU projection of a point (the independent reference for motion vectors and ids).
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "percept/core/config.hpp"
#include "percept/render/context.hpp"
#include "percept/render/scene.hpp"

namespace percept::render::test {

inline Context& gl_context() {
  static std::unique_ptr<Context> context = create_context({Backend::osmesa});
  context->make_current();
  return *context;
}

inline Scene scene_from(const std::string& json) {
  return parse_scene(config::Document::parse(json, "test-scene.json"), ".");
}

// Image coordinates (x right, y down, pixel centres at +0.5) of a world point at time t;
// w is the view-space depth.
struct Projected {
  double x, y, w;
};
inline Projected project(const Scene& scene, double t, const Mat4& model,
                         const Vec3& object_point) {
  const Vec4 clip = scene.camera.projection(t, scene.aspect()) * scene.camera.view(t) * model *
                    object_point.homogeneous();
  const double x = (clip.x() / clip.w() * 0.5 + 0.5) * scene.width;
  const double y_gl = (clip.y() / clip.w() * 0.5 + 0.5) * scene.height;
  return {x, scene.height - y_gl, clip.w()};
}

}  // namespace percept::render::test
