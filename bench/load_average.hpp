#pragma once
// The 1, 5 and 15 minute load averages, as the benchmarks print them beside their numbers
// (other work on a shared machine shows here).
#include <fstream>
#include <string>

namespace percept::bench {

inline std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

}  // namespace percept::bench
