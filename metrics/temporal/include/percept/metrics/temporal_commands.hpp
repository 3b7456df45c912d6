#pragma once
#include <CLI/CLI.hpp>

namespace percept::metrics {
// Adds `metric temporal` alone (percept-metrics-temporal; docs/temporal-metrics.md).
void register_temporal_commands(CLI::App& app);
}  // namespace percept::metrics
