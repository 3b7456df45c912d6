#pragma once
// The responses export (docs/formats.md, "percept-responses/1", JSON Lines: one participant per
// line) and the stimulus manifest, as read by `percept analyze`.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace percept::analysis {

struct Trial {
  std::string task, type, criterion, trial_id;
  int position = 0;  // 1-based place of the task in the participant's sequence
  std::vector<std::vector<std::string>> ranking;  // groups of tied item ids, first = position 1
  std::optional<double> client_ms, server_ms;
  // The kind's own fields as exported (formats/responses.hpp Trial::fields): what a ranking
  // has is read above; another kind's analysis hook (kind_analysis.hpp) reads its own and
  // fails through formats::responses::fail(source, path + ".<key>", ...).
  nlohmann::json fields = nlohmann::json::object();
  std::string source;  // "<file>: line N", for errors
  std::string path;    // "trials[k]"
};

struct Participant {
  std::string id, status, condition, study_id;
  bool exclude = false;  // failed a catch (attention) trial: left out unless all are asked for
  // Recruitment parameters as recorded at the session start (string values only). A
  // SIMULATED_OBSERVER entry marks a simulated observer (tests/simulation): the report says so.
  std::map<std::string, std::string> recruitment;
  std::vector<std::string> task_order;
  std::vector<Trial> trials;
  // criteria[item][name] = used (booleans only; free text is kept in criteria_text)
  std::map<std::string, std::map<std::string, bool>> criteria;
  std::map<std::string, std::string> criteria_text;
  nlohmann::json questionnaire;
};

// Reads every line through formats/responses.hpp; a malformed line is a RuntimeError naming the
// file, line and JSON path.
std::vector<Participant> read_responses(const std::string& path);
std::vector<Participant> parse_responses(const std::string& text, const std::string& name);

struct ManifestItem {
  std::string id, label, group, kind;
  std::string scene;      // attributes.scene: the scene (motion) the item shows, if given
  bool external = false;  // attributes.external: frames rendered outside Percept (issue #16)
};
// Items of a manifest.json by id (readers ignore what they do not know).
std::map<std::string, ManifestItem> read_manifest(const std::string& path);

}  // namespace percept::analysis
