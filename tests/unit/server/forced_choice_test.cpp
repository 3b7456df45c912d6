// The two-alternative forced choice kind (forced_choice): its study.json block is read and each
// mistake refused naming its JSON path; a participant's presentation holds every pair once on
// random sides; an answer is checked against the pairs shown; the export writes one CSV row per
// pair.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <random>
#include <set>

#include "percept/core/errors.hpp"
#include "percept/server/store.hpp"
#include "percept/server/study.hpp"
#include "percept/server/validation.hpp"
#include "server_process.hpp"
#include "study_protocol.hpp"

namespace percept::server {
namespace {
namespace fs = std::filesystem;

nlohmann::json choice_task(const nlohmann::json& extra) {
  nlohmann::json t = {{"id", "pairs"},
                      {"type", "forced_choice"},
                      {"criterion", "flatness"},
                      {"prompt", test::one_language_text()}};
  t.update(extra);
  return t;
}

// A study folder with stills a, b, c, d and the pair item p; `tasks` as given.
Study load_with(const fs::path& dir, const nlohmann::json& tasks) {
  fs::create_directories(dir);
  nlohmann::json items = nlohmann::json::array();
  for (const char* id : {"a", "b", "c", "d"}) {
    std::ofstream(dir / (std::string(id) + ".png")) << id;
    items.push_back({{"id", id},
                     {"kind", "still"},
                     {"files", {{"image", {{"path", std::string(id) + ".png"}}}}}});
  }
  items.push_back({{"id", "p"}, {"kind", "pair"}, {"files", {{"pair", {{"path", "a.png"}}}}}});
  std::ofstream(dir / "manifest.json") << nlohmann::json{
      {"format", "percept-manifest/1"},
      {"study_id", "x"},
      {"items", items}}.dump();
  std::ofstream(dir / "study.json") << test::study_protocol(tasks).dump(1);
  return load_study(dir);
}

TEST(ForcedChoice, ItemsMakeEveryPairAndPairsAreKeptAsListed) {
  const fs::path dir = test::temp_dir("fc-load");
  const Study all =
      load_with(dir, nlohmann::json::array({choice_task({{"items", {"a", "b", "c"}}})}));
  const Task& t = all.task("pairs");
  EXPECT_EQ(t.type(), "forced_choice");
  EXPECT_EQ(t.items, (std::vector<std::string>{"a", "b", "c"}));
  std::mt19937_64 rng(1);
  const Task listed = [&] {
    Task copy = t;
    copy.shuffle = false;
    return copy;
  }();
  EXPECT_EQ(t.kind->assign(listed, nlohmann::json::object(), rng),
            nlohmann::json::parse(R"([["a","b"],["a","c"],["b","c"]])"));
  const Study explicit_pairs = load_with(
      dir,
      nlohmann::json::array({choice_task(
          {{"pairs", nlohmann::json::parse(R"([["d","a"],["b","c"]])")}, {"shuffle", false}})}));
  const Task& e = explicit_pairs.task("pairs");
  EXPECT_EQ(e.items, (std::vector<std::string>{"d", "a", "b", "c"}));
  EXPECT_EQ(e.kind->assign(e, nlohmann::json::object(), rng),
            nlohmann::json::parse(R"([["d","a"],["b","c"]])"));
  fs::remove_all(dir);
}

TEST(ForcedChoice, MistakesAreRefusedNamingTheirJsonPath) {
  const fs::path dir = test::temp_dir("fc-bad");
  const auto refused = [&](const nlohmann::json& extra, const std::string& where,
                           const std::string& what) {
    try {
      load_with(dir, nlohmann::json::array({choice_task(extra)}));
      ADD_FAILURE() << "accepted: " << extra.dump();
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(where), std::string::npos) << where << " in: " << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  };
  refused({{"items", {"a", "zz"}}}, "/tasks/0/items/1", "unknown item 'zz'");
  refused({{"items", {"a", "a"}}}, "/tasks/0/items/1", "appears twice");
  refused({{"items", {"a"}}}, "/tasks/0/items", "at least two items");
  refused({{"items", {"a", "p"}}}, "/tasks/0/items/1", "a choice shows stills or videos");
  refused({{"pairs", nlohmann::json::parse(R"([["a","b"],["c","zz"]])")}}, "/tasks/0/pairs/1",
          "unknown item 'zz'");
  refused({{"pairs", nlohmann::json::parse(R"([["a","a"]])")}}, "/tasks/0/pairs/0",
          "two different items");
  refused({{"pairs", nlohmann::json::parse(R"([["a","b"],["b","a"]])")}}, "/tasks/0/pairs/1",
          "appears twice");
  refused({{"pairs", nlohmann::json::parse(R"([["a","b","c"]])")}}, "/tasks/0/pairs/0",
          "two item ids");
  refused({{"pairs", nlohmann::json::array()}}, "/tasks/0/pairs", "at least one pair");
  refused({{"items", {"a", "b"}}, {"pairs", nlohmann::json::parse(R"([["a","b"]])")}}, "/tasks/0",
          "either \"items\"");
  refused(nlohmann::json::object(), "/tasks/0", "either \"items\"");
  refused({{"items", {"a", "b"}}, {"ends", nlohmann::json::object()}}, "/tasks/0", "ends");
  fs::remove_all(dir);
}

TEST(ForcedChoice, EachParticipantSeesEveryPairOnceOnRandomSides) {
  const fs::path dir = test::temp_dir("fc-assign");
  const Study s =
      load_with(dir, nlohmann::json::array({choice_task({{"items", {"a", "b", "c", "d"}}})}));
  const Task& t = s.task("pairs");
  std::mt19937_64 rng(7);
  std::set<std::string> firsts;
  int a_left = 0;
  for (int k = 0; k < 200; ++k) {
    const auto order = t.kind->assign(t, nlohmann::json::object(), rng);
    ASSERT_EQ(order.size(), 6u);
    std::set<std::pair<std::string, std::string>> pairs;
    for (const auto& p : order) {
      pairs.insert(std::minmax(p[0].get<std::string>(), p[1].get<std::string>()));
      if (p[0] == "a") ++a_left;
    }
    EXPECT_EQ(pairs.size(), 6u) << order;
    firsts.insert(order[0].dump());
  }
  EXPECT_GT(firsts.size(), 6u) << "the order of the pairs is drawn";
  // a is in 3 of the 6 pairs: on the left about half of 600 times.
  EXPECT_GT(a_left, 240);
  EXPECT_LT(a_left, 360);
  fs::remove_all(dir);
}

TEST(ForcedChoice, AnswersAreCheckedAgainstThePairsShown) {
  const fs::path dir = test::temp_dir("fc-answer");
  const Study s =
      load_with(dir, nlohmann::json::array({choice_task({{"items", {"a", "b", "c"}}})}));
  const Task& t = s.task("pairs");
  const auto shown = nlohmann::json::parse(R"([["b","a"],["c","a"],["b","c"]])");
  const auto out = validate_payload(t, {{"choices", {"a", "c", "c"}}}, shown);
  EXPECT_EQ(out, nlohmann::json::parse(R"([{"left":"b","right":"a","chosen":"a"},
      {"left":"c","right":"a","chosen":"c"},{"left":"b","right":"c","chosen":"c"}])"));
  const auto status = [&](const nlohmann::json& payload) {
    try {
      validate_payload(t, payload, shown);
      return 200;
    } catch (const RequestError& e) {
      return e.status;
    }
  };
  EXPECT_EQ(status({{"choices", {"a", "c"}}}), 422);             // a pair unanswered
  EXPECT_EQ(status({{"choices", {"a", "b", "c"}}}), 422);        // b is not in pair 2
  EXPECT_EQ(status({{"choices", {"a", 3, "c"}}}), 400);          // not an id
  EXPECT_EQ(status({{"choices", "a"}}), 400);                    // not a list
  EXPECT_EQ(status({{"ranking", {{"a"}, {"b"}, {"c"}}}}), 422);  // another kind's answer
  // A presentation that is not pairs (as the fuzzer passes task.items) is refused, not a crash.
  EXPECT_THROW(validate_payload(t, {{"choices", {"a", "b", "c"}}}, t.items), RequestError);
  try {
    validate_payload(t, {{"choices", {"a", "b", "c"}}}, shown);
  } catch (const RequestError& e) {
    EXPECT_STREQ(e.what(), "choices[1]: 'b' is not an item of pair 2");
  }
  // The answer key is known to the request parser.
  const auto r = parse_answer_request(
      R"({"trial_id":"trial-0001","position":1,"task":"pairs","client_duration_ms":5,"choices":["a"]})");
  EXPECT_EQ(r.payload, (nlohmann::json{{"choices", {"a"}}}));
  fs::remove_all(dir);
}

TEST(ForcedChoice, ExportsOneCsvRowPerPairAndItsChoicesInTheJson) {
  const TaskKind& kind = task_kind("forced_choice");
  StoredTrial trial;
  trial.type = "forced_choice";
  trial.criterion = "flatness";
  trial.answer = nlohmann::json::parse(
      R"([{"left":"b","right":"a","chosen":"a"},{"left":"c","right":"a","chosen":"c"}])");
  std::vector<CsvRow> rows;
  kind.csv_rows(trial, [&](const CsvRow& r) { rows.push_back(r); });
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].item, "a");
  EXPECT_EQ(rows[0].row_type, "choice");
  EXPECT_EQ(rows[0].field, "b;a");
  EXPECT_EQ(rows[0].value, "right");
  EXPECT_EQ(rows[1].value, "left");
  ExportLists lists;
  formats::responses::Trial common;
  common.task = "pairs";
  kind.export_json(trial, common, lists);
  ASSERT_EQ(lists.trials.size(), 1u);
  EXPECT_EQ(lists.trials[0].fields["choices"], trial.answer);
  EXPECT_EQ(lists.trials[0].fields["criterion"], "flatness");
  EXPECT_TRUE(lists.forms.empty());
}

}  // namespace
}  // namespace percept::server
