#include <algorithm>
#include <cmath>

#include "percept/render/mesh.hpp"

namespace percept::render {

std::uint32_t Mesh::degenerate_triangle_count() const {
  if (positions.empty()) return 0;
  Eigen::Vector3f lo = positions[0], hi = positions[0];
  for (const auto& p : positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double limit = 1e-12 * static_cast<double>((hi - lo).squaredNorm());
  std::uint32_t count = 0;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Eigen::Vector3d a = positions[indices[t]].cast<double>();
    const Eigen::Vector3d b = positions[indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = positions[indices[t + 2]].cast<double>();
    if (0.5 * (b - a).cross(c - a).norm() <= limit) ++count;
  }
  return count;
}

bool Mesh::contains(const Eigen::Vector3f& p) const {
  switch (solid) {
    case Solid::none:
      return false;
    case Solid::sphere:
      return p.norm() < solid_size.x();
    case Solid::box:
      return (p.cwiseAbs() - solid_size).maxCoeff() < 0;
    case Solid::cylinder:
      return std::hypot(p.x(), p.z()) < solid_size.x() && std::abs(p.y()) < solid_size.y();
  }
  return false;
}

void Mesh::append(const Mesh& other, const std::string& name) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  parts.push_back({name, triangle_count(), other.triangle_count()});
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
  for (auto index : other.indices) indices.push_back(base + index);
  solid = Solid::none;
}

void compute_normals(Mesh& mesh) {
  std::vector<Eigen::Vector3d> sum(mesh.positions.size(), Eigen::Vector3d::Zero());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto i = mesh.indices[t], j = mesh.indices[t + 1], k = mesh.indices[t + 2];
    const Eigen::Vector3d a = mesh.positions[i].cast<double>();
    const Eigen::Vector3d n =
        (mesh.positions[j].cast<double>() - a).cross(mesh.positions[k].cast<double>() - a);
    if (!std::isfinite(n.squaredNorm())) continue;
    sum[i] += n;  // |n| = 2 * area: area weighting
    sum[j] += n;
    sum[k] += n;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t v = 0; v < sum.size(); ++v)
    mesh.normals[v] =
        sum[v].norm() > 0 ? sum[v].normalized().cast<float>() : Eigen::Vector3f(0, 0, 1);
}

}  // namespace percept::render
