// `percept render` end to end on small scenes: determinism (identical bytes), skipping unchanged
// configs, --force, the manifest, videos that decode to the right frame count and size (ffprobe),
// and the refusals of bad input.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "process.hpp"

namespace fs = std::filesystem;
using percept::test::run_percept;
using percept::test::run_process;

namespace {

class RenderCliGLTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("percept-render-" + std::to_string(random()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  fs::path dir_;
};

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

const std::string kPitcher =
    R"({"name": "pitcher_test", "resolution": [96, 72], "fps": 10, "duration": 0.6,
  "loop": true, "lighting": {"enabled": true}, "outlines": {"width": 1.5},
  "camera": {"eye": [0, 0.7, 3.2], "target": [0, 0.5, 0], "fov": 35},
  "objects": [{"mesh": {"type": "pitcher"}, "color": [0.9, 0.8, 0.7], "animation": {"interpolation": "linear",
    "keys": [{"time": 0, "rotate": [0, 0, 0]}, {"time": 0.6, "rotate": [0, 360, 0]}]}}],
  "output": {"exr_buffers": ["depth", "triangle_id", "motion_next"], "video": {"lossless": true}}})";

nlohmann::json probe(const fs::path& video) {
  const auto r =
      run_process("/usr/bin/ffprobe",
                  {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                   "stream=codec_name,width,height,nb_read_frames,pix_fmt,r_frame_rate", "-of",
                   "json", video.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out)["streams"][0];
}

TEST_F(RenderCliGLTest, RendersFramesVideosAndManifest) {
  const auto config = write("pitcher.json", kPitcher);
  const auto out = dir_ / "out";
  const auto r = run_percept({"render", config.string(), "--out", out.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(r.out);
  EXPECT_FALSE(result["skipped"].get<bool>());
  EXPECT_EQ(result["frames"], 6);

  const auto manifest = nlohmann::json::parse(read_bytes(out / "manifest.json"));
  EXPECT_EQ(manifest["format"], "percept-manifest/1");
  EXPECT_EQ(manifest["config_hash"], result["config_hash"]);
  ASSERT_EQ(manifest["items"].size(), 1u);
  const auto& item = manifest["items"][0];
  EXPECT_EQ(item["id"], "pitcher_test-plain");
  EXPECT_EQ(item["kind"], "video");
  EXPECT_EQ(item["files"]["frames"]["count"], 6);
  for (const char* role : {"mp4", "webm", "lossless", "poster"}) {
    SCOPED_TRACE(role);
    const auto file = out / item["files"][role]["path"].get<std::string>();
    ASSERT_TRUE(fs::is_regular_file(file));
    const auto sum = run_process("/usr/bin/sha256sum", {file.string()});
    EXPECT_EQ(sum.out.substr(0, 64), item["files"][role]["sha256"].get<std::string>());
  }
  const auto mp4 = probe(out / item["files"]["mp4"]["path"].get<std::string>());
  EXPECT_EQ(mp4["codec_name"], "h264");
  EXPECT_EQ(mp4["pix_fmt"], "yuv420p");
  EXPECT_EQ(mp4["width"], 96);
  EXPECT_EQ(mp4["height"], 72);
  EXPECT_EQ(mp4["nb_read_frames"], "6");
  EXPECT_EQ(mp4["r_frame_rate"], "10/1");
  const auto webm = probe(out / item["files"]["webm"]["path"].get<std::string>());
  EXPECT_EQ(webm["codec_name"], "vp9");
  EXPECT_EQ(webm["nb_read_frames"], "6");
  EXPECT_EQ(webm["width"], 96);
  const auto lossless = probe(out / item["files"]["lossless"]["path"].get<std::string>());
  EXPECT_EQ(lossless["codec_name"], "ffv1");
  EXPECT_EQ(lossless["nb_read_frames"], "6");
  // +faststart: the index (moov) precedes the media data (mdat).
  const auto bytes = read_bytes(out / item["files"]["mp4"]["path"].get<std::string>());
  EXPECT_LT(bytes.find("moov"), bytes.find("mdat"));
  // The lossless video decodes back to the PNG frames exactly.
  const auto decoded = dir_ / "decoded_%04d.png";
  ASSERT_EQ(run_process("/usr/bin/ffmpeg",
                        {"-v", "error", "-i",
                         (out / item["files"]["lossless"]["path"].get<std::string>()).string(),
                         "-pix_fmt", "rgb24", "-start_number", "0", decoded.string()})
                .exit_code,
            0);
  const auto framemd5 = [](const std::string& input, const std::vector<std::string>& extra) {
    std::vector<std::string> args = extra;
    args.insert(args.end(),
                {"-v", "error", "-i", input, "-pix_fmt", "rgb24", "-f", "framemd5", "-"});
    auto r = run_process("/usr/bin/ffmpeg", args);
    std::string hashes;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
      if (!line.empty() && line[0] != '#') hashes += line.substr(line.rfind(',') + 1) + "\n";
    return hashes;
  };
  const auto frames = out / "pitcher_test/plain/frames/frame_%04d.png";
  EXPECT_EQ(framemd5(frames.string(), {"-start_number", "0"}),
            framemd5((out / item["files"]["lossless"]["path"].get<std::string>()).string(), {}));
  // EXR buffers per frame.
  EXPECT_TRUE(fs::is_regular_file(out / "pitcher_test/buffers/triangle_id/frame_0005.exr"));
  EXPECT_TRUE(fs::is_regular_file(out / "pitcher_test/buffers/motion_next/frame_0000.exr"));
}

TEST_F(RenderCliGLTest, SameConfigGivesIdenticalBytesAndIsSkippedWhenUnchanged) {
  auto config_text = kPitcher;
  config_text.replace(config_text.find(R"("video": {"lossless": true})"), 27,
                      R"("video": {"mp4": false, "webm": false})");
  const auto config = write("pitcher.json", config_text);
  const auto a = dir_ / "a", b = dir_ / "b";
  ASSERT_EQ(run_percept({"render", config.string(), "--out", a.string(), "-q"}).exit_code, 0);
  ASSERT_EQ(run_percept({"render", config.string(), "--out", b.string(), "-q"}).exit_code, 0);
  for (int f = 0; f < 6; ++f) {
    const auto name = "pitcher_test/plain/frames/frame_000" + std::to_string(f) + ".png";
    const auto bytes = read_bytes(a / name);
    ASSERT_FALSE(bytes.empty());
    EXPECT_TRUE(bytes == read_bytes(b / name)) << name;
  }
  EXPECT_TRUE(read_bytes(a / "pitcher_test/buffers/depth/frame_0003.exr") ==
              read_bytes(b / "pitcher_test/buffers/depth/frame_0003.exr"));

  // Unchanged: nothing rendered, files untouched.
  const auto frame = a / "pitcher_test/plain/frames/frame_0002.png";
  const auto before = fs::last_write_time(frame);
  auto again = run_percept({"render", config.string(), "--out", a.string(), "--json"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(nlohmann::json::parse(again.out)["skipped"].get<bool>());
  EXPECT_EQ(fs::last_write_time(frame), before);
  again = run_percept({"render", config.string(), "--out", a.string()});
  EXPECT_NE(again.out.find("up to date"), std::string::npos) << again.out;

  // --force re-renders; so does a change to the config, and a damaged output.
  again = run_percept({"render", config.string(), "--out", a.string(), "--force", "--json"});
  EXPECT_FALSE(nlohmann::json::parse(again.out)["skipped"].get<bool>());
  // A frame folder is listed without hashes; a missing frame is what triggers a re-render.
  fs::remove(a / "pitcher_test/plain/frames/frame_0001.png");
  again = run_percept({"render", config.string(), "--out", a.string(), "--json"});
  EXPECT_FALSE(nlohmann::json::parse(again.out)["skipped"].get<bool>());
  auto changed = config_text;
  changed.replace(changed.find("[0.9, 0.8, 0.7]"), 15, "[0.9, 0.8, 0.6]");
  write("pitcher.json", changed);
  again = run_percept({"render", config.string(), "--out", a.string(), "--json"});
  const auto result = nlohmann::json::parse(again.out);
  EXPECT_FALSE(result["skipped"].get<bool>());
  EXPECT_FALSE(read_bytes(a / "pitcher_test/plain/frames/frame_0002.png") ==
               read_bytes(b / "pitcher_test/plain/frames/frame_0002.png"));
}

TEST_F(RenderCliGLTest, FramesOptionRendersOnlyThoseFrames) {
  const auto config = write("pitcher.json", kPitcher);
  const auto out = dir_ / "out";
  const auto r = run_percept(
      {"render", config.string(), "--out", out.string(), "--frames", "1,3-4", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["frames"], 3);
  EXPECT_TRUE(fs::exists(out / "pitcher_test/plain/frames/frame_0003.png"));
  EXPECT_FALSE(fs::exists(out / "pitcher_test/plain/frames/frame_0000.png"));
  EXPECT_FALSE(fs::exists(out / "manifest.json"));
  const auto bad =
      run_percept({"render", config.string(), "--out", out.string(), "--frames", "4-9"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--frames"), std::string::npos);
}

TEST_F(RenderCliGLTest, StillsAndExtremeResolutions) {
  const auto one = write("one.json", R"({"name": "tiny", "resolution": [1, 1],
    "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, "objects": [{"mesh": {"type": "sphere"}, "color": [1, 0, 0]}]})");
  const auto r = run_percept({"render", one.string(), "--out", (dir_ / "one").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto manifest = nlohmann::json::parse(read_bytes(dir_ / "one/manifest.json"));
  EXPECT_EQ(manifest["items"][0]["kind"], "still");
  EXPECT_TRUE(fs::is_regular_file(
      dir_ / "one" / manifest["items"][0]["files"]["image"]["path"].get<std::string>()));

  // 16-bit frames.
  const auto deep =
      write("deep.json", R"({"name": "deep", "resolution": [8, 6], "output": {"png_bits": 16},
    "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, "objects": [{"mesh": {"type": "sphere"}}]})");
  ASSERT_EQ(
      run_percept({"render", deep.string(), "--out", (dir_ / "deep").string(), "-q"}).exit_code, 0);
  const auto png = probe(dir_ / "deep/deep/plain.png");
  EXPECT_EQ(png["pix_fmt"], "rgb48be");
  EXPECT_EQ(png["width"], 8);

  const auto huge = write("huge.json", R"({"name": "huge", "resolution": [8192, 8192],
    "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, "objects": [{"mesh": {"type": "sphere"}}],
    "output": {"exr_buffers": ["depth", "normal", "object_id", "object_position", "uv", "diffuse"]}})");
  const auto h = run_percept({"render", huge.string(), "--out", (dir_ / "huge").string()});
  EXPECT_EQ(h.exit_code, 1);
  EXPECT_NE(h.err.find("8192x8192"), std::string::npos) << h.err;
  EXPECT_NE(h.err.find("GiB"), std::string::npos) << h.err;
}

struct BadInput {
  const char* json;
  const char* expected;  // in stderr
};

TEST_F(RenderCliGLTest, BadInputIsRefusedWithItsPath) {
  const BadInput cases[] = {
      {R"({"name": "x", "resolution": [64, 48], "camera": {"eye": [0,0,3], "target": [0,0,0]},
          "objects": [{"mesh": {"type": "teapot"}}]})",
       "/objects/0/mesh/type"},
      {R"({"name": "x", "resolution": [64, 48], "camera": {"eye": [0,0,3], "target": [0,0,0]},
          "objects": [{"mesh": {"type": "sphere", "radius": 1, "colour": 2}}]})",
       "colour"},
      {R"({"name": "x", "resolution": [0, 48], "camera": {"eye": [0,0,3], "target": [0,0,0]},
          "objects": [{"mesh": {"type": "sphere"}}]})",
       "/resolution"},
      {R"({"name": "x", "resolution": [64, 48], "camera": {"eye": [0,0,3], "target": [0,0,3]},
          "objects": [{"mesh": {"type": "sphere"}}]})",
       "/camera/target"},
      {R"({"name": "x", "resolution": [64, 48], "duration": 1,
          "camera": {"eye": [0,0,3], "target": [0,0,0]},
          "objects": [{"mesh": {"type": "sphere"}, "animation": {"keys": [{"time": 0.5, "translate": [0,0,0]},
          {"time": 0.5, "translate": [1,0,0]}]}}]})",
       "/objects/0/animation/keys/1/time"},
      {R"({"name": "x", "resolution": [64, 48], "duration": 0,
          "camera": {"eye": [0,0,3], "target": [0,0,0]},
          "objects": [{"mesh": {"type": "sphere"}, "animation": {"keys": [{"time": 0, "translate": [0,0,0]}]}}]})",
       "still"},
      {R"({"name": "x", "resolution": [64, 48], "duration": 0.01, "fps": 25,
          "camera": {"eye": [0,0,3], "target": [0,0,0]}, "objects": [{"mesh": {"type": "sphere"}}]})",
       "/duration"},
      {R"({"name": "x", "resolution": [64, 48], "camera": {"eye": [0,0,3], "target": [0,0,0]},
          "objects": [{"mesh": {"type": "obj", "file": "missing.obj"}}]})",
       "missing.obj does not exist"},
      {R"({"name": "x", "resolution": [64, 48], "camera": {"eye": [0,0,3], "target": [0,0,0]},
          "objects": [{"mesh": {"type": "obj", "file": "broken.obj"}}]})",
       "broken.obj:3:"},
      {R"({"name": "x", "resolution": [64, 48], "camera": {"eye": [0,0,3], "target": [0,0,0]},
          "methods": [{"name": "watercolour"}], "objects": [{"mesh": {"type": "sphere"}}]})",
       "/methods/0/name"},
      {R"({"name": "x", "resolution": [64, 48], "camera": {"eye": [0,0,3], "target": [0,0,0]},
          "objects": [{"mesh": {"type": "sphere"}}], "output": {"exr_buffers": ["motion_next"]}})",
       "no motion"},
      {R"({"name": "x", "resolution": [64, 48)", "test.json:1:"},
  };
  write("broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  for (const auto& c : cases) {
    const auto config = write("test.json", c.json);
    const auto r = run_percept({"render", config.string(), "--out", (dir_ / "out").string()});
    EXPECT_EQ(r.exit_code, 1) << c.expected << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const auto missing =
      run_percept({"render", (dir_ / "nope.json").string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(missing.exit_code, 2);
  const auto backend = run_percept({"render",
                                    write("ok.json", R"({"name": "ok", "resolution": [8, 8],
      "camera": {"eye": [0,0,3], "target": [0,0,0]}, "objects": [{"mesh": {"type": "sphere"}}]})")
                                        .string(),
                                    "--out", (dir_ / "out").string(), "--gl", "vulkan"});
  EXPECT_EQ(backend.exit_code, 2);
  EXPECT_NE(backend.err.find("osmesa, egl or glfw"), std::string::npos) << backend.err;
}

TEST_F(RenderCliGLTest, WarnsAboutTheCameraInsideAnObjectAndDegenerateTriangles) {
  write("sliver.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n");
  const auto config = write("inside.json", R"({"name": "inside", "resolution": [32, 24],
    "camera": {"eye": [0, 0, 0.2], "target": [0, 0, -1]},
    "objects": [{"mesh": {"type": "sphere", "radius": 1}}, {"mesh": {"type": "obj", "file": "sliver.obj"}}]})");
  const auto r =
      run_percept({"render", config.string(), "--out", (dir_ / "out").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(r.out);
  ASSERT_EQ(result["warnings"].size(), 2u) << r.out;
  const auto all = result["warnings"].dump();
  EXPECT_NE(all.find("the camera is inside object 'object1' at frame 0"), std::string::npos) << all;
  EXPECT_NE(all.find("object 'object2' has 1 degenerate triangles"), std::string::npos) << all;
}

}  // namespace
