#pragma once
// The stimulus manifest (docs/formats.md): file entries with SHA-256, and the up-to-date check
// that lets an unchanged config render nothing.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace percept::render {

// {"path": relative to root, "sha256": ...}
nlohmann::json file_entry(const std::filesystem::path& root, const std::filesystem::path& file);

// True when `manifest` exists, carries `config_hash`, and every file it lists is there with its
// SHA-256 (frame folders: every frame file present).
bool manifest_up_to_date(const std::filesystem::path& manifest, const std::string& config_hash);

// Writes a JSON document (the scene export's manifest; stimulus manifests go through
// formats::write_manifest) through a temporary file and a rename, so a reader never sees half of
// it.
void write_manifest(const std::filesystem::path& manifest, const nlohmann::json& value);

}  // namespace percept::render
