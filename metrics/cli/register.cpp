#include "commands_internal.hpp"
#include "percept/core/cli.hpp"
#include "percept/core/companion.hpp"
#include "percept/metrics/commands.hpp"

namespace percept::metrics {

void register_commands(CLI::App& app) {
  CLI::App* metric = cli::add_verb(app, "metric", metric_description);
  metric->require_subcommand(1);
  cli_detail::add_glcm(*metric);
  cli_detail::add_ace(*metric);
  cli_detail::add_quality(*metric);
  cli_detail::add_batch(*metric);
  cli::add_forwarding_verb(*metric, "temporal", temporal_description, "percept-metrics-temporal");
}

}  // namespace percept::metrics
