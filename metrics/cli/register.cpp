#include <cmath>
#include <cstdio>

#include "../temporal/temporal_command.hpp"
#include "commands_internal.hpp"
#include "percept/core/cli.hpp"
#include "percept/metrics/commands.hpp"

namespace percept::metrics {

void register_commands(CLI::App& app) {
  CLI::App* metric =
      cli::add_verb(app, "metric", "GLCM, ACE, image-quality and temporal metrics of images");
  metric->require_subcommand(1);
  cli_detail::add_glcm(*metric);
  cli_detail::add_ace(*metric);
  cli_detail::add_quality(*metric);
  cli_detail::add_batch(*metric);
  temporal::add_command(*metric);
}

}  // namespace percept::metrics
