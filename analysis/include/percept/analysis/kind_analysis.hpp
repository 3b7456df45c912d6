#pragma once
// A task kind's part of `percept analyze` (docs/architecture.md "Adding a task kind"): the block
// it adds to results.json, under the kind's name, and its section of report.html. The analysis
// part defines the hook and runs the registered ones; each kind defines its hook in its own file
// beside its server descriptor (study_server/src/study/kinds/<kind>.cpp), and the executable
// that runs `percept analyze` registers them (cli/parts/analysis_main.cpp), so that analysis
// depends on no kind and on nothing of the server.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/analysis/responses.hpp"
#include "percept/formats/results.hpp"

namespace percept::analysis {

// What a kind's summary may read.
struct KindAnalysisInput {
  // The participants the analysis includes (completed and not excluded, unless
  // --all-participants), in the order of the responses.
  const std::vector<const Participant*>& participants;
  // The report's label of an item id (the manifest's, display_label; the id without one).
  std::function<std::string(const std::string& item)> label;
};

struct KindAnalysis {
  std::string kind;  // the task kind's name (TaskKind::name) and its block's key in results.json
  // The block over the included participants; null when they hold none of the kind's trials
  // (results.json then has no block of that name).
  std::function<nlohmann::json(const KindAnalysisInput& input)> summarise;
  // The kind's section of report.html (starting at an <h2>) from its block; `results` is the
  // whole document (options: alpha, ...). Absent: the report shows nothing of the kind.
  std::function<std::string(const nlohmann::json& block, const formats::results::Document& results)>
      report_section;
  // The lines `percept analyze` prints for the block (each ending in a newline), after the
  // ranking tasks' lines. Absent: it prints none.
  std::function<std::string(const nlohmann::json& block)> text_summary;
};

// Adds a hook; one of the same kind is replaced (registering twice is harmless).
void register_kind_analysis(KindAnalysis hook);
// The registered hooks, in the order registered (the order of their report sections).
const std::vector<KindAnalysis>& kind_analyses();

// For a section to read like the rest of the report: text escaped for HTML, and a number with
// `digits` significant digits ("–" when it is not a finite number), as the report prints them.
std::string html_escape(const std::string& text);
std::string html_number(double value, int digits = 4);
std::string html_number(const nlohmann::json& value, int digits = 4);
// A value of a fitted scale whose largest |value| is `extent`: a fit constrained to mean 0
// leaves rounding noise (1e-17) on a middle item, which reads as 0 below 1e-9 of the extent.
double on_scale(double value, double extent);
std::string html_scale_number(double value, double extent, int digits = 4);
std::string html_scale_number(const nlohmann::json& value, double extent, int digits = 4);

}  // namespace percept::analysis
