#pragma once
// `percept study build CONFIG --out DIR [--preview SCALE]`: everything a study needs in one
// folder that `percept serve DIR` runs: the stimuli (rendered scenes or fractalized pairs),
// manifest.json, study.json with the real item ids, and metrics.csv where the config asks for
// metrics. What is current is not rebuilt (per scene: the renderer's config hash; per pair:
// its inputs hash; metrics: the manifest they were computed from).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/render/context.hpp"
#include "percept/study/study_config.hpp"

namespace percept::study {

struct BuildOptions {
  std::filesystem::path out;
  double preview = 1.0;  // (0, 1]: scales resolution, frames, texture size (docs/studies.md)
  bool force = false;
  render::Backend backend = render::Backend::osmesa;
  unsigned threads = 0;  // fractalization and metrics workers (0: all cores)
};

struct SceneTiming {
  std::string name;
  bool skipped = false;
  int frames = 0, width = 0, height = 0;
  double fps = 0, render_seconds = 0, encode_seconds = 0;
};

struct BuildResult {
  std::filesystem::path manifest, study;
  std::string config_hash;
  std::size_t items = 0;
  int built = 0, skipped = 0;  // scenes or pairs
  std::vector<SceneTiming> scenes;
  double render_seconds = 0;  // rendering frames, or fractalizing pairs
  double encode_seconds = 0;  // video encoding and hashing
  double metrics_seconds = 0;
  double seconds = 0;        // the whole build
  std::uintmax_t bytes = 0;  // the stimulus set on disk (the whole output folder)
  nlohmann::json to_json() const;
};

BuildResult build(const StudyConfig& config, const BuildOptions& options);

// The default output folder: var/studies/<study_id> (…-preview for a preview).
std::filesystem::path default_out(const StudyConfig& config, double preview);

}  // namespace percept::study
