#pragma once
// study.json for `percept serve`: the config's protocol (a study definition, docs/formats.md)
// with the study's id, its manifest and, when the config sets one, its completion code. For a
// `--preview` below 1, `display.min_viewport` is scaled with the stimuli.
#include <nlohmann/json.hpp>

#include "percept/study/study_config.hpp"

namespace percept::study {

nlohmann::json study_definition(const StudyConfig& config, double preview = 1.0);

}  // namespace percept::study
