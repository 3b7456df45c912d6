#include "protocol.hpp"

#include <cmath>

#include "percept/core/config.hpp"

namespace percept::study {

nlohmann::json study_definition(const StudyConfig& config, double preview) {
  // Loaded through config::Document so that a syntax error names the file, line and column;
  // the keys themselves are checked by the server's reader once the manifest is there.
  nlohmann::json definition = config::Document::load_file(config.protocol).json();
  definition["id"] = config.study_id;
  definition["manifest"] = "manifest.json";
  if (!config.completion.is_null()) definition["completion"] = config.completion;
  // A preview's stimuli are `preview` times the size, so the window they need is too. Anything
  // else is left to the server's reader, which names the JSON path of a malformed size.
  auto* size = definition.contains("display") && definition["display"].is_object()
                   ? &definition["display"]["min_viewport"]
                   : nullptr;
  if (preview < 1.0 && size && size->is_array())
    for (auto& side : *size)
      if (side.is_number()) side = std::lround(side.get<double>() * preview);
  return definition;
}

}  // namespace percept::study
