#include "project_commands.hpp"

#include "percept/core/cli.hpp"

namespace percept::cli {

void register_project_commands(CLI::App& app) {
  add_unbuilt_verb(app, "bench", "Run the benchmarks and the side-by-side comparisons", 9);
}

}  // namespace percept::cli
