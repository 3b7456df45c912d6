// `percept metric temporal` refuses bad input with a clear error: unknown flow (usage, 2),
// missing input, a manifest of the wrong format (naming the JSON path), a manifest without
// still or video items, buffers of another size (1).
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "process.hpp"

namespace fs = std::filesystem;
using percept::test::run_percept;

namespace {

class TemporalCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("percept-temporal-cli-" + std::to_string(random()));
    fs::create_directories(dir_ / "frames");
    cv::Mat frame(24, 32, CV_8U);
    cv::randu(frame, 0, 255);
    for (int i = 0; i < 3; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", i);
      cv::imwrite((dir_ / "frames" / name).string(), frame);
    }
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(TemporalCliTest, AFramesFolderWithoutBuffersGivesContinuityOnly) {
  const auto r = run_percept({"--json", "metric", "temporal", (dir_ / "frames").string(), "--out",
                              (dir_ / "out").string(), "--flow", "farneback"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_LT(j["stimuli"][0]["residual"].get<double>(), 1e-3) << r.out;  // identical frames
  EXPECT_TRUE(j["stimuli"][0]["coherence"].is_null()) << r.out;
  EXPECT_NE(r.out.find("no motion_next buffers"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "report.html"));
}

TEST_F(TemporalCliTest, RefusesBadInput) {
  const auto frames = (dir_ / "frames").string(), out = (dir_ / "out").string();
  auto r = run_percept({"metric", "temporal", frames, "--out", out, "--flow", "lucas"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown flow algorithm 'lucas'"), std::string::npos) << r.err;
  r = run_percept({"metric", "temporal", (dir_ / "nothing").string(), "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  const auto wrong = write("wrong.json", R"({"format": "percept-scene/1", "items": []})");
  r = run_percept({"metric", "temporal", wrong.string(), "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/format"), std::string::npos) << r.err;
  const auto pairs = write("pairs.json", R"({"format": "percept-manifest/1", "items": [
    {"id": "a", "kind": "pair", "files": {}}]})");
  r = run_percept({"metric", "temporal", pairs.string(), "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no still or video item"), std::string::npos) << r.err;
  const auto video = write("video.json", R"({"format": "percept-manifest/1", "items": [
    {"id": "a", "kind": "video", "files": {"mp4": {"path": "a.mp4"}}}]})");
  r = run_percept({"metric", "temporal", video.string(), "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/items/0/files"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'frames'"), std::string::npos) << r.err;
}

}  // namespace
