#include "percept/core/log.hpp"

#include <atomic>
#include <iostream>
#include <mutex>

namespace percept::log {
namespace {
std::atomic<Level> current{Level::info};
std::mutex stderr_mutex;

void write(Level at, std::string_view tag, std::string_view message) {
  if (!enabled(at)) return;
  const std::lock_guard lock(stderr_mutex);
  std::cerr << "percept: " << tag << message << '\n';
}
}  // namespace

void set_level(Level level) { current = level; }
Level level() { return current; }
bool enabled(Level level) { return static_cast<int>(level) <= static_cast<int>(current.load()); }

void error(std::string_view message) { write(Level::error, "error: ", message); }
void warn(std::string_view message) { write(Level::warn, "warning: ", message); }
void info(std::string_view message) { write(Level::info, "", message); }
void debug(std::string_view message) { write(Level::debug, "debug: ", message); }

}  // namespace percept::log
