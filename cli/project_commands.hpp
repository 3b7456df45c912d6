#pragma once
#include <CLI/CLI.hpp>

namespace percept::cli {
// Verbs that join several parts (study build, bench): they live with the executable.
void register_project_commands(CLI::App& app);
}  // namespace percept::cli
