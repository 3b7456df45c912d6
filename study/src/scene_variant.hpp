#pragma once
// A scene config as a study uses it: the study's resolution, frame rate, methods and video
// settings put in, the loop retimed to the study's length or frozen into a still, and (for a
// preview) everything measured in pixels or frames scaled down (docs/studies.md, "Preview").
#include <nlohmann/json.hpp>

#include "percept/render/scene.hpp"
#include "percept/study/study_config.hpp"

namespace percept::study {

// The scene of `entry`, parsed and checked by the renderer's reader. `preview` in (0, 1]
// (1 = the full-size study).
render::Scene study_scene(const StudyConfig& config, const SceneEntry& entry, double preview);

// The method entries with their pattern scaled for a preview (frequency and bandwidth × 1/scale,
// capped at 0.25 cycles per pixel; tile × scale, a power of two ≥ 16).
nlohmann::json preview_methods(const nlohmann::json& methods, double preview);

// A side × scale, rounded to an even number of pixels (yuv420p) and at least 16.
int preview_side(int side, double preview);

}  // namespace percept::study
