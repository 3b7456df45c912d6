#include "percept/formats/manifest.hpp"

#include <fstream>
#include <iterator>

#include "percept/core/errors.hpp"
#include "percept/core/sha256.hpp"

namespace percept::formats {

namespace fs = std::filesystem;

namespace {

ManifestFile read_file(config::Node f) {
  ManifestFile file;
  file.path = f.string("path");
  file.sha256 = f.string("sha256", "");
  if (f.has("count")) file.count = static_cast<int>(f.integer("count"));
  file.pattern = f.string("pattern", "");
  f.finish();
  const fs::path p(file.path);
  if (p.is_absolute() || file.path.find("..") != std::string::npos)
    f.fail_at("path", "must be a relative path inside the manifest's folder");
  return file;
}

ManifestItem read_item(config::Node node) {
  ManifestItem item;
  item.id = node.string("id");
  item.label = node.string("label", item.id);
  item.group = node.string("group", "");
  item.kind = node.one_of("kind", {"still", "video", "pair"});
  if (auto attributes = node.optional("attributes")) {
    if (!attributes->is_object()) node.fail_at("attributes", "expected an object");
    item.attributes = attributes->json();
  }
  if (auto files = node.optional("files")) {
    for (auto it = files->json().begin(); it != files->json().end(); ++it)
      item.files[it.key()] = read_file(files->object(it.key()));
    files->finish();
  }
  node.finish();
  return item;
}

}  // namespace

Manifest read_manifest(const fs::path& file) {
  Manifest m;
  m.source = config::Document::load_file(file);
  auto root = m.source->root();
  const std::string format = root.string("format");
  if (format != manifest_format)
    root.fail_at("format",
                 "expected \"" + std::string(manifest_format) + "\", got \"" + format + "\"");
  m.study_id = root.string("study_id", "");
  m.config_hash = root.string("config_hash", "");
  m.percept_version = root.string("percept_version", "");
  for (auto item : root.array("items")) m.items.push_back(read_item(item));
  root.finish();
  return m;
}

void fail(const Manifest& manifest, const std::string& pointer, std::string_view message) {
  if (!manifest.source) throw RuntimeError("manifest: at " + pointer + ": " + std::string(message));
  const auto& json = manifest.source->json();
  const nlohmann::json::json_pointer at(pointer);
  if (json.contains(at)) config::Node(*manifest.source, &json[at], at).fail(message);
  // An absent key: the error points at its parent's place in the file, with the key's path.
  const auto parent = at.parent_pointer();
  config::Node(*manifest.source, &json[parent], parent).fail_at(at.back(), message);
}

ManifestFile hashed_file(const fs::path& root, const fs::path& file) {
  return {fs::relative(file, root).generic_string(), sha256_file(file), std::nullopt, ""};
}

ManifestItem parse_manifest_item(const nlohmann::json& item, const std::string& name) {
  return read_item(config::Document::parse(item.dump(), name).root());
}

nlohmann::json to_json(const ManifestFile& f) {
  nlohmann::json entry = {{"path", f.path}};
  if (!f.sha256.empty()) entry["sha256"] = f.sha256;
  if (f.count) entry["count"] = *f.count;
  if (!f.pattern.empty()) entry["pattern"] = f.pattern;
  return entry;
}

nlohmann::json to_json(const ManifestItem& item) {
  nlohmann::json files = nlohmann::json::object();
  for (const auto& [role, f] : item.files) files[role] = to_json(f);
  return {{"id", item.id},     {"label", item.label},           {"group", item.group},
          {"kind", item.kind}, {"attributes", item.attributes}, {"files", files}};
}

nlohmann::json to_json(const Manifest& manifest) {
  nlohmann::json items = nlohmann::json::array();
  for (const auto& item : manifest.items) items.push_back(to_json(item));
  return {{"format", std::string(manifest_format)},
          {"study_id", manifest.study_id},
          {"config_hash", manifest.config_hash},
          {"percept_version", manifest.percept_version},
          {"items", items}};
}

void write_manifest(const fs::path& file, const Manifest& manifest, int indent) {
  const std::string text = to_json(manifest).dump(indent) + "\n";
  // Written only when its bytes change: an unchanged rebuild leaves the file (inode, mtime)
  // alone, so that whatever watches it does not rebuild.
  std::string before;
  if (std::ifstream current{file, std::ios::binary})
    before.assign(std::istreambuf_iterator<char>(current), {});
  if (before == text) return;
  const fs::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out.flush()) throw RuntimeError("cannot write '" + temporary.string() + "'");
  }
  fs::rename(temporary, file);
}

}  // namespace percept::formats
