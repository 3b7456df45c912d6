#pragma once
// The analysis results (docs/formats.md "Analysis results", "percept-analysis/1"): what
// `percept analyze` computes and writes as results.json, and what report.html and the CSV
// tables are rendered from. One typed document, one writer, one reader.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/formats/results_task.hpp"

namespace percept::formats::results {

inline constexpr std::string_view format = "percept-analysis/1";

struct Participants {
  std::size_t total = 0, included = 0;
  std::map<std::string, std::size_t> by_status;
  std::size_t failed_catch = 0, simulated = 0;
};

struct Options {
  double alpha = 0.05;
  bool holm = false;
  std::string groups_test;  // rank-sum | signed-rank
  std::size_t bootstrap = 0;
  std::uint64_t seed = 0;
  bool all_participants = false;
  std::size_t power_simulations = 0;
  std::string task_order;  // alphabetical | study
};

// A method rendered outside Percept (by group, with its label).
struct ExternalMethod {
  std::string group, label;
};

struct Document {
  std::vector<std::string> study_ids;
  Participants participants;
  Options options;
  std::vector<std::string> metrics;
  std::vector<Task> tasks;
  std::vector<ExternalMethod> external_methods;
  // Top-level blocks a task kind's analysis hook adds, written under the kind's name
  // (e.g. "forced_choice"); the schema does not look inside them.
  std::map<std::string, nlohmann::json> kind_blocks;
};

// results.json as written: non-finite numbers become null, and a top-level "warnings" array
// names each (core/json_output.hpp). Print it with dump(1).
nlohmann::json to_json(const Document& results);

// Reads a results document; the "warnings" are dropped (to_json writes them again). A missing
// key, a wrong type or another format string is a RuntimeError naming `source` and the JSON
// pointer (e.g. "results.json: /tasks/0/thesis/z/3 must be a number or null, not a string").
// Unknown keys inside a task are ignored; unknown top-level objects are kind blocks.
Document from_json(const nlohmann::json& json, std::string_view source = "results");

}  // namespace percept::formats::results
