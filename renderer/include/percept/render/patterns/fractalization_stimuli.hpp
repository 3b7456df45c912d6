#pragma once
// The stimuli of the fractalization study (thesis ch. 10): for each set and class, the original
// gallery texture (or a user's texture), its fractalized version and the two side by side,
// plus manifest.json (docs/formats.md). Items whose inputs have not changed since the last build
// (the inputs hash and the file hashes in the previous manifest) are not recomputed.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/formats/manifest.hpp"
#include "percept/render/patterns/fractalize.hpp"
#include "percept/render/patterns/gallery.hpp"

namespace percept::render::patterns {

// Bumped when a generator or the fractalization changes its output for the same parameters, so
// that stale stimuli are rebuilt.
inline constexpr const char* kStimuliGeneratorVersion = "percept-stimuli/1";

struct StimulusSet {
  std::string name;  // "S1", "S2"
  std::uint64_t seed = 1;
  int variant = 1;
};

struct UserTexture {
  std::string set;
  std::string group;  // the texture class it stands for (free text)
  std::string label;
  std::filesystem::path file;  // absolute, or relative to the config's folder
  bool tileable = false;       // false: mirrored repeat when minifying
};

struct FractalizationConfig {
  std::string study_id = "fractalization";
  int size = 512;
  int bits = 8;
  int pair_gap = 16;
  float pair_background = 1.0f;
  FractalizeOptions fractalization;
  std::vector<StimulusSet> sets;
  std::vector<MediumClass> classes;
  std::vector<UserTexture> textures;
  std::string config_hash;  // sha256 of the canonical config and the generator version
};

// Reads the "study_id" and "stimuli" keys of a study config (other top-level keys belong to the
// study protocol and are left to their readers). Errors name the file, line and JSON path.
FractalizationConfig load_fractalization_config(const std::filesystem::path& file);

// The texture seed of a gallery set: the same (seed, variant) in `gallery` and `study` gives
// the same textures.
std::uint64_t set_seed(std::uint64_t seed, int variant);

struct FractalizationBuildOptions {
  std::filesystem::path out;
  bool force = false;          // rebuild every item
  bool contact_sheet = true;   // out/contact_sheet.png: originals and fractalized, per set
  unsigned threads = 0;        // 0: one per hardware thread
  std::function<void()> tick;  // called once per item (from the worker threads)
};

struct FractalizationBuildResult {
  int built = 0;
  int skipped = 0;
  std::filesystem::path manifest;
  formats::Manifest manifest_contents;  // what `manifest` holds
};

FractalizationBuildResult build_fractalization_stimuli(const FractalizationConfig& config,
                                                       const FractalizationBuildOptions& options);

}  // namespace percept::render::patterns
