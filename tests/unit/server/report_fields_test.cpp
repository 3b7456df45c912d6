// The fields of issue #15 end to end over HTTP: the study's display and event-log settings, the
// session's environment, each answer's display, playback, events and first move, practice and
// catch trials, and how the JSON and CSV exports report them. A bad session report is refused
// with 400; a bad report of an answer is left out and named, and the answer stored.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>

#include "process.hpp"
#include "study_client.hpp"

namespace percept::test {
namespace {

class ReportFieldsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    work = new fs::path(temp_dir("reports"));
    make_study(*work / "study", "rows");
    auto def = nlohmann::json::parse(slurp(*work / "study/study.json"));
    def["tasks"][0]["practice"] = true;  // flatness
    nlohmann::json expected = nlohmann::json::array();
    for (const auto& id : def["tasks"][1]["items"]) expected.push_back({id});  // coherence
    def["tasks"][1]["catch"] = {{"expected", expected}, {"tolerance", 2}};
    def["log_events"] = true;
    def["display"] = {{"scale", 2}, {"min_viewport", {1024, 600}}, {"phones", false}};
    std::ofstream(*work / "study/study.json") << def.dump(1);
    catch_order = new nlohmann::json(expected);
    server = new ServerProcess(*work / "study", *work / "db.sqlite", *work);
  }
  static void TearDownTestSuite() {
    server->stop(SIGTERM);
    delete server;
    fs::remove_all(*work);
    delete work;
    delete catch_order;
  }
  static unsigned short port() { return server->port; }
  // GET /api/admin/summary with the secret the server printed at its start.
  static nlohmann::json admin_summary() {
    const std::string out = server->output();
    const auto at = out.find("admin secret (shown once, stored hashed): ");
    EXPECT_NE(at, std::string::npos) << out;
    if (at == std::string::npos) return {};
    return nlohmann::json::parse(request(port(), "GET", "/api/admin/summary", "",
                                         {{"Authorization", "Bearer " + out.substr(at + 42, 48)}})
                                     .body);
  }
  static void expect_400(const Reply& r, const std::string& needle) {
    EXPECT_EQ(r.status, 400) << r.body;
    EXPECT_NE(r.body.find(needle), std::string::npos) << r.body;
  }
  // An answer to the catch task in the expected order (or its reverse).
  static nlohmann::json catch_answer(const nlohmann::json& task, const std::string& trial,
                                     bool reversed) {
    const auto real = real_ids_by_content(port(), task, *work / "study");
    std::map<std::string, std::string> opaque;
    for (const auto& [o, r] : real) opaque[r] = o;
    auto a = valid_answer(task, trial);
    a["ranking"] = nlohmann::json::array();
    for (const auto& group : *catch_order) a["ranking"].push_back({opaque.at(group[0])});
    if (reversed) std::reverse(a["ranking"].begin(), a["ranking"].end());
    return a;
  }
  static inline fs::path* work = nullptr;
  static inline ServerProcess* server = nullptr;
  static inline nlohmann::json* catch_order = nullptr;
};

const nlohmann::json environment = {
    {"user_agent", "Mozilla/5.0 (test)"}, {"viewport", {1366, 768}}, {"screen", {1920, 1080}},
    {"device_pixel_ratio", 1.25},         {"fullscreen", false},     {"touch", true}};

TEST_F(ReportFieldsTest, StudyAndStateCarryTheNewFields) {
  const auto study = nlohmann::json::parse(request(port(), "GET", "/api/study").body);
  EXPECT_EQ(study["display"],
            nlohmann::json({{"scale", 2}, {"min_viewport", {1024, 600}}, {"phones", false}}));
  EXPECT_EQ(study["log_events"], true);
  EXPECT_EQ(study["texts"]["contact"]["fr"], "Questions : écrivez à test@example.org.");
  EXPECT_TRUE(study["texts"].contains("data_notice"));
  EXPECT_FALSE(study["texts"].contains("declined"));

  const Session s = start_session(port(), {{"language", "fr"}});
  const auto& tasks = s.state["tasks"];
  EXPECT_EQ(s.state["display"], study["display"]);
  EXPECT_EQ(s.state["log_events"], true);
  EXPECT_EQ(tasks[0]["practice"], true);
  EXPECT_EQ(tasks[1]["practice"], false);
  EXPECT_FALSE(tasks[1].contains("catch")) << "the page is never told about a catch trial";
  EXPECT_EQ(tasks[0]["ends"],
            nlohmann::json({{"first", "la moins plate"}, {"last", "la plus plate"}}));
  EXPECT_EQ(tasks[0]["examples"][0]["caption"], "semble plat : le motif est posé sur l'écran");
  EXPECT_EQ(tasks[0]["examples"][0]["width"], 64);
  EXPECT_EQ(tasks[1]["examples"], nlohmann::json::array());
  EXPECT_FALSE(tasks[3].contains("ends"));  // the questionnaire
  EXPECT_EQ(tasks[3]["practice"], false);
  const auto& video = tasks[1]["items"][0];
  EXPECT_EQ(video["kind"], "video");
  EXPECT_EQ(video["fps"], 25);
  EXPECT_EQ(video["width"], 64) << "from the poster's PNG header";
  for (const char* role : {"mp4", "webm", "poster"}) {
    EXPECT_TRUE(video["files"].contains(role)) << role;
    EXPECT_GT(video["bytes"][role].get<std::int64_t>(), 0) << role;
  }
}

TEST_F(ReportFieldsTest, BadSessionsAre400AndBadAnswerReportsAreLeftOut) {
  const auto post = [](const nlohmann::json& body) {
    return request(port(), "POST", "/api/session", body.dump());
  };
  expect_400(post({{"language", "en"}, {"status", "completed"}}), "unknown key 'status'");
  expect_400(post({{"environment", {{"gpu", "x"}}}}), "unknown key 'gpu' in 'environment'");
  expect_400(post({{"environment", {{"device_pixel_ratio", 0}}}}),
             "environment.device_pixel_ratio");
  expect_400(post({{"environment", {{"viewport", "1366x768"}}}}), "environment.viewport");
  expect_400(post({{"environment", {{"touch", "yes"}}}}), "environment.touch");
  expect_400(post({{"environment", {{"user_agent", std::string(513, 'a')}}}}), "user_agent");
  expect_400(post({{"language", 3}}), "'language'");
  expect_400(post({{"recruitment", {{"PROLIFIC_PID", 7}}}}), "recruitment.PROLIFIC_PID");

  // A malformed report of an answer is left out and named in the trial's report_errors; the
  // answer itself is stored (a bug of the page costs its diagnostics, never an answer). Each
  // from a participant of its own, all exported at the end.
  const std::vector<std::tuple<const char*, nlohmann::json, std::string>> bad_reports = {
      {"display", {{"zoom", 1}}, "unknown key 'zoom' in 'display'"},
      {"display", {{"scale", -1}}, "display.scale"},
      {"display", {{"layout", std::string(33, 'x')}}, "display.layout"},
      {"playback", {{"in_sync_share", 1.5}}, "playback.in_sync_share"},
      {"playback", {{"seeks", 2.5}}, "playback.seeks"},
      {"events", {{{"t", 1}, {"type", "jump!"}}}, "events[0].type"},
      {"events", {{{"type", "move"}}}, "events[0].t"},
      {"events", {{{"t", 1}, {"type", "move"}, {"x", 1}}}, "unknown key 'x'"},
      {"events", "moves", "'events' must be an array"},
      {"events", {{{"t", 1}, {"type", "select"}, {"item", "not-an-item"}}}, "events[0].item"},
      {"first_move_ms", -1, "first_move_ms"}};
  std::map<std::string, std::string> expected;  // participant → what its report_errors names
  for (const auto& [key, value, says] : bad_reports) {
    const Session s = start_session(port());
    auto answer =
        valid_answer(s.state["tasks"][0], "trial-bad-report-" + std::to_string(expected.size()));
    answer[key] = value;
    answer["first_move_ms"] = key == std::string("first_move_ms") ? value : nlohmann::json(5);
    const auto r = request(port(), "POST", "/api/answer", answer.dump(), s.auth());
    EXPECT_EQ(r.status, 200) << key << ": " << r.body;
    expected[s.state["participant"]] = says;
  }
  nlohmann::json many = nlohmann::json::array();
  for (int i = 0; i < 5001; ++i) many.push_back({{"t", i}, {"type", "scroll"}});
  const Session s = start_session(port());
  auto answer = valid_answer(s.state["tasks"][0], "trial-many-events");
  answer["events"] = many;
  answer["first_move_ms"] = 5;
  ASSERT_EQ(request(port(), "POST", "/api/answer", answer.dump(), s.auth()).status, 200);
  expected[s.state["participant"]] = "more than 5000";
  const auto exported = run_percept({"export", "--db", (*work / "db.sqlite").string()});
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  std::istringstream lines(exported.out);
  std::size_t seen = 0;
  for (std::string line; std::getline(lines, line);) {
    const auto p = nlohmann::json::parse(line);
    const auto it = expected.find(p["participant"]);
    if (it == expected.end()) continue;
    ++seen;
    ASSERT_EQ(p["trials"].size(), 1u) << "the answer is stored: " << line;
    const auto& t = p["trials"][0];
    ASSERT_EQ(t["report_errors"].size(), 1u) << line;
    EXPECT_NE(t["report_errors"][0].get<std::string>().find(it->second), std::string::npos)
        << t["report_errors"];
    if (it->second != "first_move_ms") {
      EXPECT_EQ(t["first_move_ms"], 5) << "the good one stays";
    }
  }
  EXPECT_EQ(seen, expected.size());
  // The dashboard counts them per task, so that a broken page shows while the study runs.
  const auto summary = admin_summary();
  std::size_t counted = 0;
  for (const auto& t : summary["tasks"]) counted += t["report_errors"].get<std::size_t>();
  EXPECT_EQ(counted, expected.size()) << summary["tasks"];
}

TEST_F(ReportFieldsTest, ExportsReportEverything) {
  const Session a = start_session(port(), {{"language", "en"}, {"environment", environment}});
  const Session b = start_session(port(), {{"language", "en"}});
  const auto& tasks = a.state["tasks"];
  const nlohmann::json display = {
      {"viewport", {1366, 768}}, {"screen", {1920, 1080}}, {"device_pixel_ratio", 1.25},
      {"fullscreen", true},      {"layout", "row"},        {"scale", 1.25}};
  const nlohmann::json playback = {
      {"clips", 6},         {"samples", 40},         {"spread_max_ms", 12.5},
      {"spread_p95_ms", 8}, {"in_sync_share", 0.97}, {"seeks", 3},
      {"stalls", 1},        {"dropped_frames", 2},   {"presented_frames", 900}};
  auto practice = valid_answer(tasks[0], "trial-report-a1");
  practice["display"] = display;
  practice["playback"] = playback;
  practice["events"] = {{{"t", 10}, {"type", "select"}, {"item", tasks[0]["items"][1]["id"]}},
                        {{"t", 900.5}, {"type", "fullscreen"}}};
  practice["first_move_ms"] = 812.5;
  ASSERT_EQ(request(port(), "POST", "/api/answer", practice.dump(), a.auth()).status, 200);
  ASSERT_EQ(request(port(), "POST", "/api/answer",
                    catch_answer(tasks[1], "trial-report-a2", false).dump(), a.auth())
                .status,
            200);
  ASSERT_EQ(request(port(), "POST", "/api/answer",
                    valid_answer(b.state["tasks"][0], "trial-report-b1").dump(), b.auth())
                .status,
            200);
  ASSERT_EQ(request(port(), "POST", "/api/answer",
                    catch_answer(b.state["tasks"][1], "trial-report-b2", true).dump(), b.auth())
                .status,
            200);

  // The dashboard's live statistics leave practice trials out.
  const auto summary = admin_summary();
  for (const auto& t : summary["tasks"]) {
    if (t["task"] == "flatness") {
      EXPECT_FALSE(t.contains("kendall_w")) << t;
    }
    if (t["task"] == "coherence") {
      EXPECT_TRUE(t.contains("kendall_w")) << t;
    }
  }

  const auto exported = run_percept({"export", "--db", (*work / "db.sqlite").string()});
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  std::map<std::string, nlohmann::json> by_label;
  std::istringstream lines(exported.out);
  for (std::string line; std::getline(lines, line);) {
    const auto p = nlohmann::json::parse(line);
    by_label[p["participant"]] = p;
  }
  const auto& pa = by_label.at(a.state["participant"]);
  const auto& pb = by_label.at(b.state["participant"]);
  EXPECT_EQ(pa["environment"], environment);
  EXPECT_EQ(pb["environment"], nlohmann::json::object());
  EXPECT_EQ(pa["exclude"], false);
  EXPECT_EQ(pb["exclude"], true) << "a failed catch trial excludes";
  const auto& t0 = pa["trials"][0];
  EXPECT_EQ(t0["practice"], true);
  EXPECT_EQ(t0["ends"], nlohmann::json({{"first", "least flat"}, {"last", "most flat"}}));
  EXPECT_EQ(t0["display"], display);
  EXPECT_EQ(t0["playback"], playback);
  EXPECT_EQ(t0["first_move_ms"], 812.5);
  EXPECT_EQ(t0["events"][0]["item"].get<std::string>().rfind("still-", 0), 0u)
      << "events name the real item: " << t0["events"];
  EXPECT_EQ(t0["events"][1], nlohmann::json({{"t", 900.5}, {"type", "fullscreen"}}));
  EXPECT_FALSE(t0.contains("catch"));
  EXPECT_EQ(pa["trials"][1]["practice"], false);
  EXPECT_FALSE(pa["trials"][1].contains("display"));
  EXPECT_EQ(pa["trials"][1]["catch"],
            nlohmann::json({{"passed", true}, {"discordant_pairs", 0}, {"tolerance", 2}}));
  EXPECT_EQ(pb["trials"][1]["catch"],
            nlohmann::json({{"passed", false}, {"discordant_pairs", 15}, {"tolerance", 2}}));

  const auto csv =
      run_percept({"export", "--db", (*work / "db.sqlite").string(), "--format", "csv"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  const std::string header = csv.out.substr(0, csv.out.find('\n'));
  EXPECT_EQ(header,
            "participant,status,condition,task,type,criterion,position,item,rank_position,"
            "tied_with,client_duration_ms,server_duration_ms,received_at,practice,catch_passed,"
            "position_1,viewport_w,viewport_h,device_pixel_ratio,fullscreen,layout,scale,"
            "playback_spread_max_ms,playback_spread_p95_ms,dropped_frames,seeks,stalls,"
            "first_move_ms,row_type,trial_id,field,value,language,started_at,finished_at,"
            "last_seen_at,exclude,recruitment_id,recruitment,environment,task_order,item_order,"
            "position_last,catch_discordant_pairs,catch_tolerance,screen_w,screen_h,"
            "playback_clips,playback_samples,playback_in_sync_share,presented_frames,events,"
            "report_errors");
  const std::string label = a.state["participant"];
  std::istringstream rows(csv.out);
  std::vector<std::string> flat, coherence;
  for (std::string row; std::getline(rows, row);) {
    if (row.rfind(label + ",", 0) != 0) continue;
    if (row.find(",flatness,row_ranking,") != std::string::npos) flat.push_back(row);
    if (row.find(",coherence,row_ranking,") != std::string::npos) coherence.push_back(row);
  }
  ASSERT_EQ(flat.size(), 6u);
  ASSERT_EQ(coherence.size(), 6u);
  // The columns up to first_move_ms, then the appended ones (issue #19) from row_type on.
  const auto ends_with = [](const std::string& s, const std::string& suffix) {
    return s.find(suffix + ",ranking,") != std::string::npos;
  };
  EXPECT_TRUE(
      ends_with(flat[0], ",true,,least flat,1366,768,1.25,true,row,1.25,12.5,8,2,3,1,812.5"))
      << flat[0];
  EXPECT_TRUE(ends_with(coherence[0], ",false,true,least coherent motion,,,,,,,,,,,,"))
      << coherence[0];
}

}  // namespace
}  // namespace percept::test
