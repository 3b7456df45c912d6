#include "percept/analysis/responses.hpp"

#include <fstream>
#include <sstream>

#include "percept/core/errors.hpp"
#include "percept/formats/manifest.hpp"
#include "percept/formats/responses.hpp"

namespace percept::analysis {
namespace {

using nlohmann::json;
namespace responses = formats::responses;

// The errors of the checks below: "<file>: line N: <JSON path>: <problem>".
struct Place {
  const std::string& where;
  std::string path;
  [[noreturn]] void fail(std::string_view message) const { responses::fail(where, path, message); }
  Place at(const std::string& key) const { return {where, path + "." + key}; }
  Place at(std::size_t i) const { return {where, path + "[" + std::to_string(i) + "]"}; }
};

// A value as an error shows it (invalid UTF-8 replaced).
std::string shown(const json& v) { return v.dump(-1, ' ', false, json::error_handler_t::replace); }

std::string string_of(const json& v, const Place& at) {
  if (!v.is_string()) at.fail("expected a string, got " + shown(v));
  return v.get<std::string>();
}

// A ranking kind's `ranking`: groups of tied item ids, the first holds position 1.
std::vector<std::vector<std::string>> read_ranking(const json& r, const Place& at) {
  if (!r.is_array()) at.fail("expected a list of groups of item ids");
  std::vector<std::vector<std::string>> out;
  for (std::size_t g = 0; g < r.size(); ++g) {
    const Place gat = at.at(g);
    if (!r[g].is_array() || r[g].empty()) gat.fail("expected a non-empty list of item ids");
    std::vector<std::string> group;
    for (std::size_t i = 0; i < r[g].size(); ++i) group.push_back(string_of(r[g][i], gat.at(i)));
    out.push_back(std::move(group));
  }
  return out;
}

// The analysed trial: the envelope's fields and those of a ranking (`criterion`, `ranking`); a
// trial without a type (a hand-written file) is a ranking. Another kind's fields are kept for
// its analysis hook to read (kind_analysis.hpp).
Trial read_trial(const responses::Trial& t, const Place& at) {
  Trial trial;
  trial.task = t.task;
  trial.type = t.type;
  trial.trial_id = t.trial_id;
  trial.position = t.position;
  trial.client_ms = t.client_duration_ms;
  trial.server_ms = t.server_duration_ms;
  trial.fields = t.fields;
  trial.source = at.where;
  trial.path = at.path;
  const json& f = t.fields;
  if (f.contains("criterion") && !f["criterion"].is_null())
    trial.criterion = string_of(f["criterion"], at.at("criterion"));
  const bool ranks = t.type.empty() || t.type == "column_ranking" || t.type == "row_ranking";
  if (f.contains("ranking"))
    trial.ranking = read_ranking(f["ranking"], at.at("ranking"));
  else if (ranks)
    at.at("ranking").fail(t.type.empty() ? "missing (a trial without a type is a ranking)"
                                         : "missing");
  return trial;
}

Participant read_participant(const responses::Participant& r, const std::string& where) {
  Participant p;
  p.id = r.participant;
  p.status = r.status;
  p.study_id = r.study_id;
  p.exclude = r.exclude;
  p.recruitment = r.recruitment;
  p.condition = r.assignment.condition;
  p.task_order = r.assignment.task_order;
  for (std::size_t k = 0; k < r.trials.size(); ++k)
    if (!r.trials[k].practice)  // never analysed
      p.trials.push_back(read_trial(r.trials[k], {where, "trials[" + std::to_string(k) + "]"}));
  for (const auto& [item, boxes] : r.criteria)
    for (const auto& [key, value] : boxes.items()) {
      const Place at{where, "criteria." + item + "." + key};
      if (value.is_boolean())
        p.criteria[item][key] = value.get<bool>();
      else if (key != "text")
        at.fail("expected true or false, got " + shown(value));
      else if (!string_of(value, at).empty())
        p.criteria_text[item] = value.get<std::string>();
    }
  p.questionnaire = r.questionnaire;
  return p;
}

}  // namespace

std::vector<Participant> parse_responses(const std::string& text, const std::string& name) {
  std::vector<Participant> out;
  for (const auto& line : responses::parse_lines(text, name))
    out.push_back(read_participant(line.participant, line.where));
  return out;
}

std::vector<Participant> read_responses(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RuntimeError("cannot read '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_responses(s.str(), path);
}

std::map<std::string, ManifestItem> read_manifest(const std::string& path) {
  std::map<std::string, ManifestItem> out;
  for (const auto& it : formats::read_manifest(path).items) {
    const json& a = it.attributes;
    ManifestItem item{it.id, it.label, it.group, it.kind, "", false};
    item.external =
        a.contains("external") && a["external"].is_boolean() && a["external"].get<bool>();
    if (a.contains("scene") && a["scene"].is_string()) item.scene = a["scene"];
    out[item.id] = item;
  }
  return out;
}

}  // namespace percept::analysis
