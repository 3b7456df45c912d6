#include "percept/server/study.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "percept/core/config.hpp"
#include "percept/core/errors.hpp"
#include "percept/formats/manifest.hpp"

namespace percept::server {
namespace fs = std::filesystem;

std::string to_string(TaskType type) {
  switch (type) {
    case TaskType::column_ranking:
      return "column_ranking";
    case TaskType::row_ranking:
      return "row_ranking";
    case TaskType::criteria_form:
      return "criteria_form";
    case TaskType::questionnaire:
      return "questionnaire";
  }
  return "?";
}

const Task* Study::find_task(const std::string& id) const {
  for (const auto& t : tasks)
    if (t.id == id) return &t;
  return nullptr;
}

const Task& Study::task(const std::string& id) const {
  if (const Task* t = find_task(id)) return *t;
  throw std::out_of_range("no task '" + id + "'");
}

namespace {

// {"en": "...", "fr": "..."}: every language of the study must be there.
LocalText read_text(config::Node node, const std::vector<std::string>& languages) {
  LocalText text;
  for (const auto& lang : languages) text[lang] = node.string(lang);
  node.finish();
  return text;
}

std::vector<std::string> read_strings(config::Node parent, std::string_view key) {
  std::vector<std::string> out;
  for (auto n : parent.array(key)) out.push_back(n.as_string());
  return out;
}

// The manifest as formats reads it, and what serving needs: a study id, the files of each kind,
// every file present, unique ids.
void read_manifest(Study& study, const fs::path& file) {
  const auto manifest = formats::read_manifest(file);
  if (!manifest.source->json().contains("study_id"))
    formats::fail(manifest, "/study_id", "missing required key \"study_id\"");
  for (std::size_t i = 0; i < manifest.items.size(); ++i) {
    const Stimulus& s = manifest.items[i];
    const std::string at = "/items/" + std::to_string(i);
    for (const auto& [role, f] : s.files)
      if (!fs::exists(study.dir / f.path))
        formats::fail(manifest, at + "/files/" + role + "/path", "file not found: " + f.path);
    const char* needed = s.kind == "still" ? "image" : s.kind == "video" ? "mp4" : "pair";
    if (!s.files.count(needed) && !(s.kind == "video" && s.files.count("webm")))
      formats::fail(manifest, at + "/files",
                    std::string("a ") + s.kind + " needs a '" + needed + "' file");
    if (!study.stimuli.emplace(s.id, s).second)
      formats::fail(manifest, at + "/id", "duplicate item id");
  }
}

Question read_question(config::Node q, const std::vector<std::string>& languages) {
  Question out;
  out.id = q.string("id");
  out.kind = q.one_of("kind", {"choice", "text"});
  out.label = read_text(q.object("label"), languages);
  if (out.kind == "choice") {
    // {"value": "low", "label": {"en": "low", "fr": "faible"}}; a plain string (the value as
    // its own label) only in a study of one language: every text exists in every language.
    std::set<std::string> values;
    for (auto o : q.array("options")) {
      Question::Option option;
      if (o.json().is_string()) {
        if (languages.size() > 1)
          o.fail(
              "an option of a study in several languages needs {\"value\": …, \"label\": {one "
              "text per language}}");
        option.value = o.as_string();
        option.label[languages.front()] = option.value;
      } else {
        option.value = o.string("value");
        option.label = read_text(o.object("label"), languages);
        o.finish();
      }
      if (!values.insert(option.value).second) o.fail("duplicate option '" + option.value + "'");
      out.options.push_back(option);
    }
    if (out.options.empty()) q.fail_at("options", "a choice needs at least one option");
  }
  out.required = q.boolean("required", false);
  q.finish();
  return out;
}

// "catch": {"expected": [["a"], ["b", "c"]], "tolerance": 0}: a ranking over every item.
CatchTrial read_catch(config::Node node, const Task& task) {
  CatchTrial out;
  std::set<std::string> seen;
  for (auto group : node.array("expected")) {
    if (!group.is_array() || group.json().empty())
      node.fail_at("expected", "each group must be a non-empty array of item ids");
    std::vector<std::string> ids;
    for (const auto& id : group.json()) {
      if (!id.is_string()) node.fail_at("expected", "item ids must be strings");
      const std::string s = id.get<std::string>();
      if (std::find(task.items.begin(), task.items.end(), s) == task.items.end())
        node.fail_at("expected", "'" + s + "' is not an item of this task");
      if (!seen.insert(s).second) node.fail_at("expected", "item '" + s + "' appears twice");
      ids.push_back(s);
    }
    out.expected.push_back(std::move(ids));
  }
  if (seen.size() != task.items.size())
    node.fail_at("expected", "the expected order must place every item of the task once");
  const std::int64_t tolerance = node.integer("tolerance", 0);
  if (tolerance < 0 || tolerance > 1000000) node.fail_at("tolerance", "must be 0 or more");
  out.tolerance = static_cast<int>(tolerance);
  node.finish();
  return out;
}

void read_display(Study& study, config::Node node) {
  const std::int64_t scale = node.integer("scale", 1);
  if (scale < 1 || scale > 16) node.fail_at("scale", "must be a whole number from 1 to 16");
  study.display.scale = static_cast<int>(scale);
  if (node.has("min_viewport")) {
    const auto size = node.array("min_viewport");
    if (size.size() != 2) node.fail_at("min_viewport", "must be [width, height] in CSS pixels");
    for (std::size_t i = 0; i < 2; ++i) {
      const std::int64_t v = size[i].as_integer();
      if (v < 0 || v > 100000) size[i].fail("must be a size in CSS pixels, 0 or more");
      study.display.min_viewport[i] = static_cast<int>(v);
    }
  }
  study.display.phones = node.boolean("phones", true);
  node.finish();
}

// The ranking-task keys of docs/formats.md: ends, practice, catch, examples.
void read_ranking_extras(Study& study, Task& task, config::Node t) {
  if (!t.has("ends"))
    t.fail_at("ends", "a ranking task needs \"ends\": {\"first\": {...}, \"last\": {...}}");
  auto ends = t.object("ends");
  task.end_first = read_text(ends.object("first"), study.languages);
  task.end_last = read_text(ends.object("last"), study.languages);
  ends.finish();
  task.practice = t.boolean("practice", false);
  if (auto c = t.optional("catch")) task.catch_trial = read_catch(*c, task);
  if (t.has("examples"))
    for (auto e : t.array("examples")) {
      Example ex;
      ex.item = e.string("item");
      const auto it = study.stimuli.find(ex.item);
      if (it == study.stimuli.end()) e.fail_at("item", "unknown item '" + ex.item + "'");
      if (it->second.kind != "still") e.fail_at("item", "an example must be a still item");
      ex.caption = read_text(e.object("caption"), study.languages);
      e.finish();
      task.examples.push_back(std::move(ex));
    }
}

ExitCode read_exit(config::Node node) {
  ExitCode out;
  out.code = node.string("code");
  out.redirect = node.string("redirect", "");
  node.finish();
  return out;
}

// recruitment_id, inactivity_timeout_minutes, max_participants, return, screen_out.
void read_recruitment(Study& study, config::Node root) {
  const auto& params = study.recruitment_params;
  const bool prolific = std::find(params.begin(), params.end(), "PROLIFIC_PID") != params.end();
  study.recruitment_id = root.string("recruitment_id", prolific ? "PROLIFIC_PID" : "");
  if (!study.recruitment_id.empty() &&
      std::find(params.begin(), params.end(), study.recruitment_id) == params.end())
    root.fail_at("recruitment_id", "must be one of recruitment_params (or \"\" for none)");
  study.inactivity_timeout_minutes = root.number("inactivity_timeout_minutes", 60);
  if (study.inactivity_timeout_minutes < 0 || study.inactivity_timeout_minutes > 525600)
    root.fail_at("inactivity_timeout_minutes", "must be 0 (never) to 525600 minutes");
  study.max_participants = root.integer("max_participants", 0);
  if (study.max_participants < 0) root.fail_at("max_participants", "must be 0 (no cap) or more");
  if (auto r = root.optional("return")) study.return_code = read_exit(*r);
  if (auto r = root.optional("screen_out")) study.screen_out_code = read_exit(*r);
}

}  // namespace

Study load_study(const fs::path& dir) {
  Study study;
  study.dir = dir;
  const fs::path file = dir / "study.json";
  if (!fs::exists(file)) throw RuntimeError("no study.json in " + dir.string());
  auto doc = config::Document::load_file(file);
  auto root = doc.root();
  if (root.string("format") != "percept-study/1")
    root.fail_at("format", "expected \"percept-study/1\"");
  study.id = root.string("id");
  study.languages = read_strings(root, "languages");
  if (study.languages.empty()) root.fail_at("languages", "needs at least one language");
  read_manifest(study, dir / root.string("manifest", "manifest.json"));

  auto texts = root.object("texts");
  for (auto it = texts.json().begin(); it != texts.json().end(); ++it)
    study.texts[it.key()] = read_text(texts.object(it.key()), study.languages);
  texts.finish();
  for (const char* needed :
       {"title", "consent", "instructions", "thanks", "contact", "data_notice"})
    if (!study.texts.count(needed)) texts.fail(std::string("missing text '") + needed + "'");
  for (const auto& [lang, text] : study.texts["contact"])
    if (text.find(contact_placeholder) != std::string::npos) study.contact_is_placeholder = true;

  std::set<std::string> task_ids;
  for (auto t : root.array("tasks")) {
    Task task;
    task.id = t.string("id");
    const std::string type =
        t.one_of("type", {"column_ranking", "row_ranking", "criteria_form", "questionnaire"});
    task.prompt = read_text(t.object("prompt"), study.languages);
    if (type == "column_ranking" || type == "row_ranking") {
      task.type = type == "column_ranking" ? TaskType::column_ranking : TaskType::row_ranking;
      task.criterion = t.string("criterion");
      task.items = read_strings(t, "items");
      task.shuffle = t.boolean("shuffle", true);
      if (task.type == TaskType::column_ranking)
        task.max_per_column = static_cast<int>(t.integer("max_per_column", 3));
      if (task.max_per_column < 1) t.fail_at("max_per_column", "must be at least 1");
      if (task.items.size() < 2) t.fail_at("items", "a ranking needs at least two items");
      std::set<std::string> seen;
      for (const auto& id : task.items) {
        if (!study.stimuli.count(id)) t.fail_at("items", "unknown item '" + id + "'");
        if (!seen.insert(id).second) t.fail_at("items", "item '" + id + "' appears twice");
      }
      read_ranking_extras(study, task, t);
    } else if (type == "criteria_form") {
      task.type = TaskType::criteria_form;
      task.criteria_for = t.string("criteria_for");
      task.criteria = read_strings(t, "criteria");
      const Task* ranked = study.find_task(task.criteria_for);
      if (!ranked || !ranked->is_ranking())
        t.fail_at("criteria_for", "must name a ranking task defined before it");
      task.items = ranked->items;
    } else {
      task.type = TaskType::questionnaire;
      for (auto q : t.array("questions"))
        task.questions.push_back(read_question(q, study.languages));
    }
    t.finish();
    if (!task_ids.insert(task.id).second) t.fail_at("id", "duplicate task id");
    study.tasks.push_back(task);
  }

  for (auto c : root.array("conditions")) {
    Condition cond;
    cond.id = c.string("id");
    cond.tasks = read_strings(c, "tasks");
    for (const auto& id : cond.tasks)
      if (!task_ids.count(id)) c.fail_at("tasks", "unknown task '" + id + "'");
    if (cond.tasks.empty()) c.fail_at("tasks", "a condition needs at least one task");
    c.finish();
    study.conditions.push_back(cond);
  }
  if (study.conditions.empty()) root.fail_at("conditions", "needs at least one condition");

  auto completion = root.object("completion");
  study.completion_code = completion.string("code");
  study.completion_redirect = completion.string("redirect", "");
  completion.finish();
  if (root.has("recruitment_params"))
    study.recruitment_params = read_strings(root, "recruitment_params");
  else
    study.recruitment_params = {"PROLIFIC_PID", "STUDY_ID", "SESSION_ID"};
  read_recruitment(study, root);
  if (auto display = root.optional("display")) read_display(study, *display);
  study.log_events = root.boolean("log_events", false);
  root.finish();
  return study;
}

}  // namespace percept::server
