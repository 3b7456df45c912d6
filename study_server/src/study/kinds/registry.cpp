// The one table of task kinds (docs/architecture.md "Adding a task kind"): a new kind is its own
// file in this folder, defining `const TaskKind& NAME_kind()` (with its analysis hook, if any,
// returned by its analysis()), and one line in each list below.
#include "percept/server/task_kind.hpp"

#include <stdexcept>

#include "percept/analysis/kind_analysis.hpp"

namespace percept::server {
namespace kinds {
const TaskKind& column_ranking_kind();
const TaskKind& row_ranking_kind();
const TaskKind& criteria_form_kind();
const TaskKind& questionnaire_kind();
const TaskKind& forced_choice_kind();
}  // namespace kinds

const std::vector<const TaskKind*>& task_kinds() {
  static const std::vector<const TaskKind*> all = {
      &kinds::column_ranking_kind(), &kinds::row_ranking_kind(),   &kinds::criteria_form_kind(),
      &kinds::questionnaire_kind(),  &kinds::forced_choice_kind(),
  };
  return all;
}

const TaskKind* find_task_kind(std::string_view name) {
  for (const TaskKind* kind : task_kinds())
    if (kind->name() == name) return kind;
  return nullptr;
}

const TaskKind& task_kind(std::string_view name) {
  if (const TaskKind* kind = find_task_kind(name)) return *kind;
  throw std::out_of_range(std::string("no task kind '").append(name).append("'"));
}

void register_kind_analyses() {
  for (const TaskKind* kind : task_kinds())
    if (const analysis::KindAnalysis* hook = kind->analysis())
      analysis::register_kind_analysis(*hook);
}

// The defaults of the optional hooks: no per-participant presentation, nothing more stored or
// shown on the dashboard.
nlohmann::json TaskKind::assign(const Task&, const nlohmann::json&, std::mt19937_64&) const {
  return nullptr;
}
void TaskKind::stored_info(const Task&, const nlohmann::json&, const std::string&,
                           nlohmann::json&) const {}
void TaskKind::dashboard(const Task&, nlohmann::json&) const {}

}  // namespace percept::server
