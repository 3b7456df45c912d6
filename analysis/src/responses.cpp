#include "percept/analysis/responses.hpp"

#include <fstream>
#include <sstream>

#include "percept/core/errors.hpp"
#include "percept/formats/manifest.hpp"
#include "percept/formats/version.hpp"

namespace percept::analysis {
namespace {

using nlohmann::json;

std::string where(const std::string& name, std::size_t line) {
  return name + ": line " + std::to_string(line);
}

std::string get_string(const json& o, const char* key, const std::string& at, bool required) {
  if (!o.contains(key) || o[key].is_null()) {
    if (required) throw RuntimeError(at + ": missing \"" + key + "\"");
    return {};
  }
  if (!o[key].is_string()) throw RuntimeError(at + ": \"" + key + "\" must be a string");
  return o[key].get<std::string>();
}

std::optional<double> get_number(const json& o, const char* key, const std::string& at) {
  if (!o.contains(key) || o[key].is_null()) return std::nullopt;
  if (!o[key].is_number()) throw RuntimeError(at + ": \"" + key + "\" must be a number");
  return o[key].get<double>();
}

Trial parse_trial(const json& t, const std::string& at) {
  if (!t.is_object()) throw RuntimeError(at + " is not an object");
  Trial trial;
  trial.task = get_string(t, "task", at, true);
  trial.type = get_string(t, "type", at, false);
  trial.criterion = get_string(t, "criterion", at, false);
  trial.trial_id = get_string(t, "trial_id", at, false);
  if (t.contains("position") && t["position"].is_number_integer())
    trial.position = t["position"].get<int>();
  trial.client_ms = get_number(t, "client_duration_ms", at);
  trial.server_ms = get_number(t, "server_duration_ms", at);
  if (t.contains("ranking") && !t["ranking"].is_null()) {
    const json& r = t["ranking"];
    if (!r.is_array()) throw RuntimeError(at + ": \"ranking\" must be a list of groups");
    for (std::size_t g = 0; g < r.size(); ++g) {
      const std::string gat = at + ".ranking[" + std::to_string(g) + "]";
      if (!r[g].is_array() || r[g].empty())
        throw RuntimeError(gat + " must be a non-empty list of item ids");
      std::vector<std::string> group;
      for (const auto& id : r[g]) {
        if (!id.is_string()) throw RuntimeError(gat + " holds a non-string item id");
        group.push_back(id.get<std::string>());
      }
      trial.ranking.push_back(std::move(group));
    }
  }
  if (t.contains("choices") && !t["choices"].is_null()) {
    const json& c = t["choices"];
    if (!c.is_array()) throw RuntimeError(at + ": \"choices\" must be a list of pairs");
    for (std::size_t i = 0; i < c.size(); ++i) {
      const std::string cat = at + ".choices[" + std::to_string(i) + "]";
      if (!c[i].is_object()) throw RuntimeError(cat + " must be {\"left\", \"right\", \"chosen\"}");
      Choice choice{get_string(c[i], "left", cat, true), get_string(c[i], "right", cat, true),
                    get_string(c[i], "chosen", cat, true)};
      if (choice.chosen != choice.left && choice.chosen != choice.right)
        throw RuntimeError(cat + ": \"chosen\" must be its left or right item");
      trial.choices.push_back(std::move(choice));
    }
  }
  return trial;
}

}  // namespace

std::vector<Participant> parse_responses(const std::string& text, const std::string& name) {
  std::vector<Participant> out;
  std::istringstream in(text);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string at = where(name, n);
    json o;
    try {
      o = json::parse(line);
    } catch (const json::parse_error& e) {
      throw RuntimeError(at + " is not valid JSON (" + std::string(e.what()) + ")");
    }
    if (!o.is_object()) throw RuntimeError(at + " is not a JSON object");
    const std::string format = get_string(o, "format", at, false);
    if (!format.empty() && format != formats::responses_format)
      throw RuntimeError(at + ": unknown format '" + format + "' (expected " +
                         std::string(formats::responses_format) + ")");
    Participant p;
    p.id = get_string(o, "participant", at, true);
    p.status = get_string(o, "status", at, false);
    p.study_id = get_string(o, "study_id", at, false);
    p.exclude = o.contains("exclude") && o["exclude"].is_boolean() && o["exclude"].get<bool>();
    if (o.contains("recruitment") && o["recruitment"].is_object())
      for (const auto& [key, value] : o["recruitment"].items())
        if (value.is_string()) p.recruitment[key] = value.get<std::string>();
    if (o.contains("assignment") && o["assignment"].is_object()) {
      const json& a = o["assignment"];
      p.condition = get_string(a, "condition", at + ": assignment", false);
      if (a.contains("task_order") && a["task_order"].is_array())
        for (const auto& t : a["task_order"])
          if (t.is_string()) p.task_order.push_back(t.get<std::string>());
    }
    if (o.contains("trials")) {
      if (!o["trials"].is_array()) throw RuntimeError(at + ": \"trials\" must be a list");
      for (std::size_t k = 0; k < o["trials"].size(); ++k) {
        const json& t = o["trials"][k];
        if (t.is_object() && t.value("practice", false) == true) continue;  // never analysed
        p.trials.push_back(parse_trial(t, at + ": trials[" + std::to_string(k) + "]"));
      }
    }
    if (o.contains("criteria") && o["criteria"].is_object())
      for (const auto& [item, crit] : o["criteria"].items()) {
        if (!crit.is_object()) continue;
        for (const auto& [key, value] : crit.items()) {
          if (value.is_boolean())
            p.criteria[item][key] = value.get<bool>();
          else if (key == "text" && value.is_string() && !value.get<std::string>().empty())
            p.criteria_text[item] = value.get<std::string>();
        }
      }
    if (o.contains("questionnaire")) p.questionnaire = o["questionnaire"];
    out.push_back(std::move(p));
  }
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
