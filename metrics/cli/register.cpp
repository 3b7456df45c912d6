#include "percept/core/cli.hpp"
#include "percept/metrics/commands.hpp"

namespace percept::metrics {

void register_commands(CLI::App& app) {
  cli::add_unbuilt_verb(app, "metric", "GLCM, ACE, image-quality and temporal metrics", 4);
}

}  // namespace percept::metrics
