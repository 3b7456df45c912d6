#include "percept/core/cli.hpp"
#include "percept/metrics/commands.hpp"
#include "percept/metrics/temporal_commands.hpp"
#include "temporal_command.hpp"

namespace percept::metrics {

void register_temporal_commands(CLI::App& app) {
  CLI::App* metric = cli::add_verb(app, "metric", metric_description);
  metric->require_subcommand(1);
  temporal::add_command(*metric);
}

}  // namespace percept::metrics
