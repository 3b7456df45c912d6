#pragma once
#include <CLI/CLI.hpp>

namespace percept::analysis {
// Adds this part's verbs to the `percept` command line.
void register_commands(CLI::App& app);
}  // namespace percept::analysis
