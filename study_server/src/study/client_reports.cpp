// Shape checks of what the page reports besides the answer itself (docs/formats.md "HTTP
// API"): every key optional, every key typed, no unknown key. Values are stored as sent.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string_view>

#include "percept/server/validation.hpp"

namespace percept::server {
namespace {

[[noreturn]] void bad(std::string_view path, std::string_view what) {
  std::string message = "'";
  message.append(path).append("' ").append(what);
  throw RequestError(400, "bad_request", message);
}

std::string join(std::string_view path, std::string_view key) {
  std::string out(path);
  return out.append(".").append(key);
}

void only_keys(const nlohmann::json& object, std::string_view path,
               std::initializer_list<std::string_view> keys) {
  if (!object.is_object()) bad(path, "must be an object");
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool known = false;
    for (auto k : keys) known = known || it.key() == k;
    if (!known) {
      std::string message = "unknown key '";
      message.append(std::string_view(it.key()).substr(0, 64)).append("' in ");
      if (path == "the body")
        message.append(path);
      else
        message.append("'").append(path).append("'");
      throw RequestError(400, "bad_request", message);
    }
  }
}

void number(const nlohmann::json& v, std::string_view path, double lo, double hi,
            std::string_view what) {
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo ||
      v.get<double>() > hi)
    bad(path, what);
}

void count(const nlohmann::json& v, std::string_view path) {
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > 1e12)
    bad(path, "must be a whole number, 0 or more");
}

void size_pair(const nlohmann::json& v, std::string_view path) {
  if (!v.is_array() || v.size() != 2) bad(path, "must be [width, height] in CSS pixels");
  for (const auto& n : v) number(n, path, 0, 1e6, "must be [width, height] in CSS pixels");
}

void boolean(const nlohmann::json& v, std::string_view path) {
  if (!v.is_boolean()) bad(path, "must be true or false");
}

void short_string(const nlohmann::json& v, std::string_view path, std::size_t max) {
  if (!v.is_string() || v.get_ref<const std::string&>().size() > max)
    bad(path, "must be a string of at most " + std::to_string(max) + " bytes");
}

// viewport, screen, device_pixel_ratio, fullscreen: shared by the session and the answers.
bool window_key(const std::string& key, const nlohmann::json& v, std::string_view path) {
  if (key == "viewport" || key == "screen") {
    size_pair(v, join(path, key));
  } else if (key == "device_pixel_ratio") {
    number(v, join(path, key), 1e-3, 1000, "must be a number above 0");
    if (v.get<double>() <= 0) bad(join(path, key), "must be a number above 0");
  } else if (key == "fullscreen") {
    boolean(v, join(path, key));
  } else {
    return false;
  }
  return true;
}

}  // namespace

nlohmann::json checked_environment(const nlohmann::json& value) {
  only_keys(value, "environment",
            {"user_agent", "viewport", "screen", "device_pixel_ratio", "fullscreen", "touch"});
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (window_key(it.key(), it.value(), "environment")) continue;
    if (it.key() == "user_agent") short_string(it.value(), "environment.user_agent", 512);
    if (it.key() == "touch") boolean(it.value(), "environment.touch");
  }
  return value;
}

nlohmann::json checked_answer_display(const nlohmann::json& value) {
  only_keys(value, "display",
            {"viewport", "screen", "device_pixel_ratio", "fullscreen", "layout", "scale"});
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (window_key(it.key(), it.value(), "display")) continue;
    if (it.key() == "layout") short_string(it.value(), "display.layout", 32);
    if (it.key() == "scale")
      number(it.value(), "display.scale", 0, 1e6, "must be a number, 0 or more");
  }
  return value;
}

nlohmann::json checked_playback(const nlohmann::json& value) {
  only_keys(value, "playback",
            {"clips", "samples", "spread_max_ms", "spread_p95_ms", "in_sync_share", "seeks",
             "stalls", "dropped_frames", "presented_frames"});
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string path = join("playback", it.key());
    if (it.key() == "spread_max_ms" || it.key() == "spread_p95_ms")
      number(it.value(), path, 0, 1e10, "must be a number of milliseconds, 0 or more");
    else if (it.key() == "in_sync_share")
      number(it.value(), path, 0, 1, "must be a number from 0 to 1");
    else
      count(it.value(), path);
  }
  return value;
}

nlohmann::json checked_events(const nlohmann::json& value) {
  if (!value.is_array()) bad("events", "must be an array");
  if (value.size() > max_events)
    bad("events", "holds more than " + std::to_string(max_events) + " entries");
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string path = "events[" + std::to_string(i) + "]";
    const auto& e = value[i];
    only_keys(e, path, {"t", "type", "item", "to"});
    if (!e.contains("t")) bad(path + ".t", "is missing");
    number(e["t"], path + ".t", 0, 1e10, "must be a number of milliseconds, 0 or more");
    if (!e.contains("type")) bad(path + ".type", "is missing");
    // A name, not a closed list: a task kind's page may log its own (forced_choice: choose)
    // without a change here (docs/formats.md lists those the pages send).
    const auto& type = e["type"];
    const auto is_name = [](const std::string& s) {
      return !s.empty() && s.size() <= 32 && std::all_of(s.begin(), s.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || c == '_';
      });
    };
    if (!type.is_string() || !is_name(type.get<std::string>()))
      bad(path + ".type", "must be a name of 1 to 32 letters a-z or '_' (move, select, ...)");
    if (e.contains("item")) short_string(e["item"], path + ".item", 64);
    if (e.contains("to")) short_string(e["to"], path + ".to", 64);
  }
  return value;
}

SessionRequest parse_session_request(std::string_view body) {
  nlohmann::json j = nlohmann::json::parse(body.begin(), body.end(), nullptr, false);
  if (j.is_discarded()) throw RequestError(400, "bad_request", "the body is not valid JSON");
  if (!j.is_object()) throw RequestError(400, "bad_request", "the body must be a JSON object");
  only_keys(j, "the body", {"language", "recruitment", "environment"});
  SessionRequest r;
  if (j.contains("language")) {
    short_string(j["language"], "language", 64);
    r.language = j["language"].get<std::string>();
  }
  if (j.contains("recruitment")) {
    if (!j["recruitment"].is_object()) bad("recruitment", "must be an object");
    r.recruitment = j["recruitment"];
  }
  if (j.contains("environment")) r.environment = checked_environment(j["environment"]);
  return r;
}

}  // namespace percept::server
