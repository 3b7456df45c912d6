#pragma once
#include <CLI/CLI.hpp>

namespace percept::study {
// Adds `percept study build` to the command line.
void register_commands(CLI::App& app);
}  // namespace percept::study
