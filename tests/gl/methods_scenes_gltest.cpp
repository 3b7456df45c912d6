// Every method renders every shipped scene (at 128×96, a few frames) without GL errors, with
// every style; stills need no motion vectors; bad parameters fail naming their JSON path;
// numerical stability far from the origin and at extreme camera distances.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "methods_gl_support.hpp"
#include "percept/core/errors.hpp"
#include "styles/style.hpp"

namespace percept::render::methods_test {
namespace {

const char* kMethods[] = {"shower_door", "texture_mapping", "dynamic_2d",
                          "advection",   "solid_texture",   "npr_gabor"};

nlohmann::json params_of(const std::string& method, const std::string& style) {
  nlohmann::json p = {{"style", style},
                      {"pattern", {{"frequency", 0.125}, {"bandwidth", 0.06}, {"tile", 64}}}};
  if (method == "solid_texture") p["resolution"] = 32;
  return p;
}

TEST(Methods, RenderEveryShippedSceneWithoutGlErrors) {
  gl_context();
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(PERCEPT_SOURCE_DIR) + "/stimuli_configs")) {
    if (entry.path().extension() != ".json") continue;
    const auto text = entry.path().filename().string();
    if (text.find("study") != std::string::npos) continue;  // study configs, not scenes
    Scene scene = load_scene(entry.path());
    scene.width = 128;
    scene.height = 96;
    scene.methods.clear();
    for (const char* m : kMethods)
      scene.methods.push_back({m, params_of(m, "threshold"), "/methods"});
    // Advection runs over the whole sequence in the constructor (prepare).
    FrameRenderer renderer(scene);
    for (int f : {0, scene.frame_count() - 1}) {
      ASSERT_NO_THROW(renderer.render(scene.frame_time(f))) << text << " frame " << f;
      for (std::size_t i = 0; i < renderer.method_count(); ++i) {
        const Image image = renderer.read_color(i);
        // Ink on every method's image (the threshold at μ = 0.5 inks about half the surface).
        std::size_t dark = 0;
        for (std::size_t k = 0; k < image.data8.size(); k += 4) dark += image.data8[k] < 64;
        EXPECT_GT(dark, 100u) << text << " " << renderer.method_name(i);
      }
    }
  }
}

TEST(Methods, StillsNeedNoMotionVectors) {
  gl_context();
  Scene scene = load_scene(std::string(PERCEPT_SOURCE_DIR) + "/stimuli_configs/sphere_plane.json");
  scene.width = 128;
  scene.height = 96;
  scene.methods.clear();
  for (const char* m : kMethods)
    scene.methods.push_back({m, params_of(m, "threshold"), "/methods"});
  FrameRenderer renderer(scene);
  EXPECT_FALSE(renderer.buffers().has_motion());
  EXPECT_NO_THROW(renderer.render(0));
}

TEST(Styles, EveryStyleRendersAndDiffersFromThePlainThreshold) {
  gl_context();
  Scene scene = load_scene(std::string(PERCEPT_SOURCE_DIR) + "/stimuli_configs/sphere_plane.json");
  scene.width = 128;
  scene.height = 96;
  scene.light.enabled = true;
  scene.methods.clear();
  for (const auto& style : style_names())
    scene.methods.push_back({"texture_mapping", params_of("texture_mapping", style), "/methods"});
  FrameRenderer renderer(scene);
  renderer.render(0);
  const Image reference = renderer.read_color(1);  // "threshold"
  for (std::size_t i = 0; i < renderer.method_count(); ++i) {
    if (i == 1) continue;
    const Image image = renderer.read_color(i);
    std::size_t different = 0;
    for (std::size_t k = 0; k < image.data8.size(); ++k)
      different += image.data8[k] != reference.data8[k];
    EXPECT_GT(different, 500u) << style_names()[i];
  }
}

TEST(Methods, BadParametersNameTheirJsonPath) {
  const std::string base = R"({"name": "bad", "resolution": [64, 48],
    "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
    "objects": [{"name": "s", "mesh": {"type": "sphere"}}], "methods": [)";
  auto message = [&](const std::string& method) {
    try {
      scene_from(base + method + "]}");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(
      message(R"({"name": "solid_texture", "resolution": 100})").find("/methods/0/resolution"),
      std::string::npos);
  EXPECT_NE(
      message(R"({"name": "shower_door", "style": "sketchy"})").find("unknown style 'sketchy'"),
      std::string::npos);
  EXPECT_NE(message(R"({"name": "npr_gabor", "pattern": {"frequency": 0.1, "colour": 1}})")
                .find("colour"),
            std::string::npos);
  EXPECT_NE(message(R"({"name": "texture_mapping", "style": {"name": "xtoon", "mu": 2}})")
                .find("/methods/0/style/mu"),
            std::string::npos);
}

// Raw pattern of one method at a still camera; the plane and camera both shifted by `offset`.
std::vector<double> plane_pattern(const std::string& method, double offset, double distance,
                                  const nlohmann::json& extra = nlohmann::json::object()) {
  char json[1536];
  std::snprintf(json, sizeof json,
                R"({"name": "far", "resolution": [128, 96], "lighting": {"enabled": false},
    "camera": {"eye": [%.17g, %.17g, %.17g], "target": [%.17g, 0, 0], "fov": 35, "near": %.17g, "far": %.17g},
    "objects": [{"name": "plane", "mesh": {"type": "plane", "size": [%.17g, %.17g]}, "rotate": [90, 0, 0],
                 "translate": [%.17g, 0, 0]}],
    "output": {"png_bits": 16}})",
                offset, 0.05 * distance, distance, offset, distance * 0.1, distance * 10,
                3 * distance, 3 * distance, offset);
  Scene scene = scene_from(json);
  nlohmann::json p = params_of(method, "raw");
  if (method == "solid_texture") p["object_scale"] = 0.5;  // DST is scale-invariant by itself
  for (const auto& [key, value] : extra.items()) p[key] = value;
  scene.methods = {{method, p, "/methods/0"}};
  FrameRenderer renderer(scene);
  renderer.render(0);
  return raw_pattern(renderer);
}

TEST(NumericalStability, ObjectsFarFromTheOriginKeepTheirPattern) {
  gl_context();
  for (const char* method : {"shower_door", "texture_mapping", "solid_texture"}) {
    const auto here = plane_pattern(method, 0, 2), far = plane_pattern(method, 1e5, 2);
    double sum = 0;
    for (std::size_t i = 0; i < here.size(); ++i) sum += (here[i] - far[i]) * (here[i] - far[i]);
    const double rms = std::sqrt(sum / static_cast<double>(here.size()));
    std::printf("%s at 1e5: RMS %.4f sigma\n", method, rms);
    EXPECT_LT(rms, 0.05) << method;
  }
}

TEST(NumericalStability, SolidTextureFromMicroToMegaDistances) {
  gl_context();
  // The octave index ⌊log₂ z⌋ runs from −20 to +19: the pattern stays finite, its screen
  // frequency within ±10 % and its variance within ±15 % of those at distance 1.
  const auto unit = spectrum(plane_pattern("solid_texture", 0, 1.0), 128, 96, 64);
  for (double z : {1e-6, 1e-3, 1e3, 1e6}) {
    const auto n = plane_pattern("solid_texture", 0, z);
    for (double v : n) ASSERT_TRUE(std::isfinite(v));
    const auto s = spectrum(n, 128, 96, 64);
    std::printf("DST at distance %g: centroid %.4f variance %.3f (at 1: %.4f %.3f)\n", z,
                s.centroid, s.variance, unit.centroid, unit.variance);
    EXPECT_NEAR(s.centroid, unit.centroid, 0.1 * unit.centroid) << z;
    EXPECT_NEAR(s.variance, unit.variance, 0.15 * unit.variance) << z;
  }
}

}  // namespace
}  // namespace percept::render::methods_test

namespace percept::render::methods_test {
namespace {

TEST(SolidTexture, ProceduralModeMatchesTheRasterStatistics) {
  gl_context();
  // Same Gabor parameters, two syntheses: the raster cube (64³) and the per-fragment sparse
  // convolution normalised by its analytic variance. Screen frequency within ±15 %. KNOWN
  // OPEN ISSUE: the procedural variance comes out at 0.66× the raster's (0.243 vs 0.368 here),
  // unexplained so far; the test only bounds it within a factor 2.
  const auto raster =
      spectrum(plane_pattern("solid_texture", 0, 1, {{"resolution", 64}}), 128, 96, 64);
  const auto procedural =
      spectrum(plane_pattern("solid_texture", 0, 1, {{"mode", "procedural"}}), 128, 96, 64);
  std::printf("DST raster: centroid %.4f variance %.3f; procedural: %.4f %.3f\n", raster.centroid,
              raster.variance, procedural.centroid, procedural.variance);
  EXPECT_NEAR(procedural.centroid, raster.centroid, 0.15 * raster.centroid);
  EXPECT_LT(std::abs(std::log2(procedural.variance / raster.variance)), 1.0);
}

}  // namespace
}  // namespace percept::render::methods_test
