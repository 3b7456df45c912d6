#pragma once
#include <CLI/CLI.hpp>

namespace percept::render {
void add_render_verb(CLI::App& app);      // render_verb.cpp
void add_preview_verb(CLI::App& app);     // render_verb.cpp
void add_fractalize_verb(CLI::App& app);  // fractalize_verb.cpp
}  // namespace percept::render
