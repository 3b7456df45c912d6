#include "kind_support.hpp"

#include "percept/server/validation.hpp"

namespace percept::server::kinds {

LocalText read_text(config::Node node, const std::vector<std::string>& languages) {
  LocalText text;
  for (const auto& lang : languages) text[lang] = node.string(lang);
  node.finish();
  return text;
}

std::vector<std::string> read_strings(config::Node& parent, std::string_view key) {
  std::vector<std::string> out;
  for (auto n : parent.array(key)) out.push_back(n.as_string());
  return out;
}

std::string text_in(const LocalText& text, const std::string& lang) {
  const auto it = text.find(lang);
  return it != text.end() ? it->second : (text.empty() ? "" : text.begin()->second);
}

std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (auto p : parts) out.append(p);
  return out;
}

void bad(const std::string& message) { throw RequestError(400, "bad_request", message); }
void invalid(const std::string& message) { throw RequestError(422, "invalid_answer", message); }

std::string checked_text(const nlohmann::json& v, const std::string& what) {
  if (!v.is_string()) bad(what + " must be a string");
  std::string s = v.get<std::string>();
  if (s.size() > max_free_text)
    invalid(what + " is longer than " + std::to_string(max_free_text) + " bytes");
  return s;
}

std::string json_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::vector<std::string> id_list(const nlohmann::json& shown) {
  std::vector<std::string> out;
  if (shown.is_array())
    for (const auto& id : shown)
      if (id.is_string()) out.push_back(id.get<std::string>());
  return out;
}

}  // namespace percept::server::kinds
