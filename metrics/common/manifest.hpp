#pragma once
// A stimulus manifest (docs/formats.md) as every metrics reader opens it: the document, its
// format checked. Readers ignore keys they do not know, so none calls finish().
#include <filesystem>
#include <string>

#include "percept/core/config.hpp"

namespace percept::metrics {

inline config::Document open_manifest(const std::filesystem::path& manifest) {
  auto doc = config::Document::load_file(manifest);
  auto root = doc.root();
  const std::string format = root.string("format");
  if (format != "percept-manifest/1")
    root.fail_at("format", "expected \"percept-manifest/1\", got \"" + format + "\"");
  return doc;
}

}  // namespace percept::metrics
