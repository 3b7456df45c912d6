// Motion vectors against an independent CPU reprojection, and warping frame t+1 into t with them
// (object ids and object-space positions), for rigid translation, rotation and zoom; the masks
// at the pitcher's handle and spout.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "gl_scene_support.hpp"
#include "percept/core/errors.hpp"
#include "percept/render/frame_renderer.hpp"

namespace percept::render::test {
namespace {

const BufferSet kBuffers = {Buffer::object_id,  Buffer::triangle_id, Buffer::object_position,
                            Buffer::depth,      Buffer::normal,      Buffer::motion_prev,
                            Buffer::motion_next};

std::string scene_json(const std::string& camera, const std::string& animation,
                       const std::string& mesh = R"({"type": "pitcher"})") {
  return R"({"name": "motion", "resolution": [320, 240], "fps": 25, "duration": 2, "loop": true,
    "camera": )" +
         camera + R"(, "objects": [{"name": "pitcher", "mesh": )" + mesh +
         R"(, "rotate": [0, 30, 0])" + animation + "}]}";
}

const std::string kStaticCamera = R"({"eye": [0, 0.7, 3.2], "target": [0, 0.5, 0], "fov": 35})";

struct Errors {
  double reprojection_rms = 0, warp_rms = 0;
  std::size_t reprojected = 0, warped = 0, id_mismatches = 0, visible = 0, occluded = 0;
  std::size_t occluded_consistent = 0;  // masked pixels whose landing point shows another surface
};

double bilinear(const std::vector<float>& buffer, int channels, int channel, int w, double x,
                double y) {
  const double fx = x - 0.5, fy = y - 0.5;
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const double ax = fx - x0, ay = fy - y0;
  auto at = [&](int xx, int yy) {
    return static_cast<double>(buffer[(static_cast<std::size_t>(yy) * static_cast<std::size_t>(w) +
                                       static_cast<std::size_t>(xx)) *
                                          static_cast<std::size_t>(channels) +
                                      static_cast<std::size_t>(channel)]);
  };
  return (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x0 + 1, y0)) +
         ay * ((1 - ax) * at(x0, y0 + 1) + ax * at(x0 + 1, y0 + 1));
}

// Frame t's next-frame vectors against frame t+1's buffers.
Errors measure(const Scene& scene, int frame) {
  FrameRenderer renderer(scene, kBuffers);
  const double t0 = scene.frame_time(frame), t1 = scene.frame_time(frame + 1);
  renderer.render_gbuffer(t0);
  const auto a = renderer.read_gbuffer(kBuffers);
  renderer.render_gbuffer(t1);
  const auto b = renderer.read_gbuffer(kBuffers);
  const int w = a.width, h = a.height;
  Errors e;
  double reprojection = 0, warp = 0;
  const Mat4 model1 = scene.objects[0].model(t1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto i = a.index(x, y);
      if (a.object_id[i] == 0) continue;
      const Vec3 p(a.object_position[3 * i], a.object_position[3 * i + 1],
                   a.object_position[3 * i + 2]);
      const double mx = a.motion_next[3 * i], my = a.motion_next[3 * i + 1];
      const bool visible = a.motion_next[3 * i + 2] > 0.5;
      const double qx = x + 0.5 + mx, qy = y + 0.5 + my;
      // 1. Exactness: the CPU projection of the same object point at t+1.
      const auto ref = project(scene, t1, model1, p);
      reprojection += (qx - ref.x) * (qx - ref.x) + (qy - ref.y) * (qy - ref.y);
      ++e.reprojected;
      if (qx < 2 || qy < 2 || qx > w - 3 || qy > h - 3) continue;
      const int nx = static_cast<int>(qx), ny = static_cast<int>(qy);
      const auto j = b.index(nx, ny);
      const Vec3 there(b.object_position[3 * j], b.object_position[3 * j + 1],
                       b.object_position[3 * j + 2]);
      if (!visible) {
        ++e.occluded;
        // Occluded: frame t+1 shows another object or a point far from p (> 3 pixel footprints).
        const double footprint = a.depth[i] * 2 * std::tan(35.0 * std::numbers::pi / 360) / h;
        if (b.object_id[j] != a.object_id[i] || (there - p).norm() > 3 * footprint)
          ++e.occluded_consistent;
        continue;
      }
      ++e.visible;
      // The landing point lies on the object: so does one of the 2x2 texel centres around it
      // (the nearest texel alone may be across a silhouette).
      const int bx = static_cast<int>(std::floor(qx - 0.5)),
                by = static_cast<int>(std::floor(qy - 0.5));
      bool same = false;
      for (int k = 0; k < 4; ++k)
        same = same || b.object_id[b.index(bx + (k & 1), by + (k >> 1))] == a.object_id[i];
      if (!same) ++e.id_mismatches;
      // 2. Warp: object position of frame t+1 at the landing point, in pixels through the local
      // Jacobian; only where the texels around q (and those the differences reach) lie in the
      // plane of the landing triangle: there the object position is a projective map of the
      // image, which bilinear sampling follows closely; across an edge it would measure the
      // mesh's kink, not the vectors.
      if (b.object_id[j] != a.object_id[i]) continue;
      const auto& mesh = *scene.objects[0].mesh;
      const auto triangle = b.triangle_id[j];
      const Vec3 v0 = mesh.positions[mesh.indices[3 * triangle]].cast<double>();
      const Vec3 plane =
          (mesh.positions[mesh.indices[3 * triangle + 1]].cast<double>() - v0)
              .cross(mesh.positions[mesh.indices[3 * triangle + 2]].cast<double>() - v0)
              .normalized();
      bool planar = true;
      for (int yy = ny - 2; yy <= ny + 2 && planar; ++yy)
        for (int xx = nx - 2; xx <= nx + 2 && planar; ++xx) {
          const auto k = b.index(xx, yy);
          const Vec3 q(b.object_position[3 * k], b.object_position[3 * k + 1],
                       b.object_position[3 * k + 2]);
          planar = b.object_id[k] == a.object_id[i] && std::abs(plane.dot(q - v0)) < 1e-5;
        }
      if (!planar) continue;
      Eigen::Matrix<double, 3, 2> jacobian;
      Vec3 sampled;
      for (int c = 0; c < 3; ++c) {
        sampled[c] = bilinear(b.object_position, 3, c, w, qx, qy);
        jacobian(c, 0) = (bilinear(b.object_position, 3, c, w, qx + 0.5, qy) -
                          bilinear(b.object_position, 3, c, w, qx - 0.5, qy));
        jacobian(c, 1) = (bilinear(b.object_position, 3, c, w, qx, qy + 0.5) -
                          bilinear(b.object_position, 3, c, w, qx, qy - 0.5));
      }
      const Eigen::Vector2d offset = jacobian.colPivHouseholderQr().solve(sampled - p);
      warp += offset.squaredNorm();
      ++e.warped;
    }
  e.reprojection_rms = std::sqrt(reprojection / static_cast<double>(e.reprojected));
  e.warp_rms = std::sqrt(warp / static_cast<double>(e.warped));
  return e;
}

void expect_exact(const Errors& e, const char* motion) {
  SCOPED_TRACE(motion);
  ::testing::Test::RecordProperty(std::string(motion) + "_reprojection_rms_px",
                                  std::to_string(e.reprojection_rms));
  ::testing::Test::RecordProperty(std::string(motion) + "_warp_rms_px", std::to_string(e.warp_rms));
  std::printf(
      "%s: reprojection RMS %.2e px over %zu px, warp RMS %.2e px over %zu px, %zu occluded\n",
      motion, e.reprojection_rms, e.reprojected, e.warp_rms, e.warped, e.occluded);
  EXPECT_GT(e.reprojected, 6000u);
  EXPECT_GT(e.warped, 1000u);
  EXPECT_LT(e.reprojection_rms, 0.01);
  EXPECT_LT(e.warp_rms, 0.01);
  // Nearest-pixel ids may differ only next to silhouettes.
  EXPECT_LT(static_cast<double>(e.id_mismatches), 0.01 * static_cast<double>(e.visible));
}

TEST(MotionVectorsGLTest, RigidTranslationIsExact) {
  gl_context();
  const auto scene =
      scene_from(scene_json(kStaticCamera, R"(, "animation": {"interpolation": "smooth", "keys": [
      {"time": 0, "translate": [-0.5, 0, 0]}, {"time": 1, "translate": [0.5, 0.1, -0.3]},
      {"time": 2, "translate": [-0.5, 0, 0]}]})"));
  expect_exact(measure(scene, 7), "translation");
}

TEST(MotionVectorsGLTest, RigidRotationIsExact) {
  gl_context();
  const auto scene =
      scene_from(scene_json(kStaticCamera, R"(, "animation": {"interpolation": "linear", "keys": [
      {"time": 0, "rotate": [0, 0, 0]}, {"time": 2, "rotate": [0, 360, 0]}]})"));
  expect_exact(measure(scene, 5), "rotation");
}

TEST(MotionVectorsGLTest, CameraZoomIsExact) {
  gl_context();
  const auto scene = scene_from(scene_json(R"({"fov": 35, "keys": [
      {"time": 0, "eye": [0.6, 0.8, 4.0], "target": [0, 0.5, 0]},
      {"time": 1, "eye": [0.3, 0.6, 2.0], "target": [0, 0.5, 0]},
      {"time": 2, "eye": [0.6, 0.8, 4.0], "target": [0, 0.5, 0]}]})",
                                           ""));
  expect_exact(measure(scene, 12), "zoom");
}

TEST(MotionVectorsGLTest, PreviousFrameVectorsInvertNextFrameVectors) {
  gl_context();
  const auto scene =
      scene_from(scene_json(kStaticCamera, R"(, "animation": {"interpolation": "linear", "keys": [
      {"time": 0, "rotate": [0, 0, 0]}, {"time": 2, "rotate": [0, 360, 0]}]})"));
  FrameRenderer renderer(scene, kBuffers);
  renderer.render_gbuffer(scene.frame_time(4));
  const auto a = renderer.read_gbuffer(kBuffers);
  // Rotation at constant speed: the previous-frame vector of the same point is its next-frame
  // vector mirrored by the rotation, so compare with the CPU projection at t − dt.
  double sum = 0;
  std::size_t n = 0;
  const Mat4 model = scene.objects[0].model(scene.frame_time(3));
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto i = a.index(x, y);
      if (a.object_id[i] == 0) continue;
      const Vec3 p(a.object_position[3 * i], a.object_position[3 * i + 1],
                   a.object_position[3 * i + 2]);
      const auto ref = project(scene, scene.frame_time(3), model, p);
      const double dx = x + 0.5 + a.motion_prev[3 * i] - ref.x,
                   dy = y + 0.5 + a.motion_prev[3 * i + 1] - ref.y;
      sum += dx * dx + dy * dy;
      ++n;
    }
  EXPECT_GT(n, 6000u);
  EXPECT_LT(std::sqrt(sum / static_cast<double>(n)), 0.01);
}

TEST(MotionVectorsGLTest, MasksAreRightAtTheHandleAndSpout) {
  gl_context();
  // Turning 12 degrees per frame: the handle sweeps across the body and hides parts of it.
  const auto scene =
      scene_from(scene_json(kStaticCamera, R"(, "animation": {"interpolation": "linear", "keys": [
      {"time": 0, "rotate": [0, 0, 0]}, {"time": 2, "rotate": [0, 720, 0]}]})"));
  const auto& parts = scene.objects[0].mesh->parts;
  ASSERT_EQ(parts.size(), 3u);
  std::size_t body_hidden_total = 0, spout_or_handle_hidden = 0;
  for (int frame : {2, 6, 10}) {
    const auto e = measure(scene, frame);
    SCOPED_TRACE(frame);
    // Visible pixels land on the same surface; masked ones land where another surface is seen.
    EXPECT_LT(static_cast<double>(e.id_mismatches), 0.01 * static_cast<double>(e.visible));
    EXPECT_GT(e.occluded, 0u);
    EXPECT_GE(static_cast<double>(e.occluded_consistent), 0.9 * static_cast<double>(e.occluded));
    FrameRenderer renderer(scene, kBuffers);
    renderer.render_gbuffer(scene.frame_time(frame));
    const auto a = renderer.read_gbuffer(kBuffers);
    for (std::size_t i = 0; i < a.object_id.size(); ++i) {
      if (a.object_id[i] == 0 || a.motion_next[3 * i + 2] > 0.5) continue;
      const auto tri = a.triangle_id[i];
      const bool body = tri < parts[0].triangle_count;
      body_hidden_total += body;
      spout_or_handle_hidden += !body;
    }
  }
  // The body is hidden behind the handle and spout, and both of them turn away behind the body.
  EXPECT_GT(body_hidden_total, 20u);
  EXPECT_GT(spout_or_handle_hidden, 20u);
}

TEST(MotionVectorsGLTest, StaticSceneHasZeroMotionAndFullVisibility) {
  gl_context();
  const auto scene = scene_from(scene_json(kStaticCamera, ""));
  FrameRenderer renderer(scene, kBuffers);
  renderer.render_gbuffer(scene.frame_time(3));
  const auto a = renderer.read_gbuffer(kBuffers);
  std::size_t covered = 0, visible = 0;
  double largest = 0;
  for (std::size_t i = 0; i < a.object_id.size(); ++i) {
    if (a.object_id[i] == 0) continue;
    ++covered;
    visible += a.motion_next[3 * i + 2] > 0.5 && a.motion_prev[3 * i + 2] > 0.5;
    largest = std::max({largest, std::abs(static_cast<double>(a.motion_next[3 * i])),
                        std::abs(static_cast<double>(a.motion_next[3 * i + 1]))});
  }
  EXPECT_LT(largest, 1e-3);
  EXPECT_EQ(visible, covered);
}

TEST(MotionVectorsGLTest, StillsComputeNoMotion) {
  gl_context();
  const auto still =
      scene_from(R"({"name": "still", "resolution": [32, 24], "camera": {"eye": [0, 0, 3],
    "target": [0, 0, 0]}, "objects": [{"mesh": {"type": "sphere"}}]})");
  EXPECT_THROW(FrameRenderer(still, {Buffer::motion_next}), RuntimeError);
  FrameRenderer renderer(still, {Buffer::depth});
  EXPECT_FALSE(renderer.buffers().has_motion());
}

}  // namespace
}  // namespace percept::render::test
