#pragma once
// Leveled logging to stderr (stdout is reserved for results and --json).
// --quiet shows errors only; --verbose adds debug messages.
#include <string_view>

namespace percept::log {

enum class Level { error = 0, warn = 1, info = 2, debug = 3 };

void set_level(Level level);
Level level();
bool enabled(Level level);

void error(std::string_view message);
void warn(std::string_view message);
void info(std::string_view message);
void debug(std::string_view message);

}  // namespace percept::log
