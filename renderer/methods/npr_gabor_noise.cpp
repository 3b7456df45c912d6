#include "methods/npr_gabor_noise.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "percept/render/patterns/random.hpp"

namespace percept::render {
namespace {
constexpr double pi = std::numbers::pi;
}

LodWeights lod_weights(double n) {
  LodWeights lod;
  if (!(n > 0)) return lod;
  if (n < 1) return {1, 0, std::sqrt(n)};
  int e = 0;
  std::frexp(n, &e);  // n = m 2^e, m ∈ [0.5, 1): M = 2^(e−1) exactly, also at powers of two
  const double m = std::ldexp(1.0, e - 1);
  lod.full = static_cast<std::uint64_t>(m);
  lod.count = 2 * lod.full;
  lod.alpha = std::sqrt(std::max(0.0, n / m - 1.0));
  return lod;
}

double NprGaborSettings::density() const {
  const double r = std::sqrt(-std::log(gabor.truncation) / pi) / gabor.bandwidth;
  return gabor.impulses_per_kernel / (pi * r * r);
}

double NprGaborSettings::variance() const {
  const double a = gabor.bandwidth, f = gabor.frequency;
  return density() / 3.0 * gabor.magnitude * gabor.magnitude *
         (1.0 + std::cos(2 * gabor.phase) * std::exp(-2 * pi * f * f / (a * a))) / (4 * a * a);
}

std::vector<TrianglePoint> triangle_points(std::uint64_t seed, std::uint64_t object,
                                           std::uint32_t triangle, std::uint64_t count,
                                           const patterns::GaborParams& g) {
  std::vector<TrianglePoint> points(count);
  patterns::Rng rng(patterns::hash_combine({seed, object, triangle}));
  for (auto& p : points) {
    // Fixed draw order per point: the prefix property.
    const double r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
    p.b1 = r1 * (1 - r2);
    p.b2 = r1 * r2;
    p.weight = rng.uniform(-1.0, 1.0);
    p.omega = g.orientation + g.orientation_spread * rng.uniform(-1.0, 1.0);
  }
  return points;
}

std::vector<SurfacePoint> npr_gabor_points(const Scene& scene, double t,
                                           const NprGaborSettings& settings, std::uint64_t seed) {
  std::vector<SurfacePoint> points;
  const double lambda = settings.density();
  const Mat4 view_projection = scene.camera.projection(t, scene.aspect()) * scene.camera.view(t);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const Mat4 mvp = view_projection * scene.objects[o].model(t);  // composed in double
    const Mesh& mesh = *scene.objects[o].mesh;
    for (std::uint32_t tri = 0; tri < mesh.triangle_count(); ++tri) {
      Vec4 clip[3];
      Eigen::Vector2d w[3];
      bool behind = false;
      for (int v = 0; v < 3; ++v) {
        const auto& q = mesh.positions[mesh.indices[3 * tri + static_cast<std::uint32_t>(v)]];
        clip[v] = mvp * Vec4(q[0], q[1], q[2], 1.0);
        if (clip[v].w() <= 0) behind = true;
        w[v] = Eigen::Vector2d((clip[v].x() / clip[v].w() * 0.5 + 0.5) * scene.width,
                               (clip[v].y() / clip[v].w() * 0.5 + 0.5) * scene.height);
      }
      if (behind) continue;
      const double area =
          0.5 * ((w[1] - w[0]).x() * (w[2] - w[0]).y() - (w[1] - w[0]).y() * (w[2] - w[0]).x());
      if (!(area > 0)) continue;  // back-facing or degenerate: emits nothing
      const LodWeights lod = lod_weights(lambda * area);
      const std::uint64_t count = std::min(lod.count, settings.max_points_per_triangle);
      const auto stream = triangle_points(seed, o, tri, count, settings.gabor);
      for (std::uint64_t k = 0; k < count; ++k) {
        const auto& t = stream[k];
        const double b1 = t.b1, b2 = t.b2, b0 = 1 - b1 - b2;
        // Barycentric in clip space (affine in the object position): exactly on the surface.
        const Vec4 c = b0 * clip[0] + b1 * clip[1] + b2 * clip[2];
        SurfacePoint p;
        p.x = (c.x() / c.w() * 0.5 + 0.5) * scene.width;
        p.y = scene.height - (c.y() / c.w() * 0.5 + 0.5) * scene.height;
        p.depth = c.w();
        p.object = static_cast<std::uint32_t>(o + 1);
        p.triangle = tri;
        p.weight = t.weight * (k < lod.full ? 1.0 : lod.alpha);
        p.cos_omega = std::cos(t.omega);
        p.sin_omega = std::sin(t.omega);
        points.push_back(p);
      }
    }
  }
  return points;
}

std::vector<double> npr_gabor_render(const std::vector<SurfacePoint>& points,
                                     const GBufferImages& gb, const NprGaborSettings& s) {
  const int w = gb.width, h = gb.height;
  std::vector<double> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0.0);
  const auto& g = s.gabor;
  const double a2 = g.bandwidth * g.bandwidth;
  const double radius = std::sqrt(-std::log(g.truncation) / pi) / g.bandwidth;
  const double scale = g.magnitude / std::sqrt(s.variance());
  for (const auto& p : points) {
    const int px = static_cast<int>(std::floor(p.x)), py = static_cast<int>(std::floor(p.y));
    if (px < 0 || py < 0 || px >= w || py >= h) continue;
    // Point visibility: its own pixel shows its object at its depth (or its triangle).
    const auto own = gb.index(px, py);
    if (gb.object_id[own] != p.object) continue;
    if (gb.triangle_id[own] != p.triangle &&
        std::abs(gb.depth[own] - p.depth) > s.depth_tolerance * p.depth)
      continue;
    int x0 = 0, x1 = w - 1, y0 = 0, y1 = h - 1;
    if (!s.reference) {
      x0 = std::max(0, static_cast<int>(std::floor(p.x - radius)));
      x1 = std::min(w - 1, static_cast<int>(std::ceil(p.x + radius)));
      y0 = std::max(0, static_cast<int>(std::floor(p.y - radius)));
      y1 = std::min(h - 1, static_cast<int>(std::ceil(p.y + radius)));
    }
    for (int y = y0; y <= y1; ++y) {
      const double dy = y + 0.5 - p.y;
      for (int x = x0; x <= x1; ++x) {
        const double dx = x + 0.5 - p.x;
        const double r2 = dx * dx + dy * dy;
        if (!s.reference && r2 >= radius * radius) continue;
        const auto i = gb.index(x, y);
        if (gb.object_id[i] == 0) continue;
        if (s.object_test && gb.object_id[i] != p.object) continue;
        if (s.triangle_test && (gb.object_id[i] != p.object || gb.triangle_id[i] != p.triangle))
          continue;
        if (s.depth_test && std::abs(gb.depth[i] - p.depth) > s.depth_tolerance * p.depth) continue;
        out[i] += p.weight * std::exp(-pi * a2 * r2) *
                  std::cos(2 * pi * g.frequency * (dx * p.cos_omega + dy * p.sin_omega) + g.phase);
      }
    }
  }
  for (auto& v : out) v *= scale;
  return out;
}

}  // namespace percept::render
