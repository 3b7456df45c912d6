#pragma once
#include <CLI/CLI.hpp>

namespace percept::server {
void add_serve_command(CLI::App& app);
void add_export_command(CLI::App& app);
}  // namespace percept::server
