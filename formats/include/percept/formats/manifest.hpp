#pragma once
// The stimulus manifest (docs/formats.md "Stimulus manifest"): one struct, one reader, one
// writer. `render`, `fractalize` and `study build` write it; `serve`, `metric batch`,
// `metric temporal` and `analyze` read it. Each reader adds only the checks of its own use
// (which file roles it needs, whether the files exist) through fail().
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "percept/core/config.hpp"

namespace percept::formats {

inline constexpr std::string_view manifest_format = "percept-manifest/1";

// One file of an item, by role (image, mp4, webm, lossless, poster, frames, original, …).
struct ManifestFile {
  std::string path;          // relative to the manifest's folder
  std::string sha256;        // empty: not recorded (folders of frames)
  std::optional<int> count;  // a folder of frames: how many, named by `pattern`
  std::string pattern;       // printf pattern of the frames, e.g. frame_%04d.png
};

struct ManifestItem {
  std::string id, label, group, kind;  // kind: still, video or pair; label: the id if absent
  nlohmann::json attributes = nlohmann::json::object();  // free-form: readers take what they know
  std::map<std::string, ManifestFile> files;
};

struct Manifest {
  std::string study_id, config_hash, percept_version;
  std::vector<ManifestItem> items;
  std::optional<config::Document> source;  // set by the reader: errors then name line and path
};

// Reads `file`: the format string, then the keys above; unknown keys and paths outside the
// manifest's folder are errors naming the file, line and JSON path (ConfigError).
Manifest read_manifest(const std::filesystem::path& file);

// An error at `pointer` (a JSON pointer such as "/items/3/files"), naming the file, line and
// JSON path when the manifest was read from a file: for the checks of one reader's own use.
[[noreturn]] void fail(const Manifest& manifest, const std::string& pointer,
                       std::string_view message);

// {path relative to root, SHA-256 of the file}: how writers record a file.
ManifestFile hashed_file(const std::filesystem::path& root, const std::filesystem::path& file);

// An item that a writer assembled as JSON, read by the same rules as read_manifest; `name` names
// it in errors.
ManifestItem parse_manifest_item(const nlohmann::json& item, const std::string& name);

nlohmann::json to_json(const ManifestFile& file);
nlohmann::json to_json(const ManifestItem& item);
nlohmann::json to_json(const Manifest& manifest);

// Writes to_json(manifest) indented by `indent` and a line end, through a temporary file renamed
// into place (a reader never sees half a manifest).
void write_manifest(const std::filesystem::path& file, const Manifest& manifest, int indent);

}  // namespace percept::formats
