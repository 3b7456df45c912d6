#include "output/video.hpp"

#include <cstdlib>
#include <sstream>

#include "output/process.hpp"
#include "percept/core/errors.hpp"

namespace percept::render {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

std::string ffmpeg_program() {
  const char* env = std::getenv("PERCEPT_FFMPEG");
  return env && *env ? env : "ffmpeg";
}

void encode_video(VideoKind kind, const std::filesystem::path& pattern, double fps,
                  const VideoSettings& settings, const std::filesystem::path& out) {
  std::vector<std::string> args = {
      "-nostdin",      "-y", "-loglevel", "error",         "-framerate", number(fps),
      "-start_number", "0",  "-i",        pattern.string()};
  const std::string even = "pad=ceil(iw/2)*2:ceil(ih/2)*2";
  // Deterministic output: no encoder threads racing, no timestamps in the container.
  switch (kind) {
    case VideoKind::mp4:
      args.insert(args.end(),
                  {"-vf",       even,         "-c:v",          "libx264",
                   "-preset",   "medium",     "-crf",          std::to_string(settings.h264_crf),
                   "-pix_fmt",  "yuv420p",    "-threads",      "1",
                   "-movflags", "+faststart", "-map_metadata", "-1",
                   "-fflags",   "+bitexact",  "-flags:v",      "+bitexact"});
      break;
    case VideoKind::webm:
      args.insert(args.end(), {"-vf",           even,        "-c:v",
                               "libvpx-vp9",    "-crf",      std::to_string(settings.vp9_crf),
                               "-b:v",          "0",         "-pix_fmt",
                               "yuv420p",       "-row-mt",   "0",
                               "-threads",      "1",         "-deadline",
                               "good",          "-cpu-used", "4",
                               "-map_metadata", "-1",        "-fflags",
                               "+bitexact",     "-flags:v",  "+bitexact"});
      break;
    case VideoKind::lossless:
      args.insert(args.end(),
                  {"-c:v", "ffv1", "-level", "3", "-pix_fmt", "bgr0", "-threads", "1",
                   "-map_metadata", "-1", "-fflags", "+bitexact", "-flags:v", "+bitexact"});
      break;
  }
  args.push_back(out.string());
  const auto program = ffmpeg_program();
  const auto outcome = run_program(program, args);
  if (outcome.exit_code != 0) {
    std::string why = outcome.error_output;
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    const auto newline = why.rfind('\n');
    if (newline != std::string::npos) why = why.substr(newline + 1);
    throw RuntimeError("ffmpeg failed to encode " + out.string() + " (exit " +
                       std::to_string(outcome.exit_code) + "): " + why);
  }
}

}  // namespace percept::render
