#include "percept/core/cli.hpp"
#include "percept/render/commands.hpp"

namespace percept::render {

void register_commands(CLI::App& app) {
  cli::add_unbuilt_verb(app, "render", "Render the stimuli of a scene or study config", 5);
  cli::add_unbuilt_verb(app, "preview", "Open an interactive window on a scene config", 5);
  cli::add_unbuilt_verb(app, "fractalize", "Texture gallery, fractalization and study pairs", 7);
}

}  // namespace percept::render
