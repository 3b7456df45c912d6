#include "percept/core/cli.hpp"
#include "verbs.hpp"

namespace percept::render {

void add_fractalize_verb(CLI::App& app) {
  cli::add_unbuilt_verb(app, "fractalize", "Texture gallery, fractalization and study pairs", 7);
}

}  // namespace percept::render
