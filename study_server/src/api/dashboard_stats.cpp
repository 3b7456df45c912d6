#include "dashboard_stats.hpp"

#include <cmath>
#include <map>

#include "percept/analysis/ranking.hpp"
#include "percept/server/store.hpp"
#include "percept/server/study.hpp"

namespace percept::server {
namespace {

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

// A catch (attention) trial failed: `percept analyze` leaves such a participant out by default.
bool failed_catch(const std::vector<StoredTrial>& trials) {
  for (const auto& t : trials)
    if (t.task_info.contains("catch") && !t.task_info["catch"].value("passed", true)) return true;
  return false;
}

using Groups = std::vector<std::vector<std::size_t>>;

// Kendall's W and the z-scores of one set of judges, or why they are undefined.
nlohmann::json concordance(const Task& task, const std::vector<Groups>& judged,
                           const char* counted) {
  nlohmann::json out = {{"counted", counted}, {"m", judged.size()}};
  if (judged.empty()) return out;
  try {
    analysis::RankingMatrix matrix(task.items);
    for (const auto& groups : judged) matrix.add_groups(groups);
    const auto w = analysis::kendall_w(matrix);
    out["W"] = finite_or_null(w.W);
    out["chi2"] = finite_or_null(w.chi2);
    out["df"] = w.df;
    out["p"] = finite_or_null(w.p);
    out["n"] = w.n;
    const auto z = analysis::thurstone_thesis(matrix);
    nlohmann::json scores = nlohmann::json::array();
    for (std::size_t i = 0; i < z.items.size(); ++i)
      scores.push_back({{"item", z.items[i]},
                        {"mean_rank", finite_or_null(z.mean_rank[i])},
                        {"z", finite_or_null(z.z[i])}});
    out["z_scores"] = scores;
    if (!z.warning.empty()) out["warning"] = z.warning;
  } catch (const std::exception& e) {
    out["warning"] = e.what();  // e.g. one judge tied everything: W is undefined
  }
  return out;
}

}  // namespace

// Two sets of judges per ranking task: `kendall_w`/`z_scores`, live (active and completed
// participants, to watch a study while it runs), and `completed` (completed participants without
// a failed catch trial: the set `percept analyze` counts by default, so both give the same W on
// the same data). Abandoned participants and practice trials count in neither.
nlohmann::json dashboard_summary(const Study& study, Store& db) {
  nlohmann::json participants = nlohmann::json::array();
  std::map<std::string, std::map<std::string, int>> by_condition;  // condition → status → n
  std::map<std::string, std::vector<Groups>> completed, live;
  std::map<std::string, std::vector<double>> durations;
  std::map<std::string, std::size_t> report_errors;  // task → answers with a report left out
  std::size_t left_out_catch = 0;

  db.for_each_participant([&](const Participant& p) {
    ++by_condition[p.condition][p.status];
    const auto trials = db.trials(p.id);
    const bool catch_failed = failed_catch(trials);
    left_out_catch += p.status == "completed" && catch_failed;
    nlohmann::json times = nlohmann::json::array();
    for (const auto& t : trials) {
      times.push_back({{"task", t.task}, {"client_ms", t.client_duration_ms}});
      durations[t.task].push_back(t.client_duration_ms);
      report_errors[t.task] += t.client.contains("report_errors");
      const Task* task = study.find_task(t.task);
      if (!task || !task->is_ranking() || task->practice || p.status == "abandoned") continue;
      Groups groups;
      bool ok = true;
      for (const auto& g : t.answer) {
        std::vector<std::size_t> group;
        for (const auto& id : g) {
          std::size_t k = 0;
          while (k < task->items.size() && task->items[k] != id.get<std::string>()) ++k;
          ok = ok && k < task->items.size();
          group.push_back(k);
        }
        groups.push_back(group);
      }
      if (!ok) continue;
      if (p.status == "completed" && !catch_failed) completed[t.task].push_back(groups);
      live[t.task].push_back(std::move(groups));
    }
    participants.push_back({{"participant", participant_label(p.id)},
                            {"status", p.status},
                            {"failed_catch", catch_failed},
                            {"condition", p.condition},
                            {"language", p.language},
                            {"started_at", p.started_at},
                            {"finished_at", p.finished_at},
                            {"answered", p.answered},
                            {"tasks", p.assignment["task_order"].size()},
                            {"durations", times}});
  });

  nlohmann::json tasks = nlohmann::json::array();
  for (const auto& task : study.tasks) {
    nlohmann::json t = {{"task", task.id}, {"type", task.type()}};
    const auto& d = durations[task.id];
    t["answers"] = d.size();
    t["report_errors"] = report_errors[task.id];
    if (!d.empty()) {
      double sum = 0;
      for (double v : d) sum += v;
      t["mean_client_ms"] = sum / static_cast<double>(d.size());
    }
    task.kind->dashboard(task, t);  // a ranking's criterion and direction
    if (task.is_ranking()) {
      // kendall_w and z_scores: the live set (as before); completed: what the report counts.
      const auto now = concordance(task, live[task.id], "active and completed");
      if (now.contains("W")) {
        t["kendall_w"] = {
            {"W", now["W"]}, {"chi2", now["chi2"]}, {"df", now["df"]},          {"p", now["p"]},
            {"m", now["m"]}, {"n", now["n"]},       {"counted", now["counted"]}};
        t["z_scores"] = now["z_scores"];
      }
      if (now.contains("warning")) t["warning"] = now["warning"];
      t["completed"] = concordance(task, completed[task.id], "completed, no failed catch trial");
    }
    tasks.push_back(t);
  }
  nlohmann::json conditions = nlohmann::json::object();
  for (const auto& c : study.conditions) {
    nlohmann::json counts = {{"active", 0}, {"completed", 0}, {"abandoned", 0}};
    for (const auto& [status, n] : by_condition[c.id]) counts[status] = n;
    conditions[c.id] = counts;
  }
  return {{"study", study.id},
          {"participants", participants},
          {"conditions", conditions},
          {"completed_failed_catch", left_out_catch},
          {"tasks", tasks}};
}

}  // namespace percept::server
