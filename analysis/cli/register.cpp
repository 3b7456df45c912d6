#include "percept/analysis/commands.hpp"
#include "percept/core/cli.hpp"

namespace percept::analysis {

void register_stats_command(CLI::App& app);    // stats_commands.cpp
void register_analyze_command(CLI::App& app);  // analyze_command.cpp

void register_commands(CLI::App& app) {
  register_stats_command(app);
  cli::add_unbuilt_verb(app, "analyze", "Analyse a responses export into tables and a report", 3);
}

}  // namespace percept::analysis
