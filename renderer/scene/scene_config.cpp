// Scene JSON → Scene (docs/scene-format.md). Every value is read through config::Node, so an
// error names the file, line, column and JSON path, and unknown keys are refused.
#include <cmath>
#include <fstream>

#include "methods/registry.hpp"
#include "percept/core/errors.hpp"
#include "percept/render/gbuffer.hpp"
#include "percept/render/scene.hpp"

namespace percept::render {
namespace {

Vec3 read_vec3(config::Node& node, std::string_view key) {
  const auto values = node.numbers(key);
  if (values.size() != 3)
    node.fail_at(key, "expected 3 numbers, got " + std::to_string(values.size()));
  for (double v : values)
    if (!std::isfinite(v)) node.fail_at(key, "expected finite numbers");
  return {values[0], values[1], values[2]};
}

Vec3 read_vec3(config::Node& node, std::string_view key, const Vec3& fallback) {
  return node.has(key) ? read_vec3(node, key) : fallback;
}

Vec3 read_color(config::Node& node, std::string_view key, const Vec3& fallback) {
  const Vec3 c = read_vec3(node, key, fallback);
  if (c.minCoeff() < 0 || c.maxCoeff() > 1)
    node.fail_at(key, "colour components must lie in [0, 1]");
  return c;
}

// A scale is one number (uniform) or three.
Vec3 read_scale(config::Node& node, std::string_view key, const Vec3& fallback) {
  if (!node.has(key)) return fallback;
  Vec3 s = node.json().at(std::string(key)).is_number() ? Vec3::Constant(node.number(key))
                                                        : read_vec3(node, key);
  if (s.cwiseAbs().minCoeff() < 1e-9) node.fail_at(key, "a scale of zero flattens the object");
  return s;
}

int segments(config::Node& node, std::string_view key, int fallback, int minimum) {
  const auto n = node.integer(key, fallback);
  if (n < minimum || n > 4096)
    node.fail_at(key, "expected an integer in [" + std::to_string(minimum) + ", 4096]");
  return static_cast<int>(n);
}

double positive(config::Node& node, std::string_view key, double fallback) {
  const double v = node.number(key, fallback);
  if (!(v > 0) || !std::isfinite(v)) node.fail_at(key, "expected a positive number");
  return v;
}

std::shared_ptr<const Mesh> read_mesh(config::Node node, const std::filesystem::path& base_dir,
                                      std::string& type,
                                      std::vector<std::filesystem::path>& inputs) {
  type = node.one_of("type", {"sphere", "plane", "box", "cylinder", "lathe", "pitcher", "obj"});
  Mesh mesh;
  if (type == "sphere") {
    mesh = make_sphere(positive(node, "radius", 1.0), segments(node, "segments", 64, 3),
                       segments(node, "rings", 32, 2));
  } else if (type == "plane") {
    const auto size = node.has("size") ? node.numbers("size") : std::vector<double>{1.0, 1.0};
    if (size.size() != 2 || !(size[0] > 0) || !(size[1] > 0))
      node.fail_at("size", "expected two positive numbers (width, depth)");
    mesh = make_plane(size[0], size[1], segments(node, "subdivisions", 1, 1));
  } else if (type == "box") {
    const Vec3 size = read_vec3(node, "size", Vec3::Ones());
    if (size.minCoeff() <= 0) node.fail_at("size", "box sides must be positive");
    mesh = make_box(size);
  } else if (type == "cylinder") {
    mesh = make_cylinder(positive(node, "radius", 0.5), positive(node, "height", 1.0),
                         segments(node, "segments", 48, 3), node.boolean("caps", true));
  } else if (type == "lathe") {
    std::vector<Eigen::Vector2d> profile;
    for (auto point : node.array("profile")) {
      const auto& j = point.json();
      if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number() ||
          j[0].get<double>() < 0)
        point.fail("expected [radius >= 0, height]");
      profile.emplace_back(j[0].get<double>(), j[1].get<double>());
    }
    if (profile.size() < 2) node.fail_at("profile", "a profile needs at least two points");
    for (std::size_t i = 1; i < profile.size(); ++i)
      if ((profile[i] - profile[i - 1]).norm() == 0)
        node.fail_at("profile", "profile points " + std::to_string(i - 1) + " and " +
                                    std::to_string(i) + " coincide");
    mesh = make_lathe(profile, segments(node, "segments", 48, 3));
  } else if (type == "pitcher") {
    mesh = make_pitcher(segments(node, "detail", 1, 1));
  } else {
    std::filesystem::path file = node.string("file");
    if (file.is_relative()) file = base_dir / file;
    try {
      mesh = load_obj(file);
    } catch (const RuntimeError& e) {
      node.fail_at("file", e.what());
    }
    inputs.push_back(file);
  }
  node.finish();
  return std::make_shared<const Mesh>(std::move(mesh));
}

Interpolation read_interpolation(config::Node& node) {
  return node.one_of("interpolation", {"linear", "smooth"}, "smooth") == "linear"
             ? Interpolation::linear
             : Interpolation::smooth;
}

// Key times: within [0, duration], strictly increasing; a loop spans exactly [0, duration].
void check_times(config::Node& owner, const std::vector<config::Node>& keys,
                 const std::vector<double>& times, const Scene& scene) {
  if (scene.still())
    owner.fail_at("keys", "a still (duration 0) cannot be animated; set a duration");
  if (keys.empty()) owner.fail_at("keys", "an animation needs at least one key");
  for (std::size_t i = 0; i < times.size(); ++i) {
    auto key = keys[i];
    if (times[i] < 0 || times[i] > scene.duration + 1e-9)
      key.fail_at("time",
                  "key time must lie in [0, duration = " + std::to_string(scene.duration) + "]");
    if (i > 0 && times[i] <= times[i - 1]) key.fail_at("time", "key times must increase strictly");
  }
  if (keys.size() > 1 && times.back() - times.front() <= 0)
    owner.fail_at("keys", "the animation spans zero seconds");
  if (scene.loop && keys.size() > 1 &&
      (std::abs(times.front()) > 1e-9 || std::abs(times.back() - scene.duration) > 1e-9))
    owner.fail_at("keys", "a looping animation needs keys at time 0 and at the duration");
}

// A channel's curve from the keys that set it (a key may set any subset of channels).
Curve channel(std::vector<config::Node>& keys, const std::vector<double>& times,
              std::string_view name, Interpolation mode, const Scene& scene, bool scale,
              config::Node& owner) {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> v;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (!keys[i].has(name)) continue;
    const Vec3 value = scale ? read_scale(keys[i], name, Vec3::Ones()) : read_vec3(keys[i], name);
    t.push_back(times[i]);
    v.emplace_back(Eigen::VectorXd(value));
  }
  if (t.empty()) return {};
  if (scene.loop && t.size() > 1 &&
      (std::abs(t.front()) > 1e-9 || std::abs(t.back() - scene.duration) > 1e-9))
    owner.fail_at("keys", "the looping '" + std::string(name) +
                              "' channel needs keys at time 0 and at the duration");
  return Curve(t, v, mode, scene.loop && t.size() > 1, scene.duration);
}

Object read_object(config::Node node, std::size_t index, const Scene& scene,
                   const std::filesystem::path& base_dir,
                   std::vector<std::filesystem::path>& inputs) {
  Object object;
  object.name = node.string("name", "object" + std::to_string(index + 1));
  object.mesh = read_mesh(node.object("mesh"), base_dir, object.mesh_type, inputs);
  if (object.mesh->triangle_count() == 0) node.fail_at("mesh", "the mesh has no triangles");
  object.color = read_color(node, "color", Vec3(1, 1, 1));
  object.translate = read_vec3(node, "translate", Vec3::Zero());
  object.rotate = read_vec3(node, "rotate", Vec3::Zero());
  object.scale = read_scale(node, "scale", Vec3::Ones());
  if (auto animation = node.optional("animation")) {
    const Interpolation mode = read_interpolation(*animation);
    auto keys = animation->array("keys");
    std::vector<double> times;
    for (auto& key : keys) times.push_back(key.number("time"));
    check_times(*animation, keys, times, scene);
    object.translate_curve = channel(keys, times, "translate", mode, scene, false, *animation);
    object.rotate_curve = channel(keys, times, "rotate", mode, scene, false, *animation);
    object.scale_curve = channel(keys, times, "scale", mode, scene, true, *animation);
    for (auto& key : keys) key.finish();
    animation->finish();
  }
  node.finish();
  return object;
}

Camera read_camera(config::Node node, const Scene& scene) {
  Camera camera;
  camera.up = read_vec3(node, "up", Vec3::UnitY());
  camera.near = positive(node, "near", 0.05);
  camera.far = positive(node, "far", 100.0);
  if (camera.far <= camera.near) node.fail_at("far", "far must be beyond near");
  const double fov = node.number_in("fov", 1.0, 179.0, 40.0);
  auto constant = [](const Eigen::VectorXd& v) {
    return Curve({0.0}, {v}, Interpolation::linear, false, 0);
  };
  if (node.has("keys")) {
    const Interpolation mode = read_interpolation(node);
    auto keys = node.array("keys");
    std::vector<double> times;
    for (auto& key : keys) times.push_back(key.number("time"));
    check_times(node, keys, times, scene);
    std::vector<Eigen::VectorXd> eyes, targets, fovs;
    for (auto& key : keys) {
      eyes.emplace_back(Eigen::VectorXd(read_vec3(key, "eye")));
      targets.emplace_back(Eigen::VectorXd(read_vec3(key, "target")));
      fovs.emplace_back(Eigen::VectorXd::Constant(1, key.number_in("fov", 1.0, 179.0, fov)));
      if ((eyes.back() - targets.back()).norm() < 1e-9)
        key.fail_at("target", "the camera target equals its eye");
      key.finish();
    }
    const bool loop = scene.loop && keys.size() > 1;
    camera.eye = Curve(times, eyes, mode, loop, scene.duration);
    camera.target = Curve(times, targets, mode, loop, scene.duration);
    camera.fov = Curve(times, fovs, mode, loop, scene.duration);
    camera.animated = keys.size() > 1;
  } else {
    const Vec3 eye = read_vec3(node, "eye"), target = read_vec3(node, "target");
    if ((eye - target).norm() < 1e-9) node.fail_at("target", "the camera target equals its eye");
    camera.eye = constant(Eigen::VectorXd(eye));
    camera.target = constant(Eigen::VectorXd(target));
    camera.fov = constant(Eigen::VectorXd::Constant(1, fov));
  }
  // The up vector must not be parallel to the view direction at any frame.
  for (int frame = 0; frame < scene.frame_count(); ++frame) {
    const Vec3 forward = camera.target.at(scene.frame_time(frame)).head<3>() -
                         camera.eye_at(scene.frame_time(frame));
    if (forward.normalized().cross(camera.up.normalized()).norm() < 1e-6)
      node.fail_at("up", "the up vector is parallel to the viewing direction at frame " +
                             std::to_string(frame));
  }
  node.finish();
  return camera;
}

}  // namespace

Scene parse_scene(const config::Document& document, const std::filesystem::path& base_dir) {
  Scene scene;
  auto root = document.root();
  const auto format = root.string("format", "percept-scene/1");
  if (format != "percept-scene/1")
    root.fail_at("format", "unknown scene format '" + format + "' (expected percept-scene/1)");
  scene.name = root.string("name");
  if (scene.name.empty() || scene.name.find_first_of("/\\ ") != std::string::npos)
    root.fail_at("name", "a scene name must be a non-empty word without slashes or spaces");
  scene.study_id = root.string("study_id", scene.name);
  const auto resolution = root.numbers("resolution");
  if (resolution.size() != 2) root.fail_at("resolution", "expected [width, height]");
  for (double v : resolution)
    if (v != std::floor(v) || v < 1 || v > 16384)
      root.fail_at("resolution", "width and height must be integers in [1, 16384]");
  scene.width = static_cast<int>(resolution[0]);
  scene.height = static_cast<int>(resolution[1]);
  scene.fps = root.number_in("fps", 1.0, 240.0, 25.0);
  scene.duration = root.number_in("duration", 0.0, 3600.0, 0.0);
  scene.loop = root.boolean("loop", false);
  if (!scene.still() && scene.frame_count() < 2)
    root.fail_at("duration",
                 "an animation needs at least two frames at this frame rate; use 0 for a still");
  if (scene.still() && scene.loop) root.fail_at("loop", "a still cannot loop");
  const auto seed = root.integer("seed", 1);
  if (seed < 0) root.fail_at("seed", "expected a non-negative integer");
  scene.seed = static_cast<std::uint64_t>(seed);
  scene.background = read_color(root, "background", Vec3(1, 1, 1));

  if (auto light = root.optional("lighting")) {
    scene.light.enabled = light->boolean("enabled", true);
    const Vec3 direction = read_vec3(*light, "direction", scene.light.direction);
    if (direction.norm() < 1e-9) light->fail_at("direction", "the light direction is zero");
    scene.light.direction = direction.normalized();
    scene.light.intensity = light->number_in("intensity", 0.0, 10.0, scene.light.intensity);
    scene.light.ambient = light->number_in("ambient", 0.0, 10.0, scene.light.ambient);
    light->finish();
  }
  if (auto outlines = root.optional("outlines")) {
    scene.outlines.enabled = outlines->boolean("enabled", true);
    scene.outlines.width = outlines->number_in("width", 0.5, 64.0, scene.outlines.width);
    scene.outlines.depth_threshold =
        outlines->number_in("depth_threshold", 1e-6, 10.0, scene.outlines.depth_threshold);
    scene.outlines.normal_angle =
        outlines->number_in("normal_angle", 1.0, 180.0, scene.outlines.normal_angle);
    outlines->finish();
  }
  scene.camera = read_camera(root.object("camera"), scene);
  const auto objects = root.array("objects");
  if (objects.empty()) root.fail_at("objects", "a scene needs at least one object");
  for (std::size_t i = 0; i < objects.size(); ++i)
    scene.objects.push_back(read_object(objects[i], i, scene, base_dir, scene.inputs));

  if (root.has("methods")) {
    for (auto entry : root.array("methods")) {
      MethodSpec spec;
      spec.name = entry.string("name");
      spec.where = entry.path();
      spec.params = entry.json();
      spec.params.erase("name");
      validate_method(spec.name, entry, scene);  // reads (and finishes) the parameters
      scene.methods.push_back(std::move(spec));
    }
  } else {
    scene.methods.push_back({"plain", nlohmann::json::object(), "/methods/0"});
  }

  if (auto output = root.optional("output")) {
    const auto bits = output->integer("png_bits", 8);
    if (bits != 8 && bits != 16) output->fail_at("png_bits", "expected 8 or 16");
    scene.output.png_bits = static_cast<int>(bits);
    if (output->has("exr_buffers")) {
      for (auto name : output->array("exr_buffers")) {
        const auto text = name.as_string();
        const auto buffer = buffer_from_name(text);
        if (!buffer) name.fail("unknown buffer '" + text + "'");
        if (scene.still() && (*buffer == Buffer::motion_prev || *buffer == Buffer::motion_next))
          name.fail("a still has no motion buffers");
        scene.output.exr_buffers.push_back(text);
      }
    }
    if (auto video = output->optional("video")) {
      scene.output.video.mp4 = video->boolean("mp4", true);
      scene.output.video.webm = video->boolean("webm", true);
      scene.output.video.lossless = video->boolean("lossless", false);
      scene.output.video.h264_crf = static_cast<int>(video->number_in("h264_crf", 0, 51, 18));
      scene.output.video.vp9_crf = static_cast<int>(video->number_in("vp9_crf", 0, 63, 31));
      video->finish();
    }
    output->finish();
  }
  root.finish();
  scene.canonical = document.json();
  return scene;
}

Scene load_scene(const std::filesystem::path& file) {
  const auto document = config::Document::load_file(file);
  return parse_scene(document, file.parent_path());
}

}  // namespace percept::render
