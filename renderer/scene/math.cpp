#include "percept/render/math.hpp"

#include <cmath>
#include <numbers>

#include "percept/core/errors.hpp"

namespace percept::render {

Mat4 translation(const Vec3& t) {
  Mat4 m = Mat4::Identity();
  m.block<3, 1>(0, 3) = t;
  return m;
}

Mat4 scaling(const Vec3& s) {
  Mat4 m = Mat4::Identity();
  m(0, 0) = s.x();
  m(1, 1) = s.y();
  m(2, 2) = s.z();
  return m;
}

Mat4 rotation_euler_degrees(const Vec3& degrees) {
  const Vec3 r = degrees * (std::numbers::pi / 180.0);
  const Mat3 rotation =
      (Eigen::AngleAxisd(r.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(r.y(), Vec3::UnitY()) *
       Eigen::AngleAxisd(r.x(), Vec3::UnitX()))
          .toRotationMatrix();
  Mat4 m = Mat4::Identity();
  m.block<3, 3>(0, 0) = rotation;
  return m;
}

Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 forward = target - eye;
  if (forward.norm() < 1e-12) throw RuntimeError("camera eye and target coincide");
  const Vec3 f = forward.normalized();
  const Vec3 side = f.cross(up);
  if (side.norm() < 1e-9 * up.norm() || up.norm() == 0)
    throw RuntimeError("camera up vector is parallel to the viewing direction");
  const Vec3 s = side.normalized();
  const Vec3 u = s.cross(f);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Mat4 perspective(double fovy_degrees, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fovy_degrees * std::numbers::pi / 360.0);
  Mat4 m = Mat4::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0 * far * near / (near - far);
  m(3, 2) = -1.0;
  return m;
}

}  // namespace percept::render
