// `percept render CONFIG --out DIR [--force] [--frames LIST] [--gl BACKEND]` and
// `percept preview CONFIG`.
#include <iostream>
#include <memory>
#include <sstream>

#include "percept/core/cli.hpp"
#include "percept/core/errors.hpp"
#include "percept/render/preview.hpp"
#include "percept/render/render.hpp"
#include "verbs.hpp"

namespace percept::render {
namespace {

struct RenderArgs {
  std::string config;
  std::string out;
  bool force = false;
  std::string frames;
  std::string gl;
};

struct PreviewArgs {
  std::string config;
  int exit_after = 0;
};

Scene load_config(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw UsageError("config file '" + path + "' does not exist");
  return load_scene(path);
}

void run_render(const RenderArgs& args) {
  const Scene scene = load_config(args.config);
  RenderOptions options;
  options.out_dir = args.out;
  options.force = args.force;
  options.backend = args.gl.empty() ? default_backend() : parse_backend(args.gl);
  if (!args.frames.empty()) options.frames = parse_frame_list(args.frames, scene.frame_count());
  const auto result = render_scene(scene, options);
  std::ostringstream text;
  if (result.skipped) {
    text << "up to date: " << scene.name << " (config hash " << result.config_hash.substr(0, 12)
         << ") is already rendered in " << args.out << "; nothing rendered (--force re-renders)";
  } else {
    text << "rendered " << result.frames_rendered << " frame"
         << (result.frames_rendered == 1 ? "" : "s") << " of " << scene.name << " in "
         << result.seconds << " s";
    if (!options.frames) text << "; manifest: " << result.manifest.string();
  }
  auto json = result.to_json();
  json["scene"] = scene.name;
  cli::print_result(json, text.str());
}

}  // namespace

void add_render_verb(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* verb = cli::add_verb(app, "render", "Render the stimuli of a scene config");
  verb->add_option("CONFIG", args->config, "Scene config (JSON, see docs/scene-format.md)")
      ->required();
  verb->add_option("--out", args->out, "Output folder (frames, videos, manifest.json)")->required();
  verb->add_flag("--force", args->force, "Re-render even when the config is unchanged");
  verb->add_option("--frames", args->frames,
                   "Only these frames, e.g. 0,5,10-20 (PNG/EXR only: no video, no manifest)");
  verb->add_option("--gl", args->gl, "GL back end: osmesa (default), egl or glfw");
  verb->callback([args] { run_render(*args); });
}

void add_preview_verb(CLI::App& app) {
  auto args = std::make_shared<PreviewArgs>();
  auto* verb = cli::add_verb(app, "preview",
                             "Open a window on a scene: drag orbits, wheel dollies, arrows step, "
                             "space plays, M switches method, Q quits");
  verb->add_option("CONFIG", args->config, "Scene config (JSON)")->required();
  verb->add_option("--exit-after", args->exit_after, "Close after this many frames (tests)");
  verb->callback([args] {
    const int shown = run_preview(load_config(args->config), {args->exit_after});
    cli::print_result({{"frames_shown", shown}},
                      "preview closed after " + std::to_string(shown) + " frames");
  });
}

}  // namespace percept::render
