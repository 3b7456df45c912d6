#include "external_items.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "external_files.hpp"
#include "output/manifest.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/log.hpp"
#include "percept/core/sha256.hpp"
#include "percept/metrics/image_io.hpp"
#include "percept/render/image.hpp"

namespace percept::study {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kBits = 8;      // what the study's pages show, as for rendered frames
constexpr int kPairGap = 16;  // px of white between a pair's two images (as the fractalization)

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

[[noreturn]] void fail(const StudyConfig& config, const ExternalItem& item, const std::string& key,
                       const std::string& what) {
  throw ConfigError(config.file.string() + " at " + item.where + "/" + key + ": " + what);
}

render::VideoSettings video_settings(const json& video) {
  render::VideoSettings v;
  v.mp4 = video.value("mp4", true);
  v.webm = video.value("webm", true);
  v.lossless = video.value("lossless", false);
  v.h264_crf = static_cast<int>(video.value("h264_crf", 18.0));
  v.vp9_crf = static_cast<int>(video.value("vp9_crf", 31.0));
  return v;
}

// One readable 8-bit PNG of the item's size (the first file's, or the study's resolution).
void check_image(const StudyConfig& config, const ExternalItem& item, const std::string& key,
                 const fs::path& file, ItemInput& in, const std::string& first) {
  if (!fs::is_regular_file(file)) fail(config, item, key, "missing file " + file.string());
  const PngCheck png = check_png(file, kBits);
  if (png.width == 0) fail(config, item, key, png.error);
  if (in.width == 0 && config.check_resolution &&
      (png.width != config.width || png.height != config.height))
    fail(config, item, key,
         file.string() + " is " + size_text(png.width, png.height) +
             ", the study's resolution is " + size_text(config.width, config.height));
  if (in.width == 0) {
    in.width = png.width;
    in.height = png.height;
  } else if (png.width != in.width || png.height != in.height) {
    fail(config, item, key,
         file.string() + " is " + size_text(png.width, png.height) + ", " + first + " is " +
             size_text(in.width, in.height));
  }
  if (!png.error.empty()) fail(config, item, key, png.error);
}

void check_count(const StudyConfig& config, const ExternalItem& item, const fs::path& source,
                 int count) {
  if (config.frame_count > 0 && count != config.frame_count)
    fail(config, item, item.kind,
         source.string() + " has " + std::to_string(count) +
             " frames, the study's frame_count is " + std::to_string(config.frame_count));
}

void check_sequence(const StudyConfig& config, const ExternalItem& item, ItemInput& in) {
  const fs::path& pattern = item.input;
  int gap = -1;
  const int n = count_frames(pattern, gap);
  if (n == 0) fail(config, item, "frames", "missing frame " + frame_file(pattern, 0).string());
  if (gap >= 0)
    fail(config, item, "frames",
         "missing frame " + frame_file(pattern, n).string() + " (frame " + std::to_string(gap) +
             " exists)");
  if (config.frame_count > 0 && n < config.frame_count)
    fail(config, item, "frames",
         "missing frame " + frame_file(pattern, n).string() + " (the study's frame_count is " +
             std::to_string(config.frame_count) + ")");
  if (config.frame_count > 0 && n > config.frame_count)
    fail(config, item, "frames",
         frame_file(pattern, config.frame_count).string() +
             " exists: more frames than the study's frame_count (" +
             std::to_string(config.frame_count) + ")");
  in.count = n;
  for (int f = 0; f < n; ++f) in.frames.push_back(frame_file(pattern, f));
}

void check_video(const StudyConfig& config, const ExternalItem& item, ItemInput& in,
                 const fs::path& scratch) {
  const fs::path decoded = scratch / item.name;
  fs::remove_all(decoded);
  fs::create_directories(decoded);
  const double fps = video_fps(item.input, decoded);
  if (fps <= 0) fail(config, item, "video", item.input.string() + " is not a readable video");
  if (std::abs(fps - config.fps) > 1e-6 * config.fps)
    fail(config, item, "video",
         item.input.string() + " runs at " + std::to_string(fps) + " fps, the study's fps is " +
             std::to_string(config.fps));
  const int n = decode_video(item.input, decoded, kBits);
  if (n <= 0) fail(config, item, "video", item.input.string() + " is not a readable video");
  check_count(config, item, item.input, n);
  in.count = n;
  for (int f = 0; f < n; ++f) in.frames.push_back(frame_file(decoded / "frame_%04d.png", f));
}

// Inputs and every setting the checks and outputs depend on. A video is hashed as a file, so an
// unchanged one is not decoded again.
std::string inputs_hash(const StudyConfig& config, const ExternalItem& item,
                        const std::vector<fs::path>& files) {
  std::ostringstream text;
  text << "item " << item.name << ' ' << item.kind << ' ' << kBits;
  if (config.check_resolution) text << " resolution " << size_text(config.width, config.height);
  if (item.kind == "video" || item.kind == "frames") {
    const auto v = video_settings(config.video);
    text << " fps " << config.fps << " frame_count " << config.frame_count << " loop " << item.loop
         << " video " << v.mp4 << v.webm << v.lossless << ' ' << v.h264_crf << ' ' << v.vp9_crf;
  }
  for (const auto& f : files) text << '\n' << sha256_file(f);
  return sha256_hex(text.str());
}

fs::path item_dir(const ExternalItem& item, const fs::path& out) {
  return out / "items" / item.name;
}

// The stamp of this hash and every file the recorded item names.
bool is_current(const std::string& hash, const fs::path& dir, const fs::path& out) {
  std::string previous;
  if (std::ifstream s(dir / "inputs.sha256"); s) std::getline(s, previous);
  if (previous != hash || !fs::exists(dir / "item.json")) return false;
  std::ifstream in(dir / "item.json");
  const json item = json::parse(in, nullptr, false);
  if (!item.is_object() || !item.contains("files")) return false;
  for (const auto& [role, file] : item["files"].items()) {
    if (!file.is_object() || !file.contains("path")) return false;
    if (role == "frames") {
      for (int f = 0; f < file.value("count", 0); ++f)
        if (!fs::exists(frame_file(out / file["path"].get<std::string>() / "frame_%04d.png", f)))
          return false;
    } else if (!fs::exists(out / file["path"].get<std::string>())) {
      return false;
    }
  }
  return true;
}

// original | gap | distorted on white, RGB (gray inputs repeated); both are 8-bit (checked).
render::Image side_by_side(const metrics::RawImage& a, const metrics::RawImage& b) {
  render::Image pair;
  pair.width = a.width + kPairGap + b.width;
  pair.height = std::max(a.height, b.height);
  pair.channels = 3;
  pair.bits = 8;
  pair.data8.assign(static_cast<std::size_t>(pair.width) * pair.height * 3, 255);
  auto paste = [&](const metrics::RawImage& image, int x0) {
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < 3; ++c) {
          const int source = image.channels < 3 ? 0 : c;
          pair.data8[(static_cast<std::size_t>(y) * pair.width + x0 + x) * 3 + c] =
              static_cast<std::uint8_t>(
                  image.values[(static_cast<std::size_t>(y) * image.width + x) * image.channels +
                               source]);
        }
  };
  paste(a, 0);
  paste(b, a.width + kPairGap);
  return pair;
}

}  // namespace

std::vector<ItemInput> check_items(const StudyConfig& config, const fs::path& scratch,
                                   const fs::path& out, bool force) {
  std::vector<ItemInput> inputs;
  for (const auto& item : config.items) {
    ItemInput in;
    in.item = &item;
    std::vector<fs::path> files;
    if (item.kind == "frames") {
      check_sequence(config, item, in);
      files = in.frames;
    } else {
      files = {item.input};
      if (item.kind == "pair") files.push_back(item.distorted);
      const std::string key = item.kind == "pair" ? "original" : item.kind;
      if (!fs::is_regular_file(item.input))
        fail(config, item, key, "missing file " + item.input.string());
      if (item.kind == "pair" && !fs::is_regular_file(item.distorted))
        fail(config, item, "distorted", "missing file " + item.distorted.string());
    }
    in.hash = inputs_hash(config, item, files);
    in.current = !force && is_current(in.hash, item_dir(item, out), out);
    if (!in.current) {
      if (item.kind == "image") {
        check_image(config, item, "image", item.input, in, "");
      } else if (item.kind == "pair") {
        check_image(config, item, "original", item.input, in, "");
        check_image(config, item, "distorted", item.distorted, in,
                    "its original " + item.input.string());
      } else {
        if (item.kind == "video") check_video(config, item, in, scratch);
        for (const auto& f : in.frames)
          check_image(config, item, item.kind, f, in, "its first frame");
      }
    }
    inputs.push_back(std::move(in));
  }
  return inputs;
}

ItemOutcome import_item(const StudyConfig& config, const ItemInput& in, const fs::path& out) {
  const auto start = std::chrono::steady_clock::now();
  const ExternalItem& item = *in.item;
  const fs::path dir = item_dir(item, out);
  ItemOutcome outcome;
  json record;  // the item without id, label and group: read back while current
  if (in.current) {
    std::ifstream s(dir / "item.json");
    record = json::parse(s);
    outcome.skipped = true;
    log::info("study: item " + item.name + " is current, not imported");
  } else {
    fs::remove_all(dir);
    fs::create_directories(dir);
    json attributes = {{"width", in.width}, {"height", in.height}, {"external", true}};
    json files;
    std::string kind;
    if (item.kind == "image") {
      kind = "still";
      fs::copy_file(item.input, dir / (item.name + ".png"));
      files = {{"image", render::file_entry(out, dir / (item.name + ".png"))}};
      attributes["motion"] = "none";
    } else if (item.kind == "pair") {
      kind = "pair";
      fs::copy_file(item.input, dir / "original.png");
      fs::copy_file(item.distorted, dir / "distorted.png");
      render::write_png(dir / "pair.png", side_by_side(metrics::read_image(item.input),
                                                       metrics::read_image(item.distorted)));
      files = {{"original", render::file_entry(out, dir / "original.png")},
               {"distorted", render::file_entry(out, dir / "distorted.png")},
               {"pair", render::file_entry(out, dir / "pair.png")}};
    } else {
      kind = "video";
      const fs::path pattern = dir / "frames" / "frame_%04d.png";
      fs::create_directories(dir / "frames");
      for (std::size_t f = 0; f < in.frames.size(); ++f)
        fs::copy_file(in.frames[f], frame_file(pattern, static_cast<int>(f)));
      const auto video = video_settings(config.video);
      encode_outputs(pattern, config.fps, video, dir, item.name);
      files = output_files(out, dir, item.name, video, dir / "frames", in.count);
      attributes["frames"] = in.count;
      attributes["fps"] = config.fps;
      attributes["loop"] = item.loop;
      attributes["motion"] = "flow";  // no scene behind it: the metrics use optical flow only
    }
    attributes["source"] = item.kind;
    record = {{"kind", kind}, {"attributes", attributes}, {"files", files}};
    std::ofstream(dir / "item.json") << record.dump(1) << "\n";
    std::ofstream(dir / "inputs.sha256") << in.hash << "\n";
    log::info("study: imported item " + item.name);
  }
  outcome.item = {{"id", item.name},
                  {"label", item.label},
                  {"group", item.group},
                  {"kind", record["kind"]},
                  {"attributes", record["attributes"]},
                  {"files", record["files"]}};
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace percept::study
