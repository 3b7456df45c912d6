#include "percept/server/study.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "kinds/kind_support.hpp"
#include "percept/core/config.hpp"
#include "percept/core/errors.hpp"
#include "percept/formats/manifest.hpp"

namespace percept::server {
namespace fs = std::filesystem;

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

using kinds::read_strings;
using kinds::read_text;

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
    std::vector<std::string> names;
    for (const TaskKind* kind : task_kinds()) names.emplace_back(kind->name());
    task.kind = &task_kind(t.one_of("type", names));
    task.prompt = read_text(t.object("prompt"), study.languages);
    task.kind->parse(t, task, study);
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
