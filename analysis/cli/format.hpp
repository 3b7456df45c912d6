#pragma once
// Small helpers shared by the analysis verbs.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace percept::analysis::cli_util {

// Human-readable number (6 significant digits); "undefined" for NaN.
inline std::string fmt(double v) {
  if (v != v) return "undefined";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// p-value for text: below 1e-300 the log10 says how small.
inline std::string fmt_p(double p, double log10_p) {
  if (p == 0 && log10_p == log10_p) return "10^" + fmt(log10_p);
  return fmt(p);
}

}  // namespace percept::analysis::cli_util
