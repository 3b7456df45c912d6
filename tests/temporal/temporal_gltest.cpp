// Known answers of the temporal measures on tiny renders (docs/temporal-metrics.md): shower door
// does not move its pattern (coherence error = the motion, no residual), texture mapping follows
// the motion, a fronto-parallel texture-mapped plane is as flat as the reference and a receding
// one is not. Renders through `percept render`, measures through `percept metric temporal`.
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "process.hpp"

namespace fs = std::filesystem;
using percept::test::run_percept;

namespace {

class TemporalGLTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("percept-temporal-" + std::to_string(random()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Renders a config (text) into dir_/name and returns the manifest.
  fs::path render(const std::string& name, const std::string& config) {
    const auto file = dir_ / (name + ".json");
    std::ofstream(file) << config;
    const auto r =
        run_percept({"--quiet", "render", file.string(), "--out", (dir_ / name).string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir_ / name / "manifest.json";
  }

  // Runs the measures; returns stimuli by id from temporal.json.
  std::map<std::string, nlohmann::json> measure(const fs::path& input,
                                                std::vector<std::string> extra = {}) {
    const auto out = dir_ / ("measures-" + std::to_string(++runs_));
    std::vector<std::string> args = {"--quiet",      "metric", "temporal",
                                     input.string(), "--out",  out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_percept(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    for (const char* f : {"frames.csv", "stimuli.csv", "temporal.json", "report.html"})
      EXPECT_TRUE(fs::exists(out / f)) << f;
    std::ifstream in(out / "temporal.json");
    const auto j = nlohmann::json::parse(in);
    std::map<std::string, nlohmann::json> by_id;
    for (const auto& s : j["stimuli"]) by_id[s["id"].get<std::string>()] = s;
    return by_id;
  }

  fs::path dir_;
  int runs_ = 0;
};

// The small rotating pitcher of the coherence study, 128×96, 8 frames.
// `pattern`: extra method keys (an isotropic pattern has no aperture problem).
std::string pitcher(const std::string& name, const std::string& axis_keys,
                    const std::string& pattern = "") {
  return R"({"format": "percept-scene/1", "name": ")" + name +
         R"(", "resolution": [128, 96], "fps": 25, "duration": 0.32, "loop": false,
  "background": [1, 1, 1], "lighting": {"enabled": false}, "outlines": {"enabled": false},
  "camera": {"eye": [0, 0.6, 2.2], "target": [0, 0.5, 0], "fov": 35},
  "objects": [{"name": "pitcher", "mesh": {"type": "pitcher", "detail": 1},
    "animation": {"interpolation": "linear", "keys": )" +
         axis_keys + R"(}}],
  "methods": [{"name": "shower_door", "style": "raw")" +
         pattern + R"(}, {"name": "texture_mapping", "style": "raw")" + pattern + R"(}],
  "output": {"exr_buffers": ["object_id", "motion_next"], "video": {"mp4": false, "webm": false}}})";
}

constexpr const char* kRotation =
    R"([{"time": 0, "rotate": [0, 0, 0]}, {"time": 0.32, "rotate": [0, 40, 0]}])";
constexpr const char* kIsotropic = R"(, "pattern": {"orientation_spread": 180})";

TEST_F(TemporalGLTest, ShowerDoorStandsStillAndTextureMappingFollows) {
  auto m = measure(render("rot", pitcher("rot", kRotation, kIsotropic)));
  const auto& sd = m.at("rot-shower_door");
  const auto& tm = m.at("rot-texture_mapping");
  // Shower door: the pattern does not move, so |f − m| = |m|: C = 1.
  EXPECT_NEAR(sd["coherence"].get<double>(), 1.0, 0.03) << sd.dump();
  EXPECT_NEAR(sd["coherence_normal"].get<double>(), 1.0, 0.03) << sd.dump();
  EXPECT_GT(sd["motion_px"].get<double>(), 0.5);
  EXPECT_LT(sd["residual"].get<double>(), 0.05) << sd.dump();
  EXPECT_EQ(sd["pops"].get<int>(), 0);
  // Texture mapping: the flow of the pattern is the surface's motion.
  EXPECT_LT(tm["coherence"].get<double>(), 0.1) << tm.dump();
  EXPECT_LT(tm["coherence_normal"].get<double>(), 0.1) << tm.dump();
}

TEST_F(TemporalGLTest, StripeLikePatternHidesOnlyTheTangentialMotion) {
  // The study's oriented pattern: motion along the stripes is invisible to any flow (the
  // aperture problem), so only the normal component is near zero for texture mapping.
  auto m = measure(render("rota", pitcher("rota", kRotation)));
  const auto& tm = m.at("rota-texture_mapping");
  EXPECT_LT(tm["coherence_normal"].get<double>(), 0.1) << tm.dump();
  EXPECT_GT(tm["coherence"].get<double>(), tm["coherence_normal"].get<double>()) << tm.dump();
  EXPECT_NEAR(m.at("rota-shower_door")["coherence"].get<double>(), 1.0, 0.03);
}

TEST_F(TemporalGLTest, TranslationToo) {
  auto m = measure(render("tr", pitcher("tr",
                                        R"([{"time": 0, "translate": [0, 0, 0]},
                                            {"time": 0.32, "translate": [0.12, 0, 0]}])",
                                        kIsotropic)));
  // 5 %: the flow's smoothness carries the moving silhouette a few pixels inside the mask.
  EXPECT_NEAR(m.at("tr-shower_door")["coherence"].get<double>(), 1.0, 0.05);
  EXPECT_LT(m.at("tr-texture_mapping")["coherence"].get<double>(), 0.1);
}

// A plane seen by a 90° camera at distance 1: 48 px per unit at 96 px height, so the 4-unit
// plane spans 192 px and uv_scale 0.75 puts one 256 px tile texel on one pixel. Isotropic
// pattern: uv axis flips and swaps do not change its statistics.
std::string plane(const std::string& name, const std::string& rotate, const std::string& method,
                  double uv_scale) {
  return R"({"format": "percept-scene/1", "name": ")" + name +
         R"(", "resolution": [128, 96], "duration": 0, "background": [1, 1, 1],
  "lighting": {"enabled": false}, "outlines": {"enabled": false},
  "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov": 90, "near": 0.05, "far": 20},
  "objects": [{"name": "plane", "mesh": {"type": "plane", "size": [4, 4]}, "rotate": )" +
         rotate + R"(}],
  "methods": [{"name": ")" +
         method + R"(", "style": "raw", "uv_scale": )" + std::to_string(uv_scale) +
         R"(, "pattern": {"orientation_spread": 180}}],
  "output": {"exr_buffers": ["object_id"]}})";
}

TEST_F(TemporalGLTest, FrontoParallelTextureMappingIsFlatAndARecedingPlaneIsNot) {
  // The reference: shower door (the tile in screen pixels) on the screen-filling plane.
  std::string sd = plane("ref", "[90, 0, 0]", "texture_mapping", 0.75);
  sd.replace(sd.find("texture_mapping"), 15, "shower_door");
  sd.replace(sd.find(", \"uv_scale\": 0.750000"), 22, "");
  render("ref", sd);
  const auto reference = dir_ / "ref" / "ref" / "shower_door.png";
  ASSERT_TRUE(fs::exists(reference));
  const auto fronto = render("fronto", plane("fronto", "[90, 0, 0]", "texture_mapping", 0.75));
  const auto tilted = render("tilted", plane("tilted", "[30, 0, 0]", "texture_mapping", 0.75));
  const auto self = measure(dir_ / "ref" / "manifest.json", {"--reference", reference.string()});
  const auto f = measure(fronto, {"--reference", reference.string()}).at("fronto-texture_mapping");
  const auto r = measure(tilted, {"--reference", reference.string()}).at("tilted-texture_mapping");
  const double floor = self.at("ref-shower_door")["flat_ace"].get<double>();
  // The reference's own spread of local frequency is the floor of flat_scale.
  const double scale_floor = self.at("ref-shower_door")["flat_scale"].get<double>();
  EXPECT_LT(f["flat_scale"].get<double>(), scale_floor + 0.05) << f.dump();
  EXPECT_LT(f["flat_ace"].get<double>(), floor + 0.05) << f.dump() << " floor " << floor;
  EXPECT_GT(r["flat_scale"].get<double>(), 2 * f["flat_scale"].get<double>()) << r.dump();
  EXPECT_GT(r["flat_ace"].get<double>(), f["flat_ace"].get<double>() + 0.1) << r.dump();
}

}  // namespace
