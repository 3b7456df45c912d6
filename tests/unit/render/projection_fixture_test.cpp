// The scene maths (curves, loops, T·R·S, look-at, perspective, image coordinates) against an
// independent numpy implementation: tests/fixtures/render/make_projection_fixture.py.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "percept/core/config.hpp"
#include "percept/render/scene.hpp"

namespace percept::render {
namespace {

TEST(ProjectionFixtureTest, MatchesTheNumpyReference) {
  std::ifstream in(std::string(PERCEPT_FIXTURE_DIR) + "/render/projection_fixture.json");
  ASSERT_TRUE(in) << "missing fixture";
  const auto fixture = nlohmann::json::parse(in);
  const auto scene = parse_scene(config::Document::parse(fixture["scene"].dump(), "fixture"), ".");
  ASSERT_EQ(fixture["cases"].size(), 32u);
  for (const auto& c : fixture["cases"]) {
    const double t = c["time"];
    const Vec3 p(c["point"][0], c["point"][1], c["point"][2]);
    const Vec4 clip = scene.camera.projection(t, scene.aspect()) * scene.camera.view(t) *
                      scene.objects[0].model(t) * p.homogeneous();
    const double x = (clip.x() / clip.w() * 0.5 + 0.5) * scene.width;
    const double y = scene.height - (clip.y() / clip.w() * 0.5 + 0.5) * scene.height;
    const double ex = c["expected"][0], ey = c["expected"][1], ew = c["expected"][2];
    // Same formulas, different code: agreement to 1e-9 relative (pixels: 1e-9 of the width).
    EXPECT_NEAR(x, ex, 1e-9 * scene.width) << "t = " << t;
    EXPECT_NEAR(y, ey, 1e-9 * scene.width) << "t = " << t;
    EXPECT_NEAR(clip.w(), ew, 1e-9 * std::abs(ew)) << "t = " << t;
  }
}

}  // namespace
}  // namespace percept::render
