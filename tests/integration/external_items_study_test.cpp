// Issue #16: a study of external items only (`items` in a study config, docs/studies.md). Stills,
// frame sequences (a pattern and a folder), videos (H.264 and FFV1) and original/distorted pairs
// made here are built into a study, which a second build skips without running ffmpeg at all;
// `percept serve` runs it, 30 simulated observers answer through the HTTP API, `percept analyze`
// recovers each task's ranking; `metric batch` measures the pairs (PSNR falls with the noise
// added) and `metric temporal` says that the videos are measured with optical flow only. Bad
// input is refused naming the JSON path and the file, leaving the earlier build as it was.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "failing_ffmpeg.hpp"
#include "percept/metrics/image_io.hpp"
#include "percept/render/image.hpp"
#include "process.hpp"
#include "served_study.hpp"
#include "study_protocol.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using percept::test::run_percept;

namespace {

constexpr int kW = 32, kH = 24, kFrames = 6;

json read_json(const fs::path& file) { return json::parse(std::ifstream(file)); }
std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Stripes of period `period` moving by `frame` px, plus uniform noise of ± `noise`.
percept::render::Image image(int seed, int frame, int noise = 0, int w = kW, int h = kH,
                             int bits = 8) {
  percept::render::Image im;
  im.width = w;
  im.height = h;
  im.channels = 3;
  im.bits = bits;
  std::mt19937 rng(static_cast<unsigned>(seed * 7919 + frame));
  std::uniform_int_distribution<int> n(-noise, noise);
  const std::size_t size = static_cast<std::size_t>(w * h * 3);
  if (bits == 8)
    im.data8.resize(size);
  else
    im.data16.resize(size);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const int period = 4 + seed;
        int v = ((x + frame + y / 3) % period) < period / 2 ? 40 + 20 * c : 200 - 10 * c;
        v = std::clamp(v + (noise ? n(rng) : 0), 0, 255);
        const std::size_t i = static_cast<std::size_t>((y * w + x) * 3 + c);
        if (bits == 8)
          im.data8[i] = static_cast<std::uint8_t>(v);
        else
          im.data16[i] = static_cast<std::uint16_t>(v * 257);
      }
  return im;
}

std::string frame_name(int f) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", f);
  return name;
}

class ExternalItemsStudyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("percept-items-" + std::to_string(random()));
    fs::create_directories(dir_ / "in");
    json items = json::array();
    for (int i = 0; i < 3; ++i) {  // stills
      const std::string name = "still_" + std::to_string(i);
      percept::render::write_png(dir_ / "in" / (name + ".png"), image(i, 0));
      items.push_back(
          {{"name", name}, {"group", "g" + std::to_string(i)}, {"image", "in/" + name + ".png"}});
    }
    for (int i = 0; i < 4; ++i) {  // moving: two frame sequences, two videos
      const std::string name = "clip_" + std::to_string(i);
      const fs::path frames = dir_ / "in" / name;
      fs::create_directories(frames);
      for (int f = 0; f < kFrames; ++f)
        percept::render::write_png(frames / frame_name(f), image(i, f));
      json item = {{"name", name},
                   {"group", "g" + std::to_string(i)},
                   {"label", "Clip " + std::to_string(i)}};
      if (i == 0) item["frames"] = "in/" + name + "/frame_%04d.png";
      if (i == 1) item["frames"] = "in/" + name;  // a folder of frame_%04d.png
      if (i >= 2) {
        const std::string file = "in/" + name + (i == 2 ? ".mp4" : ".mkv");
        encode(frames, dir_ / file, 5, i == 2 ? "libx264" : "ffv1");
        item["video"] = file;
      }
      items.push_back(item);
    }
    for (int i = 0; i < 4; ++i) {  // pairs: more noise, more distorted
      const std::string name = "pair_" + std::to_string(i);
      percept::render::write_png(dir_ / "in" / (name + "_o.png"), image(i, 0));
      percept::render::write_png(dir_ / "in" / (name + "_d.png"), image(i, 0, 8 + 24 * i));
      items.push_back({{"name", name},
                       {"original", "in/" + name + "_o.png"},
                       {"distorted", "in/" + name + "_d.png"}});
    }
    const json tasks = {
        percept::test::ranking_task("stills", {"still_0", "still_1", "still_2"}),
        percept::test::ranking_task("motion", {"clip_0", "clip_1", "clip_2", "clip_3"}),
        percept::test::ranking_task("distortion", {"pair_0", "pair_1", "pair_2", "pair_3"},
                                    "column_ranking", "distortion")};
    std::ofstream(dir_ / "protocol.json") << percept::test::study_protocol(tasks).dump();
    config_ = {{"format", "percept-study-config/1"},
               {"study_id", "items"},
               {"description", "files made elsewhere, ranked"},
               {"protocol", "protocol.json"},
               {"resolution", {kW, kH}},
               {"fps", 5},
               {"frame_count", kFrames},
               {"video", {{"webm", false}, {"lossless", true}}},
               {"metrics", {"psnr", "ssim"}},
               {"items", items}};
  }
  void TearDown() override { fs::remove_all(dir_); }

  void encode(const fs::path& frames, const fs::path& out, int fps, const std::string& codec) {
    const auto r = percept::test::run_process(
        "/usr/bin/ffmpeg", {"-v", "error", "-y", "-framerate", std::to_string(fps), "-i",
                            (frames / "frame_%04d.png").string(), "-c:v", codec, "-pix_fmt",
                            codec == "ffv1" ? "bgr0" : "yuv444p", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  percept::test::ProcessResult build(const std::vector<std::string>& extra = {}) {
    std::ofstream(dir_ / "study.json") << config_.dump(1);
    std::vector<std::string> args = {
        "study",  "build",  (dir_ / "study.json").string(), "--out", (dir_ / "work/study").string(),
        "--json", "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_percept(args);
  }
  // A refused build: the message names every part of `what`, the earlier build is untouched.
  void expect_refused(const std::vector<std::string>& what,
                      const std::vector<std::string>& extra = {}) {
    const std::string before = read_bytes(dir_ / "work/study/manifest.json");
    const auto r = build(extra);
    EXPECT_NE(r.exit_code, 0);
    for (const auto& w : what) EXPECT_NE(r.err.find(w), std::string::npos) << w << "\n" << r.err;
    EXPECT_EQ(read_bytes(dir_ / "work/study/manifest.json"), before) << "the manifest changed";
    EXPECT_FALSE(fs::exists(dir_ / "work/study/.external-scratch"));
  }
  std::size_t item_index(const std::string& name) const {
    for (std::size_t i = 0; i < config_["items"].size(); ++i)
      if (config_["items"][i]["name"] == name) return i;
    return 0;
  }
  fs::path dir_;
  json config_;
};

TEST_F(ExternalItemsStudyTest, BuildsSkipsServesAndTheAnalysisRecoversTheRankings) {
  auto r = build();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["built"], 11);
  const fs::path study = dir_ / "work/study";
  std::map<std::string, json> items;
  const json manifest = read_json(study / "manifest.json");
  for (const auto& item : manifest["items"]) items[item["id"]] = item;
  ASSERT_EQ(items.size(), 11u);
  EXPECT_EQ(items["still_1"]["kind"], "still");
  EXPECT_EQ(items["still_1"]["group"], "g1");
  EXPECT_EQ(items["pair_2"]["kind"], "pair");
  EXPECT_EQ(items["pair_2"]["label"], "pair_2");
  for (const char* id : {"clip_0", "clip_1", "clip_2", "clip_3"}) {
    const json& clip = items[id];
    EXPECT_EQ(clip["kind"], "video") << id;
    EXPECT_EQ(clip["attributes"]["frames"], kFrames) << id;
    EXPECT_EQ(clip["attributes"]["fps"], 5) << id;
    EXPECT_EQ(clip["attributes"]["motion"], "flow") << id;
    EXPECT_EQ(clip["attributes"]["external"], true) << id;
    EXPECT_TRUE(clip["files"].contains("mp4") && clip["files"].contains("lossless") &&
                !clip["files"].contains("webm"))
        << id;
  }
  for (const auto& [id, item] : items)
    for (const auto& [role, file] : item["files"].items())
      EXPECT_TRUE(fs::exists(study / file["path"].get<std::string>())) << id << " " << role;
  // Frames and the lossless FFV1 video keep the pixels: the folder item's frame 3 as given.
  EXPECT_EQ(read_bytes(study / "items/clip_1/frames/frame_0003.png"),
            read_bytes(dir_ / "in/clip_1/frame_0003.png"));
  const auto pair = percept::metrics::read_luma(study / "items/pair_0/pair.png");
  EXPECT_EQ(pair.width, 2 * kW + 16);

  // The pairs' metrics: metrics.csv as `metric batch` writes it; PSNR falls with the noise.
  const auto batch =
      run_percept({"metric", "batch", (study / "manifest.json").string(), "--metrics", "psnr,ssim",
                   "--out", (dir_ / "batch.csv").string(), "--quiet"});
  ASSERT_EQ(batch.exit_code, 0) << batch.err;
  EXPECT_EQ(read_bytes(dir_ / "batch.csv"), read_bytes(study / "metrics.csv"));
  std::ifstream csv(study / "metrics.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "id,group,psnr,ssim");
  double previous = 1e9;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(std::getline(csv, line));
    EXPECT_EQ(line.rfind("pair_" + std::to_string(i) + ",pair_" + std::to_string(i) + ",", 0), 0u)
        << line;
    const double psnr = std::stod(line.substr(line.find(',', line.find(',') + 1) + 1));
    EXPECT_LT(psnr, previous) << line;
    previous = psnr;
  }

  // Unchanged: every item skipped, and no ffmpeg or ffprobe runs (a stand-in that leaves a mark).
  {
    const percept::test::FailingFfmpeg ffmpeg(dir_);
    r = build();
    EXPECT_FALSE(ffmpeg.ran()) << "ffmpeg ran on unchanged inputs";
  }
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["built"], 0);
  EXPECT_EQ(json::parse(r.out)["skipped"], 11);

  // The temporal measures of arbitrary videos: optical flow only, and they say so.
  const auto temporal =
      run_percept({"metric", "temporal", (study / "manifest.json").string(), "--out",
                   (dir_ / "temporal").string(), "--flow", "dis_fast", "--json", "--quiet"});
  ASSERT_EQ(temporal.exit_code, 0) << temporal.err;
  const json measured = read_json(dir_ / "temporal/temporal.json")["stimuli"];
  EXPECT_EQ(measured.size(), 7u);  // the stills and clips (pairs are batch metrics' items)
  for (const auto& s : measured) {
    const bool clip = s["id"].get<std::string>().rfind("clip_", 0) == 0;
    EXPECT_EQ(s["motion"], clip ? "flow" : "none") << s["id"];
    EXPECT_TRUE(s["coherence"].is_null()) << s["id"];
    if (clip) {
      EXPECT_TRUE(s["residual"].is_number()) << s["id"];
    }
  }
  const json printed = json::parse(temporal.out);
  for (const auto& s : printed["stimuli"])
    if (s["id"].get<std::string>().rfind("clip_", 0) == 0) {
      EXPECT_EQ(s["motion"], "flow");
    }

  // A video file given directly: every frame, optical flow only, as the text output says.
  const auto direct = run_percept({"metric", "temporal", (dir_ / "in/clip_2.mp4").string(), "--out",
                                   (dir_ / "direct").string(), "--flow", "dis_fast"});
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  EXPECT_NE(direct.out.find("0 against their exact motion, 1 with optical flow only"),
            std::string::npos)
      << direct.out;
  const json one = read_json(dir_ / "direct/temporal.json")["stimuli"][0];
  const auto mkv = run_percept({"metric", "temporal", (dir_ / "in/clip_3.mkv").string(), "--out",
                                (dir_ / "direct-mkv").string()});
  EXPECT_NE(mkv.err.find("give a frames folder"), std::string::npos) << mkv.err;
  EXPECT_EQ(one["frames"], kFrames);
  EXPECT_EQ(one["motion"], "flow");
  EXPECT_TRUE(one["residual"].is_number());

  // Observers whose latent scale orders each task; the analysis must recover the orders.
  const std::map<std::string, std::vector<std::string>> order = {
      {"stills", {"still_2", "still_0", "still_1"}},
      {"motion", {"clip_1", "clip_3", "clip_0", "clip_2"}},
      {"distortion", {"pair_0", "pair_1", "pair_2", "pair_3"}}};  // least distorted first
  std::map<std::string, percept::sim::ObserverModel> models;
  for (const auto& [task, ids] : order) {
    for (std::size_t i = 0; i < ids.size(); ++i)
      models[task].latent[ids[i]] = 1.5 - static_cast<double>(i);
    models[task].sigma = 0.5;
  }
  fs::path responses;
  {
    percept::sim::ServedStudy served(dir_ / "work");
    percept::sim::RunOptions o;
    o.observers = 30;
    o.threads = 4;
    o.seed = 5;
    EXPECT_EQ(served.run_observers(models, o).participants, 30u);
    responses = served.export_responses();
    served.stop();
  }
  const auto a =
      run_percept({"analyze", responses.string(), "--out", (dir_ / "analysis").string(),
                   "--manifest", (study / "manifest.json").string(), "--bootstrap", "20"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const json res = read_json(dir_ / "analysis/results.json");
  ASSERT_EQ(res["tasks"].size(), 3u);
  for (const auto& t : res["tasks"]) {
    const auto& ids = order.at(t["task"]);
    std::vector<std::pair<double, std::string>> z;
    for (std::size_t i = 0; i < t["items"].size(); ++i)
      z.emplace_back(-t["thesis"]["z"][i].get<double>(), t["items"][i]);
    std::sort(z.begin(), z.end());
    ASSERT_EQ(z.size(), ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(z[i].second, ids[i]) << t["task"];
  }
}

TEST_F(ExternalItemsStudyTest, RefusesBadInputNamingFileAndJsonPath) {
  ASSERT_EQ(build().exit_code, 0);
  const std::size_t seq = item_index("clip_0"), folder = item_index("clip_1"),
                    mkv = item_index("clip_3"), still = item_index("still_0"),
                    pair = item_index("pair_1");
  const std::string at_seq = "/items/" + std::to_string(seq) + "/frames";
  const fs::path f2 = dir_ / "in/clip_0" / frame_name(2);
  // A missing frame in the middle; one frame too many; one too few.
  fs::rename(f2, dir_ / "f2.png");
  expect_refused({at_seq, "missing frame " + f2.string() + " (frame 3 exists)"});
  fs::rename(dir_ / "f2.png", f2);
  percept::render::write_png(dir_ / "in/clip_1" / frame_name(kFrames), image(1, kFrames));
  expect_refused({"/items/" + std::to_string(folder) + "/frames",
                  "more frames than the study's frame_count (6)"});
  fs::remove(dir_ / "in/clip_1" / frame_name(kFrames));
  fs::remove(dir_ / "in/clip_0" / frame_name(kFrames - 1));
  expect_refused({at_seq, "missing frame", "(the study's frame_count is 6)"});
  percept::render::write_png(dir_ / "in/clip_0" / frame_name(kFrames - 1), image(0, kFrames - 1));
  // Wrong size: against the study's resolution, within a sequence, a pair's two images.
  percept::render::write_png(dir_ / "in/still_0.png", image(0, 0, 0, 30, kH));
  expect_refused(
      {"/items/" + std::to_string(still) + "/image",
       (dir_ / "in/still_0.png").string() + " is 30x24, the study's resolution is 32x24"});
  percept::render::write_png(dir_ / "in/still_0.png", image(0, 0));
  config_.erase("resolution");
  percept::render::write_png(dir_ / "in/clip_0" / frame_name(4), image(0, 4, 0, kW, 26));
  expect_refused({at_seq, frame_name(4) + " is 32x26, its first frame is 32x24"});
  percept::render::write_png(dir_ / "in/clip_0" / frame_name(4), image(0, 4));
  percept::render::write_png(dir_ / "in/pair_1_d.png", image(1, 0, 0, kW, 20));
  expect_refused(
      {"/items/" + std::to_string(pair) + "/distorted", "pair_1_d.png is 32x20, its original"});
  // 16-bit against the study's 8-bit.
  percept::render::write_png(dir_ / "in/pair_1_d.png", image(1, 0, 0, kW, kH, 16));
  expect_refused(
      {"/items/" + std::to_string(pair) + "/distorted", "pair_1_d.png has 16-bit channels"});
  percept::render::write_png(dir_ / "in/pair_1_d.png", image(1, 0, 32));
  // A video of another frame rate, one with too few frames, one that is missing.
  const std::string at_mkv = "/items/" + std::to_string(mkv) + "/video";
  encode(dir_ / "in/clip_3", dir_ / "in/clip_3.mkv", 10, "ffv1");
  expect_refused({at_mkv, "clip_3.mkv runs at 10.000000 fps, the study's fps is 5.000000"});
  fs::remove(dir_ / "in/clip_3" / frame_name(kFrames - 1));
  encode(dir_ / "in/clip_3", dir_ / "in/clip_3.mkv", 5, "ffv1");
  expect_refused({at_mkv, "clip_3.mkv has 5 frames, the study's frame_count is 6"});
  fs::remove(dir_ / "in/clip_3.mkv");
  expect_refused({at_mkv, "missing file " + (dir_ / "in/clip_3.mkv").string()});
  // An unknown placeholder; a preview of files that cannot be scaled.
  config_["items"][still]["image"] = "in/{scene}.png";
  expect_refused({"/items/" + std::to_string(still) + "/image", "unknown placeholder '{scene}'"});
  config_["items"][still]["image"] = "in/still_0.png";
  expect_refused({"has no --preview"}, {"--preview", "0.5"});
}

}  // namespace

namespace {

// examples/external_items/run_example.sh (docs/studies.md): NumPy makes the files, the study is
// built from them; the pairs' PSNR falls with the blur and the loops' residual (optical flow
// only) rises with the flicker.
TEST(ExternalItemsExample, BuildsAndItsMeasuresFollowTheDistortions) {
  if (percept::test::run_process("/usr/bin/python3", {"-c", "import numpy"}).exit_code != 0)
    GTEST_SKIP() << "python3-numpy is not installed (scripts/install-deps.sh: test group)";
  std::random_device random;
  const fs::path work =
      fs::temp_directory_path() / ("percept-items-ex-" + std::to_string(random()));
  const fs::path script = fs::path(PERCEPT_SOURCE_DIR) / "examples/external_items/run_example.sh";
  const auto run = percept::test::run_process(
      "/usr/bin/env", {std::string("PERCEPT=") + PERCEPT_EXECUTABLE, "PYTHON=/usr/bin/python3",
                       "/bin/sh", script.string(), work.string()});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const json manifest = read_json(work / "study/manifest.json");
  EXPECT_EQ(manifest["items"].size(), 7u);
  std::ifstream csv(work / "study/metrics.csv");
  std::string line;
  std::getline(csv, line);
  double previous = 1e9;
  for (int r = 1; r <= 4; ++r) {
    ASSERT_TRUE(std::getline(csv, line));
    const double psnr = std::stod(line.substr(line.find(',', line.find(',') + 1) + 1));
    EXPECT_LT(psnr, previous) << line;
    previous = psnr;
  }
  const auto t =
      run_percept({"metric", "temporal", (work / "study/manifest.json").string(), "--out",
                   (work / "temporal").string(), "--flow", "dis_fast", "--quiet"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  std::map<std::string, double> residual;
  const json temporal = read_json(work / "temporal/temporal.json");
  for (const auto& s : temporal["stimuli"]) {
    EXPECT_EQ(s["motion"], "flow");
    residual[s["id"]] = s["residual"].get<double>();
  }
  EXPECT_LT(residual.at("flicker_0"), residual.at("flicker_1"));
  EXPECT_LT(residual.at("flicker_1"), residual.at("flicker_2"));
  fs::remove_all(work);
}

}  // namespace
