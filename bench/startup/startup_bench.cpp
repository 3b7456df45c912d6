// Start-up of the three commands issue #18 sets goals for, side by side with the goals (and,
// with --baseline, with another percept binary in the same run): wall time (median, p90 over
// --runs), the median CPU time (user + system: what the command itself costs, apart from the
// wait for a core on a loaded machine), the largest RSS of any run (getrusage of the child,
// across its execs) and the number of shared libraries the dynamic linker maps
// (LD_DEBUG=files, one extra run).
// startup_bench [--runs N] [--percept PATH] [--baseline PATH]
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../load_average.hpp"
#include "gray_png.hpp"

extern char** environ;
namespace fs = std::filesystem;
using percept::test::write_gray_png;

namespace {

struct Command {
  std::string label;
  std::vector<std::string> args;
  double goal_ms;
  double goal_mb;  // 0: none
};

struct Result {
  double median_ms, p90_ms, cpu_ms, max_rss_mb;
  int libraries;
};

// Runs the command once; stderr goes to `err_file` (or /dev/null). Returns wall ms and rusage.
double run_once(const std::string& exe, const std::vector<std::string>& args, rusage& usage,
                const char* err_file, bool ld_debug) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err_file ? err_file : "/dev/null",
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_store;
  std::vector<char*> env;
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("LD_DEBUG=", 0) != 0) env.push_back(*e);
  if (ld_debug) env.push_back(const_cast<char*>("LD_DEBUG=files"));
  env.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), env.data()) != 0)
    throw std::runtime_error("cannot start " + exe);
  int status = 0;
  wait4(pid, &status, 0, &usage);
  const auto end = std::chrono::steady_clock::now();
  posix_spawn_file_actions_destroy(&actions);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(exe + " failed (status " + std::to_string(status) + ")");
  return std::chrono::duration<double, std::milli>(end - start).count();
}

int count_libraries(const std::string& exe, const std::vector<std::string>& args,
                    const fs::path& scratch) {
  rusage usage{};
  const fs::path log = scratch / "ld_debug.txt";
  run_once(exe, args, usage, log.c_str(), true);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  static const std::regex mapped(R"(file=(\S+) \[\d+\];\s+generating link map)");
  std::set<std::string> names;
  for (std::sregex_iterator it(s.begin(), s.end(), mapped), end; it != end; ++it)
    names.insert(fs::path((*it)[1].str()).filename().string());
  return static_cast<int>(names.size());
}

Result measure(const std::string& exe, const Command& c, int runs, const fs::path& scratch) {
  std::vector<double> wall, cpu;
  long max_rss_kb = 0;
  for (int i = 0; i < runs + 2; ++i) {  // two warm-up runs fill the page cache
    rusage usage{};
    const double ms = run_once(exe, c.args, usage, nullptr, false);
    if (i < 2) continue;
    wall.push_back(ms);
    const auto to_ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec / 1e3; };
    cpu.push_back(to_ms(usage.ru_utime) + to_ms(usage.ru_stime));
    max_rss_kb = std::max(max_rss_kb, usage.ru_maxrss);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  const auto at = [](const std::vector<double>& v, double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
  };
  return {at(wall, 0.5), at(wall, 0.9), at(cpu, 0.5), max_rss_kb / 1024.0,
          count_libraries(exe, c.args, scratch)};
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 30;
  std::string percept = PERCEPT_EXECUTABLE, baseline;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--percept" && i + 1 < argc)
      percept = argv[++i];
    else if (a == "--baseline" && i + 1 < argc)
      baseline = argv[++i];
    else {
      std::cerr << "usage: startup_bench [--runs N] [--percept PATH] [--baseline PATH]\n";
      return 2;
    }
  }
  const fs::path scratch =
      fs::temp_directory_path() / ("percept-startup-" + std::to_string(getpid()));
  fs::create_directories(scratch);
  std::ofstream(scratch / "ranks.csv") << "A,B,C,D,E\n1,2,3,4,5\n2,1,3,5,4\n1,3,2,4,5\n"
                                          "2,1,4,3,5\n1,2,3,5,4\n";
  write_gray_png(scratch / "a.png", 64, 64, 0);
  write_gray_png(scratch / "b.png", 64, 64, 9);
  const std::vector<Command> commands = {
      {"percept --version", {"--version"}, 20, 30},
      {"percept stats kendall-w ranks.csv",
       {"stats", "kendall-w", (scratch / "ranks.csv").string()},
       40,
       0},
      {"percept metric psnr a.png b.png",
       {"metric", "psnr", (scratch / "a.png").string(), (scratch / "b.png").string()},
       40,
       0}};

  std::cout << "load average before: " << percept::bench::load_average() << "; " << runs
            << " runs each, " << sysconf(_SC_NPROCESSORS_ONLN) << " CPUs\n";
  std::printf("%-36s %-9s %9s %9s %9s %9s %10s %9s %5s\n", "command", "binary", "median ms",
              "p90 ms", "goal ms", "cpu ms", "max RSS MB", "goal MB", "libs");
  for (const auto& c : commands) {
    for (const auto& [label, exe] :
         {std::pair{"percept", percept}, std::pair{"baseline", baseline}}) {
      if (exe.empty()) continue;
      const Result r = measure(exe, c, runs, scratch);
      const std::string goal_mb = c.goal_mb > 0 ? std::to_string(static_cast<int>(c.goal_mb)) : "-";
      std::printf("%-36s %-9s %9.1f %9.1f %9.0f %9.1f %10.1f %9s %5d\n", c.label.c_str(), label,
                  r.median_ms, r.p90_ms, c.goal_ms, r.cpu_ms, r.max_rss_mb, goal_mb.c_str(),
                  r.libraries);
    }
  }
  std::cout << "load average after: " << percept::bench::load_average() << '\n';
  fs::remove_all(scratch);
  return 0;
}
