#pragma once
// Progress of long work, on stderr: a bar with rate and ETA on a terminal, a plain line every
// few seconds (and at the end) when stderr is not a terminal (CI logs), nothing when quiet.
// tick() is thread-safe and cheap; printing is rate-limited.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace percept {

class Progress {
 public:
  enum class Mode { automatic, bar, lines, quiet };

  Progress(std::string label, std::uint64_t total, Mode mode = Mode::automatic);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void tick(std::uint64_t n = 1);
  void finish();  // prints the final state once; also called by the destructor

  // Global default for Mode::automatic: set from --quiet by the command line.
  static void set_quiet(bool quiet);

  // Formats seconds as H:MM:SS or M:SS (exposed for tests).
  static std::string format_duration(double seconds);

 private:
  void print(bool final_line);

  std::string label_;
  std::uint64_t total_;
  Mode mode_;
  std::atomic<std::uint64_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  std::mutex print_mutex_;
  bool finished_ = false;
};

}  // namespace percept
