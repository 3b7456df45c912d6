#pragma once
// A scene as data (stimuli_configs/*.json, docs/scene-format.md): objects with keyframed
// transforms, a keyframed camera, lighting, outlines, timing, the methods to render and the
// outputs to write. Everything a frame needs is a pure function of the scene and the time, so
// the previous and next frames' poses (motion vectors) are exact.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/core/config.hpp"
#include "percept/render/animation.hpp"
#include "percept/render/math.hpp"
#include "percept/render/mesh.hpp"

namespace percept::render {

struct Light {
  bool enabled = true;
  Vec3 direction = Vec3(-0.4, -1.0, -0.6).normalized();  // the way the light travels (world)
  double intensity = 0.8;
  double ambient = 0.2;
};

struct Outlines {
  bool enabled = false;
  double width = 2.0;             // ink width in pixels of the output, whatever the resolution
  double depth_threshold = 0.02;  // relative jump of linear depth between neighbours
  double normal_angle = 50.0;     // degrees between neighbouring normals (creases)
};

struct Object {
  std::string name;
  std::shared_ptr<const Mesh> mesh;
  std::string mesh_type;
  Vec3 color = Vec3(1, 1, 1);
  Vec3 translate = Vec3::Zero(), rotate = Vec3::Zero(), scale = Vec3::Ones();
  Curve translate_curve, rotate_curve, scale_curve;  // empty: the static value
  bool animated() const {
    return !translate_curve.empty() || !rotate_curve.empty() || !scale_curve.empty();
  }
  // Object → world at time t: T · R · S.
  Mat4 model(double t) const;
};

struct Camera {
  Curve eye, target, fov;  // fov in degrees (vertical)
  Vec3 up = Vec3::UnitY();
  double near = 0.05, far = 100.0;
  bool animated = false;
  Vec3 eye_at(double t) const;
  Mat4 view(double t) const;
  Mat4 projection(double t, double aspect) const;
};

struct MethodSpec {
  std::string name;
  nlohmann::json params;  // validated by the method's factory (config paths kept there)
  std::string where;      // JSON path of the entry, for messages
};

struct VideoSettings {
  bool mp4 = true, webm = true, lossless = false;
  int h264_crf = 18;  // constant quality (x264 CRF, 0..51)
  int vp9_crf = 31;   // constant quality (libvpx-vp9 CRF with -b:v 0, 0..63)
};

struct OutputSettings {
  int png_bits = 8;                      // 8 or 16
  std::vector<std::string> exr_buffers;  // G-buffers to write as float EXR per frame
  VideoSettings video;
};

struct Scene {
  std::string name;
  std::string study_id;
  int width = 640, height = 480;
  double fps = 25.0;
  double duration = 0.0;  // seconds; 0 is a still (one frame, no motion)
  bool loop = false;
  std::uint64_t seed = 1;
  Vec3 background = Vec3(1, 1, 1);
  Light light;
  Outlines outlines;
  Camera camera;
  std::vector<Object> objects;
  std::vector<MethodSpec> methods;
  OutputSettings output;
  // Files the scene reads (OBJ): hashed into the config hash.
  std::vector<std::filesystem::path> inputs;
  nlohmann::json canonical;  // the config as parsed (sorted keys): the config hash's input

  bool still() const { return duration == 0.0; }
  int frame_count() const;
  double frame_time(int frame) const { return frame / fps; }
  double aspect() const { return static_cast<double>(width) / height; }
};

// Reads a scene config; errors name the file, line, column and JSON path. Relative OBJ paths
// are resolved against the config's folder.
Scene load_scene(const std::filesystem::path& file);
Scene parse_scene(const config::Document& document, const std::filesystem::path& base_dir);

// Warnings about the scene that do not stop a render (camera inside a solid object, degenerate
// triangles), one sentence each.
std::vector<std::string> scene_warnings(const Scene& scene);

}  // namespace percept::render
