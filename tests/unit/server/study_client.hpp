#pragma once
// A simulated participant for the integration tests: starts a session and answers its tasks
// with valid answers built from the state the server sends.
#include <nlohmann/json.hpp>

#include "server_process.hpp"

namespace percept::test {

inline nlohmann::json valid_answer(const nlohmann::json& task, const std::string& trial_id) {
  nlohmann::json a = {{"trial_id", trial_id},
                      {"position", task["position"]},
                      {"task", task["id"]},
                      {"client_duration_ms", 1234.5}};
  const std::string type = task["type"];
  if (type == "column_ranking" || type == "row_ranking") {
    nlohmann::json ranking = nlohmann::json::array();
    for (const auto& item : task["items"]) ranking.push_back({item["id"]});
    a["ranking"] = ranking;
  } else if (type == "criteria_form") {
    nlohmann::json c = nlohmann::json::object();
    for (const auto& item : task["items"]) c[item["id"].get<std::string>()] = {{"contrast", true}};
    a["criteria"] = c;
  } else if (type == "forced_choice") {  // the left item of each pair
    nlohmann::json choices = nlohmann::json::array();
    for (const auto& pair : task["pairs"]) choices.push_back(pair[0]);
    a["choices"] = choices;
  } else {
    a["answers"] = {{"confidence", "high"}};
  }
  return a;
}

struct Session {
  std::string token;
  nlohmann::json state;
  std::map<std::string, std::string> auth() const { return {{"Authorization", "Bearer " + token}}; }
};

inline Session start_session(unsigned short port,
                             const nlohmann::json& body = {{"language", "en"}}) {
  const Reply r = request(port, "POST", "/api/session", body.dump());
  if (r.status != 201) throw std::runtime_error("session refused: " + r.body);
  const auto j = nlohmann::json::parse(r.body);
  return {j["token"], j["state"]};
}

// The real id behind each opaque item of `task`, found the way a researcher could: by the
// bytes its first file serves, compared with the files of the study's manifest.
inline std::map<std::string, std::string> real_ids_by_content(unsigned short port,
                                                              const nlohmann::json& task,
                                                              const fs::path& study_dir) {
  const auto manifest = nlohmann::json::parse(slurp(study_dir / "manifest.json"));
  std::map<std::string, std::string> out;
  for (const auto& item : task["items"]) {
    const std::string bytes = request(port, "GET", item["files"].begin()->get<std::string>()).body;
    for (const auto& m : manifest["items"])
      for (const auto& [role, f] : m["files"].items())
        if (slurp(study_dir / f["path"].get<std::string>()) == bytes)
          out[item["id"].get<std::string>()] = m["id"].get<std::string>();
  }
  return out;
}

}  // namespace percept::test
