#pragma once
#include <CLI/CLI.hpp>

namespace percept::metrics::temporal {
// Adds `percept metric temporal` (docs/temporal-metrics.md).
void add_command(CLI::App& metric);
}  // namespace percept::metrics::temporal
