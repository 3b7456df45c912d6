#include "external_files.hpp"

#include <cstdio>
#include <fstream>

#include "output/manifest.hpp"
#include "output/process.hpp"
#include "output/video.hpp"
#include "percept/core/errors.hpp"
#include "percept/metrics/image_io.hpp"

namespace percept::study {
namespace fs = std::filesystem;
using nlohmann::json;

fs::path frame_file(const fs::path& pattern, int frame) {
  char name[4096];
  std::snprintf(name, sizeof name, pattern.string().c_str(), frame);
  return name;
}

PngCheck check_png(const fs::path& file, int bits) {
  PngCheck check;
  metrics::RawImage image;
  try {
    image = metrics::read_image(file);
  } catch (const RuntimeError&) {
    check.error = file.string() + " is not a readable PNG";
    return check;
  }
  check.width = image.width;
  check.height = image.height;
  if (image.bits != bits) {
    check.error = file.string() + " has " +
                  (image.bits == 0 ? std::string("float") : std::to_string(image.bits) + "-bit") +
                  " channels, the study's frames are " + std::to_string(bits) + "-bit";
    return check;
  }
  if (image.channels != 1 && image.channels != 3 && image.channels != 4) {
    check.error = file.string() + " has " + std::to_string(image.channels) +
                  " channels; expected gray, RGB or opaque RGBA";
    return check;
  }
  if (image.channels == 4) {
    const std::size_t pixels =
        static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    const double opaque = bits == 16 ? 65535 : 255;
    for (std::size_t p = 0; p < pixels; ++p) {
      const double a = image.values[4 * p + 3];
      if (a != opaque) {
        check.error = file.string() + " has transparent pixels (alpha " +
                      std::to_string(static_cast<unsigned>(a)) + " at pixel " +
                      std::to_string(p % static_cast<std::size_t>(image.width)) + ", " +
                      std::to_string(p / static_cast<std::size_t>(image.width)) +
                      "); frames must be opaque";
        return check;
      }
    }
  }
  return check;
}

double video_fps(const fs::path& video, const fs::path& scratch) {
  const fs::path report = scratch / "ffprobe.json";
  // ffprobe beside the ffmpeg in use ($PERCEPT_FFMPEG), else on PATH.
  const fs::path ffmpeg = render::ffmpeg_program();
  const std::string ffprobe =
      ffmpeg.has_parent_path() ? (ffmpeg.parent_path() / "ffprobe").string() : "ffprobe";
  const auto r = render::run_program(
      ffprobe, {"-v", "error", "-select_streams", "v:0", "-show_entries", "stream=r_frame_rate",
                "-of", "json", "-o", report.string(), video.string()});
  if (r.exit_code != 0) return 0;
  std::ifstream in(report);
  const json j = json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("streams") || j["streams"].empty()) return 0;
  const std::string rate = j["streams"][0].value("r_frame_rate", "0/1");
  try {
    const auto bar = rate.find('/');
    const double num = std::stod(rate.substr(0, bar));
    const double den = bar == std::string::npos ? 1.0 : std::stod(rate.substr(bar + 1));
    return den > 0 ? num / den : 0;
  } catch (const std::exception&) {
    return 0;
  }
}

int decode_video(const fs::path& video, const fs::path& dir, int bits) {
  const auto r =
      render::run_program(render::ffmpeg_program(),
                          {"-nostdin", "-y", "-loglevel", "error", "-i", video.string(), "-vsync",
                           "passthrough", "-start_number", "0", "-pix_fmt",
                           bits == 16 ? "rgb48be" : "rgb24", (dir / "frame_%04d.png").string()});
  if (r.exit_code != 0) return -1;
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir)) count += e.path().extension() == ".png";
  return count;
}

int count_frames(const fs::path& pattern, int& gap) {
  int n = 0;
  while (fs::is_regular_file(frame_file(pattern, n))) ++n;
  // A frame above the first missing one: the pattern's prefix and suffix around digits only.
  gap = -1;
  const std::string name = pattern.filename().string();
  const auto percent = name.find('%'), d = name.find('d', percent);
  const std::string prefix = name.substr(0, percent), suffix = name.substr(d + 1);
  const fs::path folder = pattern.parent_path().empty() ? fs::path(".") : pattern.parent_path();
  if (!fs::is_directory(folder)) return n;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string f = e.path().filename().string();
    if (f.size() <= prefix.size() + suffix.size() || f.compare(0, prefix.size(), prefix) != 0 ||
        f.compare(f.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string digits = f.substr(prefix.size(), f.size() - prefix.size() - suffix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const int frame = std::stoi(digits);
    if (frame > n && (gap < 0 || frame < gap)) gap = frame;
  }
  return n;
}

void encode_outputs(const fs::path& pattern, double fps, const render::VideoSettings& video,
                    const fs::path& dir, const std::string& base) {
  fs::copy_file(frame_file(pattern, 0), dir / "poster.png", fs::copy_options::overwrite_existing);
  if (video.mp4)
    render::encode_video(render::VideoKind::mp4, pattern, fps, video, dir / (base + ".mp4"));
  if (video.webm)
    render::encode_video(render::VideoKind::webm, pattern, fps, video, dir / (base + ".webm"));
  if (video.lossless)
    render::encode_video(render::VideoKind::lossless, pattern, fps, video,
                         dir / (base + "_lossless.mkv"));
}

json output_files(const fs::path& out, const fs::path& dir, const std::string& base,
                  const render::VideoSettings& video, const fs::path& frames, int count) {
  json files = json::object();
  files["poster"] = render::file_entry(out, dir / "poster.png");
  if (video.mp4) files["mp4"] = render::file_entry(out, dir / (base + ".mp4"));
  if (video.webm) files["webm"] = render::file_entry(out, dir / (base + ".webm"));
  if (video.lossless) files["lossless"] = render::file_entry(out, dir / (base + "_lossless.mkv"));
  files["frames"] = {{"path", fs::relative(frames, out).generic_string() + "/"},
                     {"count", count},
                     {"pattern", "frame_%04d.png"}};
  return files;
}

}  // namespace percept::study
