#include <cmath>
#include <cstdio>

#include "commands_internal.hpp"
#include "percept/core/cli.hpp"
#include "percept/metrics/commands.hpp"
#include "../temporal/temporal_command.hpp"

namespace percept::metrics {

namespace cli_detail {
std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}
}  // namespace cli_detail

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
