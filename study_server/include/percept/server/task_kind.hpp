#pragma once
// One descriptor per task kind (docs/architecture.md "Adding a task kind"): how its study.json
// block is read, how a participant's presentation is drawn, what the page gets, how an answer
// is checked, what is stored with it, how it is exported and how `percept analyze` reads it. The
// kinds are listed in one table, study_server/src/study/kinds/registry.cpp; nothing else
// switches on a task's type.
#include <functional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/formats/responses.hpp"

namespace percept::config {
class Node;
}
namespace percept::analysis {
struct KindAnalysis;
}

namespace percept::server {

struct Study;
struct Task;
struct StoredTrial;

// What a kind may give the page: the served form of an item (opaque id, file URLs, size), never
// its real id.
struct PageContext {
  const std::string& language;
  std::function<nlohmann::json(const std::string& real_id)> item_json;
};

// The kind's cells of one CSV row of the responses export (docs/formats.md "Responses export").
struct CsvRow {
  std::string item, rank_position, tied_with;  // the columns after `position`
  std::string row_type, field, value;          // the appended columns of the same names
};

// The JSON export's lists of one participant: trials, forms, criteria, questionnaire.
using ExportLists = formats::responses::Lists;

class TaskKind {
 public:
  virtual ~TaskKind() = default;
  // The `type` of its study.json block and of its stored trials.
  virtual std::string_view name() const = 0;
  // The key of POST /api/answer that holds its answer ("ranking", "criteria", ...).
  virtual std::string_view answer_key() const = 0;
  // True when an answer ranks task.items (the dashboard's concordance, criteria_for).
  virtual bool ranks_items() const { return false; }

  // Reads the kind's keys of a task block (`id`, `type`, `prompt` are read already) into
  // `task`; a problem fails through `block`, which names the file, line and JSON path. The tasks
  // defined before it are in `study.tasks`.
  virtual void parse(config::Node& block, Task& task, const Study& study) const = 0;
  // A participant's presentation of the task (item order, sides), stored as
  // assignment.item_orders[task id]; null for none. `orders` holds the tasks' before it.
  virtual nlohmann::json assign(const Task& task, const nlohmann::json& orders,
                                std::mt19937_64& rng) const;
  // The kind's fields of the task in /api/state, beyond position, id, type, prompt, answered and
  // practice. `order` is this participant's item_orders entry (null when none).
  virtual void page(const Task& task, const nlohmann::json& order, const PageContext& ctx,
                    nlohmann::json& out) const = 0;
  // Checks an answer (the value of answer_key()) in the page's ids: task.items and `shown` (the
  // presentation, as assign() made it or task.items when none) hold the opaque ids the page
  // was given. Returns the canonical value to store; throws RequestError 400 (shape) or 422.
  virtual nlohmann::json check(const Task& task, const nlohmann::json& shown,
                               const nlohmann::json& answer) const = 0;
  // The canonical answer with the manifest's ids (`real` maps an opaque id, naming `where`).
  virtual nlohmann::json unblind(
      const nlohmann::json& canonical,
      const std::function<std::string(const std::string& opaque, const std::string& where)>& real)
      const = 0;
  // Adds what the export needs of the task to the stored task_info (practice is there already);
  // `answer` has the real ids, `language` is the study's first.
  virtual void stored_info(const Task& task, const nlohmann::json& answer,
                           const std::string& language, nlohmann::json& info) const;

  // The JSON export: puts a stored trial (`common` holds the fields every trial has; the kind
  // adds its own to common.fields) into the participant's lists.
  virtual void export_json(const StoredTrial& trial, formats::responses::Trial common,
                           ExportLists& lists) const = 0;
  // The CSV export: the rows of a stored trial, each through `row`.
  virtual void csv_rows(const StoredTrial& trial,
                        const std::function<void(const CsvRow&)>& row) const = 0;

  // The kind's fields of the task in the dashboard's statistics (GET /api/admin/stats, "tasks"),
  // beside task, type, answers and mean_client_ms (a ranking: its criterion and direction).
  virtual void dashboard(const Task& task, nlohmann::json& out) const;

  // Its part of `percept analyze` (percept/analysis/kind_analysis.hpp): the block it adds to
  // results.json and its section of report.html; nullptr for none (the rankings are analysed
  // by the analysis part itself).
  virtual const analysis::KindAnalysis* analysis() const { return nullptr; }
};

// The registered kinds, in the order of registry.cpp.
const std::vector<const TaskKind*>& task_kinds();
// The kind named `name`; nullptr when none is.
const TaskKind* find_task_kind(std::string_view name);
// The kind named `name`; throws std::out_of_range when none is.
const TaskKind& task_kind(std::string_view name);
// Hands every kind's analysis hook to the analysis part (analysis::register_kind_analysis); the
// executable that runs `percept analyze` calls it once at start (cli/parts/analysis_main.cpp).
void register_kind_analyses();

}  // namespace percept::server
