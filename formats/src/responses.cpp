#include "percept/formats/responses.hpp"

#include <algorithm>
#include <sstream>

#include "percept/core/errors.hpp"

namespace percept::formats::responses {
namespace {

using nlohmann::json;

// The envelope's keys of a trial; the others are its kind's (Trial::fields).
const char* const trial_keys[] = {"task",
                                  "type",
                                  "position",
                                  "trial_id",
                                  "client_duration_ms",
                                  "server_duration_ms",
                                  "received_at",
                                  "practice",
                                  "display",
                                  "playback",
                                  "events",
                                  "first_move_ms",
                                  "report_errors"};

template <typename T>
json or_null(const std::optional<T>& v) {
  return v ? json(*v) : json();
}

// A value of a line with its JSON path: typed reads whose errors name the path.
class At {
 public:
  At(const std::string& where, const json& value, std::string path)
      : where_(where), value_(value), path_(std::move(path)) {}

  const json& json_value() const { return value_; }
  At key(const std::string& k) const {
    return {where_, value_[k], path_.empty() ? k : path_ + "." + k};
  }
  At index(std::size_t i) const {
    return {where_, value_[i], path_ + "[" + std::to_string(i) + "]"};
  }
  [[noreturn]] void fail(std::string_view message) const {
    responses::fail(where_, path_, message);
  }
  [[noreturn]] void expected(const char* what) const {
    std::string got = value_.dump(-1, ' ', false, json::error_handler_t::replace);
    if (got.size() > 40) got = got.substr(0, 37) + "...";
    fail(std::string("expected ") + what + ", got " + got);
  }

  const At& object() const {
    if (!value_.is_object()) expected("an object");
    return *this;
  }
  const At& list() const {
    if (!value_.is_array()) expected("a list");
    return *this;
  }
  std::string string() const {
    if (!value_.is_string()) expected("a string");
    return value_.get<std::string>();
  }
  std::optional<std::string> string_or_null() const {
    if (value_.is_null()) return std::nullopt;
    if (!value_.is_string()) expected("a string or null");
    return value_.get<std::string>();
  }
  std::optional<double> number_or_null() const {
    if (value_.is_null()) return std::nullopt;
    if (!value_.is_number()) expected("a number or null");
    return value_.get<double>();
  }
  int integer() const {
    if (!value_.is_number_integer()) expected("an integer");
    return value_.get<int>();
  }
  bool boolean() const {
    if (!value_.is_boolean()) expected("true or false");
    return value_.get<bool>();
  }
  std::vector<std::string> strings() const {
    list();
    std::vector<std::string> out;
    for (std::size_t i = 0; i < value_.size(); ++i) out.push_back(index(i).string());
    return out;
  }

  // The child `key` when present, else nothing.
  std::optional<At> optional(const char* k) const {
    if (!value_.contains(k)) return std::nullopt;
    return key(k);
  }
  At required(const char* k) const {
    if (!value_.contains(k))
      responses::fail(where_, path_.empty() ? k : path_ + "." + k, "missing");
    return key(k);
  }

 private:
  const std::string& where_;
  const json& value_;
  std::string path_;
};

Trial read_trial(const At& at) {
  at.object();
  Trial t;
  t.task = at.required("task").string();
  if (auto v = at.optional("type")) t.type = v->string();
  if (auto v = at.optional("position")) t.position = v->integer();
  if (auto v = at.optional("trial_id")) t.trial_id = v->string();
  if (auto v = at.optional("client_duration_ms")) t.client_duration_ms = v->number_or_null();
  if (auto v = at.optional("server_duration_ms")) t.server_duration_ms = v->number_or_null();
  if (auto v = at.optional("received_at")) t.received_at = v->string();
  if (auto v = at.optional("practice")) t.practice = v->boolean();
  if (auto v = at.optional("display")) t.display = v->object().json_value();
  if (auto v = at.optional("playback")) t.playback = v->object().json_value();
  if (auto v = at.optional("events")) t.events = v->list().json_value();
  if (auto v = at.optional("first_move_ms")) {
    if (!v->json_value().is_number()) v->expected("a number");
    t.first_move_ms = v->json_value();
  }
  if (auto v = at.optional("report_errors")) t.report_errors = v->list().json_value();
  t.fields = at.json_value();
  for (const char* key : trial_keys) t.fields.erase(key);
  return t;
}

std::vector<Trial> read_trials(const At& list) {
  list.list();
  std::vector<Trial> out;
  for (std::size_t i = 0; i < list.json_value().size(); ++i)
    out.push_back(read_trial(list.index(i)));
  return out;
}

}  // namespace

json to_json(const Trial& t) {
  json j = t.fields;
  j["task"] = t.task;
  j["type"] = t.type;
  j["position"] = t.position;
  j["trial_id"] = t.trial_id;
  j["client_duration_ms"] = or_null(t.client_duration_ms);
  j["server_duration_ms"] = or_null(t.server_duration_ms);
  j["received_at"] = t.received_at;
  j["practice"] = t.practice;
  if (t.display) j["display"] = *t.display;
  if (t.playback) j["playback"] = *t.playback;
  if (t.events) j["events"] = *t.events;
  if (t.first_move_ms) j["first_move_ms"] = *t.first_move_ms;
  if (t.report_errors) j["report_errors"] = *t.report_errors;
  return j;
}

json to_json(const Participant& p) {
  json trials = json::array(), forms = json::array();
  for (const auto& t : p.trials) trials.push_back(to_json(t));
  for (const auto& t : p.forms) forms.push_back(to_json(t));
  return {{"format", std::string(format)},
          {"study_id", p.study_id},
          {"participant", p.participant},
          {"status", p.status},
          {"started_at", p.started_at},
          {"finished_at", or_null(p.finished_at)},
          {"recruitment", p.recruitment},
          {"recruitment_id", or_null(p.recruitment_id)},
          {"last_seen_at", or_null(p.last_seen_at)},
          {"language", p.language},
          {"environment", p.environment},
          {"exclude", p.exclude},
          {"assignment",
           {{"condition", p.assignment.condition},
            {"task_order", p.assignment.task_order},
            {"item_orders", p.assignment.item_orders}}},
          {"trials", std::move(trials)},
          {"forms", std::move(forms)},
          {"criteria", p.criteria},
          {"questionnaire", p.questionnaire}};
}

void write_line(std::ostream& out, const Participant& participant) {
  out << to_json(participant).dump(-1, ' ', false, json::error_handler_t::replace) << '\n';
}

Participant read_participant(const json& object, const std::string& where) {
  const At root(where, object, "");
  if (!object.is_object()) fail(where, "", "expected a JSON object (one participant)");
  static const char* const keys[] = {
      // the participant's keys
      "format",      "study_id",       "participant",  "status",   "started_at",   "finished_at",
      "recruitment", "recruitment_id", "last_seen_at", "language", "environment",  "exclude",
      "assignment",  "trials",         "forms",        "criteria", "questionnaire"};
  for (const auto& [key, value] : object.items())
    if (std::find(std::begin(keys), std::end(keys), key) == std::end(keys))
      fail(where, key, "is not a key of " + std::string(format));
  Participant p;
  if (auto v = root.optional("format"))
    if (const std::string f = v->string(); f != format)
      v->fail("expected \"" + std::string(format) + "\", got \"" + f + "\"");
  p.participant = root.required("participant").string();
  if (auto v = root.optional("study_id")) p.study_id = v->string();
  if (auto v = root.optional("status")) p.status = v->string();
  if (auto v = root.optional("started_at")) p.started_at = v->string();
  if (auto v = root.optional("finished_at")) p.finished_at = v->string_or_null();
  if (auto v = root.optional("recruitment"))
    for (const auto& [key, value] : v->object().json_value().items())
      p.recruitment[key] = v->key(key).string();
  if (auto v = root.optional("recruitment_id")) p.recruitment_id = v->string_or_null();
  if (auto v = root.optional("last_seen_at")) p.last_seen_at = v->string_or_null();
  if (auto v = root.optional("language")) p.language = v->string();
  if (auto v = root.optional("environment")) p.environment = v->object().json_value();
  if (auto v = root.optional("exclude")) p.exclude = v->boolean();
  if (auto a = root.optional("assignment")) {
    a->object();
    if (auto v = a->optional("condition")) p.assignment.condition = v->string();
    if (auto v = a->optional("task_order")) p.assignment.task_order = v->strings();
    if (auto v = a->optional("item_orders")) p.assignment.item_orders = v->object().json_value();
  }
  if (auto v = root.optional("trials")) p.trials = read_trials(*v);
  if (auto v = root.optional("forms")) p.forms = read_trials(*v);
  if (auto v = root.optional("criteria"))
    for (const auto& [item, value] : v->object().json_value().items())
      p.criteria[item] = v->key(item).object().json_value();
  if (auto v = root.optional("questionnaire")) p.questionnaire = v->object().json_value();
  return p;
}

std::vector<Line> parse_lines(const std::string& text, const std::string& name) {
  std::vector<Line> out;
  std::istringstream in(text);
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string where = name + ": line " + std::to_string(n);
    json object;
    try {
      object = json::parse(line);
    } catch (const json::parse_error& e) {
      throw RuntimeError(where + " is not valid JSON (at column " + std::to_string(e.byte) + ")");
    }
    Participant p = read_participant(object, where);
    out.push_back({std::move(where), std::move(p)});
  }
  return out;
}

void fail(const std::string& where, const std::string& path, std::string_view message) {
  throw RuntimeError(where + (path.empty() ? "" : ": " + path) + ": " + std::string(message));
}

}  // namespace percept::formats::responses
