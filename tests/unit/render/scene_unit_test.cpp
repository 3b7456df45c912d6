// Scene data without a GL context: curves, meshes, OBJ loading, the scene reader's refusals,
// frame lists, hashes.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "percept/core/config.hpp"
#include "percept/core/errors.hpp"
#include "percept/render/animation.hpp"
#include "percept/render/mesh.hpp"
#include "percept/render/render.hpp"
#include "percept/render/scene.hpp"

namespace percept::render {
namespace {

Eigen::VectorXd v1(double x) { return Eigen::VectorXd::Constant(1, x); }

TEST(CurveTest, LinearInterpolatesAndClamps) {
  Curve c({0.0, 2.0}, {v1(1), v1(5)}, Interpolation::linear, false, 0);
  EXPECT_DOUBLE_EQ(c.at(1.0)(0), 3.0);
  EXPECT_DOUBLE_EQ(c.at(-1.0)(0), 1.0);
  EXPECT_DOUBLE_EQ(c.at(9.0)(0), 5.0);
}

TEST(CurveTest, SmoothPassesThroughKeysWithContinuousSlope) {
  Curve c({0.0, 1.0, 3.0, 4.0}, {v1(0), v1(2), v1(1), v1(3)}, Interpolation::smooth, false, 0);
  EXPECT_NEAR(c.at(1.0)(0), 2.0, 1e-12);
  EXPECT_NEAR(c.at(3.0)(0), 1.0, 1e-12);
  const double h = 1e-6;
  for (double t : {1.0, 3.0}) {
    const double left = (c.at(t)(0) - c.at(t - h)(0)) / h,
                 right = (c.at(t + h)(0) - c.at(t)(0)) / h;
    EXPECT_NEAR(left, right, 1e-4) << t;
  }
  // The tangent at key 1 is the finite difference over its neighbours: (1 − 0) / (3 − 0).
  EXPECT_NEAR((c.at(1 + h)(0) - c.at(1 - h)(0)) / (2 * h), 1.0 / 3.0, 1e-5);
}

TEST(CurveTest, LoopContinuesAFullTurnSeamlessly) {
  Curve c({0.0, 4.0}, {v1(0), v1(360)}, Interpolation::linear, true, 4.0);
  EXPECT_NEAR(c.at(5.0)(0), 450.0, 1e-9);
  EXPECT_NEAR(c.at(-1.0)(0), -90.0, 1e-9);
  // Smooth looping: value and slope match across the seam.
  Curve s({0.0, 1.0, 2.0}, {v1(0), v1(1), v1(0)}, Interpolation::smooth, true, 2.0);
  const double h = 1e-6;
  EXPECT_NEAR(s.at(2.0 - h)(0), s.at(h)(0), 1e-5);
  EXPECT_NEAR((s.at(2.0)(0) - s.at(2.0 - h)(0)) / h, (s.at(h)(0) - s.at(0)(0)) / h, 1e-4);
}

void expect_consistent(const Mesh& mesh, const char* name) {
  SCOPED_TRACE(name);
  ASSERT_EQ(mesh.positions.size(), mesh.normals.size());
  ASSERT_EQ(mesh.positions.size(), mesh.uvs.size());
  ASSERT_GT(mesh.triangle_count(), 0u);
  std::size_t against = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k)
      ASSERT_LT(mesh.indices[t + static_cast<std::size_t>(k)], mesh.positions.size());
    const auto& a = mesh.positions[mesh.indices[t]];
    const Eigen::Vector3f g =
        (mesh.positions[mesh.indices[t + 1]] - a).cross(mesh.positions[mesh.indices[t + 2]] - a);
    const Eigen::Vector3f n = mesh.normals[mesh.indices[t]] + mesh.normals[mesh.indices[t + 1]] +
                              mesh.normals[mesh.indices[t + 2]];
    against += g.dot(n) < 0;
  }
  // Winding follows the normals (gl_FrontFacing flips back-face normals in the G-buffer).
  EXPECT_EQ(against, 0u);
  EXPECT_EQ(mesh.degenerate_triangle_count(), 0u);
  for (const auto& n : mesh.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
}

TEST(MeshTest, ProceduralMeshesAreWellFormed) {
  expect_consistent(make_sphere(1, 16, 8), "sphere");
  expect_consistent(make_plane(2, 3, 4), "plane");
  expect_consistent(make_box({1, 2, 3}), "box");
  expect_consistent(make_cylinder(0.5, 2, 12, true), "cylinder");
  expect_consistent(make_lathe({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 12), "lathe");
  expect_consistent(make_pitcher(1), "pitcher");
  const auto sphere = make_sphere(2, 32, 16);
  for (const auto& p : sphere.positions) EXPECT_NEAR(p.norm(), 2.0f, 1e-5f);
  EXPECT_EQ(sphere.triangle_count(), 2u * 32u * 16u - 2u * 32u);  // poles: one triangle each
}

TEST(MeshTest, PitcherHasBodySpoutAndHandle) {
  const auto pitcher = make_pitcher(1);
  ASSERT_EQ(pitcher.parts.size(), 3u);
  EXPECT_EQ(pitcher.parts[0].name, "body");
  EXPECT_EQ(pitcher.parts[1].name, "spout");
  EXPECT_EQ(pitcher.parts[2].name, "handle");
  std::uint32_t total = 0;
  for (const auto& part : pitcher.parts) total += part.triangle_count;
  EXPECT_EQ(total, pitcher.triangle_count());
  // Spout on +x, handle on −x, height one unit standing on y = 0.
  float spout_x = -1, handle_x = 1, top = 0;
  for (std::uint32_t t = pitcher.parts[1].first_triangle;
       t < pitcher.parts[1].first_triangle + pitcher.parts[1].triangle_count; ++t)
    spout_x = std::max(spout_x, pitcher.positions[pitcher.indices[3 * t]].x());
  for (std::uint32_t t = pitcher.parts[2].first_triangle;
       t < pitcher.parts[2].first_triangle + pitcher.parts[2].triangle_count; ++t)
    handle_x = std::min(handle_x, pitcher.positions[pitcher.indices[3 * t]].x());
  for (std::uint32_t t = 0; t < pitcher.parts[0].triangle_count; ++t)
    top = std::max(top, pitcher.positions[pitcher.indices[3 * t]].y());
  EXPECT_GT(spout_x, 0.5f);
  EXPECT_LT(handle_x, -0.6f);
  EXPECT_NEAR(top, 1.0f, 1e-6f);
}

TEST(MeshTest, SolidsKnowTheirInside) {
  EXPECT_TRUE(make_sphere(1, 8, 4).contains({0.5f, 0, 0}));
  EXPECT_FALSE(make_sphere(1, 8, 4).contains({1.5f, 0, 0}));
  EXPECT_TRUE(make_box({2, 2, 2}).contains({0.9f, -0.9f, 0.9f}));
  EXPECT_FALSE(make_plane(2, 2, 1).contains({0, 0, 0}));
}

class ObjTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("percept-obj-" + std::to_string(std::random_device()()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& text) {
    const auto file = dir_ / "mesh.obj";
    std::ofstream(file) << text;
    return file;
  }
  std::string error(const std::string& text) {
    try {
      load_obj(write(text));
    } catch (const RuntimeError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(ObjTest, LoadsAndTriangulates) {
  const auto mesh =
      load_obj(write("# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1 4/1\n"));
  EXPECT_EQ(mesh.triangle_count(), 2u);
  EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
  EXPECT_NEAR(mesh.normals[0].z(), 1.0f, 1e-6f);
}

TEST_F(ObjTest, MalformedFilesNameTheFileAndLine) {
  EXPECT_NE(error("v 0 0 0\nv 1 0\n").find("mesh.obj:2: 'v' needs 3 numbers"), std::string::npos)
      << error("v 0 0 0\nv 1 0\n");
  EXPECT_NE(error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").find("mesh.obj:4:"), std::string::npos);
  EXPECT_NE(error("v 0 0 x\n").find("mesh.obj:1: 'x' is not a finite number"), std::string::npos);
  EXPECT_NE(
      error("v 0 0 0\nv 1 0 0\nf 1 2\n").find("mesh.obj:3: a face needs at least three corners"),
      std::string::npos);
  EXPECT_NE(error("v 0 0 0\n").find("has no faces"), std::string::npos);
  EXPECT_NE(error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n").find("mesh.obj:4:"),
            std::string::npos);
  try {
    load_obj(dir_ / "absent.obj");
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.obj does not exist"), std::string::npos);
  }
}

Scene parse(const std::string& json) {
  return parse_scene(config::Document::parse(json, "s.json"), ".");
}

std::string parse_error(const std::string& json) {
  try {
    parse(json);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const std::string kHead =
    R"({"name": "t", "resolution": [64, 48], "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, )";

TEST(SceneConfigTest, ReadsDefaultsAndFrames) {
  const auto still = parse(kHead + R"("objects": [{"mesh": {"type": "sphere"}}]})");
  EXPECT_TRUE(still.still());
  EXPECT_EQ(still.frame_count(), 1);
  ASSERT_EQ(still.methods.size(), 1u);
  EXPECT_EQ(still.methods[0].name, "plain");
  const auto video =
      parse(kHead + R"("fps": 30, "duration": 2, "loop": true, "objects": [{"mesh": {"type": "box"},
    "animation": {"keys": [{"time": 0, "rotate": [0, 0, 0]}, {"time": 2, "rotate": [0, 90, 0]}]}}]})");
  EXPECT_EQ(video.frame_count(), 60);
  EXPECT_TRUE(video.objects[0].animated());
  // Looping: frame 60 would be frame 0 again (up to the full turn's drift, here 90°).
  const Mat4 a = video.objects[0].model(0), b = video.objects[0].model(video.frame_time(60));
  EXPECT_NEAR((b.block<3, 3>(0, 0) * a.block<3, 3>(0, 0).transpose() -
               rotation_euler_degrees({0, 90, 0}).block<3, 3>(0, 0))
                  .norm(),
              0, 1e-9);
}

TEST(SceneConfigTest, RefusalsNameTheJsonPath) {
  struct Case {
    std::string json, expected;
  };
  const Case cases[] = {
      {kHead + R"("objects": []})", "/objects"},
      {kHead + R"("objects": [{"mesh": {"type": "sphere", "segments": 2}}]})",
       "/objects/0/mesh/segments"},
      {kHead + R"("objects": [{"mesh": {"type": "sphere"}, "scale": 0}]})", "/objects/0/scale"},
      {kHead + R"("objects": [{"mesh": {"type": "sphere"}, "color": [2, 0, 0]}]})",
       "/objects/0/color"},
      {kHead + R"("objects": [{"mesh": {"type": "lathe", "profile": [[0, 0], [0, 0]]}}]})",
       "/objects/0/mesh/profile"},
      {kHead + R"("duration": 2, "loop": true, "objects": [{"mesh": {"type": "box"},
        "animation": {"keys": [{"time": 0.5, "rotate": [0, 0, 0]}, {"time": 2, "rotate": [0, 90, 0]}]}}]})",
       "/objects/0/animation/keys"},
      {kHead + R"("duration": 2, "objects": [{"mesh": {"type": "box"},
        "animation": {"keys": [{"time": 3, "rotate": [0, 0, 0]}]}}]})",
       "/objects/0/animation/keys/0/time"},
      {kHead +
           R"("duration": 1, "objects": [{"mesh": {"type": "box"}, "animation": {"keys": []}}]})",
       "/objects/0/animation/keys"},
      {kHead + R"("loop": true, "objects": [{"mesh": {"type": "box"}}]})", "/loop"},
      {kHead + R"("fps": 0, "objects": [{"mesh": {"type": "box"}}]})", "/fps"},
      {kHead + R"("objects": [{"mesh": {"type": "box"}}], "output": {"png_bits": 12}})",
       "/output/png_bits"},
      {kHead + R"("objects": [{"mesh": {"type": "box"}}], "output": {"exr_buffers": ["speed"]}})",
       "/output/exr_buffers/0"},
      {R"({"name": "t", "resolution": [64, 48], "camera": {"eye": [0, 3, 0], "target": [0, 0, 0]},
          "objects": [{"mesh": {"type": "box"}}]})",
       "/camera/up"},
      {R"({"name": "a b", "resolution": [64, 48], "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
          "objects": [{"mesh": {"type": "box"}}]})",
       "/name"},
      {R"({"name": "t", "resolution": [64.5, 48], "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
          "objects": [{"mesh": {"type": "box"}}]})",
       "/resolution"},
      {R"({"name": "t", "resolution": [20000, 48], "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
          "objects": [{"mesh": {"type": "box"}}]})",
       "/resolution"},
  };
  for (const auto& c : cases) {
    const auto message = parse_error(c.json);
    EXPECT_NE(message.find("at " + c.expected + ":"), std::string::npos)
        << "expected path " << c.expected << " in: '" << message << "'";
  }
}

TEST(SceneConfigTest, ConfigHashFollowsTheConfig) {
  const auto a = parse(kHead + R"("objects": [{"mesh": {"type": "sphere"}}]})");
  const auto b = parse(kHead + R"("objects": [{"mesh": {"type": "sphere"}}] })");
  const auto c = parse(kHead + R"("objects": [{"mesh": {"type": "sphere", "radius": 2}}]})");
  EXPECT_EQ(config_hash(a), config_hash(b));  // white space does not matter
  EXPECT_NE(config_hash(a), config_hash(c));
  EXPECT_EQ(config_hash(a).size(), 64u);
}

TEST(FrameListTest, ParsesListsAndRanges) {
  EXPECT_EQ(parse_frame_list("0,3,5-7", 10), (std::vector<int>{0, 3, 5, 6, 7}));
  EXPECT_THROW(parse_frame_list("10", 10), UsageError);
  EXPECT_THROW(parse_frame_list("5-3", 10), UsageError);
  EXPECT_THROW(parse_frame_list("a", 10), UsageError);
  EXPECT_THROW(parse_frame_list("", 10), UsageError);
}

}  // namespace
}  // namespace percept::render
