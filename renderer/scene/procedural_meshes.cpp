// Sphere, plane, box, cylinder, lathe and sweep. Seams duplicate their vertices so that UVs stay
// continuous; poles use one triangle per segment (no degenerate quads).
#include <cmath>
#include <numbers>
#include <utility>

#include "percept/render/mesh.hpp"

namespace percept::render {
namespace {

using V3 = Eigen::Vector3f;
using V2 = Eigen::Vector2f;
constexpr double kPi = std::numbers::pi;

// Grid of (columns+1) x (rows+1) vertices → triangles; skips triangles that would repeat a
// pole vertex (rows whose vertices all coincide are flagged in `pole_row`).
void grid_triangles(Mesh& mesh, std::uint32_t base, int columns, int rows,
                    const std::vector<bool>& pole_row) {
  const auto stride = static_cast<std::uint32_t>(columns + 1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const std::uint32_t a =
          base + static_cast<std::uint32_t>(r) * stride + static_cast<std::uint32_t>(c);
      const std::uint32_t b = a + 1, d = a + stride, e = d + 1;
      if (!pole_row[static_cast<std::size_t>(r)])
        mesh.indices.insert(mesh.indices.end(), {a, b, e});
      if (!pole_row[static_cast<std::size_t>(r + 1)])
        mesh.indices.insert(mesh.indices.end(), {a, e, d});
    }
}

// Winds every triangle counter-clockwise about its vertices' mean normal, so that gl_FrontFacing
// agrees with the normals (the G-buffer flips normals of back faces).
Mesh oriented(Mesh mesh) {
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto i = mesh.indices[t], j = mesh.indices[t + 1], k = mesh.indices[t + 2];
    const V3 geometric =
        (mesh.positions[j] - mesh.positions[i]).cross(mesh.positions[k] - mesh.positions[i]);
    if (geometric.dot(mesh.normals[i] + mesh.normals[j] + mesh.normals[k]) < 0)
      std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
  }
  return mesh;
}

}  // namespace

Mesh make_sphere(double radius, int segments, int rings) {
  Mesh mesh;
  for (int r = 0; r <= rings; ++r) {
    const double theta = kPi * r / rings;  // 0 at the top (+y)
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2 * kPi * s / segments;
      const V3 n(static_cast<float>(std::sin(theta) * std::cos(phi)),
                 static_cast<float>(std::cos(theta)),
                 static_cast<float>(-std::sin(theta) * std::sin(phi)));
      mesh.positions.push_back(n * static_cast<float>(radius));
      mesh.normals.push_back(n);
      mesh.uvs.emplace_back(static_cast<float>(s) / static_cast<float>(segments),
                            1.0f - static_cast<float>(r) / static_cast<float>(rings));
    }
  }
  std::vector<bool> pole(static_cast<std::size_t>(rings + 1), false);
  pole.front() = pole.back() = true;
  grid_triangles(mesh, 0, segments, rings, pole);
  mesh.solid = Solid::sphere;
  mesh.solid_size = V3(static_cast<float>(radius), 0, 0);
  return oriented(std::move(mesh));
}

Mesh make_plane(double width, double depth, int subdivisions) {
  Mesh mesh;
  const int n = std::max(1, subdivisions);
  for (int r = 0; r <= n; ++r)
    for (int c = 0; c <= n; ++c) {
      const double u = static_cast<double>(c) / n, v = static_cast<double>(r) / n;
      mesh.positions.emplace_back(static_cast<float>((u - 0.5) * width), 0.0f,
                                  static_cast<float>((v - 0.5) * depth));
      mesh.normals.emplace_back(0, 1, 0);
      mesh.uvs.emplace_back(static_cast<float>(u), static_cast<float>(1 - v));
    }
  grid_triangles(mesh, 0, n, n, std::vector<bool>(static_cast<std::size_t>(n + 1), false));
  return oriented(std::move(mesh));
}

Mesh make_box(const Eigen::Vector3d& size) {
  Mesh mesh;
  const V3 h = (size * 0.5).cast<float>();
  // Each face: normal, and two axes spanning it (u × v = normal).
  const V3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const V3 us[6] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
  for (int f = 0; f < 6; ++f) {
    const V3 n = normals[f], u = us[f], v = n.cross(u);
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (int k = 0; k < 4; ++k) {
      const float a = (k == 1 || k == 2) ? 1.0f : -1.0f, b = (k >= 2) ? 1.0f : -1.0f;
      mesh.positions.push_back((n + a * u + b * v).cwiseProduct(h));
      mesh.normals.push_back(n);
      mesh.uvs.emplace_back(0.5f * (a + 1), 0.5f * (b + 1));
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  mesh.solid = Solid::box;
  mesh.solid_size = h;
  return oriented(std::move(mesh));
}

Mesh make_cylinder(double radius, double height, int segments, bool caps) {
  Mesh mesh;
  const auto hh = static_cast<float>(height / 2);
  for (int r = 0; r <= 1; ++r)
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2 * kPi * s / segments;
      const V3 n(static_cast<float>(std::cos(phi)), 0, static_cast<float>(-std::sin(phi)));
      mesh.positions.push_back(n * static_cast<float>(radius) + V3(0, r ? -hh : hh, 0));
      mesh.normals.push_back(n);
      mesh.uvs.emplace_back(static_cast<float>(s) / static_cast<float>(segments),
                            static_cast<float>(1 - r));
    }
  grid_triangles(mesh, 0, segments, 1, {false, false});
  if (caps)
    for (int top = 0; top <= 1; ++top) {
      const float y = top ? hh : -hh;
      const auto centre = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.emplace_back(0, y, 0);
      mesh.normals.emplace_back(0, top ? 1 : -1, 0);
      mesh.uvs.emplace_back(0.5f, 0.5f);
      for (int s = 0; s <= segments; ++s) {
        const double phi = 2 * kPi * s / segments;
        mesh.positions.emplace_back(static_cast<float>(radius * std::cos(phi)), y,
                                    static_cast<float>(-radius * std::sin(phi)));
        mesh.normals.emplace_back(0, top ? 1 : -1, 0);
        mesh.uvs.emplace_back(static_cast<float>(0.5 + 0.5 * std::cos(phi)),
                              static_cast<float>(0.5 + 0.5 * std::sin(phi)));
      }
      for (int s = 0; s < segments; ++s) {
        const auto a = centre + 1 + static_cast<std::uint32_t>(s);
        if (top)
          mesh.indices.insert(mesh.indices.end(), {centre, a, a + 1});
        else
          mesh.indices.insert(mesh.indices.end(), {centre, a + 1, a});
      }
    }
  mesh.solid = caps ? Solid::cylinder : Solid::none;
  mesh.solid_size = V3(static_cast<float>(radius), hh, static_cast<float>(radius));
  return oriented(std::move(mesh));
}

Mesh make_lathe(const std::vector<Eigen::Vector2d>& profile, int segments) {
  Mesh mesh;
  const std::size_t n = profile.size();
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + (profile[i] - profile[i - 1]).norm();
  // Profile normals: average of the adjacent segments' normals (dy, −dr) in the (r, y) plane.
  std::vector<Eigen::Vector2d> normal2(n, Eigen::Vector2d::Zero());
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d d = profile[i + 1] - profile[i];
    const Eigen::Vector2d segment_normal = Eigen::Vector2d(d.y(), -d.x()).normalized();
    normal2[i] += segment_normal;
    normal2[i + 1] += segment_normal;
  }
  for (int i = 0; i < static_cast<int>(n); ++i) {
    const auto& p = profile[static_cast<std::size_t>(i)];
    Eigen::Vector2d nn = normal2[static_cast<std::size_t>(i)].normalized();
    if (p.x() == 0) nn = Eigen::Vector2d(0, nn.y() >= 0 ? 1 : -1);  // on the axis
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2 * kPi * s / segments;
      const double c = std::cos(phi), sn = -std::sin(phi);
      mesh.positions.emplace_back(static_cast<float>(p.x() * c), static_cast<float>(p.y()),
                                  static_cast<float>(p.x() * sn));
      mesh.normals.emplace_back(static_cast<float>(nn.x() * c), static_cast<float>(nn.y()),
                                static_cast<float>(nn.x() * sn));
      mesh.uvs.emplace_back(static_cast<float>(s) / static_cast<float>(segments),
                            static_cast<float>(arc[static_cast<std::size_t>(i)] / arc.back()));
    }
  }
  std::vector<bool> pole(n);
  for (std::size_t i = 0; i < n; ++i) pole[i] = profile[i].x() == 0;
  grid_triangles(mesh, 0, segments, static_cast<int>(n) - 1, pole);
  return oriented(std::move(mesh));
}

Mesh make_sweep(const std::vector<Eigen::Vector3d>& points, double radius_start, double radius_end,
                int path_samples, int ring_segments) {
  // Uniform Catmull-Rom through the points (ends duplicated), then parallel-transport frames.
  std::vector<Eigen::Vector3d> path;
  const int spans = static_cast<int>(points.size()) - 1;
  for (int k = 0; k <= path_samples; ++k) {
    const double u = static_cast<double>(k) * spans / path_samples;
    const int i = std::min(static_cast<int>(u), spans - 1);
    const double t = u - i;
    auto at = [&](int j) { return points[static_cast<std::size_t>(std::clamp(j, 0, spans))]; };
    const Eigen::Vector3d p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
    path.push_back(0.5 * ((2 * p1) + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t +
                          (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t));
  }
  Mesh mesh;
  Eigen::Vector3d tangent = (path[1] - path[0]).normalized();
  Eigen::Vector3d normal = tangent.unitOrthogonal();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Eigen::Vector3d next_tangent =
        (path[std::min(k + 1, path.size() - 1)] - path[k > 0 ? k - 1 : 0]).normalized();
    // Parallel transport: remove the new tangent's component from the previous normal.
    normal = (normal - next_tangent * normal.dot(next_tangent)).normalized();
    tangent = next_tangent;
    const Eigen::Vector3d binormal = tangent.cross(normal);
    const double v = static_cast<double>(k) / static_cast<double>(path.size() - 1);
    const double radius = radius_start + (radius_end - radius_start) * v;
    for (int s = 0; s <= ring_segments; ++s) {
      const double phi = 2 * kPi * s / ring_segments;
      const Eigen::Vector3d n = std::cos(phi) * normal + std::sin(phi) * binormal;
      mesh.positions.push_back((path[k] + radius * n).cast<float>());
      mesh.normals.push_back(n.cast<float>());
      mesh.uvs.emplace_back(static_cast<float>(v),
                            static_cast<float>(s) / static_cast<float>(ring_segments));
    }
  }
  grid_triangles(mesh, 0, ring_segments, static_cast<int>(path.size()) - 1,
                 std::vector<bool>(path.size(), false));
  return oriented(std::move(mesh));
}

}  // namespace percept::render
