// `percept fractalize gallery|apply|study`: the stimuli of the fractalization study (issue #7).
#include <chrono>
#include <filesystem>
#include <sstream>

#include "percept/core/cli.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/json_output.hpp"
#include "percept/core/log.hpp"
#include "percept/core/progress.hpp"
#include "percept/core/sha256.hpp"
#include "percept/render/patterns/contact_sheet.hpp"
#include "percept/render/patterns/fractalization_stimuli.hpp"
#include "percept/render/patterns/fractalize.hpp"
#include "percept/render/patterns/gallery.hpp"
#include "percept/render/patterns/image_io.hpp"
#include "percept/render/patterns/tileability.hpp"
#include "verbs.hpp"

namespace percept::render {
namespace {
namespace fs = std::filesystem;
namespace pt = percept::render::patterns;
using nlohmann::json;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string fixed(double v, int digits = 3) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

struct GalleryArgs {
  std::string set = "both";
  int size = 512;
  std::uint64_t seed = 1;
  std::string out;
  std::vector<std::string> classes;
  bool contact_sheet = false;
  int bits = 8;
};

void run_gallery(const GalleryArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::pair<std::string, int>> sets;
  if (a.set == "S1" || a.set == "both") sets.emplace_back("S1", 1);
  if (a.set == "S2" || a.set == "both") sets.emplace_back("S2", 2);
  std::vector<pt::MediumClass> classes;
  try {
    for (const std::string& name : a.classes) classes.push_back(pt::class_from_name(name));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (classes.empty()) classes = pt::all_classes();
  const fs::path out = a.out;
  json files = json::array();
  std::vector<std::vector<pt::Image>> images(sets.size());
  Progress progress("gallery", sets.size() * classes.size());
  for (std::size_t s = 0; s < sets.size(); ++s) {
    for (pt::MediumClass medium : classes) {
      const pt::MediumRequest request{medium, sets[s].second, a.size,
                                      pt::class_seed(pt::set_seed(a.seed, sets[s].second), medium)};
      pt::Image image = pt::make_medium(request);
      const fs::path file = out / sets[s].first / (pt::class_name(medium) + ".png");
      pt::write_gray_png(file, image, a.bits);
      files.push_back({{"set", sets[s].first},
                       {"class", pt::class_name(medium)},
                       {"path", file.string()},
                       {"sha256", sha256_file(file)}});
      images[s].push_back(std::move(image));
      progress.tick();
    }
  }
  progress.finish();
  json result = {{"out", out.string()}, {"size", a.size}, {"seed", a.seed}, {"files", files}};
  result["contact_sheet"] = nullptr;
  if (a.contact_sheet) {
    std::vector<std::vector<const pt::Image*>> rows;
    for (const auto& row : images) {
      rows.emplace_back();
      for (const pt::Image& image : row) rows.back().push_back(&image);
    }
    const fs::path sheet = out / "contact_sheet.png";
    pt::write_gray_png(sheet, pt::contact_sheet(rows, std::min(a.size, 256), 8), 8);
    result["contact_sheet"] = sheet.string();
  }
  result["seconds"] = seconds_since(start);
  cli::print_result(result, "wrote " + std::to_string(files.size()) + " textures to " +
                                out.string() + " in " + fixed(result["seconds"]) + " s");
}

struct ApplyArgs {
  std::string input, output;
  std::vector<double> scales{1.0, 2.0, 4.0};
  std::vector<double> weights{1.0 / 2.0, 1.0 / 3.0, 1.0 / 6.0};
  std::string blend = "linear";
  std::string minification = "area";
  bool not_tileable = false;
  int bits = 8;
};

void run_apply(const ApplyArgs& a) {
  pt::FractalizeOptions options;
  options.scales = a.scales;
  options.weights = a.weights;
  options.blend = pt::blend_from_string(a.blend);
  options.minification =
      a.minification == "point" ? pt::Minification::point : pt::Minification::area;
  options.addressing = a.not_tileable ? pt::Addressing::mirrored : pt::Addressing::periodic;
  try {
    pt::validate(options);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const pt::Image texture = pt::read_gray(a.input);
  json result = json::object();
  if (!a.not_tileable && !pt::looks_tileable(texture)) {
    const std::string warning = "'" + a.input +
                                "' does not look tileable (its wrap-around seam is rougher than "
                                "its interior); pass --not-tileable for mirrored repeat";
    log::warn(warning);
    json_output::add_warning(result, warning);
  }
  pt::Image fractal = pt::fractalize(texture, options);
  const std::size_t clipped = pt::clamp_unit(fractal);
  pt::write_gray_png(a.output, fractal, a.bits);
  const pt::Moments in = pt::moments(texture), outm = pt::moments(pt::quantized(fractal, a.bits));
  result.update({{"input", a.input},
                 {"output", a.output},
                 {"width", texture.width},
                 {"height", texture.height},
                 {"scales", options.scales},
                 {"weights", options.weights},
                 {"blend", pt::to_string(options.blend)},
                 {"minification", a.minification},
                 {"addressing", a.not_tileable ? "mirrored" : "periodic"},
                 {"mean_in", in.mean},
                 {"mean_out", outm.mean},
                 {"std_in", in.stddev},
                 {"std_out", outm.stddev},
                 {"clipped_pixels", clipped},
                 {"sha256", sha256_file(a.output)}});
  cli::print_result(result, "wrote " + a.output + " (mean " + fixed(in.mean) + " -> " +
                                fixed(outm.mean) + ", std " + fixed(in.stddev) + " -> " +
                                fixed(outm.stddev) + ")");
}

struct StudyArgs {
  std::string config;
  std::string out;
  bool force = false;
  bool no_contact_sheet = false;
  unsigned threads = 0;
};

void run_study(const StudyArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const pt::FractalizationConfig config = pt::load_fractalization_config(a.config);
  pt::FractalizationBuildOptions options;
  options.out = a.out.empty() ? fs::path("var") / "stimuli" / config.study_id : fs::path(a.out);
  options.force = a.force;
  options.contact_sheet = !a.no_contact_sheet;
  options.threads = a.threads;
  std::size_t total = config.sets.size() * config.classes.size() + config.textures.size();
  Progress progress("fractalize study", total);
  options.tick = [&progress] { progress.tick(); };
  const pt::FractalizationBuildResult r = pt::build_fractalization_stimuli(config, options);
  progress.finish();
  const double seconds = seconds_since(start);
  json result = {{"manifest", r.manifest.string()},
                 {"study_id", config.study_id},
                 {"config_hash", config.config_hash},
                 {"items", r.manifest_contents.items.size()},
                 {"built", r.built},
                 {"skipped", r.skipped},
                 {"seconds", seconds}};
  cli::print_result(result, "study '" + config.study_id + "': " + std::to_string(r.built) +
                                " pairs built, " + std::to_string(r.skipped) +
                                " current, manifest " + r.manifest.string() + " (" +
                                fixed(seconds) + " s)");
}

}  // namespace

void add_fractalize_verb(CLI::App& app) {
  CLI::App* verb =
      cli::add_verb(app, "fractalize", "Texture gallery, fractalization and study pairs");
  verb->require_subcommand(1);

  static GalleryArgs gallery;
  CLI::App* g = cli::add_verb(
      *verb, "gallery", "Write the procedural gallery: one tileable texture per NPR medium class");
  g->add_option("--set", gallery.set, "S1, S2 or both")
      ->check(CLI::IsMember({"S1", "S2", "both"}))
      ->capture_default_str();
  g->add_option("--size", gallery.size, "Texture side in pixels")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  g->add_option("--seed", gallery.seed, "Seed of the set")->capture_default_str();
  g->add_option("--out", gallery.out, "Output folder (DIR/<set>/<class>.png)")->required();
  g->add_option("--classes", gallery.classes, "Only these classes")->delimiter(',');
  g->add_flag("--contact-sheet", gallery.contact_sheet, "Also write DIR/contact_sheet.png");
  g->add_option("--bits", gallery.bits, "PNG bit depth")
      ->check(CLI::IsMember({8, 16}))
      ->capture_default_str();
  g->callback([] { run_gallery(gallery); });

  static ApplyArgs apply;
  CLI::App* a = cli::add_verb(*verb, "apply", "Fractalize one texture: T'(x) = sum_i w_i T(f_i x)");
  a->add_option("IN", apply.input, "Input PNG (8/16-bit, gray or colour)")
      ->required()
      ->check(CLI::ExistingFile);
  a->add_option("OUT", apply.output, "Output PNG (gray)")->required();
  a->add_option("--scales", apply.scales, "Frequency factors f_i")
      ->delimiter(',')
      ->capture_default_str();
  a->add_option("--weights", apply.weights, "Weights w_i (sum 1)")
      ->delimiter(',')
      ->capture_default_str();
  a->add_option("--blend", apply.blend, "linear (thesis) or variance-preserving (Yu et al.)")
      ->check(CLI::IsMember({"linear", "variance-preserving"}))
      ->capture_default_str();
  a->add_option("--minification", apply.minification,
                "area (exact area averaging) or point (no filtering, to compare)")
      ->check(CLI::IsMember({"area", "point"}))
      ->capture_default_str();
  a->add_flag("--not-tileable", apply.not_tileable,
              "The input does not wrap: minify its mirrored repeat");
  a->add_option("--bits", apply.bits, "PNG bit depth")
      ->check(CLI::IsMember({8, 16}))
      ->capture_default_str();
  a->callback([] { run_apply(apply); });

  static StudyArgs study;
  CLI::App* s = cli::add_verb(*verb, "study",
                              "Build both sets of pairs and manifest.json from a study config");
  s->add_option("CONFIG", study.config, "Study config (stimuli_configs/fractalization_study.json)")
      ->required()
      ->check(CLI::ExistingFile);
  s->add_option("--out", study.out, "Output folder (default var/stimuli/<study_id>)");
  s->add_flag("--force", study.force, "Rebuild every pair, even the current ones");
  s->add_flag("--no-contact-sheet", study.no_contact_sheet, "Skip contact_sheet.png");
  s->add_option("--threads", study.threads, "Worker threads (0: one per hardware thread)")
      ->capture_default_str();
  s->callback([] { run_study(study); });
}

}  // namespace percept::render
