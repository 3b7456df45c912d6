// The responses export's bytes, pinned (docs/formats.md "Responses export"): participants and
// trials of every kind and every optional field, from a fixed in-memory store, exported as
// JSON Lines and CSV and compared with the committed files under
// tests/fixtures/server/export/ (written by this test's export before the typed schema of
// formats/responses.hpp replaced the string keys; PERCEPT_WRITE_GOLDEN=1 rewrites them).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "percept/server/export.hpp"
#include "percept/server/store.hpp"

namespace percept::server {
namespace {

using nlohmann::json;

// A store that only lists fixed participants and trials (what the export reads).
class FixedStore : public Store {
 public:
  std::vector<std::pair<Participant, std::vector<StoredTrial>>> people;

  SessionStart start_session(const NewSession&, const AssignmentPolicy&) override { unused(); }
  std::optional<Participant> find_participant(const std::string&) override { unused(); }
  void submit_async(std::int64_t, StoredTrial, bool, SubmitCallback) override { unused(); }
  std::vector<StoredTrial> trials(std::int64_t participant) override {
    for (const auto& [p, ts] : people)
      if (p.id == participant) return ts;
    return {};
  }
  void for_each_participant(const std::function<void(const Participant&)>& visit) override {
    for (const auto& [p, ts] : people) visit(p);
  }
  bool set_status(std::int64_t, const std::string&, bool) override { unused(); }
  std::optional<std::string> meta(const std::string&) override { unused(); }
  void set_meta(const std::string&, const std::string&) override { unused(); }
  std::string meta_or_set(const std::string&, const std::string&) override { unused(); }
  std::int64_t count_trials() override { unused(); }

 private:
  [[noreturn]] static void unused() { throw std::logic_error("not used by the export"); }
};

StoredTrial trial(int position, const std::string& task, const std::string& type,
                  const std::string& criterion, json answer) {
  StoredTrial t;
  t.trial_id = "trial-" + std::to_string(position) + "-" + task;
  t.position = position;
  t.task = task;
  t.type = type;
  t.criterion = criterion;
  t.answer = std::move(answer);
  t.client_duration_ms = 1000.5 * position;
  t.server_duration_ms = 1100.25 * position;
  t.received_at = "2026-12-12T18:0" + std::to_string(position) + ":00.000Z";
  t.task_info = {{"practice", false}};
  return t;
}

FixedStore fixed_store() {
  FixedStore store;
  // A completed participant with every field: a practice ranking, a ranking with the page's
  // reports and its ends, a failed catch trial, a forced choice, a criteria form and a
  // questionnaire (one answer not valid UTF-8: the export replaces it).
  Participant a;
  a.id = 7;
  a.study_id = "golden";
  a.status = "completed";
  a.condition = "S1-S2";
  a.assignment = {{"condition", "S1-S2"},
                  {"task_order", {"P", "S1", "S2", "pairs", "criteria-S2", "about"}},
                  {"item_orders", {{"S1", {"a2", "a1", "a3"}}, {"criteria-S2", {"b2", "b1"}}}}};
  a.language = "fr";
  a.recruitment = {{"PROLIFIC_PID", "=cmd|x"}, {"STUDY_ID", "s,1"}};
  a.environment = {
      {"user_agent", "Mozilla \"test\""}, {"viewport", {1366, 768}}, {"screen", {1920, 1080}},
      {"device_pixel_ratio", 1.5},        {"fullscreen", false},     {"touch", true}};
  a.started_at = "2026-12-12T18:00:00.000Z";
  a.finished_at = "2026-12-12T18:21:13.402Z";
  a.answered = 6;
  a.recruitment_id = "=cmd|x";
  a.last_seen_ms = 1797098473402;
  std::vector<StoredTrial> at;
  at.push_back(trial(1, "P", "column_ranking", "distortion", json::parse(R"([["a1"],["a2"]])")));
  at.back().task_info["practice"] = true;
  at.push_back(
      trial(2, "S1", "column_ranking", "distortion", json::parse(R"([["a3"],["a1","a2"]])")));
  at.back().task_info["ends"] = {{"first", "least distorted"}, {"last", "most, \"distorted\""}};
  at.back().client = json::parse(
      R"({"display":{"viewport":[1366,768],"screen":[1920,1080],"device_pixel_ratio":1,)"
      R"("fullscreen":true,"layout":"columns","scale":0.75},)"
      R"("playback":{"clips":3,"samples":40,"spread_max_ms":14.2,"spread_p95_ms":6.1,)"
      R"("in_sync_share":0.95,"dropped_frames":2,"presented_frames":300,"seeks":1,"stalls":0},)"
      R"("events":[{"t":2311,"type":"move","item":"a3","to":"1"}],"first_move_ms":2311})");
  at.push_back(trial(3, "S2", "row_ranking", "flatness", json::parse(R"([["b1"],["b2"]])")));
  at.back().task_info["catch"] = {{"passed", false}, {"discordant_pairs", 1}, {"tolerance", 0}};
  at.back().server_duration_ms.reset();  // never recorded serving it
  at.push_back(trial(4, "pairs", "forced_choice", "flatness",
                     json::parse(R"([{"left":"a1","right":"a2","chosen":"a2"}])")));
  // A report the page sent malformed: left out, its refusal kept (docs/formats.md).
  at.back().client = {{"report_errors", {"'playback.seeks' must be a whole number, 0 or more"}}};
  at.push_back(trial(5, "criteria-S2", "criteria_form", "",
                     json::parse(R"({"b1":{"contrast":true,"scale":false,"text":"dense"},)"
                                 R"("b2":{"contrast":false,"scale":true,"text":""}})")));
  at.push_back(trial(6, "about", "questionnaire", "",
                     json{{"age", "25-34"}, {"expertise", "artist"}, {"note", "caf\xe9"}}));
  store.people.emplace_back(a, at);

  // An active participant that answered nothing: nulls and empty objects.
  Participant b;
  b.id = 8;
  b.study_id = "golden";
  b.status = "active";
  b.condition = "S2-S1";
  b.assignment = {
      {"condition", "S2-S1"}, {"task_order", {"S2", "S1"}}, {"item_orders", json::object()}};
  b.language = "en";
  b.recruitment = json::object();
  b.started_at = "2026-12-12T19:00:00.000Z";
  store.people.emplace_back(b, std::vector<StoredTrial>{});

  // An abandoned participant with a trial of a type no kind has: exported as a form.
  Participant c = b;
  c.id = 9;
  c.status = "abandoned";
  c.last_seen_ms = 1797102000000;
  std::vector<StoredTrial> ct;
  ct.push_back(trial(1, "legacy", "legacy_kind", "", json{{"q", 3}}));
  store.people.emplace_back(c, ct);
  return store;
}

std::string exported(ExportFormat format) {
  FixedStore store = fixed_store();
  std::ostringstream out;
  EXPECT_EQ(export_responses(store, format, out), 3u);
  return out.str();
}

void expect_golden(const std::string& actual, const std::string& name) {
  const std::string path = std::string(PERCEPT_FIXTURE_DIR) + "/server/export/" + name;
  if (std::getenv("PERCEPT_WRITE_GOLDEN")) {
    std::ofstream(path, std::ios::binary) << actual;
    GTEST_SKIP() << "wrote " << path;
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "cannot read " << path;
  std::ostringstream golden;
  golden << in.rdbuf();
  EXPECT_EQ(actual, golden.str()) << name << " differs from its golden file";
}

TEST(ExportGolden, JsonLinesAreByteIdentical) {
  expect_golden(exported(ExportFormat::json), "responses.jsonl");
}

TEST(ExportGolden, CsvIsByteIdentical) {
  expect_golden(exported(ExportFormat::csv), "responses.csv");
}

}  // namespace
}  // namespace percept::server
