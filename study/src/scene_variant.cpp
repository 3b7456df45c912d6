#include "scene_variant.hpp"

#include <algorithm>
#include <cmath>

#include "percept/core/config.hpp"
#include "percept/core/errors.hpp"

namespace percept::study {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json vec3(const Eigen::VectorXd& v) { return json::array({v[0], v[1], v[2]}); }

// Multiplies every key time of the objects' and camera's animations by `factor`.
void retime(json& scene, double factor) {
  auto scale_keys = [factor](json& keys) {
    for (auto& key : keys)
      if (key.contains("time") && key["time"].is_number())
        key["time"] = key["time"].get<double>() * factor;
  };
  if (scene.contains("camera") && scene["camera"].contains("keys"))
    scale_keys(scene["camera"]["keys"]);
  if (scene.contains("objects"))
    for (auto& object : scene["objects"])
      if (object.contains("animation") && object["animation"].contains("keys"))
        scale_keys(object["animation"]["keys"]);
}

// The camera and every animated object fixed at their pose at time t: a still.
void freeze(json& j, const render::Scene& parsed, double t) {
  json& camera = j["camera"];
  camera.erase("keys");
  camera.erase("interpolation");
  camera["eye"] = vec3(parsed.camera.eye.at(t));
  camera["target"] = vec3(parsed.camera.target.at(t));
  camera["fov"] = parsed.camera.fov.at(t)[0];
  for (std::size_t i = 0; i < parsed.objects.size(); ++i) {
    const auto& object = parsed.objects[i];
    json& o = j["objects"][i];
    if (!o.contains("animation")) continue;
    o.erase("animation");
    if (!object.translate_curve.empty()) o["translate"] = vec3(object.translate_curve.at(t));
    if (!object.rotate_curve.empty()) o["rotate"] = vec3(object.rotate_curve.at(t));
    if (!object.scale_curve.empty()) o["scale"] = vec3(object.scale_curve.at(t));
  }
  j["duration"] = 0;
  j.erase("loop");
}

}  // namespace

int preview_side(int side, double preview) {
  const int scaled = static_cast<int>(std::lround(side * preview / 2.0)) * 2;
  return std::max(16, scaled);
}

json preview_methods(const json& methods, double preview) {
  json out = methods;
  if (preview >= 1.0) return out;
  for (auto& method : out) {
    if (!method.contains("pattern") || !method["pattern"].is_object()) continue;
    json& p = method["pattern"];
    const double f = p.value("frequency", 0.0625), b = p.value("bandwidth", 0.03);
    const double factor = std::min(1.0 / preview, 0.25 / f);  // keep at least 4 px per period
    p["frequency"] = f * factor;
    p["bandwidth"] = std::min(1.0, b * factor);
    const int tile = static_cast<int>(p.value("tile", 256));
    int scaled = 16;
    while (scaled * 2 <= tile * preview) scaled *= 2;
    p["tile"] = std::max(16, std::min(tile, scaled));
  }
  return out;
}

render::Scene study_scene(const StudyConfig& config, const SceneEntry& entry, double preview) {
  const auto doc = config::Document::load_file(entry.config);
  const fs::path base = entry.config.parent_path();
  const render::Scene original = render::parse_scene(doc, base);
  json j = doc.json();
  const std::string name = entry.name.empty() ? original.name : entry.name;
  const std::string where = config.file.string() + " at " + entry.where;
  j["name"] = name;
  j["study_id"] = config.study_id;
  j["resolution"] = {preview_side(config.width, preview), preview_side(config.height, preview)};

  double duration = original.duration;
  if (entry.still) {
    if (original.still())
      throw ConfigError(where + ": '" + entry.config.filename().string() +
                        "' is a still already; drop \"still\"");
    if (entry.still_time > original.duration)
      throw ConfigError(where + "/still_time: beyond the scene's duration (" +
                        std::to_string(original.duration) + " s)");
    freeze(j, original, entry.still_time);
    duration = 0;
  } else if (entry.loop_seconds) {
    if (original.still())
      throw ConfigError(where + "/loop_seconds: '" + entry.config.filename().string() +
                        "' is a still; it has no loop");
    retime(j, *entry.loop_seconds / original.duration);
    duration = *entry.loop_seconds;
    j["duration"] = duration;
  }
  // A preview keeps the loop's length and motion, with fewer frames: an integral number per
  // loop, so that it still loops seamlessly.
  double fps = config.fps;
  if (duration > 0 && preview < 1.0) {
    // At least two frames and one per second (the renderer's lowest frame rate).
    const double frames =
        std::max({2.0, std::ceil(duration), std::round(duration * config.fps * preview)});
    fps = frames / duration;
  }
  if (duration > 0) j["fps"] = fps;

  j["methods"] = preview_methods(config.methods, preview);
  json output = j.value("output", json::object());
  output.erase("exr_buffers");  // the study shows colour frames; G-buffers stay in `render`
  json video = output.value("video", json::object());
  video.update(config.video);
  output["video"] = video;
  j["output"] = output;
  if (preview < 1.0 && j.contains("outlines") && j["outlines"].contains("width"))
    j["outlines"]["width"] = std::max(0.5, j["outlines"]["width"].get<double>() * preview);

  // Errors in the combined scene name the study entry, the scene file and the JSON path.
  const auto combined = config::Document::parse(
      j.dump(1), where + " (" + entry.config.filename().string() + " with the study's settings)");
  return render::parse_scene(combined, base);
}

}  // namespace percept::study
