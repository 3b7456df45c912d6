#include "percept/render/commands.hpp"
#include "verbs.hpp"

namespace percept::render {

void register_commands(CLI::App& app) {
  add_render_verb(app);
  add_preview_verb(app);
  add_fractalize_verb(app);
}

}  // namespace percept::render
