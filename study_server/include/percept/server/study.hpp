#pragma once
// A study: its definition (study.json, docs/formats.md "Study definition") and the stimuli of
// its manifest (manifest.json), loaded once at start and read-only afterwards.
#include <any>
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/formats/manifest.hpp"
#include "percept/server/task_kind.hpp"

namespace percept::server {

// Text in several languages: language code → text.
using LocalText = std::map<std::string, std::string>;

// A stimulus is a manifest item as formats reads it (docs/formats.md).
using StimulusFile = formats::ManifestFile;
using Stimulus = formats::ManifestItem;

// A task of the study. Its kind (task_kind.hpp) reads, shows, checks and exports it; what
// every kind may use is here, a kind's own fields are in `spec` (typed in the kind's header,
// e.g. kinds/ranking.hpp, read through spec_of).
struct Task {
  std::string id;
  const TaskKind* kind = nullptr;  // never null once loaded
  std::string criterion;           // what is judged ("distortion", "flatness", ...); "" for forms
  LocalText prompt;
  std::vector<std::string> items;  // the items shown (criteria_form: those of the ranking)
  bool shuffle = true;             // items start in a per-participant random order
  bool practice = false;           // shown and stored like any task, flagged in the export
  std::any spec;                   // the kind's own fields

  std::string type() const { return std::string(kind->name()); }
  bool is_ranking() const { return kind->ranks_items(); }
};

// The kind's own fields of `task`. A task whose spec was never set reads as the kind's
// defaults; a spec of another type is a programming error (std::bad_any_cast).
template <class Spec>
const Spec& spec_of(const Task& task) {
  static const Spec defaults{};
  return task.spec.has_value() ? std::any_cast<const Spec&>(task.spec) : defaults;
}

struct Condition {
  std::string id;
  std::vector<std::string> tasks;  // task ids in the order shown
};

// How stimuli are shown (docs/formats.md "Study definition").
struct Display {
  int scale = 1;                          // device pixels per image pixel, a whole number
  std::array<int, 2> min_viewport{0, 0};  // CSS px
  bool phones = true;
};

// Where a participant goes when leaving: a code for the recruitment platform and a redirect.
struct ExitCode {
  std::string code;
  std::string redirect;  // may be empty
};

// The text a template's contact holds until the researcher replaces it.
inline constexpr const char* contact_placeholder = "REPLACE-WITH-CONTACT-ADDRESS";

struct Study {
  std::string id;
  std::filesystem::path dir;
  std::vector<std::string> languages;
  std::vector<Condition> conditions;
  std::vector<Task> tasks;
  std::map<std::string, Stimulus> stimuli;
  std::map<std::string, LocalText> texts;  // title, consent, instructions, thanks, ...
  std::string completion_code;
  std::string completion_redirect;              // may be empty
  std::vector<std::string> recruitment_params;  // URL parameters recorded at session start
  // The recruitment parameter naming a person (one participant per value; "" for none).
  std::string recruitment_id;
  // An active participant unseen for this long stops counting for the balance (0: never).
  double inactivity_timeout_minutes = 60;
  std::int64_t max_participants = 0;        // counting participants at most (0: no cap)
  std::optional<ExitCode> return_code;      // declined, study full, session closed
  std::optional<ExitCode> screen_out_code;  // the device is refused (phones: false)
  bool contact_is_placeholder = false;      // texts.contact still holds contact_placeholder
  Display display;
  bool log_events = false;  // the page sends a per-move event log with each answer

  const Task& task(const std::string& id) const;  // throws std::out_of_range
  const Task* find_task(const std::string& id) const;
};

// Reads STUDY_DIR/study.json and the manifest it names; throws ConfigError naming the file,
// line, column and JSON path of the first problem (unknown item ids, missing files, ...).
Study load_study(const std::filesystem::path& dir);

}  // namespace percept::server
