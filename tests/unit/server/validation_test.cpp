// Answer validation against the task: each item exactly once, ties only where allowed and at
// most k per column, strict orders for row rankings, well-formed criteria and questionnaires.
#include <gtest/gtest.h>

#include "percept/server/kinds/criteria_form.hpp"
#include "percept/server/kinds/questionnaire.hpp"
#include "percept/server/kinds/ranking.hpp"
#include "percept/server/validation.hpp"

namespace percept::server {
namespace {

Task column_task() {
  Task t;
  t.id = "S1";
  t.kind = &task_kind("column_ranking");
  t.spec = RankingSpec{.max_per_column = 3};
  t.items = {"a", "b", "c", "d", "e"};
  return t;
}

int status_of(const Task& task, const nlohmann::json& payload) {
  try {
    validate_payload(task, payload, task.items);
    return 200;
  } catch (const RequestError& e) {
    return e.status;
  }
}

TEST(Validation, ColumnRankingAcceptsTiesUpToK) {
  const Task t = column_task();
  const auto out = validate_payload(t, {{"ranking", {{"c", "a", "b"}, {"e"}, {"d"}}}}, t.items);
  EXPECT_EQ(out, nlohmann::json({{"c", "a", "b"}, {"e"}, {"d"}}));
  EXPECT_EQ(status_of(t, {{"ranking", {{"a", "b", "c", "d"}, {"e"}}}}), 422);  // four tied
}

TEST(Validation, EveryItemExactlyOnce) {
  const Task t = column_task();
  EXPECT_EQ(status_of(t, {{"ranking", {{"a"}, {"b"}, {"c"}, {"d"}}}}), 422);  // missing e
  EXPECT_EQ(status_of(t, {{"ranking", {{"a"}, {"b"}, {"c"}, {"d"}, {"e"}, {"a"}}}}), 422);  // twice
  EXPECT_EQ(status_of(t, {{"ranking", {{"a"}, {"b"}, {"c"}, {"d"}, {"zz"}}}}), 422);  // unknown
  EXPECT_EQ(status_of(t, {{"ranking", {{"a"}, nlohmann::json::array(), {"b", "c", "d", "e"}}}}),
            422);                                                                  // empty group
  EXPECT_EQ(status_of(t, {{"ranking", {{"a"}, {}, {"b", "c", "d", "e"}}}}), 400);  // null group
  EXPECT_EQ(status_of(t, {{"ranking", {{"a"}, {"b"}, {"c"}, {"d"}, {5}}}}), 400);  // wrong type
  EXPECT_EQ(status_of(t, {{"ranking", "a,b,c"}}), 400);
  EXPECT_EQ(status_of(t, {{"ranking", {{"a"}, "b", {"c"}, {"d"}, {"e"}}}}), 400);  // not a group
  EXPECT_EQ(status_of(t, {{"criteria", nlohmann::json::object()}}), 422);  // wrong payload kind
}

TEST(Validation, RowRankingIsStrict) {
  Task t = column_task();
  t.kind = &task_kind("row_ranking");
  EXPECT_EQ(status_of(t, {{"ranking", {{"e"}, {"d"}, {"c"}, {"b"}, {"a"}}}}), 200);
  EXPECT_EQ(status_of(t, {{"ranking", {{"e", "d"}, {"c"}, {"b"}, {"a"}}}}), 422);
}

TEST(Validation, ItemsAreThoseShownToThisParticipant) {
  const Task t = column_task();
  EXPECT_THROW(validate_payload(t, {{"ranking", {{"a"}, {"b"}}}}, {"x", "y"}), RequestError);
  EXPECT_NO_THROW(validate_payload(t, {{"ranking", {{"y"}, {"x"}}}}, {"x", "y"}));
}

TEST(Validation, CriteriaForm) {
  Task t;
  t.kind = &task_kind("criteria_form");
  t.items = {"a", "b"};
  t.spec = CriteriaFormSpec{.criteria = {"contrast", "sharpness", "scale"}};
  const auto out = validate_payload(
      t,
      {{"criteria",
        {{"a", {{"contrast", true}, {"text", "density"}}}, {"b", nlohmann::json::object()}}}},
      t.items);
  EXPECT_EQ(out["a"],
            nlohmann::json(
                {{"contrast", true}, {"sharpness", false}, {"scale", false}, {"text", "density"}}));
  EXPECT_EQ(out["b"]["text"], "");
  EXPECT_EQ(status_of(t, {{"criteria", {{"a", nlohmann::json::object()}}}}), 422);  // b missing
  EXPECT_EQ(
      status_of(t, {{"criteria", {{"a", {{"contrast", "yes"}}}, {"b", nlohmann::json::object()}}}}),
      400);  // a wrong type
  EXPECT_EQ(status_of(t, {{"criteria", {{"a", 1}, {"b", nlohmann::json::object()}}}}), 400);
  EXPECT_EQ(status_of(t, {{"criteria", {"a", "b"}}}), 400);
  EXPECT_EQ(
      status_of(t, {{"criteria", {{"a", {{"colour", true}}}, {"b", nlohmann::json::object()}}}}),
      422);
  EXPECT_EQ(status_of(t, {{"criteria",
                           {{"a", {{"text", std::string(max_free_text + 1, 'x')}}},
                            {"b", nlohmann::json::object()}}}}),
            422);
}

TEST(Validation, Questionnaire) {
  Task t;
  t.kind = &task_kind("questionnaire");
  t.spec = QuestionnaireSpec{{{"confidence", "choice", {}, {{"low", {}}, {"high", {}}}, true},
                              {"comments", "text", {}, {}, false}}};
  EXPECT_EQ(status_of(t, {{"answers", {{"confidence", "high"}}}}), 200);
  EXPECT_EQ(status_of(t, {{"answers", {{"comments", "fine"}}}}), 422);     // required
  EXPECT_EQ(status_of(t, {{"answers", {{"confidence", "maybe"}}}}), 422);  // not an option
  EXPECT_EQ(status_of(t, {{"answers", {{"confidence", "low"}, {"age", "30"}}}}), 422);  // unknown
  EXPECT_EQ(status_of(t, {{"answers", {{"confidence", 3}}}}), 400);  // a wrong type
  EXPECT_EQ(status_of(t, {{"answers", "high"}}), 400);
}

int parse_status(const std::string& body) {
  try {
    parse_answer_request(body);
    return 200;
  } catch (const RequestError& e) {
    return e.status;
  }
}

TEST(Validation, RequestShape) {
  const std::string good =
      R"({"trial_id": "0123abcd-ef", "position": 1, "task": "S1", "client_duration_ms": 12.5, "ranking": []})";
  EXPECT_EQ(parse_status(good), 200);
  const auto r = parse_answer_request(good);
  EXPECT_EQ(r.trial_id, "0123abcd-ef");
  EXPECT_EQ(r.position, 1);
  EXPECT_DOUBLE_EQ(r.client_duration_ms, 12.5);
  EXPECT_EQ(parse_status("{"), 400);
  EXPECT_EQ(parse_status("[]"), 400);
  EXPECT_EQ(
      parse_status(
          R"({"trial_id": "short", "position": 1, "task": "S1", "client_duration_ms": 1, "ranking": []})"),
      400);
  EXPECT_EQ(
      parse_status(
          R"({"trial_id": "0123abcd-ef", "position": "1", "task": "S1", "client_duration_ms": 1, "ranking": []})"),
      400);
  EXPECT_EQ(
      parse_status(
          R"({"trial_id": "0123abcd-ef", "position": 0, "task": "S1", "client_duration_ms": 1, "ranking": []})"),
      400);
  EXPECT_EQ(
      parse_status(
          R"({"trial_id": "0123abcd-ef", "position": 1, "task": "S1", "client_duration_ms": -1, "ranking": []})"),
      400);
  EXPECT_EQ(
      parse_status(
          R"({"trial_id": "0123abcd-ef", "position": 1, "task": "S1", "client_duration_ms": 1})"),
      400);
  EXPECT_EQ(
      parse_status(
          R"({"trial_id": "0123abcd-ef", "position": 1, "task": "S1", "client_duration_ms": 1, "ranking": [], "answers": {}})"),
      400);
  EXPECT_EQ(
      parse_status(
          R"({"trial_id": "0123abcd-ef", "position": 1, "task": "S1", "client_duration_ms": 1, "ranking": [], "extra": 1})"),
      400);
  EXPECT_EQ(
      parse_status(
          R"({"trial_id": "0123abcd/../x", "position": 1, "task": "S1", "client_duration_ms": 1, "ranking": []})"),
      400);
}

}  // namespace
}  // namespace percept::server

namespace percept::server {
namespace {

// Catch trials: a pair counts when `expected` orders it strictly one way and the answer
// strictly the other; a tie on either side never counts.
TEST(Validation, DiscordantPairs) {
  const std::vector<std::vector<std::string>> strict = {{"a"}, {"b"}, {"c"}, {"d"}};
  const auto answer = [](const char* text) { return nlohmann::json::parse(text); };
  EXPECT_EQ(discordant_pairs(strict, answer(R"([["a"],["b"],["c"],["d"]])")), 0);
  EXPECT_EQ(discordant_pairs(strict, answer(R"([["d"],["c"],["b"],["a"]])")), 6);
  EXPECT_EQ(discordant_pairs(strict, answer(R"([["b"],["a"],["c"],["d"]])")), 1);
  EXPECT_EQ(discordant_pairs(strict, answer(R"([["a","b","c","d"]])")), 0) << "ties: never";
  EXPECT_EQ(discordant_pairs(strict, answer(R"([["c","d"],["a"],["b"]])")), 4);
  const std::vector<std::vector<std::string>> tied = {{"a", "b"}, {"c"}};
  EXPECT_EQ(discordant_pairs(tied, answer(R"([["b"],["a"],["c"]])")), 0);
  EXPECT_EQ(discordant_pairs(tied, answer(R"([["c"],["b"],["a"]])")), 2);
}

// The page's reports are typed and closed. A malformed one is left out and its refusal kept in
// "report_errors" (the answer itself is taken: a page bug costs diagnostics, never an answer);
// an unknown key is still a 400.
TEST(Validation, ClientReports) {
  const auto parsed = [](const nlohmann::json& extra) {
    nlohmann::json body = {{"trial_id", "trial-0001"},
                           {"position", 1},
                           {"task", "S1"},
                           {"client_duration_ms", 10},
                           {"ranking", nlohmann::json::array()}};
    body.update(extra);
    return parse_answer_request(body.dump());
  };
  // The refusals of a malformed report, each of whose keys is left out.
  const auto refusals = [&](const nlohmann::json& extra) {
    const auto r = parsed(extra);
    for (auto it = extra.begin(); it != extra.end(); ++it)
      EXPECT_FALSE(r.client.contains(it.key())) << it.key() << " kept";
    EXPECT_EQ(r.payload, (nlohmann::json{{"ranking", nlohmann::json::array()}}));
    return r.client.value("report_errors", nlohmann::json::array());
  };
  const nlohmann::json good = {{"display", {{"viewport", {1366, 768}}, {"scale", 1}}},
                               {"playback", {{"seeks", 0}, {"in_sync_share", 1}}},
                               {"events", {{{"t", 0}, {"type", "closeup"}, {"item", "i00"}}}},
                               {"first_move_ms", 0}};
  EXPECT_EQ(parsed(good).client, good) << "well-formed reports are kept as sent";
  // A forced choice logs its picks as "choose" (once refused: every logged answer was lost).
  EXPECT_EQ(parsed({{"events", {{{"t", 5}, {"type", "choose"}, {"item", "i00"}, {"to", "A"}}}}})
                .client.count("report_errors"),
            0u);
  for (const nlohmann::json& bad :
       {nlohmann::json{{"display", {{"device_pixel_ratio", 0}}}},
        nlohmann::json{{"display", {{"fullscreen", 1}}}},
        nlohmann::json{{"display", {{"viewport", {1366, -1}}}}},
        nlohmann::json{{"playback", {{"stalls", -1}}}}, nlohmann::json{{"playback", {{"fps", 25}}}},
        nlohmann::json{{"events", {{{"t", 5}, {"type", "Pick!"}}}}},
        nlohmann::json{{"events", {{{"t", 5}, {"type", std::string(33, 'a')}}}}},
        nlohmann::json{{"events", {{{"t", -1}, {"type", "move"}}}}},
        nlohmann::json{{"events", {{{"t", 1}, {"type", "move"}, {"to", 3}}}}},
        nlohmann::json{{"first_move_ms", "soon"}}})
    EXPECT_EQ(refusals(bad).size(), 1u) << bad.dump();
  const auto two = refusals({{"playback", {{"stalls", -1}}}, {"first_move_ms", "soon"}});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NE(two[0].get<std::string>().find("playback.stalls"), std::string::npos) << two;
  EXPECT_NE(two[1].get<std::string>().find("first_move_ms"), std::string::npos) << two;
  // The other reports of the answer stay.
  const auto mixed = parsed({{"display", {{"scale", 1}}}, {"playback", {{"fps", 25}}}});
  EXPECT_EQ(mixed.client["display"], (nlohmann::json{{"scale", 1}}));
  EXPECT_EQ(mixed.client["report_errors"].size(), 1u);
  EXPECT_THROW(parsed({{"report_errors", {"forged"}}}), RequestError) << "not a key of the page";
  EXPECT_THROW(parsed({{"colour", 1}}), RequestError);
  EXPECT_EQ(parse_session_request(R"({"environment": {"touch": false}})").environment["touch"],
            false);
  EXPECT_THROW(parse_session_request(R"({"environment": {"touch": false}, "x": 1})"), RequestError);
  EXPECT_THROW(parse_session_request(R"({"recruitment": []})"), RequestError);
}

}  // namespace
}  // namespace percept::server
