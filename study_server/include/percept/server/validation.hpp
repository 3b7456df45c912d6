#pragma once
// Validation of the answers participants submit: each is checked against its task before it is
// stored, and refused with a sentence that says what is wrong.
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "percept/server/study.hpp"

namespace percept::server {

// A refused request: the HTTP status (400, 409, 422, ...), a machine code and one sentence.
struct RequestError : std::runtime_error {
  RequestError(int status, std::string code, const std::string& message)
      : std::runtime_error(message), status(status), code(std::move(code)) {}
  int status;
  std::string code;
};

// POST /api/answer, once parsed and checked for shape.
struct AnswerRequest {
  std::string trial_id;  // client-generated, makes retries idempotent
  int position = 0;      // 1-based place of the task in the participant's sequence
  std::string task;
  double client_duration_ms = 0;
  nlohmann::json payload;  // {KEY: value}, KEY the answer key of a task kind
  // The optional page reports, checked for shape: display, playback, events, first_move_ms
  // (events[].item still holds the opaque id the page was given).
  nlohmann::json client = nlohmann::json::object();
};

// POST /api/session, once parsed and checked for shape.
struct SessionRequest {
  std::string language;                                   // empty: the study's first language
  nlohmann::json recruitment = nlohmann::json::object();  // as sent; the app keeps its params
  nlohmann::json environment = nlohmann::json::object();
};

// Parses the body of a session start (throws RequestError 400 on malformed JSON, wrong types
// or unknown keys).
SessionRequest parse_session_request(std::string_view body);

// Checks the page's reports of an answer (`display`, `playback`, `events`, `first_move_ms`)
// and of a session (`environment`); throw RequestError 400 naming the JSON path.
nlohmann::json checked_answer_display(const nlohmann::json& value);
nlohmann::json checked_playback(const nlohmann::json& value);
nlohmann::json checked_events(const nlohmann::json& value);
nlohmann::json checked_environment(const nlohmann::json& value);

// The events a page may send with one answer.
inline constexpr std::size_t max_events = 5000;

// Parses the body of an answer (throws RequestError 400 on malformed JSON or wrong types).
AnswerRequest parse_answer_request(std::string_view body);

// Checks the payload against the task through its kind (task_kind.hpp); returns the canonical
// value to store (a ranking as an array of groups, a criteria map, ...). `shown` is the
// participant's presentation of the task (for a ranking, the items). Throws RequestError 422.
nlohmann::json validate_payload(const Task& task, const nlohmann::json& payload,
                                const nlohmann::json& shown);

// The pairs of items strictly ordered one way in `expected` and strictly the other way in
// `answer` (both lists of groups; items in one group are tied). For catch trials (defined with the
// ranking kind, kinds/ranking.cpp).
int discordant_pairs(const std::vector<std::vector<std::string>>& expected,
                     const nlohmann::json& answer);

// Limits on free text, so that one participant cannot fill the database.
inline constexpr std::size_t max_free_text = 4000;

}  // namespace percept::server
