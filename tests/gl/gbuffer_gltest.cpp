// G-buffer against analytic references: the depth and normals of a sphere (ray casting), the
// triangle ids (CPU projection of the named triangle contains the pixel), requested-only buffers,
// and the outline width at two resolutions.
#include <cmath>
#include <numbers>

#include "gl_scene_support.hpp"
#include "percept/render/frame_renderer.hpp"

namespace percept::render::test {
namespace {

constexpr int kSegments = 256, kRings = 128;

std::string sphere_scene(int width, int height) {
  return R"({"name": "sphere", "resolution": [)" + std::to_string(width) + ", " +
         std::to_string(height) +
         R"(], "camera": {"eye": [0.3, 0.2, 4], "target": [0, 0, 0], "fov": 40},
    "objects": [{"mesh": {"type": "sphere", "radius": 1, "segments": )" +
         std::to_string(kSegments) + R"(, "rings": )" + std::to_string(kRings) + "}}]}";
}

TEST(GBufferGLTest, SphereDepthMatchesRayCasting) {
  gl_context();
  const auto scene = scene_from(sphere_scene(128, 96));
  FrameRenderer renderer(scene, {Buffer::depth, Buffer::normal, Buffer::object_id});
  renderer.render_gbuffer(0);
  const auto g = renderer.read_gbuffer(renderer.buffers());
  const Mat4 view = scene.camera.view(0), projection = scene.camera.projection(0, scene.aspect());
  const Mat4 inverse = (projection * view).inverse();
  const Vec3 eye = scene.camera.eye_at(0);
  const Vec3 forward = (Vec3::Zero() - eye).normalized();
  // Largest gap between the tessellated and the true sphere (a quad's centre): r(1 − cos a cos b).
  const double sag =
      1 - std::cos(std::numbers::pi / kSegments) * std::cos(std::numbers::pi / (2 * kRings));
  std::size_t hits = 0;
  double sum = 0, worst_ratio = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const double nx = (x + 0.5) / g.width * 2 - 1, ny = 1 - (y + 0.5) / g.height * 2;
      const Vec4 far = inverse * Vec4(nx, ny, 1, 1);
      const Vec3 dir = (far.head<3>() / far.w() - eye).normalized();
      // |eye + s dir| = 1
      const double b = eye.dot(dir), c = eye.squaredNorm() - 1, disc = b * b - c;
      const auto i = g.index(x, y);
      if (disc <= 0) {
        // Outside the true sphere: so is the inscribed mesh.
        EXPECT_EQ(g.object_id[i], 0u) << x << "," << y;
        continue;
      }
      const double s = -b - std::sqrt(disc);
      const Vec3 hit = eye + s * dir;
      const double cos_incidence = -dir.dot(hit);
      if (cos_incidence < 0.3) continue;  // grazing pixels: the silhouette of a polygon
      ASSERT_EQ(g.object_id[i], 1u) << x << "," << y;
      const double depth = s * dir.dot(forward);
      const double error = g.depth[i] - depth;
      // The mesh lies inside the sphere: depth is never shorter (beyond float rounding), and the
      // excess is at most sag / cos(incidence) along the ray.
      EXPECT_GT(error, -1e-5);
      worst_ratio = std::max(worst_ratio, error / (sag / cos_incidence * dir.dot(forward)));
      sum += error * error;
      const Vec3 n(g.normal[3 * i], g.normal[3 * i + 1], g.normal[3 * i + 2]);
      EXPECT_NEAR(n.norm(), 1.0, 2e-3);  // half floats
      EXPECT_GT(n.normalized().dot(hit), 0.99999) << x << "," << y;
      ++hits;
    }
  std::printf("sphere depth: RMS %.2e over %zu pixels, worst %.3f of the tessellation bound\n",
              std::sqrt(sum / static_cast<double>(hits)), hits, worst_ratio);
  EXPECT_GT(hits, 2000u);
  EXPECT_LE(worst_ratio, 1.0 + 1e-3);
}

TEST(GBufferGLTest, TriangleIdsRoundTrip) {
  gl_context();
  const auto scene = scene_from(R"({"name": "ids", "resolution": [160, 120],
    "camera": {"eye": [1.5, 1.6, 3.0], "target": [0, 0.5, 0], "fov": 35},
    "objects": [{"mesh": {"type": "pitcher", "detail": 2}, "rotate": [0, 40, 0]},
                {"mesh": {"type": "box", "size": [0.5, 0.3, 0.4]}, "translate": [0.9, 0.15, 0.4]}]})");
  const BufferSet wanted = {Buffer::object_id, Buffer::triangle_id, Buffer::object_position};
  FrameRenderer renderer(scene, wanted);
  renderer.render_gbuffer(0);
  const auto g = renderer.read_gbuffer(wanted);
  std::size_t covered = 0, contained = 0;
  std::vector<bool> seen(scene.objects[0].mesh->triangle_count(), false);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const auto i = g.index(x, y);
      if (g.object_id[i] == 0) {
        EXPECT_EQ(g.triangle_id[i], 0xFFFFFFFFu);
        continue;
      }
      ASSERT_LE(g.object_id[i], 2u);
      const auto& object = scene.objects[g.object_id[i] - 1];
      const auto& mesh = *object.mesh;
      const auto tri = g.triangle_id[i];
      ASSERT_LT(tri, mesh.triangle_count());
      if (g.object_id[i] == 1) seen[tri] = true;
      // The named triangle, projected on the CPU, contains the pixel centre (barycentric
      // coordinates >= −1e-3 pixel-relative slack for the rasterizer's fixed point).
      Projected v[3];
      for (int k = 0; k < 3; ++k)
        v[k] = project(
            scene, 0, object.model(0),
            mesh.positions[mesh.indices[3 * tri + static_cast<unsigned>(k)]].cast<double>());
      const double px = x + 0.5, py = y + 0.5;
      const double area =
          (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
      const double l0 = ((v[1].x - px) * (v[2].y - py) - (v[2].x - px) * (v[1].y - py)) / area;
      const double l1 = ((v[2].x - px) * (v[0].y - py) - (v[0].x - px) * (v[2].y - py)) / area;
      const double l2 = 1 - l0 - l1;
      const double slack = 0.02 / std::sqrt(std::abs(area));
      ++covered;
      contained += l0 >= -slack && l1 >= -slack && l2 >= -slack;
      // And the object position lies in that triangle's plane.
      const Eigen::Vector3f a = mesh.positions[mesh.indices[3 * tri]];
      const Eigen::Vector3f n = (mesh.positions[mesh.indices[3 * tri + 1]] - a)
                                    .cross(mesh.positions[mesh.indices[3 * tri + 2]] - a)
                                    .normalized();
      const Eigen::Vector3f p(g.object_position[3 * i], g.object_position[3 * i + 1],
                              g.object_position[3 * i + 2]);
      EXPECT_LT(std::abs(n.dot(p - a)), 1e-4) << "pixel " << x << "," << y << " triangle " << tri;
    }
  EXPECT_GT(covered, 3000u);
  EXPECT_EQ(contained, covered);
  std::size_t distinct = 0;
  for (bool s : seen) distinct += s;
  EXPECT_GT(distinct, 500u);
}

TEST(GBufferGLTest, OnlyRequestedBuffersAreComputed) {
  gl_context();
  const auto scene = scene_from(sphere_scene(32, 24));
  FrameRenderer renderer(scene, {Buffer::uv});
  renderer.render_gbuffer(0);
  EXPECT_EQ(renderer.buffers(), BufferSet({Buffer::uv}));
  BufferSet all;
  for (std::uint32_t b = 0; b < static_cast<std::uint32_t>(Buffer::count); ++b)
    all.add(static_cast<Buffer>(b));
  const auto g = renderer.read_gbuffer(all);
  EXPECT_EQ(g.uv.size(), 32u * 24u * 2u);
  EXPECT_TRUE(g.depth.empty());
  EXPECT_TRUE(g.normal.empty());
  EXPECT_TRUE(g.object_id.empty());
  EXPECT_TRUE(g.motion_next.empty());
}

// Ink across a vertical silhouette, per row, in pixels.
double ink_width(int width, int height, double outline_width) {
  const auto scene =
      scene_from(R"({"name": "ink", "resolution": [)" + std::to_string(width) + ", " +
                 std::to_string(height) + R"(], "lighting": {"enabled": false},
    "outlines": {"width": )" +
                 std::to_string(outline_width) + R"(},
    "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fov": 30},
    "objects": [{"mesh": {"type": "box", "size": [1.3, 1.3, 0.2]}, "translate": [-0.5, 0, 0]}]})");
  FrameRenderer renderer(scene);
  renderer.render(0);
  const auto image = renderer.read_color(0);
  double ink = 0;
  int rows = 0;
  for (int y = height / 2 - 2; y <= height / 2 + 2; ++y, ++rows)
    for (int x = width / 2 - width / 8; x < width; ++x)
      ink += 1 - image.data8[4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                  static_cast<std::size_t>(x))] /
                     255.0;
  return ink / rows;
}

TEST(GBufferGLTest, OutlineWidthIsInPixelsAtAnyResolution) {
  gl_context();
  for (double w : {1.0, 2.0, 3.5}) {
    const double small = ink_width(160, 120, w), large = ink_width(480, 360, w);
    std::printf("outline width %.1f: ink %.3f px at 160x120, %.3f px at 480x360\n", w, small,
                large);
    EXPECT_NEAR(small, w, 0.1);
    EXPECT_NEAR(large, w, 0.1);
  }
}

}  // namespace
}  // namespace percept::render::test
