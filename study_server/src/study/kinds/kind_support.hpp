#pragma once
// What the task kinds share: reading localised texts from study.json, and the two ways of
// refusing an answer (400: the wrong shape; 422: well formed, but not an answer to this task).
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/core/config.hpp"
#include "percept/server/study.hpp"

namespace percept::server::kinds {

// {"en": "...", "fr": "..."}: every language of the study must be there.
LocalText read_text(config::Node node, const std::vector<std::string>& languages);
std::vector<std::string> read_strings(config::Node& parent, std::string_view key);
// The text in `lang`, else the first there is.
std::string text_in(const LocalText& text, const std::string& lang);

// Joins pieces by appending (GCC 12 warns falsely, -Wrestrict, on chains of string operator+).
std::string cat(std::initializer_list<std::string_view> parts);
[[noreturn]] void bad(const std::string& message);      // RequestError 400 bad_request
[[noreturn]] void invalid(const std::string& message);  // RequestError 422 invalid_answer
// A string of at most max_free_text bytes (`what` names it in the refusal).
std::string checked_text(const nlohmann::json& v, const std::string& what);
// A stored value as the text of a CSV cell: a string as is, null as "", else compact JSON.
std::string json_cell(const nlohmann::json& v);
// The ids of a presentation that is a list of item ids.
std::vector<std::string> id_list(const nlohmann::json& shown);

}  // namespace percept::server::kinds
