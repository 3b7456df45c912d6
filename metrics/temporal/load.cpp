// Reading a stimulus: frames (PNG luma) and the renderer's exact buffers (EXR), from a frames
// folder or from a manifest's still and video items (docs/formats.md, docs/scene-format.md).
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cctype>

#include "percept/core/config.hpp"
#include "percept/core/errors.hpp"
#include "percept/formats/manifest.hpp"
#include "percept/metrics/image_io.hpp"
#include "percept/metrics/temporal.hpp"

namespace fs = std::filesystem;

namespace percept::metrics::temporal {
namespace {

// Named float channels of an EXR, each as a CV_32F plane.
std::vector<cv::Mat> read_exr_channels(const fs::path& file,
                                       const std::vector<std::string>& names) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw RuntimeError("cannot read buffer '" + file.string() + "'");
  const auto& spec = in->spec();
  const std::size_t n = static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels;
  // Ids are uint32: OIIO would normalise them to [0, 1] on a float read, so read them as is.
  const bool ids =
      spec.channelformat(std::max(0, spec.channelindex(names[0]))) == OIIO::TypeDesc::UINT32;
  std::vector<float> pixels(n);
  std::vector<std::uint32_t> integers(ids ? n : 0);
  if (!in->read_image(0, 0, 0, spec.nchannels, ids ? OIIO::TypeDesc::UINT32 : OIIO::TypeDesc::FLOAT,
                      ids ? static_cast<void*>(integers.data()) : pixels.data()))
    throw RuntimeError("cannot read buffer '" + file.string() + "': " + in->geterror());
  for (std::size_t i = 0; i < integers.size(); ++i) pixels[i] = static_cast<float>(integers[i]);
  std::vector<cv::Mat> planes;
  for (const auto& name : names) {
    const int c = spec.channelindex(name);
    if (c < 0) throw RuntimeError("buffer '" + file.string() + "' has no channel '" + name + "'");
    cv::Mat plane(spec.height, spec.width, CV_32F);
    for (int y = 0; y < spec.height; ++y)
      for (int x = 0; x < spec.width; ++x)
        plane.at<float>(y, x) =
            pixels[(static_cast<std::size_t>(y) * spec.width + x) * spec.nchannels + c];
    planes.push_back(plane);
  }
  return planes;
}

std::string frame_name(int i, const char* ext) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.%s", i, ext);
  return name;
}

void load_buffers(Sequence& s, const fs::path& buffers, int count) {
  if (buffers.empty()) return;
  const bool ids = fs::exists(buffers / "object_id");
  const bool motion = fs::exists(buffers / "motion_next");
  for (int i = 0; i < count; ++i) {
    if (ids) {
      const auto id =
          read_exr_channels(buffers / "object_id" / frame_name(i, "exr"), {"object_id"})[0];
      cv::Mat mask = id > 0.5f;
      s.masks.push_back(mask);
    }
    if (motion) {
      const auto p = read_exr_channels(buffers / "motion_next" / frame_name(i, "exr"),
                                       {"motion.X", "motion.Y", "visible.Y"});
      cv::Mat m;
      cv::merge(std::vector<cv::Mat>{p[0], p[1]}, m);
      s.motion.push_back(m);
      cv::Mat v = p[2] > 0.5f;
      s.visible.push_back(v);
    }
  }
}

std::string lower_extension(const fs::path& file) {
  std::string ext = file.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The containers OpenImageIO's FFmpeg reader opens (it picks readers by extension and, as
// built in Debian, refuses .mkv, .webm and .ogv).
bool is_video_file(const fs::path& file) {
  const std::string ext = lower_extension(file);
  return ext == ".mp4" || ext == ".mov" || ext == ".avi" || ext == ".m4v";
}

bool is_unread_video(const fs::path& file) {
  const std::string ext = lower_extension(file);
  return ext == ".mkv" || ext == ".webm" || ext == ".ogv";
}

// Every frame of a video (OpenImageIO's FFmpeg reader: one subimage per frame) as luma in
// [0, 1], with read_luma's weights (299 R + 587 G + 114 B) / 1000 on the 8-bit values.
std::vector<cv::Mat> read_video_luma(const fs::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw RuntimeError("cannot read video '" + file.string() + "'");
  std::vector<cv::Mat> frames;
  for (int sub = 0; in->seek_subimage(sub, 0); ++sub) {
    const auto& spec = in->spec();
    const int channels = spec.nchannels;
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(spec.width) * spec.height * channels);
    if (!in->read_image(sub, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data()))
      throw RuntimeError("cannot read frame " + std::to_string(sub) + " of video '" +
                         file.string() + "'");
    cv::Mat m(spec.height, spec.width, CV_32F);
    for (int y = 0; y < spec.height; ++y)
      for (int x = 0; x < spec.width; ++x) {
        const std::uint8_t* p =
            pixels.data() + (static_cast<std::size_t>(y) * spec.width + x) * channels;
        const double v = channels >= 3 ? (299.0 * p[0] + 587.0 * p[1] + 114.0 * p[2]) / 1000 : p[0];
        m.at<float>(y, x) = static_cast<float>(v / 255.0);
      }
    frames.push_back(m);
  }
  if (frames.empty()) throw RuntimeError("video '" + file.string() + "' holds no frame");
  return frames;
}

}  // namespace

cv::Mat read_luma_mat(const fs::path& file) {
  const auto luma = read_luma(file);
  cv::Mat m(luma.height, luma.width, CV_32F);
  const double scale = luma.bits == 0 ? 1.0 : 1.0 / (std::ldexp(1.0, luma.bits) - 1.0);
  for (int y = 0; y < luma.height; ++y)
    for (int x = 0; x < luma.width; ++x)
      m.at<float>(y, x) = static_cast<float>(luma.at(x, y) * scale);
  return m;
}

Sequence load_frames(const fs::path& frames, const fs::path& buffers, bool loop) {
  Sequence s;
  s.id = frames.filename().empty() ? frames.parent_path().filename().string()
                                   : frames.filename().string();
  s.loop = loop;
  if (fs::is_regular_file(frames) && is_unread_video(frames)) {
    throw RuntimeError("'" + frames.string() +
                       "': videos are read as .mp4, .mov, .avi or .m4v; give a frames folder "
                       "(ffmpeg -i VIDEO DIR/frame_%04d.png) for another container");
  } else if (fs::is_regular_file(frames) && is_video_file(frames)) {
    s.frames = read_video_luma(frames);  // an arbitrary video: no buffers unless given
  } else if (fs::is_regular_file(frames)) {
    s.frames.push_back(read_luma_mat(frames));
  } else {
    if (!fs::is_directory(frames))
      throw RuntimeError("'" + frames.string() + "' is neither a manifest, an image nor a folder");
    for (int i = 0; fs::exists(frames / frame_name(i, "png")); ++i)
      s.frames.push_back(read_luma_mat(frames / frame_name(i, "png")));
    if (s.frames.empty())
      throw RuntimeError("folder '" + frames.string() + "' holds no frame_0000.png");
  }
  load_buffers(s, buffers, static_cast<int>(s.frames.size()));
  for (const auto* list : {&s.masks, &s.motion})
    for (const auto& m : *list)
      if (m.size() != s.frames[0].size())
        throw RuntimeError("buffers in '" + buffers.string() + "' differ in size from the frames");
  return s;
}

std::vector<Sequence> load_manifest(const fs::path& manifest) {
  const auto m = formats::read_manifest(manifest);
  const auto folder = manifest.parent_path();
  std::vector<Sequence> out;
  for (std::size_t i = 0; i < m.items.size(); ++i) {
    const auto& item = m.items[i];
    if (item.kind != "still" && item.kind != "video") continue;
    const std::string at = "/items/" + std::to_string(i);
    const auto& attributes = item.attributes;
    bool loop = false;
    if (attributes.contains("loop")) {
      if (!attributes["loop"].is_boolean())
        formats::fail(m, at + "/attributes/loop", "expected true or false");
      loop = attributes["loop"].get<bool>();
    }
    fs::path buffers;
    if (attributes.contains("buffers")) {
      const auto& b = attributes["buffers"];
      if (!b.is_object() || !b.contains("path") || !b["path"].is_string())
        formats::fail(m, at + "/attributes/buffers", "expected an object with a \"path\" string");
      buffers = folder / b["path"].get<std::string>();
    }
    const char* role = item.kind == "still" ? "image" : "frames";
    if (!item.files.count(role))
      formats::fail(m, at + "/files",
                    item.kind == "still" ? "a still item needs the file role 'image'"
                                         : "a video item needs the file role 'frames' (a folder)");
    Sequence s = load_frames(folder / item.files.at(role).path, buffers, loop);
    s.id = item.id;
    s.group = item.group;
    out.push_back(std::move(s));
  }
  if (out.empty())
    throw RuntimeError("manifest '" + manifest.string() + "' has no still or video item");
  return out;
}

}  // namespace percept::metrics::temporal
