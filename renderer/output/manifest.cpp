#include "output/manifest.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "percept/core/errors.hpp"
#include "percept/core/sha256.hpp"
#include "percept/formats/manifest.hpp"

namespace percept::render {

namespace fs = std::filesystem;

nlohmann::json file_entry(const fs::path& root, const fs::path& file) {
  return formats::to_json(formats::hashed_file(root, file));
}

bool manifest_up_to_date(const fs::path& manifest, const std::string& config_hash) {
  formats::Manifest m;
  try {
    m = formats::read_manifest(manifest);
  } catch (const std::exception&) {
    return false;  // absent or unreadable: render again
  }
  if (m.config_hash != config_hash) return false;
  const fs::path root = manifest.parent_path();
  for (const auto& item : m.items)
    for (const auto& [role, file] : item.files) {
      const fs::path path = root / file.path;
      if (!file.sha256.empty()) {
        if (!fs::is_regular_file(path) || sha256_file(path) != file.sha256) return false;
      } else if (file.count && !file.pattern.empty()) {
        for (int i = 0; i < *file.count; ++i) {
          char name[256];
          std::snprintf(name, sizeof name, file.pattern.c_str(), i);
          if (!fs::is_regular_file(path / name)) return false;
        }
      } else if (!fs::exists(path)) {
        return false;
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
