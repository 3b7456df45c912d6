#pragma once
// Study-level analysis (`percept analyze`): per task, the statistics of thesis chapters 10-11
// gathered into one results document (formats/results.hpp, "percept-analysis/1"), then written
// as results.json, CSV tables and report.html with SVG figures.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "percept/analysis/pairwise.hpp"
#include "percept/analysis/responses.hpp"
#include "percept/formats/results.hpp"

namespace percept::analysis {

// metrics.csv: a header `item,<metric>,...` (or `id,group,<metric>,...` as `percept metric
// batch` writes it: group, label and kind columns are skipped); one row per item id; RFC 4180
// quoting; empty and nan cells are missing, inf cells are left out of correlations with a warning.
struct MetricTable {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> values;  // item → one value per metric (NaN missing)
};
MetricTable read_metrics_csv(const std::string& path);

struct StudyOptions {
  double alpha = 0.05;
  bool holm = false;
  PairTest pair_test = PairTest::rank_sum;  // which test draws the similarity groups
  std::size_t bootstrap = 200;
  std::uint64_t seed = 1;
  bool all_participants = false;  // include `active` and `abandoned` participants
  // Post-hoc power: simulated studies of each task's own fit (percept plan's code); 0 = none
  // (the library's default, for callers that analyse many panels; `percept analyze`: 200).
  std::size_t power_simulations = 0;
  // Ranking task ids in the study's order (read_study); empty: alphabetical. Tasks the list
  // lacks follow it, alphabetically.
  std::vector<std::string> task_order;
  // Per task id: the study's words for the report (criterion; the ends of the ranking).
  std::map<std::string, std::map<std::string, std::string>> task_words;
};

// The ranking tasks (type *_ranking) of a study definition: their ids in order and their words
// ("criterion"; "first" and "last" from "ends", English where given, else the first language).
// Errors name the file and the JSON path.
struct StudyDefinition {
  std::vector<std::string> task_order;
  std::map<std::string, std::map<std::string, std::string>> task_words;
};
StudyDefinition read_study(const std::string& study_json);

// The label a report shows for a manifest item: the manifest's label, except where it is only
// the method's id with a capital (what older renderers wrote, "Npr gabor"): then the thesis's
// name of that method ("NPR Gabor").
std::string display_label(const ManifestItem& item);

formats::results::Document analyze_study(const std::vector<Participant>& participants,
                                         const std::map<std::string, ManifestItem>& manifest,
                                         const MetricTable& metrics, const StudyOptions& options);

// Writes results.json, the CSV tables and report.html into `dir` (created if needed); returns
// the paths written.
std::vector<std::string> write_study_outputs(const formats::results::Document& results,
                                             const std::string& dir);
// The report alone (self-contained HTML with inline SVG).
std::string render_report_html(const formats::results::Document& results);

}  // namespace percept::analysis
