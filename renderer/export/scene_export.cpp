// The export of one scene (docs/external-methods.md): meshes, frames.json, G-buffers, manifest.
#include "percept/render/scene_export.hpp"

#include <chrono>
#include <cstdio>

#include "export/mesh_obj.hpp"
#include "export/npy.hpp"
#include "output/manifest.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/progress.hpp"
#include "percept/formats/version.hpp"
#include "percept/render/frame_renderer.hpp"
#include "percept/render/image.hpp"

namespace percept::render {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string frame_name(int frame, const char* extension) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%04d.%s", frame, extension);
  return name;
}

json matrix(const Mat4& m) {  // column-major, as glUniformMatrix4fv(..., GL_FALSE, ...) reads
  json out = json::array();
  for (int i = 0; i < 16; ++i) out.push_back(m.data()[i]);
  return out;
}

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

struct Channels {
  std::vector<std::string> names;
  bool integer = false;
};

// Channel names as `percept render` writes its EXR buffers.
Channels channels_of(Buffer b) {
  switch (b) {
    case Buffer::depth:
      return {{"Z"}};
    case Buffer::normal:
      return {{"N.X", "N.Y", "N.Z"}};
    case Buffer::object_id:
      return {{"object_id"}, true};
    case Buffer::triangle_id:
      return {{"triangle_id"}, true};
    case Buffer::object_position:
      return {{"P.X", "P.Y", "P.Z"}};
    case Buffer::uv:
      return {{"uv.U", "uv.V"}};
    case Buffer::diffuse:
      return {{"Y"}};
    case Buffer::albedo:
      return {{"R", "G", "B"}};
    case Buffer::motion_prev:
    case Buffer::motion_next:
      return {{"motion.X", "motion.Y", "visible.Y"}};
    case Buffer::count:
      break;
  }
  return {};
}

const std::vector<float>& floats_of(const GBufferImages& g, Buffer b) {
  switch (b) {
    case Buffer::depth:
      return g.depth;
    case Buffer::normal:
      return g.normal;
    case Buffer::object_position:
      return g.object_position;
    case Buffer::uv:
      return g.uv;
    case Buffer::diffuse:
      return g.diffuse;
    case Buffer::albedo:
      return g.albedo;
    case Buffer::motion_prev:
      return g.motion_prev;
    case Buffer::motion_next:
      return g.motion_next;
    default:
      throw RuntimeError("internal: " + to_string(b) + " is not a float buffer");
  }
}

void write_buffer(const fs::path& dir, int frame, const GBufferImages& g, Buffer b, bool npy) {
  const Channels c = channels_of(b);
  const int n = static_cast<int>(c.names.size());
  const fs::path exr = dir / frame_name(frame, "exr"), np = dir / frame_name(frame, "npy");
  if (c.integer) {
    const auto& ids = b == Buffer::object_id ? g.object_id : g.triangle_id;
    write_exr(exr, g.width, g.height, c.names, ids);
    if (npy) write_npy(np, g.height, g.width, n, ids);
  } else {
    write_exr(exr, g.width, g.height, c.names, floats_of(g, b));
    if (npy) write_npy(np, g.height, g.width, n, floats_of(g, b));
  }
}

std::vector<Buffer> buffer_list(BufferSet set) {
  std::vector<Buffer> out;
  for (std::uint32_t b = 0; b < static_cast<std::uint32_t>(Buffer::count); ++b)
    if (set.has(static_cast<Buffer>(b))) out.push_back(static_cast<Buffer>(b));
  return out;
}

json conventions() {
  return {
      {"handedness", "right-handed world, y up; the camera looks down -z in view space"},
      {"matrices",
       "column-major 4x4 (OpenGL order: element [c*4+r] is row r, column c); "
       "clip = projection * view * model * (x, y, z, 1) with (x, y, z) in object space"},
      {"ndc", "x, y, z in [-1, 1]; y up; depth -1 at near, +1 at far (glDepthRange 0..1)"},
      {"viewport", "[0, 0, width, height] as glViewport; window x = (ndc.x + 1) / 2 * width"},
      {"pixels",
       "image files: row 0 at the top, x right, y down; pixel (i, j) has its centre at "
       "(i + 0.5, j + 0.5); image y = height - window y"},
      {"depth", "linear view-space depth (-z_view, clip.w); 0 off surfaces"},
      {"normal", "world-space unit normal facing the camera; 0 off surfaces"},
      {"object_id", "1-based index into objects; 0 is the background"},
      {"triangle_id", "0-based face of the object's OBJ; 4294967295 off surfaces"},
      {"object_position", "object-space position of the surface point (the OBJ's space)"},
      {"uv", "the mesh's texture coordinates (the OBJ's vt)"},
      {"motion",
       "motion_prev/motion_next: (dx, dy, visible): image pixels (y down) from this pixel's "
       "centre to where its surface point is at the pose 'prev' / 'next' of the frame "
       "(t -/+ 1/fps); visible (the occlusion mask) is 1 where the point lands on screen and "
       "one of the 2x2 pixel centres around the landing point shows the same object at its "
       "depth (relative tolerance 2e-3 plus the depth slope), else 0"},
  };
}

}  // namespace

BufferSet export_buffers(const Scene& scene) {
  BufferSet set{Buffer::depth,       Buffer::normal,          Buffer::object_id,
                Buffer::triangle_id, Buffer::object_position, Buffer::uv};
  if (!scene.still()) {
    set.add(Buffer::motion_prev);
    set.add(Buffer::motion_next);
  }
  return set;
}

json pose_json(const Scene& scene, double t) {
  json models = json::array();
  for (const auto& object : scene.objects) models.push_back(matrix(object.model(t)));
  return {{"time", t},
          {"camera",
           {{"eye", vec(scene.camera.eye_at(t))},
            {"view", matrix(scene.camera.view(t))},
            {"projection", matrix(scene.camera.projection(t, scene.aspect()))}}},
          {"models", models}};
}

ExportResult export_scene(const Scene& scene, const fs::path& dir, const ExportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ExportResult result;
  result.dir = dir;
  result.manifest = dir / "manifest.json";
  // Nothing of an earlier export survives beside the new one; a folder that is not an export
  // is never emptied.
  if (fs::exists(dir) && !fs::is_empty(dir) && !fs::exists(dir / "manifest.json"))
    throw UsageError("export folder '" + dir.string() +
                     "' is not empty and holds no export (manifest.json); pick another --out");
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  fs::create_directories(dir / "meshes");

  Scene plain = scene;  // the export draws no method: only the G-buffer pass runs
  plain.methods.clear();
  plain.outlines.enabled = false;
  plain.output.exr_buffers.clear();
  BufferSet buffers = options.buffers.empty() ? export_buffers(scene) : options.buffers;
  if (scene.still()) {
    buffers.remove(Buffer::motion_prev);
    buffers.remove(Buffer::motion_next);
  }
  FrameRenderer renderer(plain, buffers);

  json files = json::object();
  json objects = json::array();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& object = scene.objects[i];
    const std::string mesh = "meshes/" + std::to_string(i + 1) + "_" + object.name + ".obj";
    write_obj(dir / mesh, *object.mesh, object.name);
    objects.push_back({{"id", i + 1},
                       {"name", object.name},
                       {"mesh", mesh},
                       {"triangles", object.mesh->triangle_count()},
                       {"color", vec(object.color)}});
    files[mesh] = file_entry(dir, dir / mesh);
  }

  const double dt = 1.0 / scene.fps;
  json frames = json::array();
  const auto list = buffer_list(buffers);
  for (Buffer b : list) fs::create_directories(dir / "buffers" / to_string(b));
  {
    Progress progress("export " + scene.name, static_cast<std::size_t>(scene.frame_count()));
    for (int f = 0; f < scene.frame_count(); ++f) {
      const double t = scene.frame_time(f);
      json frame = pose_json(scene, t);
      frame["frame"] = f;
      if (!scene.still()) {
        frame["prev"] = pose_json(scene, t - dt);
        frame["next"] = pose_json(scene, t + dt);
      }
      frames.push_back(frame);
      renderer.render_gbuffer(t);
      const GBufferImages g = renderer.read_gbuffer(buffers);
      for (Buffer b : list) write_buffer(dir / "buffers" / to_string(b), f, g, b, options.npy);
      progress.tick();
    }
  }
  json lights = {{"enabled", scene.light.enabled},
                 {"direction", vec(scene.light.direction)},
                 {"intensity", scene.light.intensity},
                 {"ambient", scene.light.ambient}};
  const json frames_json = {{"format", "percept-scene-frames/1"},
                            {"scene", scene.name},
                            {"width", scene.width},
                            {"height", scene.height},
                            {"viewport", {0, 0, scene.width, scene.height}},
                            {"fps", scene.fps},
                            {"frame_count", scene.frame_count()},
                            {"still", scene.still()},
                            {"loop", scene.loop},
                            {"near", scene.camera.near},
                            {"far", scene.camera.far},
                            {"background", vec(scene.background)},
                            {"light", lights},
                            {"conventions", conventions()},
                            {"objects", objects},
                            {"frames", frames}};
  {
    const fs::path tmp = dir / "frames.json.tmp";
    std::FILE* out = std::fopen(tmp.c_str(), "wb");
    if (!out) throw RuntimeError("cannot write " + tmp.string());
    const std::string text = frames_json.dump(1) + "\n";
    const bool ok = std::fwrite(text.data(), 1, text.size(), out) == text.size();
    if (std::fclose(out) != 0 || !ok) throw RuntimeError("cannot write " + tmp.string());
    fs::rename(tmp, dir / "frames.json");
  }
  files["frames.json"] = file_entry(dir, dir / "frames.json");

  json buffer_entries = json::object();
  for (Buffer b : list) {
    const Channels c = channels_of(b);
    json extensions = json::array({"exr"});
    if (options.npy) extensions.push_back("npy");
    buffer_entries[to_string(b)] = {{"path", "buffers/" + to_string(b) + "/"},
                                    {"pattern", "frame_%04d.<ext>"},
                                    {"extensions", extensions},
                                    {"count", scene.frame_count()},
                                    {"channels", c.names},
                                    {"dtype", c.integer ? "uint32" : "float32"},
                                    {"shape", {scene.height, scene.width, c.names.size()}}};
  }
  result.frames = scene.frame_count();
  write_manifest(result.manifest, {{"format", kSceneExportFormat},
                                   {"scene", scene.name},
                                   {"width", scene.width},
                                   {"height", scene.height},
                                   {"fps", scene.fps},
                                   {"frame_count", scene.frame_count()},
                                   {"percept_version", formats::version_stamp()},
                                   {"files", files},
                                   {"buffers", buffer_entries}});
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) result.bytes += entry.file_size();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace percept::render
