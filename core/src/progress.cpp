#include "percept/core/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace percept {
namespace {
std::atomic<bool> global_quiet{false};

constexpr auto bar_interval = std::chrono::milliseconds(100);
constexpr auto line_interval = std::chrono::seconds(5);
}  // namespace

void Progress::set_quiet(bool quiet) { global_quiet = quiet; }

Progress::Progress(std::string label, std::uint64_t total, Mode mode)
    : label_(std::move(label)), total_(total), mode_(mode) {
  if (mode_ == Mode::automatic) {
    if (global_quiet)
      mode_ = Mode::quiet;
    else
      mode_ = isatty(STDERR_FILENO) ? Mode::bar : Mode::lines;
  }
  start_ = last_print_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { finish(); }

std::string Progress::format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const auto s = static_cast<long long>(std::llround(seconds));
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lld:%02lld", s / 60, s % 60);
  return buffer;
}

void Progress::tick(std::uint64_t n) {
  done_.fetch_add(n, std::memory_order_relaxed);
  if (mode_ == Mode::quiet) return;
  const auto now = std::chrono::steady_clock::now();
  const auto interval = mode_ == Mode::bar ? std::chrono::steady_clock::duration(bar_interval)
                                           : std::chrono::steady_clock::duration(line_interval);
  std::unique_lock lock(print_mutex_, std::try_to_lock);
  if (!lock.owns_lock() || now - last_print_ < interval) return;
  last_print_ = now;
  print(false);
}

void Progress::finish() {
  const std::lock_guard lock(print_mutex_);
  if (finished_) return;
  finished_ = true;
  if (mode_ != Mode::quiet) print(true);
}

void Progress::print(bool final_line) {
  const std::uint64_t done = done_.load(std::memory_order_relaxed);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double remaining = rate > 0 && total_ > done ? static_cast<double>(total_ - done) / rate
                                                     : (done >= total_ ? 0 : NAN);
  std::ostringstream line;
  if (mode_ == Mode::bar) {
    constexpr int width = 30;
    const double fraction = total_ ? std::min(1.0, static_cast<double>(done) / total_) : 1.0;
    const int filled = static_cast<int>(fraction * width);
    line << '\r' << label_ << " [" << std::string(filled, '#') << std::string(width - filled, ' ')
         << "] " << done << '/' << total_;
  } else {
    line << label_ << ": " << done << '/' << total_;
  }
  char rate_text[32];
  std::snprintf(rate_text, sizeof rate_text, "%.1f", rate);
  line << ' ' << rate_text << "/s";
  if (final_line)
    line << " done in " << format_duration(elapsed);
  else
    line << " ETA " << format_duration(remaining);
  if (mode_ == Mode::bar) line << "\x1b[K";
  if (final_line || mode_ == Mode::lines) line << '\n';
  std::cerr << line.str() << std::flush;
}

}  // namespace percept
