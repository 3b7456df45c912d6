#pragma once
// A study config (stimuli_configs/*_study.json, region_methods_*.json; docs/studies.md): one
// file that says what a study shows and how it is run. Either `stimuli` (the fractalization
// pairs of thesis chapter 10, read by percept_render's patterns::load_fractalization_config) or
// `scenes` rendered with a list of methods (chapter 11), plus the `protocol` (a study definition
// whose ranking tasks name the items that the build writes). Errors name the file, line and JSON
// path.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace percept::study {

inline constexpr const char* kStudyConfigFormat = "percept-study-config/1";

enum class StudyKind { fractalization, render, items };

// One scene of a rendered study: a scene config, with the study's resolution, frame rate, loop
// length and methods put in.
struct SceneEntry {
  std::filesystem::path config;  // resolved against the study config's folder
  std::string name;              // the scene's own name unless renamed (item ids: <name>-<method>)
  bool still = false;            // one frame: the camera and objects frozen at `still_time`
  double still_time = 0.0;
  std::optional<double> loop_seconds;  // retimes the animation keys to this loop length
  std::string where;                   // JSON path of the entry, for messages
};

// A still rendered for the instructions, not for ranking (e.g. Appendix C's flatness figure):
// one scene, one method, frozen at `still_time`; its item id is `name`, its group "example".
struct ExampleEntry {
  std::string name;
  std::filesystem::path scene;  // a scene config (resolved)
  std::string method;
  double still_time = 0.0;
  std::string where;  // JSON path of the entry, for messages
};

// A method rendered outside Percept (docs/external-methods.md): per scene a PNG frame sequence
// (`frames`, printf pattern such as renders/{scene}/frame_%04d.png) or a video (`video`); paths
// relative to the study config, {scene} the scene's name. Items: <scene>-<name>, group <name>.
struct ExternalMethod {
  std::string name, label;
  std::string frames, video;  // exactly one is set (unresolved patterns)
  // "scene": rendered from the exported scene, so metrics use its exact motion; "flow": any
  // video, metrics use optical flow only.
  std::string motion = "scene";
  std::string where;  // JSON path of the entry, for messages
  std::string key() const { return frames.empty() ? "video" : "frames"; }
};

// An item of a study of external items only (`items`, docs/studies.md): a file or files made
// anywhere, shown as they are. Exactly one input: an `image` (PNG), a `video`, `frames` (a PNG
// pattern counted from 0, or a folder of frame_%04d.png) or an `original` + `distorted` pair of
// PNGs. Its item id is `name`.
struct ExternalItem {
  std::string name, group, label;
  std::string kind;  // "image", "video", "frames" or "pair": the key that names its input
  std::filesystem::path input;      // image, video or frame pattern; a pair's original (resolved)
  std::filesystem::path distorted;  // a pair's distorted image (resolved)
  bool loop = false;                // the frame after the last is the first (temporal metrics)
  std::string where;                // JSON path of the entry, for messages
};

struct StudyConfig {
  std::filesystem::path file;
  std::string study_id;
  std::string description;
  StudyKind kind = StudyKind::render;
  std::filesystem::path protocol;    // study definition template (resolved)
  nlohmann::json completion;         // replaces the protocol's completion when set
  std::vector<std::string> metrics;  // fractalization: batch metrics per pair
  // render studies
  int width = 640, height = 480;
  double fps = 25.0;
  nlohmann::json methods =
      nlohmann::json::array();  // scene-format method entries, style/pattern put in
  nlohmann::json video = nlohmann::json::object();  // scene-format output.video
  std::vector<SceneEntry> scenes;
  std::vector<ExampleEntry> examples;
  std::vector<ExternalMethod> external_methods;
  // studies of external items only: `resolution` and `frame_count` (when given) are what every
  // item must have, `fps` the rate of every video and frame sequence
  std::vector<ExternalItem> items;
  bool check_resolution = false;
  int frame_count = 0;       // 0: any
  nlohmann::json canonical;  // the config as parsed: hashed into the study's config hash
};

// Reads and checks a study config; unknown keys are refused with their JSON path.
StudyConfig load_study_config(const std::filesystem::path& file);

}  // namespace percept::study
