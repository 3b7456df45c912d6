#include "percept/server/export.hpp"

#include "percept/server/storage.hpp"

namespace percept::server {
namespace {

bool is_ranking_type(const std::string& type) {
  return type == "column_ranking" || type == "row_ranking";
}

nlohmann::json duration_or_null(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

nlohmann::json participant_json(Database& db, const Participant& p) {
  nlohmann::json trials = nlohmann::json::array();
  nlohmann::json forms = nlohmann::json::array();
  nlohmann::json criteria = nlohmann::json::object();
  nlohmann::json questionnaire = nlohmann::json::object();
  std::string study_id;
  for (const auto& t : db.trials(p.id)) {
    nlohmann::json common = {{"task", t.task},
                             {"type", t.type},
                             {"position", t.position},
                             {"trial_id", t.trial_id},
                             {"client_duration_ms", t.client_duration_ms},
                             {"server_duration_ms", duration_or_null(t.server_duration_ms)},
                             {"received_at", t.received_at}};
    if (is_ranking_type(t.type)) {
      common["criterion"] = t.criterion;
      common["ranking"] = t.answer;
      trials.push_back(std::move(common));
    } else {
      forms.push_back(std::move(common));
      auto& target = t.type == "criteria_form" ? criteria : questionnaire;
      for (auto it = t.answer.begin(); it != t.answer.end(); ++it) target[it.key()] = it.value();
    }
  }
  return {{"format", "percept-responses/1"},
          {"study_id", p.study_id},
          {"participant", participant_label(p.id)},
          {"status", p.status},
          {"started_at", p.started_at},
          {"finished_at", p.finished_at.empty() ? nlohmann::json() : nlohmann::json(p.finished_at)},
          {"recruitment", p.recruitment},
          {"language", p.language},
          {"assignment", p.assignment},
          {"trials", trials},
          {"forms", forms},
          {"criteria", criteria},
          {"questionnaire", questionnaire}};
}

std::string number(double v) {
  nlohmann::json j = v;
  return j.dump();
}

}  // namespace

std::string csv_cell(const std::string& value) {
  std::string v = value;
  if (!v.empty() &&
      (v[0] == '=' || v[0] == '+' || v[0] == '-' || v[0] == '@' || v[0] == '\t' || v[0] == '\r'))
    v.insert(v.begin(), '\'');
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string quoted = "\"";
  for (char c : v) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

std::size_t export_responses(Database& db, ExportFormat format, std::ostream& out) {
  std::size_t count = 0;
  if (format == ExportFormat::csv)
    out << "participant,status,condition,task,type,criterion,position,item,rank_position,"
           "tied_with,client_duration_ms,server_duration_ms,received_at\n";
  db.for_each_participant([&](const Participant& p) {
    ++count;
    if (format == ExportFormat::json) {
      out << participant_json(db, p).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
          << '\n';
      return;
    }
    const std::string who = participant_label(p.id);
    for (const auto& t : db.trials(p.id)) {
      if (!is_ranking_type(t.type)) continue;
      int rank_position = 0;
      for (const auto& group : t.answer) {
        ++rank_position;
        for (const auto& item : group) {
          std::string tied;
          for (const auto& other : group)
            if (other != item) {
              if (!tied.empty()) tied += ';';
              tied += other.get<std::string>();
            }
          out << csv_cell(who) << ',' << csv_cell(p.status) << ',' << csv_cell(p.condition) << ','
              << csv_cell(t.task) << ',' << csv_cell(t.type) << ',' << csv_cell(t.criterion) << ','
              << t.position << ',' << csv_cell(item.get<std::string>()) << ',' << rank_position
              << ',' << csv_cell(tied) << ',' << number(t.client_duration_ms) << ','
              << (t.server_duration_ms ? number(*t.server_duration_ms) : "") << ','
              << csv_cell(t.received_at) << '\n';
        }
      }
    }
  });
  out.flush();
  return count;
}

}  // namespace percept::server
