#include "percept/analysis/kind_analysis.hpp"

#include <cmath>
#include <cstdio>

#include "percept/formats/svg.hpp"

namespace percept::analysis {
namespace {

std::vector<KindAnalysis>& registered() {
  static std::vector<KindAnalysis> hooks;
  return hooks;
}

}  // namespace

void register_kind_analysis(KindAnalysis hook) {
  for (auto& h : registered())
    if (h.kind == hook.kind) {
      h = std::move(hook);
      return;
    }
  registered().push_back(std::move(hook));
}

const std::vector<KindAnalysis>& kind_analyses() { return registered(); }

std::string html_escape(const std::string& text) { return formats::svg::escape(text); }

std::string html_number(double x, int digits) {
  if (!std::isfinite(x)) return "–";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string html_number(const nlohmann::json& value, int digits) {
  return value.is_number() ? html_number(value.get<double>(), digits) : "–";
}

double on_scale(double value, double extent) {
  return std::abs(value) < 1e-9 * extent ? 0.0 : value;
}

std::string html_scale_number(double value, double extent, int digits) {
  return html_number(on_scale(value, extent), digits);
}

std::string html_scale_number(const nlohmann::json& value, double extent, int digits) {
  return value.is_number() ? html_scale_number(value.get<double>(), extent, digits) : "–";
}

}  // namespace percept::analysis
