#include "percept/analysis/commands.hpp"
#include "percept/core/cli.hpp"

namespace percept::analysis {

void register_commands(CLI::App& app) {
  cli::add_unbuilt_verb(app, "stats", "Ranking statistics: Kendall's W, Thurstone, rank tests", 3);
  cli::add_unbuilt_verb(app, "analyze", "Analyse a responses export into tables and a report", 3);
}

}  // namespace percept::analysis
