#pragma once
// study.json for `percept serve`: the config's protocol (a study definition, docs/formats.md)
// with the study's id, its manifest and, when the config sets one, its completion code.
#include <nlohmann/json.hpp>

#include "percept/study/study_config.hpp"

namespace percept::study {

nlohmann::json study_definition(const StudyConfig& config);

}  // namespace percept::study
