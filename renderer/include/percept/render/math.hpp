#pragma once
// Transforms in double precision (uploaded as float). Conventions: right-handed world, y up,
// the camera looks down -z in view space; Euler rotations in degrees, applied X then Y then Z.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace percept::render {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

Mat4 translation(const Vec3& t);
Mat4 scaling(const Vec3& s);
// R = Rz * Ry * Rx (degrees).
Mat4 rotation_euler_degrees(const Vec3& degrees);
// World → view; throws RuntimeError when eye == target or up is parallel to the view direction.
Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up);
// View → clip (OpenGL, depth −1..1); clip.w equals the view-space depth −z.
Mat4 perspective(double fovy_degrees, double aspect, double near, double far);

}  // namespace percept::render
