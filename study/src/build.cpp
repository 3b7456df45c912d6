#include "percept/study/build.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>

#include "external_import.hpp"
#include "external_items.hpp"
#include "percept/core/config.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/log.hpp"
#include "percept/core/progress.hpp"
#include "percept/core/sha256.hpp"
#include "percept/core/version.hpp"
#include "percept/formats/manifest.hpp"
#include "percept/formats/version.hpp"
#include "percept/metrics/batch.hpp"
#include "percept/render/patterns/fractalization_stimuli.hpp"
#include "percept/render/render.hpp"
#include "percept/server/study.hpp"
#include "protocol.hpp"
#include "scene_variant.hpp"

namespace percept::study {
namespace fs = std::filesystem;
namespace pt = percept::render::patterns;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void write_text(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw RuntimeError("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
}

std::uintmax_t folder_bytes(const fs::path& dir) {
  std::uintmax_t total = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) total += entry.file_size();
  return total;
}

void build_rendered(const StudyConfig& config, const BuildOptions& options, BuildResult& result,
                    json& items, std::string& hash_input) {
  const fs::path scenes_dir = options.out / "scenes";
  std::set<std::string> names;
  std::vector<render::Scene> scenes;
  std::set<std::string> examples;  // scenes that are examples
  for (const auto& entry : config.scenes) {
    scenes.push_back(study_scene(config, entry, options.preview));
    if (!names.insert(scenes.back().name).second)
      throw ConfigError(config.file.string() + " at " + entry.where + ": scene name '" +
                        scenes.back().name + "' is used twice; rename one with \"name\"");
  }
  // Each example is its own one-method still, named after the example.
  for (const auto& example : config.examples) {
    StudyConfig one = config;
    one.methods = json::array();
    for (const auto& m : config.methods)
      if (m["name"] == example.method) one.methods.push_back(m);
    SceneEntry entry;
    entry.config = example.scene;
    entry.name = example.name;
    entry.still = true;
    entry.still_time = example.still_time;
    entry.where = example.where;
    scenes.push_back(study_scene(one, entry, options.preview));
    if (!names.insert(example.name).second)
      throw ConfigError(config.file.string() + " at " + example.where + ": the name '" +
                        example.name + "' is also a scene's");
    examples.insert(example.name);
  }
  // External methods' frames are checked against every ranked scene before anything is written.
  std::vector<const render::Scene*> ranked;
  for (const auto& scene : scenes)
    if (!examples.count(scene.name)) ranked.push_back(&scene);
  const fs::path scratch = options.out / ".external-scratch";
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  std::vector<ExternalInput> externals;
  try {
    externals = check_external(config, ranked, scratch, options.out, options.force);
  } catch (...) {
    fs::remove_all(scratch, ignored);
    throw;
  }
  // Scenes of an earlier version of the config are not part of the study any more.
  if (fs::is_directory(scenes_dir))
    for (const auto& dir : fs::directory_iterator(scenes_dir))
      if (dir.is_directory() && !names.count(dir.path().filename().string()) &&
          fs::exists(dir.path() / "manifest.json"))
        fs::remove_all(dir.path());

  for (const auto& scene : scenes) {
    render::RenderOptions ro;
    ro.out_dir = scenes_dir / scene.name;
    ro.force = options.force;
    ro.backend = options.backend;
    const auto r = render::render_scene(scene, ro);
    SceneTiming t{scene.name,       r.skipped,       scene.frame_count(),
                  scene.width,      scene.height,    scene.still() ? 0.0 : scene.fps,
                  r.render_seconds, r.encode_seconds};
    log::info(r.skipped ? "study: " + scene.name + " is current, not rendered"
                        : "study: rendered " + scene.name);
    result.scenes.push_back(t);
    (r.skipped ? result.skipped : result.built) += 1;
    result.render_seconds += r.render_seconds;
    result.encode_seconds += r.encode_seconds;
    hash_input += "\n" + scene.name + " " + r.config_hash;
    // Paths of a scene's manifest are relative to its own folder; the study's to the study's.
    const std::string prefix = "scenes/" + scene.name + "/";
    for (auto item : formats::read_manifest(r.manifest).items) {
      if (examples.count(scene.name)) {  // shown with a task, never ranked
        item.id = item.label = scene.name;
        item.group = "example";
      }
      for (auto& [role, file] : item.files) file.path = prefix + file.path;
      if (item.attributes.contains("buffers"))
        item.attributes["buffers"]["path"] =
            prefix + item.attributes["buffers"]["path"].get<std::string>();
      items.push_back(formats::to_json(item));
    }
  }
  std::set<std::string> imported, motion_scenes;
  for (const auto& input : externals)
    if (input.method->motion == "scene" && !input.scene->still())
      motion_scenes.insert(input.scene->name);
  if (!motion_scenes.empty()) {
    auto context = render::create_context({options.backend});
    for (const auto* scene : ranked)
      if (motion_scenes.count(scene->name) &&
          export_scene_motion(*scene, options.out, options.force))
        log::info("study: exported the exact motion of " + scene->name);
  }
  for (const auto& input : externals) {
    const auto r = import_external(input, options.out);
    (r.skipped ? result.skipped : result.built) += 1;
    result.encode_seconds += r.seconds;
    hash_input += "\nexternal " + input.scene->name + " " + input.method->name + " " + input.hash;
    imported.insert(input.scene->name + "/" + input.method->name);
    items.push_back(r.item);
  }
  fs::remove_all(scratch, ignored);
  // External methods or scenes no longer in the config.
  const fs::path external_dir = options.out / "external";
  if (fs::is_directory(external_dir))
    for (const auto& scene_dir : fs::directory_iterator(external_dir)) {
      for (const auto& dir : fs::directory_iterator(scene_dir.path())) {
        const std::string scene = scene_dir.path().filename().string();
        const std::string name = dir.path().filename().string();
        const bool motion = name == "motion" || name == "motion.config_hash";
        if (motion ? !motion_scenes.count(scene) : !imported.count(scene + "/" + name))
          fs::remove_all(dir.path(), ignored);
      }
      if (fs::is_empty(scene_dir.path())) fs::remove(scene_dir.path(), ignored);
    }
}

// metrics.csv exactly as `percept metric batch` writes it (`percept analyze --metrics` reads it).
void write_metrics(const fs::path& manifest, const std::vector<std::string>& names,
                   unsigned threads, const fs::path& out) {
  metrics::write_csv(out, metrics::run_batch(metrics::read_pair_items(manifest), names, threads));
}

// metrics.csv of the pair items, recomputed only when they (ids, files, SHA-256) or the metric
// list change; removed when the config asks for no metrics.
void update_metrics(const StudyConfig& config, const BuildOptions& options, const json& items,
                    const fs::path& manifest, BuildResult& result) {
  const fs::path csv = options.out / "metrics.csv", stamp = options.out / "metrics.inputs";
  std::error_code ignored;
  if (config.metrics.empty()) {
    fs::remove(csv, ignored);
    fs::remove(stamp, ignored);
    return;
  }
  std::string inputs = "metrics";
  for (const auto& m : config.metrics) inputs.append(" ").append(m);
  for (const auto& item : items) inputs.append("\n").append(item.dump());
  inputs = sha256_hex(inputs.append("\n").append(version()));
  std::string previous;
  if (std::ifstream in(stamp); in) std::getline(in, previous);
  if (!options.force && previous == inputs && fs::exists(csv)) {
    log::info("study: metrics.csv is current");
    return;
  }
  const auto metrics_start = Clock::now();
  write_metrics(manifest, config.metrics, options.threads, csv);
  write_text(stamp, inputs + "\n");
  result.metrics_seconds += since(metrics_start);
}

void build_fractalization(const StudyConfig& config, const BuildOptions& options,
                          BuildResult& result, json& items, std::string& hash_input) {
  pt::FractalizationConfig stimuli = pt::load_fractalization_config(config.file);
  if (stimuli.study_id != config.study_id)
    throw ConfigError(config.file.string() + ": study_id differs from the stimuli's");
  if (options.preview < 1.0) {
    // A multiple of 16 keeps every octave of the fractalization (f = 1, 2, 4) an exact tiling.
    stimuli.size =
        std::max(64, static_cast<int>(std::lround(stimuli.size * options.preview / 16.0)) * 16);
    stimuli.pair_gap =
        std::max(2, static_cast<int>(std::lround(stimuli.pair_gap * options.preview)));
  }
  pt::FractalizationBuildOptions o;
  o.out = options.out;
  o.force = options.force;
  o.threads = options.threads;
  Progress progress("fractalize " + config.study_id,
                    stimuli.sets.size() * stimuli.classes.size() + stimuli.textures.size());
  o.tick = [&progress] { progress.tick(); };
  const auto start = Clock::now();
  const auto built = pt::build_fractalization_stimuli(stimuli, o);
  progress.finish();
  result.render_seconds += since(start);
  result.built = built.built;
  result.skipped = built.skipped;
  for (const auto& item : built.manifest_contents.items) items.push_back(formats::to_json(item));
  hash_input += "\nstimuli " + stimuli.config_hash + " size " + std::to_string(stimuli.size);

  update_metrics(config, options, items, built.manifest, result);
}

void build_items(const StudyConfig& config, const BuildOptions& options, BuildResult& result,
                 json& items, std::string& hash_input) {
  if (options.preview < 1.0)
    throw UsageError("a study of external items has no --preview: its files are shown as they are");
  const fs::path scratch = options.out / ".external-scratch";
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  std::vector<ItemInput> inputs;
  try {
    inputs = check_items(config, scratch, options.out, options.force);
  } catch (...) {
    fs::remove_all(scratch, ignored);
    throw;
  }
  std::set<std::string> names;
  for (const auto& input : inputs) {
    const auto r = import_item(config, input, options.out);
    (r.skipped ? result.skipped : result.built) += 1;
    result.encode_seconds += r.seconds;
    hash_input += "\nitem " + input.item->name + " " + input.hash;
    names.insert(input.item->name);
    items.push_back(r.item);
  }
  fs::remove_all(scratch, ignored);
  // Items no longer in the config.
  const fs::path items_dir = options.out / "items";
  if (fs::is_directory(items_dir))
    for (const auto& dir : fs::directory_iterator(items_dir))
      if (!names.count(dir.path().filename().string())) fs::remove_all(dir.path(), ignored);
}

}  // namespace

fs::path default_out(const StudyConfig& config, double preview) {
  return fs::path("var") / "studies" / (config.study_id + (preview < 1.0 ? "-preview" : ""));
}

json BuildResult::to_json() const {
  json s = json::array();
  for (const auto& t : scenes)
    s.push_back({{"name", t.name},
                 {"skipped", t.skipped},
                 {"frames", t.frames},
                 {"resolution", {t.width, t.height}},
                 {"fps", t.fps},
                 {"render_seconds", t.render_seconds},
                 {"encode_seconds", t.encode_seconds}});
  return {{"manifest", manifest.string()},
          {"study", study.string()},
          {"config_hash", config_hash},
          {"items", items},
          {"built", built},
          {"skipped", skipped},
          {"scenes", s},
          {"render_seconds", render_seconds},
          {"encode_seconds", encode_seconds},
          {"metrics_seconds", metrics_seconds},
          {"seconds", seconds},
          {"bytes", bytes}};
}

BuildResult build(const StudyConfig& config, const BuildOptions& options) {
  if (!(options.preview > 0.0 && options.preview <= 1.0))
    throw UsageError("--preview must lie in (0, 1]");
  const auto start = Clock::now();
  BuildResult result;
  fs::create_directories(options.out);
  json items = json::array();
  std::string hash_input = config.canonical.dump() + "\npreview " + std::to_string(options.preview);
  if (config.kind == StudyKind::render)
    build_rendered(config, options, result, items, hash_input);
  else if (config.kind == StudyKind::items)
    build_items(config, options, result, items, hash_input);
  else
    build_fractalization(config, options, result, items, hash_input);
  result.config_hash = sha256_hex(hash_input);
  result.items = items.size();
  for (auto& item : items) item["attributes"]["preview"] = options.preview;

  // The study's manifest replaces the fractalization's own (same items, the study's hash).
  result.manifest = options.out / "manifest.json";
  formats::Manifest manifest{config.study_id, result.config_hash, formats::version_stamp(), {}, {}};
  for (std::size_t i = 0; i < items.size(); ++i)
    manifest.items.push_back(
        formats::parse_manifest_item(items[i], "item " + std::to_string(i + 1) + " of the study"));
  formats::write_manifest(result.manifest, manifest, 1);
  // External pairs' metrics are read from the study's manifest, as `percept metric batch` does.
  if (config.kind == StudyKind::items)
    update_metrics(config, options, items, result.manifest, result);
  result.study = options.out / "study.json";
  write_text(result.study, study_definition(config, options.preview).dump(1) + "\n");
  // The server's own reader checks the definition against the manifest: item ids, files, texts.
  server::load_study(options.out);
  result.seconds = since(start);
  result.bytes = folder_bytes(options.out);
  return result;
}

}  // namespace percept::study
