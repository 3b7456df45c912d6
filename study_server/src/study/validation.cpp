#include "percept/server/validation.hpp"

#include "kinds/kind_support.hpp"

#include <cmath>
#include <initializer_list>
#include <set>
#include <string_view>

namespace percept::server {
namespace {

using kinds::bad;
using kinds::cat;
using kinds::invalid;

bool valid_trial_id(const std::string& id) {
  if (id.size() < 8 || id.size() > 64) return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) return false;
  return true;
}

}  // namespace

AnswerRequest parse_answer_request(std::string_view body) {
  nlohmann::json j = nlohmann::json::parse(body.begin(), body.end(), nullptr, false);
  if (j.is_discarded()) bad("the body is not valid JSON");
  if (!j.is_object()) bad("the body must be a JSON object");
  AnswerRequest r;
  const auto get = [&](const char* key) -> const nlohmann::json& {
    const auto it = j.find(key);
    if (it == j.end()) bad(std::string("'") + key + "' is missing");
    return *it;
  };
  const auto& trial = get("trial_id");
  if (!trial.is_string() || !valid_trial_id(trial.get<std::string>()))
    bad("'trial_id' must be a string of 8 to 64 letters, digits, '-' or '_'");
  r.trial_id = trial.get<std::string>();
  const auto& position = get("position");
  if (!position.is_number_integer() || position.get<std::int64_t>() < 1 ||
      position.get<std::int64_t>() > 1000)
    bad("'position' must be a positive integer");
  r.position = position.get<int>();
  const auto& task = get("task");
  if (!task.is_string() || task.get<std::string>().size() > 200) bad("'task' must be a string");
  r.task = task.get<std::string>();
  const auto& duration = get("client_duration_ms");
  if (!duration.is_number() || !std::isfinite(duration.get<double>()) ||
      duration.get<double>() < 0 || duration.get<double>() > 1e10)
    bad("'client_duration_ms' must be a non-negative number");
  r.client_duration_ms = duration.get<double>();
  r.payload = nlohmann::json::object();
  std::string keys;  // the answer keys of the kinds, for the refusal
  for (const TaskKind* kind : task_kinds()) {
    const std::string key(kind->answer_key());
    if (j.contains(key)) r.payload[key] = j.at(key);
    if (keys.find("'" + key + "'") == std::string::npos)
      keys.append(keys.empty() ? "" : ", ").append("'").append(key).append("'");
  }
  if (r.payload.size() != 1) bad("an answer holds exactly one of " + keys);
  // The page's reports: one that fails its check is left out and its refusal kept in
  // "report_errors", so that a bug of the page costs its diagnostics, never the answer.
  std::set<std::string_view> report_keys;  // those read below, whether sent or not
  const auto report = [&](const char* key, const auto& check) {
    report_keys.insert(key);
    if (!j.contains(key)) return;
    try {
      r.client[key] = check(j.at(key));
    } catch (const RequestError& e) {
      r.client["report_errors"].push_back(e.what());
    }
  };
  report("display", checked_answer_display);
  report("playback", checked_playback);
  report("events", checked_events);
  report("first_move_ms", [](const nlohmann::json& v) {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0 ||
        v.get<double>() > 1e10)
      bad("'first_move_ms' must be a non-negative number");
    return v;
  });
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto& k = it.key();
    if (k != "trial_id" && k != "position" && k != "task" && k != "client_duration_ms" &&
        !r.payload.contains(k) && !report_keys.count(k))
      bad(cat({"unknown key '", k.substr(0, 64), "'"}));
  }
  return r;
}

nlohmann::json validate_payload(const Task& task, const nlohmann::json& payload,
                                const nlohmann::json& shown) {
  const std::string key(task.kind->answer_key());
  if (!payload.contains(key))
    invalid(cat({"this task needs ", key == "ranking" ? "a " : "", "'", key, "'"}));
  return task.kind->check(task, shown, payload.at(key));
}

}  // namespace percept::server
