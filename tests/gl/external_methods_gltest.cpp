// External methods in `percept study build` (issue #16 item 2): frames made at the exported
// scenes' size become items <scene>-<name> with group <name> and attributes.external, encoded
// like the rendered methods and ranked beside them; unchanged inputs are skipped; bad input
// (missing frame, wrong size, extra frame, 16-bit, transparency, unknown placeholder, a video
// of another fps, a preview of another size) is refused naming the file and the JSON path, and
// leaves the previous build as it was.
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "failing_ffmpeg.hpp"
#include "percept/metrics/image_io.hpp"
#include "percept/render/image.hpp"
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

// A frame of the external method: a gradient that moves with the frame number.
percept::render::Image frame_image(int w, int h, int frame, int bits = 8, int channels = 3) {
  percept::render::Image image;
  image.width = w;
  image.height = h;
  image.channels = channels;
  image.bits = bits;
  const std::size_t n = static_cast<std::size_t>(w * h * channels);
  image.data8.resize(bits == 8 ? n : 0);
  image.data16.resize(bits == 16 ? n : 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        const std::size_t i = static_cast<std::size_t>((y * w + x) * channels + c);
        const int v = c == 3 ? 255 : (x * 4 + frame * 8 + c * 40) % 256;
        if (bits == 8)
          image.data8[i] = static_cast<std::uint8_t>(v);
        else
          image.data16[i] = static_cast<std::uint16_t>(v * 257);
      }
  return image;
}

class ExternalMethodsGLTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("percept-external-" + std::to_string(random()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "ball.json") << R"({"format": "percept-scene/1", "name": "ball",
      "resolution": [64, 48], "fps": 10, "duration": 1, "loop": true,
      "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fov": 40},
      "objects": [{"name": "ball", "mesh": {"type": "sphere", "segments": 16, "rings": 8},
        "animation": {"interpolation": "linear", "keys": [
          {"time": 0, "rotate": [0, 0, 0]}, {"time": 1, "rotate": [0, 360, 0]}]}}]})";
    std::ofstream(dir_ / "protocol.json")
        << percept::test::scene_protocol({"ball_still", "ball"},
                                         {"shower_door", "texture_mapping", "mine"})
               .dump();
    config_ = {{"format", "percept-study-config/1"},
               {"study_id", "byom"},
               {"description", "two methods and an external one"},
               {"protocol", "protocol.json"},
               {"resolution", {64, 48}},
               {"fps", 10},
               {"style", "threshold"},
               {"pattern", {{"frequency", 0.125}, {"bandwidth", 0.06}, {"tile", 64}}},
               {"methods", {"shower_door", "texture_mapping"}},
               {"video", {{"webm", false}, {"lossless", true}}},
               {"scenes",
                {{{"config", "ball.json"}, {"name", "ball_still"}, {"still", true}},
                 {{"config", "ball.json"}}}},
               {"external_methods",
                {{{"name", "mine"},
                  {"label", "My method"},
                  {"frames", "renders/{scene}/frame_%04d.png"}}}}};
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Frames for every scene at the size and count the export says.
  void render_frames(const std::string& preview = "1") {
    const auto r =
        run_percept({"scene", "export", write_config().string(), "--out",
                     (dir_ / "export").string(), "--preview", preview, "--no-npy", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    fs::remove_all(dir_ / "renders");
    const json index = read_json(dir_ / "export/manifest.json");
    for (const auto& s : index["scenes"]) {
      const fs::path d = dir_ / "renders" / s["name"].get<std::string>();
      fs::create_directories(d);
      for (int f = 0; f < s["frames"].get<int>(); ++f)
        percept::render::write_png(frame(s["name"], f), frame_image(s["width"], s["height"], f));
    }
  }
  fs::path frame(const std::string& scene, int f) const {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", f);
    return dir_ / "renders" / scene / name;
  }
  fs::path write_config() {
    std::ofstream(dir_ / "study.json") << config_.dump(1);
    return dir_ / "study.json";
  }
  percept::test::ProcessResult build(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {
        "study",  "build",  write_config().string(), "--out", (dir_ / "out").string(),
        "--json", "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_percept(args);
  }
  // A refused build: exit code, the message names `what`, the earlier build is untouched.
  void expect_refused(const std::vector<std::string>& what,
                      const std::vector<std::string>& extra = {}) {
    const std::string before = read_bytes(dir_ / "out/manifest.json");
    const auto r = build(extra);
    EXPECT_NE(r.exit_code, 0);
    for (const auto& w : what) EXPECT_NE(r.err.find(w), std::string::npos) << w << "\n" << r.err;
    EXPECT_TRUE(read_bytes(dir_ / "out/manifest.json") == before) << "the manifest changed";
    EXPECT_FALSE(fs::exists(dir_ / "out/.external-scratch"));
  }
  fs::path dir_;
  json config_;
};

TEST_F(ExternalMethodsGLTest, ImportsEncodesRanksAndSkipsUnchangedInputs) {
  render_frames();
  auto r = build();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json result = json::parse(r.out);
  EXPECT_EQ(result["items"], 6);
  EXPECT_EQ(result["built"], 4);  // two scenes, two imports
  std::map<std::string, json> items;
  const json manifest = read_json(dir_ / "out/manifest.json");
  for (const auto& item : manifest["items"]) items[item["id"]] = item;
  const json video = items.at("ball-mine"), still = items.at("ball_still-mine");
  EXPECT_EQ(video["group"], "mine");
  EXPECT_EQ(video["label"], "My method");
  EXPECT_EQ(video["attributes"]["external"], true);
  EXPECT_FALSE(items.at("ball-shower_door")["attributes"].contains("external"));
  EXPECT_EQ(items.at("ball-shower_door")["label"], "Shower Door");  // the thesis's name
  EXPECT_EQ(video["kind"], "video");
  EXPECT_EQ(still["kind"], "still");
  EXPECT_EQ(video["attributes"]["frames"], 10);
  // The same outputs as the rendered methods: mp4, lossless, poster, frames; no webm.
  std::set<std::string> roles, rendered;
  for (const auto& [role, f] : video["files"].items()) {
    roles.insert(role);
    EXPECT_TRUE(fs::exists(dir_ / "out" / f["path"].get<std::string>())) << role;
  }
  for (const auto& [role, f] : items.at("ball-shower_door")["files"].items()) rendered.insert(role);
  EXPECT_EQ(roles, rendered);
  // The lossless video decodes back to the external frames exactly (ffmpeg, RGB).
  const fs::path decoded = dir_ / "decoded";
  fs::create_directories(decoded);
  auto d = percept::test::run_process(
      "/usr/bin/ffmpeg",
      {"-v", "error", "-i",
       (dir_ / "out" / video["files"]["lossless"]["path"].get<std::string>()).string(), "-pix_fmt",
       "rgb24", "-start_number", "0", (decoded / "f_%04d.png").string()});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  // The luma of each RGB pixel (299 R + 587 G + 114 B) / 1000: a swapped or shifted channel
  // changes it, since the frames' channels differ.
  const auto a = percept::metrics::read_luma(decoded / "f_0007.png");
  const auto b = percept::metrics::read_luma(frame("ball", 7));
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_TRUE(read_json(dir_ / "out/study.json")["tasks"][1]["items"].size() == 3);

  // Unchanged: nothing rebuilt; one frame changed: that import only.
  r = build();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  result = json::parse(r.out);
  EXPECT_EQ(result["built"], 0);
  EXPECT_EQ(result["skipped"], 4);
  percept::render::write_png(frame("ball", 3), frame_image(64, 48, 9));
  r = build();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["built"], 1);
}

// Item 3: the external item carries the scene's exact motion (the export's object ids and
// motion_next), so `metric temporal` measures coherence against it; "motion": "flow" leaves
// it out (optical flow only: no coherence).
TEST_F(ExternalMethodsGLTest, TemporalMetricsUseTheScenesExactMotion) {
  render_frames();
  ASSERT_EQ(build().exit_code, 0);
  auto temporal = [&](const std::string& id) {
    const auto r =
        run_percept({"metric", "temporal", (dir_ / "out/manifest.json").string(), "--out",
                     (dir_ / "temporal").string(), "--flow", "dis_fast", "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const json t = read_json(dir_ / "temporal/temporal.json");
    for (const auto& s : t["stimuli"])
      if (s["id"] == id) return s;
    ADD_FAILURE() << id << " not measured";
    return json();
  };
  json manifest = read_json(dir_ / "out/manifest.json");
  json item;
  for (const auto& i : manifest["items"])
    if (i["id"] == "ball-mine") item = i;
  EXPECT_EQ(item["attributes"]["motion"], "scene");
  ASSERT_TRUE(item["attributes"].contains("buffers"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / item["attributes"]["buffers"]["path"].get<std::string>() /
                         "motion_next" / "frame_0009.exr"));
  const json exact = temporal("ball-mine");
  EXPECT_TRUE(exact["coherence"].is_number()) << exact;
  EXPECT_TRUE(exact["motion_px"].is_number()) << exact;

  config_["external_methods"][0]["motion"] = "flow";
  ASSERT_EQ(build().exit_code, 0);
  EXPECT_FALSE(fs::exists(dir_ / "out/external/ball/motion"));
  manifest = read_json(dir_ / "out/manifest.json");
  for (const auto& i : manifest["items"])
    if (i["id"] == "ball-mine") {
      EXPECT_EQ(i["attributes"]["motion"], "flow");
      EXPECT_FALSE(i["attributes"].contains("buffers"));
    }
  const json flow = temporal("ball-mine");
  EXPECT_TRUE(flow["coherence"].is_null()) << flow;
  EXPECT_TRUE(flow["residual"].is_number()) << flow;
}

TEST_F(ExternalMethodsGLTest, RefusesBadFramesNamingFileAndJsonPath) {
  render_frames();
  ASSERT_EQ(build().exit_code, 0);
  const std::string where = "/external_methods/0/frames";
  fs::rename(frame("ball", 5), dir_ / "f5.png");
  expect_refused({where, "missing frame", frame("ball", 5).string()});
  fs::rename(dir_ / "f5.png", frame("ball", 5));

  percept::render::write_png(frame("ball", 10), frame_image(64, 48, 10));
  expect_refused({where, "more frames than the scene 'ball' has (10)"});
  fs::remove(frame("ball", 10));

  percept::render::write_png(frame("ball", 2), frame_image(60, 48, 2));
  expect_refused({where, frame("ball", 2).string() + " is 60x48, the scene 'ball' is 64x48"});
  percept::render::write_png(frame("ball", 2), frame_image(64, 48, 2, 16));
  expect_refused({where, "16-bit channels, the study's frames are 8-bit"});
  percept::render::write_png(frame("ball", 2), frame_image(64, 48, 2));
  // Half-transparent red (write_png drops alpha, so ffmpeg writes this one).
  const auto rgba = percept::test::run_process(
      "/usr/bin/ffmpeg", {"-v", "error", "-y", "-f", "lavfi", "-i",
                          "color=c=red:s=64x48,format=rgba,colorchannelmixer=aa=0.5", "-frames:v",
                          "1", "-pix_fmt", "rgba", frame("ball_still", 0).string()});
  ASSERT_EQ(rgba.exit_code, 0) << rgba.err;
  expect_refused({where, "transparent pixels", "ball_still"});
  percept::render::write_png(frame("ball_still", 0), frame_image(64, 48, 0));

  // The preview is half the size: the full-size frames do not fit it.
  expect_refused({where, "is 64x48, the scene 'ball_still' is 32x24"}, {"--preview", "0.5"});

  config_["external_methods"][0]["frames"] = "renders/{scen}/frame_%04d.png";
  expect_refused({where, "unknown placeholder '{scen}'"});
}

TEST_F(ExternalMethodsGLTest, VideosAreCheckedForFpsAndFrameCount) {
  render_frames();
  ASSERT_EQ(build().exit_code, 0);
  fs::create_directories(dir_ / "videos");
  for (const std::string scene : {"ball", "ball_still"})
    for (const char* fps : {"10", "12"}) {
      const auto r = percept::test::run_process(
          "/usr/bin/ffmpeg", {"-v", "error", "-framerate", fps, "-i",
                              (dir_ / "renders" / scene / "frame_%04d.png").string(), "-c:v",
                              "ffv1", (dir_ / "videos" / (scene + "_" + fps + ".mkv")).string()});
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
  config_["external_methods"][0].erase("frames");
  config_["external_methods"][0]["video"] = "videos/{scene}_12.mkv";
  expect_refused({"/external_methods/0/video", "runs at 12.000000 fps, the scene 'ball' at 10"});
  config_["external_methods"][0]["video"] = "videos/{scene}_10.mkv";
  const auto r = build();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json manifest = read_json(dir_ / "out/manifest.json");
  for (const auto& item : manifest["items"])
    if (item["id"] == "ball-mine") {
      EXPECT_EQ(item["attributes"]["frames"], 10);
    }
  // A video one frame short of the scene.
  fs::remove(frame("ball", 9));
  const auto short_video = percept::test::run_process(
      "/usr/bin/ffmpeg", {"-v", "error", "-y", "-framerate", "10", "-i",
                          (dir_ / "renders/ball/frame_%04d.png").string(), "-c:v", "ffv1",
                          (dir_ / "videos/ball_9.mkv").string()});
  ASSERT_EQ(short_video.exit_code, 0) << short_video.err;
  config_["external_methods"][0]["video"] = "videos/{scene}_9.mkv";
  fs::copy_file(dir_ / "videos/ball_still_10.mkv", dir_ / "videos/ball_still_9.mkv");
  expect_refused({"/external_methods/0/video", "ball_9.mkv has 9 frames, the scene 'ball' has 10"});
}

// Issue #16: an unchanged video is hashed as a file, not decoded again: the rebuild runs
// neither ffprobe nor ffmpeg (stand-ins that fail and leave a mark) and rewrites no output.
TEST_F(ExternalMethodsGLTest, UnchangedVideosAreNotDecodedAgain) {
  render_frames();
  fs::create_directories(dir_ / "videos");
  for (const std::string scene : {"ball", "ball_still"}) {
    const auto r = percept::test::run_process(
        "/usr/bin/ffmpeg", {"-v", "error", "-framerate", "10", "-i",
                            (dir_ / "renders" / scene / "frame_%04d.png").string(), "-c:v", "ffv1",
                            (dir_ / "videos" / (scene + ".mkv")).string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  config_["external_methods"][0].erase("frames");
  config_["external_methods"][0]["video"] = "videos/{scene}.mkv";
  auto r = build();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path mp4 = dir_ / "out/external/ball/mine/ball_mine.mp4";
  const auto written = fs::last_write_time(mp4);
  {
    const percept::test::FailingFfmpeg ffmpeg(dir_);
    r = build();
    EXPECT_FALSE(ffmpeg.ran()) << "ffmpeg or ffprobe ran on an unchanged video";
  }
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["built"], 0);
  EXPECT_EQ(json::parse(r.out)["skipped"], 4);
  EXPECT_EQ(fs::last_write_time(mp4), written);
  // A changed video is decoded and imported again (with the real ffmpeg).
  percept::render::write_png(frame("ball", 3), frame_image(64, 48, 9));
  ASSERT_EQ(percept::test::run_process(
                "/usr/bin/ffmpeg", {"-v", "error", "-y", "-framerate", "10", "-i",
                                    (dir_ / "renders/ball/frame_%04d.png").string(), "-c:v", "ffv1",
                                    (dir_ / "videos/ball.mkv").string()})
                .exit_code,
            0);
  r = build();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["built"], 1);
}

}  // namespace
