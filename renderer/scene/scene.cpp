#include <cmath>

#include "percept/render/scene.hpp"

namespace percept::render {
namespace {

Vec3 value_or(const Curve& curve, double t, const Vec3& fallback) {
  if (curve.empty()) return fallback;
  return curve.at(t).head<3>();
}

}  // namespace

Mat4 Object::model(double t) const {
  return translation(value_or(translate_curve, t, translate)) *
         rotation_euler_degrees(value_or(rotate_curve, t, rotate)) *
         scaling(value_or(scale_curve, t, scale));
}

Vec3 Camera::eye_at(double t) const { return eye.at(t).head<3>(); }

Mat4 Camera::view(double t) const { return look_at(eye_at(t), target.at(t).head<3>(), up); }

Mat4 Camera::projection(double t, double aspect) const {
  return perspective(fov.at(t)(0), aspect, near, far);
}

int Scene::frame_count() const {
  if (still()) return 1;
  return static_cast<int>(std::lround(duration * fps));
}

std::vector<std::string> scene_warnings(const Scene& scene) {
  std::vector<std::string> warnings;
  for (const auto& object : scene.objects) {
    const auto degenerate = object.mesh->degenerate_triangle_count();
    if (degenerate > 0)
      warnings.push_back("object '" + object.name + "' has " + std::to_string(degenerate) +
                         " degenerate triangles; they cover no pixel and keep their ids");
    if (object.mesh->solid == Solid::none) continue;
    for (int frame = 0; frame < scene.frame_count(); ++frame) {
      const double t = scene.frame_time(frame);
      const Vec4 eye = object.model(t).inverse() * scene.camera.eye_at(t).homogeneous();
      if (object.mesh->contains(eye.head<3>().cast<float>())) {
        warnings.push_back("the camera is inside object '" + object.name + "' at frame " +
                           std::to_string(frame) + "; that object shows its inside faces");
        break;
      }
    }
  }
  return warnings;
}

}  // namespace percept::render
