#include "percept/core/cli.hpp"
#include "verbs.hpp"

namespace percept::render {

void add_render_verb(CLI::App& app) {
  cli::add_unbuilt_verb(app, "render", "Render the stimuli of a scene or study config", 5);
}

void add_preview_verb(CLI::App& app) {
  cli::add_unbuilt_verb(app, "preview", "Open an interactive window on a scene config", 5);
}

}  // namespace percept::render
