// The render verb's work: hash, skip-unchanged, frames → PNG (+ EXR), videos, manifest.
#include <chrono>
#include <cstdio>
#include <sstream>

#include "methods/registry.hpp"
#include "output/manifest.hpp"
#include "output/video.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/log.hpp"
#include "percept/core/progress.hpp"
#include "percept/core/sha256.hpp"
#include "percept/core/version.hpp"
#include "percept/formats/manifest.hpp"
#include "percept/formats/version.hpp"
#include "percept/render/frame_renderer.hpp"
#include "percept/render/render.hpp"

namespace percept::render {
namespace fs = std::filesystem;
namespace {

std::string frame_name(int frame, const char* extension) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%04d.%s", frame, extension);
  return name;
}

// EXR channel names and values per buffer (row 0 at the top, as in the PNG frames).
void write_buffer_exr(const fs::path& file, const GBufferImages& g, Buffer buffer) {
  const int w = g.width, h = g.height;
  switch (buffer) {
    case Buffer::depth:
      return write_exr(file, w, h, {"Z"}, g.depth);
    case Buffer::normal:
      return write_exr(file, w, h, {"N.X", "N.Y", "N.Z"}, g.normal);
    case Buffer::object_id:
      return write_exr(file, w, h, {"object_id"}, g.object_id);
    case Buffer::triangle_id:
      return write_exr(file, w, h, {"triangle_id"}, g.triangle_id);
    case Buffer::object_position:
      return write_exr(file, w, h, {"P.X", "P.Y", "P.Z"}, g.object_position);
    case Buffer::uv:
      return write_exr(file, w, h, {"uv.U", "uv.V"}, g.uv);
    case Buffer::diffuse:
      return write_exr(file, w, h, {"Y"}, g.diffuse);
    case Buffer::albedo:
      return write_exr(file, w, h, {"R", "G", "B"}, g.albedo);
    case Buffer::motion_prev:
      return write_exr(file, w, h, {"motion.X", "motion.Y", "visible.Y"}, g.motion_prev);
    case Buffer::motion_next:
      return write_exr(file, w, h, {"motion.X", "motion.Y", "visible.Y"}, g.motion_next);
    case Buffer::count:
      break;
  }
}

}  // namespace

std::string config_hash(const Scene& scene) {
  std::string text = scene.canonical.dump();
  text += "\n";
  text += kRendererRevision;
  text += "\n";
  text += version();
  for (const auto& input : scene.inputs) {
    text += '\n';
    text += sha256_file(input);
  }
  return sha256_hex(text);
}

std::vector<int> parse_frame_list(const std::string& text, int count) {
  std::vector<int> frames;
  std::stringstream in(text);
  std::string part;
  auto number = [&](const std::string& s) {
    std::size_t used = 0;
    int value = -1;
    try {
      value = std::stoi(s, &used);
    } catch (...) {
      used = 0;
    }
    if (used != s.size() || s.empty() || value < 0 || value >= count)
      throw UsageError("--frames: '" + s + "' is not a frame number in [0, " +
                       std::to_string(count - 1) + "]");
    return value;
  };
  while (std::getline(in, part, ',')) {
    const auto dash = part.find('-');
    if (dash == std::string::npos) {
      frames.push_back(number(part));
    } else {
      const int a = number(part.substr(0, dash)), b = number(part.substr(dash + 1));
      if (b < a) throw UsageError("--frames: range '" + part + "' runs backwards");
      for (int f = a; f <= b; ++f) frames.push_back(f);
    }
  }
  if (frames.empty()) throw UsageError("--frames needs at least one frame");
  return frames;
}

nlohmann::json RenderResult::to_json() const {
  nlohmann::json out = {{"skipped", skipped},
                        {"config_hash", config_hash},
                        {"frames", frames_rendered},
                        {"seconds", seconds},
                        {"render_seconds", render_seconds},
                        {"encode_seconds", encode_seconds},
                        {"manifest", manifest.string()}};
  if (!gl.empty()) out["gl"] = gl;
  if (!warnings.empty()) out["warnings"] = warnings;
  return out;
}

RenderResult render_scene(const Scene& scene, const RenderOptions& options) {
  RenderResult result;
  result.config_hash = config_hash(scene);
  result.warnings = scene_warnings(scene);
  for (const auto& w : result.warnings) log::warn(w);
  const fs::path out = options.out_dir;
  result.manifest = out / "manifest.json";
  const bool partial = options.frames.has_value();
  if (!partial && !options.force && manifest_up_to_date(result.manifest, result.config_hash)) {
    result.skipped = true;
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  auto context = create_context({options.backend});
  result.gl = context->description();
  log::debug("GL: " + result.gl);
  FrameRenderer renderer(scene);

  const fs::path scene_dir = out / scene.name;
  std::error_code ignored;
  if (!partial) {
    fs::remove(result.manifest, ignored);
    fs::remove_all(scene_dir, ignored);
  }
  const bool still = scene.still();
  for (std::size_t m = 0; m < renderer.method_count(); ++m)
    fs::create_directories(still ? scene_dir : scene_dir / renderer.method_name(m) / "frames");
  for (const auto& name : scene.output.exr_buffers)
    fs::create_directories(scene_dir / "buffers" / name);

  std::vector<int> frames = options.frames.value_or(std::vector<int>{});
  if (!partial)
    for (int f = 0; f < scene.frame_count(); ++f) frames.push_back(f);
  BufferSet exr;
  for (const auto& name : scene.output.exr_buffers) exr.add(*buffer_from_name(name));

  {
    Progress progress("render " + scene.name, frames.size());
    for (int frame : frames) {
      renderer.render(scene.frame_time(frame));
      for (std::size_t m = 0; m < renderer.method_count(); ++m) {
        const auto method = renderer.method_name(m);
        const fs::path file = still ? scene_dir / (method + ".png")
                                    : scene_dir / method / "frames" / frame_name(frame, "png");
        write_png(file, renderer.read_color(m));
      }
      if (!exr.empty()) {
        const auto images = renderer.read_gbuffer(exr);
        for (const auto& name : scene.output.exr_buffers)
          write_buffer_exr(scene_dir / "buffers" / name / frame_name(frame, "exr"), images,
                           *buffer_from_name(name));
      }
      ++result.frames_rendered;
      progress.tick();
    }
  }
  const auto rendered = std::chrono::steady_clock::now();
  result.render_seconds = std::chrono::duration<double>(rendered - start).count();
  if (partial) {
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  formats::Manifest manifest{scene.study_id, result.config_hash, formats::version_stamp(), {}, {}};
  for (std::size_t m = 0; m < renderer.method_count(); ++m) {
    const auto method = renderer.method_name(m);
    formats::ManifestItem item{
        scene.name + "-" + method, method_label(method), method, still ? "still" : "video", {}, {}};
    nlohmann::json attributes = {{"scene", scene.name},           {"method", method},
                                 {"width", scene.width},          {"height", scene.height},
                                 {"frames", scene.frame_count()}, {"loop", scene.loop}};
    auto& files = item.files;
    if (still) {
      files["image"] = formats::hashed_file(out, scene_dir / (method + ".png"));
    } else {
      attributes["fps"] = scene.fps;
      const fs::path dir = scene_dir / method;
      const fs::path pattern = dir / "frames" / "frame_%04d.png";
      const std::string base = scene.name + "_" + method;
      const auto& video = scene.output.video;
      if (video.mp4) {
        log::info("encoding " + base + ".mp4");
        encode_video(VideoKind::mp4, pattern, scene.fps, video, dir / (base + ".mp4"));
        files["mp4"] = formats::hashed_file(out, dir / (base + ".mp4"));
      }
      if (video.webm) {
        log::info("encoding " + base + ".webm");
        encode_video(VideoKind::webm, pattern, scene.fps, video, dir / (base + ".webm"));
        files["webm"] = formats::hashed_file(out, dir / (base + ".webm"));
      }
      if (video.lossless) {
        log::info("encoding " + base + "_lossless.mkv");
        encode_video(VideoKind::lossless, pattern, scene.fps, video,
                     dir / (base + "_lossless.mkv"));
        files["lossless"] = formats::hashed_file(out, dir / (base + "_lossless.mkv"));
      }
      fs::copy_file(dir / "frames" / frame_name(0, "png"), dir / "poster.png",
                    fs::copy_options::overwrite_existing);
      files["poster"] = formats::hashed_file(out, dir / "poster.png");
      files["frames"] = {fs::relative(dir / "frames", out).generic_string() + "/", "",
                         scene.frame_count(), "frame_%04d.png"};
    }
    if (!scene.output.exr_buffers.empty())
      attributes["buffers"] = {
          {"path", fs::relative(scene_dir / "buffers", out).generic_string() + "/"},
          {"names", scene.output.exr_buffers},
          {"pattern", "frame_%04d.exr"}};
    item.attributes = attributes;
    manifest.items.push_back(std::move(item));
  }
  formats::write_manifest(result.manifest, manifest, 2);
  const auto done = std::chrono::steady_clock::now();
  result.seconds = std::chrono::duration<double>(done - start).count();
  result.encode_seconds = std::chrono::duration<double>(done - rendered).count();
  return result;
}

}  // namespace percept::render
