#pragma once
// The responses export (docs/formats.md "Responses export", "percept-responses/1"): JSON Lines,
// one participant per line. `percept export` builds these structs (study_server/src/export) and
// writes them with write_line; `percept analyze` reads them with parse_lines
// (analysis/src/responses.cpp). The envelope is typed here; a trial's own fields (a ranking's
// `criterion`, `ranking`, `ends`, `catch`, a forced choice's `choices`) stay a JSON object that
// its task kind writes and its reader reads.
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/formats/version.hpp"

namespace percept::formats::responses {

inline constexpr std::string_view format = responses_format;

// The fields every trial and form has. A reader requires `task`; the others take the values
// below when absent (hand-written files for `percept analyze` often leave them out).
struct Trial {
  std::string task, type;
  int position = 0;  // 1-based place of the task in the participant's sequence
  std::string trial_id;
  std::optional<double> client_duration_ms, server_duration_ms;  // null: not recorded
  std::string received_at;
  bool practice = false;  // the analysis skips practice trials
  // What the page reported with the answer; absent when it sent nothing.
  std::optional<nlohmann::json> display, playback, events, first_move_ms;
  // The refusals of the reports above that failed their check and were left out (strings).
  std::optional<nlohmann::json> report_errors;
  // The kind's own keys, written beside the ones above (a kind never uses theirs).
  nlohmann::json fields = nlohmann::json::object();
};

// What the task kinds put a participant's trials into (TaskKind::export_json).
struct Lists {
  std::vector<Trial> trials;  // the ranking tasks and forced choices, in position order
  std::vector<Trial> forms;   // the other tasks (their answers go to the maps below)
  std::map<std::string, nlohmann::json> criteria;  // item id → {check box: bool, "text": ...}
  nlohmann::json questionnaire = nlohmann::json::object();  // question id → answer
};

struct Assignment {
  std::string condition;
  std::vector<std::string> task_order;
  nlohmann::json item_orders = nlohmann::json::object();  // task id → its presentation
};

// One line of the export.
struct Participant : Lists {
  std::string study_id;
  std::string participant;  // pseudonymous sequential id ("P0007"); required when read
  std::string status;       // completed, active or abandoned
  std::string started_at;
  std::optional<std::string> finished_at;  // null until completed
  std::map<std::string, std::string> recruitment;
  std::optional<std::string> recruitment_id, last_seen_at;
  std::string language;
  nlohmann::json environment = nlohmann::json::object();  // what the page reported at the start
  bool exclude = false;                                   // failed a catch trial
  Assignment assignment;
};

nlohmann::json to_json(const Trial& trial);
nlohmann::json to_json(const Participant& participant);
// to_json as one line of JSON Lines (compact; invalid UTF-8 replaced), with its line end.
void write_line(std::ostream& out, const Participant& participant);

// Reads a participant object. Errors are RuntimeErrors "<where>: <JSON path>: <problem>"
// (e.g. "r.jsonl: line 3: trials[1].position: expected an integer, got \"2\""): a missing
// required key, a key of the wrong type, a key the format does not have, another format.
Participant read_participant(const nlohmann::json& object, const std::string& where);

// A line of a JSON Lines text; `where` ("name: line 3") prefixes the errors of the caller's
// own checks (fail()).
struct Line {
  std::string where;
  Participant participant;
};
// Every non-blank line of `text` (`name` names it in errors).
std::vector<Line> parse_lines(const std::string& text, const std::string& name);

// The error of a reader's own check at `path` of a line: "<where>: <path>: <message>".
[[noreturn]] void fail(const std::string& where, const std::string& path, std::string_view message);

}  // namespace percept::formats::responses
