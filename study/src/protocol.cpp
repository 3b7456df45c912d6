#include "protocol.hpp"

#include "percept/core/config.hpp"

namespace percept::study {

nlohmann::json study_definition(const StudyConfig& config) {
  // Loaded through config::Document so that a syntax error names the file, line and column;
  // the keys themselves are checked by the server's reader once the manifest is there.
  nlohmann::json definition = config::Document::load_file(config.protocol).json();
  definition["id"] = config.study_id;
  definition["manifest"] = "manifest.json";
  if (!config.completion.is_null()) definition["completion"] = config.completion;
  return definition;
}

}  // namespace percept::study
