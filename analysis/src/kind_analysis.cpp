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

}  // namespace percept::analysis
