#include "output/manifest.hpp"

#include <cstdio>
#include <fstream>

#include "output/sha256.hpp"
#include "percept/core/errors.hpp"

namespace percept::render {

namespace fs = std::filesystem;

nlohmann::json file_entry(const fs::path& root, const fs::path& file) {
  return {{"path", fs::relative(file, root).generic_string()}, {"sha256", sha256_file(file)}};
}

bool manifest_up_to_date(const fs::path& manifest, const std::string& config_hash) {
  std::ifstream in(manifest);
  if (!in) return false;
  const auto value = nlohmann::json::parse(in, nullptr, false);
  if (value.is_discarded() || !value.is_object() || value.value("config_hash", "") != config_hash)
    return false;
  const fs::path root = manifest.parent_path();
  if (!value.contains("items") || !value["items"].is_array()) return false;
  for (const auto& item : value["items"]) {
    if (!item.contains("files") || !item["files"].is_object()) return false;
    for (const auto& [role, file] : item["files"].items()) {
      if (!file.contains("path") || !file["path"].is_string()) return false;
      const fs::path path = root / file["path"].get<std::string>();
      if (file.contains("sha256")) {
        if (!fs::is_regular_file(path) || sha256_file(path) != file["sha256"].get<std::string>())
          return false;
      } else if (file.contains("pattern") && file.contains("count")) {
        const auto pattern = file["pattern"].get<std::string>();
        const int count = file["count"].get<int>();
        for (int i = 0; i < count; ++i) {
          char name[256];
          std::snprintf(name, sizeof name, pattern.c_str(), i);
          if (!fs::is_regular_file(path / name)) return false;
        }
      } else if (!fs::exists(path)) {
        return false;
      }
    }
  }
  return true;
}

void write_manifest(const fs::path& manifest, const nlohmann::json& value) {
  const fs::path temporary = manifest.string() + ".tmp";
  {
    std::ofstream out(temporary);
    if (!out) throw RuntimeError("cannot write " + temporary.string());
    out << value.dump(2) << '\n';
    if (!out) throw RuntimeError("cannot write " + temporary.string());
  }
  fs::rename(temporary, manifest);
}

}  // namespace percept::render
