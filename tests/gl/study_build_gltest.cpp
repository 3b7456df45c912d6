// `percept study build` end to end: a small rendered study (a loop retimed, a still frozen from
// it, a preview), skipping what is current, the merged manifest and study.json that `serve`
// accepts; the fractalization study with its metrics; the committed simple region study at a
// tiny preview; and the refusals of bad configs, with their JSON paths.
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "process.hpp"
#include "study_protocol.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using percept::test::run_percept;

namespace {

json read_json(const fs::path& file) { return json::parse(std::ifstream(file)); }

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class StudyBuildGLTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("percept-study-" + std::to_string(random()));
    fs::create_directories(dir_);
    write("ball.json", R"({"format": "percept-scene/1", "name": "ball",
      "resolution": [64, 48], "fps": 10, "duration": 1, "loop": true,
      "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fov": 40},
      "objects": [{"name": "ball", "mesh": {"type": "sphere", "segments": 16, "rings": 8},
        "animation": {"interpolation": "linear", "keys": [
          {"time": 0, "rotate": [0, 0, 0]}, {"time": 1, "rotate": [0, 360, 0]}]}}],
      "output": {"exr_buffers": ["depth"]}})");
    write("protocol.json", protocol({"ball_still", "ball"}).dump());
    config_ = {
        {"format", "percept-study-config/1"},
        {"study_id", "tiny"},
        {"description", "two methods on a turning ball"},
        {"protocol", "protocol.json"},
        {"completion", {{"code", "TINY-1"}}},
        {"resolution", {64, 48}},
        {"fps", 10},
        {"style", "threshold"},
        {"pattern", {{"frequency", 0.125}, {"bandwidth", 0.06}, {"tile", 64}}},
        {"methods", {"shower_door", "texture_mapping"}},
        {"video", {{"webm", false}}},
        {"scenes",
         {{{"config", "ball.json"}, {"name", "ball_still"}, {"still", true}, {"still_time", 0.25}},
          {{"config", "ball.json"}, {"loop_seconds", 2}}}}};
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A definition with one row ranking per scene over its two methods.
  static json protocol(const std::vector<std::string>& scenes) {
    return percept::test::scene_protocol(scenes, {"shower_door", "texture_mapping"});
  }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  percept::test::ProcessResult build(const json& config,
                                     const std::vector<std::string>& extra = {}) {
    write("study.json", config.dump(1));
    std::vector<std::string> args = {
        "study",  "build",  (dir_ / "study.json").string(), "--out", (dir_ / "out").string(),
        "--json", "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_percept(args);
  }
  fs::path dir_;
  json config_;
};

TEST_F(StudyBuildGLTest, BuildsSkipsAndWritesWhatServeReads) {
  const auto r = build(config_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json result = json::parse(r.out);
  EXPECT_EQ(result["built"], 2);
  EXPECT_EQ(result["items"], 4);
  EXPECT_GT(result["render_seconds"].get<double>(), 0);
  EXPECT_GT(result["bytes"].get<double>(), 0);
  const json manifest = read_json(dir_ / "out/manifest.json");
  EXPECT_EQ(manifest["study_id"], "tiny");
  std::map<std::string, json> items;
  for (const auto& item : manifest["items"]) items[item["id"]] = item;
  ASSERT_EQ(items.size(), 4u);
  const json still = items.at("ball_still-shower_door"), video = items.at("ball-texture_mapping");
  EXPECT_EQ(still["kind"], "still");
  EXPECT_EQ(video["kind"], "video");
  EXPECT_EQ(video["attributes"]["frames"], 20);  // retimed to a 2 s loop at 10 fps
  EXPECT_FALSE(video["files"].contains("webm"));
  EXPECT_FALSE(video["attributes"].contains("buffers"));  // the scene's EXR buffers are dropped
  for (const auto& [id, item] : items)
    for (const auto& [role, file] : item["files"].items()) {
      EXPECT_TRUE(fs::exists(dir_ / "out" / file["path"].get<std::string>())) << id << " " << role;
      if (role != "frames") {
        const auto sum = percept::test::run_process(
            "/usr/bin/sha256sum", {(dir_ / "out" / file["path"].get<std::string>()).string()});
        EXPECT_EQ(sum.out.substr(0, 64), file["sha256"]) << id << " " << role;
      }
    }
  const json study = read_json(dir_ / "out/study.json");
  EXPECT_EQ(study["id"], "tiny");
  EXPECT_EQ(study["completion"]["code"], "TINY-1");

  // The still is the pose at 0.25 s of the 1 s turn: a quarter turn, which the loop retimed to
  // 2 s shows at 0.5 s, frame 5 (texture mapping follows the surface, so the poses differ).
  const fs::path frames = dir_ / "out/scenes/ball/ball/texture_mapping/frames";
  const std::string still_png =
      read_bytes(dir_ / "out/scenes/ball_still/ball_still/texture_mapping.png");
  EXPECT_EQ(still_png, read_bytes(frames / "frame_0005.png"));
  EXPECT_NE(still_png, read_bytes(frames / "frame_0000.png"));

  const auto again = build(config_);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(json::parse(again.out)["built"], 0);
  EXPECT_EQ(json::parse(again.out)["skipped"], 2);

  // A served folder: the server's reader accepts it (a bad study would exit at once).
  const auto serve = percept::test::run_process(
      "/usr/bin/timeout", {"2", PERCEPT_EXECUTABLE, "serve", (dir_ / "out").string(), "--db",
                           (dir_ / "db.sqlite").string(), "--port", "0"});
  EXPECT_EQ(serve.exit_code, 124) << serve.err;  // still serving when the timeout stops it
}

TEST_F(StudyBuildGLTest, PreviewScalesResolutionFramesAndPattern) {
  json definition = protocol({"ball_still", "ball"});
  definition["display"] = {{"min_viewport", {1000, 601}}};
  write("protocol.json", definition.dump());
  const auto r = build(config_, {"--preview", "0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The window a preview needs shrinks with its stimuli (rounded to whole CSS pixels).
  EXPECT_EQ(read_json(dir_ / "out/study.json")["display"]["min_viewport"], json({500, 301}));
  const json manifest = read_json(dir_ / "out/manifest.json");
  for (const auto& item : manifest["items"]) {
    EXPECT_EQ(item["attributes"]["width"], 32);
    EXPECT_EQ(item["attributes"]["height"], 24);
    EXPECT_EQ(item["attributes"]["preview"], 0.5);
    if (item["kind"] == "video") {
      EXPECT_EQ(item["attributes"]["frames"], 10);  // same 2 s loop, half the frames
      EXPECT_DOUBLE_EQ(item["attributes"]["fps"].get<double>(), 5.0);
    }
  }
}

TEST_F(StudyBuildGLTest, PreviewAtTheExtremes) {
  // 1 % of 64x48 is below the 16-pixel floor; 2 s at 0.1 fps would be no frame at all.
  const auto r = build(config_, {"--preview", "0.01"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& item : read_json(dir_ / "out/manifest.json")["items"]) {
    EXPECT_EQ(item["attributes"]["width"], 16);
    EXPECT_EQ(item["attributes"]["height"], 16);
    if (item["kind"] == "video") {
      EXPECT_EQ(item["attributes"]["frames"], 2);
      EXPECT_DOUBLE_EQ(item["attributes"]["fps"].get<double>(), 1.0);
    }
  }
  // The full size after a preview in the same folder: every scene is rebuilt.
  const auto full = build(config_);
  ASSERT_EQ(full.exit_code, 0) << full.err;
  EXPECT_EQ(json::parse(full.out)["built"], 2);
}

TEST_F(StudyBuildGLTest, BadConfigsAreRefusedWithTheirPlace) {
  json bad = config_;
  bad["scenes"][1]["colour"] = "red";
  auto r = build(bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/scenes/1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("colour"), std::string::npos) << r.err;

  bad = config_;
  bad["scenes"][0]["still_time"] = 5;
  r = build(bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/scenes/0/still_time"), std::string::npos) << r.err;

  bad = config_;
  bad["methods"] = {"shower_door", {{"name", "texture_mapping"}, {"uv_scale", -1}}};
  r = build(bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/methods/1/uv_scale"), std::string::npos) << r.err;

  bad = config_;
  bad["stimuli"] = json::object();
  r = build(bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("either"), std::string::npos) << r.err;

  // A protocol that names an item the study does not render.
  write("protocol.json", protocol({"ball_still", "ball", "cube"}).dump());
  r = build(config_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown item 'cube-shower_door'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/tasks/2/items"), std::string::npos) << r.err;

  r = build(config_, {"--preview", "0"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = build(config_, {"--preview", "1.5"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(StudyBuildGLTest, FractalizationStudyWithMetrics) {
  const fs::path config =
      fs::path(PERCEPT_SOURCE_DIR) / "stimuli_configs/fractalization_study.json";
  const std::vector<std::string> args = {"study",  "build", config.string(),          "--preview",
                                         "0.125",  "--out", (dir_ / "frac").string(), "--json",
                                         "--quiet"};
  auto r = run_percept(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json result = json::parse(r.out);
  EXPECT_EQ(result["items"], 20);
  EXPECT_EQ(result["built"], 20);
  EXPECT_GT(result["metrics_seconds"].get<double>(), 0);
  std::ifstream csv(dir_ / "frac/metrics.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "id,group,ace,ssim");  // as `percept metric batch` writes it
  int rows = 0;
  while (std::getline(csv, line)) rows += !line.empty();
  EXPECT_EQ(rows, 20);
  const json study = read_json(dir_ / "frac/study.json");
  EXPECT_EQ(study["conditions"].size(), 2u);
  EXPECT_EQ(read_json(dir_ / "frac/manifest.json")["items"][0]["attributes"]["size"], 64);

  r = run_percept(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  result = json::parse(r.out);
  EXPECT_EQ(result["built"], 0);
  EXPECT_EQ(result["metrics_seconds"], 0);  // the metrics of an unchanged manifest are current
}

TEST_F(StudyBuildGLTest, CommittedSimpleRegionStudyAtATinyPreview) {
  const fs::path config =
      fs::path(PERCEPT_SOURCE_DIR) / "stimuli_configs/region_methods_simple.json";
  const auto r = run_percept({"study", "build", config.string(), "--preview", "0.05", "--out",
                              (dir_ / "simple").string(), "--json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json result = json::parse(r.out);
  EXPECT_EQ(result["items"], 26);  // 4 scenes x 6 methods, and the two flatness examples
  const json manifest = read_json(dir_ / "simple/manifest.json");
  std::set<std::string> examples;
  for (const auto& item : manifest["items"])
    if (item["group"] == "example") {
      examples.insert(item["id"].get<std::string>());
      EXPECT_EQ(item["kind"], "still");
      EXPECT_TRUE(fs::exists(dir_ / "simple" / item["files"]["image"]["path"].get<std::string>()));
    }
  EXPECT_EQ(examples, (std::set<std::string>{"example-flat", "example-3d"}));
  const json study = read_json(dir_ / "simple/study.json");
  EXPECT_EQ(study["tasks"][0]["examples"][0]["item"], "example-flat");
  int rankings = 0;
  for (const auto& t : study["tasks"]) rankings += t["type"] == "row_ranking";
  EXPECT_EQ(rankings, 7);
  EXPECT_EQ(study["conditions"].size(), 6u);  // the three motions in each of their orders
}

}  // namespace
