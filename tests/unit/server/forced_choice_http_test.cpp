// The two-alternative forced choice kind over real HTTP: the page gets each pair with opaque ids
// only, an answer is refused naming only those, the stored answer and both exports hold the
// manifest's ids, and the choices follow the sides the page showed.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "study_client.hpp"

namespace percept::test {
namespace {

TEST(ForcedChoiceHttp, PairsAreBlindAnsweredAndExported) {
  const fs::path work = temp_dir("fc-http");
  make_study(work / "study", "choices");
  const auto manifest = nlohmann::json::parse(slurp(work / "study/manifest.json"));
  ServerProcess server(work / "study", work / "db.sqlite", work);
  const unsigned short port = server.port;

  Session s = start_session(port);
  const auto& tasks = s.state["tasks"];
  ASSERT_EQ(tasks.size(), 3u);
  const auto& coherence = tasks[0];
  EXPECT_EQ(coherence["type"], "forced_choice");
  EXPECT_EQ(coherence["criterion"], "coherent_motion");
  ASSERT_EQ(coherence["pairs"].size(), 3u);
  ASSERT_EQ(coherence["items"].size(), 3u);
  const std::regex opaque_id("i[0-9a-f]{16}");
  std::set<std::string> served;
  for (const auto& item : coherence["items"]) {
    EXPECT_EQ(item["kind"], "video");
    served.insert(item["id"].get<std::string>());
  }
  for (const auto& pair : coherence["pairs"])
    for (const auto& id : pair) {
      EXPECT_TRUE(std::regex_match(id.get<std::string>(), opaque_id)) << id;
      EXPECT_TRUE(served.count(id.get<std::string>())) << "a pair names a served item";
    }
  // Blinding: no manifest id, label or file name reaches the page.
  const Reply state = request(port, "GET", "/api/state", "", s.auth());
  for (const auto& item : manifest["items"]) {
    EXPECT_EQ(state.body.find("\"" + item["id"].get<std::string>() + "\""), std::string::npos);
    EXPECT_EQ(state.body.find(item["label"].get<std::string>()), std::string::npos)
        << item["label"];
  }
  EXPECT_EQ(state.body.find("clips/"), std::string::npos);

  // A choice outside its pair: refused, naming only opaque ids.
  auto bad = valid_answer(coherence, "trial-fc-bad1");
  bad["choices"][0] = coherence["pairs"][1][0] == coherence["pairs"][0][0] ||
                              coherence["pairs"][1][0] == coherence["pairs"][0][1]
                          ? coherence["pairs"][1][1]
                          : coherence["pairs"][1][0];
  const Reply refused = request(port, "POST", "/api/answer", bad.dump(), s.auth());
  EXPECT_EQ(refused.status, 422) << refused.body;
  EXPECT_NE(refused.body.find("is not an item of pair 1"), std::string::npos) << refused.body;
  for (const auto& item : manifest["items"])
    EXPECT_EQ(refused.body.find(item["id"].get<std::string>()), std::string::npos);
  bad = valid_answer(coherence, "trial-fc-bad2");
  bad["choices"].erase(2);
  EXPECT_EQ(request(port, "POST", "/api/answer", bad.dump(), s.auth()).status, 422);

  // Left in the first pair, right in the others; the second task all left.
  auto answer = valid_answer(coherence, "trial-fc-ok01");
  answer["choices"][1] = coherence["pairs"][1][1];
  answer["choices"][2] = coherence["pairs"][2][1];
  Reply ok = request(port, "POST", "/api/answer", answer.dump(), s.auth());
  ASSERT_EQ(ok.status, 200) << ok.body;
  // The reply says where the participant stands; the tasks are the ones the session sent.
  for (int position = 2; position <= 3; ++position) {
    const auto next =
        valid_answer(s.state["tasks"][position - 1], "trial-fc-ok0" + std::to_string(position));
    ok = request(port, "POST", "/api/answer", next.dump(), s.auth());
    ASSERT_EQ(ok.status, 200) << ok.body;
  }
  EXPECT_EQ(nlohmann::json::parse(ok.body)["status"], "completed");

  const std::string prefix = "admin secret (shown once, stored hashed): ";
  const std::string log = server.output();
  ASSERT_NE(log.rfind(prefix), std::string::npos) << log;
  const std::string secret = log.substr(log.rfind(prefix) + prefix.size(), 48);
  const std::map<std::string, std::string> admin = {{"Authorization", "Bearer " + secret}};
  const Reply json = request(port, "GET", "/api/admin/export.json", "", admin);
  ASSERT_EQ(json.status, 200);
  const auto p = nlohmann::json::parse(json.body.substr(0, json.body.find('\n')));
  ASSERT_EQ(p["trials"].size(), 2u);
  const auto& trial = p["trials"][0];
  EXPECT_EQ(trial["type"], "forced_choice");
  EXPECT_EQ(trial["task"], "coherence-pairs");
  ASSERT_EQ(trial["choices"].size(), 3u);
  const std::set<std::string> videos = {"video-shower_door", "video-advection", "video-npr_gabor"};
  std::set<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& c = trial["choices"][i];
    EXPECT_TRUE(videos.count(c["left"])) << c;
    EXPECT_TRUE(videos.count(c["right"])) << c;
    EXPECT_EQ(c["chosen"], i == 0 ? c["left"] : c["right"]) << c;
    pairs.insert(std::minmax(c["left"].get<std::string>(), c["right"].get<std::string>()));
  }
  EXPECT_EQ(pairs.size(), 3u) << "every pair once";
  // The assignment recorded the sides the page showed, with real ids.
  const auto& order = p["assignment"]["item_orders"]["coherence-pairs"];
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(order[i][0], trial["choices"][i]["left"]);
    EXPECT_EQ(order[i][1], trial["choices"][i]["right"]);
  }
  EXPECT_EQ(p["questionnaire"]["confidence"], "high");

  const Reply csv = request(port, "GET", "/api/admin/export.csv", "", admin);
  ASSERT_EQ(csv.status, 200);
  int choice_rows = 0;
  std::size_t start = csv.body.find('\n') + 1;
  while (start < csv.body.size()) {
    const std::size_t end = csv.body.find('\n', start);
    const std::string line = csv.body.substr(start, end - start);
    if (line.find(",choice,") != std::string::npos) {
      ++choice_rows;
      EXPECT_NE(line.find("forced_choice"), std::string::npos) << line;
      EXPECT_TRUE(line.find(",left,") != std::string::npos ||
                  line.find(",right,") != std::string::npos)
          << line;
    }
    start = end + 1;
  }
  EXPECT_EQ(choice_rows, 5) << "one row per pair: 3 + 2";
  server.stop();
  fs::remove_all(work);
}

}  // namespace
}  // namespace percept::test
